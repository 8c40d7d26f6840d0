/**
 * @file    vtkPiecewiseRayTraversal.cxx
 * @brief   Binned test-and-sort, neighbour walk and Fill (vtkPiecewiseRayTraversal.h).
 */
#include "vtkPiecewiseRayTraversal.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkPiecewiseCameraRays.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseTetraMesh.h"
#include "vtkPiecewiseTransferFunction.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace vtkPiecewiseRayTraversal
{
using vtkPiecewiseExactPredicates::CrossedFace;
using vtkPiecewiseExactPredicates::Enters;
using vtkPiecewiseExactPredicates::FaceHitOf;
using vtkPiecewiseExactPredicates::FaceEdges;
using vtkPiecewiseExactPredicates::Faces;
using vtkPiecewiseExactPredicates::FaceSign;
using vtkPiecewiseExactPredicates::IntersectTetra;
using vtkPiecewiseExactPredicates::OrientedEdge;
using vtkPiecewiseExactPredicates::OrientedEdgeSorted;
using vtkPiecewiseExactPredicates::ToFrame;
using vtkPiecewiseExactPredicates::VertexEdges;

//------------------------------------------------------------------------------
namespace
{
// Keep the part of a tetrahedron's crossing (entry and exit hits) in
// [tMin, tMax], if not empty. `shared`: `first` is the last hit stored (a
// walk's chain enters each cell where the last one left it, the same hit
// bit for bit): stored once, so that Fill() interpolates it once.
bool Emit(const FaceHit& first, const FaceHit& second, vtkIdType t, double tMin, double tMax,
  RaySegments& out, bool shared)
{
  const double tIn = first.T, tOut = second.T;
  if (!(tOut > tIn) || !(tOut > tMin) || !(tIn < tMax))
  {
    return false;
  }
  const double a = std::max(tIn, tMin), b = std::min(tOut, tMax);
  if (!(b > a))
  {
    return false;
  }
  // Fields written in place: a Segment built apart and copied is reloaded
  // in 16 bytes from two 8-byte stores, which cannot be forwarded.
  out.Segments.emplace_back();
  Segment& segment = out.Segments.back();
  segment.TIn = a;
  segment.TOut = b;
  segment.Tetra = t;
  segment.Hit = shared ? out.Hits.size() - 1 : out.Hits.size();
  if (!shared)
  {
    out.Hits.push_back(first);
  }
  out.Hits.push_back(second);
  return true;
}

//------------------------------------------------------------------------------
// The step's loops are short and their indices constants once unrolled.
#if defined(__GNUC__) && !defined(__clang__)
#define PIECEWISE_UNROLL _Pragma("GCC unroll 6")
#elif defined(__clang__)
#define PIECEWISE_UNROLL _Pragma("clang loop unroll(full)")
#else
#define PIECEWISE_UNROLL
#endif

// The result of one step: the cell's entry and exit hits in the order
// IntersectTetra() gives them (by T, ties in face order), and the exit face
// (its hit is walk.Exits[walk.Current]).
struct Crossing
{
  const FaceHit* First;
  const FaceHit* Second;
  int ExitFace;
};

//------------------------------------------------------------------------------
// The walk's step through tetrahedron t, entered through local face kin
// (a template argument, so that every face and edge index is a constant):
// the hits with IntersectTetra()'s arithmetic (so the same bits); false if
// the ray does not leave through exactly one other face. Within a chain the
// entry face's vertices, edges and hit are the previous cell's, carried over
// through the mesh's carry code: only the vertex across the face and its
// three edges are new. The mesh's cells list their ids in increasing order,
// so edges and hits take their canonical order without comparing ids
// (comparisons as random as the cells, so mispredicted half the time).
template <int kin>
bool Step(const vtkPiecewiseTetraMesh& mesh, Walk& walk, vtkIdType t, Crossing& crossing)
{
  const vtkIdType* ids = mesh.GetTetra() + 4 * t;
  const double* points = mesh.GetPoints();
  const int current = walk.Current, next = 1 - current;
  const Walk::Cell& prev = walk.Cells[current];
  Walk::Cell& cell = walk.Cells[next];
  double* x = cell.X;
  double* y = cell.Y;
  double* z = cell.Z;
  double* value = cell.Value;
  int* sign = cell.Sign;
  FaceHit& entry = walk.Exits[current];
  // Past a chain's first step the previous cell is its neighbour (Carry).
  if (walk.Steps > 1)
  {
    // Copied, not recomputed: the same arithmetic would give the same bits.
    // An edge keeps its value in canonical (point id) order, which is both
    // cells' local order (their ids increase), so it is copied as it is:
    // the carry's flip bit is never set.
    const std::uint32_t carry = walk.Carry;
    PIECEWISE_UNROLL
    for (int v : Faces[kin])
    {
      const int p = static_cast<int>((carry >> (2 * v)) & 3u);
      x[v] = prev.X[p];
      y[v] = prev.Y[p];
      z[v] = prev.Z[p];
    }
    PIECEWISE_UNROLL
    for (int i = 0; i < 3; ++i)
    {
      const int e = FaceEdges[kin][i];
      const int pe = static_cast<int>((carry >> (8 + 4 * i)) & 7u);
      value[e] = prev.Value[pe];
      sign[e] = prev.Sign[pe];
    }
    ToFrame(walk.Frame, points + 3 * ids[kin], x[kin], y[kin], z[kin]);
    PIECEWISE_UNROLL
    for (int e : VertexEdges[kin])
    {
      OrientedEdgeSorted(e, x, y, value[e], sign[e]);
    }
  }
  else
  {
    PIECEWISE_UNROLL
    for (int k = 0; k < 4; ++k)
    {
      ToFrame(walk.Frame, points + 3 * ids[k], x[k], y[k], z[k]);
    }
    PIECEWISE_UNROLL
    for (int e = 0; e < 6; ++e)
    {
      OrientedEdgeSorted(e, x, y, value[e], sign[e]);
    }
    if (FaceSign(kin, sign) == 0)
    {
      return false;
    }
    FaceHitOf<true>(kin, value, ids, z, entry);
  }
  // Exactly one other face is crossed (with exact signs; be safe).
  int kout = -1;
  PIECEWISE_UNROLL
  for (int k = 0; k < 4; ++k)
  {
    if (k != kin && FaceSign(k, sign) != 0)
    {
      if (kout >= 0)
      {
        return false;
      }
      kout = k;
    }
  }
  if (kout < 0)
  {
    return false;
  }
  FaceHit& exit = walk.Exits[next];
  switch (kout) // a constant face in each case, as kin is
  {
    case 0:
      FaceHitOf<true>(0, value, ids, z, exit);
      break;
    case 1:
      FaceHitOf<true>(1, value, ids, z, exit);
      break;
    case 2:
      FaceHitOf<true>(2, value, ids, z, exit);
      break;
    default:
      FaceHitOf<true>(3, value, ids, z, exit);
      break;
  }
  // As IntersectTetra: in face order, then by T.
  const bool entryFirst = kin < kout ? !(exit.T < entry.T) : entry.T < exit.T;
  crossing.First = entryFirst ? &entry : &exit;
  crossing.Second = entryFirst ? &exit : &entry;
  crossing.ExitFace = kout;
  walk.Current = next; // what the next cell carries over
  return true;
}
} // namespace

//------------------------------------------------------------------------------
// The boundary faces of tetrahedron t that some ray of the camera may cross
// inwards (bit k for face k): the eye (perspective; camera space, the origin)
// or the view direction (parallel, -z) lies on the face's outer side, the
// side away from the opposite vertex. A cull, so conservative: each sign is
// trusted only beyond 1e-12 (4 500 ulp) of a bound on its rounding, which covers the
// camera-space points' own (their absolute error is a few ulp of `reach`,
// the largest dataset coordinate plus the transform's offset) and the
// cross product's (relative to |u| |v|, not to the normal's length: a
// sliver face's normal can be wrong in direction). Everything else counts
// as crossable and the exact entry test (the walk's signs) decides.
namespace
{
unsigned char EntryFaces(const vtkPiecewiseTetraMesh& mesh, const double* cam, double reach,
  bool parallel, vtkIdType t)
{
  auto norm = [](const double* x) { return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]); };
  const vtkIdType* ids = mesh.GetTetra() + 4 * t;
  unsigned char faces = 0;
  for (int k = 0; k < 4; ++k)
  {
    if (mesh.GetNeighbor(t, k) >= 0)
    {
      continue;
    }
    const int(&f)[3] = Faces[k];
    const double* a = cam + 3 * ids[f[0]];
    const double* b = cam + 3 * ids[f[1]];
    const double* c = cam + 3 * ids[f[2]];
    const double* d = cam + 3 * ids[k];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    // The normal's error: of the cross product, and of u and v through the
    // points' error.
    // n . x errs by |dn| |x| + |n| |dx|, with |dn| <= (|u| |v| + reach
    // (|u| + |v|)) and |dx| <= reach in units of the rounding.
    const double nu = norm(u), nv = norm(v);
    const double normalScale = nu * nv + reach * (nu + nv);
    // The opposite vertex's side, and the eye's (or the direction's).
    const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    const double inner = n[0] * w[0] + n[1] * w[1] + n[2] * w[2];
    const double innerScale = normalScale * norm(w) + nu * nv * reach;
    double eye, eyeScale;
    if (parallel)
    {
      eye = n[2]; // the side the ray comes from: +z, against the direction -z
      eyeScale = normalScale;
    }
    else
    {
      eye = -(n[0] * a[0] + n[1] * a[1] + n[2] * a[2]);
      eyeScale = normalScale * norm(a) + nu * nv * reach;
    }
    const double eps = 1e-12; // about 4 500 ulp of each term
    if (!(std::abs(inner) > eps * innerScale) || !(std::abs(eye) > eps * eyeScale) ||
      (inner > 0.0) != (eye > 0.0))
    {
      faces |= static_cast<unsigned char>(1 << k); // near-degenerate, or the eye outside it
    }
  }
  return faces;
}

// The ray's crossing of face k of tetrahedron t, with the arithmetic of
// IntersectTetra() and the walk's Step() (the same bits), when it enters t
// there. A template, as Step() is, so that the face's indices are constants,
// and with the sorted variants (the mesh's ids increase with the local
// index), which give the general ones' bits without comparing ids.
template <int k>
bool EntryHit(const vtkPiecewiseTetraMesh& mesh, const RayFrame& frame, vtkIdType t, FaceHit& hit)
{
  const vtkIdType* ids = mesh.GetTetra() + 4 * t;
  double x[4], y[4], z[4], value[6];
  int sign[6];
  PIECEWISE_UNROLL
  for (int v : Faces[k])
  {
    ToFrame(frame, mesh.GetPoints() + 3 * ids[v], x[v], y[v], z[v]);
  }
  PIECEWISE_UNROLL
  for (int e : FaceEdges[k])
  {
    OrientedEdgeSorted(e, x, y, value[e], sign[e]);
  }
  int common;
  return CrossedFace<true>(k, value, sign, ids, z, hit, common) &&
    Enters(common, mesh.GetOrientation(t));
}

bool EntryHit(const vtkPiecewiseTetraMesh& mesh, const RayFrame& frame, vtkIdType t, int k,
  FaceHit& hit)
{
  switch (k)
  {
    case 0:
      return EntryHit<0>(mesh, frame, t, hit);
    case 1:
      return EntryHit<1>(mesh, frame, t, hit);
    case 2:
      return EntryHit<2>(mesh, frame, t, hit);
    default:
      return EntryHit<3>(mesh, frame, t, hit);
  }
}

//------------------------------------------------------------------------------
// Calls f(tile) for each tile of `ts`-pixel tiles (tilesX a row) that the
// pixel range r (i0, i1, j0, j1) overlaps.
template <typename F>
void ForTiles(const int* r, int ts, int tilesX, F&& f)
{
  for (int ty = r[2] / ts; ty <= r[3] / ts; ++ty)
  {
    for (int tx = r[0] / ts; tx <= r[1] / ts; ++tx)
    {
      f(ty * tilesX + tx);
    }
  }
}

// Items listed per tile: each(put) calls put(tile, item) for every pair, in
// an order that does not change between its two calls (one counts, one
// fills), so that the lists are deterministic. `next` is scratch.
template <typename Item, typename Each>
void ListPerTile(size_t tiles, std::vector<vtkIdType>& start, std::vector<Item>& list,
  std::vector<vtkIdType>& next, Each&& each)
{
  start.assign(tiles + 1, 0);
  each([&](int tile, const Item&) { ++start[tile + 1]; });
  for (size_t k = 1; k < start.size(); ++k)
  {
    start[k] += start[k - 1];
  }
  list.resize(static_cast<size_t>(start.back()));
  next.assign(start.begin(), start.end() - 1);
  each([&](int tile, const Item& item) { list[next[tile]++] = item; });
}
} // namespace

//------------------------------------------------------------------------------
void Bins::Build(const vtkPiecewiseTetraMesh& mesh, const vtkPiecewiseCameraRays& view,
  int tileSize, bool starts, double startZ)
{
  this->TileSize = std::max(1, tileSize);
  const int W = view.W, H = view.H, ts = this->TileSize;
  this->TilesX = (W + ts - 1) / ts;
  this->TilesY = (H + ts - 1) / ts;
  const vtkIdType nt = mesh.GetNumberOfTetrahedra();
  const vtkIdType np = mesh.GetNumberOfPoints();
  const double* points = mesh.GetPoints();
  const vtkIdType* tetra = mesh.GetTetra();

  // Camera-space points, pixel ranges, tiles.
  // Scratch kept from frame to frame (a fresh vector's pages are faulted in
  // and zeroed by the kernel at every frame).
  std::vector<double>& cam = this->CameraPoints;
  cam.resize(3 * static_cast<size_t>(np));
  vtkSMPTools::For(0, np, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      view.ToCamera(points + 3 * i, cam.data() + 3 * i);
    }
  });
  // The camera-space points' rounding is a few ulp of `reach`: the
  // products of the transform's linear part with the dataset coordinates,
  // and its offset (for the start cull's margins).
  double reach = 0.0;
  if (starts)
  {
    double linear = 0.0, offset = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        linear = std::max(linear, std::abs(view.HasModel ? view.ModelToCamera[r][c] : view.R[r][c]));
      }
      offset = std::max(offset, std::abs(view.HasModel ? view.ModelToCamera[r][3] : view.T[r]));
    }
    double coordinate = 0.0;
    for (vtkIdType i = 0; i < 3 * np; ++i)
    {
      coordinate = std::max({ coordinate, std::abs(points[i]), std::abs(cam[i]) });
    }
    reach = 3.0 * linear * coordinate + coordinate + 2.0 * offset;
  }
  this->Ranges.resize(4 * static_cast<size_t>(nt));
  this->StartFlags.assign(starts ? static_cast<size_t>(nt) : 0, 0);
  this->FaceRanges.resize(starts ? 16 * static_cast<size_t>(nt) : 0);
  std::vector<char>& visible = this->Visible;
  visible.resize(nt);
  vtkSMPTools::For(0, nt, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      visible[t] = view.ProjectTetra(cam.data(), tetra + 4 * t, this->Ranges.data() + 4 * t);
      if (visible[t] && starts)
      {
        // A walk starts in a cell the start plane cuts (conservatively) or
        // where a ray enters the mesh: at a boundary face some ray can cross
        // inwards.
        const vtkIdType* ids = tetra + 4 * t;
        double zmin = cam[3 * ids[0] + 2], zmax = zmin, scale = std::abs(zmin);
        for (int k = 1; k < 4; ++k)
        {
          const double z = cam[3 * ids[k] + 2];
          zmin = std::min(zmin, z);
          zmax = std::max(zmax, z);
          scale = std::max(scale, std::abs(z));
        }
        const double eps = 1e-9 * std::max(scale, std::abs(startZ));
        const bool cut = zmin <= startZ + eps && zmax >= startZ - eps;
        unsigned char entries =
          mesh.IsBoundary(t) ? EntryFaces(mesh, cam.data(), reach, view.Parallel, t) : 0;
        // Each entry face's own pixels (rays test only the faces, and only
        // where they may cross them: FaceTileList).
        for (int k = 0; k < 4; ++k)
        {
          if (!(entries & (1 << k)))
          {
            continue;
          }
          const vtkIdType face[3] = { ids[Faces[k][0]], ids[Faces[k][1]], ids[Faces[k][2]] };
          int* r = this->FaceRanges.data() + 16 * t + 4 * k;
          if (!view.ProjectPoints(cam.data(), face, 3, r))
          {
            entries = static_cast<unsigned char>(entries & ~(1 << k));
          }
        }
        this->StartFlags[t] = static_cast<unsigned char>(entries | (cut ? CutByStart : 0));
        visible[t] = this->StartFlags[t] != 0;
      }
    }
  });
  const int tilesX = this->TilesX;
  const size_t tiles = static_cast<size_t>(tilesX) * this->TilesY;
  // forEntryFaceTiles calls f(tile, t, k, range) for each tile of each
  // entry face k of the cells the start plane does not cut (with `starts`),
  // forCellTiles f(tile, t) for each tile of each other listed cell; both in
  // cell (and face) order.
  auto forEntryFaceTiles = [&](auto&& f) {
    for (vtkIdType t = 0; t < nt; ++t)
    {
      const unsigned char flags = starts ? this->StartFlags[t] : 0;
      if (!visible[t] || !starts || (flags & CutByStart))
      {
        continue;
      }
      for (int k = 0; k < 4; ++k)
      {
        if (flags & (1 << k))
        {
          const int* r = this->FaceRanges.data() + 16 * t + 4 * k;
          ForTiles(r, ts, tilesX, [&](int tile) { f(tile, t, k, r); });
        }
      }
    }
  };
  auto forCellTiles = [&](auto&& f) {
    for (vtkIdType t = 0; t < nt; ++t)
    {
      if (visible[t] && (!starts || (this->StartFlags[t] & CutByStart)))
      {
        ForTiles(this->Ranges.data() + 4 * t, ts, tilesX, [&](int tile) { f(tile, t); });
      }
    }
  };
  // With `starts`, the entry faces of the cells not cut are listed as faces
  // and those cells leave the cell lists, which keep the cut ones.
  ListPerTile(tiles, this->FaceTileStart, this->FaceTileList, this->Fill, [&](auto&& put) {
    forEntryFaceTiles([&](int tile, vtkIdType t, int k, const int* r) {
      put(tile, StartFace{ { r[0], r[1], r[2], r[3] }, t, k });
    });
  });
  ListPerTile(tiles, this->TileStart, this->TileList, this->Fill,
    [&](auto&& put) { forCellTiles([&](int tile, vtkIdType t) { put(tile, t); }); });
}

//------------------------------------------------------------------------------
void RaySegments::Sort()
{
  std::sort(this->Segments.begin(), this->Segments.end());
}

//------------------------------------------------------------------------------
bool AddSegment(const vtkPiecewiseTetraMesh& mesh, const RayFrame& ray, vtkIdType t,
  double tMin, double tMax, RaySegments& out)
{
  FaceHit hits[2];
  if (!IntersectTetra(ray, mesh.GetPoints(), mesh.GetTetra() + 4 * t, hits))
  {
    return false;
  }
  return Emit(hits[0], hits[1], t, tMin, tMax, out, false);
}

//------------------------------------------------------------------------------
bool InFrontOf(const vtkPiecewiseTetraMesh& mesh, const vtkPiecewiseCameraRays& view,
  double startZ)
{
  const double* points = mesh.GetPoints();
  for (vtkIdType k = 0, n = mesh.GetNumberOfPoints(); k < n; ++k)
  {
    double c[3];
    view.ToCamera(points + 3 * k, c);
    if (!(c[2] < startZ))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void StartWalk(const vtkPiecewiseTetraMesh& mesh, const vtkPiecewiseCameraRays& view,
  const Bins& bins, int i, int j, double tStart, double tMin, double tMax, Walk& walk)
{
  walk.Starts.clear();
  walk.NextStart = 0;
  walk.Tetra = -1;
  walk.Face = -1;
  walk.Steps = 0;
  walk.TMin = tMin;
  walk.TMax = tMax;
  if (!(tMax > tMin) || i < 0 || j < 0 || i >= view.W || j >= view.H || bins.TilesX == 0)
  {
    return;
  }
  const int tile = (j / bins.TileSize) * bins.TilesX + i / bins.TileSize;
  const vtkIdType* begin = bins.Begin(tile);
  const vtkIdType* end = bins.End(tile);
  const Bins::StartFace* face = bins.FaceTileList.data() + bins.FaceTileStart[tile];
  const Bins::StartFace* lastFace = bins.FaceTileList.data() + bins.FaceTileStart[tile + 1];
  if (begin == end && face == lastFace)
  {
    return;
  }
  double o[3], d[3];
  view.Ray(i, j, o, d);
  walk.Frame.Set(o, d);
  // Entries through boundary faces: only the faces.
  for (; face != lastFace; ++face)
  {
    FaceHit hit;
    if (Bins::InRange(face->Range, i, j) &&
      EntryHit(mesh, walk.Frame, face->Tetra, face->Face, hit) && hit.T >= tStart &&
      hit.T < tMax)
    {
      walk.Starts.push_back(Walk::Start{ hit.T, face->Tetra, face->Face });
    }
  }
  // The cells the start plane cuts: the whole cell.
  FaceHit hits[2];
  int faces[2], signs[2];
  for (const vtkIdType* it = begin; it != end; ++it)
  {
    const vtkIdType t = *it;
    if (!bins.Covers(t, i, j))
    {
      continue;
    }
    if (!IntersectTetra(walk.Frame, mesh.GetPoints(), mesh.GetTetra() + 4 * t, hits, faces, signs))
    {
      continue;
    }
    if (hits[0].T < tStart && tStart <= hits[1].T)
    {
      // The ray starts inside: its chain starts here.
      walk.Starts.push_back(Walk::Start{ tStart, t, faces[0] });
      continue;
    }
    for (int h = 0; h < 2; ++h)
    {
      if (mesh.GetNeighbor(t, faces[h]) < 0 && Enters(signs[h], mesh.GetOrientation(t)) &&
        hits[h].T >= tStart && hits[h].T < tMax)
      {
        walk.Starts.push_back(Walk::Start{ hits[h].T, t, faces[h] });
      }
    }
  }
  std::sort(walk.Starts.begin(), walk.Starts.end());
}

//------------------------------------------------------------------------------
int WalkSegments(const vtkPiecewiseTetraMesh& mesh, Walk& walk, int count, RaySegments& out)
{
  out.Clear();
  int n = 0;
  // Consistent meshes cannot loop; inconsistent ones (duplicated cells) are
  // cut off after as many steps as there are cells.
  const vtkIdType maxSteps = mesh.GetNumberOfTetrahedra() + 1;
  const FaceHit* last = nullptr; // the hit this batch stored last (in walk.Exits)
  while (n < count)
  {
    if (walk.Tetra < 0)
    {
      if (walk.NextStart >= walk.Starts.size())
      {
        break;
      }
      const Walk::Start& s = walk.Starts[walk.NextStart++];
      walk.Tetra = s.Tetra;
      walk.Face = s.Face;
      walk.Steps = 0; // a new chain: nothing carried
    }
    const vtkIdType t = walk.Tetra;
    Crossing c;
    bool crossed = ++walk.Steps <= maxSteps;
    if (crossed)
    {
      switch (walk.Face)
      {
        case 0:
          crossed = Step<0>(mesh, walk, t, c);
          break;
        case 1:
          crossed = Step<1>(mesh, walk, t, c);
          break;
        case 2:
          crossed = Step<2>(mesh, walk, t, c);
          break;
        default:
          crossed = Step<3>(mesh, walk, t, c);
          break;
      }
    }
    if (!crossed)
    {
      walk.Tetra = -1; // not entered where expected (inconsistent mesh)
      continue;
    }
    // A carried step enters through the last step's exit hit (walk.Exits),
    // which that step stored last unless its crossing was reversed.
    const bool shared = walk.Steps > 1 && c.First == last;
    if (walk.Skip && walk.Skip[t])
    {
      last = nullptr; // the next segment stores its entry hit itself
    }
    else if (Emit(*c.First, *c.Second, t, walk.TMin, walk.TMax, out, shared))
    {
      last = c.Second;
      ++n;
    }
    else
    {
      last = nullptr;
    }
    const vtkIdType next = mesh.GetNeighbor(t, c.ExitFace);
    if (next < 0 || !(walk.Exits[walk.Current].T < walk.TMax))
    {
      walk.Tetra = -1;
      continue;
    }
    walk.Tetra = next / 4;
    walk.Face = static_cast<int>(next % 4);
    walk.Carry = mesh.GetNeighborCarry(t, c.ExitFace);
  }
  return n;
}

//------------------------------------------------------------------------------
vtkIdType ClearCells(const vtkPiecewiseTetraMesh& mesh, const Scalars& scalars,
  const vtkPiecewiseRayIntegrator& integrator, std::vector<unsigned char>& clear)
{
  const vtkIdType nt = mesh.GetNumberOfTetrahedra();
  clear.clear();
  if (scalars.NComp != 1 || !scalars.Values || nt == 0)
  {
    return 0;
  }
  clear.assign(static_cast<size_t>(nt), 0);
  const double* v = scalars.Values;
  const vtkIdType* tetra = mesh.GetTetra();
  const vtkIdType* cell = mesh.GetTetraCell();
  std::atomic<vtkIdType> count(0);
  vtkSMPTools::For(0, nt, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType n = 0;
    for (vtkIdType t = begin; t < end; ++t)
    {
      double lo, hi;
      if (scalars.Cells)
      {
        lo = hi = v[cell[t]];
      }
      else
      {
        const vtkIdType* p = tetra + 4 * t;
        const double a = v[p[0]], b = v[p[1]], c = v[p[2]], d = v[p[3]];
        // Infinite or NaN scalars are Integrate()'s to sanitize or report
        // (std::min and std::max could drop a NaN: tested first).
        if (!(std::abs(a) <= DBL_MAX && std::abs(b) <= DBL_MAX && std::abs(c) <= DBL_MAX &&
              std::abs(d) <= DBL_MAX))
        {
          continue;
        }
        lo = std::min(std::min(a, b), std::min(c, d));
        hi = std::max(std::max(a, b), std::max(c, d));
      }
      if (!(std::abs(lo) <= DBL_MAX))
      {
        continue; // a cell's infinite or NaN scalar
      }
      const double margin = std::ldexp(std::max(std::abs(lo), std::abs(hi)), -40);
      if (integrator.IsClear(lo - margin, hi + margin))
      {
        clear[t] = 1;
        ++n;
      }
    }
    count += n;
  });
  if (count == 0)
  {
    clear.clear();
  }
  return count;
}

//------------------------------------------------------------------------------
bool ClearCellCache::Key::operator==(const Key& o) const
{
  return this->Build == o.Build && this->Array == o.Array && this->ArrayTime == o.ArrayTime &&
    this->Cells == o.Cells && this->Integrator == o.Integrator &&
    this->IntegratorTime == o.IntegratorTime && this->Model == o.Model;
}

//------------------------------------------------------------------------------
const unsigned char* ClearCellCache::Get(const vtkPiecewiseTetraMesh& mesh,
  const Scalars& scalars, vtkDataArray* array, vtkPiecewiseRayIntegrator& integrator)
{
  const vtkPiecewiseTransferFunction* model = integrator.GetTransferFunctionModel(0);
  Key key;
  key.Build = mesh.GetNumberOfTetrahedralizations();
  key.Array = array;
  key.ArrayTime = array ? array->GetMTime() : 0;
  key.Cells = scalars.Cells;
  key.Integrator = &integrator;
  key.IntegratorTime = integrator.GetMTime();
  key.Model = model ? model->GetVersion() : 0;
  if (!(key == this->For))
  {
    Scalars source = scalars;
    std::vector<double> values;
    if (!source.Values && array)
    {
      ToDoubles(array, values);
      source.Values = values.data();
    }
    ClearCells(mesh, source, integrator, this->Clear);
    this->For = key;
  }
  return this->Clear.empty() ? nullptr : this->Clear.data();
}

//------------------------------------------------------------------------------
void ToDoubles(vtkDataArray* array, std::vector<double>& values)
{
  const int ncomp = array->GetNumberOfComponents();
  const vtkIdType ntuples = array->GetNumberOfTuples();
  values.resize(static_cast<size_t>(ntuples) * ncomp);
  vtkSMPTools::For(0, ntuples, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      for (int c = 0; c < ncomp; ++c)
      {
        values[i * ncomp + c] = array->GetComponent(i, c);
      }
    }
  });
}

//------------------------------------------------------------------------------
void Fill(const vtkPiecewiseTetraMesh& mesh, const RaySegments& ray, std::size_t first,
  int count, const Scalars& scalars, vtkDoubleArray* lengths, vtkDataArray* nearValues,
  vtkDataArray* farValues, vtkIdList* cells)
{
  const Segment* segments = ray.Segments.data() + first;
  const vtkIdType* tetraCell = mesh.GetTetraCell();
  // The arrays are reused batch after batch, mostly at the same size:
  // resized only when it changes (VTK's resize is ~80 instructions a call).
  auto setTuples = [count](vtkDataArray* a) {
    if (a->GetMaxId() + 1 != static_cast<vtkIdType>(count) * a->GetNumberOfComponents())
    {
      a->SetNumberOfTuples(count);
    }
  };
  if (lengths)
  {
    setTuples(lengths);
    double* l = lengths->GetPointer(0);
    for (int k = 0; k < count; ++k)
    {
      l[k] = segments[k].TOut - segments[k].TIn;
    }
  }
  if (cells)
  {
    cells->SetNumberOfIds(count);
    for (int k = 0; k < count; ++k)
    {
      cells->SetId(k, tetraCell[segments[k].Tetra]);
    }
  }
  if (!nearValues && !farValues)
  {
    return;
  }
  const int ncomp = scalars.NComp;
  if (!scalars.Values)
  {
    return;
  }
  // Fast paths for the usual double and float arrays.
  double* nearD = nullptr;
  double* farD = nullptr;
  float* nearF = nullptr;
  float* farF = nullptr;
  for (vtkDataArray* a : { nearValues, farValues })
  {
    if (a)
    {
      if (a->GetNumberOfComponents() != ncomp)
      {
        a->SetNumberOfComponents(ncomp);
      }
      setTuples(a);
    }
  }
  if (vtkDoubleArray* a = vtkDoubleArray::FastDownCast(nearValues))
  {
    nearD = a->GetPointer(0);
  }
  else if (vtkFloatArray* b = vtkFloatArray::FastDownCast(nearValues))
  {
    nearF = b->GetPointer(0);
  }
  if (vtkDoubleArray* a = vtkDoubleArray::FastDownCast(farValues))
  {
    farD = a->GetPointer(0);
  }
  else if (vtkFloatArray* b = vtkFloatArray::FastDownCast(farValues))
  {
    farF = b->GetPointer(0);
  }
  auto put = [&](vtkDataArray* a, double* d, float* f, int k, int c, double v) {
    if (d)
    {
      d[k * ncomp + c] = v;
    }
    else if (f)
    {
      f[k * ncomp + c] = static_cast<float>(v);
    }
    else if (a)
    {
      a->SetComponent(k, c, scalars.Round ? std::floor(v + 0.5) : v);
    }
  };
  const double* vals = scalars.Values;
  auto at = [vals, ncomp](const FaceHit& h, int c) {
    return ((h.W[0] * vals[h.V[0] * ncomp + c] + h.W[1] * vals[h.V[1] * ncomp + c]) +
             h.W[2] * vals[h.V[2] * ncomp + c]) /
      h.Sum;
  };
  // A clipped end: the field is linear along the ray, sn at t0, sf at t1.
  auto clip = [](const Segment& seg, double t0, double t1, double& sn, double& sf) {
    const double n0 = sn;
    if (seg.TIn > t0)
    {
      const double u = (seg.TIn - t0) / (t1 - t0);
      sn += u * (sf - sn);
    }
    if (seg.TOut < t1)
    {
      const double u = (seg.TOut - t0) / (t1 - t0);
      sf = n0 + u * (sf - n0);
    }
  };
  // The usual case: one point scalar into doubles or floats. A hit shared
  // with the previous segment (a walk's chain) is interpolated once.
  auto fast = [&](auto* nearP, auto* farP) {
    using T = typename std::remove_pointer<decltype(nearP)>::type;
    std::size_t lastHit = ~std::size_t(0);
    double lastScalar = 0.0;
    for (int k = 0; k < count; ++k)
    {
      const Segment& seg = segments[k];
      const FaceHit& hn = ray.Hits[seg.Hit];
      const FaceHit& hf = ray.Hits[seg.Hit + 1];
      const double t0 = hn.T, t1 = hf.T;
      double sn = seg.Hit == lastHit ? lastScalar : at(hn, 0);
      double sf = at(hf, 0);
      lastHit = seg.Hit + 1;
      lastScalar = sf;
      clip(seg, t0, t1, sn, sf);
      nearP[k] = static_cast<T>(sn);
      farP[k] = static_cast<T>(sf);
    }
  };
  if (ncomp == 1 && !scalars.Cells && nearD && farD)
  {
    fast(nearD, farD);
    return;
  }
  if (ncomp == 1 && !scalars.Cells && nearF && farF)
  {
    fast(nearF, farF);
    return;
  }
  for (int k = 0; k < count; ++k)
  {
    const Segment& seg = segments[k];
    const FaceHit& hn = ray.Hits[seg.Hit];
    const FaceHit& hf = ray.Hits[seg.Hit + 1];
    const double t0 = hn.T, t1 = hf.T;
    for (int c = 0; c < ncomp; ++c)
    {
      double sn, sf;
      if (scalars.Cells)
      {
        sn = sf = vals[tetraCell[seg.Tetra] * ncomp + c];
      }
      else
      {
        sn = at(hn, c);
        sf = at(hf, c);
        clip(seg, t0, t1, sn, sf);
      }
      put(nearValues, nearD, nearF, k, c, sn);
      put(farValues, farD, farF, k, c, sf);
    }
  }
}
} // namespace vtkPiecewiseRayTraversal
