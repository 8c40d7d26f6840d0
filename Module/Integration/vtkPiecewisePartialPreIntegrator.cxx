#include "vtkPiecewisePartialPreIntegrator.h"

#include "vtkObjectFactory.h"
#include "vtkPiecewiseKernels.h"
#include "vtkPiecewiseLinearKernel.h"
#include "vtkPiecewiseRayIntegratorImpl.h"

#include <cmath>
#include <map>
#include <mutex>
#include <utility>

vtkStandardNewMacro(vtkPiecewisePartialPreIntegrator);

namespace
{
// beta(w_i, q_j), w_i = i/(ng-1), q_j = j/(nr-1), row-major in w, with
// w = 1 - 1/sqrt(1+t) = 1 - sqrt(1 - gamma): beta ~ sqrt(1 - gamma) along
// q = 0 as gamma -> 1, which is linear in w.
std::shared_ptr<const std::vector<float>> BuildTable(int ng, int nr)
{
  auto table = std::make_shared<std::vector<float>>(static_cast<size_t>(ng) * nr);
  for (int i = 0; i < ng; ++i)
  {
    const double w = static_cast<double>(i) / (ng - 1);
    for (int j = 0; j < nr; ++j)
    {
      const double q = static_cast<double>(j) / (nr - 1), r = q * q;
      double beta;
      if (i == 0)
      {
        beta = (2.0 - r) / 3.0; // thin limit: w_b/alpha -> (a/3 + 2b/3)/(a+b)
      }
      else if (i == ng - 1)
      {
        beta = 0.0; // opaque limit: all light comes from the front
      }
      else
      {
        const double t = 1.0 / ((1.0 - w) * (1.0 - w)) - 1.0; // inverse of w(t)
        double wf, wb;
        const double alpha = vtkPiecewiseLinearKernel::Weights(2.0 * t * r, 2.0 * t * (1.0 - r), wf, wb);
        beta = alpha > 0.0 ? wb / alpha : (2.0 - r) / 3.0;
      }
      (*table)[static_cast<size_t>(i) * nr + j] = static_cast<float>(beta);
    }
  }
  return table;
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

} // namespace

//------------------------------------------------------------------------------
std::shared_ptr<const std::vector<float>> vtkPiecewisePartialPreIntegrator::GetSharedTable(
  int ng, int nr)
{
  return SharedTable(std::max(2, std::min(ng, 8192)), std::max(2, std::min(nr, 8192)));
}

//------------------------------------------------------------------------------
vtkPiecewisePartialPreIntegrator::vtkPiecewisePartialPreIntegrator()
  : TableSize{ 512, 128 }
  , TableInUse{ 0, 0 }
{
}

//------------------------------------------------------------------------------
vtkPiecewisePartialPreIntegrator::~vtkPiecewisePartialPreIntegrator() = default;

//------------------------------------------------------------------------------
bool vtkPiecewisePartialPreIntegrator::InitializeKernel(vtkVolume*, bool)
{
  const int ng = std::max(2, std::min(this->TableSize[0], 8192));
  const int nr = std::max(2, std::min(this->TableSize[1], 8192));
  if (!this->Table || ng != this->TableInUse[0] || nr != this->TableInUse[1])
  {
    this->Table = SharedTable(ng, nr);
    this->TableInUse[0] = ng;
    this->TableInUse[1] = nr;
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
void vtkPiecewisePartialPreIntegrator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TableSize: " << this->TableSize[0] << " x " << this->TableSize[1] << "\n";
  os << indent << "TableMemory: " << this->GetTableMemory() << " bytes\n";
}
