// Tests of full pre-integration (vtkPiecewisePreIntegrator) against the exact
// vtkPiecewiseLinearIntegrator: accuracy over random segments and its fall
// with the scalar resolution, thin and long segments, outside the range,
// table memory, progress events and rebuilds, the automatic maximum length,
// the multi-component fallback, an empty opacity function, and the table
// choice from a tolerance within its measurement budget.
#include "PiecewiseTestSupport.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"
#include "vtkCallbackCommand.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseIntegratorDescription.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewisePreIntegrator.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkPiecewiseRayIntegrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using PiecewiseTest::Check;

struct Segment
{
  double Length, Front, Back;
};

// One segment behind the ray so far, `color`.
void Integrate(vtkUnstructuredGridVolumeRayIntegrator* integrator, const Segment& s, float color[4])
{
  vtkNew<vtkDoubleArray> lengths, nearS, farS;
  lengths->InsertNextValue(s.Length);
  nearS->InsertNextValue(s.Front);
  farS->InsertNextValue(s.Back);
  integrator->Integrate(lengths, nearS, farS, color);
}

// One segment alone, from a transparent ray.
void Run(vtkUnstructuredGridVolumeRayIntegrator* integrator, const Segment& s, double rgba[4])
{
  float color[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  Integrate(integrator, s, color);
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = color[c];
  }
}

struct Errors
{
  double Rms = 0.0, Max = 0.0;
  bool Finite = true, NonNegative = true, AlphaAtMostOne = true;
};

Errors Compare(vtkUnstructuredGridVolumeRayIntegrator* pre,
  vtkUnstructuredGridVolumeRayIntegrator* exact, const std::vector<Segment>& segments)
{
  Errors e;
  double sum = 0.0;
  for (const Segment& s : segments)
  {
    double a[4], b[4];
    Run(pre, s, a);
    Run(exact, s, b);
    for (int c = 0; c < 4; ++c)
    {
      e.Finite = e.Finite && std::isfinite(a[c]);
      e.NonNegative = e.NonNegative && a[c] >= 0.0;
      const double d = std::abs(a[c] - b[c]);
      sum += d * d;
      e.Max = std::max(e.Max, d);
    }
    e.AlphaAtMostOne = e.AlphaAtMostOne && a[3] <= 1.0;
  }
  e.Rms = std::sqrt(sum / (4.0 * segments.size()));
  return e;
}

struct EventLog
{
  int Start = 0, End = 0, Progress = 0;
  double Last = -1.0;
  bool Monotone = true;
};

void OnEvent(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  EventLog* log = static_cast<EventLog*>(clientData);
  if (event == vtkCommand::StartEvent)
  {
    ++log->Start;
  }
  else if (event == vtkCommand::EndEvent)
  {
    ++log->End;
  }
  else if (event == vtkCommand::ProgressEvent)
  {
    const double p = *static_cast<double*>(callData);
    log->Monotone = log->Monotone && p >= log->Last && p >= 0.0 && p <= 1.0;
    log->Last = p;
    ++log->Progress;
  }
}

void CountError(vtkObject*, unsigned long, void* clientData, void*)
{
  ++*static_cast<int*>(clientData);
}
} // namespace

int TestPiecewisePreIntegrator(int, char*[])
{
  // Colour and opacity nodes that do not line up, and an opacity spike 0.02
  // wide at 0.75 (five cells of the default grid, 1.3 of a 64 grid).
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(0.3, 0.2, 0.9, 0.3);
  color->AddRGBPoint(0.7, 0.9, 0.8, 0.1);
  color->AddRGBPoint(1.0, 1.0, 0.2, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.05, 0.0);
  opacity->AddPoint(0.45, 0.6);
  opacity->AddPoint(0.55, 0.2);
  opacity->AddPoint(0.74, 0.1);
  opacity->AddPoint(0.75, 1.0);
  opacity->AddPoint(0.76, 0.1);
  opacity->AddPoint(0.95, 0.3);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);

  vtkNew<vtkDoubleArray> scalars;
  for (int i = 0; i <= 100; ++i)
  {
    scalars->InsertNextValue(-0.3 + 1.6 * i / 100.0);
  }

  vtkNew<vtkPiecewiseLinearIntegrator> exact;
  exact->Initialize(volume, scalars);
  Check(exact->IsValid(), "the exact integrator initializes");

  vtkNew<vtkPiecewisePreIntegrator> pre;
  Check(pre->GetScalarResolution() == 256 && pre->GetLengthResolution() == 32 &&
      pre->GetMaximumLength() == 0.0,
    "defaults 256, 32, automatic maximum length");
  EventLog events;
  vtkNew<vtkCallbackCommand> onEvent;
  onEvent->SetCallback(OnEvent);
  onEvent->SetClientData(&events);
  pre->AddObserver(vtkCommand::StartEvent, onEvent);
  pre->AddObserver(vtkCommand::EndEvent, onEvent);
  pre->AddObserver(vtkCommand::ProgressEvent, onEvent);

  // 1. Build: events, memory, the automatic maximum length (no mapper: four
  // unit distances).
  const auto t0 = std::chrono::steady_clock::now();
  pre->Initialize(volume, scalars);
  const double buildSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "table build at 256 x 256 x 32: " << buildSeconds << " s\n";
  Check(pre->IsValid(), "the pre-integrator initializes");
  Check(events.Start == 1 && events.End == 1, "one StartEvent and one EndEvent per build");
  Check(events.Progress == 256, "one ProgressEvent per scalar-axis offset, got " +
      std::to_string(events.Progress));
  Check(events.Monotone && events.Last == 1.0, "progress rises to 1.0");
  const size_t expectedMemory = 4u * 256u * 256u * (1u + 3u * 32u);
  Check(pre->GetTableMemory() == expectedMemory,
    "table memory " + std::to_string(pre->GetTableMemory()) + " bytes, expected " +
      std::to_string(expectedMemory));
  const double lmax = pre->GetEffectiveMaximumLength();
  Check(lmax == 4.0, "automatic maximum length without a mapper is 4 unit distances, got " +
      std::to_string(lmax));
  double range[2];
  pre->GetTableScalarRange(range);
  Check(range[0] == 0.0 && range[1] == 1.0, "scalar axis over the breakpoint range");

  // 2. Nothing changed: no rebuild.
  pre->Initialize(volume, scalars);
  Check(events.Progress == 256 && events.Start == 1, "a second Initialize does not rebuild");

  // 3. Random segments: lengths log-uniform 1e-6 .. 2 lmax; scalars uniform
  // over the range, 10 % outside it, 10 % constant.
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto scalar = [&]() {
    const double u = uniform(rng);
    if (u < 0.05)
    {
      return -0.3 * uniform(rng);
    }
    if (u < 0.10)
    {
      return 1.0 + 0.3 * uniform(rng);
    }
    return uniform(rng);
  };
  std::vector<Segment> segments(6000);
  for (Segment& s : segments)
  {
    s.Length = 1e-6 * std::pow(2.0 * lmax / 1e-6, uniform(rng));
    s.Front = scalar();
    s.Back = uniform(rng) < 0.1 ? s.Front : scalar();
  }

  // Error bound. Constant segments (s_f == s_b) are integrated exactly, so
  // the error is the tables'. Bilinear interpolation errs by
  // h^2/8 (|f_xx| + |f_yy|) with h = 1/255. For T = (1/d) integral tau
  // (d = |s_b - s_f|), T_xx ~ tau'(end) / d: largest where an end lies on a
  // flank of the spike (|tau'| = 90, 4 % of the segments have an end on
  // one), with d ~ 1/3 about 270, so dT ~ 5e-4. alpha and C change by
  // l exp(-T l) dT, whose RMS over log-uniform l (T ~ 0.3) is 0.42 dT: an
  // RMS of sqrt(0.04) x 0.42 x 5e-4 ~ 4e-5, plus similar for C / alpha and the
  // floor of the log-l interpolation (step 0.30, measured 3e-5 at N = 1024):
  // expected ~7e-5, asserted 3e-4. At 64 the scalar part grows 16x (second
  // order) to ~1.2e-3 over the unchanged 3e-5 floor, so the RMS should fall
  // by ~15x from 64 to 256: asserted 6x.
  const Errors e256 = Compare(pre, exact, segments);
  std::cout << "256: RMS " << e256.Rms << ", max " << e256.Max << "\n";
  Check(e256.Finite, "no NaN or infinity at 256");
  Check(e256.NonNegative, "all channels >= 0 at 256");
  Check(e256.AlphaAtMostOne, "alpha <= 1 at 256");
  Check(e256.Rms <= 3e-4, "RMS error at 256 is " + std::to_string(e256.Rms) + " > 3e-4");

  // 4. Thin segments at grid scalars (no scalar interpolation): VTK's table
  // drops them, this one keeps colour / alpha to 1e-3 and alpha exact.
  {
    const double h = 1.0 / 255.0;
    double worstRatio = 0.0, worstAlpha = 0.0;
    int tested = 0;
    for (int t = 0; t < 400; ++t)
    {
      const Segment s = { 1e-6, h * static_cast<int>(uniform(rng) * 256),
        h * static_cast<int>(uniform(rng) * 256) };
      double a[4], b[4];
      Run(pre, s, a);
      Run(exact, s, b);
      if (!(b[3] > 0.0))
      {
        Check(a[3] == 0.0, "a transparent thin segment stays transparent");
        continue;
      }
      ++tested;
      Check(a[3] > 0.0, "a thin segment is not dropped");
      worstAlpha = std::max(worstAlpha, std::abs(a[3] / b[3] - 1.0));
      for (int c = 0; c < 3; ++c)
      {
        const double ra = a[c] / a[3], rb = b[c] / b[3];
        worstRatio = std::max(worstRatio, std::abs(ra - rb) / std::max(rb, 1e-3));
      }
    }
    std::cout << "thin segments: colour/alpha relative error " << worstRatio << ", alpha "
              << worstAlpha << " (" << tested << " segments)\n";
    Check(tested > 100, "enough non-transparent thin segments");
    Check(worstRatio <= 1e-3, "thin colour / alpha relative error " + std::to_string(worstRatio));
    Check(worstAlpha <= 1e-5, "thin alpha relative error " + std::to_string(worstAlpha));
  }

  // 5. Longer than the maximum length: cut into sub-segments (3.5 lmax) or,
  // beyond 64 of them, exact (1000 lmax); also entering from outside.
  {
    const Segment longOnes[] = { { 3.5 * lmax, 0.2, 0.9 }, { 3.5 * lmax, 0.9, 0.2 },
      { 1000.0 * lmax, 0.0, 1.0 }, { 2.5 * lmax, -0.2, 1.2 }, { 7.0 * lmax, 0.6, 0.6 },
      { 1.5 * lmax, 0.76, 0.74 } };
    for (const Segment& s : longOnes)
    {
      double a[4], b[4];
      Run(pre, s, a);
      Run(exact, s, b);
      double worst = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        worst = std::max(worst, std::abs(a[c] - b[c]));
      }
      Check(worst <= 5e-3,
        "segment of length " + std::to_string(s.Length) + " from " + std::to_string(s.Front) +
          " to " + std::to_string(s.Back) + ": error " + std::to_string(worst));
    }
  }

  // 6. Entirely outside the range: constant, so exact.
  {
    const Segment outside[] = { { 0.7, -0.2, -0.1 }, { 0.7, 1.1, 1.3 }, { 2.0, 1.2, 1.2 } };
    for (const Segment& s : outside)
    {
      double a[4], b[4];
      Run(pre, s, a);
      Run(exact, s, b);
      for (int c = 0; c < 4; ++c)
      {
        Check(std::abs(a[c] - b[c]) <= 1e-6, "a segment outside the range is exact");
      }
    }
  }

  // 7. A ray of many segments in one call composites like the exact one.
  {
    vtkNew<vtkDoubleArray> lengths, nearS, farS;
    double s = 0.1;
    for (int i = 0; i < 32; ++i)
    {
      const double next = 0.5 + 0.45 * std::sin(0.4 * i);
      lengths->InsertNextValue(0.02 + 0.01 * (i % 3));
      nearS->InsertNextValue(s);
      farS->InsertNextValue(next);
      s = next;
    }
    float a[4] = { 0, 0, 0, 0 }, b[4] = { 0, 0, 0, 0 };
    pre->Integrate(lengths, nearS, farS, a);
    exact->Integrate(lengths, nearS, farS, b);
    for (int c = 0; c < 4; ++c)
    {
      Check(std::abs(a[c] - b[c]) <= 2e-3, "a ray of 32 segments, channel " + std::to_string(c));
    }
  }

  // 8. The error falls with the scalar resolution; a changed resolution
  // rebuilds.
  pre->SetScalarResolution(64);
  pre->Initialize(volume, scalars);
  Check(events.Progress == 256 + 64 && events.Start == 2, "a new resolution rebuilds");
  Check(pre->GetTableMemory() == 4u * 64u * 64u * (1u + 3u * 32u), "table memory at 64");
  const Errors e64 = Compare(pre, exact, segments);
  std::cout << "64: RMS " << e64.Rms << ", max " << e64.Max << "; ratio " << e64.Rms / e256.Rms
            << "\n";
  Check(e64.Finite && e64.NonNegative && e64.AlphaAtMostOne, "valid output at 64");
  Check(e64.Rms >= 6.0 * e256.Rms,
    "RMS error falls by >= 6x from 64 to 256: " + std::to_string(e64.Rms) + " vs " +
      std::to_string(e256.Rms));
  pre->SetScalarResolution(256);

  // 9. A changed transfer function rebuilds.
  opacity->AddPoint(0.2, 0.05);
  exact->Initialize(volume, scalars);
  pre->Initialize(volume, scalars);
  Check(events.Start == 3 && events.Progress == 256 + 64 + 256, "a changed function rebuilds");
  Check(Compare(pre, exact, segments).Rms <= 3e-4, "accurate after the rebuild");

  // 10a. Other models: non-clamped functions (jumps to zero at the range's
  // ends), a single node (a zero-width range), and opacity 1 under the
  // per-unit-distance model (tau 1e30 at the spike: opaque there, smeared
  // over one cell by the table, so only a loose bound).
  {
    std::vector<Segment> few(segments.begin(), segments.begin() + 2000);
    auto variant = [&](vtkVolumeProperty* p, bool perUnit, double bound, const std::string& name) {
      vtkNew<vtkVolume> v;
      v->SetProperty(p);
      vtkNew<vtkPiecewiseLinearIntegrator> e;
      vtkNew<vtkPiecewisePreIntegrator> q;
      if (perUnit)
      {
        e->SetOpacityModelToOpacityPerUnitDistance();
        q->SetOpacityModelToOpacityPerUnitDistance();
      }
      e->Initialize(v, scalars);
      q->Initialize(v, scalars);
      Check(q->IsValid(), name + ": valid");
      const Errors r = Compare(q, e, few);
      std::cout << name << ": RMS " << r.Rms << ", max " << r.Max << "\n";
      Check(r.Finite && r.NonNegative && r.AlphaAtMostOne, name + ": valid output");
      Check(r.Rms <= bound, name + ": RMS " + std::to_string(r.Rms));
    };
    vtkNew<vtkColorTransferFunction> c2;
    c2->DeepCopy(color);
    c2->ClampingOff();
    vtkNew<vtkPiecewiseFunction> o2;
    o2->DeepCopy(opacity);
    o2->ClampingOff();
    vtkNew<vtkVolumeProperty> unclamped;
    unclamped->SetColor(c2);
    unclamped->SetScalarOpacity(o2);
    variant(unclamped, false, 3e-4, "non-clamped");

    vtkNew<vtkColorTransferFunction> c1;
    c1->AddRGBPoint(0.4, 0.3, 0.6, 0.9);
    vtkNew<vtkPiecewiseFunction> o1;
    o1->AddPoint(0.4, 0.7);
    vtkNew<vtkVolumeProperty> single;
    single->SetColor(c1);
    single->SetScalarOpacity(o1);
    variant(single, false, 1e-4, "single node");

    variant(property, true, 0.1, "per unit distance, opacity 1");
  }

  // 10. Automatic maximum length from the mapper's input: the largest cell
  // bounding-box diagonal, recomputed when the data set changes.
  {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    points->InsertNextPoint(0, 0, 1);
    points->InsertNextPoint(2, 2, 2);
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    const vtkIdType tet0[4] = { 0, 1, 2, 3 }, tet1[4] = { 1, 2, 3, 4 };
    grid->InsertNextCell(VTK_TETRA, 4, tet0);
    grid->InsertNextCell(VTK_TETRA, 4, tet1);
    vtkNew<vtkUnstructuredGridVolumeRayCastMapper> mapper;
    mapper->SetInputData(grid);
    vtkNew<vtkVolume> meshed;
    meshed->SetProperty(property);
    meshed->SetMapper(mapper);
    vtkNew<vtkPiecewisePreIntegrator> automatic;
    automatic->SetScalarResolution(16);
    automatic->SetLengthResolution(4);
    automatic->Initialize(meshed, scalars);
    Check(std::abs(automatic->GetEffectiveMaximumLength() - 2.0 * std::sqrt(3.0)) < 1e-12,
      "maximum length is the largest cell diagonal, got " +
        std::to_string(automatic->GetEffectiveMaximumLength()));
    points->SetPoint(4, 3, 3, 3);
    points->Modified();
    automatic->Initialize(meshed, scalars);
    Check(std::abs(automatic->GetEffectiveMaximumLength() - 3.0 * std::sqrt(3.0)) < 1e-12,
      "maximum length follows the data set");
    automatic->SetMaximumLength(0.5);
    automatic->Initialize(meshed, scalars);
    Check(automatic->GetEffectiveMaximumLength() == 0.5, "an explicit maximum length is used");
  }

  // 11. Two independent components: no table, the exact path.
  {
    vtkNew<vtkDoubleArray> two;
    two->SetNumberOfComponents(2);
    two->InsertNextTuple2(0.0, 0.0);
    two->InsertNextTuple2(1.0, 1.0);
    vtkNew<vtkVolumeProperty> independent;
    independent->SetColor(0, color);
    independent->SetScalarOpacity(0, opacity);
    independent->SetColor(1, color);
    independent->SetScalarOpacity(1, opacity);
    vtkNew<vtkVolume> v2;
    v2->SetProperty(independent);
    vtkNew<vtkPiecewisePreIntegrator> p2;
    vtkNew<vtkPiecewiseLinearIntegrator> e2;
    p2->Initialize(v2, two);
    e2->Initialize(v2, two);
    Check(p2->IsValid() && p2->GetTableMemory() == 0, "no table for two components");
    vtkNew<vtkDoubleArray> lengths, nearS, farS;
    nearS->SetNumberOfComponents(2);
    farS->SetNumberOfComponents(2);
    lengths->InsertNextValue(0.8);
    nearS->InsertNextTuple2(0.3, 0.9);
    farS->InsertNextTuple2(0.8, 0.1);
    float a[4] = { 0, 0, 0, 0 }, b[4] = { 0, 0, 0, 0 };
    p2->Integrate(lengths, nearS, farS, a);
    e2->Integrate(lengths, nearS, farS, b);
    Check(a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3] && a[3] > 0.0f,
      "two components integrate exactly");
  }

  // 13. Resolutions from a tolerance. The per-segment criterion (colour
  // error + L_max alpha error, and alpha error, over the exact alpha) is
  // measured at cell centres, edge midpoints and breakpoints and must hold
  // within TableTolerance / 2 there; a denser sampling (4 x 4 other interior
  // points of every looked-up cell, random lengths) must stay within
  // TableTolerance, the margin the pixel bound takes. Cells that fail are
  // integrated exactly.
  {
    // The largest relative error (P.1) of `chosen` against `reference` at
    // 4 x 4 interior points of every cell, random lengths, separately over
    // the looked-up and the exact cells.
    auto sampleCells = [&](vtkPiecewisePreIntegrator* chosen,
                           vtkPiecewiseLinearIntegrator* reference,
                           vtkColorTransferFunction* colors, double& worst, double& worstExact) {
      double lmaxLum = 0.0;
      for (int i = 0; i <= 1000; ++i)
      {
        double rgb[3], r[2];
        colors->GetRange(r);
        colors->GetColor(r[0] + (r[1] - r[0]) * i / 1000.0, rgb);
        lmaxLum = std::max({ lmaxLum, rgb[0], rgb[1], rgb[2] });
      }
      auto relative = [&](const double a[4], const double b[4]) {
        const double da = std::abs(a[3] - b[3]);
        double e = da;
        for (int c = 0; c < 3; ++c)
        {
          e = std::max(e, std::abs(a[c] - b[c]) + lmaxLum * da);
        }
        // float output: 1e-7 relative rounding of either result.
        return e <= 1e-7 * std::max(a[3], b[3]) ? 0.0 : (b[3] > 0.0 ? e / b[3] : HUGE_VAL);
      };
      const int n = chosen->GetTableScalarResolution();
      const std::vector<unsigned char>& exactCells = chosen->GetExactCells();
      double range[2];
      chosen->GetTableScalarRange(range);
      const double l0 = chosen->GetEffectiveMaximumLength() * 1e-6;
      const double l1 = chosen->GetEffectiveMaximumLength();
      worst = worstExact = 0.0;
      for (int i = 0; i + 1 < n; ++i)
      {
        for (int j = 0; j + 1 < n; ++j)
        {
          for (int p = 0; p < 16; ++p)
          {
            const double x =
              range[0] + (range[1] - range[0]) * (i + 0.125 + 0.25 * (p % 4)) / (n - 1);
            const double y =
              range[0] + (range[1] - range[0]) * (j + 0.125 + 0.25 * (p / 4)) / (n - 1);
            const double length = l0 * std::pow(l1 / l0, uniform(rng));
            double a[4], b[4];
            Run(chosen, { length, x, y }, a);
            Run(reference, { length, x, y }, b);
            const double e = relative(a, b);
            double& into = exactCells[static_cast<size_t>(i) * (n - 1) + j] ? worstExact : worst;
            into = std::max(into, e);
          }
        }
      }
    };
    size_t previousMemory = 0;
    for (double tol : { 1.0 / 512, 1.0 / 64 })
    {
      vtkNew<vtkPiecewisePreIntegrator> chosen;
      chosen->SetTableTolerance(tol);
      EventLog log;
      vtkNew<vtkCallbackCommand> count;
      count->SetCallback(OnEvent);
      count->SetClientData(&log);
      chosen->AddObserver(vtkCommand::EndEvent, count);
      const auto c0 = std::chrono::steady_clock::now();
      chosen->Initialize(volume, scalars);
      const double chooseSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      const int n = chosen->GetTableScalarResolution(), nk = chosen->GetTableLengthResolution();
      const std::vector<unsigned char>& exactCells = chosen->GetExactCells();
      std::cout << "TableTolerance " << tol << ": " << n << "^2 x " << nk << ", "
                << chosen->GetTableMemory() << " bytes, " << chosen->GetNumberOfExactCells()
                << " exact cells, share " << chosen->GetExactShare() << ", measured "
                << chosen->GetTableError() << ", measurement work " << chosen->GetMeasurementWork()
                << (chosen->GetMeasurementLimited() ? " (limited)" : "") << ", chosen in "
                << chooseSeconds << " s\n";
      Check(chosen->IsValid() && n >= 16 && n <= 256 && nk >= 4 && nk <= 32,
            "resolutions chosen within 16..ScalarResolution and "
            "4..LengthResolution");
      Check(exactCells.size() == static_cast<size_t>(n - 1) * (n - 1),
            "one exact-cell flag per grid cell");
      Check(chosen->GetTableMemory() ==
              4u * static_cast<size_t>(n) * n * (1u + 3u * nk) + exactCells.size(),
            "memory reported with the flags");
      Check(chosen->GetTableError() <= 0.5 * tol,
            "the looked-up cells' measured error is within half the tolerance");
      Check(chosen->GetNumberOfExactCells() > 0,
            "the opacity-1 node (infinite tau) leaves cells no lookup can "
            "serve within a relative tolerance");
      Check(chosen->GetExactShare() <= 0.05 || (n == 256 && nk == 32) ||
              chosen->GetMeasurementLimited(),
            "the chooser refines until at most 5 % of the probes are exact, or "
            "reaches the cap or "
            "the budget");
      Check(chosen->GetMeasurementWork() > 0.0 &&
              chosen->GetMeasurementWork() <= chosen->GetMeasurementBudget(),
            "the measurement stays within its budget");
      Check(previousMemory == 0 || chosen->GetTableMemory() <= previousMemory,
            "a looser tolerance does not need more memory");
      previousMemory = chosen->GetTableMemory();
      const int builds = log.End;
      chosen->Initialize(volume, scalars);
      Check(log.End == builds, "a second Initialize keeps the chosen tables");

      double worst, worstExact;
      sampleCells(chosen, exact, color, worst, worstExact);
      std::cout << "  dense sampling: looked-up cells " << worst << ", exact cells " << worstExact
                << "\n";
      Check(worst <= tol, "a dense sampling of the looked-up cells stays within the tolerance");
      Check(worstExact == 0.0, "exact cells are integrated exactly");
    }
    vtkNew<vtkPiecewisePreIntegrator> back;
    back->SetTableTolerance(1.0 / 64);
    back->Initialize(volume, scalars);
    back->SetTableTolerance(0.0);
    back->Initialize(volume, scalars);
    Check(back->GetTableScalarResolution() == 256 && back->GetTableLengthResolution() == 32 &&
            back->GetExactCells().empty() && back->GetNumberOfExactCells() == 0,
          "TableTolerance 0 returns to the set resolutions, every cell looked "
          "up");

    // A transfer function dense over a third of its range (550 colour
    // nodes of a random walk there, 50 of a smooth curve over the rest,
    // opacity at every third) under a small measurement budget (unlimited,
    // its measurement would cost 5.5e9 at 64^2 x 8): the work stays within it,
    // the cells it cannot afford are exact, and the looked-up ones still
    // meet the tolerance. With no budget, no cell is measured and every
    // segment is exact.
    vtkNew<vtkColorTransferFunction> denseColor;
    vtkNew<vtkPiecewiseFunction> denseOpacity;
    double walk[4] = { 0.5, 0.5, 0.5, 0.5 };
    for (int i = 0; i < 600; ++i)
    {
      const double x = i < 550 ? 0.3 * i / 550.0 : 0.3 + 0.7 * (i - 550) / 49.0;
      for (int c = 0; c < 4; ++c)
      {
        walk[c] = i < 550 ? std::min(1.0, std::max(0.0, walk[c] + 0.2 * (uniform(rng) - 0.5)))
                          : 0.5 + 0.4 * std::sin(3.0 * x + c);
      }
      denseColor->AddRGBPoint(x, walk[0], walk[1], walk[2]);
      if (i % 3 == 0)
      {
        denseOpacity->AddPoint(x, walk[3]);
      }
    }
    vtkNew<vtkVolumeProperty> denseProperty;
    denseProperty->SetColor(denseColor);
    denseProperty->SetScalarOpacity(denseOpacity);
    denseProperty->SetScalarOpacityUnitDistance(1.0);
    vtkNew<vtkVolume> denseVolume;
    denseVolume->SetProperty(denseProperty);
    vtkNew<vtkPiecewiseLinearIntegrator> denseExact;
    denseExact->Initialize(denseVolume, scalars);
    for (double budget : { 0.0, std::ldexp(1.0, 22) })
    {
      vtkNew<vtkPiecewisePreIntegrator> dense;
      dense->SetScalarResolution(64);
      dense->SetLengthResolution(8);
      dense->SetTableTolerance(1.0 / 64);
      dense->SetMeasurementBudget(budget);
      const auto d0 = std::chrono::steady_clock::now();
      dense->Initialize(denseVolume, scalars);
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - d0).count();
      const int n = dense->GetTableScalarResolution();
      double worst, worstExact;
      sampleCells(dense, denseExact, denseColor, worst, worstExact);
      std::cout << "dense function ("
                << dense->GetTransferFunctionModel(0)->GetNumberOfBreakpoints()
                << " breakpoints), budget " << budget << ": " << n << "^2 x "
                << dense->GetTableLengthResolution() << ", " << dense->GetNumberOfExactCells()
                << " exact cells, share " << dense->GetExactShare() << ", work "
                << dense->GetMeasurementWork() << ", " << seconds
                << " s; dense sampling: looked-up " << worst << ", exact " << worstExact << "\n";
      Check(dense->IsValid() && dense->GetMeasurementLimited(),
            "a dense function under a small budget: the measurement is limited");
      Check(dense->GetMeasurementWork() <= budget,
            "the dense function's measurement within its budget");
      Check(worst <= 1.0 / 64 && worstExact == 0.0,
            "under a limited measurement the looked-up cells meet the "
            "tolerance, the others are exact");
      if (budget == 0.0)
      {
        Check(n == 16 && dense->GetNumberOfExactCells() == 15 * 15 && dense->GetExactShare() == 1.0,
              "no budget: nothing measured, every cell exact at the first "
              "resolution");
        vtkPiecewiseIntegratorDescription description;
        dense->Describe(description);
        Check(description.Kernel == vtkPiecewiseRayIntegrator::KERNEL_LINEAR,
              "no budget: the description names the exact kernel");
      }
      else
      {
        Check(dense->GetNumberOfExactCells() < static_cast<vtkIdType>(n - 1) * (n - 1),
              "a budget of 2^22 measures some cells of the dense function");
      }
    }
  }

  // 12. An empty opacity function: invalid, the colour is left alone.
  {
    int errors = 0;
    vtkNew<vtkCallbackCommand> onError;
    onError->SetCallback(CountError);
    onError->SetClientData(&errors);
    pre->AddObserver(vtkCommand::ErrorEvent, onError);
    vtkNew<vtkPiecewiseFunction> empty;
    property->SetScalarOpacity(empty);
    pre->Initialize(volume, scalars);
    Check(!pre->IsValid(), "an empty opacity function makes the integrator invalid");
    Check(errors == 1, "one error reported for the empty opacity function");
    Check(pre->GetTableMemory() == 0, "an invalid integrator holds no table");
    float c[4] = { 0.1f, 0.2f, 0.3f, 0.4f };
    Integrate(pre, { 1.0, 0.5, 0.75 }, c);
    Check(c[0] == 0.1f && c[1] == 0.2f && c[2] == 0.3f && c[3] == 0.4f,
      "an invalid integrator leaves the colour unchanged");
  }

  return PiecewiseTest::Result();
}
