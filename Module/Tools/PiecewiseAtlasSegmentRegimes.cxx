// The atlas's per-segment regimes: the table of SegmentCases (optical depth,
// segment lengths, scalars, transfer functions, scalar types and
// components, and the chart's two optical-depth sweeps), each with its rays,
// its property, the analytic transfer function its bounds come from, and
// its defined answer (transparent, error and warning events, validity, or a
// twin regime whose result must be the same). Also the transfer functions
// and ray generators the table is built from.
#include "PiecewiseAtlasRegimes.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace PiecewiseAtlas
{
void LinearTF::Apply(vtkVolumeProperty* p, int component) const
{
  vtkNew<vtkColorTransferFunction> color;
  for (size_t i = 0; i < CX.size(); ++i)
  {
    color->AddRGBPoint(CX[i], C[i][0], C[i][1], C[i][2]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (size_t i = 0; i < OX.size(); ++i)
  {
    opacity->AddPoint(OX[i], O[i]);
  }
  color->SetClamping(this->Clamp);
  opacity->SetClamping(this->Clamp);
  p->SetColor(component, color);
  p->SetScalarOpacity(component, opacity);
  p->SetScalarOpacityUnitDistance(component, this->Unit);
}

std::shared_ptr<LinearTF> Mixed()
{
  auto tf = std::make_shared<LinearTF>();
  tf->CX = { 0.0, 0.35, 0.8, 1.0 };
  tf->C = { { 0.1, 0.2, 0.9 }, { 0.0, 0.9, 0.4 }, { 1.0, 0.8, 0.0 }, { 0.9, 0.0, 0.1 } };
  tf->OX = { 0.05, 0.5, 0.6, 0.61, 0.62, 0.95 };
  tf->O = { 0.0, 0.4, 0.05, 1.0, 0.05, 0.7 };
  tf->Unit = 0.25;
  return tf;
}

namespace
{
//------------------------------------------------------------------------------
// Transfer functions and rays the regimes are built from.
std::shared_ptr<LinearTF> Ramp(double o0, double o1)
{
  auto tf = std::make_shared<LinearTF>();
  tf->CX = { 0.0, 1.0 };
  tf->C = { { 0.0, 1.0, 0.5 }, { 1.0, 0.0, 0.5 } };
  tf->OX = { 0.0, 1.0 };
  tf->O = { o0, o1 };
  return tf;
}

/// Colour R 0-1-0, G 1-0-1, B 1/2 over nodes 0, 1, 2; opacity 1, 1/2, 1/2:
/// s 0->1 has tau_f = 2 tau_b, 1->0 tau_b = 2 tau_f, 1->2 equal ends.
std::shared_ptr<LinearTF> Ramp3()
{
  auto tf = std::make_shared<LinearTF>();
  tf->CX = { 0.0, 1.0, 2.0 };
  tf->C = { { 0.0, 1.0, 0.5 }, { 1.0, 0.0, 0.5 }, { 0.0, 1.0, 0.5 } };
  tf->OX = { 0.0, 1.0, 2.0 };
  tf->O = { 1.0, 0.5, 0.5 };
  return tf;
}


std::function<void(vtkVolumeProperty*)> ApplyTF(std::shared_ptr<LinearTF> tf)
{
  return [tf](vtkVolumeProperty* p) { tf->Apply(p); };
}

/// A regime of `group` on the transfer function tf: its property, and (with
/// `analytic`) the analytic function its homogeneous bound is computed from.
SegmentCase OnTF(const std::string& group, const std::string& name, const std::string& defined,
  const std::shared_ptr<LinearTF>& tf, bool analytic = true);

/// A copy of `base` renamed, on the transfer function tf (as OnTF).
SegmentCase Variant(const SegmentCase& base, const std::string& name, const std::string& defined,
  const std::shared_ptr<LinearTF>& tf, bool analytic = true)
{
  SegmentCase c = base;
  c.Name = name;
  c.Defined = defined;
  c.Property = ApplyTF(tf);
  c.Analytic = analytic ? tf : nullptr;
  return c;
}

SegmentCase OnTF(const std::string& group, const std::string& name, const std::string& defined,
  const std::shared_ptr<LinearTF>& tf, bool analytic)
{
  SegmentCase c;
  c.Group = group;
  return Variant(c, name, defined, tf, analytic);
}

/// Dependent RGBA components: colour from components 0-2, opacity of
/// component 3 rising from 0 at 0 to 0.8 at `peak`, 0.3 at `top`; unit 0.5.
std::function<void(vtkVolumeProperty*)> RGBAProperty(double peak, double top)
{
  return [peak, top](vtkVolumeProperty* p) {
    vtkNew<vtkPiecewiseFunction> o;
    o->AddPoint(0, 0.0);
    o->AddPoint(peak, 0.8);
    o->AddPoint(top, 0.3);
    p->SetScalarOpacity(o);
    p->SetScalarOpacityUnitDistance(0.5);
    p->IndependentComponentsOff();
  };
}

/// Gives c a twin: a copy of c as it is now, for the caller to turn into the
/// equivalent input whose result (same integrator, ray by ray) is c's defined
/// answer, `text` saying what is defined. Returns the twin.
SegmentCase& AddTwin(SegmentCase& c, const std::string& text)
{
  auto twin = std::make_shared<SegmentCase>(c);
  twin->Twin = nullptr;
  c.Twin = twin;
  c.TwinText = text;
  return *twin;
}

/// Random chains: n segments, lengths log-uniform in [1e-lo, 10^hi], scalars
/// uniform in [a, b] per component, constant segments now and then.
std::vector<Ray> Chains(int rays, int maxSegments, double lo, double hi, int components,
  const double* a, const double* b, unsigned seed, bool integers = false)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Ray> out;
  auto draw = [&](int k) {
    const double v = a[k] + (b[k] - a[k]) * u01(rng);
    return integers ? std::round(v) : v;
  };
  for (int r = 0; r < rays; ++r)
  {
    Ray ray;
    const int n = 1 + r % maxSegments;
    double s[4];
    for (int k = 0; k < components; ++k)
    {
      s[k] = draw(k);
    }
    for (int i = 0; i < n; ++i)
    {
      Segment g;
      g.Length = std::pow(10.0, lo + (hi - lo) * u01(rng));
      for (int k = 0; k < 4; ++k)
      {
        g.Front[k] = g.Back[k] = 0.0;
      }
      const bool constant = r % 5 == 0;
      for (int k = 0; k < components; ++k)
      {
        g.Front[k] = s[k];
        g.Back[k] = constant ? s[k] : draw(k);
        s[k] = g.Back[k];
      }
      ray.push_back(g);
    }
    out.push_back(ray);
  }
  return out;
}

/// Optical-depth rays on Ramp3 for front depths x: 0->1, 1->0 and 1->2.
std::vector<Ray> DepthRays(const std::vector<double>& xs)
{
  std::vector<Ray> rays;
  for (double x : xs)
  {
    rays.push_back({ Seg(x / 1.0, 0.0, 1.0) }); // tau_f = 1, tau_b = 1/2
    rays.push_back({ Seg(x / 0.5, 1.0, 0.0) }); // tau_f = 1/2, tau_b = 1
    rays.push_back({ Seg(x / 0.5, 1.0, 2.0) }); // equal ends, 1/2
  }
  return rays;
}

std::vector<double> Decades(double lo, double hi, int perDecade = 1)
{
  std::vector<double> v;
  const int n = static_cast<int>(std::lround((std::log10(hi) - std::log10(lo)) * perDecade));
  for (int i = 0; i <= n; ++i)
  {
    v.push_back(lo * std::pow(10.0, double(i) / perDecade));
  }
  return v;
}

/// A transfer function whose opacity (or colour) leaves [0, 1], and its
/// clamped equivalent with nodes where the clamping bends it.
std::shared_ptr<LinearTF> ClampedCopy(const LinearTF& raw)
{
  auto out = std::make_shared<LinearTF>(raw);
  auto clampSeries = [](std::vector<double>& x, std::vector<std::vector<double>>& values,
                       double lo, double hi) {
    // values[k][i]: channel k at node i; insert nodes where any channel crosses lo or hi.
    std::vector<double> nx;
    std::vector<std::vector<double>> nv(values.size());
    for (size_t i = 0; i < x.size(); ++i)
    {
      if (i > 0)
      {
        std::vector<double> cuts;
        for (const auto& ch : values)
        {
          for (double level : { lo, hi })
          {
            const double a = ch[i - 1] - level, b = ch[i] - level;
            if ((a < 0 && b > 0) || (a > 0 && b < 0))
            {
              cuts.push_back(x[i - 1] + (x[i] - x[i - 1]) * a / (a - b));
            }
          }
        }
        std::sort(cuts.begin(), cuts.end());
        for (double cx : cuts)
        {
          const double u = (cx - x[i - 1]) / (x[i] - x[i - 1]);
          nx.push_back(cx);
          for (size_t k = 0; k < values.size(); ++k)
          {
            nv[k].push_back(values[k][i - 1] + u * (values[k][i] - values[k][i - 1]));
          }
        }
      }
      nx.push_back(x[i]);
      for (size_t k = 0; k < values.size(); ++k)
      {
        nv[k].push_back(values[k][i]);
      }
    }
    for (auto& ch : nv)
    {
      for (double& v : ch)
      {
        v = std::min(hi, std::max(lo, v));
      }
    }
    x = nx;
    values = nv;
  };
  std::vector<std::vector<double>> o = { out->O };
  clampSeries(out->OX, o, 0.0, 1.0);
  out->O = o[0];
  std::vector<std::vector<double>> c(3);
  for (const auto& rgb : out->C)
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k].push_back(rgb[k]);
    }
  }
  clampSeries(out->CX, c, 0.0, 1e30);
  out->C.clear();
  for (size_t i = 0; i < out->CX.size(); ++i)
  {
    out->C.push_back({ c[0][i], c[1][i], c[2][i] });
  }
  return out;
}

/// Scalars -0.2 to 1.2 per component: the regimes' transfer functions span
/// [0, 1], so the random chains also cross the range ends.
const double WideLo[4] = { -0.2, -0.2, -0.2, -0.2 }, WideHi[4] = { 1.2, 1.2, 1.2, 1.2 };

/// One segment per ray over optical depths from 1e-12 to 1e6, ratios of the
/// ends' tau, luminance corners, and random chains: the bound against the
/// reference everywhere.
void AddOpticalDepth(std::vector<SegmentCase>& cases, const std::shared_ptr<LinearTF>& ramp3)
{
  const std::string depth = "Optical depth τℓ (one segment, L_R 0→1, L_G 1→0, L_B ½)";
  struct Band
  {
    const char* Name;
    double Lo, Hi;
  };
  for (const Band& b : { Band{ "τℓ 1e-12 – 1e-4 (thin), τ_f:τ_b = 2:1, 1:2, 1:1", 1e-12, 1e-4 },
         Band{ "τℓ 1e-3 – 10, 2:1, 1:2, 1:1", 1e-3, 10 },
         Band{ "τℓ 30 – 1e3, 2:1, 1:2, 1:1", 30, 1e3 },
         Band{ "τℓ 1e4 – 1e6 (opaque), 2:1, 1:2, 1:1", 1e4, 1e6 } })
  {
    SegmentCase c = OnTF(depth, b.Name, "bound vs reference", ramp3);
    std::vector<double> xs = Decades(b.Lo, b.Hi, 2);
    if (b.Lo == 30)
    {
      xs = { 30, 100, 300, 1000 };
    }
    c.Rays = DepthRays(xs);
    cases.push_back(c);
  }
  {
    // tau_f ~ tau_b: opacity 0.5, 0.5(1 + 1e-12), 0.5(1 + 1e-12)(1 + 1e-6).
    auto near = std::make_shared<LinearTF>(*ramp3);
    near->O = { 0.5, 0.5 * (1 + 1e-12), 0.5 * (1 + 1e-12) * (1 + 1e-6) };
    SegmentCase c = OnTF(depth, "τ_f ≈ τ_b (ratio 1 ± 1e-12, 1 ± 1e-6), τℓ 1e-6 – 1e6",
      "bound vs reference", near);
    for (double x : { 1e-6, 1e-3, 1.0, 10.0, 1e3, 1e6 })
    {
      for (auto fb : { std::make_pair(0.0, 1.0), std::make_pair(1.0, 0.0), std::make_pair(1.0, 2.0),
             std::make_pair(2.0, 1.0) })
      {
        c.Rays.push_back({ Seg(x / 0.5, fb.first, fb.second) });
      }
    }
    cases.push_back(c);
  }
  {
    auto tf = Ramp(0.0, 1.0);
    SegmentCase c = OnTF(depth, "τ = 0 at one end, τℓ 1e-12 – 1e6 at the other",
      "bound vs reference", tf);
    for (double x : Decades(1e-12, 1e6, 1))
    {
      c.Rays.push_back({ Seg(x, 0.0, 1.0) });
      c.Rays.push_back({ Seg(x, 1.0, 0.0) });
    }
    cases.push_back(c);
  }
  {
    // R: 0,0 on 0->1; G: 0,1; B: 1,0; and (1,1) on 2->3.
    auto tf = std::make_shared<LinearTF>();
    tf->CX = { 0, 1, 2, 3 };
    tf->C = { { 0, 0, 1 }, { 0, 1, 0 }, { 1, 1, 1 }, { 1, 1, 1 } };
    tf->OX = { 0, 3 };
    tf->O = { 0.3, 0.9 };
    SegmentCase c = OnTF(depth, "luminance (L_f, L_b) ∈ {0,1}², τℓ 1e-6 – 1e3",
      "bound vs reference", tf);
    for (double x : Decades(1e-6, 1e3, 1))
    {
      c.Rays.push_back({ Seg(x, 0.0, 1.0) });
      c.Rays.push_back({ Seg(x, 1.0, 0.0) });
      c.Rays.push_back({ Seg(x, 2.0, 3.0) });
    }
    cases.push_back(c);
  }
  {
    auto tf = Mixed();
    SegmentCase c = OnTF(depth, "chains of 1–12 segments, lengths 1e-6 – 2, scalars −0.2 – 1.2",
      "bound vs reference", tf);
    c.Rays = Chains(60, 12, -6, std::log10(2.0), 1, WideLo, WideHi, 7);
    cases.push_back(c);
  }
}

/// Bad segment lengths: [A, bad, B] must equal [A, B] (contributes nothing,
/// no message); a huge one is opaque.
void AddLengths(std::vector<SegmentCase>& cases)
{
  const std::string lengths = "Segment lengths (ray A, bad segment, B; scalars in range)";
  {
    auto tf = Mixed();
    const Segment A = Seg(0.3, 0.2, 0.55), B = Seg(0.25, 0.55, 0.9);
    struct Bad
    {
      const char* Name;
      double L;
    };
    for (const Bad& bad : { Bad{ "ℓ = 0", 0.0 }, Bad{ "ℓ = 1e-320 (denormal)", 1e-320 },
           Bad{ "ℓ = −0.5", -0.5 }, Bad{ "ℓ = NaN", std::nan("") }, Bad{ "ℓ = +∞", HUGE_VAL } })
    {
      SegmentCase c = OnTF(lengths, bad.Name, "contributes nothing: = [A, B], no message", tf);
      c.Rays = { { A, Seg(bad.L, 0.4, 0.7), B }, { Seg(bad.L, 0.6, 0.6) }, { A, Seg(bad.L, 0.62, 0.6) } };
      SegmentCase& twin = AddTwin(c, "the bad segment contributes nothing");
      twin.Rays = { { A, B }, {}, { A } };
      cases.push_back(c);
    }
    SegmentCase c = OnTF(lengths, "ℓ = 1e30 (huge)", "opaque; bound vs reference", tf);
    c.Rays = { { A, Seg(1e30, 0.4, 0.7), B }, { Seg(1e30, 0.6, 0.6) }, { Seg(1e30, 0.0, 1.0) },
      { Seg(1e30, 0.01, 0.02) } };
    cases.push_back(c);
  }
}

/// Scalars out of range (clamped or not), NaN and infinite: the answers
/// Documentation/optical-model.md defines, as twins.
void AddScalars(std::vector<SegmentCase>& cases)
{
  const std::string scalars = "Scalars";
  {
    auto tf = Mixed();
    SegmentCase c = OnTF(scalars, "out of range, clamped (2→3, −1→−2, −0.5→1.5, 1.5→0.3)",
      "end values (2→3 ≡ 1→1, −1→−2 ≡ 0→0); bound", tf);
    c.Rays = { { Seg(0.7, 2.0, 3.0) }, { Seg(0.7, -1.0, -2.0) }, { Seg(0.7, -0.5, 1.5) },
      { Seg(0.7, 1.5, 0.3) } };
    SegmentCase& twin = AddTwin(c, "clamped to the end node");
    twin.Rays = { { Seg(0.7, 1.0, 1.0) }, { Seg(0.7, 0.0, 0.0) }, c.Rays[2], c.Rays[3] };
    cases.push_back(c);
    auto off = std::make_shared<LinearTF>(*tf);
    off->Clamp = false;
    SegmentCase d = Variant(c, "out of range, clamping off", "zero outside the range; bound", off);
    SegmentCase& twin2 = AddTwin(d, "transparent outside the range");
    twin2.Rays = { {}, {}, d.Rays[2], d.Rays[3] };
    cases.push_back(d);

    const Segment A = Seg(0.3, 0.2, 0.55), B = Seg(0.25, 0.55, 0.9);
    const double nan = std::nan("");
    SegmentCase e = OnTF(scalars, "NaN at the front, the back, both",
      "segment transparent, 1 warning per Initialize", tf);
    e.Rays = { { A, Seg(0.2, nan, 0.5), B }, { A, Seg(0.2, 0.5, nan), B }, { A, Seg(0.2, nan, nan), B } };
    e.ExpectWarnings = 1;
    SegmentCase& twin3 = AddTwin(e, "NaN segments are transparent");
    twin3.Rays = { { A, B }, { A, B }, { A, B } };
    cases.push_back(e);

    SegmentCase g = OnTF(scalars, "±∞ at one end (+∞→0.3, 0.3→−∞, −∞→0.5)",
      "the infinite end's value over the segment", tf, false);
    g.Rays = { { A, Seg(0.2, HUGE_VAL, 0.3), B }, { A, Seg(0.2, 0.3, -HUGE_VAL), B },
      { A, Seg(0.2, -HUGE_VAL, 0.5), B } };
    SegmentCase& twin4 = AddTwin(g, "an infinite end dominates");
    twin4.Rays = { { A, Seg(0.2, 1.0, 1.0), B }, { A, Seg(0.2, 0.0, 0.0), B },
      { A, Seg(0.2, 0.0, 0.0), B } };
    cases.push_back(g);

    SegmentCase h = OnTF(scalars, "+∞ → −∞ (opposite infinities)",
      "like NaN: transparent, 1 warning", tf, false);
    h.Rays = { { A, Seg(0.2, HUGE_VAL, -HUGE_VAL), B }, { A, Seg(0.2, -HUGE_VAL, HUGE_VAL), B } };
    h.ExpectWarnings = 1;
    SegmentCase& twin5 = AddTwin(h, "opposite infinities are transparent");
    twin5.Rays = { { A, B }, { A, B } };
    cases.push_back(h);
  }
}

/// Odd transfer functions and unit distances: empty ones are an error and
/// transparent, out-of-range values are clamped (twins), extreme ones bounded.
void AddTransferFunctions(std::vector<SegmentCase>& cases)
{
  const std::string tfs = "Transfer functions";
  const std::vector<Ray> mixedRays = Chains(12, 6, -3, 0, 1, WideLo, WideHi, 11);
  {
    SegmentCase c;
    c.Group = tfs;
    c.Name = "empty (no colour and no opacity nodes)";
    c.Defined = "transparent + 1 error per Initialize";
    c.Property = [](vtkVolumeProperty* p) {
      vtkNew<vtkColorTransferFunction> color;
      vtkNew<vtkPiecewiseFunction> opacity;
      p->SetColor(color);
      p->SetScalarOpacity(opacity);
    };
    c.Rays = mixedRays;
    c.ExpectTransparent = c.ExpectInvalid = true;
    c.ExpectErrors = 1;
    c.CompareToReference = false;
    cases.push_back(c);
    SegmentCase d = c;
    d.Name = "empty opacity function (colour present)";
    d.Property = [](vtkVolumeProperty* p) {
      Mixed()->Apply(p);
      vtkNew<vtkPiecewiseFunction> opacity;
      p->SetScalarOpacity(opacity);
    };
    cases.push_back(d);
  }
  {
    auto tf = std::make_shared<LinearTF>();
    tf->CX = { 0.5 };
    tf->C = { { 0.2, 0.6, 1.0 } };
    tf->OX = { 0.5 };
    tf->O = { 0.7 };
    SegmentCase c = OnTF(tfs, "single node (colour and opacity)",
      "constant; bound vs reference", tf);
    c.Rays = mixedRays;
    cases.push_back(c);
  }
  {
    auto tf = Mixed();
    tf->O.assign(tf->O.size(), 0.0);
    SegmentCase c = OnTF(tfs, "all-zero opacity (τ = 0 everywhere)", "transparent, no message", tf);
    c.Rays = mixedRays;
    c.ExpectTransparent = true;
    cases.push_back(c);
  }
  {
    auto tf = std::make_shared<LinearTF>();
    for (int i = 0; i < 200; ++i)
    {
      const double x = i / 199.0;
      tf->CX.push_back(x);
      tf->C.push_back({ 0.5 + 0.5 * std::sin(37.0 * x), 0.5 + 0.5 * std::cos(23.0 * x),
        (i % 7) / 6.0 });
      tf->OX.push_back(x + 0.5 / 199.0 * (i % 2));
      tf->O.push_back(0.5 + 0.5 * std::sin(53.0 * x + 1.0) * ((i % 3) ? 1.0 : 0.2));
    }
    tf->Unit = 0.1;
    SegmentCase c = OnTF(tfs, "200 colour + 200 opacity nodes, not aligned",
      "bound vs reference", tf);
    c.Rays = Chains(30, 6, -4, 0, 1, WideLo, WideHi, 13);
    cases.push_back(c);
  }
  {
    auto raw = Mixed();
    raw->O = { -0.5, 3.0, 0.05, 1.0, -0.3, 0.7 };
    // Which pieces the model integrates here is the open question (see the
    // twin), so no analytic homogeneous bound.
    SegmentCase c = OnTF(tfs, "opacity values 3 and −0.5 (outside [0, 1])",
      "clamped into [0, 1] (≡ clamped function); bound", raw, false);
    c.Rays = mixedRays;
    SegmentCase& twin = AddTwin(c, "opacity clamped into [0, 1]");
    twin.Property = ApplyTF(ClampedCopy(*raw)); // VTK's evaluation, clamped
    c.TwinTolerance = 1e-5; // looser: the copy has nodes at the bends, so other pieces
    cases.push_back(c);
    auto neg = Mixed();
    neg->C = { { -0.5, 0.2, 0.9 }, { 0.0, 0.9, -0.4 }, { 1.0, -0.8, 0.0 }, { 0.9, 0.0, 0.1 } };
    SegmentCase d = Variant(c, "negative colour values (−0.4 … −0.8)",
      "clamped to 0 (≡ clamped function); bound", neg, false);
    SegmentCase& twin2 = AddTwin(d, "negative colour clamped to 0");
    twin2.Property = ApplyTF(ClampedCopy(*neg));
    cases.push_back(d);
  }
  for (double unit : { 0.0, -1.0 })
  {
    auto tf = std::make_shared<LinearTF>(*Mixed());
    tf->Unit = unit;
    SegmentCase c = OnTF(tfs, unit == 0.0 ? "unit distance 0" : "unit distance −1",
      "transparent + 1 error per Initialize", tf, false);
    c.Rays = mixedRays;
    c.ExpectTransparent = c.ExpectInvalid = true;
    c.ExpectErrors = 1;
    c.CompareToReference = false;
    cases.push_back(c);
  }
  {
    auto tf = std::make_shared<LinearTF>(*Mixed());
    tf->Unit = 1e-12;
    SegmentCase c = OnTF(tfs, "unit distance 1e-12 (τ up to 1e12)", "bound vs reference", tf);
    c.Rays = mixedRays;
    cases.push_back(c);
  }
  {
    auto tf = std::make_shared<LinearTF>();
    tf->CX = { 0.0, 1.0 };
    tf->C = { { 1.0, 0.2, 0.0 }, { 0.0, 0.6, 1.0 } };
    tf->OX = { 0.0, 0.5, 1.0 };
    tf->O = { 0.2, 1.0, 0.3 };
    SegmentCase c = OnTF(tfs, "opacity 1 under the per-unit-distance model (τ = ∞)",
      "τ capped at 1e30: opaque there; bound vs reference", tf, false);
    c.OpacityModel = vtkPiecewiseRayIntegrator::OPACITY_PER_UNIT_DISTANCE;
    c.VtkComparable = false;
    c.Rays = { { Seg(0.3, 0.0, 1.0) }, { Seg(0.3, 0.5, 0.5) }, { Seg(0.3, 0.1, 0.4) },
      { Seg(1e-9, 0.45, 0.55) }, { Seg(0.2, 0.0, 0.2), Seg(0.2, 0.2, 0.5), Seg(0.2, 0.5, 0.9) } };
    cases.push_back(c);
  }
}

/// Scalar types and components: integer types equal double (twins),
/// dependent and independent components against the reference.
void AddLayouts(std::vector<SegmentCase>& cases)
{
  const double zero[4] = { 0, 0, 0, 0 }, one[4] = { 1, 1, 1, 1 };
  const std::string layouts = "Scalar types and components";
  {
    auto tf = std::make_shared<LinearTF>(*Mixed());
    for (double& x : tf->CX)
    {
      x *= 255.0;
    }
    for (double& x : tf->OX)
    {
      x = std::round(x * 255.0);
    }
    tf->OX[3] = tf->OX[2] + 1; // the spike one step wide
    tf->OX[4] = tf->OX[2] + 2;
    const double lo[1] = { 0 }, hi[1] = { 255 };
    SegmentCase c = OnTF(layouts, "unsigned char scalars",
      "≡ the same values in double; bound", tf);
    c.ScalarType = VTK_UNSIGNED_CHAR;
    c.Rays = Chains(30, 6, -3, 0, 1, lo, hi, 17, true);
    SegmentCase& twin = AddTwin(c, "unsigned char equals double");
    twin.ScalarType = VTK_DOUBLE;
    cases.push_back(c);
    auto tf16 = std::make_shared<LinearTF>(*Mixed());
    for (double& x : tf16->CX)
    {
      x *= 4095.0;
    }
    for (double& x : tf16->OX)
    {
      x = std::round(x * 4095.0);
    }
    const double hi16[1] = { 4095 };
    SegmentCase d = Variant(c, "unsigned short scalars (0 – 4095)", c.Defined, tf16);
    d.ScalarType = VTK_UNSIGNED_SHORT;
    d.Rays = Chains(30, 6, -3, 0, 1, lo, hi16, 19, true);
    SegmentCase& twin2 = AddTwin(d, "unsigned short equals double");
    twin2.ScalarType = VTK_DOUBLE;
    cases.push_back(d);
  }
  {
    SegmentCase c;
    c.Group = layouts;
    c.Name = "dependent, 2 components (colour of 0, opacity of 1)";
    c.Defined = "bound vs reference";
    c.Property = [](vtkVolumeProperty* p) {
      Mixed()->Apply(p);
      p->IndependentComponentsOff();
    };
    c.Components = 2;
    c.Rays = Chains(30, 6, -3, 0, 2, WideLo, WideHi, 23);
    c.Lmax = 1.0;
    cases.push_back(c);
    SegmentCase d = c;
    d.Name = "dependent, 4 components, unsigned char RGBA";
    d.Property = RGBAProperty(100, 255);
    d.Components = 4;
    d.ScalarType = VTK_UNSIGNED_CHAR;
    const double lo4[4] = { 0, 0, 0, 0 }, hi4[4] = { 255, 255, 255, 255 };
    d.Rays = Chains(30, 6, -3, 0, 4, lo4, hi4, 29, true);
    cases.push_back(d);
    SegmentCase e = d;
    e.Name = "dependent, 4 components, double RGBA";
    e.Property = RGBAProperty(0.4, 1);
    e.ScalarType = VTK_DOUBLE;
    e.Rays = Chains(30, 6, -3, 0, 4, zero, one, 31);
    cases.push_back(e);
  }
  for (int nc = 2; nc <= 4; ++nc)
  {
    SegmentCase c;
    c.Group = layouts;
    c.Name = "independent, " + std::to_string(nc) + " components";
    c.Defined = "bound vs reference";
    c.Property = [nc](vtkVolumeProperty* p) {
      for (int k = 0; k < nc; ++k)
      {
        auto tf = Mixed();
        for (double& x : tf->OX)
        {
          x = std::min(1.0, x + 0.1 * k);
        }
        std::sort(tf->OX.begin(), tf->OX.end());
        tf->OX.erase(std::unique(tf->OX.begin(), tf->OX.end()), tf->OX.end());
        tf->O.resize(tf->OX.size());
        std::rotate(tf->C.begin(), tf->C.begin() + k % 4, tf->C.end());
        tf->Unit = 0.25 * (1 + k);
        tf->Apply(p, k);
        p->SetComponentWeight(k, 1.0 - 0.2 * k);
      }
    };
    c.Components = nc;
    c.Rays = Chains(30, 6, -3, 0, nc, WideLo, WideHi, 37 + nc);
    cases.push_back(c);
  }
}

/// The chart's sweeps: equal ends (1->2) and 2:1 (0->1) on Ramp3, tau_f l
/// from 1e-12 to 1e6.
void AddChart(
  std::vector<SegmentCase>& cases, const std::shared_ptr<LinearTF>& ramp3, int chartPerDecade)
{
  for (int k = 0; k < 2; ++k)
  {
    SegmentCase c;
    c.Group = "chart";
    c.Name = k == 0 ? "equal ends" : "2:1";
    c.Property = ApplyTF(ramp3);
    c.Analytic = ramp3;
    c.ChartOnly = true;
    for (double x : Decades(1e-12, 1e6, chartPerDecade))
    {
      c.Rays.push_back({ k == 0 ? Seg(x / 0.5, 1.0, 2.0) : Seg(x, 0.0, 1.0) });
    }
    cases.push_back(c);
  }
}

} // namespace

std::vector<SegmentCase> SegmentCases(int chartPerDecade)
{
  std::vector<SegmentCase> cases;
  const auto ramp3 = Ramp3();
  AddOpticalDepth(cases, ramp3);
  AddLengths(cases);
  AddScalars(cases);
  AddTransferFunctions(cases);
  AddLayouts(cases);
  AddChart(cases, ramp3, chartPerDecade);
  return cases;
}
} // namespace PiecewiseAtlas
