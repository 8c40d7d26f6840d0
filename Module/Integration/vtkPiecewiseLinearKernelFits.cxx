// The float Chebyshev fits of vtkPiecewiseLinearKernel's erfcx and Dawson
// (see the header): built once from the double-precision functions.
#include "vtkPiecewiseLinearKernelFits.h"

#include "vtkPiecewiseLinearKernel.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
/// The fits in double (Coefficients[which]: erfcx, Dawson low, Dawson high)
/// and their float copies.
struct Fits
{
  vtkPiecewiseLinearKernelFits::Coefficients Float = {};
  std::vector<double> Coefficients[3];

  /// The u of fit `which` at t in [-1, 1].
  static double U(int which, double t)
  {
    return which == 0 ? t : (which == 1 ? 0.5 * (t - 1.0) : 0.5 * (t + 1.0));
  }

  Fits()
  {
    using namespace vtkPiecewiseLinearKernelFits;
    const double pi = 3.14159265358979323846;
    const double k = ChebyshevScale;
    for (int which = 0; which < 3; ++which)
    {
      const int n = which == 0 ? ErfcxTerms : DawsonTerms;
      for (int m = 0; m < n; ++m)
      {
        double sum = 0.0;
        for (int j = 0; j < n; ++j)
        {
          const double u = U(which, std::cos(pi * (j + 0.5) / n));
          sum += Fitted(which, k * (1.0 + u) / (1.0 - u)) * std::cos(pi * m * (j + 0.5) / n);
        }
        this->Coefficients[which].push_back(sum * (m == 0 ? 1.0 : 2.0) / n);
      }
    }
    std::copy(this->Coefficients[0].begin(), this->Coefficients[0].end(), this->Float.Erfcx);
    std::copy(this->Coefficients[1].begin(), this->Coefficients[1].end(), this->Float.DawsonLow);
    std::copy(this->Coefficients[2].begin(), this->Coefficients[2].end(), this->Float.DawsonHigh);
  }
};

const Fits& TheFits()
{
  static const Fits fits;
  return fits;
}
} // namespace

namespace vtkPiecewiseLinearKernelFits
{
//------------------------------------------------------------------------------
const Coefficients& GetCoefficients()
{
  return TheFits().Float;
}

//------------------------------------------------------------------------------
double Fitted(int function, double x)
{
  const double k = ChebyshevScale;
  if (function == 0)
  {
    return vtkPiecewiseLinearKernel::Erfcx(x) * (k + x);
  }
  return x > 0.0 ? vtkPiecewiseLinearKernel::Dawson(x) * (k * k + x * x) / x : k * k;
}

//------------------------------------------------------------------------------
double Evaluate(int function, double x)
{
  const double k = ChebyshevScale;
  const double u = (x - k) / (x + k);
  const int which = function == 0 ? 0 : (u < 0.0 ? 1 : 2);
  const double t = which == 0 ? u : (which == 1 ? 2.0 * u + 1.0 : 2.0 * u - 1.0);
  const std::vector<double>& c = TheFits().Coefficients[which];
  double b1 = 0.0, b2 = 0.0;
  for (int m = static_cast<int>(c.size()) - 1; m >= 1; --m)
  {
    const double v = 2.0 * t * b1 - b2 + c[m];
    b2 = b1;
    b1 = v;
  }
  return t * b1 - b2 + c[0];
}

//------------------------------------------------------------------------------
double GetFitError()
{
  double worst = 0.0;
  for (int i = 0; i <= 20000; ++i)
  {
    // Dense near 0, logarithmic up to 1e6.
    const double x = i < 10000 ? 10.0 * i / 10000.0 : 10.0 * std::pow(1e5, (i - 10000) / 10000.0);
    const double fe = Fitted(0, x);
    const double fd = Fitted(1, x);
    worst = std::max(worst, std::abs(Evaluate(0, x) - fe) / fe);
    worst = std::max(worst, std::abs(Evaluate(1, x) - fd) / fd);
  }
  return worst;
}
}
