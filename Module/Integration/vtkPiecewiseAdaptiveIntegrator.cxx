#include "vtkPiecewiseAdaptiveIntegrator.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseRayIntegratorImpl.h"

#include <cmath>

vtkStandardNewMacro(vtkPiecewiseAdaptiveIntegrator);

//------------------------------------------------------------------------------
vtkPiecewiseAdaptiveIntegrator::vtkPiecewiseAdaptiveIntegrator()
  : Tolerance(1.0 / 1024.0)
  , MaximumLuminance(0.0)
  , CoarseTolerance(-1.0)
{
}

//------------------------------------------------------------------------------
vtkPiecewiseAdaptiveIntegrator::~vtkPiecewiseAdaptiveIntegrator() = default;

//------------------------------------------------------------------------------
bool vtkPiecewiseAdaptiveIntegrator::InitializeKernel(vtkVolume*, bool modelChanged)
{
  if (modelChanged || this->CoarseTolerance != this->Tolerance)
  {
    double lmax = 0.0;
    for (const auto& f : this->Functions)
    {
      lmax = std::max(lmax, f.GetMaximumLuminance());
    }
    this->MaximumLuminance = lmax;
    const double tol = this->Tolerance / 16.0;
    this->Coarse = this->Functions[0].Simplified(tol, tol / std::max(lmax, 1e-300));
    this->CoarseTolerance = this->Tolerance;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPiecewiseAdaptiveIntegrator::Integrate(
  vtkDoubleArray* lengths, vtkDataArray* nearScalars, vtkDataArray* farScalars, float color[4])
{
  using Value = vtkPiecewiseTransferFunction::Value;
  const double tol = this->Tolerance;
  // The tail behind is negligible once T * max(1, Lmax) < tol / 2.
  const double tailT = 0.5 * tol / std::max(1.0, this->MaximumLuminance);
  auto piece = [tol](double l, const Value& f, const Value& b, double acc[4]) {
    const double t = 0.5 * (f.Tau + b.Tau) * l;
    double dl = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      dl = std::max(dl, std::abs(b.L[c] - f.L[c]));
    }
    double rgba[4];
    // Homogeneous errs by at most (t/12) alpha |dL|: within budget when
    // t |dL| sqrt(T) <= tol (Documentation/adaptive.md).
    if (t * dl * std::sqrt(1.0 - acc[3]) <= tol)
    {
      vtkPiecewiseKernels::Homogeneous()(l, f, b, rgba);
    }
    else
    {
      vtkPiecewiseKernels::Linear()(l, f, b, rgba);
    }
    vtkPiecewiseCompositing::Under(acc, rgba);
  };
  auto segment = [&](double length, const double* sf, const double* sb, int nc, double acc[4]) {
    if (1.0 - acc[3] < tailT)
    {
      return; // the rest of the ray cannot change the pixel by more than tol / 2
    }
    auto withAcc = [&piece, acc](double l, const Value& f, const Value& b) { piece(l, f, b, acc); };
    if (nc == 1 || this->DataLayout == SINGLE)
    {
      this->Coarse.ForEachPiece(sf[0], sb[0], length, withAcc);
    }
    else
    {
      this->ForEachPiece(length, sf, sb, nc, withAcc);
    }
  };
  this->IntegrateWith(segment, lengths, nearScalars, farScalars, color);
}

//------------------------------------------------------------------------------
void vtkPiecewiseAdaptiveIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "SimplifiedBreakpoints: " << this->Coarse.GetNumberOfBreakpoints() << "\n";
}
