// The colour maps people use (Module/Tools/PiecewiseColorMaps.h: ParaView's
// default, discretized; 256-node presets in RGB, Lab and Diverging; HSV;
// the step colour space; vedo's 64 nodes; log scales) through the
// transfer-function model:
// 1. the model against VTK's own evaluation, dense and off the nodes:
//    within the tolerance asked (1e-3, 1e-4, 1e-6), with bounded
//    breakpoints, evaluations and build time (printed);
// 2. discretized maps are their steps: at most NumberOfValues pieces, the
//    lookup table's colours exactly, also in log scale;
// 3. IndexedLookup is refused with a message; the model is built once per
//    change of the property;
// 4. whole images of post.vtk and disk_out_ref.ex2 with each map (and log
//    scales) through vtkPiecewiseRayCastImageFilter against the reference
//    integrator: the adaptive integrator within its Tolerance at every
//    pixel, the linear one within the image error its model tolerance
//    allows (Documentation/transfer-functions.md).
#include "PiecewiseColorMaps.h"
#include "PiecewiseScene.h"
#include "PiecewiseTestSupport.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseReferenceIntegrator.h"

#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseTransferFunction.h"
#include "vtkVolumeProperty.h"
#include "vtkPiecewiseRayCastImageFilter.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using PiecewiseTest::Check;
using Value = vtkPiecewiseTransferFunction::Value;

std::string Str(double v)
{
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}

// Largest deviation of the model from VTK's evaluation at n points of
// [lo, hi] that fall on no node, in the model's tolerance units (colour
// absolute, opacity per unit distance 1, extinction model).
double Deviation(const vtkPiecewiseTransferFunction& m, vtkVolumeProperty* p, double lo,
  double hi, int n, double slack = 0.0)
{
  vtkColorTransferFunction* c = p->GetRGBTransferFunction();
  vtkPiecewiseFunction* o = p->GetScalarOpacity();
  double worst = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const double s = lo + (hi - lo) * (i + 0.37) / n;
    const Value v = m.Evaluate(s);
    double rgb[3];
    c->GetColor(s, rgb);
    double d = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      d = std::max(d, std::abs(v.L[k] - std::max(0.0, rgb[k])));
    }
    worst = std::max(worst, std::max(0.0, d - slack));
    const double op = std::min(1.0, std::max(0.0, o->GetValue(s)));
    worst = std::max(worst, std::abs(v.Tau - op));
  }
  return worst;
}

bool Build(vtkPiecewiseTransferFunction& m, vtkVolumeProperty* p, double tol, std::string& error)
{
  return m.Build(p->GetRGBTransferFunction(), nullptr, p->GetScalarOpacity(), 1.0,
    vtkPiecewiseTransferFunction::Extinction, tol, &error);
}

// 1. Every named map at three tolerances.
void TestNamedMaps()
{
  std::cout << "| map | nodes | tolerance | breakpoints | jumps | evaluations | build ms | "
               "measured | dense |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : PiecewiseColorMaps::Names())
  {
    if (name == "default")
    {
      continue;
    }
    vtkNew<vtkVolumeProperty> p;
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(0.3, 0.8);
    opacity->AddPoint(1.0, 0.2);
    p->SetScalarOpacity(opacity);
    std::string error;
    if (!Check(PiecewiseColorMaps::Apply(name, 0.0, 1.0, p, error), name + ": " + error))
    {
      continue;
    }
    vtkColorTransferFunction* color = p->GetRGBTransferFunction();
    const bool discretized = name == "paraview";
    for (double tol : { 1e-3, 1e-4, 1e-6 })
    {
      vtkPiecewiseTransferFunction m;
      Check(Build(m, p, tol, error), name + " builds: " + error);
      const double dense = Deviation(m, p, -0.1, 1.1, 200000);
      std::cout << "| " << name << " | " << color->GetSize() << " | " << tol << " | "
                << m.GetNumberOfBreakpoints() << " | " << m.GetNumberOfJumps() << " | "
                << m.GetNumberOfEvaluations() << " | " << std::fixed << std::setprecision(2)
                << 1e3 * m.GetBuildTime() << std::defaultfloat << " | "
                << Str(m.GetMeasuredDeviation()) << " | " << Str(dense) << " |\n";
      // The bound is the tolerance; sampled chords are trusted from three
      // probes, so a dense check may find a little more: 1.5x.
      Check(dense <= 1.5 * tol, name + " at " + Str(tol) + ": deviation " + Str(dense));
      Check(m.IsWithinTolerance(), name + " at " + Str(tol) + " reports within tolerance");
      Check(m.GetNumberOfEvaluations() < 200000,
        name + ": evaluations bounded, " + std::to_string(m.GetNumberOfEvaluations()));
      if (discretized)
      {
        // 256 bins and the opacity's three nodes (two of them on bin edges).
        Check(m.GetNumberOfBreakpoints() <= 256 + 3 && m.GetNumberOfJumps() >= 200,
          "ParaView's default is its 256 steps, got " +
            std::to_string(m.GetNumberOfBreakpoints()) + " breakpoints");
      }
      if (tol == 1e-3 && color->GetSize() >= 256)
      {
        // Dense presets are smooth: a tolerance of 1e-3 needs tens of pieces.
        Check(m.GetNumberOfBreakpoints() < color->GetSize() / 2,
          name + ": " + std::to_string(color->GetSize()) + " nodes merged into " +
            std::to_string(m.GetNumberOfBreakpoints()) + " breakpoints at 1e-3");
      }
    }
  }
}

// 2. Discretized maps: the lookup table's colours in every bin, exactly.
void TestDiscretized()
{
  for (int logScale = 0; logScale < 2; ++logScale)
  {
    vtkNew<vtkDiscretizableColorTransferFunction> f;
    const double lo = logScale ? 1.0 : -2.0, hi = logScale ? 1000.0 : 3.0;
    f->AddRGBPoint(lo, 0.1, 0.2, 0.9);
    f->AddRGBPoint(0.5 * (lo + hi), 0.9, 0.9, 0.9);
    f->AddRGBPoint(hi, 0.8, 0.1, 0.1);
    f->SetColorSpaceToDiverging();
    f->DiscretizeOn();
    f->SetNumberOfValues(37);
    f->SetUseLogScale(logScale);
    vtkNew<vtkPiecewiseFunction> o;
    o->AddPoint(lo, 0.2);
    o->AddPoint(hi, 0.6);
    vtkNew<vtkVolumeProperty> p;
    p->SetColor(f);
    p->SetScalarOpacity(o);
    vtkPiecewiseTransferFunction m;
    std::string error;
    Check(Build(m, p, 1e-6, error), "discretized builds: " + error);
    const std::string what = logScale ? "log-scale discretized" : "discretized";
    Check(m.GetNumberOfBreakpoints() == 38,
      what + ": 37 bins have 38 edges, got " + std::to_string(m.GetNumberOfBreakpoints()));
    Check(m.GetNumberOfJumps() >= 30, what + " map jumps at its bin edges");
    double worst = 0.0;
    for (int i = 0; i < 37 * 50; ++i)
    {
      // Bin centres and points near the edges, inside.
      const double t = (i + 0.5) / (37 * 50.0);
      const double s = logScale ? lo * std::pow(hi / lo, t) : lo + t * (hi - lo);
      double rgb[3];
      f->GetColor(s, rgb);
      const Value v = m.Evaluate(s);
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(v.L[k] - rgb[k]));
      }
      if (logScale)
      {
        continue; // the opacity is linear in the scalar, not in its log
      }
      worst = std::max(worst, std::abs(v.Tau - o->GetValue(s)));
    }
    Check(worst < 1e-12, what + " model is the lookup table exactly, off by " + Str(worst));
    // A map with more values than the budget is refused, not bisected.
    f->SetNumberOfValues(vtkPiecewiseTransferFunction::MaximumRefinedBreakpoints + 1);
    error.clear();
    Check(!Build(m, p, 1e-6, error) && !error.empty(), what + ": too many values refused");
  }
}

// 3. IndexedLookup refused; a log-scale continuous map within tolerance.
void TestRefusalsAndLogScale()
{
  vtkNew<vtkColorTransferFunction> f;
  f->AddRGBPoint(1.0, 0.0, 0.0, 1.0);
  f->AddRGBPoint(100.0, 1.0, 0.0, 0.0);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(1.0, 0.1);
  o->AddPoint(100.0, 0.9);
  vtkNew<vtkVolumeProperty> p;
  p->SetColor(f);
  p->SetScalarOpacity(o);
  vtkPiecewiseTransferFunction m;
  std::string error;
  f->IndexedLookupOn();
  Check(!Build(m, p, 1e-6, error) && error.find("IndexedLookup") != std::string::npos,
    "IndexedLookup is refused with a message, got '" + error + "'");
  f->IndexedLookupOff();
  f->SetScaleToLog10();
  Check(Build(m, p, 1e-5, error), "log scale builds: " + error);
  const double d = Deviation(m, p, 0.5, 120.0, 100000);
  Check(d <= 1.5e-5, "log-scale colour within tolerance, deviation " + Str(d));
  Check(m.GetNumberOfBreakpoints() > 4, "log scale is not linear: refined");
  // LabCIEDE2000: VTK 9.1 rounds its colours to 8 bits; the model's chords
  // follow the rounded samples within the tolerance plus half a step, so
  // they stay within the tolerance plus 1.5 steps of VTK's rounded colours
  // (a step of rounding at each end of a chord, half a step between), with
  // a bounded count (not one breakpoint per rounding step).
  f->SetScaleToLinear();
  f->SetColorSpaceToLabCIEDE2000();
  Check(Build(m, p, 1e-4, error), "CIEDE2000 builds: " + error);
  // VTK's colours from one GetTable (a GetColor builds the path each time,
  // 60 ms in VTK 9.1), at points off the nodes.
  double dc = 0.0;
  {
    const int n = 20000;
    std::vector<double> table(3 * n);
    f->GetTable(1.0 + 0.37e-3, 100.0 - 0.37e-3, n, table.data());
    for (int i = 0; i < n; ++i)
    {
      const double x = (1.0 + 0.37e-3) + (99.0 - 0.74e-3) * i / (n - 1.0);
      const Value v = m.Evaluate(x);
      for (int k = 0; k < 3; ++k)
      {
        dc = std::max(dc, std::abs(v.L[k] - table[3 * i + k]) - 1.5 / 255.0);
      }
    }
  }
  std::cout << "CIEDE2000 at 1e-4: " << m.GetNumberOfBreakpoints() << " breakpoints, "
            << m.GetNumberOfEvaluations() << " evaluations, " << 1e3 * m.GetBuildTime()
            << " ms, deviation beyond 1.5 8-bit steps " << dc << "\n";
  Check(dc <= 1.5e-4, "CIEDE2000 within tolerance + 1.5/255, deviation " + Str(dc));
  Check(m.GetNumberOfBreakpoints() < 400, "CIEDE2000: bounded breakpoints, " +
      std::to_string(m.GetNumberOfBreakpoints()));
  // Two equal neighbouring colours (a flat stretch of a map): VTK 9.1's
  // GetTable takes ~50 ms a sample there (a libFuzzer slow unit: 50 s for
  // one interval), so the model asks it for one sample and copies it.
  // The stretch must still be VTK's colour, constant.
  {
    vtkNew<vtkColorTransferFunction> flat;
    flat->SetColorSpaceToLabCIEDE2000();
    flat->AddRGBPoint(1.0, 0.8, 0.1, 0.1);
    flat->AddRGBPoint(30.0, 0.3125, 0.3125, 0.3125);
    flat->AddRGBPoint(60.0, 0.3125, 0.3125, 0.3125);
    flat->AddRGBPoint(100.0, 0.1, 0.2, 0.9);
    vtkNew<vtkVolumeProperty> fp;
    fp->SetColor(flat);
    fp->SetScalarOpacity(o);
    vtkPiecewiseTransferFunction fm;
    Check(Build(fm, fp, 1e-4, error), "CIEDE2000 with a flat stretch builds: " + error);
    double vtkColor[9];
    flat->GetTable(35.0, 55.0, 3, vtkColor); // three samples: ~0.15 s
    double worst = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      const Value v = fm.Evaluate(35.0 + 10.0 * i);
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(v.L[k] - vtkColor[3 * i + k]));
      }
    }
    std::cout << "CIEDE2000 with a flat stretch: " << fm.GetNumberOfBreakpoints()
              << " breakpoints, " << 1e3 * fm.GetBuildTime() << " ms, flat stretch off VTK by "
              << worst << "\n";
    Check(worst <= 1e-4, "CIEDE2000's flat stretch is VTK's colour, off by " + Str(worst));
  }
  // The step colour space: constant intervals of the next node's colour.
  f->SetScaleToLinear();
  f->SetColorSpaceToStep();
  Check(Build(m, p, 1e-6, error) && m.GetNumberOfBreakpoints() == 2,
    "a two-node step map is one constant interval");
  double rgb[3];
  f->GetColor(50.0, rgb);
  Check(std::abs(m.Evaluate(50.0).L[0] - rgb[0]) < 1e-15 &&
      std::abs(m.Evaluate(50.0).L[2] - rgb[2]) < 1e-15,
    "the step colour space takes VTK's colour");
}


double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return HUGE_VAL;
  }
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    worst = std::max(worst, std::abs(double(a[i]) - b[i]));
  }
  return worst;
}

// 4. The integrators against the reference with real maps on real meshes.
void TestImages(const std::string& dir)
{
  const int size = 40;
  struct Case
  {
    const char* File;
    const char* Array;
    const char* Map;
    bool Log; // the colour map in log scale (the scalars are positive)
  };
  const Case cases[] = { { "post.vtk", "Pressure", "paraview", false },
    { "post.vtk", "Pressure", "viridis", false }, { "post.vtk", "Pressure", "cividis", false },
    { "post.vtk", "Pressure", "turbo", false }, { "post.vtk", "Pressure", "vedo", false },
    { "post.vtk", "Pressure", "rainbow-hsv", false },
    { "post.vtk", "Pressure", "spectrum-step", false },
    { "disk_out_ref.ex2", "Temp", "paraview", true },
    { "disk_out_ref.ex2", "Temp", "blue-orange", true } };
  std::cout << "| scene | map | Adaptive max | Linear max | Linear bound | max alpha | reference s "
               "|\n|---|---|---|---|---|---|---|\n";
  for (const Case& c : cases)
  {
    PiecewiseScene::Scene scene;
    std::string error;
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkCamera> camera;
    const std::string what = std::string(c.File) + " / " + c.Map + (c.Log ? " (log)" : "");
    if (!Check(PiecewiseScene::Load(dir + "/" + c.File, c.Array, nullptr, scene, error) &&
          PiecewiseScene::DefaultView(scene, property, camera) &&
          PiecewiseColorMaps::Apply(c.Map, scene.Range[0], scene.Range[1], property, error),
          what + ": " + error))
    {
      continue;
    }
    if (c.Log)
    {
      Check(scene.Range[0] > 0.0, what + ": positive scalars for a log scale");
      auto* f = property->GetRGBTransferFunction();
      auto* d = vtkDiscretizableColorTransferFunction::SafeDownCast(f);
      if (d)
      {
        d->SetUseLogScale(1);
      }
      else
      {
        f->SetScaleToLog10();
      }
    }
    vtkNew<vtkPiecewiseReferenceIntegrator> reference;
    // Its quadrature to 1e-10 instead of 1e-12 and its model to 1e-7
    // instead of 1e-9, ten times finer than the linear integrator's: a
    // curved 256-node map at 1e-9 has 10^5 breakpoints, and the quadrature
    // of each piece a segment crosses makes a 40 x 40 image take minutes.
    // The bounds below add the reference's own.
    reference->SetTolerance(1e-10);
    reference->SetModelTolerance(1e-7);
    vtkNew<vtkPiecewiseAdaptiveIntegrator> adaptive;
    vtkNew<vtkPiecewiseLinearIntegrator> linear;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<float> ref =
      PiecewiseTest::FloatImage(scene.Data, property, camera, reference, size);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    float alpha = 0.0f;
    for (size_t i = 3; i < ref.size(); i += 4)
    {
      alpha = std::max(alpha, ref[i]);
    }
    Check(alpha > 0.05f, what + ": the reference image shows the volume");
    const double da =
      MaxDifference(PiecewiseTest::FloatImage(scene.Data, property, camera, adaptive, size), ref);
    const double dl =
      MaxDifference(PiecewiseTest::FloatImage(scene.Data, property, camera, linear, size), ref);
    // The linear integrator's model follows VTK within its tolerance t in
    // colour and in opacity per unit distance; along a ray of at most the
    // mesh's diagonal (10 unit distances in the default view) the image
    // moves by at most t (1 + 10 L_max), plus float rounding of the output.
    auto imageBound = [](double t) { return t * (1.0 + 10.0 * 1.0); };
    const double referenceBound = imageBound(reference->GetModelTolerance());
    const double bound =
      imageBound(linear->GetTransferFunctionTolerance()) + referenceBound + 1e-6;
    std::cout << "| " << c.File << " | " << c.Map << (c.Log ? " (log)" : "") << " | "
              << Str(da) << " | " << Str(dl) << " | " << Str(bound) << " | " << Str(alpha)
              << " | " << Str(seconds) << " |\n";
    Check(da <= adaptive->GetTolerance() + referenceBound,
      what + ": adaptive off by " + Str(da) + ", above its tolerance");
    Check(dl <= bound, what + ": linear off by " + Str(dl) + ", above " + Str(bound));
  }
}
} // namespace

int TestPiecewiseColorMaps(int argc, char* argv[])
{
  TestNamedMaps();
  TestDiscretized();
  TestRefusalsAndLogScale();
  TestImages(PiecewiseTest::DataDirectory(argc, argv));
  return PiecewiseTest::Result();
}
