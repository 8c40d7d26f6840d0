// Integrates one ray through the generated scene's transfer functions with
// Piecewise's exact linear integrator and checks alpha against the closed
// form: what an application does with an installed Piecewise.
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPiecewiseLinearIntegrator.h>
#include <vtkPiecewiseSceneSource.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cmath>
#include <iostream>

int main()
{
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);

  vtkNew<vtkDoubleArray> scalars; // the data's scalars, for Initialize
  scalars->InsertNextValue(0.5);
  vtkNew<vtkPiecewiseLinearIntegrator> integrator;
  integrator->Initialize(volume, scalars);

  // One segment of constant scalar 0.5 and length 0.1.
  vtkNew<vtkDoubleArray> lengths, nearScalars, farScalars;
  lengths->InsertNextValue(0.1);
  nearScalars->InsertNextValue(0.5);
  farScalars->InsertNextValue(0.5);
  float color[4] = { 0, 0, 0, 0 };
  integrator->Integrate(lengths, nearScalars, farScalars, color);

  const double tau =
    property->GetScalarOpacity()->GetValue(0.5) / property->GetScalarOpacityUnitDistance();
  const double expected = 1.0 - std::exp(-tau * 0.1);
  std::cout << "RGBA = " << color[0] << " " << color[1] << " " << color[2] << " " << color[3]
            << " (expected alpha " << expected << ")\n";
  return std::abs(color[3] - expected) < 1e-6 ? 0 : 1;
}
