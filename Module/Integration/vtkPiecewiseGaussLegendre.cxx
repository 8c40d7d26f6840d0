/**
 * @file   vtkPiecewiseGaussLegendre.cxx
 * @brief  The Gauss-Legendre rules, computed once (vtkPiecewiseGaussLegendre.h).
 */
#include "vtkPiecewiseGaussLegendre.h"

#include <cmath>

namespace vtkPiecewiseGaussLegendre
{
//------------------------------------------------------------------------------
const Rule& Get(int n)
{
  struct Rules
  {
    Rule R[MaximumOrder + 1];
    Rules()
    {
      const long double pi = 3.141592653589793238462643383279502884L;
      for (int n = 1; n <= MaximumOrder; ++n)
      {
        for (int i = 0; i < n; ++i)
        {
          // Initial guess (Tricomi), then Newton on P_n.
          long double x = std::cos(pi * (i + 0.75L) / (n + 0.5L));
          long double dp = 1.0L;
          for (int it = 0; it < 100; ++it)
          {
            long double p0 = 1.0L, p1 = x;
            for (int k = 2; k <= n; ++k)
            {
              const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
              p0 = p1;
              p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1.0L);
            const long double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-19L)
            {
              break;
            }
          }
          // Map from [-1, 1] (descending x) to [0, 1] ascending.
          R[n].X[n - 1 - i] = 0.5L * (1.0L + x);
          R[n].W[n - 1 - i] = 1.0L / ((1.0L - x * x) * dp * dp);
        }
      }
    }
  };
  static const Rules rules;
  return rules.R[n < 1 ? 1 : (n > MaximumOrder ? MaximumOrder : n)];
}
} // namespace vtkPiecewiseGaussLegendre
