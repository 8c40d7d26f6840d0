// vtkPiecewiseSlabGeometry: the mapper's CPU geometry (see the header). This
// file owns the mesh preparation (UpdateMesh) and the slabs and their vertex
// records (UpdateSlabs, BuildSlabs, AppendSlab); the frame's index buffer
// (AssembleIndices) is in vtkPiecewiseSlabGeometryIndices.cxx. Nothing here
// touches OpenGL.
#include "vtkPiecewiseSlabGeometry.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkPiecewiseIntegratorDescription.h"
#include "vtkPiecewiseTransferFunction.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace
{
// Local vertices of the face opposite each vertex of a tetrahedron.
constexpr int FaceVertices[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
constexpr double MaximumStoredTau = vtkPiecewiseIntegratorDescription::MaximumStoredTau;

/// The linear form f of the field with `values` at a cell's vertices, from
/// its scaled face planes (-(n_k.x + d_k) the barycentric coordinate of
/// vertex k): f(x) = f.xyz . (x - centroid) + f.w.
template <typename T>
void LinearForm(const double plane[4][4], const double values[4], T out[4])
{
  for (int k = 0; k < 4; ++k)
  {
    out[k] = static_cast<T>(-(values[0] * plane[0][k] + values[1] * plane[1][k] +
      values[2] * plane[2][k] + values[3] * plane[3][k]));
  }
}

/// A fixed-capacity list for AppendSlab's few corners, bounds and indices:
/// no allocation per slab (they were half of the slab build's time). Pushing
/// past the capacity drops the element; the capacities are the proven
/// maxima (see AppendSlab).
template <typename T, int Capacity>
struct SmallList
{
  T Items[Capacity];
  int N = 0;
  void push_back(const T& item)
  {
    if (this->N < Capacity)
    {
      this->Items[this->N++] = item;
    }
  }
  size_t size() const { return static_cast<size_t>(this->N); }
  T& operator[](size_t i) { return this->Items[i]; }
  const T& operator[](size_t i) const { return this->Items[i]; }
  T* begin() { return this->Items; }
  T* end() { return this->Items + this->N; }
  const T* begin() const { return this->Items; }
  const T* end() const { return this->Items + this->N; }
};
} // namespace

//------------------------------------------------------------------------------
double vtkPiecewiseSlabGeometry::IntervalOf(
  const vtkPiecewiseTransferFunction* model, int j, float value[4], float slope[4])
{
  const int n = model->GetNumberOfBreakpoints();
  const double x0 = model->GetBreakpoint(j >= 0 ? j : 0);
  const vtkPiecewiseTransferFunction::Value v0 = model->ValueIn(j, x0);
  const double start[4] = { v0.L[0], v0.L[1], v0.L[2], std::min(v0.Tau, MaximumStoredTau) };
  double rate[4] = { 0.0, 0.0, 0.0, 0.0 };
  if (j >= 0 && j + 1 < n) // the constant regions at both ends have slope 0
  {
    const double x1 = model->GetBreakpoint(j + 1);
    const vtkPiecewiseTransferFunction::Value v1 = model->ValueIn(j, x1);
    const double end[4] = { v1.L[0], v1.L[1], v1.L[2], std::min(v1.Tau, MaximumStoredTau) };
    for (int k = 0; k < 4; ++k)
    {
      rate[k] = (end[k] - start[k]) / (x1 - x0);
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    value[k] = static_cast<float>(start[k]);
    slope[k] = static_cast<float>(rate[k]);
  }
  return x0;
}

//------------------------------------------------------------------------------
int vtkPiecewiseSlabGeometry::UpdateMesh(
  vtkDataSet* input, vtkDataArray* scalars, int cellFlag, int layout, double colorScale)
{
  if (this->MeshInput == input && this->MeshTime == input->GetMTime() &&
    this->MeshScalars == scalars && this->MeshScalarsTime == scalars->GetMTime() &&
    this->MeshCellFlag == cellFlag && this->MeshLayout == layout &&
    this->MeshColorScale == colorScale)
  {
    return MESH_UNCHANGED;
  }
  this->MeshColorScale = colorScale;
  this->MeshLayout = layout;
  // The scalars the slabs follow: the opacity's (field 1: the fourth
  // component of RGBA, the second of two) and the colour's (field 0).
  const int scalarComponent = layout == LAYOUT_RGBA ? 3 : (layout == LAYOUT_LA ? 1 : 0);
  this->MeshInput = input;
  this->MeshTime = input->GetMTime();
  this->MeshScalars = scalars;
  this->MeshScalarsTime = scalars->GetMTime();
  this->MeshCellFlag = cellFlag;
  this->Tets.clear();
  this->LongestChord = 0.0;
  this->SlabSignature.clear(); // rebuild the slabs
  this->SkippedCells = 0;

  double bounds[6];
  input->GetBounds(bounds);
  for (int k = 0; k < 3; ++k)
  {
    // Local coordinates relative to the centre keep float precision.
    this->Shift[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  std::vector<double>& points = this->Points;
  points.assign(3 * static_cast<size_t>(numPoints), 0.0);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    for (int k = 0; k < 3; ++k)
    {
      points[3 * i + k] = p[k] - this->Shift[k];
    }
  }

  std::vector<std::array<std::int64_t, 4>>& cells = this->Cells;
  cells.clear();
  // Every 3-D cell as the float filter splits it (vtkCell::Triangulate, the
  // same tetrahedra), degenerate ones dropped there.
  this->Tetrahedra.Update(input);
  const vtkIdType numTetrahedra = this->Tetrahedra.GetNumberOfTetrahedra();
  {
    std::vector<bool> used(input->GetNumberOfCells(), false);
    for (vtkIdType t = 0; t < numTetrahedra; ++t)
    {
      used[this->Tetrahedra.GetTetraCell()[t]] = true;
    }
    this->SkippedCells = std::count(used.begin(), used.end(), false);
  }
  for (vtkIdType t = 0; t < numTetrahedra; ++t)
  {
    const vtkIdType* ids = this->Tetrahedra.GetTetra() + 4 * t;
    const vtkIdType c = this->Tetrahedra.GetTetraCell()[t];
    std::array<std::int64_t, 4> pid;
    const double* p[4];
    double s[4], s0[4];
    bool finite = true;
    for (int v = 0; v < 4; ++v)
    {
      pid[v] = ids[v];
      p[v] = points.data() + 3 * pid[v];
      s[v] = scalars->GetComponent(cellFlag ? c : pid[v], scalarComponent);
      s0[v] = layout == LAYOUT_LA ? scalars->GetComponent(cellFlag ? c : pid[v], 0) : s[v];
      finite = finite && std::isfinite(s[v]) && std::isfinite(s0[v]);
    }
    double e[3][3], longest = 0.0;
    for (int v = 0; v < 3; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        e[v][k] = p[v + 1][k] - p[0][k];
      }
    }
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        const double d[3] = { p[b][0] - p[a][0], p[b][1] - p[a][1], p[b][2] - p[a][2] };
        longest = std::max(longest, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
      }
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    // Degenerate (volume below 1e-12 longest edge cubed, as the float
    // filter) or NaN scalars (transparent): not drawn.
    if (!finite || !(std::abs(det) > 6e-12 * longest * longest * longest))
    {
      ++this->SkippedCells;
      continue;
    }
    cells.push_back(pid);
    Tet tet;
    for (int v = 0; v < 4; ++v)
    {
      std::copy_n(p[v], 3, tet.P[v]);
      tet.Id[v] = pid[v];
      tet.S[1][v] = cellFlag ? s[0] : s[v];
      tet.S[0][v] = cellFlag ? s0[0] : s0[v];
    }
    for (int k = 0; k < 3; ++k)
    {
      tet.Centroid[k] = 0.25 * (p[0][k] + p[1][k] + p[2][k] + p[3][k]);
    }
    float* data = tet.Data;
    for (int k = 0; k < 3; ++k)
    {
      *data++ = static_cast<float>(tet.Centroid[k]);
    }
    *data++ = 0.0f;
    for (int f = 0; f < 4; ++f)
    {
      int a = FaceVertices[f][0], b = FaceVertices[f][1], c2 = FaceVertices[f][2];
      double u[3], w[3], n[3];
      for (int k = 0; k < 3; ++k)
      {
        u[k] = p[b][k] - p[a][k];
        w[k] = p[c2][k] - p[a][k];
      }
      n[0] = u[1] * w[2] - u[2] * w[1];
      n[1] = u[2] * w[0] - u[0] * w[2];
      n[2] = u[0] * w[1] - u[1] * w[0];
      const double toOpposite = n[0] * (p[f][0] - p[a][0]) + n[1] * (p[f][1] - p[a][1]) +
        n[2] * (p[f][2] - p[a][2]);
      if (toOpposite > 0.0)
      {
        // Outward winding: counter-clockwise seen from outside.
        std::swap(b, c2);
        for (double& x : n)
        {
          x = -x;
        }
      }
      // Scaled so that -(n.x + d) is the barycentric coordinate of vertex f
      // (1 there, 0 on the face): the scalar is then interpolated with
      // weights in [0, 1] rather than through a gradient, which loses all
      // precision in float for slivers.
      double d = 0.0, h = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        d -= n[k] * (p[a][k] - tet.Centroid[k]);
        h -= n[k] * (p[f][k] - tet.Centroid[k]);
      }
      h -= d;
      for (int k = 0; k < 3; ++k)
      {
        tet.Plane[f][k] = n[k] / h;
        *data++ = static_cast<float>(tet.Plane[f][k]);
      }
      tet.Plane[f][3] = d / h;
      *data++ = static_cast<float>(tet.Plane[f][3]);
      tet.Face[f][0] = a;
      tet.Face[f][1] = b;
      tet.Face[f][2] = c2;
    }
    for (int f = 0; f < 2; ++f)
    {
      LinearForm(tet.Plane, tet.S[f], tet.Field[f]);
    }
    LinearForm(tet.Plane, tet.S[1], data);
    data += 4;
    // Direct colours, per channel (as the C++ core reads them: component
    // times the scale); a colour field's are per slab.
    for (int channel = 0; channel < 3; ++channel)
    {
      double colour[4] = { 0.0, 0.0, 0.0, 0.0 };
      for (int v = 0; v < 4 && layout == LAYOUT_RGBA; ++v)
      {
        colour[v] = scalars->GetComponent(cellFlag ? c : pid[v], channel) * colorScale;
      }
      LinearForm(tet.Plane, colour, data);
      data += 4;
    }
    double diagonal = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double a = std::min({ tet.P[0][k], tet.P[1][k], tet.P[2][k], tet.P[3][k] });
      const double b = std::max({ tet.P[0][k], tet.P[1][k], tet.P[2][k], tet.P[3][k] });
      diagonal += (b - a) * (b - a);
    }
    this->LongestChord = std::max(this->LongestChord, std::sqrt(diagonal));
    this->Tets.push_back(tet);
  }
  ++this->MeshVersion;
  return cells.empty() ? MESH_EMPTY : MESH_REBUILT;
}

//------------------------------------------------------------------------------
void vtkPiecewiseSlabGeometry::AppendSlab(
  const Tet& tet, const Piece& piece, const Piece* colorPiece, SlabBuffers& out) const
{
  const vtkPiecewiseTransferFunction* model = piece.Model;
  const int j = piece.Interval;
  // The interval's linear expression, then the slab's scalar bounds.
  float extra[12];
  extra[8] = static_cast<float>(IntervalOf(model, j, extra, extra + 4));
  // A whole cell has no iso-plane faces: unbounded, so that the shader's
  // iso-plane test, ill-conditioned where the field is (nearly) constant,
  // never applies to it.
  extra[9] = static_cast<float>(piece.Whole ? -Unbounded : piece.A);
  extra[10] = static_cast<float>(piece.Whole ? Unbounded : piece.B);
  extra[11] = 0.0f;
  if (piece.Walked)
  {
    // Walked: the fragment reads the intervals from the model's texture.
    std::fill_n(extra, 9, 0.0f);
    extra[0] = static_cast<float>(j);
    extra[1] = static_cast<float>(piece.Last);
  }
  else if (tet.S[1][0] == tet.S[1][1] && tet.S[1][1] == tet.S[1][2] && tet.S[1][2] == tet.S[1][3])
  {
    // A constant cell (cell scalars among them): its exact value, which the
    // pre-integration kernel integrates as vtkPiecewisePreIntegrator does.
    const vtkPiecewiseTransferFunction::Value v = model->ValueIn(j, tet.S[1][0]);
    for (int k = 0; k < 3; ++k)
    {
      extra[k] = static_cast<float>(v.L[k]);
      extra[4 + k] = 0.0f;
    }
    extra[3] = static_cast<float>(std::min(v.Tau, MaximumStoredTau));
    extra[7] = 0.0f;
    extra[8] = static_cast<float>(tet.S[1][0]);
    extra[11] = 1.0f;
  }
  // The cell's data; for a colour field (two dependent components) the
  // colour interval's linear expression of L at the four vertices (extended
  // beyond the piece: L is linear in the cell there), and that piece's bounds.
  const int dataFloats = 4 * (CellVec4s + (this->MeshLayout != LAYOUT_SINGLE ? ColorVec4s : 0));
  float data[4 * (CellVec4s + ColorVec4s)];
  std::copy_n(tet.Data, dataFloats, data);
  float tail[8] = { 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f };
  if (colorPiece)
  {
    float value[4], slope[4];
    const double x0 = IntervalOf(colorPiece->Model, colorPiece->Interval, value, slope);
    for (int channel = 0; channel < 3; ++channel)
    {
      double colour[4];
      for (int v = 0; v < 4; ++v)
      {
        colour[v] = value[channel] + (tet.S[0][v] - x0) * slope[channel];
      }
      LinearForm(tet.Plane, colour, data + 4 * (CellVec4s + channel));
    }
    LinearForm(tet.Plane, tet.S[0], tail);
    tail[4] = static_cast<float>(colorPiece->Whole ? -Unbounded : colorPiece->A);
    tail[5] = static_cast<float>(colorPiece->Whole ? Unbounded : colorPiece->B);
  }

  using Point = std::array<double, 3>;
  // The slab's faces share its corners (bit-identical by construction):
  // one vertex each, so llvmpipe shades each corner once.
  // Reused by the thread's slabs (no allocation each); one TLS lookup.
  thread_local std::vector<std::pair<Point, std::uint32_t>> sharedStore;
  std::vector<std::pair<Point, std::uint32_t>>& shared = sharedStore;
  shared.clear();
  const size_t vertexFloats = this->VertexFloats();
  auto vertex = [&](const Point& x) {
    for (const auto& c : shared)
    {
      if (c.first == x)
      {
        return c.second;
      }
    }
    const size_t base = out.Vertices.size();
    const auto index = static_cast<std::uint32_t>(base / vertexFloats);
    shared.emplace_back(x, index);
    // One resize and plain copies (three range inserts cost ~500
    // instructions a vertex).
    out.Vertices.resize(base + vertexFloats);
    float* v = out.Vertices.data() + base;
    for (int k = 0; k < 3; ++k)
    {
      v[k] = static_cast<float>(x[k]);
    }
    v[3] = 0.0f;
    v = std::copy_n(data, dataFloats, v + 4);
    v = std::copy_n(extra, 12, v);
    if (this->MeshLayout == LAYOUT_LA)
    {
      std::copy_n(tail, 8, v);
    }
    return index;
  };

  // A corner of the slab: its position, the two fields there (field 1 the
  // opacity's scalar, field 0 the colour's), and the cell vertices whose
  // span it lies on (a vertex, an edge, or a face). Every corner not at a
  // cell vertex is computed from its edge or face in point-id order, so the
  // faces, the iso-polygons and the neighbouring cells share bit-identical
  // vertices: GL rasterises their common edges without cracks or overlaps.
  struct Corner
  {
    Point X;
    double V[2];
    int Span[3];
    int N;
  };
  // A convex polygon of corners: a face (3) clipped by at most four bounds
  // (each adds at most one corner) has at most 7, a cell's section (at most
  // 4) clipped by the other field's two bounds at most 6.
  using Polygon = SmallList<Corner, 8>;
  auto atVertex = [&tet](int v) {
    return Corner{ { { tet.P[v][0], tet.P[v][1], tet.P[v][2] } }, { tet.S[0][v], tet.S[1][v] },
      { v, -1, -1 }, 1 };
  };
  // On edge (v, w) where field f is at `level`.
  auto onEdge = [&tet](int v, int w, int f, double level) {
    if (tet.Id[w] < tet.Id[v])
    {
      std::swap(v, w);
    }
    const double t = (level - tet.S[f][v]) / (tet.S[f][w] - tet.S[f][v]);
    Corner c{ { { tet.P[v][0] + t * (tet.P[w][0] - tet.P[v][0]),
                tet.P[v][1] + t * (tet.P[w][1] - tet.P[v][1]),
                tet.P[v][2] + t * (tet.P[w][2] - tet.P[v][2]) } },
      { 0.0, 0.0 }, { v, w, -1 }, 2 };
    c.V[f] = level;
    c.V[1 - f] = tet.S[1 - f][v] + t * (tet.S[1 - f][w] - tet.S[1 - f][v]);
    return c;
  };
  // On the face spanned by (u, v, w) where field 1 is at `level1` and
  // field 0 at `level0`.
  auto onFace = [&tet](int u, int v, int w, double level0, double level1) {
    int q[3] = { u, v, w };
    std::sort(q, q + 3, [&tet](int x, int y) { return tet.Id[x] < tet.Id[y]; });
    const double m[2][2] = { { tet.S[1][q[1]] - tet.S[1][q[0]], tet.S[1][q[2]] - tet.S[1][q[0]] },
      { tet.S[0][q[1]] - tet.S[0][q[0]], tet.S[0][q[2]] - tet.S[0][q[0]] } };
    const double r[2] = { level1 - tet.S[1][q[0]], level0 - tet.S[0][q[0]] };
    const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    // Met only where the level lines cross inside the face; nearly parallel
    // ones are ill-conditioned, so the point is kept on the face (the same
    // in every slab and cell: no cracks either way).
    double x = det != 0.0 ? (r[0] * m[1][1] - m[0][1] * r[1]) / det : 0.0;
    double y = det != 0.0 ? (m[0][0] * r[1] - m[1][0] * r[0]) / det : 0.0;
    x = std::min(std::max(x, 0.0), 1.0);
    y = std::min(std::max(y, 0.0), 1.0 - x);
    Corner c{ {}, { level0, level1 }, { q[0], q[1], q[2] }, 3 };
    for (int k = 0; k < 3; ++k)
    {
      c.X[k] = tet.P[q[0]][k] + x * (tet.P[q[1]][k] - tet.P[q[0]][k]) +
        y * (tet.P[q[2]][k] - tet.P[q[0]][k]);
    }
    return c;
  };
  // Sutherland-Hodgman: keep sign (V[f] - level) >= 0. A new corner lies on
  // the span of its segment's two ends: an edge, or a face (the segment then
  // runs along the other field's level line on it).
  auto clip = [&](const Polygon& in, int f, double level, double sign) {
    Polygon kept;
    for (size_t i = 0; i < in.size(); ++i)
    {
      const Corner& c0 = in[i];
      const Corner& c1 = in[(i + 1) % in.size()];
      const double d0 = sign * (c0.V[f] - level), d1 = sign * (c1.V[f] - level);
      if (d0 >= 0.0)
      {
        kept.push_back(c0);
      }
      if ((d0 >= 0.0) == (d1 >= 0.0))
      {
        continue;
      }
      int span[6], n = 0;
      for (const Corner* c : { &c0, &c1 })
      {
        for (int k = 0; k < c->N; ++k)
        {
          if (std::find(span, span + n, c->Span[k]) == span + n)
          {
            span[n++] = c->Span[k];
          }
        }
      }
      if (n == 2)
      {
        kept.push_back(onEdge(span[0], span[1], f, level));
      }
      else if (n == 3)
      {
        const double other = c0.V[1 - f];
        kept.push_back(f == 1 ? onFace(span[0], span[1], span[2], other, level)
                              : onFace(span[0], span[1], span[2], level, other));
      }
      else
      {
        // Inside the cell: never met, the iso-polygons are clipped by the
        // other field only, and along its level lines no bound is crossed.
        const double t = d0 / (d0 - d1);
        Corner c = c0;
        for (int k = 0; k < 3; ++k)
        {
          c.X[k] = c0.X[k] + t * (c1.X[k] - c0.X[k]);
        }
        c.V[f] = level;
        c.V[1 - f] = c0.V[1 - f] + t * (c1.V[1 - f] - c0.V[1 - f]);
        kept.push_back(c);
      }
    }
    return kept;
  };
  // The slab's bounds per field (none where the piece spans the cell).
  struct Bound
  {
    int F;
    double Level, Sign;
  };
  SmallList<Bound, 4> bounds; // two per field at most
  const Piece* pieces[2] = { colorPiece, &piece };
  for (int f = 0; f < 2; ++f)
  {
    if (pieces[f] && !pieces[f]->Whole)
    {
      bounds.push_back({ f, pieces[f]->A, 1.0 });
      bounds.push_back({ f, pieces[f]->B, -1.0 });
    }
  }
  auto clipAll = [&](Polygon polygon, int skip) {
    for (const Bound& bound : bounds)
    {
      if (bound.F != skip && polygon.size() >= 3)
      {
        polygon = clip(polygon, bound.F, bound.Level, bound.Sign);
      }
    }
    return polygon;
  };
  // A convex polygon, counter-clockwise seen from outside the slab: a fan.
  const size_t firstTriangle = out.SlabTriangles.size();
  auto polygon = [&](const Polygon& corners) {
    if (corners.size() < 3)
    {
      return;
    }
    SmallList<std::uint32_t, 8> ids;
    for (const Corner& c : corners)
    {
      ids.push_back(vertex(c.X));
    }
    for (size_t i = 1; i + 1 < ids.size(); ++i)
    {
      out.SlabTriangles.insert(out.SlabTriangles.end(), { ids[0], ids[i], ids[i + 1] });
    }
  };

  // The tetrahedron's faces clipped to the bounds.
  for (const auto& face : tet.Face)
  {
    Polygon triangle;
    for (int k = 0; k < 3; ++k)
    {
      triangle.push_back(atVertex(face[k]));
    }
    polygon(clipAll(triangle, -1));
  }
  // The iso-polygons that close it: the cell's section at each bound,
  // clipped to the other field's bounds.
  for (const Bound& bound : bounds)
  {
    const int f = bound.F;
    const double level = bound.Level;
    const double* g = tet.Field[f];
    const double gg = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    const double lo = *std::min_element(tet.S[f], tet.S[f] + 4);
    const double hi = *std::max_element(tet.S[f], tet.S[f] + 4);
    if (!(gg > 0.0) || !(level > lo && level < hi))
    {
      continue; // the slab reaches the cell's boundary on this side
    }
    // The section at the level: 3 or 4 points on the cell's edges.
    Polygon corners;
    for (int v = 0; v < 4; ++v)
    {
      for (int w = v + 1; w < 4; ++w)
      {
        const double dv = tet.S[f][v] - level, dw = tet.S[f][w] - level;
        if ((dv < 0.0 && dw > 0.0) || (dv > 0.0 && dw < 0.0))
        {
          corners.push_back(onEdge(v, w, f, level));
        }
      }
      if (tet.S[f][v] == level)
      {
        corners.push_back(atVertex(v));
      }
    }
    if (corners.size() < 3)
    {
      continue;
    }
    // Counter-clockwise about the outward normal: -g at a lower bound, +g
    // at an upper one.
    Point c = { { 0.0, 0.0, 0.0 } };
    for (const Corner& q : corners)
    {
      for (int k = 0; k < 3; ++k)
      {
        c[k] += q.X[k] / corners.size();
      }
    }
    const double nrm[3] = { g[0] / gg, g[1] / gg, g[2] / gg };
    const double u[3] = { corners[0].X[0] - c[0], corners[0].X[1] - c[1], corners[0].X[2] - c[2] };
    const double w[3] = { nrm[1] * u[2] - nrm[2] * u[1], nrm[2] * u[0] - nrm[0] * u[2],
      nrm[0] * u[1] - nrm[1] * u[0] };
    SmallList<std::pair<double, size_t>, 8> sorted;
    for (size_t i = 0; i < corners.size(); ++i)
    {
      const Point& x = corners[i].X;
      const double r[3] = { x[0] - c[0], x[1] - c[1], x[2] - c[2] };
      sorted.push_back({ std::atan2(r[0] * w[0] + r[1] * w[1] + r[2] * w[2],
                           r[0] * u[0] + r[1] * u[1] + r[2] * u[2]),
        i });
    }
    std::sort(sorted.begin(), sorted.end());
    Polygon ordered;
    for (const auto& e : sorted)
    {
      ordered.push_back(corners[e.second]);
    }
    if (bound.Sign > 0.0)
    {
      std::reverse(ordered.begin(), ordered.end());
    }
    polygon(clipAll(ordered, f));
  }
  if (out.SlabTriangles.size() == firstTriangle)
  {
    return; // the pieces' bounds do not meet inside the cell
  }
  out.SlabFirst.push_back(static_cast<std::uint32_t>(firstTriangle));
  out.SlabRange.push_back({ { piece.A, piece.B, colorPiece ? colorPiece->A : 0.0,
    colorPiece ? colorPiece->B : 0.0 } });
}

//------------------------------------------------------------------------------
std::vector<vtkPiecewiseSlabGeometry::Piece> vtkPiecewiseSlabGeometry::PiecesOf(
  const vtkPiecewiseTransferFunction* m, const double* values)
{
  const double lo = *std::min_element(values, values + 4);
  const double hi = *std::max_element(values, values + 4);
  const int n = m->GetNumberOfBreakpoints();
  std::vector<double> cuts = { lo };
  for (int j = m->Locate(lo) + 1; j < n && m->GetBreakpoint(j) < hi; ++j)
  {
    if (m->GetBreakpoint(j) > lo)
    {
      cuts.push_back(m->GetBreakpoint(j));
    }
  }
  cuts.push_back(hi);
  std::vector<Piece> pieces;
  for (size_t i = 0; i + 1 < std::max<size_t>(2, cuts.size()); ++i)
  {
    const double a = cuts[i], b = cuts[std::min(i + 1, cuts.size() - 1)];
    pieces.push_back({ m, m->Locate(0.5 * (a + b)), a, b, cuts.size() <= 2 });
  }
  return pieces;
}

//------------------------------------------------------------------------------
bool vtkPiecewiseSlabGeometry::IsClear(const Piece& q)
{
  // tau is linear on an interval and not negative: zero at both ends of a
  // range inside it means the range is transparent.
  return q.Model->ValueIn(q.Interval, q.A).Tau == 0.0 &&
    q.Model->ValueIn(q.Interval, q.B).Tau == 0.0;
}

//------------------------------------------------------------------------------
vtkIdType vtkPiecewiseSlabGeometry::CountSlabs(
  const vtkPiecewiseTransferFunction* model, bool split)
{
  if (this->CountedMesh != this->MeshVersion || this->CountedModel != model->GetVersion())
  {
    vtkIdType whole = 0, pieces = 0;
    for (const Tet& tet : this->Tets)
    {
      const std::vector<Piece> p = PiecesOf(model, tet.S[1]);
      const auto drawn = std::count_if(p.begin(), p.end(), [](const Piece& q) { return !IsClear(q); });
      whole += drawn > 0 ? 1 : 0;
      pieces += drawn;
    }
    this->CountedSlabs[0] = whole;
    this->CountedSlabs[1] = pieces;
    this->CountedMesh = this->MeshVersion;
    this->CountedModel = model->GetVersion();
  }
  return this->CountedSlabs[split ? 1 : 0];
}

//------------------------------------------------------------------------------
void vtkPiecewiseSlabGeometry::BuildSlabs(
  const vtkPiecewiseTransferFunction* model, int cut,
  const vtkPiecewiseTransferFunction* colorModel)
{
  this->Vertices.clear();
  this->SlabTriangles.clear();
  this->SlabFirst.clear();
  this->SlabRange.clear();
  this->TetSlabs.assign(1, 0);
  ++this->SlabVersion; // the vertex buffer is stale
  // Runs of cells built in parallel, each into its own buffers with local
  // indices, then joined in cell order: the same buffers, bit for bit, as
  // one serial pass, whatever the number of threads.
  constexpr size_t RunLength = 256;
  const size_t numTets = this->Tets.size();
  std::vector<SlabBuffers> runs((numTets + RunLength - 1) / RunLength);
  vtkSMPTools::For(0, static_cast<vtkIdType>(runs.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType r = begin; r < end; ++r)
    {
      SlabBuffers& out = runs[r];
      const size_t first = static_cast<size_t>(r) * RunLength;
      for (size_t c = first; c < std::min(numTets, first + RunLength); ++c)
      {
        const Tet& tet = this->Tets[c];
        const std::vector<Piece> pieces = PiecesOf(model, tet.S[1]);
        if (!std::all_of(pieces.begin(), pieces.end(), IsClear))
        {
          if (cut != CUT_AT_BREAKPOINTS)
          {
            // The whole cell, unbounded: the kernel integrates across the
            // breakpoints (CUT_NONE), or its fragments walk the intervals
            // from the first to the last (CUT_NONE_WALK).
            this->AppendSlab(tet,
              { model, pieces.front().Interval, -Unbounded, Unbounded, true,
                cut == CUT_NONE_WALK, pieces.back().Interval },
              nullptr, out);
          }
          else
          {
            const std::vector<Piece> colors =
              colorModel ? PiecesOf(colorModel, tet.S[0]) : std::vector<Piece>();
            for (const Piece& piece : pieces)
            {
              if (IsClear(piece))
              {
                continue;
              }
              if (colors.empty())
              {
                this->AppendSlab(tet, piece, nullptr, out);
              }
              for (const Piece& color : colors)
              {
                this->AppendSlab(tet, piece, &color, out);
              }
            }
          }
        }
        out.TetSlabs.push_back(static_cast<std::uint32_t>(out.SlabFirst.size()));
      }
    }
  });
  const size_t vertexFloats = static_cast<size_t>(this->VertexFloats());
  // Sized once: the vertex records are large (160 bytes each), and growing
  // the joined arrays would copy them again.
  size_t sizes[4] = { 0, 0, 0, 0 };
  for (const SlabBuffers& run : runs)
  {
    sizes[0] += run.Vertices.size();
    sizes[1] += run.SlabTriangles.size();
    sizes[2] += run.SlabFirst.size();
    sizes[3] += run.TetSlabs.size();
  }
  this->Vertices.reserve(sizes[0]);
  this->SlabTriangles.reserve(sizes[1]);
  this->SlabFirst.reserve(sizes[2] + 1);
  this->SlabRange.reserve(sizes[2]);
  this->TetSlabs.reserve(sizes[3] + 1);
  for (SlabBuffers& run : runs)
  {
    const auto vertexBase = static_cast<std::uint32_t>(this->Vertices.size() / vertexFloats);
    const auto triangleBase = static_cast<std::uint32_t>(this->SlabTriangles.size());
    const auto slabBase = static_cast<std::uint32_t>(this->SlabFirst.size());
    this->Vertices.insert(this->Vertices.end(), run.Vertices.begin(), run.Vertices.end());
    for (std::uint32_t v : run.SlabTriangles)
    {
      this->SlabTriangles.push_back(vertexBase + v);
    }
    for (std::uint32_t f : run.SlabFirst)
    {
      this->SlabFirst.push_back(triangleBase + f);
    }
    this->SlabRange.insert(this->SlabRange.end(), run.SlabRange.begin(), run.SlabRange.end());
    for (std::uint32_t n : run.TetSlabs)
    {
      this->TetSlabs.push_back(slabBase + n);
    }
    run = SlabBuffers(); // released as the join goes
  }
  this->SlabFirst.push_back(static_cast<std::uint32_t>(this->SlabTriangles.size()));
  // Every vertex is a corner of some triangle: the mesh's scale is theirs.
  this->MeshScale = 0.0;
  for (size_t v = 0; v < this->Vertices.size(); v += vertexFloats)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->MeshScale = std::max(this->MeshScale, std::abs(double(this->Vertices[v + k])));
    }
  }
  this->TrianglePlanes.resize(this->SlabTriangles.size() / 3);
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->TrianglePlanes.size()),
    [this, vertexFloats](vtkIdType begin, vtkIdType end) {
      for (vtkIdType t = begin; t < end; ++t)
      {
        double p[3][3];
        for (int v = 0; v < 3; ++v)
        {
          const float* x = &this->Vertices[this->SlabTriangles[3 * t + v] * vertexFloats];
          for (int k = 0; k < 3; ++k)
          {
            p[v][k] = x[k];
          }
        }
        const double e[2][3] = { { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] },
          { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] } };
        double n[3] = { e[0][1] * e[1][2] - e[0][2] * e[1][1],
          e[0][2] * e[1][0] - e[0][0] * e[1][2], e[0][0] * e[1][1] - e[0][1] * e[1][0] };
        const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (double& c : n)
        {
          c = norm > 0.0 ? c / norm : 0.0; // degenerate: always kept, GL drops it
        }
        const double d = n[0] * p[0][0] + n[1] * p[0][1] + n[2] * p[0][2];
        this->TrianglePlanes[t] = { { n[0], n[1], n[2], d } };
      }
    });
}

//------------------------------------------------------------------------------
bool vtkPiecewiseSlabGeometry::UpdateSlabs(const vtkPiecewiseTransferFunction* model, int cut,
  const vtkPiecewiseTransferFunction* colorModel)
{
  // The slabs are rebuilt when the models (each interval's start, value and
  // slope, as the slabs carry them) or the kernel's need to split change.
  std::vector<float> signature = { static_cast<float>(cut) };
  for (const vtkPiecewiseTransferFunction* m : { model, colorModel })
  {
    for (int j = -1; m && j < m->GetNumberOfBreakpoints(); ++j)
    {
      float value[4], slope[4];
      signature.push_back(static_cast<float>(IntervalOf(m, j, value, slope)));
      signature.insert(signature.end(), value, value + 4);
      signature.insert(signature.end(), slope, slope + 4);
    }
  }
  if (signature == this->SlabSignature)
  {
    return false;
  }
  this->BuildSlabs(model, cut, colorModel);
  this->SlabSignature.swap(signature);
  return true;
}
