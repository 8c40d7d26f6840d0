/**
 * @class   vtkPiecewiseRayCastFunction
 * @brief   Exact, watertight ray casting of tetrahedra for vtkUnstructuredGridVolumeRayCastMapper.
 *
 * A vtkUnstructuredGridVolumeRayCastFunction for
 * vtkUnstructuredGridVolumeRayCastMapper::SetRayCastFunction(), in place of
 * the default vtkUnstructuredGridBunykRayCastFunction. It shares its
 * traversal with vtkPiecewiseRayCastImageFilter (one implementation, two
 * front ends), so with the same integrator the mapper's 8-bit image matches
 * the filter's float image up to quantisation and the mapper's early
 * termination at alpha 0.99:
 *
 * - Exact and watertight: each ray is intersected with the candidate
 *   tetrahedra with exact edge-function signs and a symbolic-perturbation
 *   tie-break on the point ids; a ray through a vertex, an edge or along a
 *   face is counted in exactly one cell around it, never in none or two (no
 *   dark lines along the tetrahedralisation), and the ray may leave and
 *   re-enter a non-convex mesh.
 * - Perspective-correct scalars: the near and far scalars are interpolated
 *   in 3-D with the barycentric weights of the crossed faces; bit for bit
 *   equal on a face shared by two cells. Cell scalars: the mapper looks up
 *   the value of the source cell of each segment (near = far).
 * - Intermixed geometry: the iterator's Bounds (depths in [0, 1] between the
 *   camera's near and far clipping planes, from the mapper's z-buffer) clip
 *   every ray; a segment cut by a bound gets the scalar at the cut
 *   (linear along the ray inside a tetrahedron).
 * - Any 3-D cells: tetrahedra as they are; other 3-D cells split with
 *   vtkCell::Triangulate (watertight across cells when neighbouring splits
 *   agree on shared faces); 0-, 1- and 2-D cells and degenerate tetrahedra
 *   are ignored, silently. The split is cached until the mapper's input or its
 *   MTime changes (GetNumberOfTetrahedralizations() counts the rebuilds).
 * - Traversal: each ray walks from cell to neighbour through the faces it
 *   crosses, starting where it enters the mesh through a boundary face (or in
 *   the cell cut by the near plane when the camera is inside), chains sorted
 *   by depth; exactly the segments of a brute-force test of every cell (the
 *   same predicates, the same bits), produced front to back only as far as
 *   the mapper asks (it stops at alpha 0.99), in batches of 128 segments
 *   that double up to 1 024 (resuming a walk costs far more than its
 *   segments). The iterators' MaxNumberOfIntersections defaults to 1 024 and
 *   caps the batches. When the mapper's integrator is a Piecewise one and
 *   the scalars have one component, the cells whose scalar range its model
 *   calls clear (vtkPiecewiseRayIntegrator::IsClear(): opacity 0, nothing to add)
 *   are walked through but not returned; they are found when the mapper
 *   asks for its first iterator of a render (after it initialised the
 *   integrator) and kept while the mesh, scalars and model stay.
 * - Threads: Initialize() (on the mapper's thread) transforms and bins the
 *   boundary tetrahedra (and those cut by the near plane) by their projected
 *   pixel boxes into tiles; then the function is read-only, and each of the
 *   mapper's threads uses its own iterator (NewIterator()) with its own
 *   scratch memory.
 *
 * Rays. The mapper shows its image as a texture stretched over the viewport
 * whose first and last texel centres sit on the viewport's edges, so pixel
 * x of an image of ImageViewportSize[0] = V pixels (ImageOrigin 0 and
 * ImageInUseSize V, as VTK's mapper uses) is cast through the normalised
 * viewport coordinate x / (V - 1), where it is displayed (as the Bunyk
 * function does); likewise for rows. The camera's view transform, view angle
 * (or horizontal view angle), parallel scale and window centre define the
 * rays, with the renderer's aspect; view shear and off-axis projection are
 * not supported. The volume's model-to-world matrix is honoured; lengths are
 * world distances.
 *
 * @sa vtkPiecewiseRayCastImageFilter vtkPiecewiseLinearIntegrator
 * vtkUnstructuredGridVolumeRayCastMapper vtkUnstructuredGridBunykRayCastFunction
 */

#ifndef vtkPiecewiseRayCastFunction_h
#define vtkPiecewiseRayCastFunction_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkUnstructuredGridVolumeRayCastFunction.h"

class vtkPiecewiseRayCastFunctionIterator;

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseRayCastFunction
  : public vtkUnstructuredGridVolumeRayCastFunction
{
public:
  static vtkPiecewiseRayCastFunction* New();
  vtkTypeMacro(vtkPiecewiseRayCastFunction, vtkUnstructuredGridVolumeRayCastFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Called by the mapper before each render: checks the renderer, volume,
   * mapper and input (errors for missing ones; an input without points
   * renders nothing silently), updates the tetrahedra if the input changed,
   * and bins them for the current view.
   */
  void Initialize(vtkRenderer* ren, vtkVolume* vol) override;

  /// Called by the mapper after each render.
  void Finalize() override;

  /// An iterator over the segments of one pixel's ray; one per thread.
  VTK_NEWINSTANCE
  vtkUnstructuredGridVolumeRayCastIterator* NewIterator() override;

  /**
   * How many times the input has been split into tetrahedra (once per new
   * input or input MTime, not per render).
   */
  vtkIdType GetNumberOfTetrahedralizations();

  /// Non-degenerate tetrahedra of the current input (after Initialize()).
  vtkIdType GetNumberOfTetrahedra();

protected:
  vtkPiecewiseRayCastFunction();
  ~vtkPiecewiseRayCastFunction() override;

private:
  friend class vtkPiecewiseRayCastFunctionIterator;
  class vtkInternals;
  vtkInternals* Internals;

  vtkPiecewiseRayCastFunction(const vtkPiecewiseRayCastFunction&) = delete;
  void operator=(const vtkPiecewiseRayCastFunction&) = delete;
};

#endif
