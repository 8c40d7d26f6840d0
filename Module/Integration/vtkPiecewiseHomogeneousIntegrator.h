/**
 * @class   vtkPiecewiseHomogeneousIntegrator
 * @brief   Constant luminance and attenuation per piece, at the piece's averages.
 *
 * Each piece between transfer-function breakpoints is integrated as if tau
 * and L were constant: alpha = 1 - exp(-(tau_f + tau_b) l / 2) (exact for a
 * linear tau) and L the emission-weighted mean (L_f (2a+b) + L_b (a+2b)) / 3(a+b).
 * VTK's vtkUnstructuredGridHomogeneousRayIntegrator takes the near scalar
 * only; this one is exact to first order in the optical depth a + b and its
 * error is O((a+b)^2 |L_b - L_f|) per piece (Documentation/integrators.md).
 * The right choice for cell scalars, where it is exact.
 *
 * Drop-in for vtkUnstructuredGridVolumeRayCastMapper::SetRayIntegrator and
 * vtkUnstructuredGridVolumeZSweepMapper::SetRayIntegrator.
 *
 * @sa vtkPiecewiseRayIntegrator vtkPiecewiseReferenceIntegrator
 */

#ifndef vtkPiecewiseHomogeneousIntegrator_h
#define vtkPiecewiseHomogeneousIntegrator_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkPiecewiseRayIntegrator.h"

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseHomogeneousIntegrator : public vtkPiecewiseRayIntegrator
{
public:
  static vtkPiecewiseHomogeneousIntegrator* New();
  vtkTypeMacro(vtkPiecewiseHomogeneousIntegrator, vtkPiecewiseRayIntegrator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// KERNEL_HOMOGENEOUS.
  int GetKernel() const override { return KERNEL_HOMOGENEOUS; }

  void Integrate(vtkDoubleArray* intersectionLengths, vtkDataArray* nearIntersections,
    vtkDataArray* farIntersections, float color[4]) override;

protected:
  vtkPiecewiseHomogeneousIntegrator();
  ~vtkPiecewiseHomogeneousIntegrator() override;

private:
  vtkPiecewiseHomogeneousIntegrator(const vtkPiecewiseHomogeneousIntegrator&) = delete;
  void operator=(const vtkPiecewiseHomogeneousIntegrator&) = delete;
};

#endif
