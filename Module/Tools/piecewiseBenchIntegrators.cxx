// piecewise-bench-integrators: Google Benchmark of the integrators.
//
// 1. ns per segment inside Integrate(): the segments are recorded from a real
//    render (vtkUnstructuredGridVolumeRayCastMapper on the generated scene,
//    or on --scene FILE --array NAME), in the mapper's own batches (through
//    the exact integrator, so rays stop where the real colour is opaque),
//    then replayed through each Piecewise integrator and each of VTK's four,
//    the colour carried from batch to batch within a pixel
//    (Module/Tools/PiecewiseRecorder.h).
// 2. ms per frame of the mapper with each integrator on the same scene, and
//    with vtkPiecewiseRayCastFunction and the adaptive integrator.
// --colormap NAME gives the scene one of the colour maps of
// Module/Tools/PiecewiseColorMaps.h (ParaView's default, 256-node presets,
// ...) instead of its default transfer functions.
// Counters: "ns/segment" (per segment, all batches) and "ms/frame".
#include "PiecewiseColorMaps.h"
#include "PiecewiseRecorder.h"
#include "PiecewiseScene.h"

#include "vtkCamera.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseRayCastFunction.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridHomogeneousRayIntegrator.h"
#include "vtkUnstructuredGridLinearRayIntegrator.h"
#include "vtkUnstructuredGridPartialPreIntegration.h"
#include "vtkUnstructuredGridPreIntegration.h"
#include "vtkUnstructuredGridVolumeRayCastFunction.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <benchmark/benchmark.h>

#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct Scene
{
  vtkSmartPointer<vtkDataSet> Data;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkVolume> Volume;
  vtkSmartPointer<vtkUnstructuredGridVolumeRayCastMapper> Mapper;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<PiecewiseTools::vtkCallRecorder> Record;
  std::string Name;
};

Scene* TheScene = nullptr;

using Factory = std::function<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>()>;
template <typename T>
Factory Make()
{
  return [] { return vtkSmartPointer<T>::New(); };
}

void SetupScene(
  Scene& s, const std::string& file, const std::string& array, const std::string& map, int size)
{
  s.Property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkCamera> camera;
  double range[2] = { 0.0, 1.0 }; // the generated scene's
  if (file.empty())
  {
    vtkNew<vtkPiecewiseSceneSource> generated;
    generated->Update();
    s.Data = generated->GetOutput();
    s.Name = "generated";
    vtkPiecewiseSceneSource::ConfigureProperty(s.Property);
    camera->SetPosition(3, 2, 4);
    camera->SetViewAngle(30);
  }
  else
  {
    PiecewiseScene::Scene scene;
    std::string error;
    if (!PiecewiseScene::Load(file, array, nullptr, scene, error) ||
      !PiecewiseScene::DefaultView(scene, s.Property, camera))
    {
      std::cerr << "piecewise-bench-integrators: " << error << "\n";
      std::exit(2);
    }
    s.Data = scene.Data;
    s.Name = scene.Description;
    range[0] = scene.Range[0];
    range[1] = scene.Range[1];
    // VTK's ray-cast mapper (Bunyk) takes tetrahedra only.
    bool tets = true;
    for (vtkIdType c = 0; tets && c < s.Data->GetNumberOfCells(); ++c)
    {
      tets = s.Data->GetCellType(c) == VTK_TETRA;
    }
    if (!tets)
    {
      vtkNew<vtkDataSetTriangleFilter> tetra;
      tetra->SetInputData(s.Data);
      tetra->Update();
      s.Data = tetra->GetOutput();
    }
  }
  {
    std::string error;
    if (!PiecewiseColorMaps::Apply(map, range[0], range[1], s.Property, error))
    {
      std::cerr << "piecewise-bench-integrators: " << error << "\n";
      std::exit(2);
    }
    if (!map.empty())
    {
      s.Name += ", colour map " + map;
    }
  }
  s.Mapper = vtkSmartPointer<vtkUnstructuredGridVolumeRayCastMapper>::New();
  s.Mapper->SetInputData(s.Data);
  s.Volume = vtkSmartPointer<vtkVolume>::New();
  s.Volume->SetMapper(s.Mapper);
  s.Volume->SetProperty(s.Property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(s.Volume);
  renderer->SetActiveCamera(camera);
  renderer->ResetCameraClippingRange();
  s.Window = vtkSmartPointer<vtkRenderWindow>::New();
  s.Window->SetOffScreenRendering(1);
  s.Window->SetSize(size, size);
  s.Window->AddRenderer(renderer);
  // Recorded through the exact integrator: the mapper stops rays where the
  // real colour is opaque, and the replay carries colours within pixels.
  s.Record = vtkSmartPointer<PiecewiseTools::vtkCallRecorder>::New();
  s.Record->Inner = vtkSmartPointer<vtkPiecewiseLinearIntegrator>::New();
  s.Mapper->SetRayIntegrator(s.Record);
  s.Window->Render();
  s.Record->Finish();
}

void BM_Segments(benchmark::State& state, Factory make)
{
  Scene& s = *TheScene;
  auto integ = make();
  integ->Initialize(s.Volume, s.Data->GetPointData()->GetScalars());
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(s.Record->Replay(integ));
  }
  state.counters["ns/segment"] = benchmark::Counter(
    static_cast<double>(s.Record->NumberOfSegments()) * state.iterations(),
    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The cost of filling the arrays alone, included in every Segments/ figure.
void BM_Load(benchmark::State& state)
{
  Scene& s = *TheScene;
  for (auto _ : state)
  {
    for (size_t b = 0; b < s.Record->NumberOfCalls(); ++b)
    {
      s.Record->Load(b);
      benchmark::DoNotOptimize(s.Record->L->GetPointer(0));
    }
  }
  state.counters["ns/segment"] = benchmark::Counter(
    static_cast<double>(s.Record->NumberOfSegments()) * state.iterations(),
    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Frame(benchmark::State& state, Factory make)
{
  Scene& s = *TheScene;
  s.Mapper->SetRayIntegrator(make());
  s.Window->Render(); // tables, traversal structures
  for (auto _ : state)
  {
    s.Mapper->Modified();
    s.Window->Render();
  }
  s.Mapper->SetRayIntegrator(s.Record);
}

// The same frame with vtkPiecewiseRayCastFunction instead of VTK's Bunyk
// function (the mapper's default), Bunyk's restored after.
void BM_FrameFunction(benchmark::State& state, Factory make)
{
  Scene& s = *TheScene;
  vtkSmartPointer<vtkUnstructuredGridVolumeRayCastFunction> bunyk = s.Mapper->GetRayCastFunction();
  s.Mapper->SetRayCastFunction(vtkSmartPointer<vtkPiecewiseRayCastFunction>::New());
  BM_Frame(state, make);
  s.Mapper->SetRayCastFunction(bunyk);
}
} // namespace

int main(int argc, char** argv)
{
  std::string file, array, map;
  int size = 256;
  std::vector<char*> rest = { argv[0] };
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--scene") && i + 1 < argc)
    {
      file = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--array") && i + 1 < argc)
    {
      array = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--colormap") && i + 1 < argc)
    {
      map = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      size = std::atoi(argv[++i]);
    }
    else
    {
      rest.push_back(argv[i]);
    }
  }
  Scene scene;
  SetupScene(scene, file, array, map, size);
  TheScene = &scene;
  std::cout << "scene " << scene.Name << ": " << scene.Data->GetNumberOfCells() << " cells, "
            << size << "x" << size << ", " << scene.Record->NumberOfSegments() << " segments in "
            << scene.Record->NumberOfCalls() << " batches\n";

  // Every integrator of the registry at its defaults, then VTK's.
  std::vector<std::pair<std::string, Factory>> integrators;
  for (int i = 0; i < vtkPiecewiseRayIntegrator::GetNumberOfIntegratorNames(); ++i)
  {
    const std::string name = vtkPiecewiseRayIntegrator::GetIntegratorName(i);
    integrators.emplace_back("Piecewise" + name, [name] {
      vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> integrator;
      integrator.TakeReference(vtkPiecewiseRayIntegrator::NewByName(name.c_str()));
      return integrator;
    });
  }
  integrators.emplace_back("VTKHomogeneous", Make<vtkUnstructuredGridHomogeneousRayIntegrator>());
  integrators.emplace_back("VTKLinear", Make<vtkUnstructuredGridLinearRayIntegrator>());
  integrators.emplace_back(
    "VTKPartialPreIntegration", Make<vtkUnstructuredGridPartialPreIntegration>());
  integrators.emplace_back("VTKPreIntegration", Make<vtkUnstructuredGridPreIntegration>());
  benchmark::RegisterBenchmark("Segments/ArrayFillOnly", BM_Load)->Unit(benchmark::kMillisecond);
  for (const auto& e : integrators)
  {
    benchmark::RegisterBenchmark(("Segments/" + e.first).c_str(), BM_Segments, e.second)
      ->Unit(benchmark::kMillisecond);
  }
  for (const auto& e : integrators)
  {
    benchmark::RegisterBenchmark(("Frame/" + e.first).c_str(), BM_Frame, e.second)
      ->Unit(benchmark::kMillisecond)
      ->MinTime(0.5);
  }
  benchmark::RegisterBenchmark("Frame/PiecewiseFunction+PiecewiseAdaptive", BM_FrameFunction,
    Make<vtkPiecewiseAdaptiveIntegrator>())
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
