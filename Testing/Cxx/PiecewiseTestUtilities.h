// Shared helpers of the C++ tests: a failure counter with messages and a
// counter of VTK events (errors and warnings are observed rather than
// printed, since ctest fails a test whose output has "ERROR: "; the class is
// PiecewiseScene::MessageCounter, the one the tools and the atlas use).
#ifndef PiecewiseTestUtilities_h
#define PiecewiseTestUtilities_h

#include "PiecewiseScene.h"
#include "vtkCamera.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseHomogeneousIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewisePartialPreIntegrator.h"
#include "vtkPiecewisePreIntegrator.h"
#include "vtkPiecewiseQuadratureIntegrator.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseReferenceIntegrator.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace PiecewiseTest
{
/// The view of the generated scene every baseline image uses: black
/// background, the camera reset, turned and zoomed.
inline void BaselineView(vtkRenderer* renderer)
{
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->GetActiveCamera()->Zoom(1.5);
  renderer->ResetCameraClippingRange();
}

/// The baseline images' window: 200 x 200, no multisampling.
inline vtkSmartPointer<vtkRenderWindow> BaselineWindow(vtkRenderer* renderer)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(200, 200);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  return window;
}

inline int& Failures()
{
  static int failures = 0;
  return failures;
}

/// Record a failure (with its message) when `ok` is false.
inline bool Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAIL: " << what << "\n";
    ++Failures();
  }
  return ok;
}

/// `x` as the stream prints it, for failure messages.
inline std::string Num(double x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

/// The test's exit code.
inline int Result()
{
  if (Failures())
  {
    std::cerr << Failures() << " failure(s)\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

/// The directory of the optional real datasets: $PIECEWISE_DATA_DIR, else the
/// value after --data-dir (ctest passes Testing/Data), else empty.
inline std::string DataDirectory(int argc, char* argv[])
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

/// One new instance of every Piecewise integrator, for tests that must cover
/// them all (vtkPiecewiseRayIntegrator's registry of names).
inline std::vector<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>> AllIntegrators()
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

/// The float RGBA values of `data` rendered by vtkPiecewiseRayCastImageFilter
/// (size x size, `camera`, `property`, `integrator`; a null `integrator` is
/// the filter's default, vtkPiecewiseLinearIntegrator); empty on failure.
inline std::vector<float> FloatImage(vtkDataSet* data, vtkVolumeProperty* property,
  vtkCamera* camera, vtkUnstructuredGridVolumeRayIntegrator* integrator, int size)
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

/// Counts the events it observes (vtkCommand::ErrorEvent, WarningEvent, ...)
/// and keeps the first message.
using EventCounter = PiecewiseScene::MessageCounter;
} // namespace PiecewiseTest

#endif
