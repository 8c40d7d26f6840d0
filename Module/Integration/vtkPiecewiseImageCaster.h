/**
 * @file    vtkPiecewiseImageCaster.h
 * @brief   A whole float image ray cast tile by tile (vtkPiecewiseRayCastImageFilter's loop).
 *
 * Private (not installed, not wrapped). Owns the per-frame loop over the
 * pixels of an image: it chooses the traversal (vtkPiecewiseRayTraversal),
 * bins the tetrahedra into tiles of DefaultTileSize^2 pixels, runs the tiles
 * on vtkSMPTools threads with per-thread scratch, and hands each pixel's
 * segments to the integrator front to back in batches of at most 32, the
 * colour in front carried from batch to batch, until the pixel is opaque.
 * vtkPiecewiseRayCastImageFilter is its pipeline front end;
 * vtkPiecewiseRayCastFunction has no such loop (VTK's mapper drives its
 * pixels) and calls the traversal directly.
 *
 * Rays start at t = 0 on the camera-space plane z = 0 (the eye, or the plane
 * through a parallel camera's position). With the whole mesh in front of it,
 * each ray enters through boundary faces and walks from neighbour to
 * neighbour: only the cells on the ray are intersected, front to back, and
 * the walk stops at alpha 1. A mesh that reaches the plane (the eye inside or
 * beside it) is cast by intersecting each ray with every tetrahedron binned
 * in its tile, each listed cell loaded once for the rays of the tile its
 * pixel box covers, then sorting. Both give the same segments (same
 * predicates, same bits: vtkPiecewiseExactPredicates.h).
 *
 * Each pixel depends only on its own ray, so the image is bitwise identical
 * whatever the number of threads or their order.
 */

#ifndef vtkPiecewiseImageCaster_h
#define vtkPiecewiseImageCaster_h

#include "vtkPiecewiseRayTraversal.h" // For Scalars
#include "vtkType.h"

class vtkPiecewiseCameraRays;
class vtkPiecewiseTetraMesh;
class vtkUnstructuredGridVolumeRayIntegrator;

namespace vtkPiecewiseImageCaster
{
/**
 * Cast the view.W x view.H pixels of `view` through `mesh` (at least one
 * tetrahedron) and write premultiplied RGBA, 4 floats per pixel, row j at
 * image + 4 W j, into `image`: every pixel, so `image` need not be
 * cleared. `scalars` and `scalarType` (the data type of the scalars' array:
 * the integrator's near and far arrays are of it) feed the integrator,
 * already initialised. The segments of the tetrahedra
 * `skip` marks (vtkPiecewiseRayTraversal::ClearCells(), or nullptr) are not
 * handed over: the walks pass through them. `bins` is scratch the caller
 * keeps from frame to frame (rebuilt for each view; kept, its memory need not
 * be allocated and faulted in again). Returns the number of segments handed
 * to the integrator.
 */
vtkIdType Cast(const vtkPiecewiseTetraMesh& mesh, const vtkPiecewiseCameraRays& view,
  const vtkPiecewiseRayTraversal::Scalars& scalars, int scalarType,
  vtkUnstructuredGridVolumeRayIntegrator* integrator, const unsigned char* skip, float* image,
  vtkPiecewiseRayTraversal::Bins& bins);
} // namespace vtkPiecewiseImageCaster

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseImageCaster.h
