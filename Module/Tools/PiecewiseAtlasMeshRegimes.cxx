// The atlas's mesh regimes and front ends: the table of MeshCases (rays
// along grid lines through vertices and edges, duplicate points, the camera
// inside the mesh and at a vertex, a non-convex mesh, degenerate and
// inverted tetrahedra, slivers, empty input, no scalars, cell and point
// scalars), each with its mesh, property, camera and image size, and its
// defined answer (an analytic alpha on boxes of constant opacity, a twin
// mesh whose image must be the same, an all-zero image, filter errors); and
// the columns of the mapper table (FrontEnds).
#include "PiecewiseAtlasRegimes.h"
#include "PiecewiseConstantScene.h"

#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace PiecewiseAtlas
{
namespace
{
/// A mesh on grid's points and point data whose cells `cell` makes from each
/// of grid's cells c (its points npts, ids) by calling out->InsertNextCell.
using CellMaker =
  std::function<void(vtkUnstructuredGrid* out, vtkIdType c, vtkIdType npts, const vtkIdType* ids)>;
vtkSmartPointer<vtkUnstructuredGrid> Recelled(vtkUnstructuredGrid* grid, const CellMaker& cell)
{
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(grid->GetPoints());
  out->GetPointData()->ShallowCopy(grid->GetPointData());
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    grid->GetCellPoints(c, npts, ids);
    cell(out, c, npts, ids);
  }
  return out;
}

/// A copy of `grid` keeping the cells for which keep(centroid) is true.
vtkSmartPointer<vtkUnstructuredGrid> Filtered(
  vtkUnstructuredGrid* grid, const std::function<bool(const double*)>& keep)
{
  return Recelled(
    grid, [&](vtkUnstructuredGrid* out, vtkIdType c, vtkIdType npts, const vtkIdType* ids) {
      double m[3] = { 0, 0, 0 };
      for (vtkIdType k = 0; k < npts; ++k)
      {
        double p[3];
        grid->GetPoint(ids[k], p);
        for (int d = 0; d < 3; ++d)
        {
          m[d] += p[d] / npts;
        }
      }
      if (keep(m))
      {
        out->InsertNextCell(grid->GetCellType(c), npts, ids);
      }
    });
}

/// Tetrahedra on points of their own (double precision), with the point
/// scalars "Field".
class TetraSoup
{
public:
  TetraSoup()
  {
    this->Points->SetDataTypeToDouble();
    this->Field->SetName("Field");
  }
  /// A new point with its field value.
  vtkIdType Point(const double p[3], double value)
  {
    this->Field->InsertNextValue(value);
    return this->Points->InsertNextPoint(p);
  }
  void Tetra(vtkIdType npts, const vtkIdType* ids)
  {
    this->Cells->InsertNextCell(VTK_TETRA, npts, ids);
  }
  /// The mesh (the soup's own: call once).
  vtkSmartPointer<vtkUnstructuredGrid> Grid()
  {
    this->Cells->SetPoints(this->Points);
    this->Cells->GetPointData()->SetScalars(this->Field);
    return this->Cells;
  }

private:
  vtkNew<vtkPoints> Points;
  vtkNew<vtkDoubleArray> Field;
  vtkSmartPointer<vtkUnstructuredGrid> Cells = vtkSmartPointer<vtkUnstructuredGrid>::New();
};

/// The camera of m: projection, position, focal point, view up, parallel scale.
void SetCamera(MeshCase& m, bool parallel, std::array<double, 3> pos, std::array<double, 3> fp,
  std::array<double, 3> up, double scale)
{
  m.Parallel = parallel;
  std::copy(pos.begin(), pos.end(), m.Position);
  std::copy(fp.begin(), fp.end(), m.Focal);
  std::copy(up.begin(), up.end(), m.Up);
  m.Scale = scale;
}

/// A copy of `base` (camera, property, expectations) on another mesh.
MeshCase Variant(const MeshCase& base, const std::string& name, const std::string& defined,
  const vtkSmartPointer<vtkUnstructuredGrid>& data)
{
  MeshCase m = base;
  m.Name = name;
  m.Defined = defined;
  m.Data = data;
  return m;
}

/// A case of constant opacity and colour (ConstantProperty on a constant
/// field: every kernel exact) filling `boxes`: alpha = 1 - e^(-tau chord).
MeshCase ConstantCase(const std::string& name, const std::string& defined,
  const vtkSmartPointer<vtkUnstructuredGrid>& data, const std::vector<Box>& boxes)
{
  MeshCase m = Variant(MeshCase(), name, defined, data);
  m.Property = PiecewiseScene::ConstantProperty;
  m.ConstantPieces = true;
  m.Boxes = boxes;
  m.Tau = PiecewiseScene::ConstantTau;
  return m;
}

/// The generated scene's transfer functions, seen in perspective from (3, 2, 4).
void SceneView(MeshCase& m)
{
  m.Property = [](vtkVolumeProperty* p) { vtkPiecewiseSceneSource::ConfigureProperty(p); };
  SetCamera(m, false, { 3.0, 2.0, 4.0 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.0);
  m.Angle = 35;
}
} // namespace

std::vector<MeshCase> MeshCases()
{
  std::vector<MeshCase> cases;
  const Box cube = { { -1, -1, -1 }, { 1, 1, 1 } };
  {
    // 7 x 7 pixels, scale 0.875: pixel centres at multiples of 0.25 in x and
    // y, half of them on grid lines (edges; vertices where both are).
    MeshCase m = ConstantCase("rays through vertices and edges (4³ grid, rays along grid lines)",
      "α = 1 − e^(−τ·chord) exactly; bound", PiecewiseScene::ConstantScene(4), { cube });
    SetCamera(m, true, { 0, 0, 5 }, { 0, 0, 0 }, { 0, 1, 0 }, 0.875);
    m.Size = 7;
    cases.push_back(m);

    // The same grid as a cell soup: every tetrahedron has its own 4 points.
    MeshCase d = m;
    d.Name = "duplicate points (every cell its own coincident copies), rays along grid lines";
    d.Defined = "= the shared-point mesh; α exact";
    TetraSoup soup;
    for (vtkIdType c = 0; c < m.Data->GetNumberOfCells(); ++c)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      m.Data->GetCellPoints(c, npts, ids);
      std::vector<vtkIdType> mine;
      for (vtkIdType k = 0; k < npts; ++k)
      {
        mine.push_back(soup.Point(m.Data->GetPoint(ids[k]), 0.5));
      }
      soup.Tetra(npts, mine.data());
    }
    d.Data = soup.Grid();
    d.Twin = m.Data;
    d.TwinText = "duplicated points change nothing";
    cases.push_back(d);
  }
  {
    MeshCase m = ConstantCase("camera inside the mesh (eye in a cell, perspective)",
      "from the eye: α exact; bound", PiecewiseScene::ConstantScene(4), { cube });
    SetCamera(m, false, { 0.1, 0.2, 0.05 }, { 1.0, 0.6, 0.3 }, { 0, 0, 1 }, 1.0);
    m.Angle = 70;
    m.Size = 12;
    cases.push_back(m);
    MeshCase v = m;
    v.Name = "camera at a mesh vertex (0, 0, 0)";
    SetCamera(v, false, { 0, 0, 0 }, { 0.7, -0.4, 0.5 }, { 0, 0, 1 }, 1.0);
    cases.push_back(v);
  }
  {
    // The cube without its quarter x > 0, y > 0: three boxes.
    MeshCase m = ConstantCase("non-convex (L-shaped) mesh, rays in, out and in again",
      "α = 1 − e^(−τ·Σ chords); bound",
      Filtered(PiecewiseScene::ConstantScene(4), [](const double* c) { return !(c[0] > 0 && c[1] > 0); }),
      { { { -1, -1, -1 }, { 0, 0, 1 } }, { { 0, -1, -1 }, { 1, 0, 1 } },
        { { -1, 0, -1 }, { 0, 1, 1 } } });
    SetCamera(m, true, { 3, -3, 0.7 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.5);
    cases.push_back(m);
  }
  {
    auto base = PiecewiseScene::ConstantScene(2);
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->DeepCopy(base);
    // Points of the 2^3 grid: index i + 3 j + 9 k at (-1 + i, -1 + j, -1 + k).
    auto id = [](int i, int j, int k) { return vtkIdType(i + 3 * j + 9 * k); };
    const vtkIdType coplanar[4] = { id(0, 0, 1), id(1, 0, 1), id(0, 1, 1), id(1, 1, 1) };
    const vtkIdType repeated[4] = { id(0, 0, 0), id(0, 0, 0), id(2, 1, 1), id(1, 2, 2) };
    const vtkIdType collinear[4] = { id(0, 0, 0), id(1, 1, 1), id(2, 2, 2), id(1, 1, 1) };
    const vtkIdType face[4] = { id(0, 0, 0), id(2, 0, 0), id(0, 2, 0), id(2, 2, 0) };
    for (const vtkIdType* c : { coplanar, repeated, collinear, face })
    {
      grid->InsertNextCell(VTK_TETRA, 4, c);
    }
    MeshCase m = ConstantCase(
      "degenerate (zero-volume) tetrahedra added: coplanar, repeated point, collinear",
      "contribute nothing: = the mesh without them", grid, { cube });
    m.Twin = base;
    m.TwinText = "degenerate cells contribute nothing";
    SetCamera(m, true, { 2.2, 1.3, 3.1 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.4);
    cases.push_back(m);
  }
  {
    MeshCase m;
    m.Name = "inverted (negative orientation) tetrahedra, every other cell";
    m.Defined = "= the consistently oriented mesh";
    auto base = PiecewiseScene::GeneratedScene(3, false);
    m.Data =
      Recelled(base, [](vtkUnstructuredGrid* out, vtkIdType c, vtkIdType, const vtkIdType* ids) {
        vtkIdType flipped[4] = { ids[1], ids[0], ids[2], ids[3] };
        out->InsertNextCell(VTK_TETRA, 4, c % 2 ? flipped : ids);
      });
    m.Twin = base;
    m.TwinText = "orientation does not matter";
    SceneView(m);
    cases.push_back(m);
  }
  {
    MeshCase m;
    m.Name = "slivers (flat tetrahedra, heights 1e-3, 1e-6, 1e-9)";
    m.Defined = "bound vs reference";
    TetraSoup slivers;
    double x0 = -1.5;
    for (double h : { 1e-3, 1e-6, 1e-9 })
    {
      const double p[4][3] = { { x0, -0.5, 0 }, { x0 + 1, 0.5, 0 }, { x0 + 1, -0.5, h },
        { x0, 0.5, h } };
      vtkIdType ids[4];
      for (int k = 0; k < 4; ++k)
      {
        ids[k] = slivers.Point(p[k], 0.15 + 0.25 * k);
      }
      slivers.Tetra(4, ids);
      x0 += 1.05;
    }
    m.Data = slivers.Grid();
    m.Property = [](vtkVolumeProperty* p) {
      Mixed()->Apply(p);
      p->SetScalarOpacityUnitDistance(1e-4);
    };
    SetCamera(m, true, { 0.3, -0.4, 3 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.0);
    cases.push_back(m);
    MeshCase g = m;
    g.Name = "sliver of height 1e-3 seen edge-on (rays at 7e-5 rad to its plane)";
    SetCamera(g, true, { -1.0, -3.0, 0.0006 }, { -1.0, 0.0, 0.0004 }, { 0, 0, 1 }, 0.001);
    cases.push_back(g);
  }
  {
    MeshCase m = Variant(MeshCase(), "empty input (no points, no cells)",
      "all-zero image, no message", vtkSmartPointer<vtkUnstructuredGrid>::New());
    m.Data->SetPoints(vtkSmartPointer<vtkPoints>::New());
    m.Property = PiecewiseScene::ConstantProperty;
    SetCamera(m, true, { 0, 0, 5 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.0);
    m.Size = 8;
    m.ExpectZero = true;
    cases.push_back(m);
    MeshCase n =
      Variant(m, "no scalars", "all-zero image + 1 filter error", PiecewiseScene::ConstantScene(2));
    n.Data->GetPointData()->Initialize();
    n.ExpectFilterErrors = 1;
    cases.push_back(n);
  }
  {
    MeshCase m = Variant(MeshCase(), "cell scalars only (scene field at the centroids)",
      "constant pieces: every Piecewise kernel within 1e-6", PiecewiseScene::GeneratedScene(3, true));
    SceneView(m);
    m.ConstantPieces = true;
    cases.push_back(m);
    MeshCase p = Variant(m, "point scalars (scene field, default transfer functions)",
      "bound vs reference", PiecewiseScene::GeneratedScene(3, false));
    p.ConstantPieces = false;
    cases.push_back(p);
  }
  return cases;
}

std::vector<FrontEnd> FrontEnds()
{
  return {
    { "ray cast + Piecewise function, Linear", RAY_CAST_PIECEWISE, false },
    { "ray cast (Bunyk), Linear", RAY_CAST_BUNYK, false },
    { "ZSweep, Linear", ZSWEEP, false },
    { "ray cast (Bunyk), VTK Linear", RAY_CAST_BUNYK, true },
    { "ZSweep, VTK Linear", ZSWEEP, true },
  };
}
} // namespace PiecewiseAtlas
