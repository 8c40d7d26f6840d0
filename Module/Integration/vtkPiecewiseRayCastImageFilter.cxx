#include "vtkPiecewiseRayCastImageFilter.h"

#include "vtkCamera.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeMapper.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace
{
// Segments per Integrate() call, as in VTK's unstructured-grid mappers.
constexpr int BatchSize = 32;
// Pixels per side of a binning tile.
constexpr int TileSize = 8;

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
inline int EdgeSign(double ax, double ay, double bx, double by, double& value)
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

//------------------------------------------------------------------------------
// A ray in the ray-centred frame of Woop, Benthin and Wald (2013).
struct RayFrame
{
  double O[3];
  int Kx, Ky, Kz;
  double Sx, Sy, Sz;

  void Set(const double o[3], const double d[3])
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
};

// One crossed face: its vertices in increasing point-id order (local indices)
// and their barycentric weights (not normalised).
struct FaceHit
{
  int V[3];
  double W[3];
  double Sum;
  double T;
};

// Outward-oriented faces of a positively oriented tetrahedron (the test is
// orientation-agnostic: a face is crossed when its three oriented edge signs
// agree, whichever they are).
constexpr int Faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
// Index of the edge (i, j), i < j, in the edge arrays.
constexpr int EdgeIndex[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 },
  { 2, 4, 5, -1 } };
constexpr int EdgeEnds[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

//------------------------------------------------------------------------------
// Intersect the ray with one tetrahedron; true with entry and exit faces
// (hits[0].T <= hits[1].T) when exactly two faces are crossed.
inline bool IntersectTetra(
  const RayFrame& r, const double* points, const vtkIdType* ids, FaceHit hits[2])
{
  double x[4], y[4], z[4];
  for (int k = 0; k < 4; ++k)
  {
    const double* p = points + 3 * ids[k];
    const double a[3] = { p[0] - r.O[0], p[1] - r.O[1], p[2] - r.O[2] };
    x[k] = a[r.Kx] - r.Sx * a[r.Kz];
    y[k] = a[r.Ky] - r.Sy * a[r.Kz];
    z[k] = r.Sz * a[r.Kz];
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
    const int i = EdgeEnds[e][0], j = EdgeEnds[e][1];
    // Canonical order by point id, so the shared edge of two cells gives the
    // same bits; the other orientation is the exact negation.
    if (ids[i] < ids[j])
    {
      sign[e] = EdgeSign(x[i], y[i], x[j], y[j], value[e]);
    }
    else
    {
      sign[e] = -EdgeSign(x[j], y[j], x[i], y[i], value[e]);
      value[e] = -value[e];
    }
  }
  auto oriented = [&](int i, int j, double& v) {
    const int e = EdgeIndex[i][j];
    v = i < j ? value[e] : -value[e];
    return i < j ? sign[e] : -sign[e];
  };
  int found = 0;
  for (const auto& f : Faces)
  {
    double wa, wb, wc;
    const int sc = oriented(f[0], f[1], wc); // weight of the opposite vertex
    const int sa = oriented(f[1], f[2], wa);
    const int sb = oriented(f[2], f[0], wb);
    if (sa == 0 || sa != sb || sb != sc)
    {
      continue;
    }
    if (found == 2)
    {
      return false; // impossible with exact signs; be safe
    }
    FaceHit& h = hits[found++];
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
      h.V[c] = v[c];
      h.W[c] = w[c];
    }
    h.Sum = sum;
    h.T = ((w[0] * z[v[0]] + w[1] * z[v[1]]) + w[2] * z[v[2]]) / sum;
  }
  if (found != 2)
  {
    return false;
  }
  if (hits[1].T < hits[0].T)
  {
    std::swap(hits[0], hits[1]);
  }
  return true;
}

//------------------------------------------------------------------------------
struct Segment
{
  double TIn;
  double TOut;
  vtkIdType Tetra;
  size_t Offset; // of its near then far scalars in the value buffer

  bool operator<(const Segment& o) const
  {
    if (this->TIn != o.TIn)
    {
      return this->TIn < o.TIn;
    }
    if (this->TOut != o.TOut)
    {
      return this->TOut < o.TOut;
    }
    return this->Tetra < o.Tetra;
  }
};

// The view, reduced to what the rays and the binning need.
struct View
{
  bool Parallel;
  int W, H;
  double R[3][3]; // world -> camera rotation (rows: right, up, backwards)
  double T[3];
  double Eye[3];
  double ScaleX, ScaleY; // tangents (perspective) or half sizes (parallel)
  double Cx, Cy;         // window centre

  // Screen coordinate of the centre of pixel column i (row j): the product
  // comes first so that a scale that is a multiple of the size gives exact
  // positions.
  double X(int i) const
  {
    return (this->ScaleX * (2.0 * i + 1.0 - this->W)) / this->W + this->ScaleX * this->Cx;
  }
  double Y(int j) const
  {
    return (this->ScaleY * (2.0 * j + 1.0 - this->H)) / this->H + this->ScaleY * this->Cy;
  }

  // Continuous pixel index of a screen coordinate (inverse of X and Y).
  double PixelX(double x) const
  {
    return ((x / this->ScaleX - this->Cx) * this->W + this->W - 1.0) * 0.5;
  }
  double PixelY(double y) const
  {
    return ((y / this->ScaleY - this->Cy) * this->H + this->H - 1.0) * 0.5;
  }

  void Ray(int i, int j, double o[3], double d[3]) const
  {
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
};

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
  // One pixel of margin for the difference between this projection and the
  // rays, both rounded.
  const double lo[2] = { v.PixelX(xmin) - 1.0, v.PixelY(ymin) - 1.0 };
  const double hi[2] = { v.PixelX(xmax) + 1.0, v.PixelY(ymax) + 1.0 };
  const int size[2] = { v.W, v.H };
  for (int c = 0; c < 2; ++c)
  {
    if (!(hi[c] >= 0.0) || !(lo[c] <= size[c] - 1.0))
    {
      return false; // off screen (or NaN)
    }
    range[2 * c] = lo[c] > 0.0 ? static_cast<int>(std::floor(lo[c])) : 0;
    range[2 * c + 1] = hi[c] < size[c] - 1.0 ? static_cast<int>(std::ceil(hi[c])) : size[c] - 1;
  }
  return true;
}
} // namespace

namespace
{
// Integrators may look at the volume's mapper for its mesh (VTK's
// vtkUnstructuredGridPreIntegration crashes without one; Piecewise's
// pre-integrator sizes its length axis from it). This one renders nothing and
// needs no OpenGL.
class MeshOnlyMapper : public vtkUnstructuredGridVolumeMapper
{
public:
  static MeshOnlyMapper* New();
  vtkTypeMacro(MeshOnlyMapper, vtkUnstructuredGridVolumeMapper);
  void Render(vtkRenderer*, vtkVolume*) override {}
};
vtkStandardNewMacro(MeshOnlyMapper);
} // namespace

//------------------------------------------------------------------------------
class vtkPiecewiseRayCastImageFilter::vtkInternals
{
public:
  // The tetrahedralisation of the input, valid for (Input, InputTime).
  vtkDataSet* Input = nullptr;
  vtkMTimeType InputTime = 0;
  std::vector<vtkIdType> Tetra;     // 4 point ids per tetrahedron
  std::vector<vtkIdType> TetraCell; // source cell of each tetrahedron
  std::vector<double> Points;       // 3 coordinates per point

  vtkNew<vtkVolume> Volume;
  vtkNew<MeshOnlyMapper> Mapper;
  // The mesh given to Mapper: the input itself when it is an unstructured
  // grid, else the tetrahedralisation.
  vtkSmartPointer<vtkUnstructuredGrid> Mesh;
  vtkDataSet* MeshOf = nullptr;
  vtkMTimeType MeshTime = 0;

  void UpdateMesh(vtkDataSet* input)
  {
    if (this->MeshOf == input && this->MeshTime == input->GetMTime() && this->Mesh)
    {
      return;
    }
    this->MeshOf = input;
    this->MeshTime = input->GetMTime();
    this->Mesh = vtkUnstructuredGrid::SafeDownCast(input);
    if (!this->Mesh)
    {
      this->Mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      const vtkIdType np = static_cast<vtkIdType>(this->Points.size() / 3);
      points->SetNumberOfPoints(np);
      for (vtkIdType i = 0; i < np; ++i)
      {
        points->SetPoint(i, &this->Points[3 * i]);
      }
      this->Mesh->SetPoints(points);
      this->Mesh->Allocate(static_cast<vtkIdType>(this->TetraCell.size()));
      for (size_t t = 0; t < this->TetraCell.size(); ++t)
      {
        this->Mesh->InsertNextCell(VTK_TETRA, 4, &this->Tetra[4 * t]);
      }
    }
    this->Mapper->SetInputData(this->Mesh);
    this->Volume->SetMapper(this->Mapper);
  }
};

vtkStandardNewMacro(vtkPiecewiseRayCastImageFilter);
vtkCxxSetObjectMacro(vtkPiecewiseRayCastImageFilter, Camera, vtkCamera);
vtkCxxSetObjectMacro(vtkPiecewiseRayCastImageFilter, VolumeProperty, vtkVolumeProperty);
vtkCxxSetObjectMacro(
  vtkPiecewiseRayCastImageFilter, RayIntegrator, vtkUnstructuredGridVolumeRayIntegrator);

//------------------------------------------------------------------------------
vtkPiecewiseRayCastImageFilter::vtkPiecewiseRayCastImageFilter()
  : Camera(nullptr)
  , ImageSize{ 256, 256 }
  , VolumeProperty(nullptr)
  , RayIntegrator(nullptr)
  , NumberOfSegments(0)
  , NumberOfTetrahedra(0)
  , Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkPiecewiseRayCastImageFilter::~vtkPiecewiseRayCastImageFilter()
{
  this->SetCamera(nullptr);
  this->SetVolumeProperty(nullptr);
  this->SetRayIntegrator(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkPiecewiseRayCastImageFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  if (this->VolumeProperty)
  {
    t = std::max(t, this->VolumeProperty->GetMTime());
  }
  if (this->RayIntegrator)
  {
    t = std::max(t, this->RayIntegrator->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkPiecewiseRayCastImageFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  // Optional so that a missing input reaches RequestData and yields the
  // documented error and zero image.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPiecewiseRayCastImageFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int w = std::max(1, this->ImageSize[0]), h = std::max(1, this->ImageSize[1]);
  const int extent[6] = { 0, w - 1, 0, h - 1, 0, 0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 4);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPiecewiseRayCastImageFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every ray may cross every cell: always ask for the whole input.
  if (inputVector[0]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    // Structured inputs: the whole extent, not the image's.
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayCastImageFilter::UpdateTetrahedra(vtkDataSet* input)
{
  vtkInternals& in = *this->Internals;
  if (in.Input == input && in.InputTime == input->GetMTime())
  {
    return;
  }
  in.Input = input;
  in.InputTime = input->GetMTime();
  in.Tetra.clear();
  in.TetraCell.clear();

  const vtkIdType np = input->GetNumberOfPoints();
  in.Points.resize(3 * static_cast<size_t>(np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    input->GetPoint(i, in.Points.data() + 3 * i);
  }

  const double* pts = in.Points.data();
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
    in.Tetra.insert(in.Tetra.end(), ids, ids + 4);
    in.TetraCell.push_back(cell);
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
}

//------------------------------------------------------------------------------
int vtkPiecewiseRayCastImageFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const int W = std::max(1, this->ImageSize[0]), H = std::max(1, this->ImageSize[1]);
  output->SetExtent(0, W - 1, 0, H - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(W) * H);
  rgba->FillValue(0.0f);
  output->GetPointData()->SetScalars(rgba);
  this->NumberOfSegments = 0;
  this->NumberOfTetrahedra = 0;

  vtkDataSet* input = inputVector[0]->GetNumberOfInformationObjects() > 0
    ? vtkDataSet::GetData(inputVector[0], 0)
    : nullptr;
  if (!input)
  {
    vtkErrorMacro("No input: the image is left empty.");
    return 1;
  }
  if (!this->Camera)
  {
    vtkErrorMacro("No camera: the image is left empty.");
    return 1;
  }
  if (!this->VolumeProperty)
  {
    vtkErrorMacro("No volume property: the image is left empty.");
    return 1;
  }
  if (input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
  {
    return 1; // nothing to see
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, input, association);
  const bool cellScalars = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (!scalars ||
    scalars->GetNumberOfTuples() !=
      (cellScalars ? input->GetNumberOfCells() : input->GetNumberOfPoints()) ||
    (association != vtkDataObject::FIELD_ASSOCIATION_POINTS && !cellScalars))
  {
    vtkErrorMacro("No point or cell scalars to render: the image is left empty.");
    return 1;
  }

  this->UpdateTetrahedra(input);
  vtkInternals& in = *this->Internals;
  const vtkIdType nt = static_cast<vtkIdType>(in.TetraCell.size());
  this->NumberOfTetrahedra = nt;
  if (nt == 0)
  {
    return 1;
  }

  if (!this->RayIntegrator)
  {
    // Created on demand without Modified(): it is what "none" means.
    this->RayIntegrator = vtkPiecewiseLinearIntegrator::New();
    this->RayIntegrator->Register(this);
    this->RayIntegrator->Delete();
  }
  vtkUnstructuredGridVolumeRayIntegrator* integrator = this->RayIntegrator;
  in.Volume->SetProperty(this->VolumeProperty);
  in.UpdateMesh(input);
  integrator->Initialize(in.Volume, scalars);

  // The view.
  View view;
  view.Parallel = this->Camera->GetParallelProjection() != 0;
  view.W = W;
  view.H = H;
  vtkMatrix4x4* m = this->Camera->GetViewTransformMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      view.R[r][c] = m->GetElement(r, c);
    }
    view.T[r] = m->GetElement(r, 3);
  }
  const double aspect = static_cast<double>(W) / H;
  if (view.Parallel)
  {
    view.ScaleY = this->Camera->GetParallelScale();
    view.ScaleX = view.ScaleY * aspect;
  }
  else
  {
    const double tangent =
      std::tan(vtkMath::RadiansFromDegrees(this->Camera->GetViewAngle()) / 2.0);
    if (this->Camera->GetUseHorizontalViewAngle())
    {
      view.ScaleX = tangent;
      view.ScaleY = tangent / aspect;
    }
    else
    {
      view.ScaleY = tangent;
      view.ScaleX = tangent * aspect;
    }
  }
  const double* center = this->Camera->GetWindowCenter();
  view.Cx = center[0];
  view.Cy = center[1];
  if (!(view.ScaleX > 0.0) || !(view.ScaleY > 0.0))
  {
    vtkErrorMacro(
      "Degenerate camera (zero view angle or parallel scale): the image is left empty.");
    return 1;
  }
  // The camera's own position, not -R^T T from the matrix: no rounding.
  const double* position = this->Camera->GetPosition();
  for (int c = 0; c < 3; ++c)
  {
    view.Eye[c] = position[c];
  }

  // Scalars as doubles: per point or per cell.
  const int ncomp = scalars->GetNumberOfComponents();
  const vtkIdType ntuples = scalars->GetNumberOfTuples();
  std::vector<double> values(static_cast<size_t>(ntuples) * ncomp);
  vtkSMPTools::For(0, ntuples, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      for (int c = 0; c < ncomp; ++c)
      {
        values[i * ncomp + c] = scalars->GetComponent(i, c);
      }
    }
  });

  // Binning: camera-space points, pixel ranges, tiles.
  const vtkIdType np = static_cast<vtkIdType>(in.Points.size() / 3);
  std::vector<double> cam(in.Points.size());
  vtkSMPTools::For(0, np, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double* p = in.Points.data() + 3 * i;
      for (int r = 0; r < 3; ++r)
      {
        cam[3 * i + r] =
          view.R[r][0] * p[0] + view.R[r][1] * p[1] + view.R[r][2] * p[2] + view.T[r];
      }
    }
  });
  std::vector<int> ranges(4 * static_cast<size_t>(nt));
  std::vector<char> visible(nt);
  vtkSMPTools::For(0, nt, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType t = begin; t < end; ++t)
    {
      visible[t] = ProjectTetra(view, cam.data(), in.Tetra.data() + 4 * t, ranges.data() + 4 * t);
    }
  });
  const int tilesX = (W + TileSize - 1) / TileSize, tilesY = (H + TileSize - 1) / TileSize;
  std::vector<vtkIdType> tileStart(static_cast<size_t>(tilesX) * tilesY + 1, 0);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    if (!visible[t])
    {
      continue;
    }
    const int* r = ranges.data() + 4 * t;
    for (int ty = r[2] / TileSize; ty <= r[3] / TileSize; ++ty)
    {
      for (int tx = r[0] / TileSize; tx <= r[1] / TileSize; ++tx)
      {
        ++tileStart[ty * tilesX + tx + 1];
      }
    }
  }
  for (size_t k = 1; k < tileStart.size(); ++k)
  {
    tileStart[k] += tileStart[k - 1];
  }
  std::vector<vtkIdType> tileList(static_cast<size_t>(tileStart.back()));
  {
    std::vector<vtkIdType> fill(tileStart.begin(), tileStart.end() - 1);
    for (vtkIdType t = 0; t < nt; ++t) // in order: the lists are deterministic
    {
      if (!visible[t])
      {
        continue;
      }
      const int* r = ranges.data() + 4 * t;
      for (int ty = r[2] / TileSize; ty <= r[3] / TileSize; ++ty)
      {
        for (int tx = r[0] / TileSize; tx <= r[1] / TileSize; ++tx)
        {
          tileList[fill[ty * tilesX + tx]++] = t;
        }
      }
    }
  }

  // Casting, one tile at a time: each listed cell is loaded once for the
  // up to TileSize^2 rays of the tile that its pixel range covers.
  constexpr int TilePixels = TileSize * TileSize;
  struct Scratch
  {
    std::vector<Segment> Segments[TilePixels];
    std::vector<double> Values[TilePixels];
    RayFrame Frames[TilePixels];
    vtkSmartPointer<vtkDoubleArray> Lengths;
    vtkSmartPointer<vtkDataArray> Near;
    vtkSmartPointer<vtkDataArray> Far;
    vtkIdType Count = 0;
  };
  vtkSMPThreadLocal<Scratch> scratch;
  const int scalarType = scalars->GetDataType();
  const bool roundScalars = scalarType != VTK_FLOAT && scalarType != VTK_DOUBLE;
  float* image = rgba->GetPointer(0);
  const double* points = in.Points.data();
  const vtkIdType* tetra = in.Tetra.data();
  const vtkIdType* tetraCell = in.TetraCell.data();
  const double* vals = values.data();

  vtkSMPTools::For(
    0, static_cast<vtkIdType>(tilesX) * tilesY, 1, [&](vtkIdType tileBegin, vtkIdType tileEnd) {
      Scratch& s = scratch.Local();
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
      FaceHit hits[2];
      for (vtkIdType tile = tileBegin; tile < tileEnd; ++tile)
      {
        const int i0 = static_cast<int>(tile % tilesX) * TileSize;
        const int j0 = static_cast<int>(tile / tilesX) * TileSize;
        const int i1 = std::min(W, i0 + TileSize) - 1, j1 = std::min(H, j0 + TileSize) - 1;
        for (int j = j0; j <= j1; ++j)
        {
          for (int i = i0; i <= i1; ++i)
          {
            const int p = (j - j0) * TileSize + (i - i0);
            double o[3], d[3];
            view.Ray(i, j, o, d);
            s.Frames[p].Set(o, d);
            s.Segments[p].clear();
            s.Values[p].clear();
          }
        }
        for (vtkIdType k = tileStart[tile]; k < tileStart[tile + 1]; ++k)
        {
          const vtkIdType t = tileList[k];
          const int* r = ranges.data() + 4 * t;
          const vtkIdType* ids = tetra + 4 * t;
          const int ja = std::max(j0, r[2]), jb = std::min(j1, r[3]);
          const int ia = std::max(i0, r[0]), ib = std::min(i1, r[1]);
          for (int j = ja; j <= jb; ++j)
          {
            for (int i = ia; i <= ib; ++i)
            {
              const int p = (j - j0) * TileSize + (i - i0);
              if (!IntersectTetra(s.Frames[p], points, ids, hits))
              {
                continue;
              }
              const double tIn = hits[0].T, tOut = hits[1].T;
              if (!(tOut > tIn) || !(tOut > 0.0))
              {
                continue;
              }
              std::vector<double>& values = s.Values[p];
              const size_t offset = values.size();
              values.resize(offset + 2 * ncomp);
              double* sn = values.data() + offset;
              double* sf = sn + ncomp;
              if (cellScalars)
              {
                const double* cv = vals + tetraCell[t] * ncomp;
                std::copy(cv, cv + ncomp, sn);
                std::copy(cv, cv + ncomp, sf);
              }
              else
              {
                for (int h = 0; h < 2; ++h)
                {
                  const FaceHit& fh = hits[h];
                  const double* s0 = vals + ids[fh.V[0]] * ncomp;
                  const double* s1 = vals + ids[fh.V[1]] * ncomp;
                  const double* s2 = vals + ids[fh.V[2]] * ncomp;
                  double* dst = h == 0 ? sn : sf;
                  for (int c = 0; c < ncomp; ++c)
                  {
                    dst[c] = ((fh.W[0] * s0[c] + fh.W[1] * s1[c]) + fh.W[2] * s2[c]) / fh.Sum;
                  }
                }
                if (tIn < 0.0)
                {
                  // The eye is inside: the field is linear along the ray.
                  const double u = -tIn / (tOut - tIn);
                  for (int c = 0; c < ncomp; ++c)
                  {
                    sn[c] += u * (sf[c] - sn[c]);
                  }
                }
              }
              s.Segments[p].push_back(Segment{ std::max(tIn, 0.0), tOut, t, offset });
            }
          }
        }
        for (int j = j0; j <= j1; ++j)
        {
          for (int i = i0; i <= i1; ++i)
          {
            const int p = (j - j0) * TileSize + (i - i0);
            std::vector<Segment>& segments = s.Segments[p];
            const std::vector<double>& values = s.Values[p];
            std::sort(segments.begin(), segments.end());
            float color[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
            const size_t n = segments.size();
            // Past alpha 1 nothing behind can show: stop handing segments over.
            for (size_t b = 0; b < n && color[3] < 1.0f; b += BatchSize)
            {
              const int count = static_cast<int>(std::min<size_t>(BatchSize, n - b));
              s.Lengths->SetNumberOfTuples(count);
              s.Near->SetNumberOfTuples(count);
              s.Far->SetNumberOfTuples(count);
              for (int k = 0; k < count; ++k)
              {
                const Segment& seg = segments[b + k];
                s.Lengths->SetValue(k, seg.TOut - seg.TIn);
                const double* sn = values.data() + seg.Offset;
                for (int c = 0; c < ncomp; ++c)
                {
                  double vn = sn[c], vf = sn[ncomp + c];
                  if (roundScalars)
                  {
                    vn = std::floor(vn + 0.5);
                    vf = std::floor(vf + 0.5);
                  }
                  s.Near->SetComponent(k, c, vn);
                  s.Far->SetComponent(k, c, vf);
                }
              }
              integrator->Integrate(s.Lengths, s.Near, s.Far, color);
              s.Count += count;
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
  this->NumberOfSegments = total;
  return 1;
}

//------------------------------------------------------------------------------
void vtkPiecewiseRayCastImageFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "VolumeProperty: " << this->VolumeProperty << "\n";
  os << indent << "RayIntegrator: " << this->RayIntegrator << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "NumberOfTetrahedra: " << this->NumberOfTetrahedra << "\n";
}
