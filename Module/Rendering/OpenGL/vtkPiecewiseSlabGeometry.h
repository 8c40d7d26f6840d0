/**
 * @class   vtkPiecewiseSlabGeometry
 * @brief   The CPU geometry of vtkPiecewiseProjectedTetrahedraMapper: the
 *          prepared mesh, its slabs and the vertex records the shaders read.
 *
 * Private helper of the mapper (not a vtkObject, not installed, no OpenGL:
 * it fills plain arrays that the mapper uploads, and runs in tests without a
 * window). It owns three phases of a render:
 *
 * - Mesh (UpdateMesh): the input's 3-D cells as the float filter splits them
 *   (vtkPiecewiseTetraMesh::Update), degenerate cells and cells with
 *   NaN scalars skipped, in local coordinates (minus GetShift(), the centre
 *   of the bounds, to keep float precision); per tetrahedron its outward
 *   faces, its face planes scaled to barycentric coordinates and the linear
 *   forms of its fields, in double and as the float cell data of the vertex
 *   record. Cached until the input, the scalars or the layout change.
 * - Slabs (UpdateSlabs, BuildSlabs, AppendSlab): each tetrahedron cut at the
 *   breakpoints of the (simplified) transfer-function model inside its
 *   scalar range into convex slabs, one interval of the model each (and of
 *   the colour's model for two dependent components); transparent slabs
 *   dropped; every corner computed from its cell edge or face in point-id
 *   order so that neighbouring faces share bit-identical vertices. Rebuilt
 *   only when the models' intervals (as the vertex records carry them) or
 *   the need to split change.
 * - Frame order (AssembleIndices): the frame's index buffer from the cells'
 *   back-to-front order (vtkPiecewiseVisibilitySort): the slabs of a cell
 *   back to front (they are separated by parallel iso-planes), and of their
 *   triangles only those that may face away from the eye.
 *
 * Vertex record (VertexFloats() floats, vec4 attributes in this order; see
 * vtkPiecewiseProjectedTetrahedraShaders.h): the position (padded to 4);
 * the cell's data: centroid, the 4 scaled face planes, the opacity scalar's
 * linear form f (f(x) = f.xyz . (x - centroid) + f.w), and for dependent
 * components the linear forms of R, G, B; the slab's interval of the model:
 * value, slope (L rgb, tau) and (x0, lower bound, upper bound, constant); for
 * two dependent components the colour scalar's linear form and the slab's
 * bounds in it (lower, upper, 0, 0). A constant cell carries its exact
 * value, slope 0 and constant = 1; an uncut cell the bounds -/+Unbounded.
 */
#ifndef vtkPiecewiseSlabGeometry_h
#define vtkPiecewiseSlabGeometry_h

#include "vtkPiecewiseRayIntegrator.h" // For the data layouts
#include "vtkPiecewiseTetraMesh.h"     // For the tetrahedra of the input
#include "vtkType.h"                     // For vtkMTimeType

#include <array>   // For the per-cell records
#include <cstdint> // For the index types
#include <utility> // For the frame's slab keys
#include <vector>  // For the arrays

class vtkDataArray;
class vtkDataSet;
class vtkPiecewiseTransferFunction;

class vtkPiecewiseSlabGeometry
{
public:
  /// The scalars' layouts drawn, the integrator's (vtkPiecewiseRayIntegrator::
  /// Layout, from its description) but independent components: one
  /// component; four dependent ones (RGB direct, opacity from the fourth);
  /// two dependent ones (colour from the first through the colour function,
  /// opacity from the second).
  enum Layout
  {
    LAYOUT_SINGLE = vtkPiecewiseRayIntegrator::SINGLE,
    LAYOUT_RGBA = vtkPiecewiseRayIntegrator::DEPENDENT_RGBA,
    LAYOUT_LA = vtkPiecewiseRayIntegrator::DEPENDENT_LA
  };
  /// Cell data in vec4s (centroid, 4 planes, the scalar's linear form), and
  /// the colours' linear forms of dependent components.
  static constexpr int CellVec4s = 6;
  static constexpr int ColorVec4s = 3;
  /// The unbounded scalar interval of an unsplit cell (the pre-integration
  /// kernel, or a cell inside one interval).
  static constexpr double Unbounded = 3e38;

  /// Floats per vertex of a layout (4 + 4 * (CellVec4s [+ ColorVec4s]) + 12 [+ 8]).
  static int VertexFloats(int layout)
  {
    return 4 + 4 * (CellVec4s + (layout != LAYOUT_SINGLE ? ColorVec4s : 0)) + 12 +
      (layout == LAYOUT_LA ? 8 : 0);
  }
  /// Floats per vertex of the current mesh.
  int VertexFloats() const { return VertexFloats(this->MeshLayout); }

  /**
   * Interval j (-1..n-1) of the model, as the GLSL reads it: L, tau =
   * value + (s - x0) slope (L rgb, tau; tau capped to stay finite in float).
   * Returns x0, the interval's start (the first breakpoint for j = -1, where
   * the model is constant).
   */
  static double IntervalOf(
    const vtkPiecewiseTransferFunction* model, int j, float value[4], float slope[4]);

  /// One drawn tetrahedron (local coordinates).
  struct Tet
  {
    double P[4][3];
    std::int64_t Id[4]; // point ids (orders edges the same way in every cell)
    // The scalars at the vertices (cell scalars: four equal): field 1 the
    // opacity's, field 0 the colour's (two dependent components; else a
    // copy of field 1), and their linear forms (the gradient, the value at
    // the centroid), in double.
    double S[2][4];
    double Field[2][4];
    double Centroid[3];
    int Face[4][3];     // outward windings, local vertex indices
    double Plane[4][4]; // the scaled face planes (centroid-relative), in double
    float Data[4 * (CellVec4s + ColorVec4s)]; // centroid, planes, linear forms
  };

  enum MeshStatus
  {
    MESH_UNCHANGED = 0, // the cached mesh serves
    MESH_REBUILT = 1,   // rebuilt, with at least one tetrahedron
    MESH_EMPTY = 2      // rebuilt, nothing to draw
  };
  /**
   * Prepare the tetrahedra of `input` with `scalars` (point scalars, or cell
   * scalars with `cellFlag`) read in `layout` (LAYOUT_*; for LAYOUT_RGBA
   * the direct colours are the components times colorScale). After a
   * rebuild the slabs are stale (UpdateSlabs rebuilds them), and GetCells()
   * and GetPoints() are the mesh for the visibility sort.
   */
  int UpdateMesh(
    vtkDataSet* input, vtkDataArray* scalars, int cellFlag, int layout, double colorScale);

  /// How cells become slabs (UpdateSlabs).
  enum Cut
  {
    /// Each cell one unbounded slab (the pre-integration kernel's tables
    /// carry the breakpoints).
    CUT_NONE = 0,
    /// Cut at the breakpoints: one interval of the model per slab.
    CUT_AT_BREAKPOINTS = 1,
    /// Each cell one unbounded slab whose record's value carries the first
    /// and last interval of the model in the cell's scalar range (value =
    /// (first, last, 0, 0), intervals numbered from -1 as Locate() does,
    /// slope 0): the fragment walks them (one component only).
    CUT_NONE_WALK = 2
  };
  /**
   * Build the slabs unless they were built for the same mesh and the same
   * intervals of `model` and `colorModel` (the colour's model of two
   * dependent components, cut in field 0 too; else nullptr), and `cut`
   * (a Cut). True if rebuilt.
   */
  bool UpdateSlabs(const vtkPiecewiseTransferFunction* model, int cut,
    const vtkPiecewiseTransferFunction* colorModel);
  /**
   * The slabs BuildSlabs() would make from `model` for one component: with
   * `split`, the cells' pieces in the intervals they meet, else the cells;
   * transparent ones not counted. Cached until the mesh or the model
   * (its version) changes.
   */
  vtkIdType CountSlabs(const vtkPiecewiseTransferFunction* model, bool split);
  /// Build the slabs unconditionally.
  void BuildSlabs(const vtkPiecewiseTransferFunction* model, int cut,
    const vtkPiecewiseTransferFunction* colorModel);

  /**
   * The frame's triangles into `indices`: the cells in `order` (indices into
   * GetTets(), back to front), each cell's slabs back to front, and of their
   * triangles those whose plane does not clearly face the eye (at `eye`, or
   * looking along `direction` for a parallel projection; the ones facing it
   * would be culled by GL anyway).
   */
  void AssembleIndices(const std::vector<std::uint32_t>& order, const double eye[3],
    const double direction[3], bool parallel, std::vector<std::uint32_t>& indices);

  ///@{
  /// The mesh.
  const std::vector<Tet>& GetTets() const { return this->Tets; }
  const double* GetShift() const { return this->Shift; }
  /// The largest cell bounding-box diagonal.
  double GetLongestChord() const { return this->LongestChord; }
  /// Cells not drawn at the last rebuild (not 3-D, degenerate, or NaN).
  vtkIdType GetNumberOfSkippedCells() const { return this->SkippedCells; }
  /// 4 point ids per drawn tetrahedron, and 3 local coordinates per point.
  const std::vector<std::array<std::int64_t, 4>>& GetCells() const { return this->Cells; }
  const double* GetPoints() const { return this->Points.data(); }
  ///@}

  ///@{
  /// The slabs.
  vtkIdType GetNumberOfSlabs() const { return static_cast<vtkIdType>(this->SlabRange.size()); }
  /// VertexFloats() per vertex.
  const std::vector<float>& GetVertices() const { return this->Vertices; }
  /// Three vertex indices per triangle, slab after slab.
  const std::vector<std::uint32_t>& GetSlabTriangles() const { return this->SlabTriangles; }
  /// Per slab its first index into GetSlabTriangles(), then their count.
  const std::vector<std::uint32_t>& GetSlabFirst() const { return this->SlabFirst; }
  /// Per slab its range in field 1 (opacity) then in field 0 (colour; 0, 0 for one field).
  const std::vector<std::array<double, 4>>& GetSlabRange() const { return this->SlabRange; }
  /// Per cell its first slab (cells + 1 entries).
  const std::vector<std::uint32_t>& GetTetSlabs() const { return this->TetSlabs; }
  /// Changes at every build of the slabs (the vertex buffer is then stale).
  std::uint64_t GetSlabVersion() const { return this->SlabVersion; }
  ///@}

private:
  /// A slab's interval of one model: scalars [A, B] in interval Interval,
  /// or the whole cell (no bounds).
  struct Piece
  {
    const vtkPiecewiseTransferFunction* Model;
    int Interval;
    double A, B;
    bool Whole;
    bool Walked = false; // CUT_NONE_WALK: the fragments walk Interval..Last
    int Last = 0;
  };
  /// Slabs of a run of cells, indices local to the run (BuildSlabs builds
  /// runs in parallel and joins them in order).
  struct SlabBuffers
  {
    std::vector<float> Vertices;
    std::vector<std::uint32_t> SlabTriangles;
    std::vector<std::uint32_t> SlabFirst;
    std::vector<std::array<double, 4>> SlabRange;
    std::vector<std::uint32_t> TetSlabs; // per cell: slabs of the run up to it
  };
  /// The pieces [a, b] of a cell's range of `values`, one per interval of
  /// `m` it meets, and whether one is transparent.
  static std::vector<Piece> PiecesOf(const vtkPiecewiseTransferFunction* m, const double* values);
  static bool IsClear(const Piece& q);
  /// The cell's part in `piece` of field 1 and in `colorPiece` of field 0,
  /// appended to `out`.
  void AppendSlab(
    const Tet& tet, const Piece& piece, const Piece* colorPiece, SlabBuffers& out) const;

  // The mesh and what it was made from.
  const void* MeshInput = nullptr;
  vtkMTimeType MeshTime = 0;
  const void* MeshScalars = nullptr;
  vtkMTimeType MeshScalarsTime = 0;
  int MeshCellFlag = -1;
  double MeshColorScale = -1.0; // dependent RGBA: direct colours times it
  int MeshLayout = -1;          // LAYOUT_*
  double Shift[3] = { 0.0, 0.0, 0.0 };
  std::vector<Tet> Tets;
  std::uint64_t MeshVersion = 0; // changes at every rebuild of the mesh
  // CountSlabs()'s last answer and what it was for.
  std::uint64_t CountedMesh = 0;
  unsigned long long CountedModel = 0;
  vtkIdType CountedSlabs[2] = { 0, 0 }; // whole, split
  double LongestChord = 0.0;
  vtkIdType SkippedCells = 0;
  vtkPiecewiseTetraMesh Tetrahedra; // the input's 3-D cells as tetrahedra
  std::vector<std::array<std::int64_t, 4>> Cells;
  std::vector<double> Points;

  // Slabs: each cell cut at the breakpoints inside its scalar range into
  // convex pieces lying in one interval of the model (one piece when none
  // is inside, or for the pre-integration kernel); transparent ones dropped.
  std::vector<float> SlabSignature;         // the model and mode they were built for
  std::vector<float> Vertices;              // VertexFloats per vertex
  std::vector<std::uint32_t> SlabTriangles; // back-to-front order within a slab irrelevant
  std::vector<std::uint32_t> SlabFirst;     // per slab: first index into SlabTriangles
  // Per slab triangle: its unit outward normal and offset (n.x = d on it),
  // from the float positions GL draws, to leave the faces turned towards
  // the eye out of the frame's index buffer (GL culls them anyway).
  std::vector<std::array<double, 4>> TrianglePlanes;
  double MeshScale = 0.0; // the largest coordinate of the mesh (local)
  std::vector<std::array<double, 4>> SlabRange;
  std::vector<std::uint32_t> TetSlabs;
  std::uint64_t SlabVersion = 0;

  // Scratch of AssembleIndices(), kept to avoid reallocation every frame.
  std::vector<std::uint8_t> Keep; // this frame: the triangle may face away
  std::vector<std::pair<double, std::uint32_t>> Slabs;
};

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseSlabGeometry.h
