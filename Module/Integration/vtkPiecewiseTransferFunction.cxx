#include "vtkPiecewiseTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"

#include <array>
#include <cmath>
#include <limits>

namespace
{
// tau beyond this is "opaque" for every length that matters; keeps products
// like tau*l and the kernels' squares finite (opacity 1 in the per-unit model
// would be +inf).
constexpr double MaximumTau = 1e30;
// Luminance cap: HDR is allowed, overflow to infinity is not.
constexpr double MaximumLuminance = 1e30;
// Bisection depth limit: a step (sharpness 1) is resolved to 2^-24 of its
// node interval.
constexpr int MaximumDepth = 24;

// One VTK function (colour, gray or opacity) as the model sees it.
struct Source
{
  vtkColorTransferFunction* Color = nullptr;
  vtkPiecewiseFunction* Function = nullptr;
  double Range[2] = { 0.0, 0.0 };
  bool KnownLinear = true; // every interval linear in the scalar as VTK evaluates it

  void Eval(double s, double out[3]) const
  {
    if (this->Color)
    {
      this->Color->GetColor(s, out);
    }
    else if (this->Function)
    {
      out[0] = out[1] = out[2] = this->Function->GetValue(s);
    }
    else
    {
      out[0] = out[1] = out[2] = 0.0; // absent: no emission / no attenuation
    }
  }
  // One-sided limits at s. Outside its range VTK returns the end node's
  // value when clamping, else zero; ask VTK itself there, since its value at
  // the end node can differ slightly (Lab round trip) from the clamped one.
  void Limits(double s, double left[3], double right[3]) const
  {
    this->Eval(s, right);
    left[0] = right[0];
    left[1] = right[1];
    left[2] = right[2];
    // The nearest doubles outside: any point outside gives the same value,
    // and these stay finite (s +- |s| would overflow for huge nodes).
    const double below = std::nextafter(s, -HUGE_VAL), above = std::nextafter(s, HUGE_VAL);
    if (s == this->Range[0] && std::isfinite(below))
    {
      this->Eval(below, left);
    }
    if (s == this->Range[1] && std::isfinite(above))
    {
      this->Eval(above, right);
    }
  }
};

struct Builder
{
  Source ColorSource;
  Source OpacitySource;
  double UnitDistance = 1.0;
  int Model = vtkPiecewiseTransferFunction::Extinction;
  double Tolerance = 1e-6;

  double Tau(double opacity) const
  {
    // Opacities outside [0,1] (and NaN) get a defined meaning: clamped.
    const double o = opacity > 0.0 ? (opacity < 1.0 ? opacity : 1.0) : 0.0;
    double tau = this->Model == vtkPiecewiseTransferFunction::OpacityPerUnitDistance
      ? -std::log1p(-o) / this->UnitDistance
      : o / this->UnitDistance;
    return tau < MaximumTau ? tau : MaximumTau;
  }
  vtkPiecewiseTransferFunction::Value Make(const double rgb[3], const double opacity[3]) const
  {
    vtkPiecewiseTransferFunction::Value v;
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
  vtkPiecewiseTransferFunction::Value Exact(double s) const
  {
    double rgb[3], o[3];
    this->ColorSource.Eval(s, rgb);
    this->OpacitySource.Eval(s, o);
    return this->Make(rgb, o);
  }
  bool KnownLinear() const
  {
    return this->ColorSource.KnownLinear && this->OpacitySource.KnownLinear &&
      this->Model == vtkPiecewiseTransferFunction::Extinction;
  }
  // Deviation of the exact function from the chord, in the tolerance's units.
  double Deviation(const vtkPiecewiseTransferFunction::Value& exact,
    const vtkPiecewiseTransferFunction::Value& chord) const
  {
    double d = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      d = std::max(d, std::abs(exact.L[c] - chord.L[c]));
    }
    // Compare attenuation per unit distance: opacity units in VTK's model,
    // relative above 1 in the per-unit-distance model where tau is unbounded.
    const double t = exact.Tau * this->UnitDistance, tc = chord.Tau * this->UnitDistance;
    return std::max(d, std::abs(t - tc) / std::max(1.0, t));
  }
};

void ReadNodes(vtkColorTransferFunction* f, std::vector<double>& x, Source& src)
{
  const int n = f->GetSize();
  for (int i = 0; i < n; ++i)
  {
    double v[6];
    f->GetNodeValue(i, v);
    if (std::isfinite(v[0]))
    {
      x.push_back(v[0]);
    }
    if (v[4] != 0.5 || v[5] != 0.0)
    {
      src.KnownLinear = false;
    }
  }
  if (f->GetColorSpace() != VTK_CTF_RGB || f->GetScale() != VTK_CTF_LINEAR)
  {
    src.KnownLinear = false;
  }
}

void ReadNodes(vtkPiecewiseFunction* f, std::vector<double>& x, Source& src)
{
  const int n = f->GetSize();
  for (int i = 0; i < n; ++i)
  {
    double v[4];
    f->GetNodeValue(i, v);
    if (std::isfinite(v[0]))
    {
      x.push_back(v[0]);
    }
    if (v[2] != 0.5 || v[3] != 0.0)
    {
      src.KnownLinear = false;
    }
  }
  if (f->GetUseLogScale())
  {
    src.KnownLinear = false;
  }
}
} // namespace

//------------------------------------------------------------------------------
bool vtkPiecewiseTransferFunction::Build(vtkColorTransferFunction* color,
  vtkPiecewiseFunction* gray, vtkPiecewiseFunction* opacity, double unitDistance,
  int opacityModel, double tolerance, std::string* error)
{
  this->X.clear();
  this->Left.clear();
  this->Right.clear();
  this->Finish();
  this->WithinTolerance = true;
  auto fail = [error](const char* why) {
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

  std::vector<double> nodes;
  if (color)
  {
    b.ColorSource.Color = color;
    color->GetRange(b.ColorSource.Range);
    ReadNodes(color, nodes, b.ColorSource);
  }
  else if (gray)
  {
    b.ColorSource.Function = gray;
    gray->GetRange(b.ColorSource.Range);
    ReadNodes(gray, nodes, b.ColorSource);
  }
  if (opacity)
  {
    b.OpacitySource.Function = opacity;
    opacity->GetRange(b.OpacitySource.Range);
    ReadNodes(opacity, nodes, b.OpacitySource);
  }
  if (nodes.empty())
  {
    return fail("the transfer functions have no finite node");
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());

  // Breakpoint values, one-sided where a range ends without clamping; the
  // raw (unclamped) values too, for the clamping cuts below.
  std::vector<Value> left(nodes.size()), right(nodes.size());
  std::vector<std::array<double, 4>> rawLeft(nodes.size()), rawRight(nodes.size());
  for (size_t j = 0; j < nodes.size(); ++j)
  {
    double cl[3], cr[3], ol[3], orr[3];
    b.ColorSource.Limits(nodes[j], cl, cr);
    b.OpacitySource.Limits(nodes[j], ol, orr);
    left[j] = b.Make(cl, ol);
    right[j] = b.Make(cr, orr);
    rawLeft[j] = { cl[0], cl[1], cl[2], ol[0] };
    rawRight[j] = { cr[0], cr[1], cr[2], orr[0] };
  }
  if (b.KnownLinear())
  {
    // VTK's functions are linear between the nodes, but clamping colours at
    // 0 and opacities into [0, 1] puts a kink where a linear stretch crosses
    // a limit: cut there exactly, so the model stays exact.
    std::vector<double> nx;
    std::vector<Value> nl, nr;
    for (size_t j = 0; j < nodes.size(); ++j)
    {
      nx.push_back(nodes[j]);
      nl.push_back(left[j]);
      nr.push_back(right[j]);
      if (j + 1 == nodes.size())
      {
        break;
      }
      std::vector<double> ts;
      for (int ch = 0; ch < 4; ++ch)
      {
        for (double level : { 0.0, 1.0 })
        {
          if (ch < 3 && level == 1.0)
          {
            continue; // colours are only clamped at 0
          }
          const double p = rawRight[j][ch] - level, q = rawLeft[j + 1][ch] - level;
          if ((p < 0.0 && q > 0.0) || (p > 0.0 && q < 0.0))
          {
            ts.push_back(p / (p - q));
          }
        }
      }
      std::sort(ts.begin(), ts.end());
      for (double t : ts)
      {
        double rgb[3], o[3];
        for (int ch = 0; ch < 3; ++ch)
        {
          rgb[ch] = rawRight[j][ch] + t * (rawLeft[j + 1][ch] - rawRight[j][ch]);
        }
        o[0] = o[1] = o[2] = rawRight[j][3] + t * (rawLeft[j + 1][3] - rawRight[j][3]);
        const double x = nodes[j] + t * (nodes[j + 1] - nodes[j]);
        if (x > nx.back() && x < nodes[j + 1])
        {
          const Value v = b.Make(rgb, o);
          nx.push_back(x);
          nl.push_back(v);
          nr.push_back(v);
        }
      }
    }
    nodes.swap(nx);
    left.swap(nl);
    right.swap(nr);
  }

  // Refine each interval by bisection until the chord meets the tolerance.
  const bool linear = b.KnownLinear();
  static const double probes[] = { 0.125, 0.375, 0.5, 0.625, 0.875 };
  struct Interval
  {
    double X0, X1;
    Value V0, V1;
    int Depth;
  };
  // A budget per node interval, so that a function no chord can follow
  // (discontinuous, or noisy at the tolerance's scale) cannot take 2^24
  // points per interval: the intervals share MaximumRefinedBreakpoints.
  const size_t budget = std::max<size_t>(
    64, MaximumRefinedBreakpoints / std::max<size_t>(1, nodes.size()));
  this->WithinTolerance = true;
  for (size_t j = 0; j < nodes.size(); ++j)
  {
    this->X.push_back(nodes[j]);
    this->Left.push_back(left[j]);
    this->Right.push_back(right[j]);
    if (j + 1 == nodes.size() || linear)
    {
      continue;
    }
    // Level by level, so that a budget cut leaves the interval evenly
    // refined; the leaves are emitted in ascending order at the end.
    std::vector<Interval> level = { { nodes[j], nodes[j + 1], right[j], left[j + 1], 0 } };
    std::vector<Interval> next, leaves;
    while (!level.empty())
    {
      next.clear();
      for (const Interval& iv : level)
      {
        double worst = 0.0;
        for (double t : probes)
        {
          const double s = iv.X0 + t * (iv.X1 - iv.X0);
          worst = std::max(worst, b.Deviation(b.Exact(s), Blend(iv.V0, iv.V1, t)));
        }
        const double mid = 0.5 * (iv.X0 + iv.X1);
        if (worst <= b.Tolerance || iv.Depth >= MaximumDepth || !(mid > iv.X0 && mid < iv.X1))
        {
          leaves.push_back(iv);
          continue;
        }
        const Value vm = b.Exact(mid);
        next.push_back({ iv.X0, mid, iv.V0, vm, iv.Depth + 1 });
        next.push_back({ mid, iv.X1, vm, iv.V1, iv.Depth + 1 });
      }
      if (leaves.size() + next.size() > budget)
      {
        // Over budget: the intervals that would split stay as they are.
        this->WithinTolerance = false;
        for (size_t q = 0; q + 1 < next.size(); q += 2)
        {
          leaves.push_back({ next[q].X0, next[q + 1].X1, next[q].V0, next[q + 1].V1, 0 });
        }
        break;
      }
      level.swap(next);
    }
    std::sort(leaves.begin(), leaves.end(),
      [](const Interval& a, const Interval& c) { return a.X0 < c.X0; });
    for (const Interval& iv : leaves)
    {
      if (iv.X0 != nodes[j])
      {
        this->X.push_back(iv.X0);
        this->Left.push_back(iv.V0);
        this->Right.push_back(iv.V0);
      }
    }
  }
  this->Finish();
  return true;
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTransferFunction::BuildLinear(
  const std::vector<double>& x, const std::vector<Value>& values)
{
  this->X.clear();
  this->Left.clear();
  this->Right.clear();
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
  const int n = static_cast<int>(this->X.size());
  this->P.clear();
  if (n > 0)
  {
    this->P.push_back({ this->X[0], this->Left[0], Value{ { 0, 0, 0 }, 0 }, false });
  }
  for (int j = 0; j < n; ++j)
  {
    Interval iv{ this->X[j], this->Right[j], Value{ { 0, 0, 0 }, 0 }, false };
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
  // Uniform cells over the breakpoint range, eight per breakpoint, each
  // remembering the last breakpoint at or below its start: Locate() then
  // rarely needs a step, so its branches predict well.
  const int cells = std::max(64, 8 * n);
  this->Grid.assign(cells, 0);
  this->GridScale = 0.0;
  this->GridMax = cells - 1;
  if (n > 1)
  {
    const double x0 = this->X[0], width = this->X[n - 1] - x0;
    this->GridScale = cells / width;
    int j = 0;
    for (int k = 0; k < cells; ++k)
    {
      const double start = x0 + width * k / cells;
      while (j + 1 < n - 1 && this->X[j + 1] <= start)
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
vtkPiecewiseTransferFunction vtkPiecewiseTransferFunction::Simplified(
  double colorTolerance, double relativeTauTolerance) const
{
  const int n = static_cast<int>(this->X.size());
  vtkPiecewiseTransferFunction out;
  if (n <= 2)
  {
    out = *this;
    return out;
  }
  // Does the chord from breakpoint i (leaving it) to k (arriving) stay
  // within the tolerances at every breakpoint strictly between?
  auto chordFits = [&](int i, int k) {
    for (int m = i + 1; m < k; ++m)
    {
      if (!(this->Left[m].Tau == this->Right[m].Tau && this->Left[m].L[0] == this->Right[m].L[0] &&
            this->Left[m].L[1] == this->Right[m].L[1] && this->Left[m].L[2] == this->Right[m].L[2]))
      {
        return false; // a jump stays
      }
      const Value c =
        Blend(this->Right[i], this->Left[k], (this->X[m] - this->X[i]) / (this->X[k] - this->X[i]));
      const Value& v = this->Right[m];
      for (int ch = 0; ch < 3; ++ch)
      {
        if (std::abs(c.L[ch] - v.L[ch]) > colorTolerance)
        {
          return false;
        }
      }
      if (std::abs(c.Tau - v.Tau) > relativeTauTolerance * std::min(c.Tau, v.Tau))
      {
        return false;
      }
    }
    return true;
  };
  // Greedy: from each kept breakpoint, reach as far as a chord fits.
  int i = 0;
  out.X.push_back(this->X[0]);
  out.Left.push_back(this->Left[0]);
  out.Right.push_back(this->Right[0]);
  while (i < n - 1)
  {
    int k = i + 1;
    while (k + 1 < n && chordFits(i, k + 1))
    {
      ++k;
    }
    out.X.push_back(this->X[k]);
    out.Left.push_back(this->Left[k]);
    out.Right.push_back(this->Right[k]);
    i = k;
  }
  out.Finish();
  return out;
}
