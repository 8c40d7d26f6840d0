// The walk against the binned test and sort (vtkPiecewiseRayTraversal,
// private): for every pixel of views from all sides, perspective and
// parallel, of the generated mesh placed near the origin and 10^5 away
// from it, the walk's segments (which start only at the boundary faces the
// start bins keep, tested face by face) must be the binned path's segments
// (every cell whose box covers the pixel, tested whole, then sorted), the
// same cells with the same bits, and each cell must start at the hit the
// last one left through. A boundary face culled wrongly, or an entry test that differs
// from the cell test, loses or changes a chain. Fill() must give both
// paths' segments the same scalars, bit for bit, though a walk's chain
// stores each hit it shares once.
#include "PiecewiseTestSupport.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPiecewiseCameraRays.h"
#include "vtkPiecewiseRayTraversal.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPiecewiseTetraMesh.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace
{
namespace Traversal = vtkPiecewiseRayTraversal;
using PiecewiseTest::Check;

// Segments of every pixel by the walk and by the binned path: the pixels
// where they differ add to `mismatches`, consecutive segments of the walk
// that share no hit to `broken`, those that share the start to `reversed`;
// `culled` counts the boundary cells the start bins leave out.
struct Filled
{
  vtkIdType Tetra;
  double TIn, TOut, Near, Far;
  bool operator<(const Filled& o) const
  {
    return this->TIn != o.TIn ? this->TIn < o.TIn
                              : (this->TOut != o.TOut ? this->TOut < o.TOut : this->Tetra < o.Tetra);
  }
};

// The segments [0, n) of `ray` with their scalars from Fill(), appended.
void AppendFilled(const vtkPiecewiseTetraMesh& mesh, const Traversal::RaySegments& ray, int n,
  const Traversal::Scalars& scalars, std::vector<Filled>& out)
{
  vtkNew<vtkDoubleArray> nearValues, farValues;
  Traversal::Fill(mesh, ray, 0, n, scalars, nullptr, nearValues, farValues, nullptr);
  for (int k = 0; k < n; ++k)
  {
    const Traversal::Segment& s = ray.Segments[k];
    out.push_back({ s.Tetra, s.TIn, s.TOut, nearValues->GetValue(k), farValues->GetValue(k) });
  }
}

void ComparePaths(const vtkPiecewiseTetraMesh& mesh, const vtkPiecewiseCameraRays& view,
  const Traversal::Scalars& scalars, long long& segments, long long& mismatches,
  long long& broken, long long& reversed, long long& culled, long long& fillMismatches,
  long long& sharedHits)
{
  constexpr double tMax = std::numeric_limits<double>::infinity();
  Traversal::Bins starts, all;
  starts.Build(mesh, view, Traversal::DefaultTileSize, true, 0.0);
  all.Build(mesh, view, Traversal::DefaultTileSize, false, 0.0);
  // The cull is active: boundary cells whose faces all face away are not
  // start candidates.
  for (vtkIdType t = 0; t < mesh.GetNumberOfTetrahedra(); ++t)
  {
    culled += mesh.IsBoundary(t) && starts.StartFlags[t] == 0 ? 1 : 0;
  }
  Traversal::Walk walk;
  Traversal::RaySegments walked, binned;
  for (int j = 0; j < view.H; ++j)
  {
    for (int i = 0; i < view.W; ++i)
    {
      Traversal::StartWalk(mesh, view, starts, i, j, 0.0, 0.0, tMax, walk);
      Traversal::RaySegments chain;
      walked.Clear();
      std::vector<Filled> walkedFill, binnedFill;
      int n = 0;
      while ((n = Traversal::WalkSegments(mesh, walk, 64, chain)) > 0)
      {
        walked.Segments.insert(walked.Segments.end(), chain.Segments.begin(), chain.Segments.end());
        AppendFilled(mesh, chain, n, scalars, walkedFill);
        sharedHits += 2 * n - static_cast<long long>(chain.Hits.size());
      }
      binned.Clear();
      const int tile = (j / all.TileSize) * all.TilesX + i / all.TileSize;
      double o[3], d[3];
      view.Ray(i, j, o, d);
      Traversal::RayFrame frame;
      frame.Set(o, d);
      for (const vtkIdType* it = all.Begin(tile); it != all.End(tile); ++it)
      {
        if (all.Covers(*it, i, j))
        {
          Traversal::AddSegment(mesh, frame, *it, 0.0, tMax, binned);
        }
      }
      binned.Sort();
      // The convex mesh is one chain: each cell starts at the hit the last
      // one left through, bit for bit. That hit is an end of both segments:
      // normally the last one's TOut and this one's TIn, but either may be
      // reversed where a cell's exit T came out below its entry T (a
      // crossing a few ulp long near a vertex or edge, where a hit's T is
      // ill-conditioned: its segment is then [exit, entry]).
      for (size_t k = 1; k < walked.Segments.size(); ++k)
      {
        const Traversal::Segment& a = walked.Segments[k - 1];
        const Traversal::Segment& b = walked.Segments[k];
        const bool shared = b.TIn == a.TOut || b.TIn == a.TIn || b.TOut == a.TOut ||
          b.TOut == a.TIn;
        broken += shared ? 0 : 1;
        reversed += b.TIn == a.TOut ? 0 : 1;
      }
      // The same segments. Their order may differ where segments a few ulp
      // long tie in (TIn, TOut) near a vertex: the sort breaks the tie by
      // cell id, the walk keeps the order the ray crosses them.
      std::vector<Traversal::Segment> sorted = walked.Segments;
      std::sort(sorted.begin(), sorted.end());
      bool same = sorted.size() == binned.Segments.size();
      for (size_t k = 0; same && k < sorted.size(); ++k)
      {
        const Traversal::Segment& a = sorted[k];
        const Traversal::Segment& b = binned.Segments[k];
        same = a.Tetra == b.Tetra && a.TIn == b.TIn && a.TOut == b.TOut;
      }
      segments += static_cast<long long>(binned.Segments.size());
      mismatches += same ? 0 : 1;
      AppendFilled(mesh, binned, static_cast<int>(binned.Segments.size()), scalars, binnedFill);
      std::sort(walkedFill.begin(), walkedFill.end());
      bool sameFill = walkedFill.size() == binnedFill.size();
      for (size_t k = 0; sameFill && k < walkedFill.size(); ++k)
      {
        sameFill = walkedFill[k].Near == binnedFill[k].Near && walkedFill[k].Far == binnedFill[k].Far;
      }
      fillMismatches += same && !sameFill ? 1 : 0;
    }
  }
}
} // namespace

int TestPiecewiseRayTraversal(int, char*[])
{
  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(5);
  for (double offset : { 0.0, 1e5 })
  {
    vtkNew<vtkTransform> shift;
    shift->Translate(offset, -0.5 * offset, 0.25 * offset);
    vtkNew<vtkTransformFilter> move;
    move->SetInputConnection(scene->GetOutputPort());
    move->SetTransform(shift);
    move->Update();
    // The scene lists each cell's ids in increasing order, which the walk
    // relies on: the mesh must put them in that order itself, so every cell
    // here gets one of the 24 orders.
    vtkNew<vtkUnstructuredGrid> grid;
    grid->DeepCopy(move->GetOutput());
    for (vtkIdType cell = 0; cell < grid->GetNumberOfCells(); ++cell)
    {
      vtkNew<vtkIdList> cellIds;
      grid->GetCellPoints(cell, cellIds);
      vtkIdType* ids = cellIds->GetPointer(0);
      std::sort(ids, ids + 4);
      for (vtkIdType r = 0; r < cell % 24; ++r)
      {
        std::next_permutation(ids, ids + 4);
      }
      grid->ReplaceCell(cell, 4, ids);
    }
    vtkPiecewiseTetraMesh mesh;
    Check(mesh.Update(grid), "the mesh is prepared");
    bool increasing = mesh.GetNumberOfTetrahedra() == grid->GetNumberOfCells();
    for (vtkIdType t = 0; t < mesh.GetNumberOfTetrahedra(); ++t)
    {
      const vtkIdType* ids = mesh.GetTetra() + 4 * t;
      increasing = increasing && ids[0] < ids[1] && ids[1] < ids[2] && ids[2] < ids[3];
      for (int k = 0; k < 4; ++k)
      {
        // No shared edge numbered the other way round (the carry's flip bits).
        increasing = increasing && (mesh.GetNeighborCarry(t, k) & 0x88800u) == 0;
      }
    }
    Check(increasing,
      "the mesh lists every cell's ids in increasing order, and neighbours number "
      "shared edges alike");
    std::vector<double> values;
    Traversal::ToDoubles(grid->GetPointData()->GetScalars(), values);
    Traversal::Scalars scalars;
    scalars.Values = values.data();
    const double c[3] = { offset, -0.5 * offset, 0.25 * offset };
    for (int parallel = 0; parallel < 2; ++parallel)
    {
      long long segments = 0, mismatches = 0, broken = 0, reversed = 0, culled = 0;
      long long fillMismatches = 0, sharedHits = 0;
      int views = 0;
      // Directions over the sphere, and ones along the grid's axes and
      // diagonals, where boundary faces are seen edge-on.
      for (int v = 0; v < 14; ++v)
      {
        double dir[3];
        if (v < 6)
        {
          dir[0] = v == 0 ? 1 : (v == 1 ? -1 : 0);
          dir[1] = v == 2 ? 1 : (v == 3 ? -1 : 0);
          dir[2] = v == 4 ? 1 : (v == 5 ? -1 : 0);
        }
        else
        {
          const double a = 2.4 * v, z = -0.9 + 1.8 * (v - 6) / 7.0;
          dir[0] = std::sqrt(1 - z * z) * std::cos(a);
          dir[1] = std::sqrt(1 - z * z) * std::sin(a);
          dir[2] = z;
        }
        vtkNew<vtkCamera> camera;
        camera->SetFocalPoint(c);
        camera->SetPosition(c[0] + 4 * dir[0], c[1] + 4 * dir[1], c[2] + 4 * dir[2]);
        camera->SetViewUp(std::abs(dir[2]) > 0.9 ? 1 : 0, 0, std::abs(dir[2]) > 0.9 ? 0 : 1);
        camera->SetParallelProjection(parallel);
        camera->SetParallelScale(1.2);
        camera->SetViewAngle(35);
        vtkPiecewiseCameraRays view;
        if (!view.Set(camera, 40, 32, 40.0 / 32.0))
        {
          continue;
        }
        Check(Traversal::InFrontOf(mesh, view, 0.0), "the mesh is in front of the eye");
        ComparePaths(mesh, view, scalars, segments, mismatches, broken, reversed, culled,
          fillMismatches, sharedHits);
        ++views;
      }
      std::cout << "offset " << offset << (parallel ? ", parallel" : ", perspective") << ": "
                << views << " views, " << segments << " segments, " << mismatches
                << " pixels where the walk differs, " << broken << " breaks, " << reversed
                << " reversed crossings, " << culled << " boundary cells culled, "
                << sharedHits << " hits shared, " << fillMismatches
                << " pixels where Fill() differs\n";
      Check(views == 14 && segments > 0, "every view cast");
      Check(mismatches == 0, "the walk gives the binned path's segments, bit for bit");
      Check(broken == 0, "each cell of the walk starts at the hit the last one left through");
      Check(culled > 0, "the start cull leaves out boundary cells that face away");
      Check(fillMismatches == 0, "Fill() gives the walk the binned path's scalars, bit for bit");
      Check(sharedHits > segments / 2, "a walk's chain stores a shared hit once");
    }
  }
  return PiecewiseTest::Result();
}
