/**
 * @class   vtkPiecewiseAdaptiveIntegrator
 * @brief   No more model than a piece needs: the cheapest kernel within a
 *          pixel-error budget.
 *
 * Tolerance is absolute, in final colour units (default 1/1024, a quarter of
 * an 8-bit step). The budget is split so that the error of every pixel stays
 * below it (Documentation/adaptive.md derives the bounds):
 * - the ray's tail is dropped once T * max(1, L_max) < Tolerance / 4, T the
 *   transmittance left (what is behind can change the pixel by at most that);
 * - each piece i may err by T_i delta_i <= (3 Tolerance / 8) alpha_i sqrt(T_i);
 *   since sum_i alpha_i sqrt(T_i) <= 2 for any ray, all pieces together stay
 *   below 3 Tolerance / 4, while pieces behind much opacity (small T_i) get a
 *   looser bound;
 * - two thirds of that per-piece budget go to a simplified transfer-function
 *   model (breakpoints removed while L stays within Tolerance / 8 and tau
 *   within a relative Tolerance / (8 L_max): the piece error is then at most
 *   alpha Tolerance / 4), the rest, (Tolerance / 8) alpha sqrt(T), to the
 *   kernel, the cheapest that fits (a piece of one colour is L alpha, with
 *   no kernel error at all):
 *   the thin-piece expansion (vtkPiecewiseKernels::Thin, the homogeneous
 *   kernel plus its first-order correction) where its bound
 *   K s^2 alpha |L_b - L_f| (K = 1e-3, s = a + b <= 2 the piece's optical
 *   depth) fits, i.e. 12 K s^2 |L_b - L_f| sqrt(T) <= Tolerance, with
 *   alpha from its series and no exponential (vtkPiecewiseKernels::ThinSeries,
 *   alpha low by at most t^5/120, t = s/2 <= 1/4) where also
 *   (t^4 max(1, L_max))^2 T <= 6.25 Tolerance^2; else the Psi table of vtkPiecewisePartialPreIntegrator (bound
 *   e alpha |L_b - L_f|, e its measured |beta error|) where
 *   12 e |L_b - L_f| sqrt(T) <= Tolerance; else the exact linear kernel.
 *   The table is the smallest with e <= Tolerance / (12 L_max) over the
 *   scene's optical depths, so the exact kernel is needed only where no
 *   table up to 512 x 128 is that accurate over them;
 * - a segment crossing two or more breakpoints is first tried whole, from the
 *   simplified model's integrals (vtkPiecewiseKernels::Whole, error at most
 *   dl D^3 / 20 per channel for optical depth D <= 1 and colour change dl):
 *   taken where (dl D^3 / 20) sqrt(T) <= Tolerance alpha / 16 and the
 *   integrals' rounding is within Tolerance alpha / (48 sqrt T), else walked
 *   piece by piece as above; its cost does not grow with the breakpoints
 *   it crosses (discretized maps, dense presets);
 * - transparent pieces are skipped without work (the shared core does that).
 * Multi-component layouts use the full model with the same kernel choice.
 *
 * @sa vtkPiecewiseLinearIntegrator vtkPiecewiseHomogeneousIntegrator
 */

#ifndef vtkPiecewiseAdaptiveIntegrator_h
#define vtkPiecewiseAdaptiveIntegrator_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkPiecewiseRayIntegrator.h"

#include <cstddef> // For size_t
#include <memory>  // For the shared table
#include <vector>  // For the shared table

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseAdaptiveIntegrator : public vtkPiecewiseRayIntegrator
{
public:
  static vtkPiecewiseAdaptiveIntegrator* New();
  vtkTypeMacro(vtkPiecewiseAdaptiveIntegrator, vtkPiecewiseRayIntegrator);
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
   * Largest error allowed in any pixel, in final (premultiplied, linear)
   * colour and alpha units. Default 1/1024; between 1e-9 and 1.
   */
  vtkSetClampMacro(Tolerance, double, 1e-9, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /// The base class's pixel tolerance is this Tolerance.
  bool AcceptsPixelTolerance() const override { return true; }
  void SetPixelTolerance(double tolerance) override { this->SetTolerance(tolerance); }
  ///@}

  /// 1 - Tolerance / (4 max(1, L_max)): behind that the rest of the ray
  /// changes no pixel by more than Tolerance / 4, and Integrate() drops it.
  double GetStopAlpha() const override;

  /// Clear in the built model and in the simplified one Integrate() reads
  /// (simplification keeps the edges of transparent ranges).
  bool IsClear(double lo, double hi) const override;

  /// Breakpoints of the simplified model in use (single component), for reports.
  int GetNumberOfSimplifiedBreakpoints() const { return this->Coarse.GetNumberOfBreakpoints(); }

  /**
   * The Psi table in use, chosen at Initialize() from the tolerance and the
   * scene (vtkPiecewisePartialPreIntegrator::ChooseTableSize with a beta
   * tolerance of Tolerance / (12 L_max) over the optical depths the scene can
   * produce): its resolution, its measured |beta error| (which the kernel
   * choice uses) and its memory in bytes.
   */
  vtkGetVector2Macro(TableSize, int);
  vtkGetMacro(TableError, double);
  size_t GetTableMemory() const;

protected:
  vtkPiecewiseAdaptiveIntegrator();
  ~vtkPiecewiseAdaptiveIntegrator() override;

  bool InitializeKernel(vtkVolume* volume, bool modelChanged) override;

  double Tolerance;
  vtkPiecewiseTransferFunction Coarse;
  // The partial pre-integration table chosen for the tolerance, shared.
  std::shared_ptr<const std::vector<float>> Table;
  int TableSize[2] = { 0, 0 };
  double TableError = 0.0;
  double TableDepth = -1.0;    // the optical depth range it was chosen for
  double TableTolerance = 0.0; // the Tolerance it was chosen for
  double MaximumLuminance;
  double CoarseTolerance; // the Tolerance Coarse was built for

private:
  vtkPiecewiseAdaptiveIntegrator(const vtkPiecewiseAdaptiveIntegrator&) = delete;
  void operator=(const vtkPiecewiseAdaptiveIntegrator&) = delete;
};

#endif
