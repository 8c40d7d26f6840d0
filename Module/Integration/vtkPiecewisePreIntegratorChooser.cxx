// vtkPiecewisePreIntegrator's table choice under a TableTolerance (its
// other work is in vtkPiecewisePreIntegrator.cxx): the scene's probe
// segments, the measurement of every grid cell against the exact kernel, and
// the doubling of the resolutions until few enough segments fall in cells
// that are integrated exactly (the bound: Documentation/adaptive.md).
#include "vtkPiecewisePreIntegrator.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseRayIntegratorImpl.h"
#include "vtkSMPTools.h"
#include "vtkVolume.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <random>

//------------------------------------------------------------------------------
void vtkPiecewisePreIntegrator::SceneProbes(
  vtkVolume* volume, double maximumLength, std::vector<double>& probes)
{
  probes.clear();
  vtkAbstractVolumeMapper* mapper =
    volume ? vtkAbstractVolumeMapper::SafeDownCast(volume->GetMapper()) : nullptr;
  vtkDataSet* data = mapper ? mapper->GetDataSetInput() : nullptr;
  vtkDataArray* scalars = this->InitializeScalars;
  std::minstd_rand rng(20261214u); // deterministic: the same scene, the same tables
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const vtkIdType cells = data ? data->GetNumberOfCells() : 0;
  const bool pointScalars = scalars && cells > 0 &&
    scalars->GetNumberOfTuples() == data->GetNumberOfPoints();
  const bool cellScalars = scalars && cells > 0 && !pointScalars &&
    scalars->GetNumberOfTuples() == cells;
  if (pointScalars || cellScalars)
  {
    // Random chords of evenly spread cells: for a tetrahedron between two
    // different faces (what a ray's segment is), else between two random
    // convex combinations of the cell's points.
    const vtkIdType count = std::min<vtkIdType>(cells, 1024), stride = cells / count;
    vtkNew<vtkIdList> ids;
    std::vector<double> w;
    for (vtkIdType c = 0; c < count; ++c)
    {
      const vtkIdType cell = c * stride;
      data->GetCellPoints(cell, ids);
      const vtkIdType np = ids->GetNumberOfIds();
      if (np < 2)
      {
        continue;
      }
      w.resize(np);
      for (int probe = 0; probe < 4; ++probe)
      {
        double end[2][4]; // x, y, z, scalar
        const int skipped = static_cast<int>(uniform(rng) * 4.0) % 4;
        for (int e = 0; e < 2; ++e)
        {
          double sum = 0.0;
          for (vtkIdType p = 0; p < np; ++p)
          {
            w[p] = -std::log(1.0 - uniform(rng)); // uniform on the simplex
            sum += w[p];
          }
          if (np == 4)
          {
            // Two different faces: the first omits vertex `skipped`, the
            // second another one.
            const vtkIdType omit = e == 0 ? skipped : (skipped + 1 + c % 3) % 4;
            sum -= w[omit];
            w[omit] = 0.0;
          }
          for (int q = 0; q < 4; ++q)
          {
            end[e][q] = 0.0;
          }
          for (vtkIdType p = 0; p < np; ++p)
          {
            double x[3];
            data->GetPoint(ids->GetId(p), x);
            const double f = w[p] / sum;
            end[e][0] += f * x[0];
            end[e][1] += f * x[1];
            end[e][2] += f * x[2];
            end[e][3] += f * (pointScalars ? scalars->GetComponent(ids->GetId(p), 0) : 0.0);
          }
          if (cellScalars)
          {
            end[e][3] = scalars->GetComponent(cell, 0);
          }
        }
        const double dx = end[1][0] - end[0][0], dy = end[1][1] - end[0][1],
                     dz = end[1][2] - end[0][2];
        probes.push_back(end[0][3]);
        probes.push_back(end[1][3]);
        probes.push_back(std::sqrt(dx * dx + dy * dy + dz * dz));
      }
    }
  }
  if (probes.empty())
  {
    // No scene: uniform over the table's square and log-uniform in length.
    const double smin = this->Functions[0].GetMinimumScalar();
    const double smax = this->Functions[0].GetMaximumScalar();
    const double l0 = std::log(maximumLength * MinimumLengthRatio), l1 = std::log(maximumLength);
    for (int p = 0; p < 4096; ++p)
    {
      probes.push_back(smin + (smax - smin) * uniform(rng));
      probes.push_back(smin + (smax - smin) * uniform(rng));
      probes.push_back(std::exp(l0 + (l1 - l0) * uniform(rng)));
    }
  }
}

namespace
{
// The ends of interval c of m on the table's scalar axis [smin, smax].
double GridScalar(double smin, double smax, int m, int c)
{
  return c == m ? smax : smin + (smax - smin) * c / m;
}

// The breakpoints strictly inside each of the m intervals of [smin, smax]:
// indices first[c] .. first[c] + count[c] - 1.
void InnerBreakpoints(const vtkPiecewiseTransferFunction& model, double smin, double smax, int m,
  std::vector<int>& first, std::vector<int>& count)
{
  first.assign(m, 0);
  count.assign(m, 0);
  const int nb = model.GetNumberOfBreakpoints();
  int b = 0;
  for (int c = 0; c < m; ++c)
  {
    const double a = GridScalar(smin, smax, m, c), z = GridScalar(smin, smax, m, c + 1);
    while (b < nb && model.GetBreakpoint(b) <= a)
    {
      ++b;
    }
    int q = b;
    while (q < nb && model.GetBreakpoint(q) < z)
    {
      ++q;
    }
    first[c] = b;
    count[c] = q - b;
  }
}

// The measurement's work in exact piece integrations when only the
// intervals with at most `inner` breakpoints inside are sampled (their 3
// grid samples and those breakpoints): an upper bound (early exits cut it),
// sum over measured cells (i, j) of samples_i samples_j 2 nk (1 + the
// breakpoints in intervals min(i, j)..max(i, j), which a segment between
// them crosses at most). O(m) with prefix sums P: for i <= j the pieces are
// 1 + P[j + 1] - P[i], so the sum over i <= j is
// sum_j a_j ((1 + P[j + 1]) sum_{i<=j} a_i - sum_{i<=j} a_i P[i]).
double MeasurementWorkOf(const std::vector<int>& count, int nk, int inner)
{
  double prefix = 0.0, sumA = 0.0, sumAP = 0.0, upper = 0.0, diagonal = 0.0;
  for (int c : count)
  {
    const double a = c <= inner ? 3.0 + c : 0.0;
    sumA += a;
    sumAP += a * prefix;
    const double next = prefix + c;
    upper += a * ((1.0 + next) * sumA - sumAP);
    diagonal += a * a * (1.0 + c);
    prefix = next;
  }
  return 2.0 * nk * (2.0 * upper - diagonal);
}
} // namespace

//------------------------------------------------------------------------------
double vtkPiecewisePreIntegrator::MeasureCells(
  double tolerance, int inner, std::vector<float>& nodeError, std::vector<float>& midError)
{
  const vtkPiecewiseTransferFunction& model = this->Functions[0];
  const int n = this->TableScalarResolution, nk = this->TableLengthResolution, m = n - 1;
  const double smin = this->TableMinimumScalar, smax = this->TableMaximumScalar;
  const double lmax = this->GetModelMaximumLuminance();

  // Sample scalars of each grid interval: its ends, its midpoint and the
  // breakpoints inside it, where a kink or a narrow feature of the transfer
  // function puts the interpolation error that the midpoint does not see.
  // An interval with more breakpoints than the budget affords gets none:
  // its cells are not measured.
  std::vector<std::vector<double>> axis(m);
  std::vector<int> first, count;
  InnerBreakpoints(model, smin, smax, m, first, count);
  for (int c = 0; c < m; ++c)
  {
    if (count[c] > inner)
    {
      continue;
    }
    const double a = GridScalar(smin, smax, m, c), z = GridScalar(smin, smax, m, c + 1);
    axis[c] = { a, 0.5 * (a + z), z };
    for (int q = first[c]; q < first[c] + count[c]; ++q)
    {
      axis[c].push_back(model.GetBreakpoint(q));
    }
  }
  // Lengths: the samples (where only the scalar interpolation errs), the
  // geometric midpoints between them and one below the first sample.
  std::vector<double> nodes(nk), mids;
  for (int k = 0; k < nk; ++k)
  {
    nodes[k] = std::exp(this->LogMinimumLength + k / this->LogLengthScale);
  }
  nodes[nk - 1] = this->TableMaximumLength;
  mids.push_back(0.01 * nodes[0]);
  for (int k = 0; k + 1 < nk; ++k)
  {
    mids.push_back(std::sqrt(nodes[k] * nodes[k + 1]));
  }

  // The per-segment criterion of the pixel bound, relative to alpha.
  auto relative = [this, lmax](double length, double x, double y) {
    double table[4], exact[4] = { 0.0, 0.0, 0.0, 0.0 };
    this->LookUp(length, x, y, table);
    this->IntegrateExactly(length, x, y, exact);
    const double da = std::abs(table[3] - exact[3]);
    double e = da;
    for (int c = 0; c < 3; ++c)
    {
      e = std::max(e, std::abs(table[c] - exact[c]) + lmax * da);
    }
    if (!(e > 0.0))
    {
      return 0.0;
    }
    return exact[3] > 0.0 ? e / exact[3] : HUGE_VAL;
  };

  // The pieces an exact integral from x to y crosses (the unit of the
  // budget), counted per cell: the sum is the same whatever the threads.
  auto pieces = [&model](double x, double y) {
    return 1.0 + std::abs(model.Locate(x) - model.Locate(y));
  };
  std::vector<double> cellWork(static_cast<size_t>(m) * m, 0.0);

  const double limit = 0.5 * tolerance;
  nodeError.assign(static_cast<size_t>(m) * m, 0.0f);
  midError.assign(static_cast<size_t>(m) * m, 0.0f);
  vtkSMPTools::For(0, static_cast<vtkIdType>(m) * m, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType cell = begin; cell < end; ++cell)
    {
      const std::vector<double>& xs = axis[cell / m];
      const std::vector<double>& ys = axis[cell % m];
      if (xs.empty() || ys.empty())
      {
        nodeError[cell] = midError[cell] = HUGE_VALF; // not measured: exact
        continue;
      }
      double eNode = 0.0, eMid = 0.0;
      for (size_t p = 0; p < xs.size() && eNode <= limit; ++p)
      {
        for (size_t q = 0; q < ys.size() && eNode <= limit; ++q)
        {
          // Corners are table entries; constant segments take the exact path.
          if ((p != 1 && p < 3 && q != 1 && q < 3) || xs[p] == ys[q])
          {
            continue;
          }
          const double crossed = pieces(xs[p], ys[q]);
          for (size_t k = 0; k < nodes.size() && eNode <= limit; ++k)
          {
            eNode = std::max(eNode, relative(nodes[k], xs[p], ys[q]));
            cellWork[cell] += crossed;
          }
          for (size_t k = 0; k < mids.size() && eMid <= limit; ++k)
          {
            eMid = std::max(eMid, relative(mids[k], xs[p], ys[q]));
            cellWork[cell] += crossed;
          }
        }
      }
      nodeError[cell] = static_cast<float>(eNode);
      midError[cell] = static_cast<float>(eMid);
    }
  });

  this->ExactCells.assign(static_cast<size_t>(m) * m, 0);
  this->NumberOfExactCells = 0;
  this->TableError = 0.0;
  for (size_t cell = 0; cell < this->ExactCells.size(); ++cell)
  {
    const double e = std::max(nodeError[cell], midError[cell]);
    if (e > limit)
    {
      this->ExactCells[cell] = 1;
      ++this->NumberOfExactCells;
    }
    else
    {
      this->TableError = std::max(this->TableError, e);
    }
  }
  double work = 0.0;
  for (double w : cellWork)
  {
    work += w;
  }
  return work;
}

//------------------------------------------------------------------------------
bool vtkPiecewisePreIntegrator::ChooseTables(
  vtkVolume* volume, double maximumLength, bool modelChanged)
{
  vtkAbstractVolumeMapper* mapper =
    volume ? vtkAbstractVolumeMapper::SafeDownCast(volume->GetMapper()) : nullptr;
  vtkObject* data = mapper ? mapper->GetDataSetInput() : nullptr;
  vtkMTimeType time = data ? data->GetMTime() : 0;
  if (this->InitializeScalars)
  {
    time = std::max(time, this->InitializeScalars->GetMTime());
  }
  if (!modelChanged && this->HasTables && this->ChosenTolerance == this->TableTolerance &&
    this->ChosenBudget == this->MeasurementBudget && this->TableMaximumLength == maximumLength &&
    this->ProbeData == data && this->ProbeTime == time)
  {
    return true;
  }
  std::vector<double> probes;
  this->SceneProbes(volume, maximumLength, probes);

  const double tolerance = this->TableTolerance;
  const int maxN = std::max(16, this->ScalarResolution), maxK = std::max(4, this->LengthResolution);
  int n = std::min(16, maxN), nk = std::min(4, maxK);
  std::vector<float> nodeError, midError;
  // The measurement's work at a resolution with the intervals holding more
  // than `inner` breakpoints left unmeasured (INT_MAX: every interval).
  double axisMin, axisMax;
  this->ScalarAxisRange(axisMin, axisMax);
  std::vector<int> first, inside;
  auto work = [&](int sn, int snk, int inner) {
    InnerBreakpoints(this->Functions[0], axisMin, axisMax, sn - 1, first, inside);
    return MeasurementWorkOf(inside, snk, inner);
  };
  this->MeasurementWork = 0.0;
  this->MeasurementLimited = false;

  // The first resolution measures the intervals with at most as many
  // breakpoints as the budget affords (the others' cells are exact).
  int inner = INT_MAX;
  if (work(n, nk, inner) > this->MeasurementBudget)
  {
    this->MeasurementLimited = true;
    // work(lo) fits (-1: nothing measured), work(hi) does not.
    int lo = -1, hi = *std::max_element(inside.begin(), inside.end());
    while (hi - lo > 1)
    {
      const int mid = lo + (hi - lo) / 2;
      (MeasurementWorkOf(inside, nk, mid) <= this->MeasurementBudget ? lo : hi) = mid;
    }
    inner = lo;
  }
  for (;;)
  {
    this->TableScalarResolution = n;
    this->TableLengthResolution = nk;
    this->TableMaximumLength = maximumLength;
    if (!this->BuildTables())
    {
      return false;
    }
    // The work done, not its bound: cells that fail stop at their first
    // failing sample, which leaves budget for a finer resolution.
    this->MeasurementWork += this->MeasureCells(tolerance, inner, nodeError, midError);
    // Share of the probes on exact cells, by cause: failing at a length
    // sample (the scalar grid is too coarse) or only between them.
    const double smin = this->TableMinimumScalar, smax = this->TableMaximumScalar;
    size_t byScalar = 0, byLength = 0;
    const size_t count = probes.size() / 3;
    for (size_t p = 0; p < count; ++p)
    {
      const double sf = probes[3 * p], sb = probes[3 * p + 1];
      if (sf == sb || (sf <= smin && sb <= smin) || (sf >= smax && sb >= smax))
      {
        continue; // never looked up
      }
      int i, j;
      double fx, fy;
      this->LocateCell(sf, sb, i, j, fx, fy);
      const size_t cell = static_cast<size_t>(i) * (n - 1) + j;
      if (this->ExactCells[cell])
      {
        ++(nodeError[cell] > 0.5 * tolerance ? byScalar : byLength);
      }
    }
    const double share = count ? static_cast<double>(byScalar + byLength) / count : 0.0;
    this->ExactShare = share;
    if (share <= this->MaximumExactShare || inner != INT_MAX)
    {
      break; // good enough, or a first resolution the budget already cut
    }
    // Double the axis whose failures hold more of the probes; if the
    // remaining budget cannot measure that resolution whole (one with cells
    // left unmeasured would throw away cells this one serves), the other.
    const bool scalarFirst = byScalar >= byLength;
    const int candidates[2][2] = { { std::min(2 * n, maxN), nk }, { n, std::min(2 * nk, maxK) } };
    bool climbed = false;
    for (int c = 0; c < 2 && !climbed; ++c)
    {
      const int* next = candidates[scalarFirst ? c : 1 - c];
      if (next[0] == n && next[1] == nk)
      {
        continue; // that axis is at its cap
      }
      if (work(next[0], next[1], INT_MAX) > this->MeasurementBudget - this->MeasurementWork)
      {
        this->MeasurementLimited = true;
        continue;
      }
      n = next[0];
      nk = next[1];
      climbed = true;
    }
    if (!climbed)
    {
      break; // both axes capped or unaffordable: this resolution's tables stand
    }
  }
  this->ChosenTolerance = tolerance;
  this->ChosenBudget = this->MeasurementBudget;
  this->ProbeData = data;
  this->ProbeTime = time;
  return true;
}
