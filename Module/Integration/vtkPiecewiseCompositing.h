/**
 * @file   vtkPiecewiseCompositing.h
 * @brief  Porter-Duff compositing of premultiplied RGBA, written once.
 *
 * Segment results are premultiplied (r, g, b, alpha). Front to back a new
 * piece goes *under* what is accumulated (Under: C += (1 - A) c,
 * A += (1 - A) alpha); back to front it goes *over* it (Over: C = c +
 * (1 - alpha) C, A = alpha + (1 - alpha) A). Both orders give the same result
 * (Documentation/mathematics.md, equations 1.12 and 1.13); used by every
 * integrator, the image filter and the tests.
 */

#ifndef vtkPiecewiseCompositing_h
#define vtkPiecewiseCompositing_h

#include "vtkPiecewiseInline.h"

namespace vtkPiecewiseCompositing
{
/// Put `piece` behind `accumulated` (front-to-back traversal).
template <typename A, typename P>
VTK_PIECEWISE_ALWAYS_INLINE inline void Under(A accumulated[4], const P piece[4])
{
  const A t = A(1) - accumulated[3];
  accumulated[0] += t * piece[0];
  accumulated[1] += t * piece[1];
  accumulated[2] += t * piece[2];
  accumulated[3] += t * piece[3];
}

/// Put `piece` in front of `accumulated` (back-to-front traversal).
template <typename A, typename P>
VTK_PIECEWISE_ALWAYS_INLINE inline void Over(A accumulated[4], const P piece[4])
{
  const A t = A(1) - piece[3];
  accumulated[0] = piece[0] + t * accumulated[0];
  accumulated[1] = piece[1] + t * accumulated[1];
  accumulated[2] = piece[2] + t * accumulated[2];
  accumulated[3] = piece[3] + t * accumulated[3];
}
} // namespace vtkPiecewiseCompositing

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseCompositing.h
