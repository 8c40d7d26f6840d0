// Internal to PiecewiseToolsAtlas: the checks. Per-ray measures and bounds,
// the cell text and the evaluation of a segment regime are in
// PiecewiseAtlasChecks.cxx; the evaluation of a mesh regime (filter and
// mappers) in PiecewiseAtlasMeshChecks.cxx.
#ifndef PiecewiseAtlasChecks_h
#define PiecewiseAtlasChecks_h

#include "PiecewiseAtlas.h"
#include "PiecewiseAtlasRegimes.h"
#include "PiecewiseAtlasSandbox.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace PiecewiseAtlas
{
/// The error of one ray against the reference (the measure of PiecewiseAtlas.h).
struct RayError
{
  double Alpha = 0.0, Color = 0.0;
};
RayError Relative(const std::array<float, 4>& x, const std::array<float, 4>& r);

/// Insane outputs over a regime's rays: how many rays had each.
struct Flags
{
  int NaN = 0, Inf = 0, Negative = 0, AlphaAbove1 = 0;
  double Lowest = 0.0;
  bool Any() const { return NaN || Inf || Negative || AlphaAbove1; }
};
/// Counts x's NaN, infinite, negative and alpha > 1 values into f.
void Inspect(const std::array<float, 4>& x, Flags& f);

/// The larger of a and b, NaN once either is.
inline double MaxOrNaN(double a, double b)
{
  return std::isnan(b) || std::isnan(a) ? NAN : std::max(a, b);
}

/// What a cell shows of a regime's rays (or pixels): their insane values,
/// whether they and the reference's are all transparent, and the largest
/// error of those compared with the reference.
struct Seen
{
  Flags F;
  bool AllZero = true, RefZero = true;
  double Worst = 0.0;
  int Compared = 0;
  /// Ray x, whose reference is r (Inspect, transparency).
  void Add(const std::array<float, 4>& x, const std::array<float, 4>& r);
  /// One compared ray's error.
  void Compare(double e);
};

/// One table cell and the Piecewise expectations that failed.
struct Cell
{
  std::string Text;
  std::vector<std::string> Failures;
  double MaxError = 0.0;
};

/// Why x breaks the bound `kind` against the reference r ("" when it holds).
/// hb: the homogeneous bound per channel (nullptr: none known), lightAlpha:
/// sum T_i alpha_i (or the reference alpha), lmax: the largest colour value,
/// exactPieces: constant pieces (the homogeneous kernel is then exact).
std::string CheckBound(BoundKind kind, const std::array<float, 4>& x,
  const std::array<float, 4>& r, const double* hb, double lightAlpha, double lmax,
  bool exactPieces);

/// Exactly (0, 0, 0, 0): transparent.
inline bool IsZero(const std::array<float, 4>& x)
{
  return x[0] == 0.0f && x[1] == 0.0f && x[2] == 0.0f && x[3] == 0.0f;
}

/// Every channel within tol absolute plus tol relative to b.
bool Close(const std::array<float, 4>& a, const std::array<float, 4>& b, double tol);

/// The cell text: the error (or "transparent"; "n/a" when not `comparable`),
/// then what went wrong over the `total` rays.
std::string Describe(const Outcome& o, const Seen& seen, bool comparable, int total);

/// A cell with Describe's text ("truth" for the reference's exact 0) and
/// the largest error; the caller adds the failures.
Cell DescribedCell(const Integrator& info, const Outcome& o, const Seen& seen, bool comparable,
  int total);

/// Marks the cell "**FAIL**" when a Piecewise expectation failed.
inline void MarkFailed(Cell& cell)
{
  cell.Text = cell.Failures.empty() ? cell.Text : "**FAIL** " + cell.Text;
}

/// `v` in scientific notation with `digits` decimals; "0", "NaN", "inf".
std::string Sci(double v, int digits = 1);

/// A segment regime's cell for one integrator (`ref`: the reference's outcome).
Cell Evaluate(const SegmentCase& c, const Integrator& info, const Outcome& o, const Outcome& ref);

/// A mesh regime's cell through the filter (`twin`: the same integrator on
/// the twin mesh, or nullptr).
Cell EvaluateMesh(const MeshCase& m, const Integrator& info, const Outcome& o,
  const Outcome& ref, const Outcome* twin);

/// A mesh regime's cell through a front end (`ref`: the filter's reference
/// image; `withVtkIntegrator`: the same front end with VTK's Linear).
Cell EvaluateMapper(const MeshCase& m, const FrontEnd& fe, const Outcome& o,
  const Outcome& ref, const Outcome* twin, const Outcome* withVtkIntegrator);
} // namespace PiecewiseAtlas

#endif
