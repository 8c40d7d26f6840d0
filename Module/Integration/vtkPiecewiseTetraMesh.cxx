/**
 * @file    vtkPiecewiseTetraMesh.cxx
 * @brief   Tetrahedralisation, points as doubles and face adjacency (vtkPiecewiseTetraMesh.h).
 */
#include "vtkPiecewiseTetraMesh.h"

#include "vtkCell.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPiecewiseExactPredicates.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
void vtkPiecewiseTetraMesh::Reset()
{
  this->Input = nullptr;
  this->InputTime = 0;
  this->Points.clear();
  this->Tetra.clear();
  this->TetraCell.clear();
  this->Orientation.clear();
  this->Boundary.clear();
  this->Neighbor.clear();
  this->NeighborCarry.clear();
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTetraMesh::Update(vtkDataSet* input)
{
  if (!input)
  {
    this->Reset();
    return false;
  }
  if (this->Input == input && this->InputTime == input->GetMTime())
  {
    return false;
  }
  this->Input = input;
  this->InputTime = input->GetMTime();
  ++this->Tetrahedralizations;
  this->Tetra.clear();
  this->TetraCell.clear();
  this->Orientation.clear();

  const vtkIdType np = input->GetNumberOfPoints();
  this->Points.resize(3 * static_cast<size_t>(np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    input->GetPoint(i, this->Points.data() + 3 * i);
  }

  const double* pts = this->Points.data();
  auto addTetra = [&](const vtkIdType* cellIds, vtkIdType cell) {
    for (int k = 0; k < 4; ++k)
    {
      if (cellIds[k] < 0 || cellIds[k] >= np)
      {
        return;
      }
    }
    // Local vertices in increasing point id: every edge and face is then
    // numbered in canonical order in every cell, so the walk compares no
    // ids (oriented edges, a hit's vertex order: comparisons as random as
    // the cells). The volume's sign records the orientation.
    vtkIdType ids[4] = { cellIds[0], cellIds[1], cellIds[2], cellIds[3] };
    std::sort(ids, ids + 4);
    // Degenerate cells have zero volume up to rounding: compare the volume
    // with the longest edge cubed.
    const double* p0 = pts + 3 * ids[0];
    double e[3][3];
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double* pk = pts + 3 * ids[k + 1];
      for (int c = 0; c < 3; ++c)
      {
        e[k][c] = pk[c] - p0[c];
      }
    }
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        const double* pa = pts + 3 * ids[a];
        const double* pb = pts + 3 * ids[b];
        const double d2 = (pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
          (pa[2] - pb[2]) * (pa[2] - pb[2]);
        longest = std::max(longest, d2);
      }
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    if (!(std::abs(det) > 6e-12 * longest * std::sqrt(longest)))
    {
      return;
    }
    this->Tetra.insert(this->Tetra.end(), ids, ids + 4);
    this->TetraCell.push_back(cell);
    this->Orientation.push_back(det > 0.0 ? 1 : -1);
  };

  const vtkIdType nc = input->GetNumberOfCells();
  vtkNew<vtkIdList> cellIds;
  vtkNew<vtkIdList> tetIds;
  vtkNew<vtkPoints> tetPoints;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    const int type = input->GetCellType(c);
    if (type == VTK_TETRA)
    {
      input->GetCellPoints(c, cellIds);
      if (cellIds->GetNumberOfIds() == 4)
      {
        addTetra(cellIds->GetPointer(0), c);
      }
      continue;
    }
    if (type == VTK_EMPTY_CELL)
    {
      continue;
    }
    input->GetCell(c, cell);
    if (cell->GetCellDimension() != 3)
    {
      continue;
    }
    tetIds->Reset();
    cell->Triangulate(0, tetIds, tetPoints);
    const vtkIdType n = tetIds->GetNumberOfIds() / 4;
    for (vtkIdType t = 0; t < n; ++t)
    {
      addTetra(tetIds->GetPointer(4 * t), c);
    }
  }
  this->BuildAdjacency();
  return true;
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraMesh::BuildAdjacency()
{
  const vtkIdType nt = this->GetNumberOfTetrahedra();
  struct Face
  {
    vtkIdType V[3];
    vtkIdType Code; // 4 t + k
    bool operator<(const Face& o) const
    {
      for (int c = 0; c < 3; ++c)
      {
        if (this->V[c] != o.V[c])
        {
          return this->V[c] < o.V[c];
        }
      }
      return this->Code < o.Code;
    }
    bool Same(const Face& o) const
    {
      return this->V[0] == o.V[0] && this->V[1] == o.V[1] && this->V[2] == o.V[2];
    }
  };
  std::vector<Face> faces(4 * static_cast<size_t>(nt));
  vtkSMPTools::For(0, nt, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      const vtkIdType* ids = this->Tetra.data() + 4 * t;
      for (int k = 0; k < 4; ++k)
      {
        Face& f = faces[4 * t + k];
        for (int c = 0; c < 3; ++c)
        {
          f.V[c] = ids[vtkPiecewiseExactPredicates::Faces[k][c]];
        }
        std::sort(f.V, f.V + 3);
        f.Code = 4 * t + k;
      }
    }
  });
  vtkSMPTools::Sort(faces.begin(), faces.end());
  this->Neighbor.assign(4 * static_cast<size_t>(nt), -1);
  this->NeighborCarry.assign(4 * static_cast<size_t>(nt), 0);
  this->Boundary.assign(nt, 0);
  // GetNeighborCarry from code `from` to the neighbour across it, `to`.
  auto carry = [this](vtkIdType from, vtkIdType to) {
    using namespace vtkPiecewiseExactPredicates;
    const vtkIdType* a = this->Tetra.data() + 4 * (from / 4);
    const vtkIdType* b = this->Tetra.data() + 4 * (to / 4);
    const int across = static_cast<int>(to % 4);
    int map[4] = { 0, 0, 0, 0 };
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 4; ++i)
      {
        if (j != across && b[j] == a[i])
        {
          map[j] = i;
        }
      }
    }
    std::uint32_t code = 0;
    for (int j = 0; j < 4; ++j)
    {
      code |= static_cast<std::uint32_t>(map[j]) << (2 * j);
    }
    for (int i = 0; i < 3; ++i)
    {
      const int e = FaceEdges[across][i];
      const int p = map[EdgeEnds[e][0]], q = map[EdgeEnds[e][1]];
      const std::uint32_t field = static_cast<std::uint32_t>(EdgeIndex[p][q]) | (p > q ? 8u : 0u);
      code |= field << (8 + 4 * i);
    }
    return code;
  };
  for (size_t a = 0; a < faces.size();)
  {
    size_t b = a + 1;
    while (b < faces.size() && faces[b].Same(faces[a]))
    {
      ++b;
    }
    if (b - a == 2)
    {
      this->Neighbor[faces[a].Code] = faces[a + 1].Code;
      this->Neighbor[faces[a + 1].Code] = faces[a].Code;
      this->NeighborCarry[faces[a].Code] = carry(faces[a].Code, faces[a + 1].Code);
      this->NeighborCarry[faces[a + 1].Code] = carry(faces[a + 1].Code, faces[a].Code);
    }
    else
    {
      // On the boundary, or shared by three or more: chains end and start here.
      for (size_t k = a; k < b; ++k)
      {
        this->Boundary[faces[k].Code / 4] = 1;
      }
    }
    a = b;
  }
}
