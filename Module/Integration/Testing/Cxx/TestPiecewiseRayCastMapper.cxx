// Baseline images of the Piecewise integrators inside VTK's own
// vtkUnstructuredGridVolumeRayCastMapper on the generated scene. The
// integrator is chosen by the first argument after the test name (its class
// name); the baseline is TestPiecewiseRayCastMapper<Name>.png.
#include "PiecewiseTestSupport.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vtkPiecewiseRayIntegrator.h"

#include <cstring>
#include <iostream>
#include <cstdlib>

int TestPiecewiseRayCastMapper(int argc, char* argv[])
{
  const char* which = "Linear";
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--integrator") && i + 1 < argc)
    {
      which = argv[++i];
    }
  }
  vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> integrator;
  integrator.TakeReference(vtkPiecewiseRayIntegrator::NewByName(which));
  if (!integrator)
  {
    std::cerr << "unknown integrator " << which << "\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(10);
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  vtkNew<vtkUnstructuredGridVolumeRayCastMapper> mapper;
  mapper->SetInputConnection(scene->GetOutputPort());
  mapper->SetRayIntegrator(integrator);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  PiecewiseTest::BaselineView(renderer);
  vtkSmartPointer<vtkRenderWindow> window = PiecewiseTest::BaselineWindow(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();

  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
