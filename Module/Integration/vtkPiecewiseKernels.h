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

inline void Emit(const Value& f, const Value& b, double wf, double wb, double alpha, double rgba[4])
{
  rgba[0] = wf * f.L[0] + wb * b.L[0];
  rgba[1] = wf * f.L[1] + wb * b.L[1];
  rgba[2] = wf * f.L[2] + wb * b.L[2];
  rgba[3] = alpha;
}

/**
 * Homogeneous: tau and L constant at the piece's averages. alpha is exact
 * (the optical depth of a linear tau is (a+b)/2); L is the emission-weighted
 * mean (2a+b : a+2b), so the kernel is exact to first order in a+b.
 */
struct Homogeneous
{
  void operator()(double l, const Value& f, const Value& b, double rgba[4]) const
  {
    const double a = std::max(f.Tau * l, 0.0), c = std::max(b.Tau * l, 0.0), s = a + c;
    if (!(s > 0.0))
    {
      rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0;
      return;
    }
    const double alpha = s < HUGE_VAL ? -std::expm1(-0.5 * s) : 1.0;
    const double wf = s < HUGE_VAL ? (2.0 * a + c) / (3.0 * s) : (a >= c ? 1.0 : 0.5);
    Emit(f, b, alpha * wf, alpha * (1.0 - wf), alpha, rgba);
  }
};

/// Exact for linear L and tau: Psi through erfcx/Dawson with stable branches.
struct Linear
{
  void operator()(double l, const Value& f, const Value& b, double rgba[4]) const
  {
    double wf, wb;
    const double alpha = vtkPiecewiseLinearKernel::Weights(f.Tau * l, b.Tau * l, wf, wb);
    Emit(f, b, wf, wb, alpha, rgba);
  }
};
} // namespace vtkPiecewiseKernels

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseKernels.h
