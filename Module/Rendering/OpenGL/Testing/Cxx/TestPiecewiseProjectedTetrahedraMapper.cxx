// Baseline images of vtkPiecewiseProjectedTetrahedraMapper, one per GPU
// kernel, on the generated scene (--integrator Homogeneous|Linear|PartialPre|Pre,
// baseline TestPiecewiseProjectedTetrahedraMapper<Name>.png), or on a real
// scene (--scene FILE --array NAME --data-dir DIR: no baseline, own
// assertions, failing when the file is absent). Besides the image, each run
// checks the kernel the mapper chose, the float image it kept and that the
// MPVO order needed no fallback on the convex generated mesh.
//
// With --benchmark [--data-dir DIR] [--size N] [--frames F] [--only SCENE]
// [--kernel NAME] [--colormap LIST] [--slab-tolerance T] [--slab-mode auto|cut|walk]: ms per frame (median of F renders, default 11, the camera
// turning 1 degree per frame so every frame sorts) of VTK's
// vtkProjectedTetrahedraMapper and of this mapper with each kernel (or only
// NAME), on the generated scene (resolution 16) and the real scenes (or only
// the one named SCENE: scene(16), post.vtk, disk_out_ref.ex2), in one N x N
// window (default 512), and the first frame of each; with --colormap, each
// scene with each colour map of LIST (Module/Tools/PiecewiseColorMaps.h);
// prints a Markdown table. Nothing is asserted on timings. The filters are
// for profiling one mapper.
#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseProjectedTetrahedraMapper.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkPointData.h"
#include "vtkProjectedTetrahedraMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStringOutputWindow.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "PiecewiseColorMaps.h"
#include "PiecewiseScene.h"
#include "PiecewiseTestSupport.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkPiecewiseRayIntegrator.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iomanip>
#include <vector>
#include <iostream>
#include <sstream>
#include <string>
#include <cstdlib>

namespace
{
struct Choice
{
  const char* Name;
  int Kernel;
};
const Choice Choices[] = { { "Homogeneous", vtkPiecewiseProjectedTetrahedraMapper::KERNEL_HOMOGENEOUS },
  { "Linear", vtkPiecewiseProjectedTetrahedraMapper::KERNEL_LINEAR },
  { "PartialPre", vtkPiecewiseProjectedTetrahedraMapper::KERNEL_PSI_TABLE },
  { "Pre", vtkPiecewiseProjectedTetrahedraMapper::KERNEL_PRE_INTEGRATION } };

vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> MakeIntegrator(const std::string& name)
{
  vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> integrator;
  integrator.TakeReference(vtkPiecewiseRayIntegrator::NewByName(name.c_str()));
  return integrator;
}

/// Largest alpha of the mapper's float image (and checks its layout).
double CheckFloatImage(vtkPiecewiseProjectedTetrahedraMapper* mapper, int width, int height)
{
  vtkImageData* image = mapper->GetFloatImage();
  int dims[3];
  image->GetDimensions(dims);
  auto* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!PiecewiseTest::Check(dims[0] == width && dims[1] == height && rgba &&
          rgba->GetNumberOfComponents() == 4,
        "float image of the viewport's size with 4 float components"))
  {
    return 0.0;
  }
  double maxAlpha = 0.0;
  bool valid = true;
  for (vtkIdType i = 0; i < rgba->GetNumberOfTuples(); ++i)
  {
    const float* p = rgba->GetPointer(4 * i);
    maxAlpha = std::max(maxAlpha, static_cast<double>(p[3]));
    // Premultiplied: every channel within [0, alpha] (plus rounding).
    for (int c = 0; c < 4; ++c)
    {
      valid = valid && p[c] >= 0.0f && p[c] <= p[3] * 1.0001f + 1e-6f;
    }
  }
  PiecewiseTest::Check(valid, "float image is premultiplied RGBA in [0, alpha]");
  return maxAlpha;
}

/// Median ms per frame of each mapper on one scene in `window`, the mappers
/// interleaved frame by frame so that load on the machine affects them alike.
/// With `readBack` set for a mapper, its float image is fetched every frame.
/// `first` (if given) gets each mapper's first frame: its preparation of the
/// mesh, the transfer-function model, the slabs and its shaders.
std::vector<double> MillisecondsPerFrame(vtkRenderWindow* window, vtkRenderer* renderer,
  const std::vector<vtkSmartPointer<vtkAbstractVolumeMapper>>& mappers,
  const std::vector<bool>& readBack, vtkVolumeProperty* property, vtkCamera* view, int frames,
  std::vector<double>* first = nullptr)
{
  if (first)
  {
    first->assign(mappers.size(), 0.0);
  }
  std::vector<vtkSmartPointer<vtkVolume>> volumes;
  renderer->RemoveAllViewProps();
  for (const auto& mapper : mappers)
  {
    auto volume = vtkSmartPointer<vtkVolume>::New();
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    volume->VisibilityOff();
    renderer->AddVolume(volume);
    volumes.push_back(volume);
  }
  renderer->GetActiveCamera()->DeepCopy(view);
  renderer->ResetCameraClippingRange();
  std::vector<std::vector<double>> ms(mappers.size());
  for (int f = -2; f < frames; ++f) // two warm-up frames: shaders, buffers, tables
  {
    renderer->GetActiveCamera()->Azimuth(1.0);
    renderer->ResetCameraClippingRange();
    for (size_t m = 0; m < mappers.size(); ++m)
    {
      volumes[m]->VisibilityOn();
      const auto t0 = std::chrono::steady_clock::now();
      window->Render();
      if (readBack[m])
      {
        vtkPiecewiseProjectedTetrahedraMapper::SafeDownCast(mappers[m])->GetFloatImage();
      }
      window->WaitForCompletion();
      const auto t1 = std::chrono::steady_clock::now();
      volumes[m]->VisibilityOff();
      if (f >= 0)
      {
        ms[m].push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      }
      else if (f == -2 && first)
      {
        (*first)[m] = std::chrono::duration<double, std::milli>(t1 - t0).count();
      }
    }
  }
  renderer->RemoveAllViewProps();
  std::vector<double> medians;
  for (auto& times : ms)
  {
    std::sort(times.begin(), times.end());
    medians.push_back(times[times.size() / 2]);
  }
  return medians;
}

int Benchmark(int argc, char* argv[])
{
  int size = 512, frames = 11;
  std::string only, onlyKernel, maps = "default";
  double slabTolerance = -1.0; // the mapper's default
  int slabMode = vtkPiecewiseProjectedTetrahedraMapper::SLAB_MODE_AUTOMATIC;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--only"))
    {
      only = argv[i + 1];
    }
    else if (!std::strcmp(argv[i], "--kernel"))
    {
      onlyKernel = argv[i + 1];
    }
    else if (!std::strcmp(argv[i], "--size"))
    {
      size = std::max(16, std::atoi(argv[i + 1]));
    }
    else if (!std::strcmp(argv[i], "--frames"))
    {
      frames = std::max(1, std::atoi(argv[i + 1]));
    }
    else if (!std::strcmp(argv[i], "--colormap"))
    {
      maps = argv[i + 1];
    }
    else if (!std::strcmp(argv[i], "--slab-tolerance"))
    {
      slabTolerance = std::atof(argv[i + 1]);
    }
    else if (!std::strcmp(argv[i], "--slab-mode"))
    {
      const std::string m = argv[i + 1];
      slabMode = m == "cut" ? vtkPiecewiseProjectedTetrahedraMapper::SLAB_MODE_CUT
                            : (m == "walk" ? vtkPiecewiseProjectedTetrahedraMapper::SLAB_MODE_WALK
                                           : vtkPiecewiseProjectedTetrahedraMapper::SLAB_MODE_AUTOMATIC);
    }
  }
  vtkNew<vtkRenderWindow> window;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);

  struct Input
  {
    std::string Name;
    vtkSmartPointer<vtkDataSet> Data;
    vtkSmartPointer<vtkVolumeProperty> Property;
    vtkSmartPointer<vtkCamera> Camera;
    double Range[2];
  };
  std::vector<Input> inputs;
  {
    vtkNew<vtkPiecewiseSceneSource> source;
    source->SetResolution(16);
    source->Update();
    Input in{ "scene(16)", source->GetOutput(), vtkSmartPointer<vtkVolumeProperty>::New(),
      vtkSmartPointer<vtkCamera>::New(), { 0.0, 1.0 } };
    vtkPiecewiseSceneSource::ConfigureProperty(in.Property);
    renderer->ResetCamera(source->GetOutput()->GetBounds());
    renderer->GetActiveCamera()->Azimuth(30);
    renderer->GetActiveCamera()->Elevation(20);
    renderer->GetActiveCamera()->Zoom(1.5);
    in.Camera->DeepCopy(renderer->GetActiveCamera());
    inputs.push_back(in);
  }
  const std::string dir = PiecewiseTest::DataDirectory(argc, argv);
  const std::pair<const char*, const char*> files[] = { { "post.vtk", "Pressure" },
    { "disk_out_ref.ex2", "Temp" } };
  for (const auto& file : files)
  {
    PiecewiseScene::Scene scene;
    std::string error;
    Input in{ file.first, nullptr, vtkSmartPointer<vtkVolumeProperty>::New(),
      vtkSmartPointer<vtkCamera>::New(), { 0.0, 1.0 } };
    if (dir.empty() ||
      !PiecewiseScene::Load(dir + "/" + file.first, file.second, nullptr, scene, error) ||
      !PiecewiseScene::DefaultView(scene, in.Property, in.Camera))
    {
      std::cout << "benchmark " << file.first << " skipped: " << error << "\n";
      continue;
    }
    // Both mappers draw tetrahedra only.
    vtkNew<vtkDataSetTriangleFilter> tetra;
    tetra->SetInputData(scene.Data);
    tetra->Update();
    in.Data = tetra->GetOutput();
    in.Range[0] = scene.Range[0];
    in.Range[1] = scene.Range[1];
    inputs.push_back(in);
  }
  // Each scene with each colour map of --colormap (comma-separated names of
  // Module/Tools/PiecewiseColorMaps.h).
  {
    std::vector<Input> mapped;
    std::istringstream list(maps);
    std::string map;
    while (std::getline(list, map, ','))
    {
      for (const Input& in : inputs)
      {
        Input m = in;
        m.Property = vtkSmartPointer<vtkVolumeProperty>::New();
        m.Property->DeepCopy(in.Property);
        std::string error;
        if (!PiecewiseColorMaps::Apply(map, in.Range[0], in.Range[1], m.Property, error))
        {
          std::cout << "benchmark: " << error << "\n";
          return EXIT_FAILURE;
        }
        m.Name = in.Name + (map == "default" ? "" : " / " + map);
        mapped.push_back(m);
      }
    }
    inputs.swap(mapped);
  }

  std::cout << "Each cell: median ms per frame (ratio to VTK PT); first frame in ms below it "
               "(mesh, model, slabs and shaders)\n";
  std::cout << "| scene | tetrahedra | slabs | VTK PT | Homogeneous | Linear | PartialPre | Pre | "
               "Linear + GetFloatImage() |\n|---|---|---|---|---|---|---|---|---|\n";
  std::cout << std::fixed;
  for (const Input& in : inputs)
  {
    if (!only.empty() && in.Name.compare(0, only.size(), only) != 0)
    {
      continue;
    }
    std::vector<vtkSmartPointer<vtkAbstractVolumeMapper>> mappers;
    std::vector<bool> readBack;
    std::vector<int> columns; // of the table: 0 VTK, 1 + k kernel k, 5 Linear with read-back
    auto reference = vtkSmartPointer<vtkProjectedTetrahedraMapper>::New();
    reference->SetInputData(in.Data);
    mappers.push_back(reference);
    readBack.push_back(false);
    columns.push_back(0);
    vtkIdType slabs = 0;
    for (int k = 0; k < 5; ++k)
    {
      const char* name = Choices[k < 4 ? k : 1].Name;
      if (!onlyKernel.empty() && (onlyKernel != name || k == 4))
      {
        continue;
      }
      auto mapper = vtkSmartPointer<vtkPiecewiseProjectedTetrahedraMapper>::New();
      mapper->SetInputData(in.Data);
      mapper->SetRayIntegrator(MakeIntegrator(name));
      if (slabTolerance >= 0.0)
      {
        mapper->SetSlabTolerance(slabTolerance);
      }
      mapper->SetSlabMode(slabMode);
      mappers.push_back(mapper);
      readBack.push_back(k == 4);
      columns.push_back(1 + k);
    }
    std::vector<double> first;
    const std::vector<double> ms = MillisecondsPerFrame(
      window, renderer, mappers, readBack, in.Property, in.Camera, frames, &first);
    for (size_t m = 1; m < mappers.size(); ++m)
    {
      // Slabs: the cells cut at the model's breakpoints, transparent ones
      // left out (the splitting kernels' count, the largest).
      slabs = std::max(slabs,
        vtkPiecewiseProjectedTetrahedraMapper::SafeDownCast(mappers[m])->GetNumberOfSlabs());
    }
    std::cout << "| " << in.Name << " | " << in.Data->GetNumberOfCells() << " | " << slabs
              << " | " << std::setprecision(1) << ms[0] << "<br>" << first[0];
    size_t m = 1;
    for (int column = 1; column < 6; ++column)
    {
      if (m < columns.size() && columns[m] == column)
      {
        std::cout << " | " << std::setprecision(1) << ms[m] << " (" << std::setprecision(2)
                  << ms[m] / ms[0] << "x)<br>" << std::setprecision(0) << first[m];
        ++m;
      }
      else
      {
        std::cout << " | -";
      }
    }
    std::cout << " |\n";
  }
  std::cout << size << " x " << size << " window, median of " << frames << " frames\n";
  return EXIT_SUCCESS;
}
} // namespace

int TestPiecewiseProjectedTetrahedraMapper(int argc, char* argv[])
{
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--benchmark"))
    {
      return Benchmark(argc, argv);
    }
  }
  std::string which = "Linear", scenePath, arrayName;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--integrator"))
    {
      which = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--scene"))
    {
      scenePath = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--array"))
    {
      arrayName = argv[++i];
    }
  }
  auto integrator = MakeIntegrator(which);
  int expectedKernel = 0;
  for (const Choice& c : Choices)
  {
    expectedKernel = which == c.Name ? c.Kernel : expectedKernel;
  }
  if (!integrator)
  {
    std::cerr << "unknown integrator " << which << "\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseProjectedTetrahedraMapper> mapper;
  vtkNew<vtkRenderer> renderer;
  PiecewiseScene::Scene scene;
  vtkNew<vtkPiecewiseSceneSource> source;
  const bool real = !scenePath.empty();
  if (real)
  {
    const std::string dir = PiecewiseTest::DataDirectory(argc, argv);
    const std::string path = dir + "/" + scenePath;
    std::string error;
    vtkNew<vtkStringOutputWindow> messages;
    if (dir.empty() || !PiecewiseScene::Load(path, arrayName, messages, scene, error))
    {
      std::cerr << "FAIL: the real scene " << path << " (Testing/Data): " << error << "\n";
      return EXIT_FAILURE;
    }
    mapper->SetInputData(scene.Data);
    PiecewiseScene::DefaultView(scene, property, renderer->GetActiveCamera());
  }
  else
  {
    source->SetResolution(10);
    mapper->SetInputConnection(source->GetOutputPort());
    vtkPiecewiseSceneSource::ConfigureProperty(property);
  }
  mapper->SetRayIntegrator(integrator);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  renderer->AddVolume(volume);
  if (real)
  {
    renderer->SetBackground(0, 0, 0);
    renderer->ResetCameraClippingRange();
  }
  else
  {
    PiecewiseTest::BaselineView(renderer);
  }
  vtkSmartPointer<vtkRenderWindow> window = PiecewiseTest::BaselineWindow(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();

  PiecewiseTest::Check(mapper->GetKernel() == expectedKernel,
    "kernel " + std::to_string(mapper->GetKernel()) + " for " + which);
  const double maxAlpha = CheckFloatImage(mapper, 200, 200);
  std::cout << which << ": " << mapper->GetNumberOfTetrahedra() << " tetrahedra, max alpha "
            << maxAlpha << ", forced cells " << mapper->GetNumberOfForcedCells() << ", sort "
            << 1e3 * mapper->GetLastSortTime() << " ms\n";
  PiecewiseTest::Check(maxAlpha > 0.2 && maxAlpha <= 1.0, "the volume is visible in the float image");

  if (real)
  {
    PiecewiseTest::Check(mapper->GetNumberOfTetrahedra() > 1000, "the real scene's tetrahedra drawn");
    return PiecewiseTest::Result();
  }
  // The generated mesh is convex and its visibility graph acyclic.
  PiecewiseTest::Check(
    mapper->GetNumberOfForcedCells() == 0, "MPVO needed no fallback on the convex mesh");
  PiecewiseTest::Check(mapper->GetNumberOfTetrahedra() == 6000, "all 6000 tetrahedra drawn");

  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  PiecewiseTest::Check(result != vtkRegressionTester::FAILED, "baseline image");
  return PiecewiseTest::Result();
}
