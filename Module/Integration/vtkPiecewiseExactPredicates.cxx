/**
 * @file    vtkPiecewiseExactPredicates.cxx
 * @brief   The out-of-line exact predicates: the ray-centred frame, the exact
 *          sum of the edge functions' slow path and the test of a whole
 *          tetrahedron (watertightness: vtkPiecewiseExactPredicates.h).
 */
#include "vtkPiecewiseExactPredicates.h"

namespace vtkPiecewiseExactPredicates
{
//------------------------------------------------------------------------------
int SignOfSum(const double (&v)[4])
{
  double e[4];
  int n = 0;
  for (double q : v)
  {
    int m = 0;
    for (int i = 0; i < n; ++i)
    {
      const double s = q + e[i];
      const double bv = s - q;
      const double h = (q - (s - bv)) + (e[i] - bv);
      q = s;
      if (h != 0.0)
      {
        e[m++] = h;
      }
    }
    if (q != 0.0)
    {
      e[m++] = q;
    }
    n = m;
  }
  return n == 0 ? 0 : (e[n - 1] > 0.0 ? 1 : -1);
}

//------------------------------------------------------------------------------
void RayFrame::Set(const double o[3], const double d[3])
{
  for (int c = 0; c < 3; ++c)
  {
    this->O[c] = o[c];
  }
  const double ax = std::abs(d[0]), ay = std::abs(d[1]), az = std::abs(d[2]);
  this->Kz = (ax > ay) ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
  this->Kx = (this->Kz + 1) % 3;
  this->Ky = (this->Kx + 1) % 3;
  if (d[this->Kz] < 0.0)
  {
    std::swap(this->Kx, this->Ky); // keep the frame right-handed
  }
  this->Sx = d[this->Kx] / d[this->Kz];
  this->Sy = d[this->Ky] / d[this->Kz];
  this->Sz = 1.0 / d[this->Kz];
}

//------------------------------------------------------------------------------
bool IntersectTetra(const RayFrame& r, const double* points, const vtkIdType* ids,
  FaceHit hits[2], int* faceIndex, int* faceSign)
{
  double x[4], y[4], z[4];
  for (int k = 0; k < 4; ++k)
  {
    ToFrame(r, points + 3 * ids[k], x[k], y[k], z[k]);
  }
  // Cheap rejection of the many binned cells the ray passes by: all vertices
  // strictly on one side of an axis through the ray (safe under the
  // perturbation, which is infinitesimal).
  if ((x[0] > 0.0 && x[1] > 0.0 && x[2] > 0.0 && x[3] > 0.0) ||
    (x[0] < 0.0 && x[1] < 0.0 && x[2] < 0.0 && x[3] < 0.0) ||
    (y[0] > 0.0 && y[1] > 0.0 && y[2] > 0.0 && y[3] > 0.0) ||
    (y[0] < 0.0 && y[1] < 0.0 && y[2] < 0.0 && y[3] < 0.0))
  {
    return false;
  }
  double value[6];
  int sign[6];
  for (int e = 0; e < 6; ++e)
  {
    OrientedEdge(e, ids, x, y, value[e], sign[e]);
  }
  int found = 0;
  int hitFace[2] = { -1, -1 }, hitSign[2] = { 0, 0 };
  for (int k = 0; k < 4; ++k)
  {
    FaceHit h;
    int common;
    if (!CrossedFace(k, value, sign, ids, z, h, common))
    {
      continue;
    }
    if (found == 2)
    {
      return false; // impossible with exact signs; be safe
    }
    hitFace[found] = k;
    hitSign[found] = common;
    hits[found++] = h;
  }
  if (found != 2)
  {
    return false;
  }
  if (hits[1].T < hits[0].T)
  {
    std::swap(hits[0], hits[1]);
    std::swap(hitFace[0], hitFace[1]);
    std::swap(hitSign[0], hitSign[1]);
  }
  if (faceIndex)
  {
    faceIndex[0] = hitFace[0];
    faceIndex[1] = hitFace[1];
  }
  if (faceSign)
  {
    faceSign[0] = hitSign[0];
    faceSign[1] = hitSign[1];
  }
  return true;
}
} // namespace vtkPiecewiseExactPredicates
