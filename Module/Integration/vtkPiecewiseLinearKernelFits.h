/**
 * @file   vtkPiecewiseLinearKernelFits.h
 * @brief  Chebyshev fits of the special functions of vtkPiecewiseLinearKernel
 *         for a Linear kernel evaluated in float (the projected-tetrahedra
 *         mapper's fragment shader).
 *
 * Owns the fits and nothing else: their sizes and the map of [0, inf) they
 * use, their coefficients (made once, at first use, from the double-precision
 * vtkPiecewiseLinearKernel::Erfcx and Dawson), their evaluation in double and
 * their measured error. In u = (x - K) / (x + K), K = ChebyshevScale:
 * erfcx(x)(K + x) on u in [-1, 1] (ErfcxTerms terms), and F(x)(K^2 + x^2)/x
 * (Dawson) on u in [-1, 0] and [0, 1] (DawsonTerms terms each: its tail
 * converges slowly in one piece). The shader evaluates the same series in
 * float from GetCoefficients() (vtkPiecewiseProjectedTetrahedraShaders.h
 * takes these sizes from here).
 *
 * Pure and thread-safe (the coefficients are built once, as a function-local
 * static). Not wrapped.
 */

#ifndef vtkPiecewiseLinearKernelFits_h
#define vtkPiecewiseLinearKernelFits_h

#include "PiecewiseIntegrationModule.h"

namespace vtkPiecewiseLinearKernelFits
{
/// Chebyshev terms of the erfcx fit and of each half of the Dawson fit
/// (relative fit errors 1e-8 and 8e-9, below float rounding).
constexpr int ErfcxTerms = 12;
constexpr int DawsonTerms = 20;
/// Scale K of the map u = (x - K) / (x + K) of [0, inf) onto [-1, 1).
constexpr double ChebyshevScale = 3.0;
// A kernel runs one Chebyshev pass of DawsonTerms for either function.
static_assert(ErfcxTerms <= DawsonTerms, "erfcx is padded to DawsonTerms");

/// The coefficients in float, as a shader's uniform arrays.
struct Coefficients
{
  float Erfcx[DawsonTerms];      // zeros beyond ErfcxTerms
  float DawsonLow[DawsonTerms];  // u in [-1, 0]
  float DawsonHigh[DawsonTerms]; // u in [0, 1]
};

/// The float coefficients (built at the first call).
PIECEWISEINTEGRATION_EXPORT const Coefficients& GetCoefficients();

/**
 * The fitted function of `function` (0: erfcx(x)(K + x), else
 * F(x)(K^2 + x^2)/x) at x >= 0, from the double-precision kernel.
 */
PIECEWISEINTEGRATION_EXPORT double Fitted(int function, double x);

/// The fit of `function` at x >= 0, summed in double from the double coefficients.
PIECEWISEINTEGRATION_EXPORT double Evaluate(int function, double x);

/**
 * Largest absolute error of both fits relative to the fitted function,
 * over a dense sample of x in [0, 1e6] (dense near 0, logarithmic above 10).
 */
PIECEWISEINTEGRATION_EXPORT double GetFitError();
}

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseLinearKernelFits.h
