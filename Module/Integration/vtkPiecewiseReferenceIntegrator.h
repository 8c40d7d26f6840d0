/**
 * @class   vtkPiecewiseReferenceIntegrator
 * @brief   Error-controlled ground truth: adaptive quadrature in long double.
 *
 * The integrator tests and charts measure everything else against. It splits
 * segments into linear pieces like the others, but with the transfer-function
 * model built to a tighter tolerance (ModelTolerance, default 1e-9, instead of
 * TransferFunctionTolerance), and integrates each piece's two weights
 * w_f = ∫(1-u)(a+du)e^{-T(u)}du and w_b = ∫u(a+du)e^{-T(u)}du by adaptive
 * Gauss-Legendre quadrature (16 against 8 points per interval) in long double,
 * or, for thin pieces (optical depth up to 0.5), by their power series
 * summed term by term in long double until a term is below the tolerance.
 * The interval is first cut where the optical depth T(u) reaches 2^k, so the
 * sharply peaked integrands of thick pieces are resolved; beyond T = 90 the
 * remaining contribution (< e^-90) is dropped. Nothing is shared with the
 * closed form of vtkPiecewiseLinearIntegrator, so the two check each other.
 *
 * Error bound per piece: relative Tolerance (default 1e-12) on each weight,
 * plus the model tolerance against VTK's own evaluation of non-linear
 * transfer functions (zero for piecewise-linear RGB functions). Cost: about
 * a hundred times the linear integrator; meant for tests and charts.
 *
 * @sa vtkPiecewiseLinearIntegrator vtkPiecewiseRayIntegrator
 */

#ifndef vtkPiecewiseReferenceIntegrator_h
#define vtkPiecewiseReferenceIntegrator_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkPiecewiseRayIntegrator.h"

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseReferenceIntegrator
  : public vtkPiecewiseRayIntegrator
{
public:
  static vtkPiecewiseReferenceIntegrator* New();
  vtkTypeMacro(vtkPiecewiseReferenceIntegrator, vtkPiecewiseRayIntegrator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// KERNEL_LINEAR, standing in (the exact integral, which this integrator
  /// approximates within its bound).
  int GetKernel() const override { return KERNEL_LINEAR; }
  bool GetKernelIsOwn() const override { return false; }
  ///@}

  void Integrate(vtkDoubleArray* intersectionLengths, vtkDataArray* nearIntersections,
    vtkDataArray* farIntersections, float color[4]) override;

  ///@{
  /**
   * Relative tolerance of the adaptive quadrature of each piece's weights.
   * Default 1e-12; between 1e-18 and 1e-3.
   */
  vtkSetClampMacro(Tolerance, double, 1e-18, 1e-3);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * Tolerance of the piecewise-linear transfer-function model (see
   * vtkPiecewiseRayIntegrator::TransferFunctionTolerance, which this
   * integrator uses only when it is smaller). Default 1e-9.
   */
  vtkSetClampMacro(ModelTolerance, double, 1e-12, 1.0);
  vtkGetMacro(ModelTolerance, double);
  ///@}

  /**
   * The weights of one piece with optical depths a = tau_f l and b = tau_b l
   * (for tests): returns alpha, sets wFront and wBack.
   */
  static double Weights(double a, double b, double tolerance, double& wFront, double& wBack);

protected:
  vtkPiecewiseReferenceIntegrator();
  ~vtkPiecewiseReferenceIntegrator() override;

  double GetBuildTolerance() override;

  double Tolerance;
  double ModelTolerance;

private:
  vtkPiecewiseReferenceIntegrator(const vtkPiecewiseReferenceIntegrator&) = delete;
  void operator=(const vtkPiecewiseReferenceIntegrator&) = delete;
};

#endif
