/**
 * @file   vtkPiecewiseInline.h
 * @brief  Inlining hints for the per-segment and per-piece code paths.
 *
 * Integrate()'s segment loop is instantiated for every scalar type, which
 * exhausts the compiler's inlining budget for the unit: without the hint,
 * the piece loop, a kernel or the compositing becomes a call per segment or
 * per piece, each costing about as much as the thinnest piece's arithmetic
 * (Documentation/performance.md has the instruction counts).
 * VTK_PIECEWISE_NOINLINE keeps a rare path (a segment crossing breakpoints)
 * out of the loop it would otherwise bloat. vtkPiecewiseNonNegative() is
 * the clamp those paths apply to every interpolated value.
 */

#ifndef vtkPiecewiseInline_h
#define vtkPiecewiseInline_h

#if defined(__GNUC__)
#define VTK_PIECEWISE_ALWAYS_INLINE __attribute__((always_inline))
#define VTK_PIECEWISE_NOINLINE __attribute__((noinline))
#else
#define VTK_PIECEWISE_ALWAYS_INLINE
#define VTK_PIECEWISE_NOINLINE
#endif

#if defined(__SSE2__)
#include <emmintrin.h> // For maxsd
#endif

/**
 * max(x, 0), and 0 for NaN, without a branch: GCC compiles x > 0 ? x : 0
 * (and std::max against the constant) to a compare and a jump, one per
 * clamped value, where maxsd has exactly these semantics (the second
 * operand, 0, when x is NaN or x <= 0). The intrinsics cost two moves more
 * a value (_mm_set_sd clears the upper lane): with GCC or Clang on x86-64,
 * the one instruction itself.
 */
inline double vtkPiecewiseNonNegative(double x)
{
#if defined(__GNUC__) && defined(__x86_64__) && defined(__AVX__)
  const double zero = 0.0;
  __asm__("vmaxsd %1, %0, %0" : "+x"(x) : "x"(zero));
  return x;
#elif defined(__GNUC__) && defined(__x86_64__)
  const double zero = 0.0;
  __asm__("maxsd %1, %0" : "+x"(x) : "x"(zero));
  return x;
#elif defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(x), _mm_setzero_pd()));
#else
  return x > 0.0 ? x : 0.0;
#endif
}

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseInline.h
