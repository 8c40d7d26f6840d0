/**
 * @file    PiecewiseTestSupport.cxx
 * @brief   The C++ tests' shared helpers (PiecewiseTestSupport.h).
 */
#include "PiecewiseTestSupport.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdlib>
#include <iostream>
#include <sstream>

namespace PiecewiseTest
{
namespace
{
int FailureCount = 0;
} // namespace

//------------------------------------------------------------------------------
void BaselineView(vtkRenderer* renderer)
{
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->GetActiveCamera()->Zoom(1.5);
  renderer->ResetCameraClippingRange();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkRenderWindow> BaselineWindow(vtkRenderer* renderer)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(200, 200);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  return window;
}

//------------------------------------------------------------------------------
bool Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    // The first failures say enough; a broken kernel must not flood the log.
    constexpr int shown = 20;
    if (FailureCount < shown)
    {
      std::cerr << "FAIL: " << what << "\n";
    }
    else if (FailureCount == shown)
    {
      std::cerr << "FAIL: (further failures counted, not shown)\n";
    }
    ++FailureCount;
  }
  return ok;
}

//------------------------------------------------------------------------------
int Failures()
{
  return FailureCount;
}

//------------------------------------------------------------------------------
std::string Num(double x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

//------------------------------------------------------------------------------
int Result()
{
  if (FailureCount)
  {
    std::cerr << FailureCount << " failure(s)\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

//------------------------------------------------------------------------------
std::string DataDirectory(int argc, char* argv[])
{
  if (const char* env = std::getenv("PIECEWISE_DATA_DIR"))
  {
    return env;
  }
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "--data-dir")
    {
      return argv[i + 1];
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::vector<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>> AllIntegrators()
{
  std::vector<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>> all;
  for (int i = 0; i < vtkPiecewiseRayIntegrator::GetNumberOfIntegratorNames(); ++i)
  {
    vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> integrator;
    integrator.TakeReference(
      vtkPiecewiseRayIntegrator::NewByName(vtkPiecewiseRayIntegrator::GetIntegratorName(i)));
    all.push_back(integrator);
  }
  return all;
}

//------------------------------------------------------------------------------
std::vector<float> FloatImage(vtkDataSet* data, vtkVolumeProperty* property, vtkCamera* camera,
  vtkUnstructuredGridVolumeRayIntegrator* integrator, int size)
{
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputData(data);
  filter->SetVolumeProperty(property);
  filter->SetCamera(camera);
  filter->SetImageSize(size, size);
  filter->SetRayIntegrator(integrator);
  filter->Update();
  auto* rgba = vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA"));
  return rgba ? std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues())
              : std::vector<float>();
}
} // namespace PiecewiseTest

namespace PiecewiseTest
{
vtkStandardNewMacro(ForwardingIntegrator);

//------------------------------------------------------------------------------
void ForwardingIntegrator::Initialize(vtkVolume* volume, vtkDataArray* scalars)
{
  this->Inner->Initialize(volume, scalars);
}

//------------------------------------------------------------------------------
void ForwardingIntegrator::Integrate(
  vtkDoubleArray* lengths, vtkDataArray* nearScalars, vtkDataArray* farScalars, float color[4])
{
  this->Segments += lengths->GetNumberOfTuples();
  this->Inner->Integrate(lengths, nearScalars, farScalars, color);
}
} // namespace PiecewiseTest
