/**
 * @class   vtkPiecewiseRayCastImageFilter
 * @brief   Exact, watertight ray casting of a tetrahedral mesh into a float image.
 *
 * A pipeline algorithm (no render window, no OpenGL) that casts one ray per
 * pixel centre through the 3-D cells of its input and integrates the segments
 * with a vtkUnstructuredGridVolumeRayIntegrator. Its output is the image the
 * integrator defines, free of the mappers' approximations, so it serves as a
 * reference for images and as a benchmark of integrators (ns per segment).
 *
 * Input: a vtkDataSet with point or cell scalars, the array selected with
 * SetInputArrayToProcess(0, 0, 0, association, name); by default the active
 * point scalars, else the active cell scalars. Tetrahedra are used as they
 * are; other 3-D cells are split with vtkCell::Triangulate (watertight across
 * cells only when neighbouring splits agree on shared faces); 0-, 1- and 2-D
 * cells are ignored. Tetrahedra whose volume is below 1e-12 of their longest
 * edge cubed are degenerate and contribute nothing. The tetrahedralisation is
 * cached until the input or its MTime changes.
 *
 * Output: vtkImageData of ImageSize[0] x ImageSize[1] x 1 points (spacing 1,
 * origin 0) whose active point scalars are a 4-component float array "RGBA":
 * premultiplied linear RGBA, row 0 at the bottom as in every VTK image.
 * Pixels whose rays hit nothing are 0, 0, 0, 0. The next image of the same
 * size is written into the same array when nothing else holds it (as
 * vtkImageData::AllocateScalars() reuses its scalars), which spares a frame
 * the allocation and clearing of 16 bytes a pixel; an array you keep a
 * reference to (or a shallow copy of the output) keeps its image.
 *
 * Rays. Pixel (i, j) has its centre at ((i + 0.5) / W, (j + 0.5) / H) in
 * normalised viewport coordinates, aspect = W / H, and uses the camera's view
 * transform, view angle (or horizontal view angle), parallel scale and window
 * centre (view shear and off-axis projection are not supported). Perspective
 * rays start at the eye; parallel rays start on the plane through the camera
 * position normal to the direction of projection. Only t >= 0 counts (t is
 * the distance along the unit ray direction); the clipping range is not
 * applied, so the camera may sit inside the mesh: the first segment then
 * starts at t = 0 with the scalar interpolated at the eye.
 *
 * Exactness and watertightness. Each ray is intersected with each candidate
 * tetrahedron exactly (a ray-centred frame, edge functions with exact signs
 * and a symbolic-perturbation tie-break on the point ids; the method is
 * explained in the source tree's Module/Integration/vtkPiecewiseExactPredicates.h):
 * every face is either crossed or not, identically for both cells that share
 * it, so a ray through a vertex, an edge or along a face is counted in exactly
 * one of the cells around it, never in none or two. Depth and scalars at a
 * crossed face come from its barycentric weights (linear on the face, so
 * perspective-correct), so neighbouring cells agree bit for bit on the shared
 * end point.
 *
 * Traversal (shared with vtkPiecewiseRayCastFunction, the front end for
 * VTK's vtkUnstructuredGridVolumeRayCastMapper). When the whole mesh lies in
 * front of the plane the rays start on (camera-space z < 0: the usual view
 * from outside), each ray enters through the boundary faces it crosses
 * (boundary tetrahedra binned by their pixel bounding box, 1e-6 pixel
 * margin, into 8 x 8 pixel tiles) and walks from neighbour to neighbour
 * through the faces it crosses, front to back. Otherwise (the eye inside or
 * beside the mesh) every tetrahedron is binned, those crossing the eye plane
 * of a perspective camera with boxes unbounded towards where they cross it,
 * each tile intersects its listed tetrahedra with the rays of the pixels
 * their box covers, and per pixel the segments (clipped to t >= 0) are
 * sorted by entry depth (ties by exit depth, then cell). Both give the same
 * segments. They are handed to the integrator front to back in batches (a
 * walk's of 128 segments, doubling up to 1024; the sorted segments 32 at a
 * time), the colour accumulated in front carried from batch to batch, until
 * the integrator's stop alpha (vtkPiecewiseRayIntegrator::GetStopAlpha(),
 * else 1). Empty space between segments (non-convex meshes, holes)
 * contributes nothing. With a Piecewise integrator and one-component
 * scalars, the tetrahedra whose scalar range its model calls clear
 * (opacity 0 there: vtkPiecewiseRayIntegrator::IsClear()) are walked
 * through but not handed over, since it would add exactly nothing for them:
 * the same image, fewer segments (NumberOfSegments counts those handed
 * over).
 *
 * Threading. RequestData calls the integrator's Initialize() once on the
 * calling thread (with an internal vtkVolume holding the property and no
 * mapper), then Integrate() from vtkSMPTools threads over the tiles, with
 * per-thread scratch arrays of the scalars' data type and component count
 * (integer scalars interpolated at the faces are rounded to the nearest).
 * Each pixel depends only on its own ray, so the output is bitwise identical
 * whatever the number of threads or their order.
 *
 * A missing camera, volume property or input is reported with vtkErrorMacro,
 * as are missing scalars; the output is then an all-zero image of the
 * requested size. An input without cells gives an all-zero image silently.
 *
 * @sa vtkPiecewiseLinearIntegrator vtkPiecewiseSceneSource
 * vtkUnstructuredGridVolumeRayCastMapper
 */

#ifndef vtkPiecewiseRayCastImageFilter_h
#define vtkPiecewiseRayCastImageFilter_h

#include "PiecewiseIntegrationModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class vtkCamera;
class vtkDataSet;
class vtkUnstructuredGridVolumeRayIntegrator;
class vtkVolumeProperty;

class PIECEWISEINTEGRATION_EXPORT vtkPiecewiseRayCastImageFilter : public vtkImageAlgorithm
{
public:
  static vtkPiecewiseRayCastImageFilter* New();
  vtkTypeMacro(vtkPiecewiseRayCastImageFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The camera that defines the rays. Default nullptr (an error at update).
   */
  virtual void SetCamera(vtkCamera*);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * Output size in pixels, width then height. Default 256 x 256; values
   * below 1 are treated as 1.
   */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /**
   * The transfer functions, handed to the integrator through an internal
   * vtkVolume. Default nullptr (an error at update).
   */
  virtual void SetVolumeProperty(vtkVolumeProperty*);
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  ///@{
  /**
   * The integrator of the segments. Default nullptr, in which case a
   * vtkPiecewiseLinearIntegrator is created at the first update (and then
   * returned by GetRayIntegrator()).
   */
  virtual void SetRayIntegrator(vtkUnstructuredGridVolumeRayIntegrator*);
  vtkGetObjectMacro(RayIntegrator, vtkUnstructuredGridVolumeRayIntegrator);
  ///@}

  /// Segments handed to the integrator by the last update (all pixels;
  /// not those of the clear tetrahedra).
  vtkGetMacro(NumberOfSegments, vtkIdType);

  /// Non-degenerate tetrahedra of the last update's input.
  vtkGetMacro(NumberOfTetrahedra, vtkIdType);

  /// Includes the camera, the property and the integrator.
  vtkMTimeType GetMTime() override;

protected:
  vtkPiecewiseRayCastImageFilter();
  ~vtkPiecewiseRayCastImageFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkCamera* Camera;
  int ImageSize[2];
  vtkVolumeProperty* VolumeProperty;
  vtkUnstructuredGridVolumeRayIntegrator* RayIntegrator;
  vtkIdType NumberOfSegments;
  vtkIdType NumberOfTetrahedra;

private:
  class vtkInternals;
  vtkInternals* Internals;

  vtkPiecewiseRayCastImageFilter(const vtkPiecewiseRayCastImageFilter&) = delete;
  void operator=(const vtkPiecewiseRayCastImageFilter&) = delete;
};

#endif
