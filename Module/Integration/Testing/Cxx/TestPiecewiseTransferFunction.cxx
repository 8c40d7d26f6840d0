// Tests of the transfer-function core (vtkPiecewiseTransferFunction):
// breakpoints, exactness for linear functions, tolerance for non-linear
// ones, clamping, jumps, piece splitting in both directions, bad input.
#include "PiecewiseTestSupport.h"
#include "vtkColorTransferFunction.h"
#include "vtkDiscretizableColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPiecewiseTransferFunction.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using PiecewiseTest::Check;

using Value = vtkPiecewiseTransferFunction::Value;

// Largest difference between the model and VTK's own evaluation.
double MaxDeviation(const vtkPiecewiseTransferFunction& m, vtkColorTransferFunction* c,
  vtkPiecewiseFunction* o, double unit, double lo, double hi, bool perUnit = false)
{
  double worst = 0.0;
  for (int i = 0; i <= 20000; ++i)
  {
    const double s = lo + (hi - lo) * (i + 0.5) / 20001.0; // not on a node: one-sided there
    const Value v = m.Evaluate(s);
    double rgb[3];
    c->GetColor(s, rgb);
    double op = std::min(1.0, std::max(0.0, o->GetValue(s)));
    const double tau = perUnit ? -std::log1p(-op) : op;
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(v.L[k] - std::max(0.0, rgb[k])));
    }
    worst = std::max(worst, std::abs(v.Tau * unit - tau) / std::max(1.0, tau));
  }
  return worst;
}
} // namespace

int TestPiecewiseTransferFunction(int, char*[])
{
  // 1. Unaligned nodes, RGB, linear: the model is exact, breakpoints = union.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.0, 0.0, 1.0);
  color->AddRGBPoint(0.5, 0.0, 1.0, 0.0);
  color->AddRGBPoint(1.0, 1.0, 0.0, 0.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.2, 0.0);
  opacity->AddPoint(0.61, 1.0);
  opacity->AddPoint(0.62, 0.1);
  opacity->AddPoint(0.9, 0.5);
  vtkPiecewiseTransferFunction model;
  std::string error;
  Check(model.Build(color, nullptr, opacity, 2.0, vtkPiecewiseTransferFunction::Extinction, 1e-6,
          &error),
    "build linear: " + error);
  Check(model.GetNumberOfBreakpoints() == 7,
    "union of 3 colour and 4 opacity nodes has 7 breakpoints, got " +
      std::to_string(model.GetNumberOfBreakpoints()));
  const double d1 = MaxDeviation(model, color, opacity, 2.0, -0.5, 1.5);
  Check(d1 < 1e-14, "linear RGB model is exact, deviation " + std::to_string(d1));
  Check(std::abs(model.GetMaximumTau() - 0.5) < 1e-15, "max tau = 1 / unit distance 2");

  // 1b. Clear ranges: opacity 0 below its first node 0.2, across the colour
  // node at 0; a range ending on 0.2 is clear, one reaching past it is not,
  // and every piece ForEachPiece() makes in a clear range has tau 0 at both
  // ends.
  Check(model.IsClear(-1.0, 0.2) && model.IsClear(0.0, 0.0) && model.IsClear(-HUGE_VAL, 0.1),
    "IsClear: below the first opacity node, across the colour node at 0");
  Check(!model.IsClear(-1.0, std::nextafter(0.2, 1.0)) && !model.IsClear(0.3, 0.4) &&
      !model.IsClear(0.95, HUGE_VAL) && !model.IsClear(0.1, 0.05) &&
      !model.IsClear(std::nan(""), 0.1),
    "IsClear: not past 0.2, not where tau > 0, not for lo > hi or NaN");
  {
    bool zero = true;
    int pieces = 0;
    for (double sf = -1.0; sf <= 0.2; sf += 0.0625)
    {
      for (double sb = -1.0; sb <= 0.2; sb += 0.0625)
      {
        model.ForEachPiece(sf, sb, 1.0,
          [&](double, const vtkPiecewiseTransferFunction::Value& f,
            const vtkPiecewiseTransferFunction::Value& b) {
            zero = zero && f.Tau == 0.0 && b.Tau == 0.0;
            ++pieces;
          });
      }
    }
    Check(zero && pieces > 0,
      "IsClear: the " + std::to_string(pieces) + " pieces within [-1, 0.2] have tau 0");
  }

  // 2. Piece splitting: lengths add up, the ends match the model, both ways.
  for (int dir = 0; dir < 2; ++dir)
  {
    const double sf = dir ? 1.2 : -0.3, sb = dir ? -0.3 : 1.2, len = 3.0;
    double total = 0.0, u = 0.0;
    int pieces = 0;
    bool continuous = true;
    model.ForEachPiece(sf, sb, len, [&](double l, const Value& f, const Value& b) {
      const double s0 = sf + (sb - sf) * u / len, s1 = sf + (sb - sf) * (u + l) / len;
      const Value e0 = model.Evaluate(s0), e1 = model.Evaluate(s1);
      continuous = continuous && std::abs(e0.Tau - f.Tau) < 1e-12 &&
        std::abs(e1.Tau - b.Tau) < 1e-12 && std::abs(e0.L[1] - f.L[1]) < 1e-12;
      u += l;
      total += l;
      ++pieces;
    });
    Check(std::abs(total - len) < 1e-12, "piece lengths add up to the segment");
    Check(pieces == 8, "a segment across all 7 breakpoints has 8 pieces, got " +
        std::to_string(pieces));
    Check(continuous, "piece ends are the model's values (direction " + std::to_string(dir) + ")");
  }
  int single = 0;
  model.ForEachPiece(0.3, 0.3, 1.0, [&](double l, const Value& f, const Value& b) {
    single += (l == 1.0 && f.Tau == b.Tau) ? 1 : 100;
  });
  Check(single == 1, "equal end scalars give one constant piece");

  // 3. Clamping: off -> zero outside, with a jump at the range ends.
  color->ClampingOff();
  opacity->ClampingOff();
  Check(model.Build(color, nullptr, opacity, 1.0, 0, 1e-6, &error), "build unclamped");
  Check(model.Evaluate(-1.0).Tau == 0.0 && model.Evaluate(-1.0).L[2] == 0.0,
    "unclamped: zero below the range");
  Check(model.Evaluate(2.0).Tau == 0.0 && model.Evaluate(2.0).L[0] == 0.0,
    "unclamped: zero above the range");
  Check(std::abs(model.Evaluate(0.95).Tau - opacity->GetValue(0.95)) < 1e-14,
    "unclamped: unchanged inside");
  const double d3 = MaxDeviation(model, color, opacity, 1.0, -0.5, 1.5);
  Check(d3 < 1e-14, "unclamped model matches VTK, deviation " + std::to_string(d3));
  color->ClampingOn();
  opacity->ClampingOn();

  // 4. Non-linear colour spaces and node parameters: within tolerance.
  for (int space : { VTK_CTF_HSV, VTK_CTF_LAB, VTK_CTF_DIVERGING })
  {
    color->SetColorSpace(space);
    const double tol = 1e-5;
    Check(model.Build(color, nullptr, opacity, 1.0, 0, tol, &error), "build colour space");
    const double d = MaxDeviation(model, color, opacity, 1.0, -0.2, 1.2);
    // Probed at 5 points per interval, so allow a factor 2 between probes.
    Check(d < 2 * tol, "colour space " + std::to_string(space) + ": deviation " +
        std::to_string(d) + " breakpoints " + std::to_string(model.GetNumberOfBreakpoints()));
    Check(model.GetNumberOfBreakpoints() > 7, "non-linear colour space is subdivided");
  }
  color->SetColorSpaceToRGB();
  vtkNew<vtkPiecewiseFunction> curved;
  curved->AddPoint(0.0, 0.0, 0.2, 0.6); // midpoint 0.2, sharpness 0.6
  curved->AddPoint(1.0, 0.8, 0.5, 0.0);
  Check(model.Build(color, nullptr, curved, 1.0, 0, 1e-6, &error), "build sharpness");
  const double d4 = MaxDeviation(model, color, curved, 1.0, 0.0, 1.0);
  Check(d4 < 2e-6, "midpoint/sharpness within tolerance, deviation " + std::to_string(d4));

  // 5. Opacity outside [0,1] is clamped; the per-unit-distance model.
  vtkNew<vtkPiecewiseFunction> wild;
  wild->AddPoint(0.0, -0.5);
  wild->AddPoint(1.0, 3.0);
  Check(model.Build(color, nullptr, wild, 0.5, 0, 1e-6, &error), "build wild opacity");
  Check(model.Evaluate(-1.0).Tau == 0.0 && model.Evaluate(2.0).Tau == 2.0,
    "opacity clamped to [0,1] before dividing by the unit distance");
  Check(model.Build(color, nullptr, opacity, 1.0,
          vtkPiecewiseTransferFunction::OpacityPerUnitDistance, 1e-7, &error),
    "build per-unit-distance");
  const double d5 = MaxDeviation(model, color, opacity, 1.0, -0.2, 1.2, true);
  Check(d5 < 2e-7, "per-unit-distance tau within tolerance, deviation " + std::to_string(d5));
  // Opacity 1 at a node is an integrable singularity of tau = -ln(1 - o):
  // the model takes its limit one double inside each interval (opacity
  // within an ulp of 1, tau = -ln(ulp) ~ 37), not the infinite value, whose
  // chord would make the whole last sample opaque.
  Check(std::isfinite(model.GetMaximumTau()) && model.GetMaximumTau() > 30.0,
    "opacity 1 at a node in the per-unit-distance model: tau from one double inside, " +
      std::to_string(model.GetMaximumTau()));
  vtkNew<vtkPiecewiseFunction> plateau;
  plateau->AddPoint(0.0, 0.5);
  plateau->AddPoint(0.4, 1.0);
  plateau->AddPoint(0.6, 1.0);
  Check(model.Build(color, nullptr, plateau, 1.0,
          vtkPiecewiseTransferFunction::OpacityPerUnitDistance, 1e-7, &error) &&
      model.Evaluate(0.5).Tau > 1e20 && std::isfinite(model.Evaluate(0.5).Tau),
    "an opacity-1 plateau in the per-unit-distance model is a finite, huge tau");

  // 6. Bad input: no nodes, bad unit distance -> false with a message.
  vtkNew<vtkPiecewiseFunction> empty;
  vtkNew<vtkColorTransferFunction> emptyColor;
  error.clear();
  Check(!model.Build(emptyColor, nullptr, empty, 1.0, 0, 1e-6, &error) && !error.empty() &&
      model.IsTransparent(),
    "empty functions are refused");
  error.clear();
  Check(!model.Build(color, nullptr, opacity, 0.0, 0, 1e-6, &error) && !error.empty(),
    "unit distance 0 is refused");
  Check(!model.Build(color, nullptr, opacity, -1.0, 0, 1e-6, &error), "negative unit distance");
  Check(!model.Build(color, nullptr, opacity, NAN, 0, 1e-6, &error), "NaN unit distance");
  Check(model.Evaluate(0.5).Tau == 0.0, "a failed build is transparent");

  // 7. A single node: constant everywhere.
  vtkNew<vtkPiecewiseFunction> one;
  one->AddPoint(0.3, 0.25);
  Check(model.Build(color, nullptr, one, 1.0, 0, 1e-6, &error), "single node");
  Check(model.Evaluate(-5).Tau == 0.25 && model.Evaluate(5).Tau == 0.25,
    "a single clamped opacity node is constant");

  // 8. A tolerance no chord can meet (below rounding) on a curved
  // colour space: the bisection stops at its breakpoint budget instead of
  // 2^24 points per interval (gigabytes; the fuzzer's out-of-memory case),
  // the model stays usable and says it is coarser than asked.
  color->SetColorSpaceToHSV();
  Check(model.Build(color, nullptr, opacity, 1.0, 0, 1e-300, &error), "build with tolerance 1e-300");
  const int budget = vtkPiecewiseTransferFunction::GetRefinementBudget(1e-300);
  Check(budget == vtkPiecewiseTransferFunction::MaximumRefinedBreakpoints,
    "the budget is at its largest below rounding");
  std::cout << "tolerance 1e-300: " << model.GetNumberOfBreakpoints() << " breakpoints (budget "
            << budget << "), within tolerance " << model.IsWithinTolerance() << "\n";
  Check(!model.IsWithinTolerance() && model.GetNumberOfBreakpoints() > budget / 2 &&
      model.GetNumberOfBreakpoints() <= budget + 16,
    "the refinement stops at its budget and reports it");
  Check(MaxDeviation(model, color, opacity, 1.0, -0.2, 1.2) < 1e-9,
    "the capped model is still a fine one");
  Check(model.Build(color, nullptr, opacity, 1.0, 0, 1e-5, &error) && model.IsWithinTolerance(),
    "a reachable tolerance is met and reported so");
  color->SetColorSpaceToRGB();

  // 8b. The budget is sized by the tolerance (64/sqrt(t), from 2^12 to
  // 2^19): a function that no chord follows at the default tolerance stops
  // at 64 000 samples. The fuzzer's case: a Diverging map with a node of
  // green 7.3e101, whose interpolation VTK draws as noise between 0 and 1.
  Check(vtkPiecewiseTransferFunction::GetRefinementBudget(1e-6) == 64000 &&
      vtkPiecewiseTransferFunction::GetRefinementBudget(1e-2) == 4096 &&
      vtkPiecewiseTransferFunction::GetRefinementBudget(1e-9) == budget,
    "the refinement budget follows the tolerance");
  {
    vtkNew<vtkColorTransferFunction> wild;
    wild->SetColorSpaceToDiverging();
    wild->AddRGBPoint(0.59375, 0.65625, 1.03125, 1.4375, 0.298039, 0.333333);
    wild->AddRGBPoint(0.65625, 0.65625, 7.34916e+101, 0.65625, 0.027451, 0.333333);
    vtkNew<vtkPiecewiseFunction> flat;
    flat->AddPoint(0.65625, 0.65625);
    Check(model.Build(wild, nullptr, flat, 1.0, 0, 1e-6, &error), "noisy Diverging map builds");
    std::cout << "noisy Diverging map at 1e-6: " << model.GetNumberOfBreakpoints()
              << " breakpoints in " << model.GetBuildTime() * 1e3 << " ms\n";
    Check(!model.IsWithinTolerance() && model.GetNumberOfBreakpoints() <= 64000 + 16,
      "a noisy map stops at the default tolerance's budget and says so");
  }

  // Non-negative everywhere: an interval ending at zero, evaluated at its
  // end, rounds below zero about one time in five without the model's
  // clamp (these 20 000 random intervals: 4 496 negative before it; the fuzzer
  // found one through the pre-integration tables' top row).
  {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int negative = 0;
    for (int trial = 0; trial < 20000; ++trial)
    {
      const std::vector<double> x = { 0.0, 0.1 + u(rng), 2.0 + u(rng) };
      std::vector<Value> v(3);
      v[0] = Value{ { u(rng), u(rng), u(rng) }, 10.0 * u(rng) };
      v[1] = Value{ { 0.0, 1e-3 * u(rng), 1e-3 * u(rng) }, 0.0 };
      v[2] = v[1];
      vtkPiecewiseTransferFunction linear;
      linear.BuildLinear(x, v);
      const Value end = linear.ValueIn(0, x[1]);
      negative += end.Tau < 0.0 || end.L[0] < 0.0 ? 1 : 0;
    }
    Check(negative == 0, "the model is never negative at an interval's end, got " +
        std::to_string(negative) + " of 20000");
  }

  // Locate() against a binary search: at every breakpoint, the doubles on
  // either side of it and random scalars, for clustered breakpoints (many
  // in one grid cell, cells with none) and for a subnormal range. Its grid
  // only gives a start never above the answer, from which it steps forward.
  {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto expected = [](const std::vector<double>& x, double s) {
      const int n = static_cast<int>(x.size());
      if (!(s >= x[0]))
      {
        return -1;
      }
      if (s == x[n - 1] && n > 1)
      {
        return n - 2; // the last node belongs to the interval below
      }
      return static_cast<int>(std::upper_bound(x.begin(), x.end(), s) - x.begin()) - 1;
    };
    std::vector<std::vector<double>> sets;
    std::vector<double> clustered;
    double at = -3.0;
    for (int j = 0; j < 600; ++j)
    {
      // Runs of near-coincident breakpoints between wide gaps.
      at += (j % 50 < 40) ? 1e-13 * (1.0 + u(rng)) : 0.5 * u(rng) + 1e-9;
      clustered.push_back(at);
    }
    sets.push_back(clustered);
    sets.push_back({ 0.0, 5e-324, 1e-323, 2e-323 }); // cells / width overflows
    sets.push_back({ 1.0, 2.0 });
    int wrong = 0, probes = 0;
    for (const std::vector<double>& x : sets)
    {
      std::vector<Value> v(x.size(), Value{ { 0.5, 0.5, 0.5 }, 1.0 });
      vtkPiecewiseTransferFunction linear;
      linear.BuildLinear(x, v);
      std::vector<double> probe;
      for (double xj : x)
      {
        probe.push_back(xj);
        probe.push_back(std::nextafter(xj, -HUGE_VAL));
        probe.push_back(std::nextafter(xj, HUGE_VAL));
      }
      for (int i = 0; i < 20000; ++i)
      {
        probe.push_back(x.front() - 1.0 + (x.back() - x.front() + 2.0) * u(rng));
      }
      for (double s : probe)
      {
        wrong += linear.Locate(s) != expected(x, s) ? 1 : 0;
        ++probes;
      }
    }
    Check(wrong == 0, "Locate() agrees with a binary search, wrong at " + std::to_string(wrong) +
        " of " + std::to_string(probes) + " scalars");
  }

  // ForEachPiece() with a segment loop's cursor gives the pieces it gives
  // without one, bit for bit: on chains of segments (each starting where the
  // last ended, as a walk's do) and jumps, ascending, descending and flat,
  // ending on breakpoints, on the last node, outside the range; on a
  // discretized map (steps: the side of a breakpoint matters), a clamped-off
  // opacity (jumps at the range's ends) and clustered breakpoints.
  {
    vtkNew<vtkDiscretizableColorTransferFunction> steps;
    steps->AddRGBPoint(0.0, 0.2, 0.3, 0.8);
    steps->AddRGBPoint(0.5, 0.9, 0.9, 0.9);
    steps->AddRGBPoint(1.0, 0.7, 0.0, 0.1);
    steps->DiscretizeOn();
    steps->SetNumberOfValues(16);
    steps->Build();
    vtkNew<vtkPiecewiseFunction> ramp;
    ramp->AddPoint(0.1, 0.0);
    ramp->AddPoint(0.8, 1.0);
    ramp->ClampingOff();
    std::vector<vtkPiecewiseTransferFunction> models(2);
    Check(models[0].Build(steps, nullptr, ramp, 1.0, 0, 1e-6, &error), "build steps: " + error);
    std::vector<double> x;
    std::vector<Value> v;
    for (int j = 0; j < 40; ++j)
    {
      x.push_back(j < 20 ? j * 1e-13 : 0.05 * j);
      v.push_back(Value{ { 0.1 * (j % 3), 0.5, 0.2 }, (j % 4 == 0) ? 0.0 : 1.0 + j });
    }
    models[1].BuildLinear(x, v);
    struct Piece
    {
      double L;
      Value F, B;
    };
    auto same = [](const std::vector<Piece>& a, const std::vector<Piece>& b) {
      return a.size() == b.size() &&
        (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Piece)) == 0);
    };
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int wrong = 0, segments = 0;
    for (const vtkPiecewiseTransferFunction& m : models)
    {
      const double lo = m.GetMinimumScalar(), hi = m.GetMaximumScalar();
      std::vector<double> special = { lo, hi, std::nextafter(hi, HUGE_VAL),
        std::nextafter(lo, -HUGE_VAL), lo - 1.0, hi + 1.0 };
      auto scalar = [&]() {
        const double r = u(rng);
        if (r < 0.3)
        {
          return special[static_cast<size_t>(u(rng) * special.size()) % special.size()];
        }
        if (r < 0.5)
        {
          // A breakpoint (where the value may jump) or a double beside it.
          const int n = m.GetNumberOfBreakpoints();
          const double b = m.GetBreakpoint(static_cast<int>(u(rng) * n) % n);
          const double side = u(rng);
          return side < 0.6 ? b : std::nextafter(b, side < 0.8 ? -HUGE_VAL : HUGE_VAL);
        }
        return lo - 0.1 + (hi - lo + 0.2) * u(rng);
      };
      for (int chain = 0; chain < 400; ++chain)
      {
        vtkPiecewiseTransferFunction::Cursor cursor;
        double sf = scalar();
        for (int k = 0; k < 50; ++k)
        {
          const double r = u(rng);
          const double sb = r < 0.15 ? sf : (r < 0.3 ? special[k % special.size()] : scalar());
          std::vector<Piece> with, without;
          m.ForEachPiece(
            sf, sb, 0.5,
            [&](double l, const Value& f, const Value& b) { with.push_back(Piece{ l, f, b }); },
            cursor);
          m.ForEachPiece(sf, sb, 0.5,
            [&](double l, const Value& f, const Value& b) { without.push_back(Piece{ l, f, b }); });
          wrong += same(with, without) ? 0 : 1;
          ++segments;
          sf = u(rng) < 0.8 ? sb : scalar(); // mostly a chain, as a walk's
        }
      }
    }
    Check(wrong == 0, "ForEachPiece() with a cursor gives the pieces without one, wrong in " +
        std::to_string(wrong) + " of " + std::to_string(segments) + " segments");
  }

  return PiecewiseTest::Result();
}
