#include "vtkPiecewiseLinearKernel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace
{
//------------------------------------------------------------------------------
// Piecewise Chebyshev tables for erfcx and Dawson on [0, kChebMax).
// Narrow intervals keep the degree low; the tables are tiny (2 x 32 x 12
// doubles) and are fitted once, in long double, on first use.
constexpr int kChebIntervals = 32;
constexpr double kChebScale = 4.0; // intervals per unit of x
constexpr double kChebMax = kChebIntervals / kChebScale;
constexpr int kChebCoeffs = 12; // degree 11: first omitted coefficient < 3e-17 of c_0

// Asymptotic series beyond kChebMax: sum_k (2k-1)!! y^k, y = 1/(2x^2).
// At x = 8 term k = 17 is ~1e-17 of the sum, so 17 terms (k = 0..16) suffice.
constexpr int kAsymTerms = 17;

constexpr double kSqrtPi = 1.7724538509055160273;
constexpr double kInvSqrtPi = 0.56418958354775628695;

// Optical depth s = a + b at or below which Weights() uses the power series
// instead of erfcx/Dawson. Above it zeta = exp(-s/2) <= e^-0.5, so Psi - zeta
// and the special-function differences cancel by at most ~4 and ~2.5
// (measured error of the closed forms just above: <= 6e-15); they degrade like
// 1/s^2 below it. The series needs more terms and cancels more (up to e^{2s})
// as s grows. Break-even cost is near s = 0.5..0.7, but lowering the switch
// there buys no measurable speed on mixed input and triples the error.
constexpr double kSeriesMax = 1.0;
constexpr int kSeriesMaxTerms = 64;

// Iterations of the series (two terms each) for a piece, chosen before it
// starts from where the piece lies: its octave j, 2^-j <= s < 2^(1-j) (the
// last row for all smaller s), and the front's share r = a/s in eighths k,
// k/8 <= r <= (k+1)/8; enough that the terms left out are at most 2^-54 of
// either weight. With C_n the coefficients of e^{A u + D u^2 / 2}, A and D
// the largest a and |d| = s |1 - 2r| in the cell, |c_n| <= C_n and each term
// of a weight is at most C_n s / (n+3), while the weights are at least
// e^{-s/2} s (2 - r) / 6 and e^{-s/2} s (1 + r) / 6; N terms leave at most
// sum_{n>=N} C_n s / (n+3) out. Fixed by the piece rather than found by
// testing the terms: that test's branch, taken at a different term for every
// piece and waiting on the sums, was mispredicted about once a piece and cost
// a third of the Linear integrator's time (Documentation/integrators.md).
constexpr int kSeriesOctaves = 40;
constexpr int kSeriesShares = 8;
struct SeriesCounts
{
  unsigned char Iterations[kSeriesShares][kSeriesOctaves];
  SeriesCounts()
  {
    const double tol = std::ldexp(1.0, -54);
    for (int k = 0; k < kSeriesShares; ++k)
    {
      const double r0 = double(k) / kSeriesShares, r1 = double(k + 1) / kSeriesShares;
      for (int j = 0; j < kSeriesOctaves; ++j)
      {
        const double s = std::min(kSeriesMax, std::ldexp(1.0, 1 - j));
        const double A = r1 * s;
        const double D = s * std::max(std::abs(1.0 - 2.0 * r0), std::abs(1.0 - 2.0 * r1));
        const double least = std::exp(-0.5 * s) * s * std::min(2.0 - r1, 1.0 + r0) / 6.0;
        // C_n and the tails sum_{n>=N} C_n s / (n+3), far past where they vanish.
        constexpr int Far = 160;
        double c[Far + 1];
        c[0] = 1.0;
        c[1] = A;
        for (int n = 1; n < Far; ++n)
        {
          c[n + 1] = (A * c[n] + D * c[n - 1]) / (n + 1);
        }
        double tail = 0.0;
        int iterations = kSeriesMaxTerms / 2;
        for (int n = Far; n >= 0; --n)
        {
          tail += c[n] * s / (n + 3);
          if (n % 2 == 0 && n < kSeriesMaxTerms && tail <= tol * least)
          {
            iterations = std::max(n / 2, 2);
          }
        }
        this->Iterations[k][j] = static_cast<unsigned char>(iterations);
      }
    }
  }
};
const SeriesCounts kSeriesCounts; // built when the library loads

/// The number of iterations for a piece with 0 < a + b = s <= kSeriesMax.
inline int SeriesIterations(double a, double s)
{
  std::uint64_t bits;
  std::memcpy(&bits, &s, sizeof bits);
  const int j = 1023 - static_cast<int>(bits >> 52); // s in [2^-j, 2^(1-j))
  // The share's eighth without a division: k = #{i in 1..7 : 8a > i s}.
  const double a8 = kSeriesShares * a;
  int k = 0;
  for (int i = 1; i < kSeriesShares; ++i)
  {
    k += a8 > i * s;
  }
  return kSeriesCounts.Iterations[k][std::min(j, kSeriesOctaves - 1)];
}

/// Long double erfcx for x >= 0 (used to fit the tables only).
long double ErfcxRef(long double x)
{
  return std::exp(x * x) * std::erfc(x);
}

/// Long double F(x)/x for x >= 0 from e^{-x^2} sum x^{2n}/(n!(2n+1)).
/// All terms are positive, so the sum has no cancellation.
long double DawsonOverXRef(long double x)
{
  const long double x2 = x * x;
  long double p = 1.0L; // x^{2n}/n!
  long double sum = 1.0L;
  for (int n = 1; n < 100000; ++n)
  {
    p *= x2 / n;
    const long double t = p / (2 * n + 1);
    sum += t;
    if (n > x2 && t < 1e-22L * sum)
    {
      break;
    }
  }
  return std::exp(-x2) * sum;
}

struct ChebTables
{
  double Erfcx[kChebIntervals][kChebCoeffs];
  // Interval 0 holds F(x)/x so the result keeps full relative accuracy as
  // x -> 0; the others hold F(x).
  double Dawson[kChebIntervals][kChebCoeffs];

  ChebTables()
  {
    const long double pi = 3.14159265358979323846264338327950288L;
    const long double h = 0.5L / kChebScale;
    for (int i = 0; i < kChebIntervals; ++i)
    {
      const long double mid = (i + 0.5L) / kChebScale;
      long double fe[kChebCoeffs], fd[kChebCoeffs];
      for (int j = 0; j < kChebCoeffs; ++j)
      {
        const long double x = mid + h * std::cos(pi * (j + 0.5L) / kChebCoeffs);
        fe[j] = ErfcxRef(x);
        fd[j] = (i == 0 ? 1.0L : x) * DawsonOverXRef(x);
      }
      for (int k = 0; k < kChebCoeffs; ++k)
      {
        long double se = 0.0L, sd = 0.0L;
        for (int j = 0; j < kChebCoeffs; ++j)
        {
          const long double c = std::cos(pi * k * (j + 0.5L) / kChebCoeffs);
          se += fe[j] * c;
          sd += fd[j] * c;
        }
        const long double scale = (k == 0 ? 1.0L : 2.0L) / kChebCoeffs;
        this->Erfcx[i][k] = static_cast<double>(se * scale);
        this->Dawson[i][k] = static_cast<double>(sd * scale);
      }
    }
  }
};

const ChebTables& Tables()
{
  // C++11 guarantees thread-safe one-time construction.
  static const ChebTables tables;
  return tables;
}

/// Odd double factorials (2k-1)!!, the asymptotic coefficients.
struct AsymCoeffs
{
  double c[kAsymTerms];
  constexpr AsymCoeffs()
    : c()
  {
    double v = 1.0;
    for (int k = 0; k < kAsymTerms; ++k)
    {
      c[k] = v;
      v *= 2 * k + 1;
    }
  }
};
constexpr AsymCoeffs kAsym;

/// Reciprocals used by the power series: 1/(n+1), 1/((n+1)(n+2)),
/// 1/((n+2)(n+3)), 1/((n+1)(n+2)(n+3)). Tables avoid divisions in the loop.
struct SeriesCoeffs
{
  double r1[kSeriesMaxTerms];
  double r11[kSeriesMaxTerms];
  double r2[kSeriesMaxTerms];
  double r3[kSeriesMaxTerms];
  constexpr SeriesCoeffs()
    : r1()
    , r11()
    , r2()
    , r3()
  {
    for (int n = 0; n < kSeriesMaxTerms; ++n)
    {
      r1[n] = 1.0 / (n + 1.0);
      r11[n] = 1.0 / ((n + 1.0) * (n + 2.0));
      r2[n] = 1.0 / ((n + 2.0) * (n + 3.0));
      r3[n] = 1.0 / ((n + 1.0) * (n + 2.0) * (n + 3.0));
    }
  }
};
constexpr SeriesCoeffs kSeries;

/// Clenshaw sum of a Chebyshev series at t in [-1, 1].
inline double Clenshaw(const double* c, double t)
{
  const double t2 = t + t;
  double b1 = 0.0, b2 = 0.0;
  for (int k = kChebCoeffs - 1; k >= 1; --k)
  {
    const double tmp = t2 * b1 + (c[k] - b2);
    b2 = b1;
    b1 = tmp;
  }
  return t * b1 + (c[0] - b2);
}

/// sum_k s^k (2k-1)!! y^k with s = -1 or +1; even and odd halves in parallel
/// (Estrin-like) to halve the dependency chain.
template <bool Alternating>
inline double AsymSum(double y)
{
  const double y2 = y * y;
  double e = 0.0, o = 0.0;
  // kAsymTerms is odd: even indices 0..16, odd indices 1..15.
  for (int k = kAsymTerms - 1; k >= 0; k -= 2)
  {
    e = e * y2 + kAsym.c[k];
  }
  for (int k = kAsymTerms - 2; k >= 1; k -= 2)
  {
    o = o * y2 + kAsym.c[k];
  }
  return Alternating ? e - y * o : e + y * o;
}

/// erfcx for x >= 0 (or NaN).
inline double ErfcxNonNeg(double x, const ChebTables& tab)
{
  if (x < kChebMax)
  {
    const int i = static_cast<int>(x * kChebScale);
    const double t = (2.0 * kChebScale) * x - (2 * i + 1);
    return Clenshaw(tab.Erfcx[i], t);
  }
  const double r = 1.0 / x;
  return kInvSqrtPi * r * AsymSum<true>(0.5 * r * r);
}

/// Dawson for x >= 0 (or NaN).
inline double DawsonNonNeg(double x, const ChebTables& tab)
{
  if (x < kChebMax)
  {
    const int i = static_cast<int>(x * kChebScale);
    const double t = (2.0 * kChebScale) * x - (2 * i + 1);
    const double v = Clenshaw(tab.Dawson[i], t);
    return i == 0 ? x * v : v;
  }
  const double r = 1.0 / x;
  return 0.5 * r * AsymSum<false>(0.5 * r * r);
}
}

namespace vtkPiecewiseLinearKernel
{
//------------------------------------------------------------------------------
double Erfcx(double x)
{
  const ChebTables& tab = Tables();
  if (x >= 0.0 || std::isnan(x))
  {
    return ErfcxNonNeg(x, tab);
  }
  // erfc(x) = 2 - erfc(-x). exp(x^2) is evaluated as exp(hi) * (1 + lo) with
  // hi + lo == x^2 exactly (Veltkamp split), since rounding x^2 alone would
  // cost x^2 ulps of relative accuracy.
  const double hi = x * x;
  const double split = 134217729.0 * x; // 2^27 + 1
  const double xh = split - (split - x);
  const double xl = x - xh;
  const double lo = ((xh * xh - hi) + 2.0 * xh * xl) + xl * xl;
  const double e = std::exp(hi);
  return 2.0 * (e + e * lo) - ErfcxNonNeg(-x, tab);
}

//------------------------------------------------------------------------------
double Dawson(double x)
{
  const ChebTables& tab = Tables();
  const double v = DawsonNonNeg(std::fabs(x), tab);
  return x < 0.0 ? -v : v;
}

//------------------------------------------------------------------------------
int SeriesTerms(double a, double b)
{
  a = a > 0.0 ? a : 0.0;
  b = b > 0.0 ? b : 0.0;
  const double s = a + b;
  return s > 0.0 && s <= kSeriesMax ? 2 * SeriesIterations(a, s) : 0;
}

//------------------------------------------------------------------------------
double Weights(double a, double b, double& wFront, double& wBack)
{
  // Treat negative and NaN as transparent so callers never see NaN.
  if (!(a > 0.0))
  {
    a = 0.0;
  }
  if (!(b > 0.0))
  {
    b = 0.0;
  }
  const double inf = std::numeric_limits<double>::infinity();
  if (a == inf || b == inf)
  {
    // Infinite attenuation right behind the front: all light comes from u=0.
    wFront = 1.0;
    wBack = 0.0;
    return 1.0;
  }
  const double s = a + b;
  if (s == 0.0)
  {
    wFront = 0.0;
    wBack = 0.0;
    return 0.0;
  }
  const double d = b - a;

  if (s <= kSeriesMax)
  {
    // Power series about the front: e^{-T(u)} = sum c_n u^n with c_0 = 1,
    // (n+1) c_{n+1} = -(a c_n + d c_{n-1}). Then
    //   wBack  = sum c_n (a + (n+2) b) / ((n+2)(n+3)),
    //   wFront = sum c_n (2a + (n+1) b) / ((n+1)(n+2)(n+3)),
    // and alpha is their sum, so no exp() is needed and the three are
    // consistent by construction. sum |c_n| u^n <= e^{a u + |d| u^2/2}, so the
    // cancellation is at most e^{2s} <= e^2.
    // Two terms per iteration: c_{n+1} and c_{n+2} both follow directly from
    // (c_{n-1}, c_n), which halves the serial dependency chain.
    const double a2 = a * a, ad = a * d;
    double c0 = 1.0, cm = 0.0; // c_n, c_{n-1}
    double kB = a + 2.0 * b, kF = 2.0 * a + b;
    double sumB = 0.0, sumF = 0.0;
    const int terms = 2 * SeriesIterations(a, s);
    for (int n = 0; n < terms; n += 2)
    {
      const double r0 = kSeries.r1[n], r1 = kSeries.r1[n + 1], r01 = kSeries.r11[n];
      const double c1 = -((a * r0) * c0 + (d * r0) * cm);
      const double c2 = (a2 * r01 - d * r1) * c0 + (ad * r01) * cm;
      const double tB0 = c0 * (kB * kSeries.r2[n]);
      const double tF0 = c0 * (kF * kSeries.r3[n]);
      kB += b;
      kF += b;
      const double tB1 = c1 * (kB * kSeries.r2[n + 1]);
      const double tF1 = c1 * (kF * kSeries.r3[n + 1]);
      kB += b;
      kF += b;
      sumB += tB0 + tB1;
      sumF += tF0 + tF1;
      cm = c1;
      c0 = c2;
    }
    wFront = sumF;
    wBack = sumB;
    return sumF + sumB;
  }

  // Thick piece: closed forms. zeta < e^-0.5 here, so 1 - zeta is accurate.
  const double zeta = std::exp(-0.5 * s);
  const double alpha = 1.0 - zeta;
  double psi;
  if (d > 0.0)
  {
    // Psi = sqrt(pi/(2d)) (erfcx(s0) - zeta erfcx(s1)), s = tau l / sqrt(2d).
    const ChebTables& tab = Tables();
    const double ir = 1.0 / std::sqrt(2.0 * d);
    const double e0 = ErfcxNonNeg(a * ir, tab);
    // erfcx(s1) <= erfcx(s0): the second term is negligible once zeta is.
    const double e1 = zeta > 1e-18 ? zeta * ErfcxNonNeg(b * ir, tab) : 0.0;
    psi = kSqrtPi * ir * (e0 - e1);
  }
  else if (d < 0.0)
  {
    // Psi = sqrt(2/|d|) (F(s0) - zeta F(s1)), s = tau l / sqrt(2|d|).
    // s0 >= sqrt(a/2) >= sqrt(s/4) > 0.5 here, where F(s0) >= 0.2/s0; with
    // F(s1) <= 0.55 the second term is negligible once zeta * s0 is.
    const ChebTables& tab = Tables();
    const double ir = 1.0 / std::sqrt(-2.0 * d);
    const double s0 = a * ir;
    const double f0 = DawsonNonNeg(s0, tab);
    const double f1 = zeta * (1.0 + s0) > 1e-18 ? zeta * DawsonNonNeg(b * ir, tab) : 0.0;
    psi = 2.0 * ir * (f0 - f1);
  }
  else
  {
    // Homogeneous: Psi = (1 - e^{-a})/a with zeta = e^{-a}.
    psi = alpha / a;
  }
  double wb = psi - zeta;
  wb = wb < 0.0 ? 0.0 : (wb > alpha ? alpha : wb);
  double wf = alpha - wb;
  wf = wf < 0.0 ? 0.0 : wf;
  wFront = wf;
  wBack = wb;
  return alpha;
}
}
