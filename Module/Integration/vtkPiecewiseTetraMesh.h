/**
 * @class   vtkPiecewiseTetraMesh
 * @brief   A dataset's 3-D cells as tetrahedra, with neighbours, prepared for ray casting.
 *
 * Private (not installed, not wrapped, not a vtkObject). Owns the prepared
 * mesh that the ray casters traverse (vtkPiecewiseRayTraversal) and the
 * projected-tetrahedra mapper draws:
 *
 * - Update(dataset) copies the points as doubles and lists the non-degenerate
 *   tetrahedra: tetrahedra as they are, other 3-D cells split with
 *   vtkCell::Triangulate, 0-, 1- and 2-D cells ignored; a tetrahedron whose
 *   volume is below 1e-12 of its longest edge cubed is degenerate. Each
 *   keeps its source cell and the sign of its volume.
 * - With them the face adjacency: the neighbour across each local face
 *   (face k opposite vertex k, numbered as vtkPiecewiseExactPredicates::Faces)
 *   and whether a tetrahedron is on the boundary (a face shared with no
 *   other cell, or with more than one).
 * - All of it is cached until the dataset or its MTime changes;
 *   GetNumberOfTetrahedralizations() counts the rebuilds.
 *
 * The tetrahedra keep the dataset's point ids, which the exact predicates
 * order edges and faces by (watertightness: vtkPiecewiseExactPredicates.h),
 * each tetrahedron's four in increasing order: that order is then the local
 * one, which the walk relies on (no id comparisons per step).
 * All methods but Update() and Reset() are const and thread-safe.
 */

#ifndef vtkPiecewiseTetraMesh_h
#define vtkPiecewiseTetraMesh_h

#include "vtkType.h"

#include <cstdint>
#include <vector>

class vtkDataSet;

class vtkPiecewiseTetraMesh
{
public:
  /// Rebuild the tetrahedra if `input` or its MTime changed; true if it did.
  bool Update(vtkDataSet* input);
  /// Forget the cached tetrahedralisation (the next Update() rebuilds).
  void Reset();

  vtkIdType GetNumberOfPoints() const { return static_cast<vtkIdType>(this->Points.size() / 3); }
  vtkIdType GetNumberOfTetrahedra() const { return static_cast<vtkIdType>(this->TetraCell.size()); }
  /// 3 coordinates per point.
  const double* GetPoints() const { return this->Points.data(); }
  /// 4 point ids per tetrahedron, in increasing order.
  const vtkIdType* GetTetra() const { return this->Tetra.data(); }
  /// Source cell of each tetrahedron.
  const vtkIdType* GetTetraCell() const { return this->TetraCell.data(); }
  /// How many times Update() has (re)built the tetrahedra.
  vtkIdType GetNumberOfTetrahedralizations() const { return this->Tetrahedralizations; }
  /// Sign of the volume of tetrahedron t (+1 or -1).
  int GetOrientation(vtkIdType t) const { return this->Orientation[t]; }
  /// Tetrahedron t has a face shared with no other (or with more than one).
  bool IsBoundary(vtkIdType t) const { return this->Boundary[t] != 0; }
  /// 4 t' + k' of the tetrahedron t' and local face k' across face k of t, or -1.
  vtkIdType GetNeighbor(vtkIdType t, int k) const { return this->Neighbor[4 * t + k]; }
  /**
   * How a walk carries the shared face's arithmetic from t to the neighbour
   * across face k (entered there through its local face k'), instead of
   * matching ids: bits 2j, 2j + 1 (j != k'): the local index in t of the
   * neighbour's vertex j; bits 8 + 4i .. 11 + 4i: for the neighbour's edge
   * vtkPiecewiseExactPredicates::FaceEdges[k'][i], the index of the same
   * edge in t (3 bits) and whether the two cells number its ends the other
   * way round (bit 3: never, as both list their ids in increasing order;
   * the walk relies on it).
   */
  std::uint32_t GetNeighborCarry(vtkIdType t, int k) const
  {
    return this->NeighborCarry[4 * t + k];
  }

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
  std::vector<std::uint32_t> NeighborCarry;

  void BuildAdjacency();
};

#endif
// VTK-HeaderTest-Exclude: vtkPiecewiseTetraMesh.h
