#include "vtkPiecewiseQuadratureIntegrator.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseGaussLegendre.h"
#include "vtkPiecewiseRayIntegratorImpl.h"

#include <cmath>

vtkStandardNewMacro(vtkPiecewiseQuadratureIntegrator);

//------------------------------------------------------------------------------
vtkPiecewiseQuadratureIntegrator::vtkPiecewiseQuadratureIntegrator()
  : NumberOfSamples(4)
  , Rule(MIDPOINT)
{
}

//------------------------------------------------------------------------------
vtkPiecewiseQuadratureIntegrator::~vtkPiecewiseQuadratureIntegrator() = default;

//------------------------------------------------------------------------------
void vtkPiecewiseQuadratureIntegrator::Integrate(
  vtkDoubleArray* lengths, vtkDataArray* nearScalars, vtkDataArray* farScalars, float color[4])
{
  using Value = vtkPiecewiseTransferFunction::Value;
  const int n = this->NumberOfSamples;
  auto sampleAt = [this](const double* sf, const double* sb, int nc, double u) {
    double s[4];
    for (int c = 0; c < nc; ++c)
    {
      s[c] = sf[c] + u * (sb[c] - sf[c]);
    }
    return this->EvaluatePoint(s, nc);
  };
  if (this->Rule == MIDPOINT)
  {
    auto segment = [&](double length, const double* sf, const double* sb, int nc, double acc[4]) {
      const double h = length / n;
      for (int i = 0; i < n && acc[3] < vtkPiecewiseDetail::OpaqueAlpha; ++i)
      {
        const Value v = sampleAt(sf, sb, nc, (i + 0.5) / n);
        const double alpha = -std::expm1(-v.Tau * h);
        const double rgba[4] = { v.L[0] * alpha, v.L[1] * alpha, v.L[2] * alpha, alpha };
        vtkPiecewiseCompositing::Under(acc, rgba);
      }
    };
    this->IntegrateWith(segment, lengths, nearScalars, farScalars, color);
    return;
  }
  const int m = std::min(n, vtkPiecewiseGaussLegendre::MaximumOrder);
  const auto& rule = vtkPiecewiseGaussLegendre::Get(m);
  auto segment = [&](double length, const double* sf, const double* sb, int nc, double acc[4]) {
    // Optical depth to u: length * u * sum_k w_k tau(u x_k).
    auto depth = [&](double u) {
      double sum = 0.0;
      for (int k = 0; k < m; ++k)
      {
        sum += static_cast<double>(rule.W[k]) * sampleAt(sf, sb, nc, u * static_cast<double>(rule.X[k])).Tau;
      }
      return length * u * sum;
    };
    double rgba[4] = { 0, 0, 0, 0 };
    for (int i = 0; i < m; ++i)
    {
      const double u = static_cast<double>(rule.X[i]);
      const Value v = sampleAt(sf, sb, nc, u);
      const double w = static_cast<double>(rule.W[i]) * length * v.Tau * std::exp(-depth(u));
      for (int c = 0; c < 3; ++c)
      {
        rgba[c] += w * v.L[c];
      }
    }
    rgba[3] = -std::expm1(-depth(1.0));
    vtkPiecewiseCompositing::Under(acc, rgba);
  };
  this->IntegrateWith(segment, lengths, nearScalars, farScalars, color);
}

//------------------------------------------------------------------------------
void vtkPiecewiseQuadratureIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "Rule: " << (this->Rule == MIDPOINT ? "Midpoint" : "GaussLegendre") << "\n";
}
