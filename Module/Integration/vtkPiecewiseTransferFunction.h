/**
 * @class   vtkPiecewiseTransferFunction
 * @brief   Piecewise-linear model of one component's transfer functions.
 *
 * The shared transfer-function core of Piecewise: every integrator and every
 * mapper reads VTK's colour and opacity functions through this class and
 * nowhere else. Build() (main thread, once per change of the functions)
 * turns a vtkColorTransferFunction (or vtkDiscretizableColorTransferFunction,
 * or gray vtkPiecewiseFunction) and a scalar opacity vtkPiecewiseFunction
 * into breakpoints x_j at which luminance L = (r, g, b) and attenuation tau
 * jump or bend; between two breakpoints all four are linear in the scalar.
 *
 * The breakpoints follow the functions' shape and a tolerance, not their
 * node count (Documentation/transfer-functions.md):
 * - structure, exact: the nodes of both functions, VTK's midpoints (kinks,
 *   sharpness-1 steps, Diverging's white point), the step colour space,
 *   and a discretized map's NumberOfValues bins (constant pieces with the
 *   lookup table's colours, uniform in log10 for a log scale);
 * - intervals where VTK's evaluation is not linear (colour spaces HSV, Lab,
 *   Diverging, CIEDE2000, Hermite midpoint/sharpness curves, log scale,
 *   clamping, the per-unit-distance opacity model) are sampled by bisection
 *   until every chord is within a quarter of the tolerance;
 * - then runs that one chord follows within the rest of the tolerance are
 *   merged into one piece (a smooth 256-node preset becomes tens of
 *   pieces): a greedy pass over the slope cone, O(n), that keeps every
 *   jump larger than the tolerance allows (a discretized map's steps).
 * The refinement has a budget sized by the tolerance
 * (GetRefinementBudget()), and the model's
 * deviation from VTK is measured after the build (GetMeasuredDeviation()).
 * IndexedLookup maps are refused: they have no colours between their
 * annotated values.
 *
 * After Build() the object is immutable, so ForEachPiece() and Evaluate() are
 * re-entrant: one instance may be read by all mapper threads.
 *
 * Outside the node range the functions are clamped to the end values when
 * the VTK function clamps, else zero, exactly as vtkColorTransferFunction and
 * vtkPiecewiseFunction evaluate. A jump (for example the edge of a non-clamped
 * range, or a sharpness-1 node) is a breakpoint with different left and right
 * values.
 *
 * This is an internal API shared by the Piecewise modules, not a vtkObject.
 *
 * @sa vtkPiecewiseRayIntegrator
 */

#ifndef vtkPiecewiseTransferFunction_h
#define vtkPiecewiseTransferFunction_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkPiecewiseInline.h"          // For the piece loop's inlining

#include <algorithm> // For std::upper_bound
#include <cmath>     // For std::nan
#include <string>    // For error messages
#include <type_traits> // For the plain ForEachPiece
#include <vector>    // For the breakpoints

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseTransferFunction
{
public:
  /// How opacity TF values become an attenuation coefficient tau.
  enum OpacityModel
  {
    /// VTK's model: tau = opacity / unit distance, alpha = 1 - exp(-tau l).
    Extinction = 0,
    /// VTK's GPU image mappers: tau = -ln(1 - opacity) / unit distance, i.e.
    /// opacity is the alpha of a slab one unit distance thick.
    OpacityPerUnitDistance = 1
  };

  /// Luminance and attenuation at one point.
  struct Value
  {
    double L[3];
    double Tau;
  };

  /**
   * Build the model. Luminance comes from `color`, else `gray` (one colour
   * channel), else is zero; attenuation from `opacity`, else zero (the
   * dependent-component layouts use colour-only and opacity-only models).
   * Functions without nodes count as absent. `unitDistance` must be > 0 and
   * finite. Returns false and fills `error` when the input cannot be used;
   * the model is then empty (transparent everywhere).
   */
  bool Build(vtkColorTransferFunction* color, vtkPiecewiseFunction* gray,
    vtkPiecewiseFunction* opacity, double unitDistance, int opacityModel, double tolerance,
    std::string* error);

  /**
   * The steps of a discretized colour map as VTK draws them, for consumers
   * that walk the steps themselves instead of cutting at each of them (the
   * projected-tetrahedra mapper): true for a vtkDiscretizableColorTransferFunction
   * with Discretize on, a linear scale and no IndexedLookup or below/above-range
   * colours, with `range` its range and `rgb` its NumberOfValues colours
   * (three per bin, bin k covering [range[0] + k w, range[0] + (k+1) w),
   * w = (range[1] - range[0]) / NumberOfValues, the end bins beyond), the
   * colours the model itself gives its constant pieces. False otherwise.
   */
  static bool GetColorSteps(vtkColorTransferFunction* color, double range[2], std::vector<float>& rgb);

  /// Build from explicit nodes, for tests and tools: a piecewise-linear,
  /// clamped function with x sorted ascending (rgb and tau per node).
  bool BuildLinear(const std::vector<double>& x, const std::vector<Value>& values);

  /**
   * A copy without the breakpoints whose removal keeps the model within
   * `colorTolerance` (absolute) in L and `relativeTauTolerance` (relative)
   * in tau everywhere (the units of a pixel-error budget: an image then
   * differs by at most colorTolerance + 2 relativeTauTolerance L_max, to
   * first order; Documentation/transfer-functions.md derives it). The model is linear between
   * breakpoints, so checking the removed ones is exact (at a jump, both
   * sides). The ends, jumps wider than twice the tolerance and the edges of
   * transparent regions (tau = 0 cannot become tau > 0 under a relative
   * bound) are kept.
   */
  vtkPiecewiseTransferFunction Simplified(
    double colorTolerance, double relativeTauTolerance) const;

  /// Largest luminance channel anywhere.
  double GetMaximumLuminance() const;

  /**
   * True when tau is 0 on all of [lo, hi] (NaN or lo > hi: false): every
   * piece ForEachPiece() makes of a segment whose scalars stay within it has
   * zero attenuation at both ends, so emits and absorbs exactly nothing.
   * Ray casters use it to skip such segments (vtkPiecewiseRayIntegrator::IsClear).
   */
  bool IsClear(double lo, double hi) const;

  /// Largest deviation from VTK's evaluation found after Build(), in the
  /// tolerance's units, probed in the middle of every interval.
  double GetMeasuredDeviation() const { return this->MeasuredDeviation; }
  /// Evaluations of VTK's functions the last Build() made.
  long long GetNumberOfEvaluations() const { return this->Evaluations; }
  /// Wall-clock seconds of the last Build().
  double GetBuildTime() const { return this->BuildSeconds; }
  /// Breakpoints where the model jumps (steps, range edges without clamping).
  int GetNumberOfJumps() const;
  /// Distinct for every model built (Build, BuildLinear, Simplified), kept
  /// by copies: consumers that derive something from a model (the PT
  /// mapper's slabs) redo it only when this changes.
  unsigned long long GetVersion() const { return this->Version; }

  /// Number of distinct breakpoints (0 when empty).
  int GetNumberOfBreakpoints() const { return static_cast<int>(this->X.size()); }
  double GetBreakpoint(int j) const { return this->X[j]; }
  /// True when nothing is emitted or absorbed anywhere.
  bool IsTransparent() const { return this->Transparent; }
  /**
   * False when Build()'s bisection stopped at its budget
   * (GetRefinementBudget() in all) before every chord met the tolerance:
   * a function that is not smooth at the scale of the tolerance. The model
   * is still valid, only coarser. (Bisection also stops 2^-24 of an
   * interval from a singularity, such as opacity 1 in the per-unit-distance
   * model; GetMeasuredDeviation() shows it, this does not.)
   */
  bool IsWithinTolerance() const { return this->WithinTolerance; }
  /// The largest refinement budget (at tolerances of 1.5e-8 and below) and
  /// the largest NumberOfValues of a discretized map.
  static constexpr int MaximumRefinedBreakpoints = 1 << 19;
  /**
   * Samples Build()'s bisection may add, in all, at a tolerance t:
   * 64/sqrt(t) within [2^12, MaximumRefinedBreakpoints]. A chord of width h
   * follows a function of second derivative K (range normalised to 1)
   * within K h^2/8, so the budget follows any K up to 32 768 (the densest
   * preset, Diverging Viridis, needs about 130); only a function rough at
   * the tolerance's scale reaches it, and then at a cost proportional to
   * it (64 000 samples at the default 1e-6: the fuzzer's noisy Diverging map
   * builds in 0.13 s, where the fixed 2^19 took 1.2 s).
   */
  static int GetRefinementBudget(double tolerance);
  /// Largest tau anywhere (for table ranges and adaptive choices).
  double GetMaximumTau() const { return this->MaxTau; }
  /// Range of the breakpoints.
  double GetMinimumScalar() const { return this->X.empty() ? 0.0 : this->X.front(); }
  double GetMaximumScalar() const { return this->X.empty() ? 0.0 : this->X.back(); }

  /**
   * The model's value at scalar s (right-sided at a jump, except at the last
   * breakpoint, which belongs to the range as in VTK). NaN gives a
   * transparent value.
   */
  Value Evaluate(double s) const;

  /**
   * Split the segment running from scalar `sf` (front) to `sb` (back) over
   * `length` at every breakpoint strictly inside it and call
   * `piece(length_i, front, back)` front to back for each piece of positive
   * length; `front`/`back` are the model's values at the piece's ends, taken
   * from the side inside the piece. Scalars must be finite.
   */
  template <typename F>
  void ForEachPiece(double sf, double sb, double length, F&& piece) const;

  /**
   * A segment loop's memory of its last segment, for ForEachPiece(): the
   * interval it lay in and the model's value at its back end. Consecutive
   * segments of a ray usually share that interval, and a walk's next
   * segment starts at the same scalar: the interval is then tested in three
   * comparisons instead of located, and the front value is the last back
   * value (the same bits as evaluating it). Any state is valid, so a
   * default-constructed cursor starts a loop; one cursor per loop and
   * model, never shared between threads.
   */
  struct Cursor
  {
    int J = -1;              // an interval index in [-1, n-1]
    double S = std::nan(""); // the scalar V was evaluated at in J (NaN: none)
    Value V{ { 0.0, 0.0, 0.0 }, 0.0 };
  };
  /// ForEachPiece() remembering the last segment in `cursor` (same pieces,
  /// same bits).
  template <typename F>
  void ForEachPiece(double sf, double sb, double length, F&& piece, Cursor& cursor) const;

  /**
   * The model's integrals from the first breakpoint X[0] to a scalar s, in
   * scalar units (negative below X[0]), with T(s) = int tau ds:
   * - Tau = T(s), Emission[c] = int L_c tau ds;
   * - Moment[c] = int L_c tau T ds, which with the others gives a segment's
   *   attenuation-weighted emission to first order (its ordering: the
   *   emission at higher scalars behind the attenuation at lower ones);
   * - Variation = the total variation of L summed over the three channels,
   *   jumps included.
   * Differences at a segment's two ends give its optical depth, emission and
   * first moment without walking its pieces (times length / |sb - sf|), and
   * a bound on how much L changes along it (vtkPiecewiseAdaptiveIntegrator).
   * Available after BuildIntegrals().
   */
  struct Integral
  {
    double Tau;
    double Emission[3];
    double Moment[3];
    double Variation;
  };
  /// Make IntegralTo() available (about 300 bytes per breakpoint; models are
  /// built without it). Copies keep it; Simplified() does not.
  void BuildIntegrals();
  /// The integrals to s on interval j (from Locate(s)): polynomials in
  /// s - X[j] (degree 3, and 5 for the moment), exact for the linear model.
  VTK_PIECEWISE_ALWAYS_INLINE Integral IntegralTo(int j, double s) const
  {
    const Antiderivative& a = this->A[j + 1];
    const double d = s - this->P[j + 1].X0;
    Integral r;
    r.Tau = a.Tau0 + d * (a.Tau1 + d * a.Tau2);
    for (int c = 0; c < 3; ++c)
    {
      r.Emission[c] = a.E0[c] + d * (a.E1[c] + d * (a.E2[c] + d * a.E3[c]));
      r.Moment[c] = a.Q[0][c] +
        d * (a.Q[1][c] + d * (a.Q[2][c] + d * (a.Q[3][c] + d * (a.Q[4][c] + d * a.Q[5][c]))));
    }
    r.Variation = a.V0 + d * a.V1;
    return r;
  }

  /**
   * ForEachPiece() that first offers a segment crossing two or more
   * breakpoints to `whole(length, lo, hi, frontIsLo, a, b)`: its lower and
   * higher scalar, whether the front is the lower, and the integrals
   * (IntegralTo) at lo and hi. When `whole` returns true it has integrated the
   * segment itself and no pieces are made; else the pieces follow as usual.
   * Segments within one interval go to `piece` as always. Needs
   * BuildIntegrals() (without it, this is the plain ForEachPiece()).
   */
  template <typename F, typename W>
  void ForEachPiece(
    double sf, double sb, double length, F&& piece, Cursor& cursor, W&& whole) const;

  /// Index of the last breakpoint <= s, in [-1, n-1] (for multi-function
  /// splitting: locate once at a piece's midpoint, then ValueIn at its ends).
  /// O(1): a uniform grid over the breakpoint range gives the start.
  VTK_PIECEWISE_ALWAYS_INLINE int Locate(double s) const
  {
    const int n = static_cast<int>(this->X.size());
    if (n == 0 || !(s >= this->X[0]))
    {
      return -1;
    }
    if (s >= this->X[n - 1])
    {
      // The last node itself belongs to the interval below, as VTK
      // evaluates it (matters when clamping is off).
      return (s == this->X[n - 1] && n > 1) ? n - 2 : n - 1;
    }
    // The cell's entry is never above the answer (see Finish()): only
    // forward steps.
    int j = this->Grid[this->CellOf(s)];
    while (this->X[j + 1] <= s)
    {
      ++j;
    }
    return j;
  }
  /// The model's linear expression on interval j (from Locate) evaluated at s.
  Value ValueIn(int j, double s) const { return this->At(j, s); }
  /// Call `f(u)` for every breakpoint strictly between sf and sb, with
  /// u = (x_j - sf) / (sb - sf) in (0, 1), in increasing u.
  template <typename F>
  void ForEachCrossing(double sf, double sb, F&& f) const
  {
    const int n = static_cast<int>(this->X.size());
    const double* x = this->X.data();
    if (n == 0 || !(sb != sf))
    {
      return;
    }
    const double inv = 1.0 / (sb - sf);
    if (sb > sf)
    {
      for (int j = static_cast<int>(std::upper_bound(x, x + n, sf) - x); j < n && x[j] < sb; ++j)
      {
        f((x[j] - sf) * inv);
      }
    }
    else
    {
      for (int j = static_cast<int>(std::lower_bound(x, x + n, sf) - x) - 1; j >= 0 && x[j] > sb;
           --j)
      {
        f((x[j] - sf) * inv);
      }
    }
  }

private:
  /// ForEachPiece() where the segment crosses breakpoints, from the
  /// interval j of min(sf, sb): out of line, so that the single-interval
  /// case stays small enough to inline into the caller's segment loop.
  /// Leaves `cursor` at the interval of the back end.
  template <typename F>
  void ForEachCrossedPiece(
    int j, double sf, double sb, double length, F& piece, Cursor& cursor) const;
  /// The plain ForEachPiece()'s `whole`: crossings always make pieces.
  struct NoWhole
  {
  };
  /// ForEachCrossedPiece()'s body, inlined into both out-of-line callers.
  template <typename F>
  void CrossedPieces(int j, double sf, double sb, double length, F& piece, Cursor& cursor) const;
  /// The same, first offering the segment to `whole` (ForEachPiece's).
  template <typename F, typename W>
  void ForEachCrossedPieceOrWhole(
    int j, double sf, double sb, double length, F& piece, Cursor& cursor, W whole) const;
  void Finish();
  /// Drop breakpoints while the chords stay within `bounds(value, lo, hi)`
  /// (per-channel limits of L rgb and tau) at every dropped breakpoint.
  template <typename Bounds>
  void MergeWithin(Bounds&& bounds);
  static Value Blend(const Value& a, const Value& b, double t);

  std::vector<double> X;    // distinct breakpoints, ascending
  std::vector<Value> Left;  // value approaching X[j] from below
  std::vector<Value> Right; // value leaving X[j] upwards
  // Interval j (from X[j] up) as P[j + 1] = {X[j], Right[j], slope}; P[0] is
  // the constant region below X[0] and the last one has slope 0, so any
  // j in [-1, n-1] from Locate() evaluates without a branch.
  // Lo <= lo < Hi and hi <= Hi for a segment's lower and higher scalar
  // mean Locate(lo) is this interval and the segment crosses no breakpoint
  // (Lo and Hi are -inf and +inf beyond the ends; the last node belongs to
  // the interval below it, so the last interval's Lo is just above it).
  struct Interval
  {
    double X0;
    Value V0, Slope;
    double Lo, Hi;
    bool Clear; // tau = 0 on the whole interval: pieces there emit and absorb nothing
  };
  std::vector<Interval> P;
  // IntegralTo()'s coefficients, per interval as P: the integrals at X0 and
  // the polynomials in d = s - X0 (tau = t0 + t1 d: Tau1 = t0, Tau2 = t1/2;
  // L tau to d^3 likewise, L tau T to d^5 in Q[1..5]; V1 = sum |dL/ds|).
  struct Antiderivative
  {
    double Tau0, Tau1, Tau2;
    double E0[3], E1[3], E2[3], E3[3];
    double Q[6][3];
    double V0, V1;
  };
  std::vector<Antiderivative> A;
  VTK_PIECEWISE_ALWAYS_INLINE Value At(int j, double s) const
  {
    // Every breakpoint value is >= 0, but V0 + d * slope at an interval's
    // far end rounds below zero when that end is 0 (about one time in
    // five): clamped, so no kernel sees a negative emission or attenuation.
    const Interval& iv = this->P[j + 1];
    const double d = s - iv.X0;
    return Value{ { vtkPiecewiseNonNegative(iv.V0.L[0] + d * iv.Slope.L[0]),
                    vtkPiecewiseNonNegative(iv.V0.L[1] + d * iv.Slope.L[1]),
                    vtkPiecewiseNonNegative(iv.V0.L[2] + d * iv.Slope.L[2]) },
      vtkPiecewiseNonNegative(iv.V0.Tau + d * iv.Slope.Tau) };
  }
  /// The uniform cell of s >= X[0]: monotone in s (a rounded difference
  /// times a positive constant), which Finish() relies on.
  int CellOf(double s) const
  {
    const double g = (s - this->X[0]) * this->GridScale;
    return g < this->GridMax ? static_cast<int>(g) : static_cast<int>(this->GridMax);
  }
  std::vector<int> Grid;    // per uniform cell: a breakpoint index <= Locate() there
  double GridScale = 0.0;   // cells per unit scalar
  double GridMax = 0.0;     // last cell index
  double MaxTau = 0.0;
  bool Transparent = true;
  bool WithinTolerance = true;
  double MeasuredDeviation = 0.0;
  long long Evaluations = 0;
  double BuildSeconds = 0.0;
  unsigned long long Version = 0;
};

//------------------------------------------------------------------------------
inline vtkPiecewiseTransferFunction::Value vtkPiecewiseTransferFunction::Blend(
  const Value& a, const Value& b, double t)
{
  Value v;
  v.L[0] = a.L[0] + t * (b.L[0] - a.L[0]);
  v.L[1] = a.L[1] + t * (b.L[1] - a.L[1]);
  v.L[2] = a.L[2] + t * (b.L[2] - a.L[2]);
  v.Tau = a.Tau + t * (b.Tau - a.Tau);
  return v;
}

//------------------------------------------------------------------------------
inline vtkPiecewiseTransferFunction::Value vtkPiecewiseTransferFunction::Evaluate(double s) const
{
  if (this->X.empty() || !(s == s))
  {
    return Value{ { 0.0, 0.0, 0.0 }, 0.0 };
  }
  return this->At(this->Locate(s), s); // right-sided at a jump
}

//------------------------------------------------------------------------------
template <typename F>
VTK_PIECEWISE_ALWAYS_INLINE inline void vtkPiecewiseTransferFunction::ForEachPiece(
  double sf, double sb, double length, F&& piece) const
{
  Cursor cursor;
  this->ForEachPiece(sf, sb, length, piece, cursor);
}

//------------------------------------------------------------------------------
template <typename F>
VTK_PIECEWISE_ALWAYS_INLINE inline void vtkPiecewiseTransferFunction::ForEachPiece(
  double sf, double sb, double length, F&& piece, Cursor& cursor) const
{
  this->ForEachPiece(sf, sb, length, piece, cursor, NoWhole{});
}

//------------------------------------------------------------------------------
template <typename F, typename W>
VTK_PIECEWISE_ALWAYS_INLINE inline void vtkPiecewiseTransferFunction::ForEachPiece(
  double sf, double sb, double length, F&& piece, Cursor& cursor, W&& whole) const
{
  if (this->Transparent) // also when there are no breakpoints
  {
    return;
  }
  // Most segments cross no breakpoint: one piece from the interval holding
  // both ends, whichever the direction (no branch on it to mispredict), and
  // nothing at all where tau = 0 on that interval. Most also lie in the
  // last segment's interval. This part is inlined into the caller's loop;
  // the crossings are not.
  const double lo = std::min(sf, sb), hi = std::max(sf, sb);
  int j = cursor.J;
  const Interval* iv = &this->P[j + 1];
  if (!(iv->Lo <= lo && lo < iv->Hi && hi <= iv->Hi))
  {
    // An upward segment of a chain starts in the cursor's interval (its
    // front is the last back): lo is located only when outside it.
    if (!(iv->Lo <= lo && lo < iv->Hi))
    {
      j = this->Locate(lo);
      iv = &this->P[j + 1];
    }
    if (!(hi <= iv->Hi))
    {
      // The cursor still holds the last back (the front of a chain's
      // segment, whichever way it goes); the crossing code replaces it.
      if constexpr (std::is_same<typename std::decay<W>::type, NoWhole>::value)
      {
        this->ForEachCrossedPiece(j, sf, sb, length, piece, cursor);
      }
      else
      {
        this->ForEachCrossedPieceOrWhole(j, sf, sb, length, piece, cursor, whole);
      }
      return;
    }
    if (j != cursor.J)
    {
      cursor.J = j;
      cursor.S = std::nan(""); // V is another interval's
    }
  }
  if (iv->Clear)
  {
    return;
  }
  const Value front = sf == cursor.S ? cursor.V : this->At(j, sf);
  cursor.V = this->At(j, sb);
  cursor.S = sb;
  piece(length, front, cursor.V);
}

//------------------------------------------------------------------------------
template <typename F, typename W>
VTK_PIECEWISE_NOINLINE void vtkPiecewiseTransferFunction::ForEachCrossedPieceOrWhole(
  int j, double sf, double sb, double length, F& piece, Cursor& cursor, W whole) const
{
  const double lo = std::min(sf, sb), hi = std::max(sf, sb);
  // One breakpoint crossed (hi within the next interval): its two pieces
  // cost less than the integrals.
  if (hi > this->P[j + 2].Hi && !this->A.empty())
  {
    const int jh = this->Locate(hi);
    if (whole(length, lo, hi, sb > sf, this->IntegralTo(j, lo), this->IntegralTo(jh, hi)))
    {
      const int jb = sb > sf ? jh : j;
      cursor = Cursor{ jb, sb, this->At(jb, sb) };
      return;
    }
  }
  this->CrossedPieces(j, sf, sb, length, piece, cursor);
}

//------------------------------------------------------------------------------
template <typename F>
VTK_PIECEWISE_NOINLINE void vtkPiecewiseTransferFunction::ForEachCrossedPiece(
  int j, double sf, double sb, double length, F& piece, Cursor& cursor) const
{
  this->CrossedPieces(j, sf, sb, length, piece, cursor);
}

//------------------------------------------------------------------------------
template <typename F>
VTK_PIECEWISE_ALWAYS_INLINE inline void vtkPiecewiseTransferFunction::CrossedPieces(
  int j, double sf, double sb, double length, F& piece, Cursor& cursor) const
{
  const int n = static_cast<int>(this->X.size());
  const double* x = this->X.data();
  // The cursor's value serves the front where it is this interval's at sf.
  auto frontAt = [this, &cursor, sf](int i) {
    return i == cursor.J && sf == cursor.S ? cursor.V : this->At(i, sf);
  };
  if (sb > sf)
  {
    // j is the interval leaving sf upwards.
    Value front = frontAt(j);
    const double scale = length / (sb - sf);
    double prev = sf;
    do
    {
      ++j;
      piece((x[j] - prev) * scale, front, this->Left[j]);
      front = this->Right[j];
      prev = x[j];
    } while (j + 1 < n && x[j + 1] < sb);
    cursor = Cursor{ j, sb, this->At(j, sb) };
    piece((sb - prev) * scale, front, cursor.V);
  }
  else
  {
    // The interval leaving sf downwards, the last with x[j] < sf: up from
    // sb's where the segment crosses one or two breakpoints (most crossing
    // segments), else located.
    if (j + 3 < n && x[j + 3] < sf)
    {
      j = this->Locate(sf);
      if (x[j] == sf)
      {
        --j;
      }
    }
    else
    {
      while (j + 1 < n && x[j + 1] < sf)
      {
        ++j;
      }
    }
    Value front = frontAt(j);
    const double scale = length / (sf - sb);
    double prev = sf;
    do
    {
      piece((prev - x[j]) * scale, front, this->Right[j]);
      front = this->Left[j];
      prev = x[j];
      --j;
    } while (j >= 0 && x[j] > sb);
    cursor = Cursor{ j, sb, this->At(j, sb) };
    piece((prev - sb) * scale, front, cursor.V);
  }
}

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseTransferFunction.h
