/**
 * @class   vtkPiecewisePreIntegrator
 * @brief   Full pre-integration: whole segments by table lookup over
 *          (front scalar, back scalar, log length).
 *
 * Model. For one-component data a segment of length l whose scalar runs
 * linearly from s_f (eye side) to s_b has an exact emission-absorption
 * integral that depends on (s_f, s_b, l) only. Two tables hold it:
 * - T(s_f, s_b), 2-D: the segment's mean attenuation,
 *   T = (1/(s_b - s_f)) integral tau(s) ds (tau(s_f) when s_f == s_b). It does
 *   not depend on l, so alpha = 1 - exp(-T l) is exact up to the scalar
 *   interpolation, whatever the length;
 * - R(s_f, s_b, l), 3-D: the premultiplied colour per unit opacity, C / alpha,
 *   three channels. It varies smoothly in log l (from the tau-weighted mean
 *   of L for thin segments to the front colour for opaque ones), so the
 *   length axis is logarithmic: LengthResolution samples from
 *   MaximumLength * 1e-4 to MaximumLength.
 * The tables are filled with the exact kernel (vtkPiecewiseKernels::Linear)
 * over the model's pieces, so within their resolution they honour every
 * colour and opacity node: each grid cell [s_m, s_m+1] is integrated exactly
 * over its pieces, and a segment spanning w cells is the chain of w cells of
 * length l / w, composited with a sliding window (O(N^2 K) kernel calls
 * whatever the number of breakpoints). A lookup is bilinear in (s_f, s_b)
 * for T and tau-weighted bilinear for R (corner weights w_c T_c / sum w T: a
 * convex combination, so the colour stays within the corners' colours, is
 * never negative, and transparent corners, whose C / alpha is undefined,
 * drop out), and linear in log l for R.
 *
 * The scalar axis is uniform over the model's breakpoint range
 * [GetMinimumScalar(), GetMaximumScalar()] with ScalarResolution samples (a
 * range of zero width, a single breakpoint, is widened to +-0.5 around it).
 * Outside that range the model is constant, so a segment is split where it
 * leaves the range and its outside parts are integrated exactly as constant
 * pieces; only the inside part is looked up. Constant segments (s_f == s_b,
 * cell scalars) are integrated exactly, which is cheaper than a lookup.
 * Segments shorter than the first length sample use that sample's C / alpha
 * (C / alpha converges as l -> 0, unlike VTK's
 * vtkUnstructuredGridPreIntegration, whose linear length axis drops segments
 * shorter than about its maximum length / 510); segments longer than
 * MaximumLength are cut into ceil(l / MaximumLength) equal sub-segments
 * composited with *under* (beyond 64 of them the exact path is cheaper and is
 * used instead). So the maximum length affects speed and the length
 * sampling, never whether a segment is handled.
 *
 * Error sources, relative to the exact vtkPiecewiseLinearIntegrator:
 * - scalar interpolation, second order in the grid spacing
 *   h = (smax - smin) / (ScalarResolution - 1) where the transfer functions
 *   vary on scales larger than h: about h^2/8 |d2 T| with
 *   |d2 T| ~ |tau'| / |s_b - s_f|, largest at the steep flanks of narrow
 *   features. Features narrower than h are smeared over the neighbouring
 *   cells (their peak is lost for segments that end near them); an
 *   infinite-like tau (opacity 1 under the per-unit-distance model) makes
 *   segments ending within one cell of it opaque;
 * - length interpolation, linear in log l with step
 *   ln(1e4) / (LengthResolution - 1) (0.30 at the default 32), second order:
 *   a floor near 3e-5 RMS at the default;
 * - float storage (relative 6e-8).
 * For the test's transfer function (eleven breakpoints, an opacity spike
 * 0.02 wide over a range of 1, random segments of optical depth up to 8)
 * the RMS RGBA error is 8e-5 at the default resolution (max 3e-3) and
 * 1.2e-3 at 64 (max 5e-2): 15x, as second order predicts above the length
 * floor. TestPiecewisePreIntegrator.cxx derives and asserts 3e-4.
 *
 * Memory (GetTableMemory()): N^2 floats for T and 3 N^2 K floats for R, with
 * N = ScalarResolution and K = LengthResolution: 4 N^2 (1 + 3 K) bytes, at the
 * defaults 256 and 32 4 * 65536 * 97 = 25,427,968 bytes (24.25 MiB), about
 * 40 % of VTK's 128 x 128 x 256 RGBA table. Build time is proportional to
 * N^2 K (about 0.3 s at the defaults).
 *
 * When to choose it: single-component point scalars rendered many times with
 * one transfer function (the tables are rebuilt only when the model, the
 * resolutions or the maximum length change) whose segments cross many
 * transfer-function breakpoints: a lookup costs the same whatever the number
 * of breakpoints, the exact kernel one evaluation per piece. When exactness
 * matters, when segments rarely cross a breakpoint (the exact path is then
 * as fast), or when the transfer function has features narrower than the
 * grid spacing, use vtkPiecewiseLinearIntegrator.
 *
 * Other layouts (independent or dependent components) and segments with more
 * than one component are integrated exactly instead (the model's pieces and
 * vtkPiecewiseKernels::Linear); no table is built for them.
 *
 * Initialize() builds the tables on the main thread and fires StartEvent,
 * ProgressEvent (call data: a double in [0, 1], ScalarResolution times, once
 * per scalar-axis offset |j - i| filled, ending with 1.0) and EndEvent.
 * Integrate() only reads them, so one instance serves all mapper threads.
 *
 * @sa vtkPiecewiseRayIntegrator vtkPiecewiseLinearIntegrator
 */

#ifndef vtkPiecewisePreIntegrator_h
#define vtkPiecewisePreIntegrator_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkPiecewiseRayIntegrator.h"

#include <cstddef> // For size_t
#include <vector>  // For the tables

class PIECEWISEINTEGRATION_EXPORT vtkPiecewisePreIntegrator : public vtkPiecewiseRayIntegrator
{
public:
  static vtkPiecewisePreIntegrator* New();
  vtkTypeMacro(vtkPiecewisePreIntegrator, vtkPiecewiseRayIntegrator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// KERNEL_PRE_INTEGRATION.
  int GetKernel() const override { return KERNEL_PRE_INTEGRATION; }

  /// False where the tables are used: their interpolation near the edge of
  /// a transparent range need not give exactly nothing.
  bool IsClear(double lo, double hi) const override
  {
    return !this->HasTables && this->Superclass::IsClear(lo, hi);
  }
#ifndef __VTK_WRAP__
  /**
   * Adds the tables and the longest segment they serve; KERNEL_LINEAR when
   * the tables do not serve every segment of this input (no tables for its
   * layout, or cells that a TableTolerance left to the exact path).
   */
  void Describe(vtkPiecewiseIntegratorDescription& description) const override;
#endif

  ///@{
  /**
   * Number of samples of each scalar axis (front and back), uniform over the
   * model's breakpoint range. Default 256.
   */
  vtkSetClampMacro(ScalarResolution, int, 2, 2048);
  vtkGetMacro(ScalarResolution, int);
  ///@}

  ///@{
  /**
   * Number of samples of the logarithmic length axis, from
   * MaximumLength * 1e-4 to MaximumLength. Default 32.
   */
  vtkSetClampMacro(LengthResolution, int, 2, 1024);
  vtkGetMacro(LengthResolution, int);
  ///@}

  ///@{
  /**
   * Longest segment looked up in one piece; longer ones are cut into equal
   * sub-segments. Default 0: automatic, the largest cell's bounding-box
   * diagonal of the mapper's vtkDataSet input (cached on the data set's
   * MTime), else 4 x the property's ScalarOpacityUnitDistance.
   */
  vtkSetClampMacro(MaximumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumLength, double);
  ///@}

  ///@{
  /**
   * Pixel tolerance (absolute, in final colour and alpha units) from which
   * Initialize() chooses the resolutions. Default 0: ScalarResolution and
   * LengthResolution are used as set and every segment inside the scalar
   * range is looked up.
   *
   * When > 0, each grid cell (i, j) of the scalar square is measured against
   * the exact kernel at its centre, edge midpoints and the transfer
   * function's breakpoints inside it, at every length sample, between length
   * samples and below the first: a lookup must err by at most
   * TableTolerance / 2 relative to the segment's opacity (colour channel
   * error + L_max * alpha error, and alpha error, both over alpha), which
   * keeps every pixel within TableTolerance (sum_i T_i alpha_i <= 1;
   * Documentation/adaptive.md derives it). Segments whose scalars fall in a
   * cell that fails are integrated exactly instead (features of the
   * transfer function narrower than the grid, transparent boundaries). The
   * resolutions start at 16 x 4 and double, the scalar or the length axis by
   * which one fails more, until at most MaximumExactShare of the scene's
   * segments (random chords of up to 1024 of the mapper input's cells, else
   * uniform over the table) fall in exact cells, up to ScalarResolution x
   * LengthResolution, within the MeasurementBudget.
   * The chosen tables are reported by GetTableScalarResolution(),
   * GetTableLengthResolution(), GetTableMemory(), GetTableError() and
   * GetExactShare().
   */
  vtkSetClampMacro(TableTolerance, double, 0.0, 1.0);
  vtkGetMacro(TableTolerance, double);
  ///@}

  ///@{
  /**
   * Under a TableTolerance: the share of the scene's segments that may be
   * integrated exactly before the resolutions are doubled (memory against
   * speed: an exact segment costs one kernel call per piece instead of one
   * lookup). Default 0.05.
   */
  vtkSetClampMacro(MaximumExactShare, double, 0.0, 1.0);
  vtkGetMacro(MaximumExactShare, double);
  ///@}

  ///@{
  /**
   * Under a TableTolerance: the most exact piece integrations (one kernel
   * call each) the measurement of the cells may spend over all the
   * resolutions it tries. Before a resolution is measured, its work is
   * bounded by 2 K sum over measured cells of (samples of row i) (samples
   * of column j) (1 + breakpoints in intervals i..j), and that bound must
   * fit in what the work done so far leaves. Measuring every breakpoint of a
   * dense transfer function in every cell would otherwise cost without
   * bound (a 625-breakpoint function took 8 s at 16^2 x 4, a 256-node map
   * 55 s up to 256^2 x 32). Within the budget, a cell whose row or column
   * interval holds more breakpoints than can be afforded is not measured
   * but integrated exactly (the bound holds: only measured cells are looked
   * up), and a finer resolution is taken only if the remaining budget
   * measures it whole. Default 2^27: at most 2 to 19 s on this project's
   * two-core machine (15 to 140 ns a unit: the low end when many pieces are
   * constant or transparent and failing cells stop early, the high end when
   * every piece takes the linear kernel's full path, a smooth 256-node map).
   * Documentation/adaptive.md has the figures.
   */
  vtkSetClampMacro(MeasurementBudget, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MeasurementBudget, double);
  ///@}

  /**
   * Under a TableTolerance: the measurement's work done (exact piece
   * integrations) over all the resolutions tried, at most
   * MeasurementBudget. 0 otherwise.
   */
  double GetMeasurementWork() const { return this->MeasurementWork; }

  /**
   * Under a TableTolerance: true when the budget left cells unmeasured (and
   * so exact) or stopped the resolutions from doubling.
   */
  bool GetMeasurementLimited() const
  {
    return this->MeasurementLimited;
  }

  /**
   * Under a TableTolerance: the largest measured relative error of the cells
   * that are looked up (at most TableTolerance / 2). 0 otherwise.
   */
  double GetTableError() const { return this->TableError; }

  /**
   * Under a TableTolerance: the share of the scene's probe segments that fall
   * in cells integrated exactly. 0 otherwise.
   */
  double GetExactShare() const { return this->ExactShare; }

  /// Number of scalar-grid cells integrated exactly (0 without a
  /// TableTolerance).
  vtkIdType GetNumberOfExactCells() const { return this->NumberOfExactCells; }

  ///@{
  /// Resolutions of the current tables (0 when none is built).
  int GetTableScalarResolution() const { return this->HasTables ? this->TableScalarResolution : 0; }
  int GetTableLengthResolution() const { return this->HasTables ? this->TableLengthResolution : 0; }
  ///@}

  /// The maximum length of the current tables (0 before they are built).
  double GetEffectiveMaximumLength() const { return this->TableMaximumLength; }

  /// The scalar range of the current tables' axes.
  void GetTableScalarRange(double range[2]) const
  {
    range[0] = this->TableMinimumScalar;
    range[1] = this->TableMaximumScalar;
  }

#ifndef __VTK_WRAP__
  ///@{
  /**
   * Read-only view of the built tables, for GPU mappers (valid after
   * Initialize(); empty, and resolutions 0, when no table is built): the mean
   * attenuation T at [i * N + j] and C / alpha at [((i * N + j) * K + k) * 3 +
   * c], i front, j back, k length, with N = GetTableScalarResolution() and K =
   * GetTableLengthResolution(); the length axis is z = (ln l -
   * GetTableLogMinimumLength()) * GetTableLogLengthScale(). Under a
   * TableTolerance, GetExactCells() flags (non-zero) the cells [i, i+1] x [j,
   * j+1] at [i * (N - 1) + j] that the CPU path integrates exactly; it is empty
   * otherwise.
   */
  const std::vector<float>& GetMeanTauTable() const { return this->MeanTau; }
  const std::vector<float>& GetColorPerOpacityTable() const { return this->ColorPerOpacity; }
  const std::vector<unsigned char>& GetExactCells() const { return this->ExactCells; }
  double GetTableLogMinimumLength() const { return this->LogMinimumLength; }
  double GetTableLogLengthScale() const { return this->LogLengthScale; }
  ///@}
#endif

  /**
   * Bytes held by the tables: 4 N^2 (1 + 3 K) for N = ScalarResolution and
   * K = LengthResolution once built (25,427,968 at the defaults), plus
   * (N - 1)^2 bytes of exact-cell flags under a TableTolerance, 0 when no
   * table is built (before Initialize, after a failed one, multi-component
   * data).
   */
  size_t GetTableMemory() const;

  /// As the base class; also releases the tables when the integrator ends up
  /// invalid.
  void Initialize(vtkVolume* volume, vtkDataArray* scalars) override;

  void Integrate(vtkDoubleArray* intersectionLengths, vtkDataArray* nearIntersections,
    vtkDataArray* farIntersections, float color[4]) override;

protected:
  /// First length sample relative to the maximum length (the log axis spans
  /// 1e4).
  static constexpr double MinimumLengthRatio = 1e-4;

  vtkPiecewisePreIntegrator();
  ~vtkPiecewisePreIntegrator() override;

  bool InitializeKernel(vtkVolume* volume, bool modelChanged) override;

  /// The automatic maximum length (see SetMaximumLength), > 0.
  double ComputeMaximumLength(vtkVolume* volume);

  /// The scalar axis of the tables: the model's breakpoint range (a single
  /// breakpoint widened to +-0.5 around it).
  void ScalarAxisRange(double& smin, double& smax) const;
  /// Fill the tables for the current model and table parameters.
  bool BuildTables();
  void ReleaseTables();

  /// Composite one single-component segment under acc (the table path).
  void IntegrateSegment(double length, double sf, double sb, double acc[4]) const;
  /// The same for a segment whose scalars lie in the table's range.
  void IntegrateInside(double length, double sf, double sb, double acc[4]) const;
  /// Table lookup of a segment inside the range and no longer than the maximum.
  void LookUp(double length, double sf, double sb, double rgba[4]) const;
  /// The same in the located cell (i, j) at fractions (fx, fy).
  void LookUpCell(double length, int i, int j, double fx, double fy, double rgba[4]) const;
  /// The grid cell (i, j) and fractions of a scalar pair inside the range.
  void LocateCell(double sf, double sb, int& i, int& j, double& fx, double& fy) const;
  /// A segment inside the range no longer than the maximum: looked up, or
  /// integrated exactly when its cell is flagged.
  void LookUpOrExact(double length, double sf, double sb, double acc[4]) const;
  /// The exact kernel over the model's pieces, composited under acc.
  void IntegrateExactly(double length, double sf, double sb, double acc[4]) const;

  /// Under a TableTolerance: choose and build the tables (see
  /// SetTableTolerance).
  bool ChooseTables(vtkVolume* volume, double maximumLength, bool modelChanged);
  /// Flag the cells that fail the tolerance and those not measured (a row
  /// or column interval with more than `inner` breakpoints inside: error
  /// HUGE_VAL); returns the cells' errors and the work done (pieces
  /// integrated exactly).
  double MeasureCells(
    double tolerance, int inner, std::vector<float>& nodeError, std::vector<float>& midError);
  /// (front scalar, back scalar, length) of the scene's probe segments.
  void SceneProbes(vtkVolume* volume, double maximumLength, std::vector<double>& probes);

  int ScalarResolution;
  int LengthResolution;
  double MaximumLength;
  double TableTolerance;
  double MaximumExactShare;
  double MeasurementBudget;

  // Results of the tolerance-driven choice.
  double TableError;
  double MeasurementWork;
  bool MeasurementLimited;
  double ExactShare;
  vtkIdType NumberOfExactCells;
  std::vector<unsigned char> ExactCells; // [i * (N - 1) + j], non-zero: exact
  // What the choice was made for (rebuilt only when one changes).
  double ChosenTolerance;
  double ChosenBudget;
  vtkObject* ProbeData;
  vtkMTimeType ProbeTime;
  vtkDataArray* InitializeScalars; // valid during Initialize() only

  // State of the built tables, read-only during Integrate.
  bool HasTables;
  int TableScalarResolution;
  int TableLengthResolution;
  double TableMaximumLength;
  double TableMinimumScalar;
  double TableMaximumScalar;
  double ScalarScale;                 // (N - 1) / (smax - smin)
  double LogMinimumLength;            // ln of the first length sample
  double LogLengthScale;              // (K - 1) / ln(MaximumLength / first sample)
  std::vector<float> MeanTau;         // T: [i * N + j], i front, j back
  std::vector<float> ColorPerOpacity; // C / alpha: [((i * N + j) * K + k) * 3 + c]

private:
  vtkPiecewisePreIntegrator(const vtkPiecewisePreIntegrator&) = delete;
  void operator=(const vtkPiecewisePreIntegrator&) = delete;
};

#endif
