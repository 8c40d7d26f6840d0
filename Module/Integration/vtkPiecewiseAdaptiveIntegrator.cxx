#include "vtkPiecewiseAdaptiveIntegrator.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewisePartialPreIntegrator.h"
#include "vtkPiecewiseRayIntegratorImpl.h"

#include <algorithm>
#include <cfloat>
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
bool vtkPiecewiseAdaptiveIntegrator::InitializeKernel(vtkVolume* volume, bool modelChanged)
{
  if (modelChanged || this->CoarseTolerance != this->Tolerance)
  {
    const double lmax = this->GetModelMaximumLuminance();
    this->MaximumLuminance = lmax;
    // The model's share of a piece's budget, alpha Tolerance / 4: L within
    // Tolerance / 8 and tau within a relative Tolerance / (8 L_max).
    const double tol = this->Tolerance / 8.0;
    this->Coarse = this->Functions[0].Simplified(tol, tol / std::max(lmax, 1e-300));
    this->Coarse.BuildIntegrals();
    this->CoarseTolerance = this->Tolerance;
  }
  // The table: accurate enough that any piece may use it (|L_b - L_f| <=
  // L_max), over the optical depths this scene can produce.
  const double depth = this->GetMaximumOpticalDepth(volume);
  if (!this->Table || modelChanged || depth != this->TableDepth ||
    this->CoarseTolerance != this->TableTolerance)
  {
    const double betaTolerance = this->Tolerance / (12.0 * std::max(this->MaximumLuminance, 1e-300));
    // At most the partial pre-integrator's default table: where no table
    // that size is accurate enough, the exact kernel is cheaper than a
    // larger table's build.
    this->TableError = vtkPiecewisePartialPreIntegrator::ChooseTableSize(
      betaTolerance, depth, this->TableSize, 512, 128);
    this->Table =
      vtkPiecewisePartialPreIntegrator::GetSharedTable(this->TableSize[0], this->TableSize[1]);
    this->TableDepth = depth;
    this->TableTolerance = this->Tolerance;
  }
  return true;
}

//------------------------------------------------------------------------------
size_t vtkPiecewiseAdaptiveIntegrator::GetTableMemory() const
{
  return this->Table ? this->Table->size() * sizeof(float) : 0;
}

//------------------------------------------------------------------------------
void vtkPiecewiseAdaptiveIntegrator::Integrate(
  vtkDoubleArray* lengths, vtkDataArray* nearScalars, vtkDataArray* farScalars, float color[4])
{
  using Value = vtkPiecewiseTransferFunction::Value;
  if (!this->Valid || !this->Table)
  {
    return; // a failed Initialize (reported there): add nothing
  }
  const double tol = this->Tolerance;
  // Kernels from cheapest to exact; each is used where its bound fits the
  // per-piece budget (Documentation/adaptive.md), with T the transmittance
  // in front of the piece, s its optical depth and dl the largest colour
  // change along it: the thin-piece expansion errs by K s^2 alpha dl (for
  // s <= 2): fits when (12 K s^2 dl)^2 T <= tol^2; the Psi table by
  // e alpha dl (e its measured beta error): fits when (12 e dl)^2 T <= tol^2.
  const vtkPiecewiseKernels::PsiTable table{ this->Table->data(), this->TableSize[0],
    this->TableSize[1] };
  const double tol2 = tol * tol;
  const double tableConstant = 144.0 * this->TableError * this->TableError;
  using Thin = vtkPiecewiseKernels::Thin;
  using ThinSeries = vtkPiecewiseKernels::ThinSeries;
  const double thinConstant = 144.0 * Thin::RemainderConstant * Thin::RemainderConstant;
  // The series alpha errs by at most t^5/120 <= (t^4/60) alpha: with the
  // light max(1, L_max) it may take the thin kernel's spare 1/24 of the
  // budget, (t^5/120) max(1, L_max) T <= (tol/24) alpha sqrt(T), which holds
  // when (t^4 max(1, L_max))^2 T <= 6.25 tol^2.
  const double light = std::max(1.0, this->MaximumLuminance);
  const double seriesLimit = 6.25 * tol2 / (light * light);
  // Both tests on u = s^4 T: the thin kernel's, thinConstant u dl^2 <= tol^2,
  // and the series alpha's, (s/2)^8 T = u s^4 / 256 <= seriesLimit. Most
  // pieces pass the first with dl at its largest, L_max (+ the simplified
  // model's Tol/8), so they skip computing dl; and for s <= 2 MaximumDepth
  // (s^4 <= 1/16), u <= 16 fastSeries implies the second: one test of u
  // against the smaller bound decides them.
  const double coarseLight = this->MaximumLuminance + tol / 8.0;
  const double fastSeries = 256.0 * seriesLimit;
  const double fast =
    std::min(tol2 / (thinConstant * coarseLight * coarseLight), 16.0 * fastSeries);
  // The series alpha's test, (s/2)^8 T <= seriesLimit, on u = s^4 T (s2 = s^2),
  // for s <= 2 MaximumDepth: a piece's and a whole segment's.
  auto seriesAlphaFits = [fastSeries](double s, double s2, double u) VTK_PIECEWISE_ALWAYS_INLINE {
    return s <= 2.0 * ThinSeries::MaximumDepth && u * s2 * s2 <= fastSeries;
  };
  auto piece = [tol2, tableConstant, thinConstant, fast, &seriesAlphaFits, &table](
                 double l, const Value& f, const Value& b, double acc[4])
                 VTK_PIECEWISE_ALWAYS_INLINE {
    double rgba[4];
    const double s = (f.Tau + b.Tau) * l;
    const double T = 1.0 - acc[3];
    const double s2 = s * s, u = s2 * s2 * T;
    // A piece of one colour (a discretized map's bins) is L alpha whatever
    // the kernel: only alpha can err, the series' where its test below
    // allows it, else none.
    if (vtkPiecewiseKernels::OneColour(f, b))
    {
      vtkPiecewiseKernels::EmitOneColour(f,
        seriesAlphaFits(s, s2, u) ? s * ThinSeries::AlphaOverDepth(0.5 * s)
                                  : vtkPiecewiseLinearKernel::Alpha(f.Tau * l, b.Tau * l),
        rgba);
      vtkPiecewiseCompositing::Under(acc, rgba);
      return;
    }
    if (s <= 2.0 * ThinSeries::MaximumDepth && u <= fast)
    {
      ThinSeries()(l, f, b, rgba);
      vtkPiecewiseCompositing::Under(acc, rgba);
      return;
    }
    const bool seriesAlpha = seriesAlphaFits(s, s2, u);
    double dl = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      dl = std::max(dl, std::abs(b.L[c] - f.L[c]));
    }
    if (s <= Thin::MaximumDepth && thinConstant * u * dl * dl <= tol2)
    {
      if (seriesAlpha)
      {
        ThinSeries()(l, f, b, rgba); // no exponential
      }
      else
      {
        Thin()(l, f, b, rgba);
      }
    }
    else if (tableConstant * dl * dl * T <= tol2)
    {
      table(l, f, b, rgba);
    }
    else
    {
      vtkPiecewiseKernels::Linear()(l, f, b, rgba);
    }
    vtkPiecewiseCompositing::Under(acc, rgba);
  };
  // A segment crossing breakpoints, whole (vtkPiecewiseKernels::Whole, error
  // <= dl D^3 / 20 per channel for D <= 1, dl <= dVariation the change of
  // L along it): taken where that is within tol alpha / (16 sqrt T), i.e.
  // 16 dl^2 D^6 T <= 25 tol^2 alpha^2, and the differences' rounding
  // (about 8 eps light (|Tau_lo| + |Tau_hi|) relative to dTau, and
  // 8 eps light g (|Tau_lo| + |Tau_hi|)^2 in the moment's) within
  // tol alpha / (48 sqrt T), which dTau tol >= 1024 eps light Ts (1 + g Ts)
  // ensures (Ts = |Tau_lo| + |Tau_hi|); alpha from the same series and test
  // as a piece's (Documentation/adaptive.md).
  using Integral = vtkPiecewiseTransferFunction::Integral;
  using Whole = vtkPiecewiseKernels::Whole;
  const double roundingConstant = 1024.0 * DBL_EPSILON * light;
  const double wholeConstant = 256.0 * Whole::ErrorConstant * Whole::ErrorConstant;
  auto whole = [tol, tol2, &seriesAlphaFits, roundingConstant, wholeConstant](double length, double lo,
                 double hi, double sigma, const Integral& a, const Integral& b, double acc[4])
                 VTK_PIECEWISE_ALWAYS_INLINE {
    const double dTau = b.Tau - a.Tau;
    const double g = length / (hi - lo);
    const double D = g * dTau; // a NaN or infinite D fails the first test
    const double ts = std::abs(a.Tau) + std::abs(b.Tau);
    if (!(D <= 1.0) || !(dTau * tol >= roundingConstant * ts * (1.0 + g * ts)))
    {
      return false;
    }
    const double T = 1.0 - acc[3];
    const double s = 2.0 * D, s2 = s * s, u = s2 * s2 * T;
    const double q = seriesAlphaFits(s, s2, u)
      ? 2.0 * ThinSeries::AlphaOverDepth(D)
      : (D > 0.0 ? -std::expm1(-D) / D : 1.0); // alpha / D
    const double alpha = q * D, dl = b.Variation - a.Variation;
    const double D3 = D * D * D;
    // (dl D^3 / 20) sqrt(T) <= tol alpha / 16, squared.
    if (!(wholeConstant * dl * dl * D3 * D3 * T <= tol2 * alpha * alpha))
    {
      return false;
    }
    double rgba[4];
    Whole::Emission(a, b, g, sigma, D, q, rgba);
    // Ends near DBL_MAX overflow the moments (NaN): walk those in pieces.
    if (!(rgba[0] + rgba[1] + rgba[2] < HUGE_VAL))
    {
      return false;
    }
    vtkPiecewiseCompositing::Under(acc, rgba);
    return true;
  };
  vtkPiecewiseTransferFunction::Cursor cursor; // this call's
  auto segment = [&](double length, const double* sf, const double* sb, int nc, double acc[4])
                   VTK_PIECEWISE_ALWAYS_INLINE {
    auto withAcc = [&piece, acc](double l, const Value& f, const Value& b)
                     VTK_PIECEWISE_ALWAYS_INLINE { piece(l, f, b, acc); };
    if (nc == 1 || this->DataLayout == SINGLE)
    {
      this->Coarse.ForEachPiece(sf[0], sb[0], length, withAcc, cursor,
        [&whole, acc](double l, double lo, double hi, bool frontIsLo, const Integral& a,
          const Integral& b) { return whole(l, lo, hi, frontIsLo ? 1.0 : -1.0, a, b, acc); });
    }
    else
    {
      this->ForEachPiece(length, sf, sb, nc, withAcc);
    }
  };
  // The stop alpha without a virtual call.
  const double stop = this->vtkPiecewiseAdaptiveIntegrator::GetStopAlpha();
  this->IntegrateWith(segment, lengths, nearScalars, farScalars, color, stop);
}

//------------------------------------------------------------------------------
double vtkPiecewiseAdaptiveIntegrator::GetStopAlpha() const
{
  // Once T max(1, Lmax) < tol / 4 the rest of the ray cannot change the
  // pixel by more than tol / 4 (T <= 1 and every L <= Lmax).
  return 1.0 - 0.25 * this->Tolerance / std::max(1.0, this->MaximumLuminance);
}

//------------------------------------------------------------------------------
bool vtkPiecewiseAdaptiveIntegrator::IsClear(double lo, double hi) const
{
  return this->Superclass::IsClear(lo, hi) && this->Table && this->Coarse.IsClear(lo, hi);
}

//------------------------------------------------------------------------------
void vtkPiecewiseAdaptiveIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "SimplifiedBreakpoints: " << this->Coarse.GetNumberOfBreakpoints() << "\n";
  os << indent << "TableSize: " << this->TableSize[0] << " x " << this->TableSize[1] << "\n";
  os << indent << "TableError: " << this->TableError << "\n";
  os << indent << "TableMemory: " << this->GetTableMemory() << " bytes\n";
}
