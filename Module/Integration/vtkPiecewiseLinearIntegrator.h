/**
 * @class   vtkPiecewiseLinearIntegrator
 * @brief   Exact integration of linear luminance and attenuation per piece.
 *
 * The closed form of Moreland and Angel (2004): with a = tau_f l and
 * b = tau_b l, C = L_f (1 - Psi) + L_b (Psi - zeta), zeta = exp(-(a+b)/2), and
 * Psi through erfcx (tau increasing) or Dawson's integral (decreasing), with a
 * power series for thin pieces and near-equal ends so that no branch loses
 * digits. Evaluated in double: relative error below 1e-12 per piece for
 * optical depths from 0 to 1e8 (vtkPiecewiseLinearKernel). Together with the
 * breakpoint split of vtkPiecewiseTransferFunction it is exact for VTK's
 * piecewise-linear transfer functions.
 *
 * Drop-in for vtkUnstructuredGridVolumeRayCastMapper::SetRayIntegrator and
 * vtkUnstructuredGridVolumeZSweepMapper::SetRayIntegrator.
 *
 * @sa vtkPiecewiseRayIntegrator vtkPiecewiseReferenceIntegrator
 */

#ifndef vtkPiecewiseLinearIntegrator_h
#define vtkPiecewiseLinearIntegrator_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkPiecewiseRayIntegrator.h"

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseLinearIntegrator : public vtkPiecewiseRayIntegrator
{
public:
  static vtkPiecewiseLinearIntegrator* New();
  vtkTypeMacro(vtkPiecewiseLinearIntegrator, vtkPiecewiseRayIntegrator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// KERNEL_LINEAR.
  int GetKernel() const override { return KERNEL_LINEAR; }

  void Integrate(vtkDoubleArray* intersectionLengths, vtkDataArray* nearIntersections,
    vtkDataArray* farIntersections, float color[4]) override;

protected:
  vtkPiecewiseLinearIntegrator();
  ~vtkPiecewiseLinearIntegrator() override;

private:
  vtkPiecewiseLinearIntegrator(const vtkPiecewiseLinearIntegrator&) = delete;
  void operator=(const vtkPiecewiseLinearIntegrator&) = delete;
};

#endif
