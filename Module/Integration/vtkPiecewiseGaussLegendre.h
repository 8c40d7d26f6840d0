/**
 * @file   vtkPiecewiseGaussLegendre.h
 * @brief  Gauss-Legendre rules on [0, 1], computed once in long double.
 *
 * Used by the quadrature integrator (its Gauss-Legendre option) and by the
 * reference integrator's adaptive quadrature. Nodes by Newton iteration on
 * the Legendre recurrence: no tabulated constants to mistype.
 */

#ifndef vtkPiecewiseGaussLegendre_h
#define vtkPiecewiseGaussLegendre_h

namespace vtkPiecewiseGaussLegendre
{
constexpr int MaximumOrder = 32;

struct Rule
{
  long double X[MaximumOrder]; // nodes in (0, 1), ascending
  long double W[MaximumOrder]; // weights, summing to 1
};

/// The n-point rule on [0, 1], 1 <= n <= MaximumOrder (clamped). Thread-safe.
const Rule& Get(int n);
} // namespace vtkPiecewiseGaussLegendre

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseGaussLegendre.h
