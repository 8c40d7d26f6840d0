// One integrator instance, many threads (as VTK's mappers use it): every
// thread's results must equal the serial ones bit for bit. Run under
// ThreadSanitizer this is also the data-race check of Integrate().
#include "PiecewiseTestSupport.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstring>
#include <iostream>
#include <random>
#include <thread>
#include <vector>
#include <cstdlib>

namespace
{
struct Ray
{
  vtkSmartPointer<vtkDoubleArray> L, F, B;
};

std::vector<float> IntegrateAll(vtkUnstructuredGridVolumeRayIntegrator* integ, const std::vector<Ray>& rays)
{
  std::vector<float> out(4 * rays.size());
  for (size_t r = 0; r < rays.size(); ++r)
  {
    float c[4] = { 0, 0, 0, 0 };
    integ->Integrate(rays[r].L, rays[r].F, rays[r].B, c);
    std::memcpy(&out[4 * r], c, sizeof(c));
  }
  return out;
}
} // namespace

int TestPiecewiseIntegratorConcurrency(int, char*[])
{
  vtkNew<vtkVolumeProperty> property;
  vtkPiecewiseSceneSource::ConfigureProperty(property);
  vtkNew<vtkVolume> volume;
  volume->SetProperty(property);
  vtkNew<vtkDoubleArray> scalars;
  scalars->InsertNextValue(0.0);
  scalars->InsertNextValue(1.0);

  // Rays of up to 32 segments (the mappers' batch), random scalars.
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Ray> rays(400);
  for (Ray& ray : rays)
  {
    ray.L = vtkSmartPointer<vtkDoubleArray>::New();
    ray.F = vtkSmartPointer<vtkDoubleArray>::New();
    ray.B = vtkSmartPointer<vtkDoubleArray>::New();
    const int n = 1 + static_cast<int>(rng() % 32);
    double s = u01(rng);
    for (int i = 0; i < n; ++i)
    {
      const double next = u01(rng);
      ray.L->InsertNextValue(0.001 + 0.05 * u01(rng));
      ray.F->InsertNextValue(s);
      ray.B->InsertNextValue(next);
      s = next;
    }
  }

  const auto integrators = PiecewiseTest::AllIntegrators();
  for (auto& integ : integrators)
  {
    integ->Initialize(volume, scalars);
    const std::vector<float> serial = IntegrateAll(integ, rays);
    bool nonzero = false;
    for (float v : serial)
    {
      nonzero = nonzero || v > 0.0f;
    }
    const int nthreads = 4;
    std::vector<std::vector<float>> results(nthreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < nthreads; ++t)
    {
      threads.emplace_back([&, t] { results[t] = IntegrateAll(integ, rays); });
    }
    for (auto& th : threads)
    {
      th.join();
    }
    for (int t = 0; t < nthreads; ++t)
    {
      PiecewiseTest::Check(
        std::memcmp(results[t].data(), serial.data(), serial.size() * sizeof(float)) == 0,
        std::string(integ->GetClassName()) + " thread " + std::to_string(t) +
          " differs from the serial result");
    }
    PiecewiseTest::Check(nonzero, std::string(integ->GetClassName()) + " produced only zeros");
  }
  return PiecewiseTest::Result();
}
