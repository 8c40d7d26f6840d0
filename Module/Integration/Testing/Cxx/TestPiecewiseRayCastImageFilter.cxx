// Tests of vtkPiecewiseRayCastImageFilter on generated data: equality with
// segments computed independently, watertightness on rays through edges and
// vertices, a camera inside the mesh, a non-convex mesh, cell scalars, array
// selection, bad input, the cells skipped where the model is clear,
// determinism across runs and thread counts.
#include "PiecewiseConstantScene.h"
#include "PiecewiseTestSupport.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
bool verbose = false; // --verbose: print the passing checks too
void Check(bool ok, const std::string& what)
{
  if (PiecewiseTest::Check(ok, what) && verbose)
  {
    std::cout << "ok: " << what << "\n";
  }
}

// Counts errors instead of printing them.
using ErrorCounter = PiecewiseTest::EventCounter;

// White emission, constant opacity Tau per unit distance (extinction) on the
// generated cube with a constant field: alpha = 1 - exp(-Tau * chord).
using PiecewiseScene::ConstantScene;
constexpr double Tau = PiecewiseScene::ConstantTau;

// The filter rendering `data` through `camera` at w x h with that property.
vtkSmartPointer<vtkPiecewiseRayCastImageFilter> ConstantFilter(
  vtkDataSet* data, vtkCamera* camera, int w, int h)
{
  vtkNew<vtkVolumeProperty> property;
  PiecewiseScene::ConstantProperty(property);
  auto filter = vtkSmartPointer<vtkPiecewiseRayCastImageFilter>::New();
  filter->SetInputData(data);
  filter->SetCamera(camera);
  filter->SetVolumeProperty(property);
  filter->SetImageSize(w, h);
  return filter;
}

// The same mesh with its points renumbered at random (fixed seed).
vtkSmartPointer<vtkUnstructuredGrid> Shuffled(vtkUnstructuredGrid* grid)
{
  const vtkIdType np = grid->GetNumberOfPoints();
  std::vector<vtkIdType> perm(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    perm[i] = i;
  }
  std::mt19937 random(12345);
  std::shuffle(perm.begin(), perm.end(), random);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  vtkDataArray* old = grid->GetPointData()->GetScalars();
  vtkNew<vtkDoubleArray> field;
  field->SetName(old->GetName());
  field->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    points->SetPoint(perm[i], grid->GetPoint(i));
    field->SetValue(perm[i], old->GetTuple1(i));
  }
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(points);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    grid->GetCellPoints(c, npts, ids);
    std::vector<vtkIdType> mapped(npts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      mapped[k] = perm[ids[k]];
    }
    out->InsertNextCell(grid->GetCellType(c), npts, mapped.data());
  }
  out->GetPointData()->SetScalars(field);
  return out;
}

using PiecewiseTest::Num;

std::vector<float> Render(vtkPiecewiseRayCastImageFilter* filter)
{
  filter->Modified();
  filter->Update();
  vtkImageData* image = filter->GetOutput();
  vtkFloatArray* rgba = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  std::vector<float> out;
  if (!rgba || rgba->GetNumberOfComponents() != 4 || std::strcmp(rgba->GetName(), "RGBA") != 0)
  {
    Check(false, "output has a 4-component float array RGBA as active scalars");
    return out;
  }
  out.assign(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * rgba->GetNumberOfTuples());
  return out;
}

void Sub(const double a[3], const double b[3], double r[3])
{
  for (int c = 0; c < 3; ++c)
  {
    r[c] = a[c] - b[c];
  }
}
double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
void Cross(const double a[3], const double b[3], double r[3])
{
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}
void Normalize(double a[3])
{
  const double n = std::sqrt(Dot(a, a));
  for (int c = 0; c < 3; ++c)
  {
    a[c] /= n;
  }
}

// The ray of pixel (i, j), from the camera's parameters (not its matrices).
void PixelRay(vtkCamera* camera, int w, int h, int i, int j, double o[3], double d[3])
{
  const bool parallel = camera->GetParallelProjection() != 0;
  PiecewiseScene::PixelRay(camera->GetPosition(), camera->GetFocalPoint(), camera->GetViewUp(),
    parallel, parallel ? camera->GetParallelScale() : camera->GetViewAngle(), w, h, i, j, o, d);
}
using PiecewiseScene::Chord;

// Independent reference for a small grid of tetrahedra with one-component
// point scalars: Cyrus-Beck clipping of the ray by the four face planes,
// scalars by solving for barycentric coordinates, one Integrate() call.
float ReferenceAlphaAndColor(vtkUnstructuredGrid* grid, vtkDataArray* s,
  vtkUnstructuredGridVolumeRayIntegrator* integrator, const double o[3], const double d[3],
  float color[4])
{
  struct Seg
  {
    double t0, t1, s0, s1;
  };
  std::vector<Seg> segs;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    grid->GetCellPoints(c, npts, ids);
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      grid->GetPoint(ids[k], p[k]);
    }
    double tin = 0.0, tout = 1e300;
    bool miss = false;
    for (int f = 0; f < 4 && !miss; ++f)
    {
      const int a = (f + 1) % 4, b = (f + 2) % 4, e = (f + 3) % 4;
      double u[3], v[3], n[3], w[3];
      Sub(p[b], p[a], u);
      Sub(p[e], p[a], v);
      Cross(u, v, n);
      Sub(p[f], p[a], w);
      if (Dot(n, w) > 0.0)
      {
        for (double& x : n)
        {
          x = -x; // outward
        }
      }
      double q[3];
      Sub(p[a], o, q);
      const double den = Dot(n, d), num = Dot(n, q);
      if (den == 0.0)
      {
        miss = num < 0.0;
      }
      else if (den < 0.0)
      {
        tin = std::max(tin, num / den);
      }
      else
      {
        tout = std::min(tout, num / den);
      }
    }
    if (miss || !(tout > tin))
    {
      continue;
    }
    auto field = [&](double t) {
      double x[3], e1[3], e2[3], e3[3], r[3], m[3];
      for (int k = 0; k < 3; ++k)
      {
        x[k] = o[k] + t * d[k];
      }
      Sub(p[1], p[0], e1);
      Sub(p[2], p[0], e2);
      Sub(p[3], p[0], e3);
      Sub(x, p[0], r);
      Cross(e2, e3, m);
      const double det = Dot(e1, m);
      double l1 = Dot(r, m) / det;
      Cross(r, e3, m);
      double l2 = Dot(e1, m) / det;
      Cross(e2, r, m);
      double l3 = Dot(e1, m) / det;
      return (1 - l1 - l2 - l3) * s->GetTuple1(ids[0]) + l1 * s->GetTuple1(ids[1]) +
        l2 * s->GetTuple1(ids[2]) + l3 * s->GetTuple1(ids[3]);
    };
    segs.push_back({ tin, tout, field(tin), field(tout) });
  }
  std::sort(segs.begin(), segs.end(), [](const Seg& a, const Seg& b) { return a.t0 < b.t0; });
  vtkNew<vtkDoubleArray> lengths, nearS, farS;
  for (const Seg& g : segs)
  {
    lengths->InsertNextValue(g.t1 - g.t0);
    nearS->InsertNextValue(g.s0);
    farS->InsertNextValue(g.s1);
  }
  color[0] = color[1] = color[2] = color[3] = 0.0f;
  if (!segs.empty())
  {
    integrator->Integrate(lengths, nearS, farS, color);
  }
  return color[3];
}

// 1. A few tetrahedra against the independent reference.
void TestReference()
{
  vtkNew<vtkPoints> points;
  const double p[6][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 0, -1 },
    { 0.3, -1, 0.4 } };
  for (const auto& x : p)
  {
    points->InsertNextPoint(x);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  // Both orientations, and a third cell behind the face y = 0.
  const vtkIdType cells[3][4] = { { 0, 1, 2, 3 }, { 0, 2, 1, 4 }, { 0, 1, 3, 5 } };
  for (const auto& c : cells)
  {
    grid->InsertNextCell(VTK_TETRA, 4, c);
  }
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (double v : { 0.2, 0.9, 0.5, 0.7, 0.35, 0.05 })
  {
    s->InsertNextValue(v);
  }
  grid->GetPointData()->SetScalars(s);

  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  vtkNew<vtkPiecewiseLinearIntegrator> integrator;
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);
  integrator->Initialize(volume, s);

  vtkNew<vtkCamera> camera;
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputData(grid);
  filter->SetCamera(camera);
  filter->SetVolumeProperty(property);
  filter->SetRayIntegrator(integrator);

  struct Setup
  {
    bool parallel;
    double pos[3], fp[3], up[3], scale;
    int w, h;
  };
  const Setup setups[] = {
    { true, { 0, 0, 5 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.0, 8, 8 },             // along -z, closed form
    { true, { 0.3, -4, 2.5 }, { 0.4, 0.3, 0 }, { 0, 0, 1 }, 1.3, 24, 20 },  // oblique parallel
    { false, { 2.0, 1.5, 3.0 }, { 0.3, 0.3, 0 }, { 0, 1, 0 }, 0, 20, 24 },  // perspective
    { false, { 0.2, 0.2, 0.3 }, { 0.5, 0.6, -2 }, { 0, 1, 0 }, 0, 16, 16 }, // eye inside a cell
  };
  int setupIndex = 0;
  for (const Setup& st : setups)
  {
    camera->SetPosition(st.pos);
    camera->SetFocalPoint(st.fp);
    camera->SetViewUp(st.up);
    camera->SetParallelProjection(st.parallel);
    camera->SetParallelScale(st.scale);
    camera->SetViewAngle(40);
    filter->SetImageSize(st.w, st.h);
    const std::vector<float> img = Render(filter);
    double worst = 0.0;
    int hit = 0;
    // The rays follow VTK's own projection: a point on the ray of pixel
    // (i, j) lands on that pixel's centre in normalised device coordinates.
    double ndcError = 0.0;
    vtkMatrix4x4* projection =
      camera->GetCompositeProjectionTransformMatrix(double(st.w) / st.h, -1, 1);
    for (int j = 0; j < st.h; j += 3)
    {
      for (int i = 0; i < st.w; i += 5)
      {
        double o[3], d[3];
        PixelRay(camera, st.w, st.h, i, j, o, d);
        const double x[4] = { o[0] + 2 * d[0], o[1] + 2 * d[1], o[2] + 2 * d[2], 1.0 };
        double ndc[4];
        projection->MultiplyPoint(x, ndc);
        ndcError = std::max(ndcError, std::abs(ndc[0] / ndc[3] - (2.0 * i + 1) / st.w + 1));
        ndcError = std::max(ndcError, std::abs(ndc[1] / ndc[3] - (2.0 * j + 1) / st.h + 1));
      }
    }
    Check(ndcError < 1e-12, "pixel rays match VTK's projection, error " + Num(ndcError));
    for (int j = 0; j < st.h; ++j)
    {
      for (int i = 0; i < st.w; ++i)
      {
        double o[3], d[3];
        PixelRay(camera, st.w, st.h, i, j, o, d);
        float ref[4];
        ReferenceAlphaAndColor(grid, s, integrator, o, d, ref);
        if (setupIndex == 0 && o[1] > 0)
        {
          // Closed form along -z through the two cells above y = 0.
          const double x = o[0], y = o[1];
          float cf[4] = { 0, 0, 0, 0 };
          if (x > 0 && y > 0 && x + y < 1)
          {
            const double l = 1 - x - y;
            const double top = 0.2 + 0.7 * x + 0.3 * y + 0.5 * l;
            const double mid = 0.2 + 0.7 * x + 0.3 * y;
            const double bottom = mid - (0.2 - 0.35) * l;
            vtkNew<vtkDoubleArray> len, nr, fr;
            len->InsertNextValue(l);
            len->InsertNextValue(l);
            nr->InsertNextValue(top);
            nr->InsertNextValue(mid);
            fr->InsertNextValue(mid);
            fr->InsertNextValue(bottom);
            integrator->Integrate(len, nr, fr, cf);
          }
          for (int c = 0; c < 4; ++c)
          {
            worst = std::max(worst, double(std::abs(cf[c] - ref[c])));
          }
        }
        const float* px = img.data() + 4 * (j * st.w + i);
        hit += px[3] > 0;
        for (int c = 0; c < 4; ++c)
        {
          worst = std::max(worst, double(std::abs(px[c] - ref[c])));
        }
      }
    }
    Check(worst <= 1e-6,
      "setup " + std::to_string(setupIndex) + ": filter equals the reference, worst " + Num(worst));
    Check(hit > 4, "setup " + std::to_string(setupIndex) + ": rays hit the cells");
    ++setupIndex;
  }
}

// Alpha of every pixel against 1 - exp(-Tau * chord(o, d)).
double WorstAgainstChords(vtkPiecewiseRayCastImageFilter* filter, vtkCamera* camera,
  const std::vector<std::vector<double>>& boxes, int* boundary = nullptr)
{
  const std::vector<float> img = Render(filter);
  int size[2];
  filter->GetImageSize(size);
  double worst = 0.0;
  for (int j = 0; j < size[1]; ++j)
  {
    for (int i = 0; i < size[0]; ++i)
    {
      double o[3], d[3];
      PixelRay(camera, size[0], size[1], i, j, o, d);
      double chord = 0.0;
      for (const auto& b : boxes)
      {
        chord += Chord(o, d, b.data(), b.data() + 3);
      }
      const double expected = 1.0 - std::exp(-Tau * chord);
      const double a = img[4 * (j * size[0] + i) + 3];
      if (boundary && boundary[j * size[0] + i])
      {
        // On the surface: counted inside or outside, never half.
        const double full = 1.0 - std::exp(-Tau * 2.0);
        worst = std::max(worst, std::min(std::abs(a), std::abs(a - full)));
      }
      else
      {
        worst = std::max(worst, std::abs(a - expected));
      }
    }
  }
  return worst;
}

// 2. Watertightness: rays along grid lines through edges and vertices.
void TestWatertight()
{
  auto grid = ConstantScene(4); // grid lines every 0.5
  vtkNew<vtkCamera> camera;
  // 21 pixels, scale 21/16: centres at (i - 10) / 8, exactly on every grid
  // line (i = 2, 6, ..., 18) and between them.
  const int n = 21;
  auto filter = ConstantFilter(grid, camera, n, n);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(21.0 / 16.0);
  const std::vector<std::vector<double>> cube = { { -1, -1, -1, 1, 1, 1 } };
  std::vector<int> boundary(n * n, 0);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const bool onI = (i == 2 || i == 18) && j >= 2 && j <= 18;
      const bool onJ = (j == 2 || j == 18) && i >= 2 && i <= 18;
      boundary[j * n + i] = onI || onJ;
    }
  }
  struct Axis
  {
    double pos[3], up[3];
  };
  const Axis axes[] = { { { 0, 0, 5 }, { 0, 1, 0 } }, { { 5, 0, 0 }, { 0, 0, 1 } },
    { { 0, -5, 0 }, { 1, 0, 0 } } };
  for (const Axis& a : axes)
  {
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(a.pos);
    camera->SetViewUp(a.up);
    for (int shuffled = 0; shuffled < 2; ++shuffled)
    {
      // The tie-break follows the point ids: renumbering must not matter.
      vtkSmartPointer<vtkUnstructuredGrid> input = shuffled ? Shuffled(grid) : grid;
      filter->SetInputData(input);
      const double worst = WorstAgainstChords(filter, camera, cube, boundary.data());
      Check(worst <= 1e-6,
        std::string("axis-aligned rays through edges and vertices") +
          (shuffled ? " (shuffled ids)" : "") + ": alpha = 1 - exp(-2 tau), worst " + Num(worst));
    }
  }
  filter->SetInputData(grid);
  // Tilted: generic rays, analytic chords near the silhouette too.
  camera->SetPosition(0, 0, 5);
  camera->SetViewUp(0, 1, 0);
  camera->Azimuth(0.3);
  camera->Elevation(0.2);
  double worst = WorstAgainstChords(filter, camera, cube);
  Check(worst <= 1e-5, "tilted parallel camera: chords, worst " + Num(worst));
  // Cell scalars behave the same.
  filter->SetInputData(ConstantScene(4, true));
  worst = WorstAgainstChords(filter, camera, cube);
  Check(worst <= 1e-5, "constant cell scalars: chords, worst " + Num(worst));
  Check(filter->GetNumberOfSegments() > 0, "segments are counted");
}

// 3. Perspective camera inside the mesh, also exactly at a mesh vertex.
void TestInside()
{
  vtkNew<vtkCamera> camera;
  auto filter = ConstantFilter(ConstantScene(4), camera, 24, 18);
  camera->SetViewAngle(70);
  const std::vector<std::vector<double>> cube = { { -1, -1, -1, 1, 1, 1 } };
  const double eyes[2][3] = { { 0.13, -0.21, 0.37 }, { 0.5, 0.0, -0.5 } };
  for (const auto& eye : eyes)
  {
    camera->SetPosition(eye);
    camera->SetFocalPoint(eye[0] + 0.4, eye[1] + 0.35, eye[2] - 1.0);
    camera->SetViewUp(0, 1, 0);
    const double worst = WorstAgainstChords(filter, camera, cube);
    Check(worst <= 1e-5,
      "eye inside at (" + std::to_string(eye[0]) + ", " + std::to_string(eye[1]) + ", " +
        std::to_string(eye[2]) + "): distance to the boundary, worst " + Num(worst));
  }
}

// 4. Non-convex: two separate cubes, one mesh.
void TestTwoCubes()
{
  auto a = ConstantScene(2);
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  const vtkIdType np = a->GetNumberOfPoints();
  for (int copy = 0; copy < 2; ++copy)
  {
    for (vtkIdType i = 0; i < np; ++i)
    {
      double p[3];
      a->GetPoint(i, p);
      points->InsertNextPoint(p[0] + 3.0 * copy, p[1] + 0.5 * copy, p[2]);
    }
  }
  grid->SetPoints(points);
  for (int copy = 0; copy < 2; ++copy)
  {
    for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      a->GetCellPoints(c, npts, ids);
      vtkIdType shifted[4];
      for (int k = 0; k < 4; ++k)
      {
        shifted[k] = ids[k] + copy * np;
      }
      grid->InsertNextCell(VTK_TETRA, 4, shifted);
    }
  }
  vtkNew<vtkDoubleArray> field;
  field->SetName("Field");
  field->SetNumberOfTuples(2 * np);
  field->FillValue(0.5);
  grid->GetPointData()->SetScalars(field);

  vtkNew<vtkCamera> camera;
  camera->SetPosition(9, 0.3, 0.4);
  camera->SetFocalPoint(0.5, 0.2, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  auto filter = ConstantFilter(grid, camera, 40, 30);
  const std::vector<std::vector<double>> boxes = { { -1, -1, -1, 1, 1, 1 },
    { 2, -0.5, -1, 4, 1.5, 1 } };
  const double worst = WorstAgainstChords(filter, camera, boxes);
  Check(worst <= 1e-5, "two cubes: 1 - exp(-tau (chord1 + chord2)), worst " + Num(worst));
}

// 4a. Early termination: down a column of 200 voxels (20 units long, each
// split into tetrahedra, about 2.5 segments per voxel), opacity 2.4 per
// unit length. The adaptive integrator's stop alpha, 1 - Tolerance / 4 for
// white light, is reached at optical depth 8.3 (3.5 units, ~90 segments),
// within the walk's first batch of 128; the exact integrator's float alpha
// 1 at depth 16.6 (6.9 units, ~170 segments), in its second. So the
// adaptive integrator walks fewer segments, and its image stays within its
// tolerance of the exact one.
void TestEarlyStop()
{
  vtkNew<vtkImageData> column;
  column->SetDimensions(3, 3, 201);
  column->SetSpacing(0.1, 0.1, 0.1);
  column->SetOrigin(-0.1, -0.1, 0.0);
  vtkNew<vtkDoubleArray> field;
  field->SetName("Field");
  field->SetNumberOfTuples(column->GetNumberOfPoints());
  field->FillValue(0.5);
  column->GetPointData()->SetScalars(field);
  vtkNew<vtkDataSetTriangleFilter> split;
  split->SetInputData(column);
  split->Update();
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.013, 0.007, -5);
  camera->SetFocalPoint(0.013, 0.007, 10);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.09); // every ray inside the column's +-0.1
  auto filter = ConstantFilter(split->GetOutput(), camera, 12, 12);
  filter->GetVolumeProperty()->SetScalarOpacityUnitDistance(1.0 / 3.0); // tau 2.4
  vtkNew<vtkPiecewiseLinearIntegrator> exact;
  filter->SetRayIntegrator(exact);
  const std::vector<float> reference = Render(filter);
  const vtkIdType all = filter->GetNumberOfSegments();
  vtkNew<vtkPiecewiseAdaptiveIntegrator> adaptive;
  filter->SetRayIntegrator(adaptive);
  const std::vector<float> image = Render(filter);
  const vtkIdType stopped = filter->GetNumberOfSegments();
  double worst = 0.0, opaque = 1.0;
  for (size_t k = 0; k < image.size() && image.size() == reference.size(); ++k)
  {
    worst = std::max(worst, static_cast<double>(std::abs(image[k] - reference[k])));
    opaque = k % 4 == 3 ? std::min(opaque, static_cast<double>(reference[k])) : opaque;
  }
  std::cout << "early stop: " << stopped << " of " << all << " segments, worst " << worst << "\n";
  Check(!image.empty() && image.size() == reference.size() && opaque == 1.0,
    "every ray down the column ends opaque, least alpha " + Num(opaque));
  Check(stopped > 0 && 3 * stopped < 2 * all,
    "the adaptive integrator's stop alpha ends the walks early: " + std::to_string(stopped) +
      " of " + std::to_string(all) + " segments");
  Check(worst <= adaptive->GetTolerance(),
    "and the image stays within its tolerance of the exact one, worst " + Num(worst));
  Check(adaptive->GetStopAlpha() < 1.0 - 1e-4 && exact->GetStopAlpha() > 1.0 - 1e-8,
    "the stop alphas: 1 - Tolerance / 4 and 1 - 1e-9");
}

// 4b. Other cells: a hexahedron is split, a triangle and a flat tetrahedron
// add nothing.
void TestCellTypes()
{
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 2; ++k)
  {
    // VTK hexahedron order: bottom face counter-clockwise, then the top.
    const double z = k ? 1.0 : -1.0;
    points->InsertNextPoint(-1, -1, z);
    points->InsertNextPoint(1, -1, z);
    points->InsertNextPoint(1, 1, z);
    points->InsertNextPoint(-1, 1, z);
  }
  points->InsertNextPoint(0.5, 0.5, 0.0); // 8, for the flat tetrahedron
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  const vtkIdType hex[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  const vtkIdType tri[3] = { 0, 2, 6 };
  grid->InsertNextCell(VTK_TRIANGLE, 3, tri);
  const vtkIdType flat[4] = { 0, 2, 4, 6 }; // in the plane x = y
  grid->InsertNextCell(VTK_TETRA, 4, flat);
  vtkNew<vtkDoubleArray> field;
  field->SetName("Field");
  field->SetNumberOfTuples(9);
  field->FillValue(0.5);
  field->SetValue(8, 1e6); // would show if the flat cell counted
  grid->GetPointData()->SetScalars(field);

  vtkNew<vtkCamera> camera;
  camera->SetPosition(2.2, 3.1, 4.5);
  camera->SetFocalPoint(0.1, 0, 0);
  camera->SetViewAngle(40);
  auto filter = ConstantFilter(grid, camera, 30, 30);
  const double worst =
    WorstAgainstChords(filter, camera, std::vector<std::vector<double>>{ { -1, -1, -1, 1, 1, 1 } });
  Check(worst <= 1e-5, "hexahedron split into tetrahedra: chords, worst " + Num(worst));
  Check(filter->GetNumberOfTetrahedra() >= 5 && filter->GetNumberOfTetrahedra() <= 6,
    "triangle and flat tetrahedron ignored, tetrahedra " +
      std::to_string(filter->GetNumberOfTetrahedra()));
}

// The generated scene at resolution 4, its property and one camera, into
// `filter`.
void SetUpScene(vtkPiecewiseRayCastImageFilter* filter, vtkPiecewiseSceneSource* scene,
  vtkCamera* camera, vtkVolumeProperty* property)
{
  camera->SetPosition(2.5, 1.8, 3.5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewAngle(35);
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  scene->SetResolution(4);
  filter->SetInputConnection(scene->GetOutputPort());
  filter->SetCamera(camera);
  filter->SetVolumeProperty(property);
}

// 5. Cell scalars of the real field, array selection, bad input.
void TestInputs()
{
  vtkNew<vtkCamera> camera;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseSceneSource> scene;
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  SetUpScene(filter, scene, camera, property);
  scene->CellScalarsOn();
  filter->SetImageSize(32, 32);
  std::vector<float> img = Render(filter);
  int lit = 0;
  bool sane = true;
  for (size_t k = 0; k < img.size(); k += 4)
  {
    lit += img[k + 3] > 0.01f;
    sane = sane && img[k + 3] >= 0 && img[k + 3] <= 1 && std::isfinite(img[k]);
  }
  Check(lit > 50 && sane, "cell scalars of the scene render, lit pixels " + std::to_string(lit));
  Check(filter->GetRayIntegrator() != nullptr &&
      filter->GetRayIntegrator()->IsA("vtkPiecewiseLinearIntegrator"),
    "default integrator is a vtkPiecewiseLinearIntegrator");

  // Array selection: the active scalars are junk, the selected one constant.
  auto grid = ConstantScene(2);
  vtkNew<vtkDoubleArray> junk;
  junk->SetName("Junk");
  junk->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < junk->GetNumberOfTuples(); ++i)
  {
    junk->SetValue(i, (i % 7) / 7.0);
  }
  // Keep it alive: replacing the active scalars removes it from the data.
  vtkSmartPointer<vtkDataArray> constant = grid->GetPointData()->GetScalars();
  constant->SetName("Constant");
  grid->GetPointData()->SetScalars(junk);
  grid->GetPointData()->AddArray(constant);
  filter->SetInputData(grid);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Constant");
  vtkNew<vtkVolumeProperty> constantProperty;
  PiecewiseScene::ConstantProperty(constantProperty);
  filter->SetVolumeProperty(constantProperty);
  const double worst =
    WorstAgainstChords(filter, camera, std::vector<std::vector<double>>{ { -1, -1, -1, 1, 1, 1 } });
  Check(worst <= 1e-5, "SetInputArrayToProcess selects the array, worst " + Num(worst));

  vtkNew<ErrorCounter> errors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  auto allZero = [&](const std::vector<float>& v, size_t n) {
    return v.size() == 4 * n && std::all_of(v.begin(), v.end(), [](float x) { return x == 0; });
  };
  filter->SetImageSize(7, 5);
  vtkNew<vtkUnstructuredGrid> empty;
  filter->SetInputData(empty);
  img = Render(filter);
  Check(allZero(img, 35) && errors->Count == 0, "empty input: zero image, no error");

  filter->SetInputData(grid);
  filter->SetVolumeProperty(nullptr);
  img = Render(filter);
  Check(allZero(img, 35) && errors->Count == 1, "missing property: error and zero image");
  filter->SetVolumeProperty(property);
  filter->SetCamera(nullptr);
  img = Render(filter);
  Check(allZero(img, 35) && errors->Count == 2, "missing camera: error and zero image");

  vtkNew<vtkPiecewiseRayCastImageFilter> lonely;
  lonely->AddObserver(vtkCommand::ErrorEvent, errors);
  lonely->SetCamera(camera);
  lonely->SetVolumeProperty(property);
  lonely->SetImageSize(3, 4);
  img = Render(lonely);
  Check(allZero(img, 12) && errors->Count == 3, "missing input: error and zero image");
}

// 5a. The output's array is reused from image to image, but only when
// nothing else holds it: an array the caller keeps is never written again,
// and an image with nothing to cast is cleared even in a reused array.
void TestImageArray()
{
  vtkNew<vtkCamera> camera;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseSceneSource> scene;
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  SetUpScene(filter, scene, camera, property);
  filter->SetImageSize(24, 20);
  auto array = [&filter]() {
    return vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetScalars());
  };
  const std::vector<float> first = Render(filter);
  vtkSmartPointer<vtkFloatArray> held = array();
  camera->Azimuth(40.0);
  const std::vector<float> second = Render(filter);
  Check(first != second, "a turned camera gives another image");
  Check(array() != held.Get() && held->GetNumberOfTuples() == 24 * 20 &&
      std::equal(first.begin(), first.end(), held->GetPointer(0)),
    "an array the caller holds keeps its image");
  vtkFloatArray* current = array();
  held = nullptr;
  camera->Azimuth(40.0);
  const std::vector<float> third = Render(filter);
  vtkNew<vtkPiecewiseRayCastImageFilter> fresh;
  fresh->SetInputConnection(scene->GetOutputPort());
  fresh->SetCamera(camera);
  fresh->SetVolumeProperty(property);
  fresh->SetImageSize(24, 20);
  const bool reused = array() == current;
  Check(reused, "an array nobody else holds is reused");
  Check(third == Render(fresh) && third != second, "the reused array has the new image in full");
  vtkNew<ErrorCounter> errors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->SetVolumeProperty(nullptr);
  const std::vector<float> none = Render(filter);
  Check(array() == current && errors->Count == 1 &&
      std::all_of(none.begin(), none.end(), [](float x) { return x == 0.0f; }),
    "no property: the reused array is cleared");
  filter->SetVolumeProperty(property);
  filter->SetImageSize(16, 16);
  const std::vector<float> smaller = Render(filter);
  Check(smaller.size() == 4 * 16 * 16 && array()->GetNumberOfTuples() == 16 * 16,
    "a new size gets an array of that size");
}

// 5b. The tetrahedra whose scalars all lie where the opacity is 0 add
// nothing (vtkPiecewiseRayIntegrator::IsClear): the filter walks through
// them without handing them over. The image must be the one the same
// integrator gives when the filter cannot skip them, bit for bit, for every
// integrator, through the walk (eye outside) and the binned path (eye
// inside), point and cell scalars, and again after the opacity changes (the
// skipped cells are kept per model).
void TestClearCells()
{
  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(8);
  vtkNew<vtkPointDataToCellData> toCells;
  toCells->SetInputConnection(scene->GetOutputPort());
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property); // opacity 0 below 0.1
  vtkNew<vtkCamera> camera;
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetCamera(camera);
  filter->SetVolumeProperty(property);
  filter->SetImageSize(48, 40);
  // The reference: the same integrator behind one the filter cannot see into.
  vtkNew<PiecewiseTest::ForwardingIntegrator> forward;
  auto same = [](const std::vector<float>& a, const std::vector<float>& b) {
    return !a.empty() && a.size() == b.size() && std::memcmp(a.data(), b.data(), 4 * a.size()) == 0;
  };
  const double eyes[2][3] = { { 3.0, 2.0, 4.0 }, { 0.1, -0.2, 0.3 } };
  for (int cells = 0; cells < 2; ++cells)
  {
    filter->SetInputConnection(cells ? toCells->GetOutputPort() : scene->GetOutputPort());
    for (int e = 0; e < 2; ++e)
    {
      camera->SetPosition(eyes[e][0], eyes[e][1], eyes[e][2]);
      camera->SetFocalPoint(e ? 0.5 : 0.0, 0.0, e ? -0.5 : 0.0);
      camera->SetViewUp(0, 1, 0);
      camera->SetViewAngle(e ? 80 : 30);
      const std::string where = std::string(cells ? "cell" : "point") + " scalars, eye " +
        (e ? "inside" : "outside");
      for (int k = 0; k < vtkPiecewiseRayIntegrator::GetNumberOfIntegratorNames(); ++k)
      {
        const char* name = vtkPiecewiseRayIntegrator::GetIntegratorName(k);
        vtkSmartPointer<vtkPiecewiseRayIntegrator> integrator =
          vtkSmartPointer<vtkPiecewiseRayIntegrator>::Take(
            vtkPiecewiseRayIntegrator::NewByName(name));
        forward->Inner = integrator;
        filter->SetRayIntegrator(forward);
        const std::vector<float> all = Render(filter);
        const vtkIdType allSegments = filter->GetNumberOfSegments();
        filter->SetRayIntegrator(integrator);
        const std::vector<float> skipped = Render(filter);
        const vtkIdType fewer = filter->GetNumberOfSegments();
        // Full pre-integration's tables are not promised to give exactly 0.
        const bool skips = integrator->IsClear(0.0, 0.05);
        Check(same(all, skipped),
          where + ", " + name + ": the same image with and without the clear cells");
        Check(skips == (std::strcmp(name, "Pre") != 0),
          where + ", " + name + ": says its model is clear below 0.1 unless tabulated");
        Check(skips ? fewer < allSegments && fewer > 0 : fewer == allSegments,
          where + ", " + name + ": " + std::to_string(fewer) + " of " +
            std::to_string(allSegments) + " segments handed over");
      }
    }
  }
  // Opacity everywhere: nothing is clear any more, and the image follows.
  filter->SetInputConnection(scene->GetOutputPort());
  camera->SetPosition(3.0, 2.0, 4.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewAngle(30);
  vtkNew<vtkPiecewiseAdaptiveIntegrator> adaptive;
  filter->SetRayIntegrator(adaptive);
  const std::vector<float> before = Render(filter);
  const vtkIdType beforeSegments = filter->GetNumberOfSegments();
  property->GetScalarOpacity()->AddPoint(0.0, 0.3);
  const std::vector<float> after = Render(filter);
  const vtkIdType afterSegments = filter->GetNumberOfSegments();
  forward->Inner = adaptive;
  filter->SetRayIntegrator(forward);
  const std::vector<float> reference = Render(filter);
  Check(same(after, reference) && !same(before, after) &&
      afterSegments == filter->GetNumberOfSegments() && beforeSegments < afterSegments,
    "after the opacity changes, no cell is skipped and the image is the unskipped one (" +
      std::to_string(beforeSegments) + " then " + std::to_string(afterSegments) + " segments)");
}

// 6. Determinism across runs and thread counts; timing of the default scene.
void TestDeterminism(int repeats)
{
  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(8);
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(3.0, 2.0, 4.0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewAngle(30);
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputConnection(scene->GetOutputPort());
  filter->SetCamera(camera);
  filter->SetVolumeProperty(property);
  filter->SetImageSize(96, 80);
  const std::vector<float> a = Render(filter);
  const std::vector<float> b = Render(filter);
  // The benchmark configuration: resolution 16, 256 x 256, linear integrator.
  // (before any LocalScope, which may leave the thread count behind)
  scene->SetResolution(16);
  filter->SetImageSize(256, 256);
  Render(filter); // tetrahedralisation and integrator set-up
  double ms = 1e300, cpu = 1e300;
  for (int run = 0; run < repeats; ++run)
  {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    Render(filter);
    cpu = std::min(cpu, 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC);
    ms = std::min(
      ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  const vtkIdType n = filter->GetNumberOfSegments();
  std::cout << "Resolution 16, 256x256: " << ms << " ms (" << cpu << " ms CPU), " << n
            << " segments, " << 1e6 * ms / std::max<vtkIdType>(n, 1) << " ns per segment, "
            << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads\n";
  scene->SetResolution(8);
  filter->SetImageSize(96, 80);
  std::vector<float> c;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1 }, [&]() { c = Render(filter); });
  Check(!a.empty() && a.size() == b.size() && std::memcmp(a.data(), b.data(), 4 * a.size()) == 0,
    "two runs are bitwise identical");
  Check(a.size() == c.size() && std::memcmp(a.data(), c.data(), 4 * a.size()) == 0,
    "one thread and many give bitwise identical images");
}
} // namespace

int TestPiecewiseRayCastImageFilter(int argc, char* argv[])
{
  int repeats = 1;
  for (int i = 1; i < argc; ++i)
  {
    verbose = verbose || std::strcmp(argv[i], "--verbose") == 0;
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc)
    {
      repeats = std::max(1, std::atoi(argv[++i])); // best of N timed renders
    }
  }
  std::cout << "threads: " << vtkSMPTools::GetEstimatedNumberOfThreads() << " ("
            << vtkSMPTools::GetBackend() << ")\n";
  TestReference();
  TestWatertight();
  TestInside();
  TestTwoCubes();
  TestEarlyStop();
  TestCellTypes();
  TestInputs();
  TestImageArray();
  TestClearCells();
  TestDeterminism(repeats);
  return PiecewiseTest::Result();
}
