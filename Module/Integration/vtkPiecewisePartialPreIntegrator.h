/**
 * @class   vtkPiecewisePartialPreIntegrator
 * @brief   Linear pieces integrated through a pre-computed Psi table.
 *
 * Partial pre-integration (Moreland & Angel 2004): the colour of a linear
 * piece is C = L_f (1 - Psi) + L_b (Psi - zeta) with alpha = 1 - zeta exact,
 * and only Psi, a function of the two optical depths a = tau_f l and
 * b = tau_b l, comes from a table that does not depend on the transfer
 * function. Two changes make the table accurate where VTK's is not:
 * - it stores the back weight as a fraction of alpha,
 *   beta = (Psi - zeta) / (1 - zeta) in [0, 2/3], so thin pieces keep all
 *   their digits (Psi - zeta itself cancels catastrophically);
 * - its axes are w = 1 - sqrt(1 - gamma), gamma = t / (1 + t) for the mean
 *   optical depth t = (a + b) / 2 (the gamma = tau l / (1 + tau l) mapping of
 *   Moreland and Angel, applied to the piece's mean and straightened: beta
 *   behaves like sqrt(1 - gamma) as gamma -> 1 when the front is clear, which
 *   is linear in w), and q = sqrt(a / (a + b)), the ends' share. beta is smooth
 *   on [0,1]^2, with the exact limits beta(0, q) = (2 - q^2) / 3 and
 *   beta(1, q) = 0, so any tau l from 0 to infinity maps inside the table.
 *   (On the (gamma_f, gamma_b) axes beta is discontinuous at the origin,
 *   where most pieces of a real render lie.)
 * Lookups interpolate bilinearly. The table is filled once per resolution
 * by the exact kernel (vtkPiecewiseLinearKernel), shared by all instances,
 * built under a lock, read-only afterwards.
 *
 * Error bound: the bilinear interpolation error of beta, h^2/8 times its
 * second derivatives (h the cell size), times alpha |L_b - L_f|; at the
 * default 512 x 128 table the maximum |beta error| over every cell
 * (MeasureTableError) is 1.8e-5 for mean optical depths up to 1e4 and
 * 1.7e-4 over all depths (the last cells, t > 1e5, where alpha is 1 to
 * double precision). Cost: one alpha (a polynomial for thin pieces, expm1
 * above: vtkPiecewiseLinearKernel::Alpha), two sqrt and four table reads per
 * piece.
 *
 * @sa vtkPiecewiseLinearIntegrator vtkPiecewiseRayIntegrator
 */

#ifndef vtkPiecewisePartialPreIntegrator_h
#define vtkPiecewisePartialPreIntegrator_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkPiecewiseRayIntegrator.h"

#include <memory> // For the shared table
#include <vector> // For the shared table

class PIECEWISEINTEGRATION_EXPORT vtkPiecewisePartialPreIntegrator
  : public vtkPiecewiseRayIntegrator
{
public:
  static vtkPiecewisePartialPreIntegrator* New();
  vtkTypeMacro(vtkPiecewisePartialPreIntegrator, vtkPiecewiseRayIntegrator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// KERNEL_PSI_TABLE.
  int GetKernel() const override { return KERNEL_PSI_TABLE; }
#ifndef __VTK_WRAP__
  /// Adds the shared table in use.
  void Describe(vtkPiecewiseIntegratorDescription& description) const override;
#endif

  void Integrate(vtkDoubleArray* intersectionLengths, vtkDataArray* nearIntersections,
    vtkDataArray* farIntersections, float color[4]) override;

  ///@{
  /**
   * Table resolution: samples along w (mean optical depth) and along q
   * (the ends' share). Default 512 x 128; each at least 2, at most 8192.
   */
  vtkSetVector2Macro(TableSize, int);
  vtkGetVector2Macro(TableSize, int);
  ///@}

  ///@{
  /**
   * Choose the table from the scene instead: when positive, Initialize()
   * takes the smallest table (from 16 x 8, doubling the axis whose error
   * dominates, at most 2048 x 512: 4 MiB, 4.1e-5 over all depths, the whole
   * ladder 0.5 s the first time in a process) whose measured beta error over the
   * optical depths the scene can produce (tau_max times the longest cell
   * chord of the mapper's input; all of them without a mapper) is at most
   * TableTolerance / L_max. Since sum_i T_i alpha_i <= 1 along a ray, every
   * pixel's colour then errs by at most TableTolerance (alpha is exact).
   * Absolute, in final colour units; default 0 (off: TableSize is used).
   */
  vtkSetClampMacro(TableTolerance, double, 0.0, 1.0);
  vtkGetMacro(TableTolerance, double);
  ///@}

  /// The resolution of the table in use (0 x 0 before Initialize).
  vtkGetVector2Macro(TableInUse, int);

  /**
   * Largest |beta error| of the table in use over the scene's optical depths,
   * measured at Initialize() at every cell's centre and edge midpoints.
   */
  vtkGetMacro(TableError, double);

  /**
   * The largest |beta error| of a (ng x nr) table over mean optical depths
   * up to maxMeanDepth (HUGE_VAL: all), at every cell's centre and edge
   * midpoints, where bilinear interpolation of a smooth function errs most.
   */
  static double MeasureTableError(int ng, int nr, double maxMeanDepth);

  /**
   * The smallest table, as TableTolerance chooses it, whose error over mean
   * optical depths up to maxMeanDepth is at most betaTolerance, no larger
   * than maximumG x maximumR (the largest when none is accurate enough);
   * writes its resolution to size and returns its measured error.
   */
  static double ChooseTableSize(double betaTolerance, double maxMeanDepth, int size[2],
    int maximumG = 2048, int maximumR = 512);

#ifndef __VTK_WRAP__
  /// The process-wide table of the given resolution (built on first use).
  static std::shared_ptr<const std::vector<float>> GetSharedTable(int ng, int nr);
#endif

  /// Bytes held by the table in use (0 before Initialize).
  size_t GetTableMemory() const;

  /**
   * The table's back-weight fraction beta at optical depths a, b (for
   * tests): wBack = alpha * beta.
   */
  double LookupBeta(double a, double b) const;

protected:
  vtkPiecewisePartialPreIntegrator();
  ~vtkPiecewisePartialPreIntegrator() override;

  bool InitializeKernel(vtkVolume* volume, bool modelChanged) override;

  int TableSize[2];
  double TableTolerance;
  std::shared_ptr<const std::vector<float>> Table;
  int TableInUse[2];
  double TableError;

private:
  vtkPiecewisePartialPreIntegrator(const vtkPiecewisePartialPreIntegrator&) = delete;
  void operator=(const vtkPiecewisePartialPreIntegrator&) = delete;
};

#endif
