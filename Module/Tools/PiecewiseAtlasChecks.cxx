// The atlas's checks on one regime's outcomes: the per-ray error measure,
// the insane-output flags, the documented bound of each Piecewise integrator
// (CheckBound: why each bound is what it is), the analytic transfer
// function's bounds (LinearTF::At, LinearTF::Bounds), the cell text
// (Describe) and the evaluation of a per-segment regime (Evaluate). The
// mesh regimes' evaluations are in PiecewiseAtlasMeshChecks.cxx.
#include "PiecewiseAtlasChecks.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <signal.h>
#include <sstream>

namespace PiecewiseAtlas
{
std::string Sci(double v, int digits)
{
  if (std::isnan(v))
  {
    return "NaN";
  }
  if (std::isinf(v))
  {
    return v > 0 ? "inf" : "-inf";
  }
  if (v == 0.0)
  {
    return "0";
  }
  std::ostringstream os;
  os << std::scientific << std::setprecision(digits) << v;
  return os.str();
}

//------------------------------------------------------------------------------
// The analytic transfer function (the bounds' side of LinearTF).
double LinearTF::Interp(
  const std::vector<double>& x, const double* v, int stride, double s, bool clamp)
{
  const size_t n = x.size();
  if (n == 0)
  {
    return 0.0;
  }
  if (s < x[0])
  {
    return clamp ? v[0] : 0.0;
  }
  if (s >= x[n - 1])
  {
    return (clamp || s == x[n - 1]) ? v[(n - 1) * stride] : 0.0;
  }
  const size_t j = std::upper_bound(x.begin(), x.end(), s) - x.begin(); // x[j-1] <= s < x[j]
  const double u = (s - x[j - 1]) / (x[j] - x[j - 1]);
  return v[(j - 1) * stride] + u * (v[j * stride] - v[(j - 1) * stride]);
}

std::array<double, 4> LinearTF::At(double s, int side) const
{
  const double e = side ? std::abs(s) * 1e-15 + 1e-300 : 0.0;
  const double x = side < 0 ? s - e : s + e;
  std::array<double, 4> r;
  for (int c = 0; c < 3; ++c)
  {
    r[c] = std::max(0.0, Interp(CX, C.empty() ? nullptr : &C[0][c], 3, x, Clamp));
  }
  // As the integrators evaluate it: opacity clamped into [0, 1], negative
  // colour to 0 (Documentation/optical-model.md), tau = opacity / unit.
  const double o = Interp(OX, O.empty() ? nullptr : O.data(), 1, x, Clamp);
  r[3] = std::min(1.0, std::max(0.0, o)) / Unit;
  return r;
}

void LinearTF::Bounds(const Ray& ray, double hb[3], double& light) const
{
  hb[0] = hb[1] = hb[2] = 0.0;
  light = 0.0;
  double T = 1.0;
  for (const Segment& g : ray)
  {
    // Bad lengths contribute nothing; non-finite scalars get no analytic bound.
    const double sf = g.Front[0], sb = g.Back[0];
    if (!(g.Length > 0.0 && g.Length < HUGE_VAL) || !std::isfinite(sf) || !std::isfinite(sb))
    {
      continue;
    }
    // The pieces: the segment cut at every colour and opacity node.
    std::vector<double> u = { 0.0, 1.0 };
    if (sf != sb)
    {
      for (const std::vector<double>* xs : { &CX, &OX })
      {
        for (double x : *xs)
        {
          const double w = (x - sf) / (sb - sf);
          if (w > 0.0 && w < 1.0)
          {
            u.push_back(w);
          }
        }
      }
    }
    std::sort(u.begin(), u.end());
    for (size_t k = 0; k + 1 < u.size(); ++k)
    {
      const double l = g.Length * (u[k + 1] - u[k]);
      if (!(l > 0.0))
      {
        continue;
      }
      // Piece ends, from the inside of the piece (jumps at unclamped ends).
      const int dir = sb > sf ? 1 : (sb < sf ? -1 : 0);
      const auto f = At(sf + u[k] * (sb - sf), dir), b = At(sf + u[k + 1] * (sb - sf), -dir);
      const double t = 0.5 * (f[3] + b[3]) * l;
      const double a = -std::expm1(-t);
      for (int c = 0; c < 3; ++c)
      {
        hb[c] += T * (std::isfinite(t) ? t / 12.0 : HUGE_VAL) * a * std::abs(b[c] - f[c]);
      }
      light += T * a;
      T *= std::exp(-t);
    }
  }
}

//------------------------------------------------------------------------------
// Per-ray measures.
RayError Relative(const std::array<float, 4>& x, const std::array<float, 4>& r)
{
  RayError e;
  const double ra = r[3];
  e.Alpha = ra > 0.0 ? std::abs(double(x[3]) - ra) / ra : std::abs(double(x[3]));
  for (int c = 0; c < 3; ++c)
  {
    const double d = std::abs(double(x[c]) - double(r[c]));
    const double den = r[c] > 0.0f ? double(r[c]) : (ra > 0.0 ? ra : 1.0);
    e.Color = std::max(e.Color, d / den);
  }
  return e;
}

void Inspect(const std::array<float, 4>& x, Flags& f)
{
  bool nan = false, inf = false, neg = false;
  for (float v : x)
  {
    nan = nan || std::isnan(v);
    inf = inf || std::isinf(v);
    if (v < 0.0f)
    {
      neg = true;
      f.Lowest = std::min(f.Lowest, double(v));
    }
  }
  f.NaN += nan;
  f.Inf += inf;
  f.Negative += neg;
  f.AlphaAbove1 += x[3] > 1.0f;
}

void Seen::Add(const std::array<float, 4>& x, const std::array<float, 4>& r)
{
  this->RefZero = this->RefZero && IsZero(r);
  Inspect(x, this->F);
  this->AllZero = this->AllZero && IsZero(x);
}

void Seen::Compare(double e)
{
  this->Worst = MaxOrNaN(this->Worst, e);
  ++this->Compared;
}

// Why the bounds are what they are (Documentation/integrators.md,
// adaptive.md; the table of Documentation/stability.md states them):
// - alpha, relative 1e-6 (EXACT, HOMOGENEOUS, PARTIAL): every kernel
//   computes a piece's alpha = 1 - e^(-t) exactly (t = the piece's optical
//   depth, linear tau); what is left is the float output's rounding, and
//   1e-6 is the accuracy requirement. 1e-30 absolute: alpha 0.
// - colour slack 1e-6 r_c + 1e-12 r_a + 1e-37: the same float rounding,
//   relative to the channel; a channel whose reference is 0 behind a lit
//   alpha rounds against r_a; below 1e-37 (float's smallest normal number
//   is 1.2e-38) a value counts as 0.
// - EXACT (Linear): the slack alone. The closed form is relative 1e-12
//   (measured 5.4e-15), so any larger difference is a bug.
// - HOMOGENEOUS: + hb = sum_i T_i (t_i/12) alpha_i |dL_i| per channel. The
//   kernel emits the thin-limit back share beta_h = (2 - r)/3, and
//   |beta(t, r) - beta(0, r)| <= t/12 for all t and r, so a piece's colour
//   errs by at most (t/12) alpha |L_b - L_f|, seen through the transmittance
//   T_i in front of it. Constant pieces (cell scalars, a constant field) are
//   exact: the slack alone (`exactPieces`; the mesh checks pass EXACT). With
//   no analytic transfer function to compute hb from (multi-component
//   regimes, regimes whose pieces are the question, meshes) the colour is
//   only checked for sanity.
// - PARTIAL (PartialPre): + 1e-4 light L_max (L_max = 1: every regime's
//   colours lie in [0, 1]). The kernel tabulates beta;
//   the table's interpolation error |d beta| is measured <= 1.8e-5 for mean
//   optical depths t <= 1e4 (larger only in the last cells, t >~ 1e5, where
//   the piece is opaque). A piece errs by alpha_i |dL_i| |d beta| <=
//   alpha_i L_max |d beta|, and the pieces add with weights T_i, whose sum
//   sum_i T_i alpha_i is `lightAlpha`: 1e-4 is 5x the measured table error.
// - ADAPTIVE (Adaptive1024): absolute 1/1024 in every channel and alpha:
//   the integrator's contract (every pixel within Tolerance, adaptive.md),
//   built here with Tolerance 1/1024.
// - SANE (Pre, Quadrature4) and the others: no bound holds in every regime
//   (Pre's table errs second order in its grid spacing, most at narrow
//   spikes; midpoint quadrature errs O(1/N) per node crossed and misses
//   features narrower than l/N): the caller asserts sanity, the error is
//   reported.
std::string CheckBound(BoundKind kind, const std::array<float, 4>& x,
  const std::array<float, 4>& r, const double* hb, double lightAlpha, double lmax,
  bool exactPieces)
{
  std::ostringstream why;
  const double ra = r[3];
  auto alphaOk = [&](double rel) {
    return std::abs(double(x[3]) - ra) <= rel * ra + 1e-30;
  };
  switch (kind)
  {
    case EXACT:
    case HOMOGENEOUS:
    case PARTIAL:
    {
      if (!alphaOk(1e-6))
      {
        why << "alpha " << x[3] << " vs reference " << r[3];
        break;
      }
      for (int c = 0; c < 3; ++c)
      {
        const double d = std::abs(double(x[c]) - double(r[c]));
        const double slack = 1e-6 * double(r[c]) + 1e-12 * ra + 1e-37;
        double allowed = slack;
        if (kind == HOMOGENEOUS && !exactPieces)
        {
          if (!hb)
          {
            continue; // no analytic bound: sanity only
          }
          allowed += hb[c];
        }
        else if (kind == PARTIAL)
        {
          allowed += 1e-4 * lightAlpha * lmax;
        }
        if (!(d <= allowed))
        {
          why << "channel " << c << ": " << x[c] << " vs reference " << r[c] << " (allowed "
              << Sci(allowed, 2) << ")";
          break;
        }
      }
      break;
    }
    case ADAPTIVE:
      for (int c = 0; c < 4; ++c)
      {
        if (!(std::abs(double(x[c]) - double(r[c])) <= 1.0 / 1024))
        {
          why << "channel " << c << ": " << x[c] << " vs reference " << r[c] << " (allowed 1/1024)";
          break;
        }
      }
      break;
    default:
      break;
  }
  return why.str();
}

bool Close(const std::array<float, 4>& a, const std::array<float, 4>& b, double tol)
{
  for (int c = 0; c < 4; ++c)
  {
    if (!(std::abs(double(a[c]) - double(b[c])) <= tol + tol * std::abs(double(b[c]))))
    {
      return false;
    }
  }
  return true;
}

/// The cell text: the error (or "transparent"), then what went wrong.
std::string Describe(const Outcome& o, const Seen& seen, bool comparable, int total)
{
  const Flags& f = seen.F;
  const double maxError = seen.Worst;
  std::vector<std::string> parts;
  if (o.CrashSignal && o.CrashInInitialize)
  {
    return "crash " + SignalName(o.CrashSignal) + " in Initialize";
  }
  if (seen.AllZero && total > 0)
  {
    parts.push_back(seen.RefZero ? "transparent" : "transparent (reference is not)");
  }
  else if (!comparable)
  {
    parts.push_back("n/a (no such model)");
  }
  else if (seen.Compared > 0 && !std::isnan(maxError))
  {
    parts.push_back(Sci(maxError));
  }
  if (f.NaN)
  {
    parts.push_back(f.NaN == total ? "NaN" : "NaN " + std::to_string(f.NaN) + "/" + std::to_string(total));
  }
  if (f.Inf)
  {
    parts.push_back("inf");
  }
  if (f.Negative)
  {
    parts.push_back("negative (" + Sci(f.Lowest, 1) + ")");
  }
  if (f.AlphaAbove1)
  {
    parts.push_back("alpha>1");
  }
  if (o.CrashSignal)
  {
    parts.push_back((o.CrashSignal == SIGALRM ? "" : "crash ") + SignalName(o.CrashSignal) +
      (o.CrashCount < total ? " " + std::to_string(o.CrashCount) + "/" + std::to_string(total) : ""));
  }
  if (o.Errors)
  {
    parts.push_back(std::to_string(o.Errors) + (o.Errors == 1 ? " error" : " errors"));
  }
  if (o.FilterErrors)
  {
    parts.push_back(std::to_string(o.FilterErrors) + " filter error");
  }
  if (o.Warnings)
  {
    parts.push_back(std::to_string(o.Warnings) + (o.Warnings == 1 ? " warning" : " warnings"));
  }
  if (o.Stray)
  {
    parts.push_back("printed message");
  }
  std::string text;
  for (size_t i = 0; i < parts.size(); ++i)
  {
    const bool message = parts[i].find("error") != std::string::npos ||
      parts[i].find("warning") != std::string::npos || parts[i] == "printed message";
    text += (i ? (message ? " + " : ", ") : "") + parts[i];
  }
  return text.empty() ? "-" : text;
}

Cell DescribedCell(
  const Integrator& info, const Outcome& o, const Seen& seen, bool comparable, int total)
{
  Cell cell;
  cell.MaxError = seen.Worst;
  cell.Text = Describe(o, seen, comparable, total);
  if (info.Bound == TRUTH && cell.Text.compare(0, 1, "0") == 0)
  {
    cell.Text = "truth" + cell.Text.substr(1);
  }
  return cell;
}

//------------------------------------------------------------------------------
// A per-segment regime. The error shown is against the reference wherever
// the regime compares (VTK's integrators not where VTK has no such model).
// Asserted for a Piecewise integrator: sane output, no printed message, the
// regime's error and warning events and validity, no crash, transparency
// where defined, the twin's result ray by ray (the defined answer: the same
// integrator on an equivalent input, within the regime's TwinTolerance: the
// two differ by rounding only), and the bound of CheckBound.
Cell Evaluate(const SegmentCase& c, const Integrator& info, const Outcome& o,
  const Outcome& ref)
{
  Seen seen;
  const int n = static_cast<int>(c.Rays.size());
  const bool comparable = c.VtkComparable || !info.Vtk;
  for (int i = 0; i < n; ++i)
  {
    if (o.Status[i] == 0)
    {
      seen.Add(o.Colors[i], ref.Colors[i]);
      if (c.CompareToReference && comparable && ref.Status[i] == 0)
      {
        const RayError e = Relative(o.Colors[i], ref.Colors[i]);
        seen.Compare(std::max(e.Alpha, e.Color));
      }
    }
  }
  Cell cell = DescribedCell(info, o, seen, comparable, n);
  if (info.Vtk)
  {
    return cell;
  }
  // Piecewise: assert.
  std::vector<std::string>& fail = cell.Failures;
  const std::string where = c.Group + " / " + c.Name + " / " + info.Name;
  if (seen.F.Any())
  {
    fail.push_back(where + ": non-finite, negative or alpha > 1 output");
  }
  if (o.Stray)
  {
    fail.push_back(where + ": a message was printed instead of reported as an event: " +
      o.FirstMessage);
  }
  if (o.Errors != c.ExpectErrors)
  {
    fail.push_back(where + ": " + std::to_string(o.Errors) + " error events, expected " +
      std::to_string(c.ExpectErrors) + (o.FirstMessage.empty() ? "" : " (" + o.FirstMessage + ")"));
  }
  if (o.Warnings != c.ExpectWarnings)
  {
    fail.push_back(where + ": " + std::to_string(o.Warnings) + " warning events, expected " +
      std::to_string(c.ExpectWarnings));
  }
  if (c.ExpectInvalid == o.Valid)
  {
    fail.push_back(where + (c.ExpectInvalid ? ": valid after a bad Initialize" : ": invalid after Initialize"));
  }
  if (o.CrashSignal)
  {
    fail.push_back(where + ": crash " + SignalName(o.CrashSignal) +
      (o.CrashInInitialize ? " in Initialize" : " on " + std::to_string(o.CrashCount) + " of " +
        std::to_string(n) + " rays"));
  }
  int opaque = 0, twinBad = 0, boundBad = 0;
  std::string firstOpaque, firstTwin, firstBound;
  for (int i = 0; i < n; ++i)
  {
    if (o.Status[i] != 0)
    {
      continue;
    }
    const auto& x = o.Colors[i];
    if (c.ExpectTransparent && !IsZero(x) && !opaque++)
    {
      firstOpaque = "ray " + std::to_string(i);
    }
    if (c.Twin && i < static_cast<int>(o.TwinColors.size()) &&
      !Close(x, o.TwinColors[i], c.TwinTolerance) && !twinBad++)
    {
      std::ostringstream os;
      os << "ray " << i << ": (" << x[0] << ", " << x[1] << ", " << x[2] << ", " << x[3]
         << ") instead of (" << o.TwinColors[i][0] << ", " << o.TwinColors[i][1] << ", "
         << o.TwinColors[i][2] << ", " << o.TwinColors[i][3] << ")";
      firstTwin = os.str();
    }
    if (c.CompareToReference && ref.Status[i] == 0)
    {
      double hb[3], light = 0.0;
      const double* hbp = nullptr;
      if (c.Analytic)
      {
        c.Analytic->Bounds(c.Rays[i], hb, light);
        hbp = hb;
      }
      // PartialPre's weight: sum T_i alpha_i, at least the reference's alpha
      // (all there is without an analytic function).
      light = std::max(light, double(ref.Colors[i][3]));
      const std::string why =
        CheckBound(info.Bound, x, ref.Colors[i], hbp, light, c.Lmax, false);
      if (!why.empty() && !boundBad++)
      {
        firstBound = "ray " + std::to_string(i) + ": " + why;
      }
    }
  }
  auto of = [n](int k) { return std::to_string(k) + " of " + std::to_string(n) + " rays"; };
  if (opaque)
  {
    fail.push_back(where + ": " + of(opaque) + " not transparent; first " + firstOpaque);
  }
  if (twinBad)
  {
    fail.push_back(where + ": " + of(twinBad) + " differ from the defined answer (" + c.TwinText +
      "); first " + firstTwin);
  }
  if (boundBad)
  {
    fail.push_back(where + ": " + of(boundBad) + " outside the bound (" + info.BoundText +
      "); first " + firstBound);
  }
  MarkFailed(cell);
  return cell;
}
} // namespace PiecewiseAtlas
