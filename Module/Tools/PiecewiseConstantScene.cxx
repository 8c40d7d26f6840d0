// The constant-opacity scene of the analytic chords and the rays that
// measure them (PiecewiseConstantScene.h).
#include "PiecewiseConstantScene.h"

#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace PiecewiseScene
{
//------------------------------------------------------------------------------
vtkSmartPointer<vtkUnstructuredGrid> GeneratedScene(int n, bool cells)
{
  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(n);
  scene->SetCellScalars(cells);
  scene->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(scene->GetOutput());
  return grid;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkUnstructuredGrid> ConstantScene(int n, bool cells)
{
  auto grid = GeneratedScene(n, cells);
  vtkNew<vtkDoubleArray> field;
  field->SetName("Field");
  field->SetNumberOfTuples(cells ? grid->GetNumberOfCells() : grid->GetNumberOfPoints());
  field->FillValue(0.5);
  if (cells)
  {
    grid->GetCellData()->SetScalars(field);
  }
  else
  {
    grid->GetPointData()->SetScalars(field);
  }
  return grid;
}

//------------------------------------------------------------------------------
void ConstantProperty(vtkVolumeProperty* p)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, ConstantTau);
  opacity->AddPoint(1.0, ConstantTau);
  p->SetColor(color);
  p->SetScalarOpacity(opacity);
  p->SetScalarOpacityUnitDistance(1.0);
  p->SetInterpolationTypeToLinear();
}

//------------------------------------------------------------------------------
void PixelRay(const double position[3], const double focal[3], const double up[3],
  bool parallel, double scaleOrAngle, int w, int h, int i, int j, double o[3], double d[3])
{
  auto sub = [](const double* a, const double* b, double* r) {
    for (int c = 0; c < 3; ++c)
    {
      r[c] = a[c] - b[c];
    }
  };
  auto cross = [](const double* a, const double* b, double* r) {
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
  };
  auto normalize = [](double* a) {
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (int c = 0; c < 3; ++c)
    {
      a[c] /= n;
    }
  };
  double dop[3], right[3], up2[3];
  sub(focal, position, dop);
  normalize(dop);
  // VTK orthogonalises the view up against the direction of projection.
  cross(dop, up, right);
  normalize(right);
  cross(right, dop, up2);
  const double aspect = double(w) / h;
  const double xn = 2.0 * (i + 0.5) / w - 1.0, yn = 2.0 * (j + 0.5) / h - 1.0;
  if (parallel)
  {
    for (int c = 0; c < 3; ++c)
    {
      o[c] = position[c] + xn * scaleOrAngle * aspect * right[c] + yn * scaleOrAngle * up2[c];
      d[c] = dop[c];
    }
  }
  else
  {
    const double t = std::tan(scaleOrAngle * M_PI / 360.0);
    for (int c = 0; c < 3; ++c)
    {
      o[c] = position[c];
      d[c] = dop[c] + t * (xn * aspect * right[c] + yn * up2[c]);
    }
    normalize(d);
  }
}

//------------------------------------------------------------------------------
double Chord(const double o[3], const double d[3], const double lo[3], const double hi[3])
{
  double t0 = 0.0, t1 = 1e300;
  for (int c = 0; c < 3; ++c)
  {
    if (d[c] == 0.0)
    {
      if (o[c] < lo[c] || o[c] > hi[c])
      {
        return 0.0;
      }
      continue;
    }
    double a = (lo[c] - o[c]) / d[c], e = (hi[c] - o[c]) / d[c];
    if (a > e)
    {
      std::swap(a, e);
    }
    t0 = std::max(t0, a);
    t1 = std::min(t1, e);
  }
  return std::max(0.0, t1 - t0);
}

} // namespace PiecewiseScene
