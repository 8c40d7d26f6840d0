/**
 * @class   vtkPiecewiseVisibilitySort
 * @brief   Back-to-front order of tetrahedra: MPVO with a centroid fallback.
 *
 * Private helper of vtkPiecewiseProjectedTetrahedraMapper (not a vtkObject,
 * not installed).
 *
 * Build() finds the face adjacency of the tetrahedra once per mesh; Sort()
 * then orders them for one viewpoint with Williams' Meshed Polyhedra
 * Visibility Ordering (MPVO, 1992): every interior face shared by cells A and
 * B is oriented by the side of its plane the eye is on (the cell on the far
 * side must be drawn first) and the resulting graph is sorted topologically
 * (Kahn). Cells that become ready leave in decreasing centroid distance, so
 * where the graph imposes nothing (disconnected parts, boundary faces of a
 * non-convex mesh) the order is the cell-centre sort. When the graph has a
 * cycle (possible for non-Delaunay meshes) and no cell is ready, the
 * farthest remaining cell by centroid distance is emitted anyway (counted in
 * GetNumberOfForcedCells()).
 *
 * Exactness: for a convex mesh whose graph is acyclic the order is exact
 * (every ray meets the cells in the reverse of the emitted order); for
 * non-convex meshes MPVO is not exact where a ray leaves and re-enters the
 * mesh, and the centroid tie-break is the heuristic there.
 *
 * The centroid mode reproduces VTK's cell-centre sort (vtkCellCenterDepthSort)
 * for comparison.
 */
#ifndef vtkPiecewiseVisibilitySort_h
#define vtkPiecewiseVisibilitySort_h

#include <array>   // For the per-cell faces
#include <cstdint> // For the index types
#include <vector>  // For the adjacency

class vtkPiecewiseVisibilitySort
{
public:
  /**
   * Build the adjacency of `cells` (4 point ids per tetrahedron, indices into
   * `points`, 3 doubles per point). Faces shared by more than two cells (a
   * non-manifold mesh) keep the first pair.
   */
  void Build(const std::vector<std::array<std::int64_t, 4>>& cells, const double* points);

  /**
   * Back-to-front order for an eye at `eye` (perspective) or looking along
   * `direction` (parallel, `eye` unused). `order` receives every cell once.
   * With `mpvo` false the plain centroid-distance order is returned.
   */
  void Sort(const double eye[3], const double direction[3], bool parallel, bool mpvo,
    std::vector<std::uint32_t>& order);

  /// Cells the last MPVO sort placed by the centroid fallback (cycles).
  std::int64_t GetNumberOfForcedCells() const { return this->ForcedCells; }

  /// Interior faces found by Build().
  std::int64_t GetNumberOfInteriorFaces() const
  {
    return static_cast<std::int64_t>(this->Faces.size());
  }

private:
  struct Face
  {
    std::uint32_t A, B; // cells; the plane's normal points from A into B
    double N[3], D;     // plane N.x + D = 0
  };
  std::vector<Face> Faces;
  std::vector<std::array<std::int32_t, 4>> CellFaces; // face indices, -1 on the boundary
  std::vector<std::array<double, 3>> Centroids;
  std::int64_t ForcedCells = 0;

  // Scratch of Sort(), kept to avoid reallocation every frame.
  std::vector<double> Key;
  std::vector<std::int32_t> Waiting;
  std::vector<std::uint8_t> FaceFront; // 1: A before B, 2: B before A, 0: no constraint
  std::vector<std::uint32_t> ByDistance;
  std::vector<std::uint8_t> Emitted;
};

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseVisibilitySort.h
