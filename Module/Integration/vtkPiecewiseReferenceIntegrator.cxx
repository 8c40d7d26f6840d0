#include "vtkPiecewiseReferenceIntegrator.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseGaussLegendre.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseRayIntegratorImpl.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPiecewiseReferenceIntegrator);

namespace
{
using Real = long double;

struct Piece
{
  Real A, D; // tau l = A + D u

  // The two integrands at u: front and back weight densities.
  void Density(Real u, Real& front, Real& back) const
  {
    const Real e = (this->A + this->D * u) * std::exp(-(this->A * u + 0.5L * this->D * u * u));
    front = (1.0L - u) * e;
    back = u * e;
  }
  // u at which the optical depth T(u) = y (T is monotone; stable form).
  Real At(Real y) const
  {
    return 2.0L * y / (this->A + std::sqrt(std::max(Real(0), this->A * this->A + 2.0L * this->D * y)));
  }
  void Rule(int n, Real u0, Real u1, Real& front, Real& back) const
  {
    const auto& r = vtkPiecewiseGaussLegendre::Get(n);
    const Real h = u1 - u0;
    front = back = 0.0L;
    for (int i = 0; i < n; ++i)
    {
      Real f, b;
      this->Density(u0 + h * r.X[i], f, b);
      front += r.W[i] * f;
      back += r.W[i] * b;
    }
    front *= h;
    back *= h;
  }
  // Adaptive bisection until 16 and 8 points agree to the absolute bounds.
  void Adapt(Real u0, Real u1, Real tf, Real tb, int depth, Real& front, Real& back) const
  {
    Real f16, b16, f8, b8;
    this->Rule(16, u0, u1, f16, b16);
    this->Rule(8, u0, u1, f8, b8);
    if (depth >= 40 || (std::abs(f16 - f8) <= tf && std::abs(b16 - b8) <= tb))
    {
      front += f16;
      back += b16;
      return;
    }
    const Real um = 0.5L * (u0 + u1);
    this->Adapt(u0, um, 0.5L * tf, 0.5L * tb, depth + 1, front, back);
    this->Adapt(um, u1, 0.5L * tf, 0.5L * tb, depth + 1, front, back);
  }
};

// Thin pieces (optical depth a + b at most SeriesDepth): the weights as
// power series, term by term in long double. With T(u) = u (a + d u / 2),
// u^m T^n = u^(m+n) (a + d u / 2)^n integrates over [0, 1] to
// I(n, m) = sum_j C(n, j) a^(n-j) (d/2)^j / (n + j + m + 1), and
//   w_f = sum_n (-1)^n / n! (a I(n,0) + (d - a) I(n,1) - d I(n,2)),
//   w_b = sum_n (-1)^n / n! (a I(n,1) + d I(n,2)),
// from (1 - u)(a + d u) and u (a + d u) times e^-T = sum (-T)^n / n!. Every
// term is at most (a + b)^(n+1) / n! in size, so the sums stop once a term
// is below the tolerance of the sum; no quadrature, no cancellation (a, b
// >= 0). Three times faster than the 40 long-double exponentials of the
// quadrature for the pieces real transfer functions cut a segment into.
constexpr double SeriesDepth = 0.5;

bool Series(Real a, Real b, Real tolerance, Real& front, Real& back)
{
  const Real d = b - a, h = 0.5L * d;
  front = back = 0.0L;
  Real factorial = 1.0L;
  for (int n = 0; n < 60; ++n)
  {
    if (n > 0)
    {
      factorial *= n;
    }
    // I(n, m) for m = 0, 1, 2 by the binomial sum (C(n, j) a^(n-j) h^j).
    Real i0 = 0.0L, i1 = 0.0L, i2 = 0.0L, binomial = 1.0L;
    for (int j = 0; j <= n; ++j)
    {
      const Real c = binomial * std::pow(a, Real(n - j)) * std::pow(h, Real(j));
      i0 += c / (n + j + 1);
      i1 += c / (n + j + 2);
      i2 += c / (n + j + 3);
      binomial = binomial * (n - j) / (j + 1);
    }
    const Real sign = (n % 2) ? -1.0L : 1.0L;
    const Real tf = sign * (a * i0 + (d - a) * i1 - d * i2) / factorial;
    const Real tb = sign * (a * i1 + d * i2) / factorial;
    front += tf;
    back += tb;
    if (std::abs(tf) <= tolerance * std::abs(front) && std::abs(tb) <= tolerance * std::abs(back))
    {
      return true;
    }
  }
  return false;
}
} // namespace

//------------------------------------------------------------------------------
double vtkPiecewiseReferenceIntegrator::Weights(
  double a, double b, double tolerance, double& wFront, double& wBack)
{
  wFront = wBack = 0.0;
  a = a > 0.0 ? a : 0.0; // also maps NaN to 0
  b = b > 0.0 ? b : 0.0;
  if (!(a + b > 0.0))
  {
    return 0.0;
  }
  if (!(a + b < HUGE_VAL))
  {
    wFront = 1.0; // infinite attenuation just behind the front
    return 1.0;
  }
  const Real total = 0.5L * (Real(a) + Real(b));
  {
    Real front, back;
    if (a + b <= SeriesDepth && Series(a, b, 0.25L * tolerance, front, back))
    {
      wFront = static_cast<double>(front);
      wBack = static_cast<double>(back);
      return static_cast<double>(-std::expm1(-total));
    }
  }
  const Piece p{ a, Real(b) - Real(a) };
  // Cut where the optical depth passes 2^k (k >= -1), up to T = 90: on each
  // interval T grows by at most a factor 2 (or 1/2), so e^-T is resolved.
  Real cuts[16];
  int n = 0;
  cuts[n++] = 0.0L;
  for (Real y = 0.5L; y < std::min(total, Real(90)); y *= 2.0L)
  {
    const Real u = p.At(y);
    if (u > cuts[n - 1] && u < 1.0L)
    {
      cuts[n++] = u;
    }
  }
  const Real end = total > 90.0L ? std::min(Real(1), p.At(90.0L)) : Real(1);
  if (end > cuts[n - 1])
  {
    cuts[n++] = end;
  }
  // Coarse pass for the scale of each weight, then the adaptive pass.
  Real coarseF = 0.0L, coarseB = 0.0L;
  for (int i = 0; i + 1 < n; ++i)
  {
    Real f, bb;
    p.Rule(16, cuts[i], cuts[i + 1], f, bb);
    coarseF += f;
    coarseB += bb;
  }
  const Real tol = tolerance / 4.0;
  Real front = 0.0L, back = 0.0L;
  for (int i = 0; i + 1 < n; ++i)
  {
    p.Adapt(cuts[i], cuts[i + 1], tol * coarseF / (n - 1), tol * coarseB / (n - 1), 0, front, back);
  }
  wFront = static_cast<double>(front);
  wBack = static_cast<double>(back);
  return static_cast<double>(-std::expm1(-total));
}

//------------------------------------------------------------------------------
vtkPiecewiseReferenceIntegrator::vtkPiecewiseReferenceIntegrator()
  : Tolerance(1e-12)
  , ModelTolerance(1e-9)
{
}

//------------------------------------------------------------------------------
vtkPiecewiseReferenceIntegrator::~vtkPiecewiseReferenceIntegrator() = default;

//------------------------------------------------------------------------------
double vtkPiecewiseReferenceIntegrator::GetBuildTolerance()
{
  return std::min(this->ModelTolerance, this->TransferFunctionTolerance);
}

//------------------------------------------------------------------------------
void vtkPiecewiseReferenceIntegrator::Integrate(
  vtkDoubleArray* lengths, vtkDataArray* nearScalars, vtkDataArray* farScalars, float color[4])
{
  const double tolerance = this->Tolerance;
  auto kernel = [tolerance](double l, const vtkPiecewiseKernels::Value& f,
                  const vtkPiecewiseKernels::Value& b, double rgba[4]) {
    double wf, wb;
    const double alpha = Weights(f.Tau * l, b.Tau * l, tolerance, wf, wb);
    vtkPiecewiseKernels::Emit(f, b, wf, wb, alpha, rgba);
  };
  // Every piece by quadrature, one colour or not: the reference checks the
  // other integrators' shortcut for those.
  this->IntegratePieces<false>(kernel, lengths, nearScalars, farScalars, color);
}

//------------------------------------------------------------------------------
void vtkPiecewiseReferenceIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "ModelTolerance: " << this->ModelTolerance << "\n";
}
