/**
 * @file    vtkPiecewiseCameraRays.cxx
 * @brief   Pixels to rays and tetrahedra to pixel ranges (vtkPiecewiseCameraRays.h).
 */
#include "vtkPiecewiseCameraRays.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"

#include <algorithm>
#include <cmath>
#include <limits>

//------------------------------------------------------------------------------
bool vtkPiecewiseCameraRays::Set(vtkCamera* camera, int w, int h, double aspect)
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
void vtkPiecewiseCameraRays::SetPixelMapping(double ax, double dx, double ay, double dy)
{
  this->AX = ax;
  this->DX = dx;
  this->AY = ay;
  this->DY = dy;
}

//------------------------------------------------------------------------------
void vtkPiecewiseCameraRays::SetModelToWorld(const double* mw)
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
void vtkPiecewiseCameraRays::CameraRay(int i, int j, double o[3], double d[3]) const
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
void vtkPiecewiseCameraRays::Ray(int i, int j, double o[3], double d[3]) const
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
void vtkPiecewiseCameraRays::ToCamera(const double p[3], double c[3]) const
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
bool vtkPiecewiseCameraRays::ProjectTetra(
  const double* cam, const vtkIdType* ids, int range[4]) const
{
  return this->ProjectPoints(cam, ids, 4, range);
}

//------------------------------------------------------------------------------
bool vtkPiecewiseCameraRays::ProjectPoints(
  const double* cam, const vtkIdType* ids, int n, int range[4]) const
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  double xmin = inf, xmax = -inf, ymin = inf, ymax = -inf;
  int front = 0;
  double scale = 0.0;
  for (int k = 0; k < n; ++k)
  {
    const double* p = cam + 3 * ids[k];
    scale = std::max(scale, std::max(std::abs(p[0]), std::max(std::abs(p[1]), std::abs(p[2]))));
    if (!(p[2] < 0.0))
    {
      continue;
    }
    ++front;
    const double sx = this->Parallel ? p[0] : p[0] / -p[2];
    const double sy = this->Parallel ? p[1] : p[1] / -p[2];
    xmin = std::min(xmin, sx);
    xmax = std::max(xmax, sx);
    ymin = std::min(ymin, sy);
    ymax = std::max(ymax, sy);
  }
  if (front == 0)
  {
    return false; // entirely at or behind the start plane (or NaN)
  }
  if (this->Parallel)
  {
    // Orthographic: the vertices at or behind the start plane project too.
    for (int k = 0; k < n; ++k)
    {
      const double* p = cam + 3 * ids[k];
      xmin = std::min(xmin, p[0]);
      xmax = std::max(xmax, p[0]);
      ymin = std::min(ymin, p[1]);
      ymax = std::max(ymax, p[1]);
    }
  }
  else if (front < n)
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
    for (int a = 0; a < n; ++a)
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
      for (int b = 0; b < n; ++b)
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
  const double lo[2] = { this->PixelX(xmin) - margin, this->PixelY(ymin) - margin };
  const double hi[2] = { this->PixelX(xmax) + margin, this->PixelY(ymax) + margin };
  const int size[2] = { this->W, this->H };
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
