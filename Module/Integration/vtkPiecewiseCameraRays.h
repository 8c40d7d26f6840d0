/**
 * @class   vtkPiecewiseCameraRays
 * @brief   The rays of a camera's pixels, and the pixels a tetrahedron covers.
 *
 * Private (not installed, not wrapped, not a vtkObject). Owns the mapping
 * between the pixels of an image and the rays of a vtkCamera, both ways:
 * Ray() gives the ray of pixel (i, j) in the dataset's frame (origin and unit,
 * world-length direction), CameraRay() the same ray in camera space,
 * ToCamera() a dataset point in camera space, and ProjectTetra() the pixel
 * range a tetrahedron's rays may cross, for the traversal's bins
 * (vtkPiecewiseRayTraversal). Set() reads the camera's view transform, view
 * angle (or horizontal view angle), parallel scale and window centre; view
 * shear and off-axis projection are not supported.
 *
 * Pixel i of W has the screen coordinate (ScaleX * (2 i + AX)) / DX +
 * ScaleX * Cx (tangent of the angle for a perspective camera, distance for a
 * parallel one), likewise for rows. Pixel centres of a W-pixel image (what
 * Set() chooses): AX = 1 - W, DX = W; SetPixelMapping() places them
 * otherwise (the ray-cast mapper's texels). Perspective rays start at the
 * eye; parallel rays on the plane through the camera position (camera-space
 * z = 0); t >= 0 is in front of it.
 *
 * Everything but the setters is const and thread-safe.
 */

#ifndef vtkPiecewiseCameraRays_h
#define vtkPiecewiseCameraRays_h

#include "vtkType.h"

class vtkCamera;

class vtkPiecewiseCameraRays
{
public:
  bool Parallel = false;
  int W = 1, H = 1;
  double AX = 0.0, DX = 1.0, AY = 0.0, DY = 1.0;
  double R[3][3]; // world -> camera rotation (rows: right, up, backwards)
  double T[3];
  double Eye[3];
  double ScaleX = 1.0, ScaleY = 1.0; // tangents (perspective) or half sizes
  double Cx = 0.0, Cy = 0.0;         // window centre
  // Model (dataset) -> world transform, when not the identity.
  bool HasModel = false;
  double ModelToCamera[3][4]; // R [M] + T
  double CameraToModel[3][4]; // its inverse
  double EyeModel[3];

  /**
   * From the camera's view transform, view angle (or horizontal view
   * angle), parallel scale and window centre, `aspect` = width / height
   * of the viewport; pixel centres of a w x h image. false if the camera
   * is degenerate.
   */
  bool Set(vtkCamera* camera, int w, int h, double aspect);
  /// Rows and columns placed as explicit (A, D) pairs instead (see above).
  void SetPixelMapping(double ax, double dx, double ay, double dy);
  /// Rays in the frame of a dataset placed with `modelToWorld` (row-major
  /// 4x4, affine); lengths stay world distances. nullptr: the identity.
  void SetModelToWorld(const double* modelToWorld);

  /// Screen coordinates of column i and row j.
  double X(int i) const
  {
    return (this->ScaleX * (2.0 * i + this->AX)) / this->DX + this->ScaleX * this->Cx;
  }
  double Y(int j) const
  {
    return (this->ScaleY * (2.0 * j + this->AY)) / this->DY + this->ScaleY * this->Cy;
  }
  /// Continuous pixel index of a screen coordinate (inverse of X and Y).
  double PixelX(double x) const
  {
    return ((x / this->ScaleX - this->Cx) * this->DX - this->AX) * 0.5;
  }
  double PixelY(double y) const
  {
    return ((y / this->ScaleY - this->Cy) * this->DY - this->AY) * 0.5;
  }

  /// The ray of pixel (i, j) in the dataset's frame: origin and unit
  /// (world-length) direction; t >= 0 is in front of the eye (perspective)
  /// or of the plane through the camera position (parallel).
  void Ray(int i, int j, double o[3], double d[3]) const;
  /// The camera-space point and direction of the same ray.
  void CameraRay(int i, int j, double o[3], double d[3]) const;
  /// A point of the dataset in camera space.
  void ToCamera(const double p[3], double c[3]) const;

  /**
   * Pixel range [i0, i1] x [j0, j1] (in `range`) of the rays that may cross
   * the tetrahedron with point ids `ids` into `cameraPoints` (camera space, 3
   * coordinates each), with a 1e-6 pixel margin for rays that graze it; false
   * if it is off screen or never hit at t >= 0. Conservative: a cell that
   * crosses the eye plane of a perspective camera has a box unbounded towards
   * where it crosses it.
   */
  bool ProjectTetra(const double* cameraPoints, const vtkIdType* ids, int range[4]) const;
  /// The same for the convex hull of `n` points (a face: 3).
  bool ProjectPoints(const double* cameraPoints, const vtkIdType* ids, int n, int range[4]) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseCameraRays.h
