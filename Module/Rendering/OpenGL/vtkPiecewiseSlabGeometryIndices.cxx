// vtkPiecewiseSlabGeometry's per-frame part (its slabs and mesh are built in
// vtkPiecewiseSlabGeometry.cxx): the frame's index buffer from the cells'
// visibility order, each cell's slabs back to front, the faces turned
// towards the eye left out.
#include "vtkPiecewiseSlabGeometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

//------------------------------------------------------------------------------
void vtkPiecewiseSlabGeometry::AssembleIndices(const std::vector<std::uint32_t>& order,
  const double eye[3], const double direction[3], bool parallel,
  std::vector<std::uint32_t>& indices)
{
  // Faces turned towards the eye cover nothing GL keeps (front faces are
  // culled): they are left out of the frame's index buffer, which halves
  // llvmpipe's triangles, unless the eye is within cullMargin of their plane
  // (well above the float rounding of the positions GL transforms, relative
  // 6e-8, and well below any face that shows), where GL's own test decides.
  const double eyeNorm = std::sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
  const double cullMargin = parallel ? 1e-6 : 1e-6 * (this->MeshScale + eyeNorm);
  const size_t numTriangles = this->TrianglePlanes.size();
  this->Keep.resize(numTriangles);
  {
    const double q[4] = { parallel ? -direction[0] : eye[0], parallel ? -direction[1] : eye[1],
      parallel ? -direction[2] : eye[2], parallel ? 0.0 : -1.0 };
    const std::array<double, 4>* n = this->TrianglePlanes.data();
    std::uint8_t* keep = this->Keep.data();
    for (size_t k = 0; k < numTriangles; ++k)
    {
      keep[k] = !(n[k][0] * q[0] + n[k][1] * q[1] + n[k][2] * q[2] + n[k][3] * q[3] > cullMargin);
    }
  }
  const std::uint8_t* keep = this->Keep.data();
  indices.resize(3 * numTriangles);
  std::uint32_t* out = indices.data();
  // Within a cell, slabs are separated by parallel iso-planes (of each
  // field, for two dependent components). Along every ray from the eye a
  // field is monotone from the eye's value sEye (the cell's linear field
  // extended), so of two slabs on the same side of sEye the one farther
  // from it in scalar is farther along the ray, and slabs on opposite sides
  // share no ray: sort by the scalar distance from sEye to the slab's range
  // (parallel: its position along the gradient's sense). With two fields a
  // farther slab is at least as far in both, so the sum of the distances,
  // each relative to the cell's range in that field, orders them.
  const int fields = this->MeshLayout == LAYOUT_LA ? 2 : 1;
  std::vector<std::pair<double, std::uint32_t>>& slabs = this->Slabs;
  for (const std::uint32_t c : order)
  {
    const std::uint32_t first = this->TetSlabs[c], last = this->TetSlabs[c + 1];
    slabs.clear();
    if (last - first > 1)
    {
      const Tet& tet = this->Tets[c];
      double sEye[2], sense[2], span[2];
      for (int f = 0; f < 2; ++f)
      {
        const double* g = tet.Field[f];
        const double* sf = tet.S[f];
        sEye[f] = g[3];
        sense[f] = g[0] * direction[0] + g[1] * direction[1] + g[2] * direction[2];
        for (int k = 0; k < 3; ++k)
        {
          sEye[f] += g[k] * (eye[k] - tet.Centroid[k]);
        }
        span[f] = *std::max_element(sf, sf + 4) - *std::min_element(sf, sf + 4);
        span[f] = fields > 1 && span[f] > 0.0 ? span[f] : 1.0;
      }
      for (std::uint32_t q = first; q < last; ++q)
      {
        double key = 0.0;
        for (int f = 2 - fields; f < 2; ++f)
        {
          // Field 1's range first in SlabRange, then field 0's.
          const double a = this->SlabRange[q][2 - 2 * f];
          const double b = this->SlabRange[q][3 - 2 * f];
          const double distance = parallel ? (sense[f] > 0.0 ? a : -b)
                                           : std::max({ a - sEye[f], sEye[f] - b, 0.0 });
          key += distance / span[f];
        }
        slabs.emplace_back(key, q);
      }
      std::sort(slabs.begin(), slabs.end(), std::greater<std::pair<double, std::uint32_t>>());
    }
    else if (last > first)
    {
      slabs.emplace_back(0.0, first);
    }
    for (const auto& slab : slabs)
    {
      const std::uint32_t* t = this->SlabTriangles.data();
      const std::uint32_t t0 = this->SlabFirst[slab.second] / 3;
      const std::uint32_t t1 = this->SlabFirst[slab.second + 1] / 3;
      for (std::uint32_t k = t0; k < t1; ++k)
      {
        if (keep[k])
        {
          *out++ = t[3 * k];
          *out++ = t[3 * k + 1];
          *out++ = t[3 * k + 2];
        }
      }
    }
  }
  indices.resize(out - indices.data());
}
