// Every Piecewise integrator inside VTK's vtkUnstructuredGridVolumeZSweepMapper
// (which passes one-tuple double arrays) on the generated scene: the image
// must not be empty and must agree with the ray-cast mapper's image with the
// same integrator (both integrate the same segments up to rasterisation).
#include "PiecewiseTestSupport.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkUnstructuredGridVolumeZSweepMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>
#include <vector>
#include <cstdlib>

namespace
{
// One window for all renders: only the volume's mapper changes.
struct Viewer
{
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  Viewer(vtkVolumeProperty* property)
  {
    this->Volume->SetProperty(property);
    this->Renderer->AddVolume(this->Volume);
    this->Window->SetSize(120, 120);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
  }

  std::vector<double> Render(vtkUnstructuredGridVolumeMapper* mapper, vtkAlgorithm* scene)
  {
    mapper->SetInputConnection(scene->GetOutputPort());
    this->Volume->SetMapper(mapper);
    this->Renderer->ResetCamera();
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 1);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    this->Renderer->ResetCamera();
    camera->Azimuth(30);
    camera->Elevation(20);
    camera->Zoom(1.5);
    this->Renderer->ResetCameraClippingRange();
    this->Window->Render();
    vtkNew<vtkUnsignedCharArray> pixels;
    this->Window->GetRGBACharPixelData(0, 0, 119, 119, 0, pixels);
    std::vector<double> out(pixels->GetNumberOfValues());
    for (vtkIdType i = 0; i < pixels->GetNumberOfValues(); ++i)
    {
      out[i] = pixels->GetValue(i) / 255.0;
    }
    return out;
  }
};
} // namespace

int TestPiecewiseZSweepMapper(int, char*[])
{
  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(8);
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  const auto integrators = PiecewiseTest::AllIntegrators();
  Viewer viewer(property);
  for (auto& integ : integrators)
  {
    vtkNew<vtkUnstructuredGridVolumeZSweepMapper> zsweep;
    zsweep->SetRayIntegrator(integ);
    const auto z = viewer.Render(zsweep, scene);
    vtkNew<vtkUnstructuredGridVolumeRayCastMapper> raycast;
    raycast->SetRayIntegrator(integ);
    const auto r = viewer.Render(raycast, scene);
    double sumZ = 0.0, diff = 0.0;
    for (size_t i = 0; i < z.size(); ++i)
    {
      if (i % 4 != 3) // colour channels; the window's alpha is not the volume's
      {
        sumZ += z[i];
        diff += std::abs(z[i] - r[i]);
      }
    }
    const double n = 3.0 * z.size() / 4.0;
    std::cout << integ->GetClassName() << ": ZSweep mean " << sumZ / n
              << ", mean |ZSweep - ray cast| " << diff / n << "\n";
    // Rasterisation differs (ZSweep samples cell faces per pixel, Bunyk
    // walks faces): a few 8-bit levels on average, not a different image.
    if (!(sumZ / n > 0.02) || !(diff / n < 0.02))
    {
      PiecewiseTest::Fail() << integ->GetClassName() << " in ZSweep";
    }
  }
  return PiecewiseTest::Result();
}
