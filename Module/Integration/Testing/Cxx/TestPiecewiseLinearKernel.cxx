// Tests vtkPiecewiseLinearKernel against independent long double references:
// erfcx and Dawson on dense grids, and the piece weights against adaptive
// Gauss-Kronrod quadrature of their defining integrals.

#include "PiecewiseTestSupport.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseLinearKernel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

namespace
{
typedef long double ld;

//------------------------------------------------------------------------------
// Long double references.

/// erfcx asymptotic series, summed to its smallest term (x >= ~10).
ld ErfcxAsymRef(ld x)
{
  const ld y = 1.0L / (2.0L * x * x);
  ld term = 1.0L, sum = 1.0L;
  for (int k = 1; k < 1000; ++k)
  {
    const ld next = -term * (2 * k - 1) * y;
    if (std::fabs(next) >= std::fabs(term) || std::fabs(next) < 1e-24L)
    {
      break;
    }
    term = next;
    sum += term;
  }
  return sum / (x * std::sqrt(3.14159265358979323846264338327950288L));
}

ld ErfcxRef(ld x)
{
  if (x < 0)
  {
    return 2.0L * std::exp(x * x) - ErfcxRef(-x);
  }
  return x <= 26 ? std::exp(x * x) * std::erfc(x) : ErfcxAsymRef(x);
}

/// Dawson asymptotic series, summed to its smallest term (x >= ~10).
ld DawsonAsymRef(ld x)
{
  const ld y = 1.0L / (2.0L * x * x);
  ld term = 1.0L, sum = 1.0L;
  for (int k = 1; k < 1000; ++k)
  {
    const ld next = term * (2 * k - 1) * y;
    if (next >= term || next < 1e-24L)
    {
      break;
    }
    term = next;
    sum += term;
  }
  return sum / (2.0L * x);
}

/// Dawson from e^{-x^2} sum x^{2n+1}/(n!(2n+1)) (positive terms).
ld DawsonSeriesRef(ld x)
{
  const ld x2 = x * x;
  ld p = x, sum = x;
  for (int n = 1; n < 100000; ++n)
  {
    p *= x2 / n;
    const ld t = p / (2 * n + 1);
    sum += t;
    if (n > x2 && t < 1e-23L * sum)
    {
      break;
    }
  }
  return std::exp(-x2) * sum;
}

ld DawsonRef(ld x)
{
  if (x < 0)
  {
    return -DawsonRef(-x);
  }
  return x < 10 ? DawsonSeriesRef(x) : DawsonAsymRef(x);
}

double RelErr(double v, ld ref)
{
  if (ref == 0)
  {
    return v == 0 ? 0.0 : std::numeric_limits<double>::infinity();
  }
  return static_cast<double>(std::fabs((static_cast<ld>(v) - ref) / ref));
}

//------------------------------------------------------------------------------
// Adaptive Gauss-Kronrod (7/15) quadrature in long double.

const ld kXgk[8] = { 0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
  0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
  0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
  0.207784955007898467600689403773245L, 0.000000000000000000000000000000000L };
const ld kWgk[8] = { 0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
  0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
  0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
  0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L };
const ld kWg[4] = { 0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
  0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L };

struct PieceIntegrand
{
  ld A, D;
  // Returns the two integrands (1-u)(a+du)e^{-T} and u(a+du)e^{-T}.
  void operator()(ld u, ld& f, ld& g) const
  {
    const ld w = (A + D * u) * std::exp(-(A * u + 0.5L * D * u * u));
    f = (1 - u) * w;
    g = u * w;
  }
};

void GK15(const PieceIntegrand& fn, ld lo, ld hi, ld res[2], ld err[2])
{
  const ld c = 0.5L * (lo + hi), h = 0.5L * (hi - lo);
  ld k[2] = { 0, 0 }, g[2] = { 0, 0 };
  for (int j = 0; j < 8; ++j)
  {
    ld f1, g1;
    if (j == 7)
    {
      fn(c, f1, g1);
      k[0] += kWgk[7] * f1;
      k[1] += kWgk[7] * g1;
      g[0] += kWg[3] * f1;
      g[1] += kWg[3] * g1;
      continue;
    }
    ld f2, g2;
    fn(c - h * kXgk[j], f1, g1);
    fn(c + h * kXgk[j], f2, g2);
    k[0] += kWgk[j] * (f1 + f2);
    k[1] += kWgk[j] * (g1 + g2);
    if (j % 2 == 1)
    {
      g[0] += kWg[j / 2] * (f1 + f2);
      g[1] += kWg[j / 2] * (g1 + g2);
    }
  }
  for (int i = 0; i < 2; ++i)
  {
    res[i] = k[i] * h;
    err[i] = std::fabs((k[i] - g[i]) * h);
  }
}

/// Adaptive bisection until both error estimates are below tol times the
/// corresponding running global estimate (both integrands are positive).
void Adapt(const PieceIntegrand& fn, ld lo, ld hi, const ld scale[2], ld out[2], int depth)
{
  ld res[2], err[2];
  GK15(fn, lo, hi, res, err);
  const ld tol = 1e-17L;
  if (depth > 60 || (err[0] <= tol * scale[0] && err[1] <= tol * scale[1]))
  {
    out[0] += res[0];
    out[1] += res[1];
    return;
  }
  const ld mid = 0.5L * (lo + hi);
  Adapt(fn, lo, mid, scale, out, depth + 1);
  Adapt(fn, mid, hi, scale, out, depth + 1);
}

/// Reference wFront, wBack for finite a, b >= 0.
void WeightsRef(double a, double b, ld& wf, ld& wb)
{
  const PieceIntegrand fn = { static_cast<ld>(a), static_cast<ld>(b) - static_cast<ld>(a) };
  // The emission is concentrated where T(u) is below ~40; cut [0,1] at
  // T = 1, 5, 20, 45 so each part is smooth on its own scale.
  std::vector<ld> cuts(1, 0.0L);
  for (ld level : { 1.0L, 5.0L, 20.0L, 45.0L })
  {
    // For b >= a T is convex; for b < a, T(u) >= a u / 2, so u = 2 level / a
    // bounds the crossing from above.
    ld u;
    if (fn.D >= 0)
    {
      u = 2 * level / (fn.A + std::sqrt(fn.A * fn.A + 2 * fn.D * level));
    }
    else
    {
      u = 2 * level / fn.A;
    }
    if (u < 1 && u > cuts.back())
    {
      cuts.push_back(u);
    }
  }
  cuts.push_back(1.0L);
  // Rough scale for the relative tolerance: one coarse pass.
  ld scale[2] = { 0, 0 };
  for (size_t i = 0; i + 1 < cuts.size(); ++i)
  {
    ld res[2], err[2];
    GK15(fn, cuts[i], cuts[i + 1], res, err);
    scale[0] += res[0];
    scale[1] += res[1];
  }
  ld out[2] = { 0, 0 };
  for (size_t i = 0; i + 1 < cuts.size(); ++i)
  {
    Adapt(fn, cuts[i], cuts[i + 1], scale, out, 0);
  }
  wf = out[0];
  wb = out[1];
}

//------------------------------------------------------------------------------
struct Stats
{
  double MaxErr = 0.0;
  double At = 0.0;
  double At2 = 0.0;
  void Add(double err, double x, double y = 0.0)
  {
    if (err > this->MaxErr)
    {
      this->MaxErr = err;
      this->At = x;
      this->At2 = y;
    }
  }
};

void CheckSpecial(const std::vector<double>& xs)
{
  Stats se, sd, sen, sdn;
  const double tol = 2e-14;
  for (double x : xs)
  {
    const double ve = vtkPiecewiseLinearKernel::Erfcx(x);
    const double ee = RelErr(ve, ErfcxRef(x));
    se.Add(ee, x);
    if (!(ee <= tol))
    {
      PiecewiseTest::Fail() << "Erfcx(" << x << ") = " << ve << " rel err " << ee;
    }
    const double vd = vtkPiecewiseLinearKernel::Dawson(x);
    const double ed = RelErr(vd, DawsonRef(x));
    sd.Add(ed, x);
    if (!(ed <= tol))
    {
      PiecewiseTest::Fail() << "Dawson(" << x << ") = " << vd << " rel err " << ed;
    }
    // Oddness of Dawson is exact by construction; check it anyway.
    if (vtkPiecewiseLinearKernel::Dawson(-x) != -vd)
    {
      PiecewiseTest::Fail() << "Dawson(" << -x << ") != -Dawson(" << x << ")";
    }
    // Negative erfcx: only reported, its accuracy is bounded by exp().
    if (x > 0 && x < 26)
    {
      sen.Add(RelErr(vtkPiecewiseLinearKernel::Erfcx(-x), ErfcxRef(-static_cast<ld>(x))), -x);
    }
  }
  std::cout << "Erfcx  max rel err " << se.MaxErr << " at x = " << se.At << "\n";
  std::cout << "Dawson max rel err " << sd.MaxErr << " at x = " << sd.At << "\n";
  std::cout << "Erfcx(x<0, |x|<26) max rel err " << sen.MaxErr << " at x = " << sen.At
            << " (not asserted)\n";
}

void CheckReferences()
{
  // The references switch formulas; make sure both agree where they overlap,
  // which also validates expl*erfcl and the series independently.
  double me = 0.0, md = 0.0;
  for (ld x = 10; x <= 26; x += 0.37L)
  {
    me = std::max(me, RelErr(static_cast<double>(ErfcxAsymRef(x)), std::exp(x * x) * std::erfc(x)));
  }
  for (ld x = 8; x <= 14; x += 0.13L)
  {
    md = std::max(md, RelErr(static_cast<double>(DawsonAsymRef(x)), DawsonSeriesRef(x)));
  }
  // The double cast limits the visible agreement to ~1e-16.
  if (!(me < 3e-16) || !(md < 3e-16))
  {
    PiecewiseTest::Fail() << "Reference self-check failed: erfcx " << me << " dawson " << md;
  }
  // Known values: erfcx(1) = e erfc(1), F(1).
  if (RelErr(vtkPiecewiseLinearKernel::Erfcx(1.0), 0.42758357615580700442L) > 2e-16 ||
    RelErr(vtkPiecewiseLinearKernel::Dawson(1.0), 0.53807950691276841914L) > 2e-16)
  {
    PiecewiseTest::Fail() << "Known values erfcx(1), F(1) wrong";
  }
}

struct WeightStats
{
  Stats F, B, A, Sum;
  long Count = 0;
};

void CheckWeights(double a, double b, WeightStats& st)
{
  double wf = -1, wb = -1;
  const double alpha = vtkPiecewiseLinearKernel::Weights(a, b, wf, wb);
  ++st.Count;
  auto report = [&](const char* what, double err) {
    PiecewiseTest::Fail() << std::setprecision(17) << "Weights(a=" << a << ", b=" << b << "): " << what << " err " << err
              << " (wFront=" << wf << " wBack=" << wb << " alpha=" << alpha << ")";
  };
  if (!std::isfinite(wf) || !std::isfinite(wb) || !std::isfinite(alpha) || wf < 0 || wb < 0 ||
    alpha < 0 || alpha > 1)
  {
    report("range", 0);
    return;
  }
  if (a == 0 && b == 0)
  {
    if (wf != 0 || wb != 0 || alpha != 0)
    {
      report("zero piece", 0);
    }
    return;
  }
  ld rf, rb;
  WeightsRef(a, b, rf, rb);
  const ld ra = -std::expm1(-0.5L * (static_cast<ld>(a) + static_cast<ld>(b)));
  const double tol = 1e-12;
  const double ef = RelErr(wf, rf), eb = RelErr(wb, rb), ea = RelErr(alpha, ra);
  if (rf > 1e-300L)
  {
    st.F.Add(ef, a, b);
    if (!(ef <= tol))
    {
      report("wFront", ef);
    }
  }
  if (rb > 1e-300L)
  {
    st.B.Add(eb, a, b);
    if (!(eb <= tol))
    {
      report("wBack", eb);
    }
  }
  if (ra > 1e-300L)
  {
    st.A.Add(ea, a, b);
    if (!(ea <= tol))
    {
      report("alpha", ea);
    }
    const double es =
      static_cast<double>(std::fabs((static_cast<ld>(wf) + wb - alpha) / static_cast<ld>(alpha)));
    st.Sum.Add(es, a, b);
    if (!(es <= 1e-14))
    {
      report("wFront+wBack-alpha", es);
    }
  }
}

void CheckInfinite()
{
  const double inf = std::numeric_limits<double>::infinity();
  const double vals[] = { 0.0, 1e-12, 1.0, 1e6, inf };
  for (double v : vals)
  {
    for (int swap = 0; swap < 2; ++swap)
    {
      const double a = swap ? v : inf, b = swap ? inf : v;
      double wf = -1, wb = -1;
      const double alpha = vtkPiecewiseLinearKernel::Weights(a, b, wf, wb);
      if (wf != 1 || wb != 0 || alpha != 1)
      {
        PiecewiseTest::Fail() << "Weights(a=" << a << ", b=" << b << ") = " << wf << ", " << wb
                              << ", " << alpha << "; expected 1, 0, 1";
      }
    }
  }
  // Far outside the contract: only require sane, NaN-free output.
  const double odd[][2] = { { 1e300, 1e300 }, { 1e300, 0 }, { 0, 1e300 }, { 1e300, 1 },
    { -1, 2 }, { std::nan(""), 1 }, { 1, std::nan("") } };
  for (const auto& p : odd)
  {
    double wf = -1, wb = -1;
    const double alpha = vtkPiecewiseLinearKernel::Weights(p[0], p[1], wf, wb);
    if (!(wf >= 0 && wb >= 0 && alpha >= 0 && alpha <= 1 && wf <= alpha && wb <= alpha))
    {
      PiecewiseTest::Fail() << "Weights(a=" << p[0] << ", b=" << p[1] << ") = " << wf << ", " << wb << ", "
                << alpha << ": invalid";
    }
  }
}
}

//------------------------------------------------------------------------------
/// The series' truncation: the weights from the first `terms` terms and
/// from all of them (to 200, far past where they vanish for a + b <= 1), in
/// long double; the larger relative difference of the two weights.
ld SeriesTruncation(double a, double b, int terms)
{
  const ld A = a, B = b, D = B - A;
  ld c0 = 1, cm = 0, part[2] = { 0, 0 }, all[2] = { 0, 0 };
  for (int n = 0; n < 200; ++n)
  {
    const ld wb = c0 * (A + (n + 2) * B) / ((n + 2) * (n + 3));
    const ld wf = c0 * (2 * A + (n + 1) * B) / ((n + 1) * (n + 2) * (n + 3));
    all[0] += wf;
    all[1] += wb;
    if (n < terms)
    {
      part[0] += wf;
      part[1] += wb;
    }
    const ld c1 = -(A * c0 + D * cm) / (n + 1);
    cm = c0;
    c0 = c1;
  }
  return std::max(std::fabs(part[0] - all[0]) / all[0], std::fabs(part[1] - all[1]) / all[1]);
}

/// Weights() sums as many terms as SeriesTerms() says, chosen so that the
/// rest is at most 2^-54 of either weight: checked at the corners of its
/// table's cells (the top of every octave of a + b, every eighth of the
/// front's share and either side of it) and at random pieces.
void CheckSeriesTerms()
{
  const ld bound = std::ldexp(1.0L, -54);
  ld worst = 0;
  double worstA = 0, worstB = 0;
  long count = 0, terms = 0;
  auto check = [&](double a, double b) {
    const int n = vtkPiecewiseLinearKernel::SeriesTerms(a, b);
    if (n <= 0)
    {
      PiecewiseTest::Fail() << "SeriesTerms(" << a << ", " << b << ") = " << n
                            << " for a piece the series takes";
      return;
    }
    const ld e = SeriesTruncation(a, b, n);
    ++count;
    terms += n;
    if (e > worst)
    {
      worst = e;
      worstA = a;
      worstB = b;
    }
    if (!(e <= bound))
    {
      PiecewiseTest::Fail() << std::setprecision(17) << "series truncated at " << n
                            << " terms for a=" << a << " b=" << b << ": "
                            << static_cast<double>(e / bound) << " x 2^-54";
    }
  };
  for (int j = 0; j <= 45; ++j)
  {
    const double top = j <= 1 ? 1.0 : std::ldexp(1.0, 1 - j) * (1.0 - 1e-15);
    for (int k = 0; k <= 8; ++k)
    {
      for (double e : { -1e-12, 0.0, 1e-12 })
      {
        const double r = std::min(1.0, std::max(0.0, k / 8.0 + e));
        check(top * r, top - top * r);
      }
    }
  }
  std::mt19937_64 rng(20261222u);
  std::uniform_real_distribution<double> ls(std::log(1e-14), 0.0), lr(0.0, 1.0);
  for (int i = 0; i < 20000; ++i)
  {
    const double s = std::exp(ls(rng)), r = lr(rng);
    check(s * r, s - s * r);
  }
  std::cout << "Series: " << count << " pieces, " << static_cast<double>(terms) / count
            << " terms on average; largest truncation " << static_cast<double>(worst / bound)
            << " x 2^-54 at a=" << worstA << " b=" << worstB << "\n";
}

/// A piece of one colour takes alpha alone (vtkPiecewiseKernels::
/// OneColourPiece, which the integrators use for those): its colour is L
/// alpha, as the Linear and Homogeneous kernels' weights give it (to
/// rounding), and Alpha() treats its input as Weights() does.
void CheckConstantColour()
{
  double worst = 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  const double taus[] = { 0.0, 1e-300, 1e-12, 1e-6, 0.01, 0.3, 1.0, 1.7, 20.0, 1e4, 1e300, inf,
    -1.0, std::nan("") };
  for (double tf : taus)
  {
    for (double tb : taus)
    {
      vtkPiecewiseKernels::Value f{ { 0.25, 0.5, 1.0 }, tf }, b{ { 0.25, 0.5, 1.0 }, tb };
      double rgba[4], linear[4], homogeneous[4];
      vtkPiecewiseKernels::OneColourPiece(1.0, f, b, rgba);
      vtkPiecewiseKernels::Linear()(1.0, f, b, linear);
      vtkPiecewiseKernels::Homogeneous()(1.0, f, b, homogeneous);
      for (const double* want : { linear, homogeneous })
      {
        for (int c = 0; c < 4; ++c)
        {
          const double e =
            want[c] != 0.0 ? std::fabs(rgba[c] - want[c]) / want[c] : std::fabs(rgba[c]);
          worst = std::max(worst, e);
          if (!(e <= 1e-15))
          {
            PiecewiseTest::Fail() << std::setprecision(17) << "one colour, tau " << tf << ", "
                                  << tb << ": channel " << c << " is " << rgba[c] << ", the "
                                  << (want == linear ? "Linear" : "Homogeneous")
                                  << " kernel's " << want[c];
          }
        }
      }
    }
  }
  // Alpha() against long double across its polynomial's end (x = 1/8) and
  // the whole range: truncation <= 2.5e-17 plus a few ulps of rounding.
  double worstAlpha = 0.0;
  auto alphaAt = [&](double s) {
    const double got = vtkPiecewiseLinearKernel::Alpha(0.3 * s, s - 0.3 * s);
    const ld x = 0.5L * (static_cast<ld>(0.3 * s) + static_cast<ld>(s - 0.3 * s));
    const ld want = -std::expm1(-x);
    const double e = static_cast<double>(std::fabs((got - want) / want));
    worstAlpha = std::max(worstAlpha, e);
    if (!(e <= 1e-15))
    {
      PiecewiseTest::Fail() << std::setprecision(17) << "Alpha at a + b = " << s << ": " << got
                            << ", relative error " << e;
    }
  };
  for (double s = 1e-300; s < 1e3; s *= 1.01)
  {
    alphaAt(s);
  }
  for (int i = -1000; i <= 1000; ++i)
  {
    alphaAt(0.25 * (1.0 + i * 1e-6));
  }
  std::cout << "One colour: alpha alone, largest relative difference from the kernels' "
            << worst << "; Alpha() from long double " << worstAlpha << "\n";
}

int TestPiecewiseLinearKernel(int, char*[])
{
  CheckConstantColour();
  CheckSeriesTerms();
  std::cout.precision(3);

  CheckReferences();

  // Special functions: log-spaced 1e-10..1e3 and linear 0..30.
  std::vector<double> xs;
  for (int i = 0; i <= 20000; ++i)
  {
    xs.push_back(std::pow(10.0, -10.0 + 13.0 * i / 20000.0));
  }
  for (int i = 0; i <= 30000; ++i)
  {
    xs.push_back(30.0 * i / 30000.0);
  }
  // Interval boundaries of any piecewise scheme at multiples of 1/8, and
  // their neighbours.
  for (int i = 0; i <= 240; ++i)
  {
    const double x = i / 8.0;
    xs.push_back(x);
    xs.push_back(std::nextafter(x, 0.0));
    xs.push_back(std::nextafter(x, 100.0));
  }
  CheckSpecial(xs);

  // Weights.
  WeightStats st;
  const double grid[] = { 0, 1e-12, 1e-8, 1e-4, 0.01, 0.3, 1, 2, 3.9, 4, 4.1, 7, 30, 100, 1e3, 1e4,
    1e6 };
  for (double a : grid)
  {
    for (double b : grid)
    {
      CheckWeights(a, b, st);
    }
    if (a > 0)
    {
      for (double e : { 1e-12, 1e-6, 1e-3 })
      {
        CheckWeights(a, a * (1 + e), st);
        CheckWeights(a, a * (1 - e), st);
      }
    }
  }
  // Around total depths where an implementation may switch methods.
  for (double s : { 0.1, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0 })
  {
    for (double f : { 0.0, 1e-9, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0 - 1e-9, 1.0 })
    {
      for (double e : { -1e-13, 0.0, 1e-13 })
      {
        const double t = s * (1 + e);
        CheckWeights(t * f, t * (1 - f), st);
      }
    }
  }
  std::mt19937_64 rng(20240613u);
  std::uniform_real_distribution<double> lu(std::log(1e-13), std::log(1e7));
  for (int i = 0; i < 20000; ++i)
  {
    const double a = std::exp(lu(rng));
    const double b = std::exp(lu(rng));
    CheckWeights(a, b, st);
  }
  std::cout << "Weights: " << st.Count << " pairs; max rel err\n"
            << "  wFront " << st.F.MaxErr << " at a=" << st.F.At << " b=" << st.F.At2 << "\n"
            << "  wBack  " << st.B.MaxErr << " at a=" << st.B.At << " b=" << st.B.At2 << "\n"
            << "  alpha  " << st.A.MaxErr << " at a=" << st.A.At << " b=" << st.A.At2 << "\n"
            << "  |wFront+wBack-alpha|/alpha " << st.Sum.MaxErr << "\n";

  CheckInfinite();

  return PiecewiseTest::Result();
}
