/**
 * @file   vtkPiecewiseLinearKernel.h
 * @brief  Exact emission-absorption weights for one ray piece with linearly
 *         varying attenuation, plus the special functions they need.
 *
 * A piece is parametrised by u in [0,1] from the front (eye side) to the back.
 * Attenuation times length is linear, tau(u)*l = a + (b - a) u, and luminance
 * is linear, L(u) = Lf + (Lb - Lf) u. The premultiplied colour of the piece is
 *   C = Lf * wFront + Lb * wBack,
 * and its opacity is alpha = 1 - exp(-(a + b)/2). Weights() returns all three
 * to a relative accuracy of 1e-12 for a, b in [0, 1e8].
 *
 * All functions are pure and thread-safe; internal tables are built once on
 * first use.
 */

#ifndef vtkPiecewiseLinearKernel_h
#define vtkPiecewiseLinearKernel_h

#include "PiecewiseIntegrationModule.h"

#include <cmath> // For Alpha()

namespace vtkPiecewiseLinearKernel
{
/**
 * @brief Scaled complementary error function erfcx(x) = exp(x^2) erfc(x).
 *
 * Any finite x. Relative error <= 2e-14 for x >= 0. For x < 0 it uses
 * 2 exp(x^2) - erfcx(-x) and overflows to +inf for x < about -26.6.
 */
PIECEWISEINTEGRATION_EXPORT double Erfcx(double x);

/**
 * @brief Dawson's integral F(x) = exp(-x^2) * integral_0^x exp(t^2) dt.
 *
 * Odd, any finite x, relative error <= 2e-14.
 */
PIECEWISEINTEGRATION_EXPORT double Dawson(double x);

/**
 * @brief Weights of the exact linear emission-absorption integral over a piece.
 *
 * @param a  tau_front * length, >= 0, may be +inf.
 * @param b  tau_back * length, >= 0, may be +inf.
 * @param wFront  on return 1 - Psi, the weight of the front luminance.
 * @param wBack   on return Psi - zeta, the weight of the back luminance.
 * @return alpha = 1 - zeta, where zeta = exp(-(a + b)/2) and
 *         Psi = integral_0^1 exp(-(a u + (b - a) u^2 / 2)) du.
 *
 * wFront + wBack == alpha up to rounding; both are in [0, alpha]. If a or b is
 * +inf the piece is opaque immediately behind its front: wFront = alpha = 1,
 * wBack = 0. Negative or NaN inputs are treated as 0 so the result is never
 * NaN.
 */
PIECEWISEINTEGRATION_EXPORT double Weights(double a, double b, double& wFront, double& wBack);

/**
 * @brief alpha = 1 - exp(-(a + b)/2) alone, with Weights()'s treatment of
 * its input (negative and NaN as 0, +inf opaque), to a few ulps.
 *
 * Inline: the integrators call it for every piece of one colour. For
 * x = (a + b)/2 <= 1/4 (nearly every such piece) alpha = x sum_k (-x)^k /
 * (k+1)! to k = 11, which leaves out at most (8/7) x^12 / 13! <= 1.1e-17 of
 * it (alternating, decreasing terms; alpha >= x (1 - x/2)), evaluated by
 * Estrin's scheme. Above, 1 - exp(-x): exp(-x) < 0.78 there, so the
 * subtraction magnifies exp's rounding at most e^-x / (1 - e^-x) < 3.6
 * times (a few ulps in all), and exp costs half of expm1.
 */
inline double Alpha(double a, double b)
{
  const double x = 0.5 * ((a > 0.0 ? a : 0.0) + (b > 0.0 ? b : 0.0));
  if (x <= 0.25)
  {
    const double y = -x, y2 = y * y, y4 = y2 * y2;
    // 1/(k+1)!, k = 0..11.
    const double p01 = 1.0 + y * 0.5;
    const double p23 = 1.0 / 6.0 + y * (1.0 / 24.0);
    const double p45 = 1.0 / 120.0 + y * (1.0 / 720.0);
    const double p67 = 1.0 / 5040.0 + y * (1.0 / 40320.0);
    const double p89 = 1.0 / 362880.0 + y * (1.0 / 3628800.0);
    const double p1011 = 1.0 / 39916800.0 + y * (1.0 / 479001600.0);
    const double p03 = p01 + y2 * p23, p47 = p45 + y2 * p67, p811 = p89 + y2 * p1011;
    return x * ((p03 + y4 * p47) + (y4 * y4) * p811);
  }
  return x < HUGE_VAL ? 1.0 - std::exp(-x) : 1.0;
}

/**
 * @brief The number of power-series terms Weights() sums for (a, b), 0
 * where it takes the closed forms (a + b > 1, zero or infinite pieces).
 *
 * Chosen before the sum from the piece's octave of a + b and share
 * a / (a + b), so that the terms left out are at most 2^-54 of either
 * weight (the bound is derived in Documentation/integrators.md and
 * checked by TestPiecewiseLinearKernel).
 */
PIECEWISEINTEGRATION_EXPORT int SeriesTerms(double a, double b);
}

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseLinearKernel.h
