#include "vtkPiecewisePartialPreIntegrator.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseLinearKernel.h"
#include "vtkPiecewiseRayIntegratorImpl.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <utility>

vtkStandardNewMacro(vtkPiecewisePartialPreIntegrator);

namespace
{
// The exact back-weight fraction at table coordinates (w, q), w in [0, 1]
// (w = 1 - 1/sqrt(1+t), t the mean optical depth), q in [0, 1] (q^2 the
// front's share of the optical depth).
double ExactBeta(double w, double q)
{
  const double r = q * q;
  if (w <= 0.0)
  {
    return (2.0 - r) / 3.0; // thin limit: w_b/alpha -> (a/3 + 2b/3)/(a+b)
  }
  if (w >= 1.0)
  {
    return 0.0; // opaque limit: all light comes from the front
  }
  const double t = 1.0 / ((1.0 - w) * (1.0 - w)) - 1.0; // inverse of w(t)
  double wf, wb;
  const double alpha = vtkPiecewiseLinearKernel::Weights(2.0 * t * r, 2.0 * t * (1.0 - r), wf, wb);
  return alpha > 0.0 ? wb / alpha : (2.0 - r) / 3.0;
}

// beta(w_i, q_j), w_i = i/(ng-1), q_j = j/(nr-1), row-major in w, with
// w = 1 - 1/sqrt(1+t) = 1 - sqrt(1 - gamma): beta ~ sqrt(1 - gamma) along
// q = 0 as gamma -> 1, which is linear in w.
std::shared_ptr<const std::vector<float>> BuildTable(int ng, int nr)
{
  auto table = std::make_shared<std::vector<float>>(static_cast<size_t>(ng) * nr);
  for (int i = 0; i < ng; ++i)
  {
    const double w = i == ng - 1 ? 1.0 : static_cast<double>(i) / (ng - 1);
    for (int j = 0; j < nr; ++j)
    {
      (*table)[static_cast<size_t>(i) * nr + j] =
        static_cast<float>(ExactBeta(w, static_cast<double>(j) / (nr - 1)));
    }
  }
  return table;
}

// Largest |interpolated - exact| of a table over the cells that mean optical
// depths up to tMax reach, sampled where the bilinear error of a smooth
// function peaks: each cell's centre and the midpoints of its edges. [0] is
// the error along w (edge midpoints in w), [1] along q, [2] at the centres.
void MeasureTable(const std::vector<float>& table, int ng, int nr, double tMax, double error[3])
{
  const double wMax = tMax < HUGE_VAL ? 1.0 - 1.0 / std::sqrt(1.0 + tMax) : 1.0;
  const int lastCell = std::min(ng - 2, static_cast<int>(wMax * (ng - 1)));
  auto at = [&](int i, int j) { return static_cast<double>(table[static_cast<size_t>(i) * nr + j]); };
  error[0] = error[1] = error[2] = 0.0;
  for (int i = 0; i <= lastCell; ++i)
  {
    const double w0 = static_cast<double>(i) / (ng - 1), w1 = static_cast<double>(i + 1) / (ng - 1);
    const double wm = 0.5 * (w0 + w1);
    for (int j = 0; j < nr - 1; ++j)
    {
      const double q0 = static_cast<double>(j) / (nr - 1), q1 = static_cast<double>(j + 1) / (nr - 1);
      const double qm = 0.5 * (q0 + q1);
      const double alongW = 0.5 * (at(i, j) + at(i + 1, j));
      const double alongQ = 0.5 * (at(i, j) + at(i, j + 1));
      const double centre = 0.25 * (at(i, j) + at(i + 1, j) + at(i, j + 1) + at(i + 1, j + 1));
      error[0] = std::max(error[0], std::abs(alongW - ExactBeta(wm, q0)));
      error[1] = std::max(error[1], std::abs(alongQ - ExactBeta(w0, qm)));
      error[2] = std::max(error[2], std::abs(centre - ExactBeta(wm, qm)));
    }
  }
}

// One table per resolution for the whole process, built under a lock.
std::shared_ptr<const std::vector<float>> SharedTable(int ng, int nr)
{
  static std::mutex lock;
  static std::map<std::pair<int, int>, std::weak_ptr<const std::vector<float>>> cache;
  std::lock_guard<std::mutex> guard(lock);
  auto& slot = cache[{ ng, nr }];
  auto table = slot.lock();
  if (!table)
  {
    table = BuildTable(ng, nr);
    slot = table;
  }
  return table;
}

// MeasureTable, remembered for the process: it depends on the domain only
// through the last cell reached, and Initialize() asks again for every
// transfer-function change (a 512 x 128 table takes some 20 ms to measure).
std::array<double, 3> MeasuredTable(int ng, int nr, double tMax)
{
  const double wMax = tMax < HUGE_VAL ? 1.0 - 1.0 / std::sqrt(1.0 + tMax) : 1.0;
  const int lastCell = std::min(ng - 2, static_cast<int>(wMax * (ng - 1)));
  static std::mutex lock;
  static std::map<std::array<int, 3>, std::array<double, 3>> cache;
  const std::array<int, 3> key{ ng, nr, lastCell };
  {
    std::lock_guard<std::mutex> guard(lock);
    auto it = cache.find(key);
    if (it != cache.end())
    {
      return it->second;
    }
  }
  std::array<double, 3> e;
  MeasureTable(*SharedTable(ng, nr), ng, nr, tMax, e.data());
  std::lock_guard<std::mutex> guard(lock);
  cache[key] = e;
  return e;
}
} // namespace

//------------------------------------------------------------------------------
std::shared_ptr<const std::vector<float>> vtkPiecewisePartialPreIntegrator::GetSharedTable(
  int ng, int nr)
{
  return SharedTable(std::max(2, std::min(ng, 8192)), std::max(2, std::min(nr, 8192)));
}

//------------------------------------------------------------------------------
double vtkPiecewisePartialPreIntegrator::MeasureTableError(int ng, int nr, double maxMeanDepth)
{
  ng = std::max(2, std::min(ng, 8192));
  nr = std::max(2, std::min(nr, 8192));
  const std::array<double, 3> e = MeasuredTable(ng, nr, maxMeanDepth);
  return std::max(e[0], std::max(e[1], e[2]));
}

//------------------------------------------------------------------------------
double vtkPiecewisePartialPreIntegrator::ChooseTableSize(
  double betaTolerance, double maxMeanDepth, int size[2], int maximumG, int maximumR)
{
  // Start small and double the axis whose error dominates: the error is
  // second order in each cell size, so each doubling quarters its share.
  const int maxG = std::max(16, std::min(maximumG, 8192));
  const int maxR = std::max(8, std::min(maximumR, 8192));
  int ng = 16, nr = 8;
  double error;
  for (;;)
  {
    const std::array<double, 3> e = MeasuredTable(ng, nr, maxMeanDepth);
    error = std::max(e[0], std::max(e[1], e[2]));
    const bool canG = ng < maxG, canR = nr < maxR;
    if (error <= betaTolerance || !(canG || canR))
    {
      break;
    }
    if (canG && (e[0] >= e[1] || !canR))
    {
      ng *= 2;
    }
    else
    {
      nr *= 2;
    }
  }
  size[0] = ng;
  size[1] = nr;
  return error;
}

//------------------------------------------------------------------------------
vtkPiecewisePartialPreIntegrator::vtkPiecewisePartialPreIntegrator()
  : TableSize{ 512, 128 }
  , TableTolerance(0.0)
  , TableInUse{ 0, 0 }
  , TableError(0.0)
{
}

//------------------------------------------------------------------------------
vtkPiecewisePartialPreIntegrator::~vtkPiecewisePartialPreIntegrator() = default;

//------------------------------------------------------------------------------
bool vtkPiecewisePartialPreIntegrator::InitializeKernel(vtkVolume* volume, bool)
{
  int size[2] = { std::max(2, std::min(this->TableSize[0], 8192)),
    std::max(2, std::min(this->TableSize[1], 8192)) };
  // The optical depths this scene can produce (unknown without a mapper:
  // the whole axis).
  const double depth = this->GetMaximumOpticalDepth(volume);
  if (this->TableTolerance > 0.0)
  {
    // Per ray, colour error <= L_max max|beta error| (sum_i T_i alpha_i <= 1).
    const double lmax = this->GetModelMaximumLuminance();
    this->TableError =
      ChooseTableSize(this->TableTolerance / std::max(lmax, 1e-300), depth, size);
  }
  if (!this->Table || size[0] != this->TableInUse[0] || size[1] != this->TableInUse[1])
  {
    this->Table = SharedTable(size[0], size[1]);
    this->TableInUse[0] = size[0];
    this->TableInUse[1] = size[1];
  }
  if (!(this->TableTolerance > 0.0))
  {
    this->TableError = MeasureTableError(size[0], size[1], depth);
  }
  return true;
}

//------------------------------------------------------------------------------
size_t vtkPiecewisePartialPreIntegrator::GetTableMemory() const
{
  return this->Table ? this->Table->size() * sizeof(float) : 0;
}

//------------------------------------------------------------------------------
double vtkPiecewisePartialPreIntegrator::LookupBeta(double a, double b) const
{
  a = std::max(a, 0.0);
  b = std::max(b, 0.0);
  if (!this->Table || !(a + b > 0.0))
  {
    return 0.0;
  }
  const vtkPiecewiseKernels::PsiTable k{ this->Table->data(), this->TableInUse[0], this->TableInUse[1] };
  double alpha;
  return k.BetaAt(a, b, alpha);
}

//------------------------------------------------------------------------------
void vtkPiecewisePartialPreIntegrator::Integrate(
  vtkDoubleArray* lengths, vtkDataArray* nearScalars, vtkDataArray* farScalars, float color[4])
{
  if (!this->Table)
  {
    return;
  }
  const vtkPiecewiseKernels::PsiTable kernel{ this->Table->data(), this->TableInUse[0], this->TableInUse[1] };
  this->IntegratePieces(kernel, lengths, nearScalars, farScalars, color);
}

//------------------------------------------------------------------------------
void vtkPiecewisePartialPreIntegrator::Describe(vtkPiecewiseIntegratorDescription& d) const
{
  this->Superclass::Describe(d);
  d.PsiTable = this->Table;
  d.PsiTableSize[0] = this->TableInUse[0];
  d.PsiTableSize[1] = this->TableInUse[1];
}

//------------------------------------------------------------------------------
void vtkPiecewisePartialPreIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TableSize: " << this->TableSize[0] << " x " << this->TableSize[1] << "\n";
  os << indent << "TableTolerance: " << this->TableTolerance << "\n";
  os << indent << "TableInUse: " << this->TableInUse[0] << " x " << this->TableInUse[1] << "\n";
  os << indent << "TableError: " << this->TableError << "\n";
  os << indent << "TableMemory: " << this->GetTableMemory() << " bytes\n";
}
