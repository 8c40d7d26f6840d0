// Accuracy of the Piecewise integrators against the reference, per piece and
// per segment sequence, and their defined answers to bad input.
//
// Bounds (Documentation/integrators.md):
// - linear kernel vs reference weights: both are ~1e-12 relative, so 1e-10;
//   the requirement is 1e-6.
// - linear integrator vs reference integrator through a transfer function:
//   the per-piece error is ~1e-12, the output is float, so a few float ulps
//   per composited piece: 1e-6 relative.
// - partial pre-integration: |beta_table - beta| <= h^2/8 * max|beta''|; we
//   assert the table error stays below 1e-4 at the default 512x128 on random
//   pieces (measured 5e-5, at t ~ 1e5 where beta is steepest in q; 5e-6 for
//   thin pieces,
//   = h_q^2/8 * 2/3 from beta(0,q) = (2-q^2)/3)
//   and falls by ~4x when both resolutions double (second order); and
//   that the error over every cell (MeasureTableError) bounds the random
//   pieces' and stays within the documented 2e-5 up to t = 1e4 and 2e-4
//   over all depths.
// - homogeneous: exact alpha; colour error alpha*|beta_h - beta|*|L_b - L_f|
//   with beta_h = (2-r)/3 the thin limit of beta, so the error is O(t) times
//   alpha: asserted <= t/12 * alpha * |L_b - L_f| (|beta - beta_h| <= t/12,
//   the slope at t -> 0, r = 1/2).
#include "PiecewiseTestSupport.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseHomogeneousIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseLinearKernel.h"
#include "vtkPiecewisePartialPreIntegrator.h"
#include "vtkPiecewiseQuadratureIntegrator.h"
#include "vtkPiecewiseReferenceIntegrator.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using PiecewiseTest::Check;

double Rel(double x, double ref)
{
  return std::abs(x - ref) / std::max(std::abs(ref), 1e-300);
}

using Counter = PiecewiseTest::EventCounter;

struct Segments
{
  std::vector<double> L, F, B; // lengths, front and back scalars (1 component)
};

// Integrate all segments in one call; returns RGBA.
std::vector<double> Run(vtkUnstructuredGridVolumeRayIntegrator* integ, const Segments& s,
  vtkDataArray* nearProto = nullptr)
{
  vtkNew<vtkDoubleArray> lengths;
  vtkSmartPointer<vtkDataArray> nearA, farA;
  if (nearProto)
  {
    nearA.TakeReference(nearProto->NewInstance());
    farA.TakeReference(nearProto->NewInstance());
  }
  else
  {
    nearA = vtkSmartPointer<vtkDoubleArray>::New();
    farA = vtkSmartPointer<vtkDoubleArray>::New();
  }
  for (size_t i = 0; i < s.L.size(); ++i)
  {
    lengths->InsertNextValue(s.L[i]);
    nearA->InsertNextTuple1(s.F[i]);
    farA->InsertNextTuple1(s.B[i]);
  }
  float color[4] = { 0, 0, 0, 0 };
  integ->Integrate(lengths, nearA, farA, color);
  return { color[0], color[1], color[2], color[3] };
}

bool Sane(const std::vector<double>& c)
{
  for (double v : c)
  {
    if (!std::isfinite(v) || v < 0.0)
    {
      return false;
    }
  }
  return c[3] <= 1.0;
}
} // namespace

int TestPiecewiseIntegratorAccuracy(int, char*[])
{
  // 1. Per piece: the linear kernel against the reference quadrature.
  const double vals[] = { 0, 1e-12, 1e-9, 1e-6, 1e-4, 1e-2, 0.3, 1, 2, 5, 30, 100, 1e3, 1e4,
    1e5, 1e6 };
  double worstKernel = 0.0;
  auto comparePiece = [&](double a, double b) {
    double wf, wb, rf, rb;
    const double alpha = vtkPiecewiseLinearKernel::Weights(a, b, wf, wb);
    const double ralpha = vtkPiecewiseReferenceIntegrator::Weights(a, b, 1e-13, rf, rb);
    // Every luminance combination (L_f, L_b) in {0,1}^2: colour = L_f wf + L_b wb.
    const double err = std::max({ Rel(alpha, ralpha), Rel(wf, rf), Rel(wb, rb), Rel(wf + wb, rf + rb) });
    if (a + b > 0.0)
    {
      worstKernel = std::max(worstKernel, err);
      if (!(err <= 1e-10))
      {
        Check(false, "linear kernel a=" + std::to_string(a) + " b=" + std::to_string(b) +
            " relative error " + std::to_string(err));
      }
    }
  };
  for (double a : vals)
  {
    for (double b : vals)
    {
      comparePiece(a, b);
    }
    for (double f : { 1 - 1e-12, 1 + 1e-12, 1 - 1e-6, 1 + 1e-6 })
    {
      comparePiece(a, a * f);
    }
  }
  std::cout << "linear kernel vs reference: max relative error " << worstKernel << "\n";

  // A transfer function whose opacity nodes do not line up with the colour
  // nodes and with a narrow spike.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(0.35, 0.0, 0.9, 0.4);
  color->AddRGBPoint(0.8, 1.0, 0.8, 0.0);
  color->AddRGBPoint(1.0, 0.9, 0.0, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.05, 0.0);
  opacity->AddPoint(0.5, 0.4);
  opacity->AddPoint(0.6, 0.05);
  opacity->AddPoint(0.61, 1.0);
  opacity->AddPoint(0.62, 0.05);
  opacity->AddPoint(0.95, 0.7);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.25);
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);
  vtkNew<vtkDoubleArray> scalars;
  scalars->InsertNextValue(0.0);
  scalars->InsertNextValue(1.0);

  vtkNew<vtkPiecewiseReferenceIntegrator> reference;
  vtkNew<vtkPiecewiseLinearIntegrator> linear;
  vtkNew<vtkPiecewisePartialPreIntegrator> partial;
  vtkNew<vtkPiecewiseHomogeneousIntegrator> homogeneous;
  vtkNew<vtkPiecewiseQuadratureIntegrator> quadrature;
  for (vtkUnstructuredGridVolumeRayIntegrator* i : std::initializer_list<vtkUnstructuredGridVolumeRayIntegrator*>{
         reference, linear, partial, homogeneous, quadrature })
  {
    i->Initialize(volume, scalars);
  }

  // 2. Rays of random segments (lengths log-uniform 1e-6..2, scalars partly
  // outside the range, some constant): linear vs reference.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double worstLinear = 0.0, worstPartial = 0.0, rmsPartial = 0.0;
  int rays = 0;
  for (int ray = 0; ray < 300; ++ray)
  {
    Segments s;
    const int n = 1 + ray % 12;
    double scalar = -0.1 + 1.2 * u01(rng);
    for (int i = 0; i < n; ++i)
    {
      const double len = std::pow(10.0, -6.0 + 6.3 * u01(rng));
      const double next = (ray % 5 == 0) ? scalar : -0.1 + 1.2 * u01(rng);
      s.L.push_back(len);
      s.F.push_back(scalar);
      s.B.push_back(next);
      scalar = next;
    }
    const auto r = Run(reference, s), l = Run(linear, s), p = Run(partial, s);
    Check(Sane(r) && Sane(l) && Sane(p), "finite, non-negative, alpha <= 1");
    for (int c = 0; c < 4; ++c)
    {
      if (r[c] > 1e-30)
      {
        worstLinear = std::max(worstLinear, Rel(l[c], r[c]));
      }
      worstPartial = std::max(worstPartial, std::abs(p[c] - r[c]));
      rmsPartial += (p[c] - r[c]) * (p[c] - r[c]);
    }
    ++rays;
  }
  rmsPartial = std::sqrt(rmsPartial / (4.0 * rays));
  std::cout << "linear integrator vs reference: max relative error " << worstLinear << "\n";
  std::cout << "partial pre-integration vs reference: max abs " << worstPartial << ", RMS "
            << rmsPartial << "\n";
  Check(worstLinear <= 1e-6, "linear integrator within 1e-6 of the reference");
  Check(worstPartial <= 1e-4, "partial pre-integration within 1e-4 absolute");

  // 3. The beta table against the exact back fraction.
  auto tableError = [&](vtkPiecewisePartialPreIntegrator* p) {
    double worst = 0.0;
    for (int i = 0; i < 400; ++i)
    {
      const double t = std::pow(10.0, -6 + 12 * u01(rng)), r = u01(rng);
      double wf, wb;
      const double alpha = vtkPiecewiseLinearKernel::Weights(2 * t * r, 2 * t * (1 - r), wf, wb);
      worst = std::max(worst, std::abs(p->LookupBeta(2 * t * r, 2 * t * (1 - r)) - wb / alpha));
    }
    return worst;
  };
  const double e512 = tableError(partial);
  vtkNew<vtkPiecewisePartialPreIntegrator> coarse;
  coarse->SetTableSize(128, 32);
  coarse->Initialize(volume, scalars);
  const double e128 = tableError(coarse);
  std::cout << "beta table error: 512x128 " << e512 << ", 128x32 " << e128 << "\n";
  Check(e512 <= 1e-4, "beta table error at the default resolution");
  const double allCells = vtkPiecewisePartialPreIntegrator::MeasureTableError(512, 128, HUGE_VAL);
  const double thinner = vtkPiecewisePartialPreIntegrator::MeasureTableError(512, 128, 1e4);
  std::cout << "beta table error over every cell: " << allCells << " (t <= 1e4: " << thinner
            << ")\n";
  Check(allCells >= e512 && allCells <= 2e-4, "every cell's error bounds the pieces', within 2e-4");
  Check(thinner <= 2e-5, "every cell's error up to t = 1e4 within 2e-5");
  Check(e128 > 6 * e512, "beta table error is second order in the cell size");
  Check(partial->GetTableMemory() == 512 * 128 * sizeof(float), "table memory reported");
  Check(std::abs(partial->LookupBeta(1e300, 1e300)) == 0.0 &&
      std::isfinite(partial->LookupBeta(HUGE_VAL, 1.0)),
    "gamma -> 1 maps inside the table");

  // 4. Homogeneous: alpha exact, colour error O(t) alpha |dL|.
  for (double t : { 1e-6, 1e-3, 0.1, 1.0 })
  {
    vtkNew<vtkVolumeProperty> p2;
    vtkNew<vtkColorTransferFunction> c2;
    c2->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
    c2->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
    vtkNew<vtkPiecewiseFunction> o2;
    o2->AddPoint(0.0, 0.2);
    o2->AddPoint(1.0, 1.0);
    p2->SetColor(c2);
    p2->SetScalarOpacity(o2);
    vtkNew<vtkVolume> v2;
    v2->SetProperty(p2);
    homogeneous->Initialize(v2, scalars);
    reference->Initialize(v2, scalars);
    Segments s;
    s.L = { t / 0.6 };
    s.F = { 0.0 };
    s.B = { 1.0 };
    const auto h = Run(homogeneous, s), r = Run(reference, s);
    Check(Rel(h[3], r[3]) < 1e-6, "homogeneous alpha is exact");
    Check(std::abs(h[0] - r[0]) <= t / 12 * r[3] + 1e-7,
      "homogeneous colour error O(t) at t=" + std::to_string(t) + ": " +
        std::to_string(std::abs(h[0] - r[0])));
  }
  homogeneous->Initialize(volume, scalars);
  reference->Initialize(volume, scalars);

  // 5. Bad input gets a defined answer.
  vtkNew<Counter> warnings;
  linear->AddObserver(vtkCommand::WarningEvent, warnings);
  Segments bad;
  bad.L = { 0.1, 0.1, 0.1 };
  bad.F = { NAN, 0.5, 0.3 };
  bad.B = { 0.5, NAN, 0.3 };
  const auto nanResult = Run(linear, bad);
  Run(linear, bad);
  Segments good;
  good.L = { 0.1 };
  good.F = { 0.3 };
  good.B = { 0.3 };
  const auto goodResult = Run(linear, good);
  Check(std::abs(nanResult[3] - goodResult[3]) < 1e-7, "NaN segments are transparent");
  Check(warnings->Count == 1, "one NaN warning per Initialize, got " + std::to_string(warnings->Count));
  linear->Initialize(volume, scalars);
  Run(linear, bad);
  Check(warnings->Count == 2, "the warning comes back after Initialize");

  Segments lengthsBad;
  lengthsBad.L = { 0.0, -1.0, NAN, HUGE_VAL, 1e-320 };
  lengthsBad.F = { 0.5, 0.5, 0.5, 0.5, 0.5 };
  lengthsBad.B = { 0.5, 0.5, 0.5, 0.5, 0.5 };
  const auto lb = Run(linear, lengthsBad);
  Check(lb[3] < 1e-300 && Sane(lb), "non-positive, NaN, infinite lengths contribute nothing");

  // Out of range clamps like vtkColorTransferFunction: same as the end value.
  Segments out, end;
  out.L = end.L = { 0.2 };
  out.F = out.B = { 7.0 };
  end.F = end.B = { 1.0 };
  const auto o1 = Run(linear, out), o2 = Run(linear, end);
  Check(std::abs(o1[0] - o2[0]) < 1e-7 && std::abs(o1[3] - o2[3]) < 1e-7 && Sane(o1),
    "scalars above the range take the last node's value");
  Segments inf;
  inf.L = { 0.2 };
  inf.F = { HUGE_VAL };
  inf.B = { 0.3 };
  const auto oi = Run(linear, inf);
  Check(std::abs(oi[3] - o2[3]) < 1e-7, "an infinite scalar dominates the segment");

  // Integer scalars behave like the same values in double.
  vtkNew<vtkUnsignedShortArray> ushort;
  vtkNew<vtkVolumeProperty> p3;
  vtkNew<vtkColorTransferFunction> c3;
  c3->AddRGBPoint(0, 0, 0, 1);
  c3->AddRGBPoint(1000, 1, 0, 0);
  vtkNew<vtkPiecewiseFunction> o3;
  o3->AddPoint(100, 0.0);
  o3->AddPoint(900, 1.0);
  p3->SetColor(c3);
  p3->SetScalarOpacity(o3);
  vtkNew<vtkVolume> v3;
  v3->SetProperty(p3);
  ushort->InsertNextValue(0);
  linear->Initialize(v3, ushort);
  Segments ints;
  ints.L = { 0.5, 0.7 };
  ints.F = { 120, 800 };
  ints.B = { 800, 950 };
  const auto iu = Run(linear, ints, ushort);
  vtkNew<vtkDoubleArray> asDouble;
  asDouble->InsertNextValue(0);
  linear->Initialize(v3, asDouble);
  const auto id = Run(linear, ints);
  Check(std::abs(iu[0] - id[0]) < 1e-7 && std::abs(iu[3] - id[3]) < 1e-7 && iu[3] > 0.1,
    "unsigned short scalars equal the same values in double");

  // Unit distance 0 -> error, transparent; no crash.
  vtkNew<Counter> errors;
  linear->AddObserver(vtkCommand::ErrorEvent, errors);
  property->SetScalarOpacityUnitDistance(0.0);
  linear->Initialize(volume, scalars);
  Check(errors->Count == 1 && !linear->IsValid(), "unit distance 0 is an error");
  Check(Run(linear, good)[3] == 0.0, "an invalid integrator adds nothing");
  property->SetScalarOpacityUnitDistance(0.25);
  linear->Initialize(nullptr, scalars);
  Check(errors->Count == 2, "no volume is an error");
  linear->Initialize(volume, scalars);
  Check(linear->IsValid(), "valid again after fixing the property");

  // 6. Dependent components: 4 (RGB direct, alpha through the opacity TF).
  vtkNew<vtkVolumeProperty> p4;
  p4->IndependentComponentsOff();
  vtkNew<vtkPiecewiseFunction> o4;
  o4->AddPoint(0, 0.0);
  o4->AddPoint(255, 1.0);
  p4->SetScalarOpacity(o4);
  vtkNew<vtkVolume> v4;
  v4->SetProperty(p4);
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetNumberOfComponents(4);
  const unsigned char t0[4] = { 255, 0, 0, 255 }, t1[4] = { 255, 0, 0, 255 };
  rgba->InsertNextTypedTuple(t0);
  rgba->InsertNextTypedTuple(t1);
  linear->Initialize(v4, rgba);
  reference->Initialize(v4, rgba);
  vtkNew<vtkDoubleArray> oneLength;
  oneLength->InsertNextValue(0.5);
  vtkNew<vtkUnsignedCharArray> n4, f4;
  n4->SetNumberOfComponents(4);
  f4->SetNumberOfComponents(4);
  n4->InsertNextTypedTuple(t0);
  f4->InsertNextTypedTuple(t1);
  float c4[4] = { 0, 0, 0, 0 };
  linear->Integrate(oneLength, n4, f4, c4);
  const double a4 = 1.0 - std::exp(-0.5 / property->GetScalarOpacityUnitDistance() * 0.0 - 0.5);
  Check(std::abs(c4[3] - a4) < 1e-6 && std::abs(c4[0] - a4) < 1e-6 && c4[1] == 0.0f,
    "dependent RGBA: red 255 -> L = 1, alpha from the opacity TF");

  // Independent 2 components: linear vs reference through the mixing rule.
  vtkNew<vtkVolumeProperty> p5;
  p5->SetColor(0, color);
  p5->SetScalarOpacity(0, opacity);
  vtkNew<vtkColorTransferFunction> c5;
  c5->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  c5->AddRGBPoint(1.0, 0.2, 0.2, 0.2);
  vtkNew<vtkPiecewiseFunction> o5;
  o5->AddPoint(0.2, 0.8);
  o5->AddPoint(0.7, 0.1);
  p5->SetColor(1, c5);
  p5->SetScalarOpacity(1, o5);
  vtkNew<vtkVolume> v5;
  v5->SetProperty(p5);
  vtkNew<vtkDoubleArray> two;
  two->SetNumberOfComponents(2);
  two->InsertNextTuple2(0.0, 1.0);
  linear->Initialize(v5, two);
  reference->Initialize(v5, two);
  vtkNew<vtkDoubleArray> n5, f5;
  n5->SetNumberOfComponents(2);
  f5->SetNumberOfComponents(2);
  n5->InsertNextTuple2(0.1, 0.9);
  f5->InsertNextTuple2(0.9, 0.1);
  float l5[4] = { 0, 0, 0, 0 }, r5[4] = { 0, 0, 0, 0 };
  linear->Integrate(oneLength, n5, f5, l5);
  reference->Integrate(oneLength, n5, f5, r5);
  Check(Rel(l5[0], r5[0]) < 1e-6 && Rel(l5[3], r5[3]) < 1e-6 && l5[3] > 0.1,
    "independent components: linear equals reference");

  return PiecewiseTest::Result();
}
