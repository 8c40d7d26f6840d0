#include "vtkPiecewiseTetraTraversal.h"

#include "vtkCamera.h"
#include "vtkCell.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <utility>

#if defined(__GNUC__)
#define PIECEWISE_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define PIECEWISE_ALWAYS_INLINE inline
#endif

namespace
{
//------------------------------------------------------------------------------
// Exact sign of a + b + c + d (Shewchuk's grow-expansion with zero
// elimination: the components stay non-overlapping, so the largest one,
// the last non-zero, has the sign of the sum).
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
// Edge function of the edge a -> b seen from the frame's origin (the ray):
// value a x b in double, returned in `value`, and its sign, exact, with an
// exact zero resolved by moving the ray to (eps, eps^2):
// (a - p) x (b - p) = a x b - p x (b - a) = -eps dy + eps^2 dx.
PIECEWISE_ALWAYS_INLINE int EdgeSign(double ax, double ay, double bx, double by, double& value)
{
  const double p = ax * by;
  const double q = ay * bx;
  const double d = p - q;
  value = d;
  // Both products and the difference are rounded once: 3 ulp bounds the error.
  const double bound = 3.3306690738754716e-16 * (std::abs(p) + std::abs(q));
  if (d > bound)
  {
    return 1;
  }
  if (d < -bound)
  {
    return -1;
  }
  const double pe = std::fma(ax, by, -p); // exact remainders of the products
  const double qe = std::fma(ay, bx, -q);
  const double terms[4] = { p, -q, pe, -qe };
  const int s = SignOfSum(terms);
  if (s != 0)
  {
    return s;
  }
  const double dy = by - ay; // differences of doubles keep the exact sign
  if (dy != 0.0)
  {
    return dy > 0.0 ? -1 : 1;
  }
  const double dx = bx - ax;
  if (dx != 0.0)
  {
    return dx > 0.0 ? 1 : -1;
  }
  return 0; // a and b project to the same point: the edge is along the ray
}

// Outward-oriented faces of a positively oriented tetrahedron (the test is
// orientation-agnostic: a face is crossed when its three oriented edge signs
// agree, whichever they are).
constexpr int Faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
// Index of the edge (i, j), i < j, in the edge arrays.
constexpr int EdgeIndex[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 },
  { 2, 4, 5, -1 } };
constexpr int EdgeEnds[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

using FaceHit = vtkPiecewiseTetraTraversal::FaceHit;
using RayFrame = vtkPiecewiseTetraTraversal::RayFrame;

//------------------------------------------------------------------------------
// The ray-frame coordinates of a point.
PIECEWISE_ALWAYS_INLINE void ToFrame(const RayFrame& r, const double* p, double& x, double& y, double& z)
{
  const double a[3] = { p[0] - r.O[0], p[1] - r.O[1], p[2] - r.O[2] };
  x = a[r.Kx] - r.Sx * a[r.Kz];
  y = a[r.Ky] - r.Sy * a[r.Kz];
  z = r.Sz * a[r.Kz];
}

// Edge e (i -> j) of a tetrahedron: value and sign in the canonical order
// by point id, so the shared edge of two cells gives the same bits; the
// other orientation is the exact negation.
PIECEWISE_ALWAYS_INLINE void OrientedEdge(
  int e, const vtkIdType* ids, const double* x, const double* y, double& value, int& sign)
{
  const int i = EdgeEnds[e][0], j = EdgeEnds[e][1];
  if (ids[i] < ids[j])
  {
    sign = EdgeSign(x[i], y[i], x[j], y[j], value);
  }
  else
  {
    sign = -EdgeSign(x[j], y[j], x[i], y[i], value);
    value = -value;
  }
}

// Face k crossed (its three oriented edge signs agree)? Then its hit and the
// common sign.
PIECEWISE_ALWAYS_INLINE bool CrossedFace(int k, const double value[6], const int sign[6], const vtkIdType* ids,
  const double z[4], FaceHit& h, int& common)
{
  const int(&f)[3] = Faces[k];
  auto oriented = [&](int i, int j, double& v) {
    const int e = EdgeIndex[i][j];
    v = i < j ? value[e] : -value[e];
    return i < j ? sign[e] : -sign[e];
  };
  double wa, wb, wc;
  const int sc = oriented(f[0], f[1], wc); // weight of the opposite vertex
  const int sa = oriented(f[1], f[2], wa);
  const int sb = oriented(f[2], f[0], wb);
  if (sa == 0 || sa != sb || sb != sc)
  {
    return false;
  }
  common = sa;
  int v[3] = { f[0], f[1], f[2] };
  double w[3] = { wa, wb, wc };
  // Sort by point id so that both cells sum in the same order.
  for (int s = 0; s < 2; ++s)
  {
    for (int u = 0; u < 2 - s; ++u)
    {
      if (ids[v[u]] > ids[v[u + 1]])
      {
        std::swap(v[u], v[u + 1]);
        std::swap(w[u], w[u + 1]);
      }
    }
  }
  double sum = (w[0] + w[1]) + w[2];
  if (!(sum != 0.0))
  {
    // Weights rounded to zero on a face seen edge-on within rounding: any
    // point of it is as good.
    w[0] = w[1] = w[2] = 1.0;
    sum = 3.0;
  }
  for (int c = 0; c < 3; ++c)
  {
    h.V[c] = ids[v[c]];
    h.W[c] = w[c];
  }
  h.Sum = sum;
  h.T = ((w[0] * z[v[0]] + w[1] * z[v[1]]) + w[2] * z[v[2]]) / sum;
  return true;
}

//------------------------------------------------------------------------------
// Intersect the ray with one tetrahedron; true with entry and exit faces
// (hits[0].T <= hits[1].T) when exactly two faces are crossed. Optionally
// with the local index of each hit's face (Faces[k] is opposite vertex k) and
// the common sign of its oriented edge functions.
inline bool IntersectTetra(const RayFrame& r, const double* points, const vtkIdType* ids,
  FaceHit hits[2], int* faceIndex = nullptr, int* faceSign = nullptr)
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

using View = vtkPiecewiseTetraTraversal::View;

//------------------------------------------------------------------------------
// Pixel range [i0, i1] x [j0, j1] of one tetrahedron; false if off screen or
// never hit at t >= 0.
bool ProjectTetra(const View& v, const double* cam, const vtkIdType* ids, int range[4])
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  double xmin = inf, xmax = -inf, ymin = inf, ymax = -inf;
  int front = 0;
  double scale = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    const double* p = cam + 3 * ids[k];
    scale = std::max(scale, std::max(std::abs(p[0]), std::max(std::abs(p[1]), std::abs(p[2]))));
    if (!(p[2] < 0.0))
    {
      continue;
    }
    ++front;
    const double sx = v.Parallel ? p[0] : p[0] / -p[2];
    const double sy = v.Parallel ? p[1] : p[1] / -p[2];
    xmin = std::min(xmin, sx);
    xmax = std::max(xmax, sx);
    ymin = std::min(ymin, sy);
    ymax = std::max(ymax, sy);
  }
  if (front == 0)
  {
    return false; // entirely at or behind the start plane (or NaN)
  }
  if (v.Parallel)
  {
    // Orthographic: the vertices at or behind the start plane project too.
    for (int k = 0; k < 4; ++k)
    {
      const double* p = cam + 3 * ids[k];
      xmin = std::min(xmin, p[0]);
      xmax = std::max(xmax, p[0]);
      ymin = std::min(ymin, p[1]);
      ymax = std::max(ymax, p[1]);
    }
  }
  else if (front < 4)
  {
    // The part just in front of the eye plane projects towards infinity in
    // the direction of where the cell meets the plane; conservative around 0.
    const double eps = 1e-10 * scale;
    auto extend = [&](double x0, double y0) {
      if (x0 > -eps)
      {
        xmax = inf;
      }
      if (x0 < eps)
      {
        xmin = -inf;
      }
      if (y0 > -eps)
      {
        ymax = inf;
      }
      if (y0 < eps)
      {
        ymin = -inf;
      }
    };
    for (int a = 0; a < 4; ++a)
    {
      const double* pa = cam + 3 * ids[a];
      if (!(pa[2] < 0.0))
      {
        if (pa[2] == 0.0)
        {
          extend(pa[0], pa[1]);
        }
        continue;
      }
      for (int b = 0; b < 4; ++b)
      {
        const double* pb = cam + 3 * ids[b];
        if (pb[2] > 0.0)
        {
          const double s = pa[2] / (pa[2] - pb[2]);
          extend(pa[0] + s * (pb[0] - pa[0]), pa[1] + s * (pb[1] - pa[1]));
        }
      }
    }
  }
  // The pixels whose ray positions fall in the box, with a margin (1e-6
  // pixel, far above the rounding of this projection and of the rays) for
  // rays that graze it.
  constexpr double margin = 1e-6;
  const double lo[2] = { v.PixelX(xmin) - margin, v.PixelY(ymin) - margin };
  const double hi[2] = { v.PixelX(xmax) + margin, v.PixelY(ymax) + margin };
  const int size[2] = { v.W, v.H };
  for (int c = 0; c < 2; ++c)
  {
    if (!(hi[c] >= 0.0) || !(lo[c] <= size[c] - 1.0))
    {
      return false; // off screen (or NaN)
    }
    range[2 * c] = lo[c] > 0.0 ? static_cast<int>(std::ceil(lo[c])) : 0;
    range[2 * c + 1] = hi[c] < size[c] - 1.0 ? static_cast<int>(std::floor(hi[c])) : size[c] - 1;
    if (range[2 * c] > range[2 * c + 1])
    {
      return false; // between pixel centres
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::RayFrame::Set(const double o[3], const double d[3])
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
void vtkPiecewiseTetraTraversal::Reset()
{
  this->Input = nullptr;
  this->InputTime = 0;
  this->Points.clear();
  this->Tetra.clear();
  this->TetraCell.clear();
  this->Orientation.clear();
  this->Boundary.clear();
  this->Neighbor.clear();
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTetraTraversal::Update(vtkDataSet* input)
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
  auto addTetra = [&](const vtkIdType* ids, vtkIdType cell) {
    for (int k = 0; k < 4; ++k)
    {
      if (ids[k] < 0 || ids[k] >= np)
      {
        return;
      }
    }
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
void vtkPiecewiseTetraTraversal::BuildAdjacency()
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
          f.V[c] = ids[Faces[k][c]];
        }
        std::sort(f.V, f.V + 3);
        f.Code = 4 * t + k;
      }
    }
  });
  vtkSMPTools::Sort(faces.begin(), faces.end());
  this->Neighbor.assign(4 * static_cast<size_t>(nt), -1);
  this->Boundary.assign(nt, 0);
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

//------------------------------------------------------------------------------
bool vtkPiecewiseTetraTraversal::View::Set(vtkCamera* camera, int w, int h, double aspect)
{
  this->Parallel = camera->GetParallelProjection() != 0;
  this->W = std::max(1, w);
  this->H = std::max(1, h);
  this->SetPixelMapping(1.0 - this->W, this->W, 1.0 - this->H, this->H);
  vtkMatrix4x4* m = camera->GetViewTransformMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->R[r][c] = m->GetElement(r, c);
    }
    this->T[r] = m->GetElement(r, 3);
  }
  if (this->Parallel)
  {
    this->ScaleY = camera->GetParallelScale();
    this->ScaleX = this->ScaleY * aspect;
  }
  else
  {
    const double tangent = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
    if (camera->GetUseHorizontalViewAngle())
    {
      this->ScaleX = tangent;
      this->ScaleY = tangent / aspect;
    }
    else
    {
      this->ScaleY = tangent;
      this->ScaleX = tangent * aspect;
    }
  }
  const double* center = camera->GetWindowCenter();
  this->Cx = center[0];
  this->Cy = center[1];
  // The camera's own position, not -R^T T from the matrix: no rounding.
  const double* position = camera->GetPosition();
  for (int c = 0; c < 3; ++c)
  {
    this->Eye[c] = position[c];
  }
  this->SetModelToWorld(nullptr);
  return this->ScaleX > 0.0 && this->ScaleY > 0.0;
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::View::SetPixelMapping(double ax, double dx, double ay, double dy)
{
  this->AX = ax;
  this->DX = dx;
  this->AY = ay;
  this->DY = dy;
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::View::SetModelToWorld(const double* mw)
{
  this->HasModel = false;
  if (!mw)
  {
    return;
  }
  static const double identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  if (std::equal(mw, mw + 16, identity))
  {
    return;
  }
  this->HasModel = true;
  // Model -> camera: [R T] [M].
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      double s = c == 3 ? this->T[r] : 0.0;
      for (int k = 0; k < 3; ++k)
      {
        s += this->R[r][k] * mw[4 * k + c];
      }
      this->ModelToCamera[r][c] = s;
    }
  }
  double full[16];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      full[4 * r + c] = this->ModelToCamera[r][c];
    }
  }
  full[12] = full[13] = full[14] = 0.0;
  full[15] = 1.0;
  double inverse[16];
  vtkMatrix4x4::Invert(full, inverse);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      this->CameraToModel[r][c] = inverse[4 * r + c];
    }
  }
  // The eye in the model frame.
  double eyeCam[3];
  for (int r = 0; r < 3; ++r)
  {
    eyeCam[r] = this->R[r][0] * this->Eye[0] + this->R[r][1] * this->Eye[1] +
      this->R[r][2] * this->Eye[2] + this->T[r];
  }
  for (int r = 0; r < 3; ++r)
  {
    this->EyeModel[r] = this->CameraToModel[r][0] * eyeCam[0] +
      this->CameraToModel[r][1] * eyeCam[1] + this->CameraToModel[r][2] * eyeCam[2] +
      this->CameraToModel[r][3];
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::View::CameraRay(int i, int j, double o[3], double d[3]) const
{
  const double x = this->X(i), y = this->Y(j);
  if (this->Parallel)
  {
    o[0] = x;
    o[1] = y;
    o[2] = 0.0;
    d[0] = 0.0;
    d[1] = 0.0;
    d[2] = -1.0;
  }
  else
  {
    const double n = std::sqrt(x * x + y * y + 1.0);
    o[0] = o[1] = o[2] = 0.0;
    d[0] = x / n;
    d[1] = y / n;
    d[2] = -1.0 / n;
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::View::Ray(int i, int j, double o[3], double d[3]) const
{
  if (this->HasModel)
  {
    // Through the camera frame; the camera-space direction has unit (world)
    // length, so t stays a world distance.
    double co[3], cd[3];
    this->CameraRay(i, j, co, cd);
    const double(&m)[3][4] = this->CameraToModel;
    for (int r = 0; r < 3; ++r)
    {
      o[r] = m[r][0] * co[0] + m[r][1] * co[1] + m[r][2] * co[2] + m[r][3];
      d[r] = m[r][0] * cd[0] + m[r][1] * cd[1] + m[r][2] * cd[2];
    }
    if (!this->Parallel)
    {
      for (int r = 0; r < 3; ++r)
      {
        o[r] = this->EyeModel[r];
      }
    }
    return;
  }
  const double x = this->X(i), y = this->Y(j);
  if (this->Parallel)
  {
    for (int c = 0; c < 3; ++c)
    {
      o[c] = this->Eye[c] + x * this->R[0][c] + y * this->R[1][c];
      d[c] = -this->R[2][c];
    }
  }
  else
  {
    for (int c = 0; c < 3; ++c)
    {
      o[c] = this->Eye[c];
      d[c] = x * this->R[0][c] + y * this->R[1][c] - this->R[2][c];
    }
  }
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (int c = 0; c < 3; ++c)
  {
    d[c] /= n;
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::Bins::Build(const vtkPiecewiseTetraTraversal& mesh,
  const View& view, int tileSize, bool starts, double startZ)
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
  std::vector<double> cam(3 * static_cast<size_t>(np));
  vtkSMPTools::For(0, np, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      view.ToCamera(points + 3 * i, cam.data() + 3 * i);
    }
  });
  this->Ranges.resize(4 * static_cast<size_t>(nt));
  std::vector<char> visible(nt);
  vtkSMPTools::For(0, nt, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      visible[t] = ProjectTetra(view, cam.data(), tetra + 4 * t, this->Ranges.data() + 4 * t);
      if (visible[t] && starts && !mesh.IsBoundary(t))
      {
        // Crossing the start plane (conservatively)?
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
        visible[t] = zmin <= startZ + eps && zmax >= startZ - eps;
      }
    }
  });
  const int tilesX = this->TilesX;
  this->TileStart.assign(static_cast<size_t>(tilesX) * this->TilesY + 1, 0);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    if (!visible[t])
    {
      continue;
    }
    const int* r = this->Ranges.data() + 4 * t;
    for (int ty = r[2] / ts; ty <= r[3] / ts; ++ty)
    {
      for (int tx = r[0] / ts; tx <= r[1] / ts; ++tx)
      {
        ++this->TileStart[ty * tilesX + tx + 1];
      }
    }
  }
  for (size_t k = 1; k < this->TileStart.size(); ++k)
  {
    this->TileStart[k] += this->TileStart[k - 1];
  }
  this->TileList.resize(static_cast<size_t>(this->TileStart.back()));
  std::vector<vtkIdType> fill(this->TileStart.begin(), this->TileStart.end() - 1);
  for (vtkIdType t = 0; t < nt; ++t) // in order: the lists are deterministic
  {
    if (!visible[t])
    {
      continue;
    }
    const int* r = this->Ranges.data() + 4 * t;
    for (int ty = r[2] / ts; ty <= r[3] / ts; ++ty)
    {
      for (int tx = r[0] / ts; tx <= r[1] / ts; ++tx)
      {
        this->TileList[fill[ty * tilesX + tx]++] = t;
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::RaySegments::Sort()
{
  std::sort(this->Segments.begin(), this->Segments.end());
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTetraTraversal::AddSegment(
  const RayFrame& ray, vtkIdType t, double tMin, double tMax, RaySegments& out) const
{
  FaceHit hits[2];
  if (!IntersectTetra(ray, this->Points.data(), this->Tetra.data() + 4 * t, hits))
  {
    return false;
  }
  return this->Emit(hits, t, tMin, tMax, out);
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTetraTraversal::Emit(
  const FaceHit hits[2], vtkIdType t, double tMin, double tMax, RaySegments& out) const
{
  const double tIn = hits[0].T, tOut = hits[1].T;
  if (!(tOut > tIn) || !(tOut > tMin) || !(tIn < tMax))
  {
    return false;
  }
  const double a = std::max(tIn, tMin), b = std::min(tOut, tMax);
  if (!(b > a))
  {
    return false;
  }
  out.Segments.push_back(Segment{ a, b, t, out.Hits.size() });
  out.Hits.push_back(hits[0]);
  out.Hits.push_back(hits[1]);
  return true;
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::TracePixel(const View& view, const Bins& bins, int i, int j,
  double tMin, double tMax, RaySegments& out) const
{
  out.Clear();
  if (i < 0 || j < 0 || i >= view.W || j >= view.H || bins.TilesX == 0)
  {
    return;
  }
  const int tile = (j / bins.TileSize) * bins.TilesX + i / bins.TileSize;
  const vtkIdType* begin = bins.Begin(tile);
  const vtkIdType* end = bins.End(tile);
  if (begin == end)
  {
    return;
  }
  double o[3], d[3];
  view.Ray(i, j, o, d);
  RayFrame frame;
  frame.Set(o, d);
  for (const vtkIdType* it = begin; it != end; ++it)
  {
    if (bins.Covers(*it, i, j))
    {
      this->AddSegment(frame, *it, tMin, tMax, out);
    }
  }
  out.Sort();
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::TraceRay(
  const double o[3], const double d[3], double tMin, double tMax, RaySegments& out) const
{
  out.Clear();
  RayFrame frame;
  frame.Set(o, d);
  const vtkIdType nt = this->GetNumberOfTetrahedra();
  for (vtkIdType t = 0; t < nt; ++t)
  {
    this->AddSegment(frame, t, tMin, tMax, out);
  }
  out.Sort();
}

//------------------------------------------------------------------------------
// A face the ray crosses with edge sign `sign` in a tetrahedron of
// orientation `orientation` is where the (perturbed) ray enters it.
static inline bool Enters(int sign, int orientation)
{
  return sign * orientation < 0;
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::View::ToCamera(const double p[3], double c[3]) const
{
  for (int r = 0; r < 3; ++r)
  {
    c[r] = this->HasModel
      ? this->ModelToCamera[r][0] * p[0] + this->ModelToCamera[r][1] * p[1] +
        this->ModelToCamera[r][2] * p[2] + this->ModelToCamera[r][3]
      : this->R[r][0] * p[0] + this->R[r][1] * p[1] + this->R[r][2] * p[2] + this->T[r];
  }
}

//------------------------------------------------------------------------------
bool vtkPiecewiseTetraTraversal::InFrontOf(const View& view, double startZ) const
{
  const double* points = this->Points.data();
  for (vtkIdType k = 0, n = this->GetNumberOfPoints(); k < n; ++k)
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
void vtkPiecewiseTetraTraversal::StartWalk(const View& view, const Bins& bins, int i, int j,
  double tStart, double tMin, double tMax, Walk& walk) const
{
  walk.Starts.clear();
  walk.NextStart = 0;
  walk.Tetra = -1;
  walk.Face = -1;
  walk.Steps = 0;
  walk.TMin = tMin;
  walk.TMax = tMax;
  if (i < 0 || j < 0 || i >= view.W || j >= view.H || bins.TilesX == 0 || !(tMax > tMin))
  {
    return;
  }
  const int tile = (j / bins.TileSize) * bins.TilesX + i / bins.TileSize;
  const vtkIdType* begin = bins.Begin(tile);
  const vtkIdType* end = bins.End(tile);
  if (begin == end)
  {
    return;
  }
  double o[3], d[3];
  view.Ray(i, j, o, d);
  walk.Frame.Set(o, d);
  FaceHit hits[2];
  int faces[2], signs[2];
  for (const vtkIdType* it = begin; it != end; ++it)
  {
    const vtkIdType t = *it;
    if (!bins.Covers(t, i, j) ||
      !IntersectTetra(walk.Frame, this->Points.data(), this->Tetra.data() + 4 * t, hits, faces,
        signs))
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
      if (this->Neighbor[4 * t + faces[h]] < 0 && Enters(signs[h], this->Orientation[t]) &&
        hits[h].T >= tStart && hits[h].T < tMax)
      {
        walk.Starts.push_back(Walk::Start{ hits[h].T, t, faces[h] });
      }
    }
  }
  std::sort(walk.Starts.begin(), walk.Starts.end());
}

//------------------------------------------------------------------------------
int vtkPiecewiseTetraTraversal::WalkSegments(Walk& walk, int count, RaySegments& out) const
{
  out.Clear();
  int n = 0;
  FaceHit hits[2];
  int faces[2];
  // Consistent meshes cannot loop; inconsistent ones (duplicated cells) are
  // cut off after as many steps as there are cells.
  const vtkIdType maxSteps = this->GetNumberOfTetrahedra() + 1;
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
      walk.Steps = 0;
    }
    const vtkIdType t = walk.Tetra;
    if (walk.Steps == 0)
    {
      walk.Shared = 0; // a new chain: nothing known yet
    }
    const int exit = ++walk.Steps > maxSteps ? -1 : this->Step(walk, t, hits, faces);
    if (exit < 0)
    {
      walk.Tetra = -1; // not entered where expected (inconsistent mesh)
      continue;
    }
    n += this->Emit(hits, t, walk.TMin, walk.TMax, out) ? 1 : 0;
    const vtkIdType next = this->Neighbor[4 * t + faces[exit]];
    if (next < 0 || !(hits[exit].T < walk.TMax))
    {
      walk.Tetra = -1;
      continue;
    }
    walk.Tetra = next / 4;
    walk.Face = static_cast<int>(next % 4);
  }
  return n;
}

//------------------------------------------------------------------------------
// The walk's step through tetrahedron t, entered through local face
// walk.Face: the hits as IntersectTetra() gives them (same arithmetic, so the
// same bits) and the index (0 or 1) of the exit hit, -1 if the ray does not
// leave through exactly one other face. The entry face's vertices, edges and
// hit are those the previous step left in the walk (walk.Shared).
int vtkPiecewiseTetraTraversal::Step(Walk& walk, vtkIdType t, FaceHit hits[2], int faces[2]) const
{
  const vtkIdType* ids = this->Tetra.data() + 4 * t;
  const int kin = walk.Face;
  // Recomputed rather than looked up: the same arithmetic gives the same
  // bits as in the previous cell, and costs less than matching ids.
  double x[4], y[4], z[4];
  for (int k = 0; k < 4; ++k)
  {
    ToFrame(walk.Frame, this->Points.data() + 3 * ids[k], x[k], y[k], z[k]);
  }
  double value[6];
  int sign[6];
  for (int e = 0; e < 6; ++e)
  {
    OrientedEdge(e, ids, x, y, value[e], sign[e]);
  }
  // The entry hit: the previous exit (same bits), or computed.
  FaceHit hin;
  int common;
  if (walk.Shared == 3)
  {
    hin = walk.SharedHit;
  }
  else if (!CrossedFace(kin, value, sign, ids, z, hin, common))
  {
    return -1;
  }
  FaceHit hout;
  int kout = -1;
  for (int k = 0; k < 4; ++k)
  {
    FaceHit h;
    if (k == kin || !CrossedFace(k, value, sign, ids, z, h, common))
    {
      continue;
    }
    if (kout >= 0)
    {
      return -1; // impossible with exact signs; be safe
    }
    kout = k;
    hout = h;
  }
  if (kout < 0)
  {
    return -1;
  }
  // As IntersectTetra: in face order, then by T.
  int exit = kin < kout ? 1 : 0;
  hits[0] = exit == 1 ? hin : hout;
  hits[1] = exit == 1 ? hout : hin;
  faces[0] = exit == 1 ? kin : kout;
  faces[1] = exit == 1 ? kout : kin;
  if (hits[1].T < hits[0].T)
  {
    std::swap(hits[0], hits[1]);
    std::swap(faces[0], faces[1]);
    exit = 1 - exit;
  }
  // What the next cell shares: the exit face's hit.
  walk.Shared = 3;
  walk.SharedHit = hout;
  return exit;
}

//------------------------------------------------------------------------------
void vtkPiecewiseTetraTraversal::ToDoubles(vtkDataArray* array, std::vector<double>& values)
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
void vtkPiecewiseTetraTraversal::Fill(const RaySegments& ray, std::size_t first, int count,
  const Scalars& scalars, vtkDoubleArray* lengths, vtkDataArray* nearValues,
  vtkDataArray* farValues, vtkIdList* cells) const
{
  const Segment* segments = ray.Segments.data() + first;
  if (lengths)
  {
    lengths->SetNumberOfTuples(count);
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
      cells->SetId(k, this->TetraCell[segments[k].Tetra]);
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
      a->SetNumberOfComponents(ncomp);
      a->SetNumberOfTuples(count);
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
        sn = sf = vals[this->TetraCell[seg.Tetra] * ncomp + c];
      }
      else
      {
        sn = ((hn.W[0] * vals[hn.V[0] * ncomp + c] + hn.W[1] * vals[hn.V[1] * ncomp + c]) +
               hn.W[2] * vals[hn.V[2] * ncomp + c]) /
          hn.Sum;
        sf = ((hf.W[0] * vals[hf.V[0] * ncomp + c] + hf.W[1] * vals[hf.V[1] * ncomp + c]) +
               hf.W[2] * vals[hf.V[2] * ncomp + c]) /
          hf.Sum;
        // A clipped end: the field is linear along the ray.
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
      }
      put(nearValues, nearD, nearF, k, c, sn);
      put(farValues, farD, farF, k, c, sf);
    }
  }
}
