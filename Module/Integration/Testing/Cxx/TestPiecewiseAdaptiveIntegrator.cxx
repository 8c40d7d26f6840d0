// vtkPiecewiseAdaptiveIntegrator keeps every pixel within its tolerance of
// the reference (Documentation/adaptive.md derives the budget), on the
// generated scene with its default transfer function and with a densely
// noded one (where the simplified model must drop breakpoints), for several
// tolerances; and on post.vtk when the real data is present. The same scenes
// and tolerances check vtkPiecewisePartialPreIntegrator with TableTolerance
// (the table chosen from the tolerance: colour error <= L_max |beta error|)
// and vtkPiecewisePreIntegrator with TableTolerance (resolutions chosen, the
// cells that fail integrated exactly).
// The table chooser itself: its measured error (cell centres and edge
// midpoints) must bound a dense sampling of every cell (5 x 5 interior
// points) within the requested tolerance, memory must shrink as the
// tolerance loosens, and a volume with a mapper (the scene's longest chord
// known) must not need a larger table than one without.
#include "PiecewiseScene.h"
#include "PiecewiseTestSupport.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"

#include "PiecewiseColorMaps.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkPiecewiseCompositing.h"
#include "vtkSmartPointer.h"
#include "vtkPiecewiseTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseLinearKernel.h"
#include "vtkPiecewisePartialPreIntegrator.h"
#include "vtkPiecewisePreIntegrator.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseReferenceIntegrator.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>
#include <iostream>

using PiecewiseTest::Check;

namespace
{
std::vector<float> Render(vtkDataSet* data, vtkVolumeProperty* property, vtkCamera* camera,
  vtkUnstructuredGridVolumeRayIntegrator* integrator)
{
  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputData(data);
  filter->SetVolumeProperty(property);
  filter->SetCamera(camera);
  filter->SetImageSize(64, 64);
  filter->SetRayIntegrator(integrator);
  filter->Update();
  vtkFloatArray* rgba =
    vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA"));
  return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}

double MaxDifference(const std::vector<float>& image, const std::vector<float>& reference)
{
  double worst = image.size() == reference.size() ? 0.0 : HUGE_VAL;
  for (size_t i = 0; i < image.size() && i < reference.size(); ++i)
  {
    worst = std::max(worst, std::abs(double(image[i]) - reference[i]));
  }
  return worst;
}

void CheckScene(const char* name, vtkDataSet* data, vtkVolumeProperty* property, vtkCamera* camera,
  int* fewerBreakpoints)
{
  vtkNew<vtkPiecewiseReferenceIntegrator> reference;
  const std::vector<float> ref = Render(data, property, camera, reference);
  for (double tol : { 1.0 / 64, 1.0 / 256, 1.0 / 1024, 1.0 / 4096 })
  {
    vtkNew<vtkPiecewiseAdaptiveIntegrator> adaptive;
    adaptive->SetTolerance(tol);
    const double worst = MaxDifference(Render(data, property, camera, adaptive), ref);
    std::cout << name << ": tolerance " << tol << " max pixel error " << worst << " ("
              << adaptive->GetNumberOfSimplifiedBreakpoints() << " of "
              << adaptive->GetTransferFunctionModel(0)->GetNumberOfBreakpoints()
              << " breakpoints)\n";
    Check(worst <= tol, std::string(name) + ": within tolerance " + std::to_string(tol));
    std::cout << "  adaptive table " << adaptive->GetTableSize()[0] << " x "
              << adaptive->GetTableSize()[1] << " (" << adaptive->GetTableMemory()
              << " bytes, |beta error| " << adaptive->GetTableError() << ")\n";

    vtkNew<vtkPiecewisePartialPreIntegrator> partial;
    partial->SetTableTolerance(tol);
    const double pworst = MaxDifference(Render(data, property, camera, partial), ref);
    std::cout << "  PartialPre, TableTolerance " << tol << ": table " << partial->GetTableInUse()[0]
              << " x " << partial->GetTableInUse()[1] << " (" << partial->GetTableMemory()
              << " bytes), max pixel error " << pworst << "\n";
    Check(pworst <= tol, std::string(name) + ": PartialPre within TableTolerance " + std::to_string(tol));

    vtkNew<vtkPiecewisePreIntegrator> pre;
    pre->SetTableTolerance(tol);
    const double fworst = MaxDifference(Render(data, property, camera, pre), ref);
    std::cout << "  Pre, TableTolerance " << tol << ": " << pre->GetTableScalarResolution()
              << "^2 x " << pre->GetTableLengthResolution() << " (" << pre->GetTableMemory()
              << " bytes), " << pre->GetNumberOfExactCells() << " exact cells (share "
              << pre->GetExactShare() << "), measured " << pre->GetTableError()
              << ", measurement work " << pre->GetMeasurementWork()
              << (pre->GetMeasurementLimited() ? " (limited)" : "") << ", max pixel error "
              << fworst << "\n";
    Check(fworst <= tol, std::string(name) + ": Pre within TableTolerance " + std::to_string(tol));
    Check(pre->GetTableError() <= 0.5 * tol, std::string(name) + ": Pre's looked-up cells within half the tolerance");
    if (adaptive->GetNumberOfSimplifiedBreakpoints() <
      adaptive->GetTransferFunctionModel(0)->GetNumberOfBreakpoints())
    {
      ++*fewerBreakpoints;
    }
  }
}
// |beta(table) - beta(exact)| sampled densely (5 x 5 interior points of
// every cell reached by mean optical depths up to tMax), through the same
// lookup Integrate() uses.
double DenseTableError(int ng, int nr, double tMax)
{
  const auto table = vtkPiecewisePartialPreIntegrator::GetSharedTable(ng, nr);
  const vtkPiecewiseKernels::PsiTable kernel{ table->data(), ng, nr };
  const double wMax = tMax < HUGE_VAL ? 1.0 - 1.0 / std::sqrt(1.0 + tMax) : 1.0;
  double worst = 0.0;
  for (int i = 0; i < ng - 1 && i <= wMax * (ng - 1); ++i)
  {
    for (int j = 0; j < nr - 1; ++j)
    {
      for (int u = 1; u <= 9; u += 2)
      {
        for (int v = 1; v <= 9; v += 2)
        {
          const double w = (i + 0.1 * u) / (ng - 1), q = (j + 0.1 * v) / (nr - 1);
          const double t = 1.0 / ((1.0 - w) * (1.0 - w)) - 1.0;
          const double a = 2.0 * t * q * q, b = 2.0 * t * (1.0 - q * q);
          double wf, wb, alpha;
          const double opacity = vtkPiecewiseLinearKernel::Weights(a, b, wf, wb);
          const double exact = wb / opacity;
          const double looked = kernel.BetaAt(a, b, alpha);
          worst = std::max(worst, std::abs(looked - exact));
        }
      }
    }
  }
  return worst;
}

// The thin-piece kernel's remainder: |beta - expansion| <= K s^2 for
// s = a + b <= MaximumDepth, against the exact kernel on a fine grid.
void CheckThinKernel()
{
  using Thin = vtkPiecewiseKernels::Thin;
  double worst = 0.0;
  for (int i = 1; i <= 200; ++i)
  {
    const double s = Thin::MaximumDepth * i / 200.0;
    for (int k = 0; k <= 100; ++k)
    {
      const double r = k / 100.0, a = r * s, b = s - a;
      double wf, wb;
      const double alpha = vtkPiecewiseLinearKernel::Weights(a, b, wf, wb);
      const double exact = wb / alpha;
      const double series = (2.0 - r) / 3.0 + s * (r * r - r - 1.0) / 30.0;
      worst = std::max(worst, std::abs(exact - series) / (s * s));
    }
  }
  std::cout << "thin-piece kernel: max |beta remainder| / s^2 = " << worst << " (bound "
            << Thin::RemainderConstant << ")\n";
  Check(worst <= Thin::RemainderConstant, "the thin-piece remainder is within K s^2");
  // And through the kernel itself: one piece of colour 0 -> 1.
  vtkPiecewiseKernels::Value f{ { 0, 0, 0 }, 0.3 }, b{ { 1, 1, 1 }, 0.9 };
  double thin[4], exact[4];
  vtkPiecewiseKernels::Thin()(1.0, f, b, thin);
  vtkPiecewiseKernels::Linear()(1.0, f, b, exact);
  const double s = 1.2;
  Check(std::abs(thin[3] - exact[3]) <= 1e-15 && std::abs(thin[0] - exact[0]) <= Thin::RemainderConstant * s * s * exact[3],
    "the thin-piece kernel: exact alpha, colour within K s^2 alpha |dL|");
  // The very-thin kernel's series alpha: below the exact one by at most
  // t^5/120 (plus its rounding, a few ulp) for t <= its maximum depth.
  using Series = vtkPiecewiseKernels::ThinSeries;
  double worstSeries = 0.0;
  for (int i = 0; i <= 4000; ++i)
  {
    const double t = Series::MaximumDepth * std::pow(1e-6, 1.0 - i / 4000.0);
    const double exactAlpha = -std::expm1(-t);
    const double series = Series::Alpha(t);
    const double excess = (exactAlpha - series) - std::pow(t, 5) / 120.0;
    worstSeries = std::max(worstSeries, excess / exactAlpha);
    Check(series <= exactAlpha * (1.0 + 1e-15) && excess <= 1e-15 * exactAlpha,
      "the series alpha at t = " + PiecewiseTest::Num(t) + ": " + PiecewiseTest::Num(series) +
        " against " + PiecewiseTest::Num(exactAlpha));
  }
  std::cout << "very-thin kernel: max (alpha - series - t^5/120) / alpha = " << worstSeries
            << "\n";
  // Its division-free weights are the thin-piece expansion's (beta with
  // r = a / s, as above) with that alpha, to rounding, over the depths it is
  // used at; nothing at s = 0.
  double worstWeights = 0.0;
  for (int i = 0; i <= 100; ++i)
  {
    const double sd = 2.0 * Series::MaximumDepth * std::pow(1e-8, i / 100.0);
    for (int k = 0; k <= 20; ++k)
    {
      const vtkPiecewiseKernels::Value f2{ { 1, 0, 0.5 }, sd * k / 20.0 },
        b2{ { 0, 1, 0.25 }, sd * (20 - k) / 20.0 };
      double fast[4], expansion[4];
      Series()(1.0, f2, b2, fast);
      const double a = f2.Tau, s = a + b2.Tau, r = a / s;
      const double alpha = Series::Alpha(0.5 * s);
      const double beta = (2.0 - r) / 3.0 + s * (r * r - r - 1.0) / 30.0;
      vtkPiecewiseKernels::Emit(f2, b2, alpha * (1.0 - beta), alpha * beta, alpha, expansion);
      for (int c = 0; c < 4; ++c)
      {
        worstWeights = std::max(worstWeights, std::abs(fast[c] - expansion[c]) / expansion[3]);
      }
    }
  }
  std::cout << "very-thin kernel: division-free weights against the expansion: " << worstWeights
            << " of alpha\n";
  Check(worstWeights <= 1e-14, "the division-free weights are the expansion's");
  const vtkPiecewiseKernels::Value clear{ { 1, 1, 1 }, 0.0 };
  double none[4];
  Series()(1.0, clear, clear, none);
  Check(none[0] == 0.0 && none[1] == 0.0 && none[2] == 0.0 && none[3] == 0.0,
    "a transparent piece adds nothing through the division-free weights");
}

void CheckTableChooser(vtkDataSet* data, vtkVolumeProperty* property)
{
  size_t previous = 0;
  for (double betaTol : { 1e-4, 1e-3, 1e-2 })
  {
    for (double tMax : { 2.0, HUGE_VAL })
    {
      int size[2];
      const double measured = vtkPiecewisePartialPreIntegrator::ChooseTableSize(betaTol, tMax, size);
      const double dense = DenseTableError(size[0], size[1], tMax);
      std::cout << "beta tolerance " << betaTol << ", mean optical depth <= " << tMax << ": "
                << size[0] << " x " << size[1] << ", measured " << measured << ", dense " << dense
                << "\n";
      Check(measured <= betaTol, "chosen table meets its beta tolerance");
      Check(dense <= betaTol, "a dense sampling of the chosen table stays within the tolerance");
      if (tMax == HUGE_VAL)
      {
        const size_t bytes = sizeof(float) * size[0] * size[1];
        Check(previous == 0 || bytes <= previous, "a looser tolerance never needs more memory");
        previous = bytes;
      }
    }
  }

  // With a mapper the longest chord bounds the optical depth: never a larger table.
  vtkNew<vtkUnstructuredGridVolumeRayCastMapper> mapper;
  mapper->SetInputData(data);
  vtkNew<vtkVolume> withMapper, without;
  withMapper->SetMapper(mapper);
  withMapper->SetProperty(property);
  without->SetProperty(property);
  vtkDataArray* scalars = data->GetPointData()->GetScalars();
  vtkNew<vtkPiecewisePartialPreIntegrator> a, b;
  a->SetTableTolerance(1.0 / 1024);
  b->SetTableTolerance(1.0 / 1024);
  a->Initialize(withMapper, scalars);
  b->Initialize(without, scalars);
  std::cout << "TableTolerance 1/1024: with the scene's chord " << a->GetTableInUse()[0] << " x "
            << a->GetTableInUse()[1] << " (" << a->GetTableMemory() << " bytes), without "
            << b->GetTableInUse()[0] << " x " << b->GetTableInUse()[1] << " ("
            << b->GetTableMemory() << " bytes)\n";
  Check(a->GetTableMemory() > 0 && a->GetTableMemory() <= b->GetTableMemory(),
    "the scene's optical depth range never needs a larger table");
  Check(a->GetTableError() <= 1.0 / 1024, "the table error is reported");
}
//------------------------------------------------------------------------------
// Whole segments (vtkPiecewiseKernels::Whole from the model's integrals)
// against their exact pieces (the linear kernel, composited): the integrals'
// Tau and Emission differences match the pieces' sums, Variation bounds the
// change of L, and each channel is within ErrorConstant dl D^3 of the exact
// colour for D <= 1 (plus the rounding the adaptive integrator budgets),
// in both directions, for random segments crossing 1 to ~100 breakpoints.
void CheckWholeSegments(const char* name, vtkPiecewiseTransferFunction model, double gradientScale)
{
  using Integral = vtkPiecewiseTransferFunction::Integral;
  using Value = vtkPiecewiseTransferFunction::Value;
  using Whole = vtkPiecewiseKernels::Whole;
  model.BuildIntegrals();
  const double x0 = model.GetMinimumScalar(), x1 = model.GetMaximumScalar();
  const double light = std::max(1.0, model.GetMaximumLuminance());
  unsigned long long state = 12345;
  auto uniform = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  double worstRatio = 0.0, worstIntegral = 0.0, worstFirstOrder = 0.0;
  int crossing = 0, variationFails = 0, boundFails = 0, integralFails = 0;
  for (int i = 0; i < 20000; ++i)
  {
    // Ends anywhere in (and a little beyond) the range, spans from tiny to all.
    const double span = (x1 - x0) * std::pow(1e-4, uniform());
    const double sf = x0 - 0.05 * (x1 - x0) + uniform() * 1.1 * (x1 - x0);
    const double sb = sf + (uniform() < 0.5 ? -span : span);
    const double lo = std::min(sf, sb), hi = std::max(sf, sb);
    const int jlo = model.Locate(lo), jhi = model.Locate(hi);
    if (jlo == jhi)
    {
      continue;
    }
    ++crossing;
    const Integral a = model.IntegralTo(jlo, lo), b = model.IntegralTo(jhi, hi);
    // A length giving a random depth in [1e-3, 1] (where tau allows).
    const double dTau = b.Tau - a.Tau;
    if (!(dTau > 0.0))
    {
      continue;
    }
    const double targetD = std::pow(1e-3, uniform()) * gradientScale;
    const double length = targetD * (hi - lo) / dTau;
    const double g = length / (hi - lo), D = g * dTau;
    if (!(D <= 1.0))
    {
      continue;
    }
    // The exact pieces: their sums and the composite.
    double exact[4] = { 0, 0, 0, 0 }, tauSum = 0.0, emission[3] = { 0, 0, 0 };
    double lmin[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, lmax[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
    model.ForEachPiece(sf, sb, length, [&](double l, const Value& f, const Value& bk) {
      double rgba[4];
      vtkPiecewiseKernels::Linear()(l, f, bk, rgba);
      vtkPiecewiseCompositing::Under(exact, rgba);
      tauSum += 0.5 * (f.Tau + bk.Tau) * l;
      for (int c = 0; c < 3; ++c)
      {
        emission[c] += l * (f.L[c] * f.Tau / 3.0 + (f.L[c] * bk.Tau + bk.L[c] * f.Tau) / 6.0 +
                             bk.L[c] * bk.Tau / 3.0);
        lmin[c] = std::min({ lmin[c], f.L[c], bk.L[c] });
        lmax[c] = std::max({ lmax[c], f.L[c], bk.L[c] });
      }
    });
    const double ts = std::abs(a.Tau) + std::abs(b.Tau);
    const double rounding = 8.0 * DBL_EPSILON * light * ts * (1.0 + g * ts) * g;
    double integralError = std::abs(tauSum - D) / (D + 1e-300);
    for (int c = 0; c < 3; ++c)
    {
      integralError = std::max(integralError,
        std::abs(emission[c] - g * (b.Emission[c] - a.Emission[c])) / (D * light));
    }
    worstIntegral = std::max(worstIntegral, integralError);
    integralFails += !(integralError <= 1e-9);
    double dl = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      dl = std::max(dl, lmax[c] - lmin[c]);
    }
    const double variation = b.Variation - a.Variation;
    variationFails += !(dl <= variation * (1.0 + 1e-12) + 1e-15);
    const double q = -std::expm1(-D) / D;
    double rgba[4];
    Whole::Emission(a, b, g, sf < sb ? 1.0 : -1.0, D, q, rgba);
    const double bound = Whole::ErrorConstant * variation * D * D * D + rounding;
    for (int c = 0; c < 4; ++c)
    {
      const double err = std::abs(rgba[c] - exact[c]);
      worstRatio = std::max(worstRatio, err / bound);
      boundFails += !(err <= bound);
    }
    // Zeroth order alone (E alpha / D) errs by up to dl D^2 / 4: the first
    // term matters, so the bound above tests it.
    for (int c = 0; c < 3; ++c)
    {
      worstFirstOrder = std::max(
        worstFirstOrder, std::abs(q * g * (b.Emission[c] - a.Emission[c]) - exact[c]) / bound);
    }
  }
  std::cout << name << ": " << crossing << " crossing segments, worst error / bound "
            << worstRatio << " (zeroth order alone: " << worstFirstOrder
            << "), integrals' relative error " << worstIntegral << "\n";
  Check(crossing > 1000, std::string(name) + ": the segments cross breakpoints");
  Check(integralFails == 0, std::string(name) + ": the integrals' differences are the pieces' sums");
  Check(variationFails == 0, std::string(name) + ": Variation bounds the change of L");
  Check(boundFails == 0, std::string(name) + ": whole segments within ErrorConstant dl D^3");
  Check(worstFirstOrder > 1.0, std::string(name) + ": the first-order term is needed");
}

vtkSmartPointer<vtkVolumeProperty> ParaViewDefault()
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  std::string error;
  Check(PiecewiseColorMaps::Apply("paraview", 0.0, 1.0, property, error), "ParaView's map: " + error);
  return property;
}

vtkPiecewiseTransferFunction BuildModel(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity)
{
  vtkPiecewiseTransferFunction model;
  std::string error;
  Check(model.Build(color, nullptr, opacity, 1.0, vtkPiecewiseTransferFunction::Extinction, 1e-6,
          &error),
    "the model builds: " + error);
  return model;
}

void CheckWholeSegments()
{
  // ParaView's default: Cool to Warm, Diverging, discretized to 256 steps,
  // with its opacity ramp.
  const vtkSmartPointer<vtkVolumeProperty> paraview = ParaViewDefault();
  CheckWholeSegments("whole segments, ParaView's default",
    BuildModel(paraview->GetRGBTransferFunction(), paraview->GetScalarOpacity()), 1.0);
  // A smooth dense map with jumps at the range's edges (no clamping).
  vtkNew<vtkColorTransferFunction> smooth;
  vtkNew<vtkPiecewiseFunction> opacity;
  for (int i = 0; i <= 64; ++i)
  {
    const double s = i / 64.0;
    smooth->AddRGBPoint(s, 0.5 + 0.5 * std::sin(7 * s), 0.5 + 0.4 * std::cos(9 * s), s * s);
    opacity->AddPoint(s, 0.05 + std::abs(std::sin(4 * s)));
  }
  smooth->ClampingOff();
  opacity->ClampingOff();
  CheckWholeSegments("whole segments, a smooth 64-node map", BuildModel(smooth, opacity), 1.0);
}

//------------------------------------------------------------------------------
// Segments whose ends lie far beyond the range (a fuzzer finding: the
// moments of a segment to -7.5e304 overflow) are walked in pieces, not taken
// whole with a NaN: the colour stays finite and >= 0, alpha in [0, 1].
void CheckHugeScalars()
{
  // Nearly transparent below the range (clamped): a segment reaching far
  // below is thin, so it qualifies for the whole path, but its moments
  // overflow.
  const vtkSmartPointer<vtkVolumeProperty> property = ParaViewDefault();
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  opacity->RemoveAllPoints();
  opacity->AddPoint(0.0, 1e-24);
  opacity->AddPoint(1.0, 0.5);
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);
  vtkNew<vtkDoubleArray> scalars;
  scalars->InsertNextValue(0.0);
  vtkNew<vtkPiecewiseAdaptiveIntegrator> adaptive;
  adaptive->Initialize(volume, scalars);
  const double segments[][3] = { { 5.96875, 5.53125, -7.4799571785902178e+304 },
    { 1.0, 0.5, 1e300 }, { 1.0, -1e308, 0.7 }, { 2.0, 1e308, -1e308 }, { 1e-300, 0.2, 0.9 } };
  for (const auto& seg : segments)
  {
    vtkNew<vtkDoubleArray> lengths, nearS, farS;
    lengths->InsertNextValue(seg[0]);
    nearS->InsertNextValue(seg[1]);
    farS->InsertNextValue(seg[2]);
    float rgba[4] = { 0, 0, 0, 0 };
    adaptive->Integrate(lengths, nearS, farS, rgba);
    bool ok = rgba[3] >= 0.0f && rgba[3] <= 1.0f;
    for (int c = 0; c < 3; ++c)
    {
      ok = ok && std::isfinite(rgba[c]) && rgba[c] >= 0.0f;
    }
    Check(ok,
      "a segment from " + PiecewiseTest::Num(seg[1]) + " to " + PiecewiseTest::Num(seg[2]) +
        ": finite colour, alpha in [0, 1] (" + PiecewiseTest::Num(rgba[0]) + " " +
        PiecewiseTest::Num(rgba[3]) + ")");
  }
}

//------------------------------------------------------------------------------
// The base class's one accuracy control (user interfaces set it for any
// integrator): the Adaptive integrator's Tolerance, ignored by the others.
void CheckPixelTolerance()
{
  for (const auto& integrator : PiecewiseTest::AllIntegrators())
  {
    auto* piecewise = vtkPiecewiseRayIntegrator::SafeDownCast(integrator);
    if (!PiecewiseTest::Check(piecewise != nullptr, "a registered integrator is Piecewise's"))
    {
      continue;
    }
    auto* adaptive = vtkPiecewiseAdaptiveIntegrator::SafeDownCast(piecewise);
    PiecewiseTest::Check(piecewise->AcceptsPixelTolerance() == (adaptive != nullptr),
      std::string(piecewise->GetClassName()) + ": AcceptsPixelTolerance");
    piecewise->SetPixelTolerance(1.0 / 256.0);
    if (adaptive)
    {
      PiecewiseTest::Check(adaptive->GetTolerance() == 1.0 / 256.0,
        "SetPixelTolerance sets the Adaptive integrator's Tolerance: " +
          PiecewiseTest::Num(adaptive->GetTolerance()));
    }
  }
}

} // namespace

int TestPiecewiseAdaptiveIntegrator(int argc, char* argv[])
{
  vtkNew<vtkPiecewiseSceneSource> scene;
  scene->SetResolution(10);
  scene->Update();
  vtkNew<vtkCamera> camera;
  camera->SetPosition(3, 2, 4);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewAngle(30);

  int fewer = 0;
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  CheckScene("generated scene", scene->GetOutput(), property, camera, &fewer);
  CheckTableChooser(scene->GetOutput(), property);
  CheckThinKernel();
  CheckWholeSegments();
  CheckPixelTolerance();

  // A densely noded, smooth transfer function (a preset sampled from smooth
  // curves): most nodes are redundant at loose tolerances.
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  for (int i = 0; i <= 64; ++i)
  {
    const double s = i / 64.0;
    color->AddRGBPoint(s, 0.5 + 0.5 * std::sin(3 * s), 0.5 + 0.4 * std::cos(5 * s), s);
    opacity->AddPoint(s, 0.2 + 0.5 * s + 0.001 * std::sin(20 * s));
  }
  vtkNew<vtkVolumeProperty> dense;
  dense->SetColor(color);
  dense->SetScalarOpacity(opacity);
  dense->SetScalarOpacityUnitDistance(0.3);
  CheckHugeScalars();
  fewer = 0;
  CheckScene("dense transfer function", scene->GetOutput(), dense, camera, &fewer);
  Check(fewer >= 1, "loose tolerances simplify a densely noded transfer function");

  // ParaView's default map (discretized: most segments cross steps, so the
  // adaptive integrator takes many whole, from the model's integrals).
  const vtkSmartPointer<vtkVolumeProperty> pv = ParaViewDefault();
  pv->SetScalarOpacityUnitDistance(0.2);
  CheckScene("generated scene, ParaView's default map", scene->GetOutput(), pv, camera, &fewer);
  // Few, wide, contrasting steps (a rainbow in 12 bins) and dense material:
  // crossings with large colour changes, where the whole-segment bound
  // decides.
  vtkNew<vtkDiscretizableColorTransferFunction> bands;
  bands->SetColorSpaceToHSV();
  bands->AddRGBPoint(0.0, 1.0, 0.0, 0.0);
  bands->AddRGBPoint(0.5, 0.0, 1.0, 0.0);
  bands->AddRGBPoint(1.0, 0.0, 0.0, 1.0);
  bands->DiscretizeOn();
  bands->SetNumberOfValues(12);
  vtkNew<vtkVolumeProperty> banded;
  banded->SetColor(bands);
  banded->SetScalarOpacity(pv->GetScalarOpacity());
  banded->SetScalarOpacityUnitDistance(0.05);
  CheckScene("generated scene, 12 rainbow bands", scene->GetOutput(), banded, camera, &fewer);

  // The real scene, when present.
  const std::string dir = PiecewiseTest::DataDirectory(argc, argv);
  const std::string post = dir + "/post.vtk";
  if (!dir.empty() && std::ifstream(post).good())
  {
    PiecewiseScene::Scene real;
    std::string error;
    vtkNew<vtkVolumeProperty> p;
    vtkNew<vtkCamera> c;
    const bool loaded = PiecewiseScene::Load(post, "Pressure", nullptr, real, error) &&
      PiecewiseScene::DefaultView(real, p, c);
    Check(loaded, "post.vtk loads: " + error);
    vtkDataSet* data = real.Data;
    int unused = 0;
    if (loaded)
    {
      CheckScene("post.vtk", data, p, c, &unused);
    }
  }
  else
  {
    // Testing/Data has it: a clone without it is broken, not a reason to skip.
    PiecewiseTest::Check(false, "post.vtk not found in '" + dir + "' (Testing/Data)");
  }
  return PiecewiseTest::Result();
}
