/**
 * @file    vtkPiecewiseImageCaster.cxx
 * @brief   The tile loop of a whole image (vtkPiecewiseImageCaster.h).
 */
#include "vtkPiecewiseImageCaster.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkPiecewiseCameraRays.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseTetraMesh.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"

#include <algorithm>
#include <limits>

namespace
{
namespace Traversal = vtkPiecewiseRayTraversal;
// Segments per Integrate() call: the binned path's, as in VTK's
// unstructured-grid mappers.
constexpr int BatchSize = 32;
// Pixels per side of a tile: the bins' tiles.
constexpr int TileSize = Traversal::DefaultTileSize;
} // namespace

//------------------------------------------------------------------------------
vtkIdType vtkPiecewiseImageCaster::Cast(const vtkPiecewiseTetraMesh& mesh,
  const vtkPiecewiseCameraRays& view, const vtkPiecewiseRayTraversal::Scalars& scalars,
  int scalarType, vtkUnstructuredGridVolumeRayIntegrator* integrator, const unsigned char* skip,
  float* image, Traversal::Bins& bins)
{
  const int ncomp = scalars.NComp;
  const int W = view.W, H = view.H;
  const bool walk = Traversal::InFrontOf(mesh, view, 0.0);
  bins.Build(mesh, view, TileSize, walk, 0.0);
  const int tilesX = bins.TilesX, tilesY = bins.TilesY;

  constexpr int TilePixels = TileSize * TileSize;
  struct Scratch
  {
    Traversal::RaySegments Rays[TilePixels];
    Traversal::RayFrame Frames[TilePixels];
    Traversal::Walk Walk;
    vtkSmartPointer<vtkDoubleArray> Lengths;
    vtkSmartPointer<vtkDataArray> Near;
    vtkSmartPointer<vtkDataArray> Far;
    vtkIdType Count = 0;
  };
  vtkSMPThreadLocal<Scratch> scratch;
  constexpr double tMax = std::numeric_limits<double>::infinity();
  // Where Integrate() would add nothing more, no more segments are found:
  // Piecewise's integrators say where (the adaptive one's tolerance drops
  // the tail); VTK's add nothing once the float alpha is 1.
  vtkPiecewiseRayIntegrator* piecewise = vtkPiecewiseRayIntegrator::SafeDownCast(integrator);
  const double stopAlpha = piecewise ? piecewise->GetStopAlpha() : 1.0;

  vtkSMPTools::For(
    0, static_cast<vtkIdType>(tilesX) * tilesY, 1, [&](vtkIdType tileBegin, vtkIdType tileEnd) {
      Scratch& s = scratch.Local();
      s.Walk.Skip = skip;
      if (!s.Lengths)
      {
        s.Lengths = vtkSmartPointer<vtkDoubleArray>::New();
        s.Lengths->SetNumberOfTuples(BatchSize);
        s.Near = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(scalarType));
        s.Far = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(scalarType));
        for (vtkDataArray* a : { s.Near.Get(), s.Far.Get() })
        {
          a->SetNumberOfComponents(ncomp);
          a->SetNumberOfTuples(BatchSize);
        }
      }
      // Integrate segments [first, first + count) of `ray` into `color`.
      auto integrate = [&](const Traversal::RaySegments& ray, size_t first, int count,
                         float color[4]) {
        Traversal::Fill(mesh, ray, first, count, scalars, s.Lengths, s.Near, s.Far, nullptr);
        integrator->Integrate(s.Lengths, s.Near, s.Far, color);
        s.Count += count;
      };
      for (vtkIdType tile = tileBegin; tile < tileEnd; ++tile)
      {
        const int i0 = static_cast<int>(tile % tilesX) * TileSize;
        const int j0 = static_cast<int>(tile / tilesX) * TileSize;
        const int i1 = std::min(W, i0 + TileSize) - 1, j1 = std::min(H, j0 + TileSize) - 1;
        if (!walk)
        {
          // Each listed cell is loaded once for the up to TileSize^2 rays of
          // the tile that its pixel range covers.
          for (int j = j0; j <= j1; ++j)
          {
            for (int i = i0; i <= i1; ++i)
            {
              const int p = (j - j0) * TileSize + (i - i0);
              double o[3], d[3];
              view.Ray(i, j, o, d);
              s.Frames[p].Set(o, d);
              s.Rays[p].Clear();
            }
          }
          for (const vtkIdType* it = bins.Begin(static_cast<int>(tile));
               it != bins.End(static_cast<int>(tile)); ++it)
          {
            const vtkIdType t = *it;
            if (skip && skip[t])
            {
              continue;
            }
            const int* r = bins.Ranges.data() + 4 * t;
            const int ja = std::max(j0, r[2]), jb = std::min(j1, r[3]);
            const int ia = std::max(i0, r[0]), ib = std::min(i1, r[1]);
            for (int j = ja; j <= jb; ++j)
            {
              for (int i = ia; i <= ib; ++i)
              {
                const int p = (j - j0) * TileSize + (i - i0);
                Traversal::AddSegment(mesh, s.Frames[p], t, 0.0, tMax, s.Rays[p]);
              }
            }
          }
        }
        for (int j = j0; j <= j1; ++j)
        {
          for (int i = i0; i <= i1; ++i)
          {
            float color[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
            // Past the stop alpha nothing behind can show: stop handing
            // segments over (the test Integrate() makes on entry).
            if (walk)
            {
              Traversal::RaySegments& ray = s.Rays[0];
              Traversal::StartWalk(mesh, view, bins, i, j, 0.0, 0.0, tMax, s.Walk);
              int count = 0;
              for (int batch = Traversal::FirstWalkBatch;
                   static_cast<double>(color[3]) < stopAlpha &&
                   (count = Traversal::WalkSegments(mesh, s.Walk, batch, ray)) > 0;
                   batch = Traversal::NextWalkBatch(batch))
              {
                integrate(ray, 0, count, color);
              }
            }
            else
            {
              Traversal::RaySegments& ray = s.Rays[(j - j0) * TileSize + (i - i0)];
              ray.Sort();
              const size_t n = ray.Segments.size();
              for (size_t b = 0; b < n && static_cast<double>(color[3]) < stopAlpha;
                   b += BatchSize)
              {
                integrate(ray, b, static_cast<int>(std::min<size_t>(BatchSize, n - b)), color);
              }
            }
            float* px = image + 4 * (static_cast<size_t>(j) * W + i);
            for (int c = 0; c < 4; ++c)
            {
              px[c] = color[c];
            }
          }
        }
      }
    });

  vtkIdType total = 0;
  for (const Scratch& s : scratch)
  {
    total += s.Count;
  }
  return total;
}
