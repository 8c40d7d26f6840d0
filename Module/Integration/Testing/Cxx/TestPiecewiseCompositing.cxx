// Equations 1.12 and 1.13 as a property test: compositing a sequence of
// premultiplied segment colours front to back with *under* and back to front
// with *over* gives the same colour, to float rounding, for random sequences.
#include "PiecewiseTestSupport.h"
#include "vtkPiecewiseCompositing.h"

#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

int TestPiecewiseCompositing(int, char*[])
{
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const int n = 1 + static_cast<int>(rng() % 64);
    std::vector<float> seq(4 * n);
    for (int i = 0; i < n; ++i)
    {
      // Mostly thin segments, some opaque ones, some empty ones.
      const float pick = unit(rng);
      const float alpha = pick < 0.1f ? 0.0f : (pick < 0.2f ? 1.0f : unit(rng) * unit(rng));
      for (int c = 0; c < 3; ++c)
      {
        seq[4 * i + c] = alpha * unit(rng) * 2.0f; // premultiplied, HDR allowed
      }
      seq[4 * i + 3] = alpha;
    }
    float under[4] = { 0, 0, 0, 0 }, over[4] = { 0, 0, 0, 0 };
    for (int i = 0; i < n; ++i)
    {
      vtkPiecewiseCompositing::Under(under, &seq[4 * i]);
    }
    for (int i = n - 1; i >= 0; --i)
    {
      vtkPiecewiseCompositing::Over(over, &seq[4 * i]);
    }
    // Each of n steps rounds once or twice: allow a few n ulps of the
    // largest value involved (colours up to 2, alpha up to 1).
    const double bound = 4.0 * n * 2.0 * 6e-8;
    for (int c = 0; c < 4; ++c)
    {
      const double d = std::abs(double(under[c]) - double(over[c]));
      worst = std::max(worst, d);
      PiecewiseTest::Check(d <= bound && under[c] >= 0.0f && (c != 3 || under[c] <= 1.0f + 1e-6f),
        "trial " + std::to_string(trial) + " channel " + std::to_string(c) + ": under " +
          PiecewiseTest::Num(under[c]) + " over " + PiecewiseTest::Num(over[c]));
    }
    // Associativity: compositing two halves separately, then together.
    const int m = n / 2;
    float front[4] = { 0, 0, 0, 0 }, back[4] = { 0, 0, 0, 0 };
    for (int i = 0; i < m; ++i)
    {
      vtkPiecewiseCompositing::Under(front, &seq[4 * i]);
    }
    for (int i = m; i < n; ++i)
    {
      vtkPiecewiseCompositing::Under(back, &seq[4 * i]);
    }
    vtkPiecewiseCompositing::Under(front, back);
    for (int c = 0; c < 4; ++c)
    {
      PiecewiseTest::Check(std::abs(double(front[c]) - double(under[c])) <= bound,
        "associativity trial " + std::to_string(trial) + " channel " + std::to_string(c));
    }
  }
  // The order matters for non-commuting segments: a sanity check that the
  // test can fail (opaque red in front of green must stay red).
  float a[4] = { 0, 0, 0, 0 };
  const float red[4] = { 1, 0, 0, 1 }, green[4] = { 0, 1, 0, 1 };
  vtkPiecewiseCompositing::Under(a, red);
  vtkPiecewiseCompositing::Under(a, green);
  PiecewiseTest::Check(a[0] == 1.0f && a[1] == 0.0f, "under: the front segment must win");
  std::cout << "max |under - over| = " << worst << "\n";
  return PiecewiseTest::Result();
}
