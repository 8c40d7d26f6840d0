// vtkPiecewiseSlabGeometry, the projected-tetrahedra mapper's CPU geometry,
// without OpenGL (no window is made):
// - one tetrahedron cut at the breakpoints of a model: one slab per interval
//   its scalar range meets (the breakpoints strictly inside it + 1), every
//   slab a closed, outward surface of positive volume, the volumes summing
//   to the tetrahedron's; every vertex's scalar (from the record's linear
//   form) inside its slab's bounds, the bounds inside one interval of the
//   model and the record's (value, slope) that interval's expression;
// - a unit cube (split into tetrahedra as the float filter splits it) with
//   s = x, transparent for s < 1/2: the slabs cover exactly {x >= 1/2};
// - two dependent components (colour and opacity fields, cut in both): the
//   slabs still tile the cell, each vertex inside both of its slab's bounds;
// - the pre-integration mode (no split): one unbounded slab per cell;
// - a frame's indices for a parallel view: only faces turned away from the
//   eye kept (each slab's footprint covered once), slabs back to front.
#include "PiecewiseTestSupport.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include "vtkPiecewiseSlabGeometry.h"
#include "vtkPiecewiseTransferFunction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

namespace
{
using Geometry = vtkPiecewiseSlabGeometry;

// PiecewiseTest::Check with the value found and the one expected.
void Check(bool ok, const char* what, double got = 0.0, double want = 0.0)
{
  if (!ok)
  {
    PiecewiseTest::Fail() << what << " (got " << got << ", expected " << want << ")";
  }
}

/// Offsets into a vertex record (see vtkPiecewiseSlabGeometry.h).
struct Record
{
  int Floats, Field, Interval, Field0;
  explicit Record(int layout)
  {
    const int data = 4 * (Geometry::CellVec4s +
                           (layout != Geometry::LAYOUT_SINGLE ? Geometry::ColorVec4s : 0));
    this->Floats = Geometry::VertexFloats(layout);
    this->Field = 4 + 4 * (Geometry::CellVec4s - 1); // the opacity scalar's linear form
    this->Interval = 4 + data;                       // value, slope, (x0, lo, hi, constant)
    this->Field0 = this->Interval + 12;              // two fields: the colour scalar's form
  }
};

/// A field's value at a vertex from the record's linear form of it.
double FieldAt(const float* v, int form)
{
  const float* c = v + 4; // the centroid
  double s = v[form + 3];
  for (int k = 0; k < 3; ++k)
  {
    s += static_cast<double>(v[form + k]) * (static_cast<double>(v[k]) - c[k]);
  }
  return s;
}

/// A slab's triangles as positions (double copies of the float vertices).
std::vector<std::array<std::array<double, 3>, 3>> Triangles(const Geometry& g, size_t slab)
{
  std::vector<std::array<std::array<double, 3>, 3>> out;
  const int stride = g.VertexFloats();
  for (std::uint32_t i = g.GetSlabFirst()[slab]; i < g.GetSlabFirst()[slab + 1]; i += 3)
  {
    std::array<std::array<double, 3>, 3> t;
    for (int v = 0; v < 3; ++v)
    {
      const float* x = &g.GetVertices()[g.GetSlabTriangles()[i + v] * static_cast<size_t>(stride)];
      t[v] = { { x[0], x[1], x[2] } };
    }
    out.push_back(t);
  }
  return out;
}

/// Twice the area vector of a triangle (outward for counter-clockwise).
std::array<double, 3> AreaVector(const std::array<std::array<double, 3>, 3>& t)
{
  const double u[3] = { t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2] };
  const double w[3] = { t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2] };
  return { { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] } };
}

/// The volume enclosed by a slab's triangles (divergence theorem); its
/// area vectors' sum, which vanishes for a closed surface, into `open`.
double Volume(const Geometry& g, size_t slab, double* open = nullptr)
{
  double volume = 0.0, sum[3] = { 0.0, 0.0, 0.0 };
  for (const auto& t : Triangles(g, slab))
  {
    const std::array<double, 3> a = AreaVector(t);
    volume += (t[0][0] * a[0] + t[0][1] * a[1] + t[0][2] * a[2]) / 6.0;
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += a[k];
    }
  }
  if (open)
  {
    *open = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
  }
  return volume;
}

double TotalVolume(const Geometry& g)
{
  double total = 0.0;
  for (size_t q = 0; q < g.GetSlabRange().size(); ++q)
  {
    total += Volume(g, q);
  }
  return total;
}

/// A grid of one cell with point scalars of `components` per point.
vtkNew<vtkUnstructuredGrid> OneCell(int type, const std::vector<std::array<double, 3>>& points,
  const std::vector<double>& scalars, int components)
{
  vtkNew<vtkPoints> pts;
  std::vector<vtkIdType> ids;
  for (const auto& p : points)
  {
    ids.push_back(pts->InsertNextPoint(p.data()));
  }
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  s->SetNumberOfComponents(components);
  for (double v : scalars)
  {
    s->InsertNextValue(v);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pts);
  grid->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
  grid->GetPointData()->SetScalars(s);
  return grid;
}

/// A piecewise-linear model with breakpoints `x`, grey L = x, tau = `tau`.
vtkPiecewiseTransferFunction Model(const std::vector<double>& x, const std::vector<double>& tau)
{
  std::vector<vtkPiecewiseTransferFunction::Value> values;
  for (size_t i = 0; i < x.size(); ++i)
  {
    values.push_back({ { x[i], x[i], x[i] }, tau[i] });
  }
  vtkPiecewiseTransferFunction model;
  model.BuildLinear(x, values);
  return model;
}

double TetVolume(const std::vector<std::array<double, 3>>& p)
{
  double e[3][3];
  for (int v = 0; v < 3; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      e[v][k] = p[v + 1][k] - p[0][k];
    }
  }
  return std::abs(e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
           e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
           e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
    6.0;
}

/// The z range where the vertical line at (x, y) crosses a slab's triangles.
bool HitRange(const Geometry& g, size_t slab, double x, double y, double range[2])
{
  range[0] = 1e300;
  range[1] = -1e300;
  for (const auto& t : Triangles(g, slab))
  {
    const double d = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) -
      (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
    if (std::abs(d) < 1e-12)
    {
      continue; // edge-on
    }
    const double u = ((x - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (y - t[0][1])) / d;
    const double v = ((t[1][0] - t[0][0]) * (y - t[0][1]) - (x - t[0][0]) * (t[1][1] - t[0][1])) / d;
    if (u >= 0.0 && v >= 0.0 && u + v <= 1.0)
    {
      const double z = t[0][2] + u * (t[1][2] - t[0][2]) + v * (t[2][2] - t[0][2]);
      range[0] = std::min(range[0], z);
      range[1] = std::max(range[1], z);
    }
  }
  return range[0] <= range[1];
}

/// For a parallel view along -z of the first cell: its slabs appear in the
/// frame's indices once each, and along every vertical line a slab drawn
/// later is nearer the eye (higher) than one drawn before it.
void CheckBackToFront(Geometry& g)
{
  const double eye[3] = { 0.0, 0.0, 10.0 }, direction[3] = { 0.0, 0.0, -1.0 };
  std::vector<std::uint32_t> indices;
  g.AssembleIndices({ 0 }, eye, direction, true, indices);
  // Each emitted triangle back to its slab, in emission order.
  std::vector<size_t> slabs;
  for (size_t i = 0; i < indices.size(); i += 3)
  {
    for (size_t q = 0; q < g.GetSlabRange().size(); ++q)
    {
      for (std::uint32_t k = g.GetSlabFirst()[q]; k < g.GetSlabFirst()[q + 1]; k += 3)
      {
        if (std::equal(indices.begin() + i, indices.begin() + i + 3,
              g.GetSlabTriangles().begin() + k) &&
          std::find(slabs.begin(), slabs.end(), q) == slabs.end())
        {
          slabs.push_back(q);
        }
      }
    }
  }
  const size_t cellSlabs = g.GetTetSlabs()[1] - g.GetTetSlabs()[0];
  Check(cellSlabs > 1 && slabs.size() == cellSlabs, "every slab of the cell is drawn",
    static_cast<double>(slabs.size()), static_cast<double>(cellSlabs));
  // Rays over the cell's box (local coordinates).
  double box[4] = { 1e300, -1e300, 1e300, -1e300 };
  for (size_t i = 0; i < g.GetVertices().size(); i += g.VertexFloats())
  {
    for (int k = 0; k < 2; ++k)
    {
      box[2 * k] = std::min(box[2 * k], static_cast<double>(g.GetVertices()[i + k]));
      box[2 * k + 1] = std::max(box[2 * k + 1], static_cast<double>(g.GetVertices()[i + k]));
    }
  }
  int crossings = 0;
  for (int i = 0; i <= 40; ++i)
  {
    for (int j = 0; j <= 40; ++j)
    {
      const double x = box[0] + (box[1] - box[0]) * (i + 0.31) / 41.0;
      const double y = box[2] + (box[3] - box[2]) * (j + 0.57) / 41.0;
      double below = -1e300;
      for (size_t q : slabs)
      {
        double range[2];
        if (HitRange(g, q, x, y, range))
        {
          Check(range[0] >= below - 1e-6, "slabs back to front along a ray", range[0], below);
          below = std::max(below, range[1]);
          ++crossings;
        }
      }
    }
  }
  Check(crossings > 100, "the rays meet the slabs", crossings, 100);
}

//------------------------------------------------------------------------------
void OneTetrahedron()
{
  const std::vector<std::array<double, 3>> p = { { { 0.0, 0.0, 0.0 } }, { { 2.0, 0.1, 0.0 } },
    { { 0.3, 1.5, 0.2 } }, { { 0.4, 0.2, 1.7 } } };
  const std::vector<double> s = { 0.1, 0.3, 0.6, 0.9 };
  auto grid = OneCell(VTK_TETRA, p, s, 1);
  const vtkPiecewiseTransferFunction model =
    Model({ 0.0, 0.25, 0.5, 0.75, 1.0 }, { 1.0, 2.0, 0.5, 3.0, 1.0 });
  Geometry g;
  Check(g.UpdateMesh(grid, grid->GetPointData()->GetScalars(), 0, Geometry::LAYOUT_SINGLE, 1.0) ==
      Geometry::MESH_REBUILT,
    "the mesh is built");
  Check(g.GetTets().size() == 1, "one tetrahedron", static_cast<double>(g.GetTets().size()), 1);
  Check(g.UpdateMesh(grid, grid->GetPointData()->GetScalars(), 0, Geometry::LAYOUT_SINGLE, 1.0) ==
      Geometry::MESH_UNCHANGED,
    "the mesh is cached");
  Check(g.UpdateSlabs(&model, true, nullptr), "the slabs are built");
  Check(!g.UpdateSlabs(&model, true, nullptr), "the slabs are cached");

  // Breakpoints 0.25, 0.5 and 0.75 lie inside [0.1, 0.9]: four slabs.
  int inside = 0;
  for (int j = 0; j < model.GetNumberOfBreakpoints(); ++j)
  {
    inside += model.GetBreakpoint(j) > 0.1 && model.GetBreakpoint(j) < 0.9 ? 1 : 0;
  }
  Check(g.GetNumberOfSlabs() == inside + 1, "slabs = breakpoints crossed + 1",
    static_cast<double>(g.GetNumberOfSlabs()), inside + 1);
  const double volume = TetVolume(p);
  const double total = TotalVolume(g);
  Check(std::abs(total - volume) <= 1e-6 * volume, "the slabs cover the tetrahedron", total, volume);

  const Record r(Geometry::LAYOUT_SINGLE);
  Check(r.Floats == g.VertexFloats(), "the record size", g.VertexFloats(), r.Floats);
  for (size_t q = 0; q < g.GetSlabRange().size(); ++q)
  {
    double open = 0.0;
    const double v = Volume(g, q, &open);
    Check(v > 0.0, "a slab encloses a positive volume (outward faces)", v, 0.0);
    Check(open <= 1e-6, "a slab's surface is closed", open, 0.0);
    const double a = g.GetSlabRange()[q][0], b = g.GetSlabRange()[q][1];
    // [a, b] inside one interval of the model.
    const int j = model.Locate(0.5 * (a + b));
    Check(j >= 0 && model.GetBreakpoint(j) <= a && b <= model.GetBreakpoint(j + 1),
      "a slab lies in one interval", a, j >= 0 ? model.GetBreakpoint(j) : -1.0);
    for (std::uint32_t i = g.GetSlabFirst()[q]; i < g.GetSlabFirst()[q + 1]; ++i)
    {
      const float* x = &g.GetVertices()[g.GetSlabTriangles()[i] * static_cast<size_t>(r.Floats)];
      const double sv = FieldAt(x, r.Field);
      const float* interval = x + r.Interval;
      Check(sv >= interval[9] - 1e-6 && sv <= interval[10] + 1e-6,
        "the vertex scalar is within its slab's bounds", sv, interval[9]);
      Check(std::abs(interval[9] - a) <= 1e-7 && std::abs(interval[10] - b) <= 1e-7,
        "the record's bounds are the slab's", interval[9], a);
      Check(interval[8] == static_cast<float>(model.GetBreakpoint(j)),
        "the record's interval starts at its breakpoint", interval[8], model.GetBreakpoint(j));
      // L and tau from the record's linear expression are the model's.
      const vtkPiecewiseTransferFunction::Value m = model.Evaluate(sv);
      const double l = interval[0] + (sv - interval[8]) * interval[4];
      const double tau = interval[3] + (sv - interval[8]) * interval[7];
      Check(std::abs(l - m.L[0]) <= 1e-5 && std::abs(tau - m.Tau) <= 1e-5,
        "the record's interval is the model's", tau, m.Tau);
    }
  }

  CheckBackToFront(g);

  // Without splitting: one unbounded slab.
  Check(g.UpdateSlabs(&model, false, nullptr), "the unsplit slabs are built");
  Check(g.GetNumberOfSlabs() == 1, "one slab unsplit", static_cast<double>(g.GetNumberOfSlabs()), 1);
  Check(std::abs(TotalVolume(g) - volume) <= 1e-6 * volume, "the unsplit slab is the tetrahedron",
    TotalVolume(g), volume);
  const float* first = &g.GetVertices()[0];
  Check(first[r.Interval + 9] <= -1e38f && first[r.Interval + 10] >= 1e38f,
    "an unsplit slab is unbounded", first[r.Interval + 9], -Geometry::Unbounded);

  // Walked: one unbounded slab whose record names the first and last
  // intervals of the cell's range; the counts are the two builds' slabs.
  const vtkIdType cut = g.CountSlabs(&model, true), whole = g.CountSlabs(&model, false);
  Check(g.UpdateSlabs(&model, Geometry::CUT_NONE_WALK, nullptr), "the walked slabs are built");
  Check(g.GetNumberOfSlabs() == 1 && whole == 1, "one slab walked, as counted",
    static_cast<double>(whole), 1);
  const double* sv = g.GetTets()[0].S[1];
  const int lo = model.Locate(*std::min_element(sv, sv + 4));
  const int hi = model.Locate(*std::max_element(sv, sv + 4));
  const float* walked = &g.GetVertices()[0];
  Check(walked[r.Interval] == static_cast<float>(lo) && walked[r.Interval + 1] == static_cast<float>(hi),
    "the walked record names the cell's first and last intervals", walked[r.Interval], lo);
  Check(walked[r.Interval + 9] <= -1e38f && walked[r.Interval + 10] >= 1e38f,
    "a walked slab is unbounded", walked[r.Interval + 9], -Geometry::Unbounded);
  Check(static_cast<double>(cut) == static_cast<double>(hi - lo + 1),
    "cutting makes one slab per interval the cell meets", static_cast<double>(cut), hi - lo + 1);
}

//------------------------------------------------------------------------------
void TransparentHalfOfACube()
{
  std::vector<std::array<double, 3>> p;
  std::vector<double> s;
  for (int v = 0; v < 8; ++v)
  {
    // VTK_HEXAHEDRON order: the bottom face counter-clockwise, then the top.
    const double x = (v == 1 || v == 2 || v == 5 || v == 6) ? 1.0 : 0.0;
    const double y = (v == 2 || v == 3 || v == 6 || v == 7) ? 1.0 : 0.0;
    p.push_back({ { x, y, v >= 4 ? 1.0 : 0.0 } });
    s.push_back(x);
  }
  auto grid = OneCell(VTK_HEXAHEDRON, p, s, 1);
  // tau = 0 up to s = 1/2 (that interval is clear), then rising.
  const vtkPiecewiseTransferFunction model = Model({ 0.0, 0.5, 1.0 }, { 0.0, 0.0, 2.0 });
  Geometry g;
  g.UpdateMesh(grid, grid->GetPointData()->GetScalars(), 0, Geometry::LAYOUT_SINGLE, 1.0);
  Check(g.GetTets().size() >= 5, "the cube is split into tetrahedra",
    static_cast<double>(g.GetTets().size()), 5);
  g.UpdateSlabs(&model, true, nullptr);
  Check(std::abs(TotalVolume(g) - 0.5) <= 1e-6, "the slabs cover the opaque half exactly",
    TotalVolume(g), 0.5);
  for (const auto& range : g.GetSlabRange())
  {
    Check(range[0] >= 0.5, "no slab in the transparent interval", range[0], 0.5);
  }
  Check(g.GetTetSlabs().size() == g.GetTets().size() + 1, "per-cell slab offsets",
    static_cast<double>(g.GetTetSlabs().size()), static_cast<double>(g.GetTets().size() + 1));

  // A parallel view along -z (the eye above, +z): the frame keeps only the
  // faces turned away from the eye, one cover of each slab's footprint.
  const double eye[3] = { 0.0, 0.0, 10.0 }, direction[3] = { 0.0, 0.0, -1.0 };
  std::vector<std::uint32_t> order(g.GetTets().size());
  for (std::uint32_t c = 0; c < order.size(); ++c)
  {
    order[c] = c;
  }
  std::vector<std::uint32_t> indices;
  g.AssembleIndices(order, eye, direction, true, indices);
  const size_t all = g.GetSlabTriangles().size();
  Check(!indices.empty() && indices.size() < all, "faces towards the eye are dropped",
    static_cast<double>(indices.size()), static_cast<double>(all));
  double kept = 0.0, footprint = 0.0;
  const int stride = g.VertexFloats();
  for (size_t i = 0; i < indices.size(); i += 3)
  {
    std::array<std::array<double, 3>, 3> t;
    for (int v = 0; v < 3; ++v)
    {
      const float* x = &g.GetVertices()[indices[i + v] * static_cast<size_t>(stride)];
      t[v] = { { x[0], x[1], x[2] } };
    }
    const double nz = AreaVector(t)[2];
    Check(nz <= 1e-9, "a kept face is turned away from the eye", nz, 0.0);
    kept += -nz;
  }
  for (size_t q = 0; q < g.GetSlabRange().size(); ++q)
  {
    for (const auto& t : Triangles(g, q))
    {
      footprint += 0.5 * std::abs(AreaVector(t)[2]);
    }
  }
  Check(std::abs(kept - footprint) <= 1e-6, "the kept faces cover the footprints once", kept,
    footprint);
}

//------------------------------------------------------------------------------
void TwoFieldsAndSlabOrder()
{
  const std::vector<std::array<double, 3>> p = { { { 0.0, 0.0, 0.0 } }, { { 1.0, 0.0, 0.0 } },
    { { 0.0, 1.0, 0.0 } }, { { 0.0, 0.0, 1.0 } } };
  // (colour scalar, opacity scalar) per point.
  const std::vector<double> s = { 0.0, 0.1, 0.9, 0.2, 0.3, 0.95, 0.6, 0.5 };
  auto grid = OneCell(VTK_TETRA, p, s, 2);
  const vtkPiecewiseTransferFunction opacity =
    Model({ 0.0, 0.4, 0.7, 1.0 }, { 1.0, 1.5, 2.0, 1.0 });
  const vtkPiecewiseTransferFunction colour = Model({ 0.0, 0.5, 1.0 }, { 0.0, 0.0, 0.0 });
  Geometry g;
  g.UpdateMesh(grid, grid->GetPointData()->GetScalars(), 0, Geometry::LAYOUT_LA, 1.0);
  g.UpdateSlabs(&opacity, true, &colour);
  const Record r(Geometry::LAYOUT_LA);
  Check(g.VertexFloats() == r.Floats, "the two-field record size", g.VertexFloats(), r.Floats);
  // Opacity range [0.1, 0.95] crosses 0.4 and 0.7, colour [0, 0.9] crosses 0.5.
  Check(g.GetNumberOfSlabs() >= 3 && g.GetNumberOfSlabs() <= 6, "slabs of two fields",
    static_cast<double>(g.GetNumberOfSlabs()), 6);
  const double volume = TetVolume(p);
  Check(std::abs(TotalVolume(g) - volume) <= 1e-6 * volume, "two fields' slabs tile the cell",
    TotalVolume(g), volume);
  for (size_t q = 0; q < g.GetSlabRange().size(); ++q)
  {
    for (std::uint32_t i = g.GetSlabFirst()[q]; i < g.GetSlabFirst()[q + 1]; ++i)
    {
      const float* x = &g.GetVertices()[g.GetSlabTriangles()[i] * static_cast<size_t>(r.Floats)];
      const double s1 = FieldAt(x, r.Field), s0 = FieldAt(x, r.Field0);
      Check(s1 >= x[r.Interval + 9] - 1e-6 && s1 <= x[r.Interval + 10] + 1e-6,
        "the opacity scalar is within its bounds", s1, x[r.Interval + 9]);
      Check(s0 >= x[r.Field0 + 4] - 1e-6 && s0 <= x[r.Field0 + 5] + 1e-6,
        "the colour scalar is within its bounds", s0, x[r.Field0 + 4]);
    }
  }

  // Parallel along -z: within the cell the slabs come back to front.
  CheckBackToFront(g);
}

} // namespace

int TestPiecewiseSlabGeometry(int, char*[])
{
  OneTetrahedron();
  TransparentHalfOfACube();
  TwoFieldsAndSlabOrder();
  if (PiecewiseTest::Failures() == 0)
  {
    std::cout << "vtkPiecewiseSlabGeometry: all checks passed\n";
  }
  return PiecewiseTest::Result();
}
