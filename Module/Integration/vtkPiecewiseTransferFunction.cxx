#include "vtkPiecewiseTransferFunction.h"
#include "vtkPiecewiseTransferFunctionSource.h"

#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

namespace
{
using Value = vtkPiecewiseTransferFunction::Value;

// tau beyond this is "opaque" for every length that matters; keeps products
// like tau*l and the kernels' squares finite (opacity 1 in the per-unit model
// would be +inf).
constexpr double MaximumTau = 1e30;
// Luminance cap: HDR is allowed, overflow to infinity is not.
constexpr double MaximumLuminance = 1e30;
// Bisection depth limit: a kink is resolved to 2^-24 of its interval (a
// step, the only thing that would need more, is never bisected: steps are
// structure).
constexpr int MaximumDepth = 24;
// Share of the tolerance left to the bisection's sampling; the merge of the
// samples into long chords gets the rest.
constexpr double SampleShare = 0.25;
// VTK 9.1 returns LabCIEDE2000 colours rounded to 8 bits: the model follows
// the curve, not its rounding, so half an 8-bit step is allowed on top.
constexpr double QuantizedColorSlack = 0.5 / 255.0;

using namespace vtkPiecewiseTransferFunctionSource;

struct Builder
{
  Source ColorSource;
  Source OpacitySource;
  double UnitDistance = 1.0;
  int Model = vtkPiecewiseTransferFunction::Extinction;
  double Tolerance = 1e-6;
  long long Evaluations = 0;

  double Tau(double opacity) const
  {
    // Opacities outside [0,1] (and NaN) get a defined meaning: clamped.
    const double o = opacity > 0.0 ? (opacity < 1.0 ? opacity : 1.0) : 0.0;
    double tau = this->Model == vtkPiecewiseTransferFunction::OpacityPerUnitDistance
      ? -std::log1p(-o) / this->UnitDistance
      : o / this->UnitDistance;
    return tau < MaximumTau ? tau : MaximumTau;
  }
  Value Make(const double rgb[3], const double opacity[3]) const
  {
    Value v;
    for (int c = 0; c < 3; ++c)
    {
      // Negative colour (Lab/Diverging round-off, bad nodes) would emit
      // negative light: clamp to zero (NaN too). HDR colours are fine, but
      // not so large that a composite overflows.
      v.L[c] = rgb[c] > 0.0 ? (rgb[c] < MaximumLuminance ? rgb[c] : MaximumLuminance) : 0.0;
    }
    v.Tau = this->Tau(opacity[0]);
    return v;
  }
  /// The model's value at s inside the interval whose middle is `mid`: a
  /// function constant there is read at `mid`, so that no point near a
  /// step's edge can round into the neighbouring step.
  Value Exact(double s, double mid)
  {
    double rgb[3], o[3];
    this->ColorSource.EvalIn(s, mid, rgb);
    this->OpacitySource.EvalIn(s, mid, o);
    ++this->Evaluations;
    return this->Make(rgb, o);
  }
  double ColorSlack() const { return this->ColorSource.Quantized ? QuantizedColorSlack : 0.0; }
  // Deviation of the exact function from the chord, in the tolerance's
  // units (beyond the slack of 8-bit colour spaces).
  double Deviation(const Value& exact, const Value& chord) const
  {
    double d = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      d = std::max(d, std::abs(exact.L[c] - chord.L[c]));
    }
    d = std::max(0.0, d - this->ColorSlack());
    // Compare attenuation per unit distance: opacity units in VTK's model,
    // relative above 1 in the per-unit-distance model where tau is unbounded.
    const double t = exact.Tau * this->UnitDistance, tc = chord.Tau * this->UnitDistance;
    return std::max(d, std::abs(t - tc) / std::max(1.0, t));
  }
};

bool SameValue(const Value& a, const Value& b)
{
  auto close = [](double p, double q) {
    return std::abs(p - q) <= 1e-13 * std::max(1.0, std::max(std::abs(p), std::abs(q)));
  };
  return close(a.L[0], b.L[0]) && close(a.L[1], b.L[1]) && close(a.L[2], b.L[2]) &&
    close(a.Tau, b.Tau);
}
} // namespace

//------------------------------------------------------------------------------
int vtkPiecewiseTransferFunction::GetRefinementBudget(double tolerance)
{
  const double lo = 4096.0, hi = MaximumRefinedBreakpoints;
  const double n = tolerance > 0.0 ? 64.0 / std::sqrt(tolerance) : hi;
  return static_cast<int>(n > lo ? (n < hi ? n : hi) : lo);
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTransferFunction::Build(vtkColorTransferFunction* color,
  vtkPiecewiseFunction* gray, vtkPiecewiseFunction* opacity, double unitDistance,
  int opacityModel, double tolerance, std::string* error)
{
  const auto start = std::chrono::steady_clock::now();
  this->X.clear();
  this->Left.clear();
  this->Right.clear();
  this->Finish();
  this->WithinTolerance = true;
  this->MeasuredDeviation = 0.0;
  this->Evaluations = 0;
  this->BuildSeconds = 0.0;
  auto fail = [error](const std::string& why) {
    if (error)
    {
      *error = why;
    }
    return false;
  };
  if (color && color->GetSize() == 0)
  {
    color = nullptr;
  }
  if (gray && gray->GetSize() == 0)
  {
    gray = nullptr;
  }
  if (opacity && opacity->GetSize() == 0)
  {
    opacity = nullptr;
  }
  if (!color && !gray && !opacity)
  {
    return fail("the transfer functions are missing or have no nodes");
  }
  if (color && color->GetColorSpace() == VTK_CTF_LAB_CIEDE2000)
  {
    // VTK 9.1 crashes evaluating a CIEDE2000 function whose node colours
    // leave the RGB cube (found by the fuzzer): refuse rather than crash.
    for (int i = 0; i < color->GetSize(); ++i)
    {
      double v[6];
      color->GetNodeValue(i, v);
      for (int c = 1; c <= 3; ++c)
      {
        if (!(v[c] >= 0.0 && v[c] <= 1.0))
        {
          return fail("a CIEDE2000 colour transfer function needs node colours in [0, 1]");
        }
      }
    }
  }
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    return fail("the scalar opacity unit distance must be positive and finite");
  }

  Builder b;
  b.UnitDistance = unitDistance;
  b.Model = opacityModel == OpacityPerUnitDistance ? OpacityPerUnitDistance : Extinction;
  b.Tolerance = tolerance > 0.0 ? tolerance : 1e-6;
  std::string why;
  if (color && !ReadColor(color, b.ColorSource, why))
  {
    return fail(why);
  }
  if (!color && gray)
  {
    ReadFunction(gray, false, false, b.ColorSource);
  }
  if (opacity)
  {
    ReadFunction(opacity, true, b.Model == OpacityPerUnitDistance, b.OpacitySource);
  }

  // The structural breakpoints: both functions' nodes, midpoints and steps.
  std::vector<double> nodes = b.ColorSource.Points;
  nodes.insert(nodes.end(), b.OpacitySource.Points.begin(), b.OpacitySource.Points.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  if (nodes.empty())
  {
    return fail("the transfer functions have no finite node");
  }

  // Each interval between them: constant (one value, from its middle, so
  // that a step's edges cannot round into the neighbour), linear (its two
  // ends), or smooth (bisected below).
  struct Sample
  {
    double X0, X1;
    Value V0, V1, Mid;
    double Where; // the middle of the structural interval, for Exact()
    int Depth;
  };
  std::vector<Sample> level;
  {
    const double x0 = nodes.front(), below = Source::Nudge(x0, -HUGE_VAL);
    this->X.push_back(x0);
    this->Left.push_back(b.Exact(below, below));
  }
  for (size_t j = 0; j + 1 < nodes.size(); ++j)
  {
    const double x0 = nodes[j], x1 = nodes[j + 1];
    const double mid = x0 + 0.5 * (x1 - x0);
    const int shape = std::max(b.ColorSource.ShapeAt(mid), b.OpacitySource.ShapeAt(mid));
    const Value v0 = b.Exact(x0, mid);
    const Value v1 = shape == Constant ? v0 : b.Exact(x1, mid);
    this->Right.push_back(v0);
    this->X.push_back(x1);
    this->Left.push_back(v1);
    if (shape == Smooth)
    {
      level.push_back({ x0, x1, v0, v1, b.Exact(mid, mid), mid, 0 });
    }
  }
  {
    const double above = Source::Nudge(nodes.back(), HUGE_VAL);
    this->Right.push_back(b.Exact(above, above));
  }

  // The smooth intervals, bisected level by level over all of them until
  // every chord is within the sampling share of the tolerance: a chord is
  // trusted when VTK agrees at its middle and then at its quarters (which
  // become the middles of its halves). The levels share one budget, so
  // that the samples go where the functions bend (a function no chord can
  // follow, noisy at the tolerance's scale, stops there, evenly refined).
  const double sampleTolerance = SampleShare * b.Tolerance;
  const int budget = GetRefinementBudget(b.Tolerance);
  std::vector<Sample> next, leaves;
  while (!level.empty())
  {
    next.clear();
    for (const Sample& iv : level)
    {
      const double xm = iv.X0 + 0.5 * (iv.X1 - iv.X0);
      const double xq[2] = { iv.X0 + 0.25 * (iv.X1 - iv.X0), iv.X0 + 0.75 * (iv.X1 - iv.X0) };
      Value quarter[2];
      bool known[2] = { false, false };
      double worst = b.Deviation(iv.Mid, Blend(iv.V0, iv.V1, 0.5));
      for (int q = 0; q < 2 && worst <= sampleTolerance; ++q)
      {
        quarter[q] = b.Exact(xq[q], iv.Where);
        known[q] = true;
        worst = std::max(worst, b.Deviation(quarter[q], Blend(iv.V0, iv.V1, 0.25 + 0.5 * q)));
      }
      if (worst <= sampleTolerance || iv.Depth >= MaximumDepth || !(xm > iv.X0 && xm < iv.X1))
      {
        leaves.push_back(iv);
        continue;
      }
      for (int q = 0; q < 2; ++q)
      {
        if (!known[q])
        {
          quarter[q] = b.Exact(xq[q], iv.Where);
        }
      }
      next.push_back({ iv.X0, xm, iv.V0, iv.Mid, quarter[0], iv.Where, iv.Depth + 1 });
      next.push_back({ xm, iv.X1, iv.Mid, iv.V1, quarter[1], iv.Where, iv.Depth + 1 });
    }
    if (leaves.size() + next.size() > static_cast<size_t>(budget))
    {
      // Over budget: the intervals that would split stay as they are.
      this->WithinTolerance = false;
      for (size_t q = 0; q + 1 < next.size(); q += 2)
      {
        leaves.push_back({ next[q].X0, next[q + 1].X1, next[q].V0, next[q + 1].V1, next[q].V1,
          next[q].Where, 0 });
      }
      break;
    }
    level.swap(next);
  }
  if (!leaves.empty())
  {
    // The leaves' starts inside the structural intervals join the
    // breakpoints, in order.
    std::sort(leaves.begin(), leaves.end(),
      [](const Sample& p, const Sample& q) { return p.X0 < q.X0; });
    std::vector<double> x;
    std::vector<Value> left, right;
    x.reserve(this->X.size() + leaves.size());
    size_t k = 0;
    for (size_t j = 0; j < this->X.size(); ++j)
    {
      for (; k < leaves.size() && leaves[k].X0 < this->X[j]; ++k)
      {
        x.push_back(leaves[k].X0);
        left.push_back(leaves[k].V0);
        right.push_back(leaves[k].V0);
      }
      while (k < leaves.size() && leaves[k].X0 == this->X[j])
      {
        ++k; // an interval's first leaf starts at its structural breakpoint
      }
      x.push_back(this->X[j]);
      left.push_back(this->Left[j]);
      right.push_back(this->Right[j]);
    }
    this->X.swap(x);
    this->Left.swap(left);
    this->Right.swap(right);
  }
  // Where both sides agree to rounding (every node of a continuous
  // function), one value, so that the merge below may drop the breakpoint.
  for (size_t j = 0; j < this->X.size(); ++j)
  {
    if (SameValue(this->Left[j], this->Right[j]))
    {
      this->Right[j] = this->Left[j];
    }
  }

  // Merge runs that one chord follows within the rest of the tolerance (the
  // nodes of a smooth 256-node preset, the bisection's samples), in VTK's
  // units: colour absolute, opacity per unit distance absolute below 1.
  {
    const double mergeTolerance = (1.0 - SampleShare) * b.Tolerance;
    const double slack = b.ColorSlack(), unit = b.UnitDistance;
    this->MergeWithin([&](const Value& v, double lo[4], double hi[4]) {
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = v.L[c] - mergeTolerance - slack;
        hi[c] = v.L[c] + mergeTolerance + slack;
      }
      const double t = v.Tau * unit, allowed = mergeTolerance * std::max(1.0, t);
      lo[3] = (t - allowed) / unit;
      hi[3] = (t + allowed) / unit;
    });
  }
  this->Finish();

  // What the model really is against VTK: its deviation in the middle of
  // every interval (where a chord is farthest from a curve it interpolates).
  for (size_t j = 0; j + 1 < this->X.size(); ++j)
  {
    const double s = this->X[j] + 0.5 * (this->X[j + 1] - this->X[j]);
    this->MeasuredDeviation =
      std::max(this->MeasuredDeviation, b.Deviation(b.Exact(s, s), this->At(static_cast<int>(j), s)));
  }
  this->Evaluations = b.Evaluations;
  this->BuildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

//------------------------------------------------------------------------------
template <typename Bounds>
void vtkPiecewiseTransferFunction::MergeWithin(Bounds&& bounds)
{
  const size_t n = this->X.size();
  if (n <= 2)
  {
    return;
  }
  // Greedy from each kept breakpoint i: the chord from Right[i] to Left[k]
  // must pass within the bounds of every breakpoint m between them, i.e.
  // its slope lies in the intersection over m of
  // [(lo_m - v_i) / (x_m - x_i), (hi_m - v_i) / (x_m - x_i)] per channel.
  // That cone only narrows as m grows, so one pass finds the farthest k
  // (O(n) in all). A jump is a breakpoint with two values, both bounded:
  // only jumps smaller than the tolerance can be merged away.
  std::vector<double> x;
  std::vector<Value> left, right;
  x.push_back(this->X[0]);
  left.push_back(this->Left[0]);
  right.push_back(this->Right[0]);
  auto channel = [](const Value& v, int c) { return c < 3 ? v.L[c] : v.Tau; };
  size_t i = 0;
  while (i + 1 < n)
  {
    double coneLo[4], coneHi[4];
    for (int c = 0; c < 4; ++c)
    {
      coneLo[c] = -HUGE_VAL;
      coneHi[c] = HUGE_VAL;
    }
    size_t reach = i + 1;
    for (size_t k = i + 1; k < n; ++k)
    {
      const double dx = this->X[k] - this->X[i];
      bool fits = true;
      for (int c = 0; c < 4 && fits; ++c)
      {
        const double slope = (channel(this->Left[k], c) - channel(this->Right[i], c)) / dx;
        fits = slope >= coneLo[c] && slope <= coneHi[c];
      }
      if (fits)
      {
        reach = k;
      }
      // Breakpoint k in the middle of a chord: the chord must pass within
      // the bounds of both its sides (a jump larger than the bounds' width
      // empties the cone and so ends the run).
      bool open = true;
      for (const Value* side : { &this->Left[k], &this->Right[k] })
      {
        double lo[4], hi[4];
        bounds(*side, lo, hi);
        for (int c = 0; c < 4; ++c)
        {
          const double v0 = channel(this->Right[i], c);
          coneLo[c] = std::max(coneLo[c], (lo[c] - v0) / dx);
          coneHi[c] = std::min(coneHi[c], (hi[c] - v0) / dx);
          open = open && coneLo[c] <= coneHi[c];
        }
      }
      if (!open)
      {
        break;
      }
    }
    x.push_back(this->X[reach]);
    left.push_back(this->Left[reach]);
    right.push_back(this->Right[reach]);
    i = reach;
  }
  this->X.swap(x);
  this->Left.swap(left);
  this->Right.swap(right);
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTransferFunction::GetColorSteps(
  vtkColorTransferFunction* color, double range[2], std::vector<float>& rgb)
{
  auto* f = vtkDiscretizableColorTransferFunction::SafeDownCast(color);
  rgb.clear();
  if (!f || !f->GetDiscretize() || f->GetIndexedLookup() || f->GetUseLogScale() ||
    f->GetUseBelowRangeColor() || f->GetUseAboveRangeColor() || f->GetSize() == 0)
  {
    return false;
  }
  const long long n = f->GetNumberOfValues();
  f->GetRange(range);
  if (n < 1 || n > MaximumSteps || !(range[1] > range[0]))
  {
    return false;
  }
  Source src;
  std::string error;
  if (!ReadBins(f, src, error) || src.Points.size() != static_cast<size_t>(n) + 1)
  {
    return false; // bins narrower than the doubles can tell apart
  }
  // Each bin's colour from its middle, clamped as Make() clamps them.
  rgb.resize(3 * static_cast<size_t>(n));
  for (long long k = 0; k < n; ++k)
  {
    const double x0 = src.Points[k], x1 = src.Points[k + 1];
    double c[3];
    f->GetColor(x0 + 0.5 * (x1 - x0), c);
    for (int i = 0; i < 3; ++i)
    {
      rgb[3 * k + i] = static_cast<float>(
        c[i] > 0.0 ? (c[i] < MaximumLuminance ? c[i] : MaximumLuminance) : 0.0);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTransferFunction::BuildLinear(
  const std::vector<double>& x, const std::vector<Value>& values)
{
  this->X.clear();
  this->Left.clear();
  this->Right.clear();
  this->WithinTolerance = true;
  this->MeasuredDeviation = 0.0;
  this->Evaluations = 0;
  this->BuildSeconds = 0.0;
  if (x.empty() || x.size() != values.size() || !std::is_sorted(x.begin(), x.end()))
  {
    this->Finish();
    return false;
  }
  for (size_t j = 0; j < x.size(); ++j)
  {
    if (!this->X.empty() && this->X.back() == x[j])
    {
      this->Right.back() = values[j]; // a repeated x is a jump
      continue;
    }
    this->X.push_back(x[j]);
    this->Left.push_back(values[j]);
    this->Right.push_back(values[j]);
  }
  this->Finish();
  return true;
}

//------------------------------------------------------------------------------
void vtkPiecewiseTransferFunction::Finish()
{
  static std::atomic<unsigned long long> versions(0);
  this->Version = ++versions;
  const int n = static_cast<int>(this->X.size());
  this->P.clear();
  if (n > 0)
  {
    this->P.push_back(
      { this->X[0], this->Left[0], Value{ { 0, 0, 0 }, 0 }, -HUGE_VAL, this->X[0], false });
  }
  for (int j = 0; j < n; ++j)
  {
    // See Locate(): the last node is in the interval below it (n > 1).
    const double lo = j + 1 < n || n == 1 ? this->X[j] : std::nextafter(this->X[j], HUGE_VAL);
    const double hi = j + 1 < n ? this->X[j + 1] : HUGE_VAL;
    Interval iv{ this->X[j], this->Right[j], Value{ { 0, 0, 0 }, 0 }, lo, hi, false };
    if (j + 1 < n)
    {
      const double inv = 1.0 / (this->X[j + 1] - this->X[j]);
      const Value& b = this->Left[j + 1];
      for (int c = 0; c < 3; ++c)
      {
        iv.Slope.L[c] = (b.L[c] - iv.V0.L[c]) * inv;
      }
      iv.Slope.Tau = (b.Tau - iv.V0.Tau) * inv;
    }
    this->P.push_back(iv);
  }
  for (Interval& iv : this->P)
  {
    iv.Clear = iv.V0.Tau == 0.0 && iv.Slope.Tau == 0.0;
  }
  this->A.clear(); // BuildIntegrals() is asked for separately
  // Uniform cells over the breakpoint range, eight per breakpoint, each
  // holding the last breakpoint in an earlier cell. As CellOf() is monotone,
  // such a breakpoint is below every s of the cell: Locate() only steps
  // forward from it, and rarely more than once, so its branches predict
  // well.
  const int cells = std::max(64, 8 * n);
  this->Grid.assign(cells, 0);
  this->GridScale = 0.0;
  this->GridMax = cells - 1;
  if (n > 1)
  {
    this->GridScale = cells / (this->X[n - 1] - this->X[0]);
    if (!(this->GridScale < HUGE_VAL))
    {
      this->GridScale = 0.0; // a subnormal range: one cell, a linear search
    }
    int j = 0;
    for (int k = 0; k < cells; ++k)
    {
      while (j + 1 < n - 1 && this->CellOf(this->X[j + 1]) < k)
      {
        ++j;
      }
      this->Grid[k] = j;
    }
  }
  this->MaxTau = 0.0;
  for (size_t j = 0; j < this->X.size(); ++j)
  {
    this->MaxTau = std::max(this->MaxTau, std::max(this->Left[j].Tau, this->Right[j].Tau));
  }
  this->Transparent = !(this->MaxTau > 0.0);
}

//------------------------------------------------------------------------------
void vtkPiecewiseTransferFunction::BuildIntegrals()
{
  // Anchored at X[0] and accumulated interval by interval (each starts at
  // the last one's end values; its variation with the jump at its X0).
  this->A.assign(this->P.size(), Antiderivative{});
  for (size_t k = 0; k < this->P.size(); ++k)
  {
    const Interval& iv = this->P[k];
    Antiderivative& a = this->A[k];
    if (k > 1)
    {
      const Integral end = this->IntegralTo(static_cast<int>(k) - 2, iv.X0);
      a.Tau0 = end.Tau;
      std::copy(end.Emission, end.Emission + 3, a.E0);
      std::copy(end.Moment, end.Moment + 3, a.Q[0]);
      a.V0 = end.Variation;
    }
    if (k > 0)
    {
      const int j = static_cast<int>(k) - 1;
      for (int c = 0; c < 3; ++c)
      {
        a.V0 += std::abs(this->Right[j].L[c] - this->Left[j].L[c]);
      }
    }
    const Value& v = iv.V0;
    const Value& m = iv.Slope;
    a.Tau1 = v.Tau;
    a.Tau2 = 0.5 * m.Tau;
    a.V1 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      a.E1[c] = v.L[c] * v.Tau;
      a.E2[c] = 0.5 * (v.L[c] * m.Tau + m.L[c] * v.Tau);
      a.E3[c] = m.L[c] * m.Tau / 3.0;
      a.V1 += std::abs(m.L[c]);
      // L tau T = (E1 + 2 E2 d + 3 E3 d^2)(Tau0 + Tau1 d + Tau2 d^2), integrated.
      const double e[3] = { a.E1[c], 2.0 * a.E2[c], 3.0 * a.E3[c] };
      const double t[3] = { a.Tau0, a.Tau1, a.Tau2 };
      for (int p = 0; p < 5; ++p)
      {
        double sum = 0.0;
        for (int u = 0; u < 3; ++u)
        {
          if (p - u >= 0 && p - u < 3)
          {
            sum += e[u] * t[p - u];
          }
        }
        a.Q[p + 1][c] = sum / (p + 1);
      }
    }
  }
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTransferFunction::IsClear(double lo, double hi) const
{
  if (!(lo <= hi))
  {
    return false;
  }
  if (this->Transparent)
  {
    return true; // ForEachPiece() makes no pieces at all
  }
  // The intervals from lo's up to the one holding hi, each tau = 0 on it
  // (its pieces' ends, Left and Right included, then have tau = 0).
  for (int j = this->Locate(lo);; ++j)
  {
    const Interval& iv = this->P[j + 1];
    if (!iv.Clear)
    {
      return false;
    }
    if (hi <= iv.Hi)
    {
      return true;
    }
  }
}

//------------------------------------------------------------------------------
double vtkPiecewiseTransferFunction::GetMaximumLuminance() const
{
  double m = 0.0;
  for (size_t j = 0; j < this->X.size(); ++j)
  {
    for (int c = 0; c < 3; ++c)
    {
      m = std::max(m, std::max(this->Left[j].L[c], this->Right[j].L[c]));
    }
  }
  return m;
}

//------------------------------------------------------------------------------
int vtkPiecewiseTransferFunction::GetNumberOfJumps() const
{
  int jumps = 0;
  for (size_t j = 0; j < this->X.size(); ++j)
  {
    const Value& l = this->Left[j];
    const Value& r = this->Right[j];
    jumps += !(l.Tau == r.Tau && l.L[0] == r.L[0] && l.L[1] == r.L[1] && l.L[2] == r.L[2]);
  }
  return jumps;
}

//------------------------------------------------------------------------------
vtkPiecewiseTransferFunction vtkPiecewiseTransferFunction::Simplified(
  double colorTolerance, double relativeTauTolerance) const
{
  vtkPiecewiseTransferFunction out = *this;
  // |chord - v| <= tolerance * min(chord, v) for tau: the chord within
  // [v / (1 + e), v (1 + e)], so tau = 0 stays exactly 0 (transparent
  // regions keep their edges).
  const double e = relativeTauTolerance > 0.0 ? relativeTauTolerance : 0.0;
  out.MergeWithin([colorTolerance, e](const Value& v, double lo[4], double hi[4]) {
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = v.L[c] - colorTolerance;
      hi[c] = v.L[c] + colorTolerance;
    }
    lo[3] = v.Tau / (1.0 + e);
    hi[3] = v.Tau * (1.0 + e);
  });
  out.Finish();
  return out;
}
