// piecewise-demo: renders the generated default scene through VTK's
// vtkUnstructuredGridVolumeRayCastMapper with every available integrator
// (VTK's four built-ins and Piecewise's), writes one PNG per integrator and
// prints, per integrator, the render time and the image error against the
// most accurate integrator available.
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseHomogeneousIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridHomogeneousRayIntegrator.h"
#include "vtkUnstructuredGridLinearRayIntegrator.h"
#include "vtkUnstructuredGridPartialPreIntegration.h"
#include "vtkUnstructuredGridPreIntegration.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
struct Entry
{
  std::string Name;
  bool Vtk;
  std::function<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>()> Make;
};

template <typename T>
Entry Make(const char* name, bool vtk)
{
  return { name, vtk, [] { return vtkSmartPointer<T>::New(); } };
}

void Usage()
{
  std::cerr << "usage: piecewise-demo [--output DIR] [--size N] [--resolution R]\n";
}
} // namespace

int main(int argc, char* argv[])
{
  std::string output = "out";
  int size = 256, resolution = 16;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--output") && i + 1 < argc)
    {
      output = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      size = std::max(16, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--resolution") && i + 1 < argc)
    {
      resolution = std::max(1, std::atoi(argv[++i]));
    }
    else
    {
      Usage();
      return 2;
    }
  }
  mkdir(output.c_str(), 0755);

  // Most accurate first: it is the reference for the error column.
  std::vector<Entry> entries = {
    Make<vtkPiecewiseLinearIntegrator>("PiecewiseLinear", false),
    Make<vtkPiecewiseHomogeneousIntegrator>("PiecewiseHomogeneous", false),
    Make<vtkUnstructuredGridLinearRayIntegrator>("VTKLinear", true),
    Make<vtkUnstructuredGridPartialPreIntegration>("VTKPartialPreIntegration", true),
    Make<vtkUnstructuredGridPreIntegration>("VTKPreIntegration", true),
    Make<vtkUnstructuredGridHomogeneousRayIntegrator>("VTKHomogeneous", true),
  };

  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(resolution);
  scene->Update();
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  vtkNew<vtkUnstructuredGridVolumeRayCastMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->GetActiveCamera()->Zoom(1.5);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);

  std::cout << "Scene: generated (" << scene->GetOutput()->GetNumberOfCells() << " tetrahedra), "
            << size << "x" << size << " pixels, vtkUnstructuredGridVolumeRayCastMapper\n";
  std::cout << std::left << std::setw(26) << "integrator" << std::right << std::setw(12)
            << "time [ms]" << std::setw(14) << "RMS error" << std::setw(14) << "max error"
            << "   (error vs " << entries[0].Name << ", RGBA in [0,1])\n";

  std::vector<float> reference;
  for (const Entry& e : entries)
  {
    mapper->SetRayIntegrator(e.Make());
    window->Render(); // warm up: builds tables, traversal structures
    std::vector<double> times;
    for (int r = 0; r < 3; ++r)
    {
      mapper->Modified(); // force the mapper to cast the rays again
      const auto t0 = std::chrono::steady_clock::now();
      window->Render();
      times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    vtkNew<vtkFloatArray> pixels;
    window->GetRGBAPixelData(0, 0, size - 1, size - 1, 0, pixels);
    std::vector<float> img(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * size * size);
    if (reference.empty())
    {
      reference = img;
    }
    double sum = 0.0, worst = 0.0;
    for (size_t i = 0; i < img.size(); ++i)
    {
      const double d = std::abs(double(img[i]) - reference[i]);
      sum += d * d;
      worst = std::max(worst, d);
    }
    const double rms = std::sqrt(sum / img.size());

    vtkNew<vtkImageData> image;
    image->SetDimensions(size, size, 1);
    vtkNew<vtkUnsignedCharArray> rgba;
    window->GetRGBACharPixelData(0, 0, size - 1, size - 1, 0, rgba);
    rgba->SetName("RGBA");
    image->GetPointData()->SetScalars(rgba);
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    const std::string file = output + "/" + e.Name + ".png";
    writer->SetFileName(file.c_str());
    writer->Write();

    std::cout << std::left << std::setw(26) << e.Name << std::right << std::fixed
              << std::setprecision(1) << std::setw(12) << times[1] << std::scientific
              << std::setprecision(3) << std::setw(14) << rms << std::setw(14) << worst << "\n"
              << std::defaultfloat;
  }
  std::cout << "Images: " << output << "/<integrator>.png\n";
  return 0;
}
