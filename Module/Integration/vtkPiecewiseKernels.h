/**
 * @file   vtkPiecewiseKernels.h
 * @brief  The per-piece kernels: (length, front, back) -> premultiplied RGBA.
 *
 * A piece has luminance L and attenuation tau linear along it, from `front`
 * (eye side) to `back`. With a = tau_f l, b = tau_b l, every kernel returns
 * alpha and a colour w_f L_f + w_b L_b; they differ only in how they get the
 * weights. Documentation/integrators.md derives each and its error bound. The
 * GLSL of the projected-tetrahedra mapper mirrors these under the same names.
 */

#ifndef vtkPiecewiseKernels_h
#define vtkPiecewiseKernels_h

#include "vtkPiecewiseLinearKernel.h"
#include "vtkPiecewiseTransferFunction.h"

#include <algorithm>
#include <cmath>

namespace vtkPiecewiseKernels
{
using Value = vtkPiecewiseTransferFunction::Value;

VTK_PIECEWISE_ALWAYS_INLINE inline void Emit(
  const Value& f, const Value& b, double wf, double wb, double alpha, double rgba[4])
{
  rgba[0] = wf * f.L[0] + wb * b.L[0];
  rgba[1] = wf * f.L[1] + wb * b.L[1];
  rgba[2] = wf * f.L[2] + wb * b.L[2];
  rgba[3] = alpha;
}

/// A piece of one colour (L_f == L_b: a discretized map's bins) is L alpha
/// however a kernel splits alpha between its ends, and every kernel's alpha
/// is exact: what each would give (to rounding), without its weights.
VTK_PIECEWISE_ALWAYS_INLINE inline bool OneColour(const Value& f, const Value& b)
{
  return f.L[0] == b.L[0] && f.L[1] == b.L[1] && f.L[2] == b.L[2];
}
/// Such a piece's premultiplied RGBA from its alpha: the same bits as
/// Emit(f, b, alpha, 0, alpha) (0 L_b is 0: L is finite), without the
/// back's products.
VTK_PIECEWISE_ALWAYS_INLINE inline void EmitOneColour(const Value& f, double alpha, double rgba[4])
{
  rgba[0] = alpha * f.L[0];
  rgba[1] = alpha * f.L[1];
  rgba[2] = alpha * f.L[2];
  rgba[3] = alpha;
}
/// With the exact alpha.
VTK_PIECEWISE_ALWAYS_INLINE inline void OneColourPiece(
  double l, const Value& f, const Value& b, double rgba[4])
{
  EmitOneColour(f, vtkPiecewiseLinearKernel::Alpha(f.Tau * l, b.Tau * l), rgba);
}

/**
 * Homogeneous: tau and L constant at the piece's averages. alpha is exact
 * (the optical depth of a linear tau is (a+b)/2); L is the emission-weighted
 * mean (2a+b : a+2b), so the kernel is exact to first order in a+b.
 */
struct Homogeneous
{
  VTK_PIECEWISE_ALWAYS_INLINE void operator()(
    double l, const Value& f, const Value& b, double rgba[4]) const
  {
    const double a = vtkPiecewiseNonNegative(f.Tau * l);
    const double c = vtkPiecewiseNonNegative(b.Tau * l), s = a + c;
    if (!(s > 0.0))
    {
      rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0;
      return;
    }
    const double alpha = vtkPiecewiseLinearKernel::Alpha(a, c);
    const double wf = s < HUGE_VAL ? (2.0 * a + c) / (3.0 * s) : (a >= c ? 1.0 : 0.5);
    Emit(f, b, alpha * wf, alpha * (1.0 - wf), alpha, rgba);
  }
};

/**
 * Thin pieces: alpha exact, the back-weight fraction from its expansion in
 * the optical depth s = a + b to first order (r = a / s the front's share):
 *   beta = (2 - r) / 3 + s (r^2 - r - 1) / 30 + O(s^2),
 * the thin limit of the homogeneous kernel plus its first correction
 * (Documentation/integrators.md derives it). For s <= MaximumDepth the
 * remainder is below K s^2 with K = 1e-3 (measured 6.8e-4 on a 20 x 21 grid
 * of s and r against the exact kernel, asserted by
 * TestPiecewiseAdaptiveIntegrator), so the colour errs by at most
 * K s^2 alpha |L_b - L_f|. Cost: the homogeneous kernel's plus three
 * multiply-adds. Meant for s <= MaximumDepth only (the adaptive integrator's
 * choice); beyond it the expansion is not an approximation.
 */
struct Thin
{
  static constexpr double MaximumDepth = 2.0;
  static constexpr double RemainderConstant = 1e-3;

  VTK_PIECEWISE_ALWAYS_INLINE void operator()(
    double l, const Value& f, const Value& b, double rgba[4]) const
  {
    const double a = vtkPiecewiseNonNegative(f.Tau * l);
    const double c = vtkPiecewiseNonNegative(b.Tau * l), s = a + c;
    if (!(s > 0.0))
    {
      rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0;
      return;
    }
    const double alpha = vtkPiecewiseLinearKernel::Alpha(a, c);
    const double r = a / s;
    const double beta = (2.0 - r) / 3.0 + s * (r * r - r - 1.0) / 30.0;
    Emit(f, b, alpha * (1.0 - beta), alpha * beta, alpha, rgba);
  }
};

/**
 * Very thin pieces: the thin-piece kernel with alpha = 1 - exp(-t) (t = s / 2
 * the piece's optical depth) from its series to t^4,
 *   alpha = t (1 - t (1/2 - t (1/6 - t/24))),
 * instead of a call to expm1. For t <= 1 the series alternates with
 * decreasing terms, so this alpha is below the exact one by at most t^5/120
 * (asserted by TestPiecewiseAdaptiveIntegrator); it is meant for
 * t <= MaximumDepth, where that is at most t^4/60 of alpha (alpha >= t/2).
 * The adaptive integrator takes it where that error, times the light, fits
 * its budget (Documentation/adaptive.md).
 */
struct ThinSeries
{
  static constexpr double MaximumDepth = 0.25; // in t = s / 2

  /**
   * The thin-piece kernel's weights without a division: with the series,
   * alpha = s q where q = (1 - t (1/2 - t (1/6 - t/24))) / 2, so the back
   * weight alpha beta = (2 alpha - q a) / 3 + (q a^2 - alpha a - alpha s) / 30
   * (alpha r = q a, alpha s r^2 = q a^2): the same expansion, and for s = 0
   * the weights vanish by themselves. Ends must be >= 0 (the model's are).
   */
  VTK_PIECEWISE_ALWAYS_INLINE void operator()(
    double l, const Value& f, const Value& b, double rgba[4]) const
  {
    const double a = f.Tau * l, s = a + b.Tau * l;
    const double q = AlphaOverDepth(0.5 * s);
    const double alpha = s * q;
    const double wb = (2.0 * alpha - q * a) * (1.0 / 3.0) + (q * a * a - alpha * (a + s)) * (1.0 / 30.0);
    Emit(f, b, alpha - wb, wb, alpha, rgba);
  }
  /// alpha / s from the series (s = 2 t): (1 - t (1/2 - t (1/6 - t/24))) / 2.
  VTK_PIECEWISE_ALWAYS_INLINE static double AlphaOverDepth(double t)
  {
    return 0.5 * (1.0 - t * (0.5 - t * (1.0 / 6.0 - t * (1.0 / 24.0))));
  }
  /// alpha = 2 t AlphaOverDepth(t) (the same bits: the factors 2 and 1/2 are exact).
  static double Alpha(double t) { return (2.0 * t) * AlphaOverDepth(t); }
};

/// Exact for linear L and tau: Psi through erfcx/Dawson with stable branches.
struct Linear
{
  VTK_PIECEWISE_ALWAYS_INLINE void operator()(
    double l, const Value& f, const Value& b, double rgba[4]) const
  {
    double wf, wb;
    const double alpha = vtkPiecewiseLinearKernel::Weights(f.Tau * l, b.Tau * l, wf, wb);
    Emit(f, b, wf, wb, alpha, rgba);
  }
};
/**
 * Partial pre-integration: exact alpha, the back-weight fraction beta from
 * the table of vtkPiecewisePartialPreIntegrator (bilinear on
 * w = 1 - 1/sqrt(1+t), q = sqrt(a/(a+b))); |beta error| the table's
 * (vtkPiecewisePartialPreIntegrator::MeasureTableError: 1.7e-4 at worst for
 * the default table).
 */
struct PsiTable
{
  const float* Beta;
  int NG, NR;

  VTK_PIECEWISE_ALWAYS_INLINE double BetaAt(double a, double b, double& alpha) const
  {
    const double s = a + b, t = 0.5 * s;
    if (!(t < HUGE_VAL))
    {
      alpha = 1.0;
      return 0.0;
    }
    alpha = vtkPiecewiseLinearKernel::Alpha(a, b);
    const double w = 1.0 - 1.0 / std::sqrt(1.0 + t);
    const double q = std::sqrt(a / s);
    const double gi = w * (this->NG - 1), qj = q * (this->NR - 1);
    const int i = std::min(static_cast<int>(gi), this->NG - 2);
    const int j = std::min(static_cast<int>(qj), this->NR - 2);
    const double fg = gi - i, fq = qj - j;
    const float* row0 = this->Beta + static_cast<size_t>(i) * this->NR + j;
    const float* row1 = row0 + this->NR;
    const double lo = row0[0] + fq * (row0[1] - row0[0]);
    const double hi = row1[0] + fq * (row1[1] - row1[0]);
    return lo + fg * (hi - lo);
  }

  VTK_PIECEWISE_ALWAYS_INLINE void operator()(
    double l, const vtkPiecewiseKernels::Value& f, const vtkPiecewiseKernels::Value& b, double rgba[4]) const
  {
    const double a = vtkPiecewiseNonNegative(f.Tau * l);
    const double c = vtkPiecewiseNonNegative(b.Tau * l);
    if (!(a + c > 0.0))
    {
      rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0;
      return;
    }
    double alpha;
    const double beta = this->BetaAt(a, c, alpha);
    vtkPiecewiseKernels::Emit(f, b, alpha * (1.0 - beta), alpha * beta, alpha, rgba);
  }
};
/**
 * A whole segment across breakpoints, from the model's integrals at its
 * lower and higher scalar (vtkPiecewiseTransferFunction::IntegralTo), in
 * O(1) however many pieces it crosses. With g = length / (hi - lo):
 * optical depth D = g dTau, emission E = g dEmission and
 *   colour = E alpha / D - sigma e^(-D/2) g^2 H,  H = dMoment - Tmid dEmission,
 * Tmid the mean of the two Tau, sigma = +1 when the front (eye side) is the
 * lower scalar, else -1: the attenuation expanded about the segment's middle
 * to first order (Documentation/adaptive.md derives it), e^(-D/2) from its
 * series to D^2. For D <= 1 every channel errs by at most
 * ErrorConstant dl D^3, dl the largest change of L along the segment
 * (at most dVariation), plus rounding and the error of the given
 * q = alpha / D; TestPiecewiseAdaptiveIntegrator asserts the bound against
 * the exact pieces. Returns alpha = q D in rgba[3]; a channel is clamped at
 * 0 (where L is nearly 0 the expansion may round just below). Callers must
 * check the result is finite: integrals that overflow (ends near DBL_MAX)
 * give NaN.
 */
struct Whole
{
  static constexpr double ErrorConstant = 1.0 / 20.0; // >= 1/24 + 1/192
  using Integral = vtkPiecewiseTransferFunction::Integral;

  VTK_PIECEWISE_ALWAYS_INLINE static void Emission(const Integral& lo, const Integral& hi, double g,
    double sigma, double D, double q, double rgba[4])
  {
    const double tmid = 0.5 * (lo.Tau + hi.Tau);
    const double w0 = g * q, w1 = sigma * g * g * (1.0 - D * (0.5 - D * 0.125));
    for (int c = 0; c < 3; ++c)
    {
      const double dE = hi.Emission[c] - lo.Emission[c];
      const double H = (hi.Moment[c] - lo.Moment[c]) - tmid * dE;
      // The exact colour is >= 0: the clamp only brings it closer.
      rgba[c] = std::max(w0 * dE - w1 * H, 0.0);
    }
    rgba[3] = q * D;
  }
};
} // namespace vtkPiecewiseKernels

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseKernels.h
