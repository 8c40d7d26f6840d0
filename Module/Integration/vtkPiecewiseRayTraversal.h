/**
 * @file    vtkPiecewiseRayTraversal.h
 * @brief   The segments of one ray through a prepared tetrahedral mesh.
 *
 * Private (not installed, not wrapped). Owns how the ray casters find the
 * tetrahedra a ray crosses, in which order, and how the segments reach a
 * vtkUnstructuredGridVolumeRayIntegrator; vtkPiecewiseRayCastImageFilter
 * (through vtkPiecewiseImageCaster) and vtkPiecewiseRayCastFunction are its
 * front ends. Two ways to the same segments, with the same predicates and so
 * the same bits (watertightness: vtkPiecewiseExactPredicates.h):
 *
 * - Binned test and sort: Bins lists the tetrahedra per tile of pixels from
 *   their projected boxes (vtkPiecewiseCameraRays::ProjectTetra);
 *   AddSegment() intersects one ray with one tetrahedron and keeps the part
 *   in [tMin, tMax]; RaySegments::Sort() orders them by entry, exit, then
 *   tetrahedron (vtkPiecewiseImageCaster runs it per tile).
 * - Walk: StartWalk() and WalkSegments() go from tetrahedron to neighbour
 *   (vtkPiecewiseTetraMesh's adjacency) through the faces the ray crosses,
 *   starting where it enters the mesh through a boundary face or in the
 *   tetrahedron that holds its start; front to back and only as far as asked.
 *   Bins built with `starts` list only where walks may start.
 *
 * Fill() hands a batch of segments to the integrator's arrays, scalars
 * interpolated with the barycentric weights of the crossed faces (so
 * perspective-correct, and bit-identical on a face shared by two cells).
 *
 * All functions but Bins::Build() only read the mesh, the rays and the bins,
 * and are thread-safe with per-thread RaySegments and Walk scratch.
 */

#ifndef vtkPiecewiseRayTraversal_h
#define vtkPiecewiseRayTraversal_h

#include "vtkPiecewiseExactPredicates.h"
#include "vtkType.h"

#include <cstddef>
#include <cstdint>
#include <vector>

class vtkDataArray;
class vtkDoubleArray;
class vtkIdList;
class vtkPiecewiseCameraRays;
class vtkPiecewiseRayIntegrator;
class vtkPiecewiseTetraMesh;

namespace vtkPiecewiseRayTraversal
{
using FaceHit = vtkPiecewiseExactPredicates::FaceHit;
using RayFrame = vtkPiecewiseExactPredicates::RayFrame;

/// Pixels per side of a binning tile, as both front ends bin.
constexpr int DefaultTileSize = 8;

/// The batches both front ends ask a walk for: FirstWalkBatch segments,
/// then each time twice as many up to MaximumWalkBatch. Resuming a walk
/// costs far more than its instructions (Documentation/performance.md,
/// "A walk's batches"), so most rays should need one batch; doubling keeps
/// what a ray that turns opaque walks in vain below its walk so far plus
/// FirstWalkBatch.
constexpr int FirstWalkBatch = 128;
constexpr int MaximumWalkBatch = 1024;
inline int NextWalkBatch(int batch)
{
  return batch < MaximumWalkBatch / 2 ? 2 * batch : MaximumWalkBatch;
}

/// Tetrahedra binned by their pixel bounding box (1e-6 pixel margin) into
/// square tiles of pixels.
struct Bins
{
  int TileSize = DefaultTileSize;
  int TilesX = 0, TilesY = 0;
  std::vector<int> Ranges;          // i0, i1, j0, j1 per tetrahedron
  std::vector<vtkIdType> TileStart; // tiles + 1 offsets into TileList
  std::vector<vtkIdType> TileList;  // tetrahedra, increasing per tile (with
                                    // `starts`: those the start plane cuts)
  /// With `starts`, per tetrahedron: bit k (k < 4) for a boundary face k
  /// some ray may cross inwards, CutByStart for a cell the start plane cuts.
  std::vector<unsigned char> StartFlags;
  static constexpr unsigned char CutByStart = 16;
  /// With `starts`, the pixel range of each face in StartFlags (16 per
  /// tetrahedron, face k at 4 k), from which FaceTileList is made.
  std::vector<int> FaceRanges;
  /**
   * Bin the tetrahedra; with `starts`, only where a walk may start: the
   * boundary faces some ray may cross inwards (a conservative cull of the
   * faces that face away from the eye), in FaceTileList, and the tetrahedra
   * that cross the camera-space plane z = startZ (where the rays start), in
   * TileList.
   */
  void Build(const vtkPiecewiseTetraMesh& mesh, const vtkPiecewiseCameraRays& view,
    int tileSize, bool starts = false, double startZ = 0.0);
  const vtkIdType* Begin(int tile) const { return this->TileList.data() + this->TileStart[tile]; }
  const vtkIdType* End(int tile) const { return this->TileList.data() + this->TileStart[tile + 1]; }
  /// With `starts`: the entry faces of the cells the start plane does not
  /// cut, listed per tile as the cells are (TileList then lists only the
  /// cut cells), each with its pixel range, so that a pixel's walk start
  /// reads its candidates in one run instead of looking up each cell's.
  struct StartFace
  {
    int Range[4]; // i0, i1, j0, j1
    vtkIdType Tetra;
    int Face;
  };
  std::vector<vtkIdType> FaceTileStart; // tiles + 1 offsets into FaceTileList
  std::vector<StartFace> FaceTileList;
  // Build()'s scratch, kept for the next frame's.
  std::vector<double> CameraPoints;
  std::vector<char> Visible;
  std::vector<vtkIdType> Fill;
  bool Covers(vtkIdType t, int i, int j) const
  {
    return InRange(this->Ranges.data() + 4 * t, i, j);
  }
  static bool InRange(const int* r, int i, int j)
  {
    return i >= r[0] && i <= r[1] && j >= r[2] && j <= r[3];
  }
};

/// The part of one ray inside one tetrahedron.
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
 * Intersect the ray with tetrahedron `t` of `mesh` and append its part in
 * [tMin, tMax] (non-empty) to `out`; true if appended.
 */
bool AddSegment(const vtkPiecewiseTetraMesh& mesh, const RayFrame& ray, vtkIdType t,
  double tMin, double tMax, RaySegments& out);

/**
 * A walk along one ray from tetrahedron to neighbour through the crossed
 * faces: the same segments as the binned test and sort (every tetrahedron crossed on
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
  vtkIdType Steps = 0; // of this chain
  /// A cell's vertices in the ray frame and its oriented edge functions
  /// (local order), handed to the next cell of the chain.
  struct Cell
  {
    double X[4], Y[4], Z[4], Value[6];
    int Sign[6];
  };
  Cell Cells[2];
  FaceHit Exits[2];        // the exit hit of each (the next cell's entry)
  int Current = 0;         // Cells[Current]: the cell last stepped through
  std::uint32_t Carry = 0; // GetNeighborCarry from it to the current tetrahedron
  /// Per tetrahedron, non-zero where its segments are walked through but
  /// not returned (ClearCells()); nullptr: all are returned.
  const unsigned char* Skip = nullptr;
};

/**
 * Set up the walk of pixel (i, j): its chains start where the ray enters
 * the mesh at t >= tStart, or in the tetrahedron that holds t = tStart
 * (tStart on the plane z = startZ the start bins were built with);
 * segments are clipped to [tMin, tMax], tMin >= tStart.
 */
void StartWalk(const vtkPiecewiseTetraMesh& mesh, const vtkPiecewiseCameraRays& view,
  const Bins& startBins, int i, int j, double tStart, double tMin, double tMax, Walk& walk);

/// Every point of `mesh` strictly in front of the camera-space plane
/// z = startZ, so that no tetrahedron holds a ray's start: walks then start
/// only at boundary faces.
bool InFrontOf(const vtkPiecewiseTetraMesh& mesh, const vtkPiecewiseCameraRays& view,
  double startZ);

/// The next (up to) `count` segments of the walk, front to back, in `out`
/// (cleared first), leaving out those of the tetrahedra walk.Skip marks; 0
/// at the end of the ray.
int WalkSegments(const vtkPiecewiseTetraMesh& mesh, Walk& walk, int count, RaySegments& out);

/// Where the scalars of Fill() come from.
struct Scalars
{
  const double* Values = nullptr; // per point or per cell, NComp each
  int NComp = 1;
  bool Cells = false; // values per source cell instead of per point
  bool Round = false; // integer output arrays: round to the nearest
};

/// All tuples of `array` as doubles (in parallel).
void ToDoubles(vtkDataArray* array, std::vector<double>& values);

/**
 * Per tetrahedron of `mesh`, 1 where `integrator` adds exactly nothing for
 * any segment inside it, else 0: one-component scalars whose range over the
 * tetrahedron (its four points' values, or its cell's) the integrator's
 * model calls clear (vtkPiecewiseRayIntegrator::IsClear). Scalars
 * interpolated in a tetrahedron stay within that range; the range is
 * widened by 2^-40 of its magnitude for the rounding of the interpolation.
 * Returns the number of clear tetrahedra; `clear` is emptied when there
 * are none or the integrator cannot say.
 */
vtkIdType ClearCells(const vtkPiecewiseTetraMesh& mesh, const Scalars& scalars,
  const vtkPiecewiseRayIntegrator& integrator, std::vector<unsigned char>& clear);

/// ClearCells() kept while what it was found from stays: the mesh's
/// tetrahedralisation, the scalars (array, MTime, per point or cell), the
/// integrator, its MTime (its settings) and its model's version (the
/// property's functions). Camera motion alone recomputes nothing.
class ClearCellCache
{
public:
  /// The flags for Walk::Skip, or nullptr when no tetrahedron is clear.
  /// `scalars` without Values: `array`'s are converted (ToDoubles), only
  /// when the flags are found again.
  const unsigned char* Get(const vtkPiecewiseTetraMesh& mesh, const Scalars& scalars,
    vtkDataArray* array, vtkPiecewiseRayIntegrator& integrator);

private:
  struct Key
  {
    vtkIdType Build = -1;
    const vtkDataArray* Array = nullptr;
    vtkMTimeType ArrayTime = 0;
    bool Cells = false;
    const vtkPiecewiseRayIntegrator* Integrator = nullptr;
    vtkMTimeType IntegratorTime = 0;
    unsigned long long Model = 0;
    bool operator==(const Key& o) const;
  };
  Key For;
  std::vector<unsigned char> Clear;
};

/**
 * Write segments [first, first + count) of `ray` into the integrator's
 * arrays (each optional; resized to count): lengths, near and far scalars
 * (interpolated on the faces, then linearly along the ray at a clipped
 * end), source cell ids.
 */
void Fill(const vtkPiecewiseTetraMesh& mesh, const RaySegments& ray, std::size_t first,
  int count, const Scalars& scalars, vtkDoubleArray* lengths, vtkDataArray* nearValues,
  vtkDataArray* farValues, vtkIdList* cells);
} // namespace vtkPiecewiseRayTraversal

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseRayTraversal.h
