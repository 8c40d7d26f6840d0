/**
 * @class   vtkPiecewiseTetraTraversal
 * @brief   Exact, watertight ray-tetrahedron traversal shared by the Piecewise ray casters.
 *
 * Private (not installed, not wrapped, not a vtkObject). The one
 * implementation behind vtkPiecewiseRayCastImageFilter (float images) and
 * vtkPiecewiseRayCastFunction (VTK's vtkUnstructuredGridVolumeRayCastMapper):
 *
 * - Mesh: Update(dataset) copies the points as doubles and lists the
 *   non-degenerate tetrahedra (tetrahedra as they are, other 3-D cells split
 *   with vtkCell::Triangulate, 0-, 1- and 2-D cells ignored), cached until the
 *   dataset or its MTime changes; GetNumberOfTetrahedralizations() counts the
 *   rebuilds.
 * - Rays: View maps pixels to rays (origin, unit direction) from a vtkCamera;
 *   Bins lists the tetrahedra per tile of pixels from their projected boxes.
 * - Segments of one ray: AddSegment() intersects one ray with one
 *   tetrahedron exactly (ray-centred frame of Woop, Benthin and Wald 2013,
 *   edge functions in point-id order with exact signs and symbolic
 *   perturbation: every face is crossed or not identically for both cells
 *   that share it) and keeps the part in [tMin, tMax]; RaySegments::Sort()
 *   orders them by entry, exit, then tetrahedron; Fill() hands a batch to the
 *   arrays of vtkUnstructuredGridVolumeRayIntegrator::Integrate, scalars
 *   interpolated with the barycentric weights of the crossed faces (so
 *   perspective-correct, and bit-identical on a face shared by two cells).
 *   TracePixel() and TraceRay() are the per-ray front ends (binned / all
 *   tetrahedra); StartWalk() and WalkSegments() give the same segments by
 *   walking through neighbours from the faces where the ray enters (face
 *   adjacency built with the tetrahedra).
 *
 * All methods but Update() and Bins::Build() are const and thread-safe.
 */

#ifndef vtkPiecewiseTetraTraversal_h
#define vtkPiecewiseTetraTraversal_h

#include "vtkType.h"

#include <cstddef>
#include <limits>
#include <vector>

class vtkCamera;
class vtkDataArray;
class vtkDataSet;
class vtkDoubleArray;
class vtkIdList;

class vtkPiecewiseTetraTraversal
{
public:
  //----------------------------------------------------------------------------
  // Mesh.

  /// Rebuild the tetrahedra if `input` or its MTime changed; true if it did.
  bool Update(vtkDataSet* input);
  /// Forget the cached tetrahedralisation (the next Update() rebuilds).
  void Reset();

  vtkIdType GetNumberOfPoints() const
  {
    return static_cast<vtkIdType>(this->Points.size() / 3);
  }
  vtkIdType GetNumberOfTetrahedra() const
  {
    return static_cast<vtkIdType>(this->TetraCell.size());
  }
  /// 3 coordinates per point.
  const double* GetPoints() const { return this->Points.data(); }
  /// 4 point ids per tetrahedron.
  const vtkIdType* GetTetra() const { return this->Tetra.data(); }
  /// Source cell of each tetrahedron.
  const vtkIdType* GetTetraCell() const { return this->TetraCell.data(); }
  /// How many times Update() has (re)built the tetrahedra.
  vtkIdType GetNumberOfTetrahedralizations() const { return this->Tetrahedralizations; }
  /// Tetrahedron t has a face shared with no other (or with more than one).
  bool IsBoundary(vtkIdType t) const { return this->Boundary[t] != 0; }
  /// 4 t + k of the tetrahedron and local face across face k of t, or -1.
  vtkIdType GetNeighbor(vtkIdType t, int k) const { return this->Neighbor[4 * t + k]; }

  //----------------------------------------------------------------------------
  // Rays.

  /// A ray in the ray-centred frame (origin on the ray, ray along +z after a
  /// permutation and shear).
  struct RayFrame
  {
    double O[3];
    int Kx, Ky, Kz;
    double Sx, Sy, Sz;
    void Set(const double o[3], const double d[3]);
  };

  /**
   * Pixels to rays. Pixel i of W has the screen coordinate
   * (ScaleX * (2 i + AX)) / DX + ScaleX * Cx (tangent of the angle for a
   * perspective camera, distance for a parallel one), likewise for rows.
   * Pixel centres of a W-pixel image: AX = 1 - W, DX = W.
   */
  struct View
  {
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

    double X(int i) const { return (this->ScaleX * (2.0 * i + this->AX)) / this->DX + this->ScaleX * this->Cx; }
    double Y(int j) const { return (this->ScaleY * (2.0 * j + this->AY)) / this->DY + this->ScaleY * this->Cy; }
    /// Continuous pixel index of a screen coordinate (inverse of X and Y).
    double PixelX(double x) const { return ((x / this->ScaleX - this->Cx) * this->DX - this->AX) * 0.5; }
    double PixelY(double y) const { return ((y / this->ScaleY - this->Cy) * this->DY - this->AY) * 0.5; }
    /// The ray of pixel (i, j) in the dataset's frame: origin and unit
    /// (world-length) direction; t >= 0 is in front of the eye (perspective)
    /// or of the plane through the camera position (parallel).
    void Ray(int i, int j, double o[3], double d[3]) const;
    /// The camera-space point and direction of the same ray.
    void CameraRay(int i, int j, double o[3], double d[3]) const;
    /// A point of the dataset in camera space.
    void ToCamera(const double p[3], double c[3]) const;
  };

  /// Tetrahedra binned by their pixel bounding box (1e-6 pixel margin) into
  /// square tiles of pixels.
  struct Bins
  {
    int TileSize = 8;
    int TilesX = 0, TilesY = 0;
    std::vector<int> Ranges;          // i0, i1, j0, j1 per tetrahedron
    std::vector<vtkIdType> TileStart; // tiles + 1 offsets into TileList
    std::vector<vtkIdType> TileList;  // tetrahedra, increasing per tile
    /**
     * Bin the tetrahedra; with `starts`, only those where a walk may start:
     * boundary tetrahedra and those that cross the camera-space plane
     * z = startZ (where the rays start).
     */
    void Build(const vtkPiecewiseTetraTraversal& mesh, const View& view, int tileSize,
      bool starts = false, double startZ = 0.0);
    const vtkIdType* Begin(int tile) const { return this->TileList.data() + this->TileStart[tile]; }
    const vtkIdType* End(int tile) const { return this->TileList.data() + this->TileStart[tile + 1]; }
    bool Covers(vtkIdType t, int i, int j) const
    {
      const int* r = this->Ranges.data() + 4 * t;
      return i >= r[0] && i <= r[1] && j >= r[2] && j <= r[3];
    }
  };

  /// One crossed face: global point ids in increasing order, their
  /// barycentric weights (not normalised), the sum and the ray parameter.
  struct FaceHit
  {
    vtkIdType V[3];
    double W[3];
    double Sum;
    double T;
  };

  struct Segment
  {
    double TIn; // clipped to [tMin, tMax]
    double TOut;
    vtkIdType Tetra;
    std::size_t Hit; // its entry and exit faces: Hits[Hit], Hits[Hit + 1]
    bool operator<(const Segment& o) const
    {
      if (this->TIn != o.TIn)
      {
        return this->TIn < o.TIn;
      }
      if (this->TOut != o.TOut)
      {
        return this->TOut < o.TOut;
      }
      return this->Tetra < o.Tetra;
    }
  };

  /// The segments of one ray (scratch, reused from ray to ray).
  struct RaySegments
  {
    std::vector<Segment> Segments;
    std::vector<FaceHit> Hits;
    void Clear()
    {
      this->Segments.clear();
      this->Hits.clear();
    }
    void Sort();
  };

  /**
   * Intersect the ray with tetrahedron `t` and append its part in
   * [tMin, tMax] (non-empty) to `out`; true if appended.
   */
  bool AddSegment(const RayFrame& ray, vtkIdType t, double tMin, double tMax,
    RaySegments& out) const;

  /// The sorted segments of pixel (i, j) of `view` in [tMin, tMax], from the
  /// tetrahedra binned in its tile.
  void TracePixel(const View& view, const Bins& bins, int i, int j, double tMin, double tMax,
    RaySegments& out) const;

  /// The sorted segments of any ray (origin, direction in the dataset's
  /// frame; t in units of |d|) in [tMin, tMax], testing every tetrahedron.
  void TraceRay(const double o[3], const double d[3], double tMin, double tMax,
    RaySegments& out) const;

  /**
   * A walk along one ray from tetrahedron to neighbour through the crossed
   * faces: the same segments as TracePixel() (every tetrahedron crossed on
   * the ray is on exactly one chain of neighbours that starts at a boundary
   * face the ray enters through, or at the tetrahedron where the ray starts),
   * produced front to back and only as far as asked.
   */
  struct Walk
  {
    struct Start
    {
      double T;
      vtkIdType Tetra;
      int Face;
      bool operator<(const Start& o) const
      {
        return this->T != o.T ? this->T < o.T : this->Tetra < o.Tetra;
      }
    };
    RayFrame Frame;
    double TMin = 0.0, TMax = 0.0;
    std::vector<Start> Starts;
    std::size_t NextStart = 0;
    vtkIdType Tetra = -1; // current tetrahedron, entered through Face
    int Face = -1;
    vtkIdType Steps = 0;
    // The entry face's hit as the previous cell computed it (Shared == 3).
    int Shared = 0;
    FaceHit SharedHit;
  };

  /**
   * Set up the walk of pixel (i, j): its chains start where the ray enters
   * the mesh at t >= tStart, or in the tetrahedron that holds t = tStart
   * (tStart on the plane z = startZ the start bins were built with);
   * segments are clipped to [tMin, tMax], tMin >= tStart.
   */
  void StartWalk(const View& view, const Bins& startBins, int i, int j, double tStart,
    double tMin, double tMax, Walk& walk) const;

  /// Every point strictly in front of the camera-space plane z = startZ, so
  /// that no tetrahedron holds a ray's start: walks then start only at
  /// boundary faces.
  bool InFrontOf(const View& view, double startZ) const;

  /// The next (up to) `count` segments of the walk, front to back, in `out`
  /// (cleared first); 0 at the end of the ray.
  int WalkSegments(Walk& walk, int count, RaySegments& out) const;

  /// Where the scalars of Fill() come from.
  struct Scalars
  {
    const double* Values = nullptr; // per point or per cell, NComp each
    int NComp = 1;
    bool Cells = false; // values per source cell instead of per point
    bool Round = false; // integer output arrays: round to the nearest
  };

  /// All tuples of `array` as doubles (in parallel).
  static void ToDoubles(vtkDataArray* array, std::vector<double>& values);

  /**
   * Write segments [first, first + count) of `ray` into the integrator's
   * arrays (each optional; resized to count): lengths, near and far scalars
   * (interpolated on the faces, then linearly along the ray at a clipped
   * end), source cell ids.
   */
  void Fill(const RaySegments& ray, std::size_t first, int count, const Scalars& scalars,
    vtkDoubleArray* lengths, vtkDataArray* nearValues, vtkDataArray* farValues,
    vtkIdList* cells) const;

private:
  vtkDataSet* Input = nullptr;
  vtkMTimeType InputTime = 0;
  vtkIdType Tetrahedralizations = 0;
  std::vector<double> Points;
  std::vector<vtkIdType> Tetra;
  std::vector<vtkIdType> TetraCell;
  std::vector<signed char> Orientation; // sign of the volume
  std::vector<char> Boundary;
  std::vector<vtkIdType> Neighbor;

  void BuildAdjacency();
  int Step(Walk& walk, vtkIdType t, FaceHit hits[2], int faces[2]) const;
  bool Emit(const FaceHit hits[2], vtkIdType t, double tMin, double tMax, RaySegments& out) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseTetraTraversal.h
