/**
 * @class   vtkPiecewiseQuadratureIntegrator
 * @brief   Fixed-sample quadrature per segment: what a sampling renderer gets.
 *
 * Ignores the transfer function's nodes and samples each segment at
 * NumberOfSamples points, as sampling (GPU ray-marching) renderers do:
 * - MIDPOINT (default): the segment is cut into N equal slabs, each
 *   homogeneous at the value of its midpoint: alpha_i = 1 - exp(-tau_i l/N),
 *   C_i = L_i alpha_i, composited with under. Error O(l^2/N^2) where L and tau
 *   are smooth, O(1/N) per transfer-function node crossed (a node inside a
 *   slab is seen as a kink of unknown position); a feature narrower than
 *   l/N can be missed entirely.
 * - GAUSS_LEGENDRE: the emission integral l ∫ L tau exp(-T) du by the N-point
 *   Gauss-Legendre rule, the optical depth T at each node by the same rule on
 *   [0, u_i] (N^2 evaluations): spectrally accurate for smooth transfer
 *   functions, no better than the midpoint rule across nodes.
 * The transfer functions are evaluated through the same model as every other
 * integrator, so only the quadrature differs.
 *
 * @sa vtkPiecewiseLinearIntegrator vtkPiecewiseRayIntegrator
 */

#ifndef vtkPiecewiseQuadratureIntegrator_h
#define vtkPiecewiseQuadratureIntegrator_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkPiecewiseRayIntegrator.h"

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseQuadratureIntegrator
  : public vtkPiecewiseRayIntegrator
{
public:
  static vtkPiecewiseQuadratureIntegrator* New();
  vtkTypeMacro(vtkPiecewiseQuadratureIntegrator, vtkPiecewiseRayIntegrator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// KERNEL_LINEAR, standing in (the exact integral, which this integrator
  /// approximates within its bound).
  int GetKernel() const override { return KERNEL_LINEAR; }
  bool GetKernelIsOwn() const override { return false; }
  ///@}

  void Integrate(vtkDoubleArray* intersectionLengths, vtkDataArray* nearIntersections,
    vtkDataArray* farIntersections, float color[4]) override;

  enum
  {
    MIDPOINT = 0,
    GAUSS_LEGENDRE = 1
  };

  ///@{
  /**
   * Samples per segment. Default 4; 1 to 1024 (Gauss-Legendre: at most 32).
   */
  vtkSetClampMacro(NumberOfSamples, int, 1, 1024);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /**
   * Quadrature rule. Default MIDPOINT.
   */
  vtkSetClampMacro(Rule, int, MIDPOINT, GAUSS_LEGENDRE);
  vtkGetMacro(Rule, int);
  void SetRuleToMidpoint() { this->SetRule(MIDPOINT); }
  void SetRuleToGaussLegendre() { this->SetRule(GAUSS_LEGENDRE); }
  ///@}

protected:
  vtkPiecewiseQuadratureIntegrator();
  ~vtkPiecewiseQuadratureIntegrator() override;

  int NumberOfSamples;
  int Rule;

private:
  vtkPiecewiseQuadratureIntegrator(const vtkPiecewiseQuadratureIntegrator&) = delete;
  void operator=(const vtkPiecewiseQuadratureIntegrator&) = delete;
};

#endif
