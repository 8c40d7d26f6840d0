// piecewise-bench's integrators: the names and factories of its list
// (PiecewiseBenchEntries.h), built from vtkPiecewiseRayIntegrator's registry
// and VTK's four integrators.
#include "PiecewiseBenchEntries.h"

#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseQuadratureIntegrator.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseReferenceIntegrator.h"
#include "vtkUnstructuredGridHomogeneousRayIntegrator.h"
#include "vtkUnstructuredGridLinearRayIntegrator.h"
#include "vtkUnstructuredGridPartialPreIntegration.h"
#include "vtkUnstructuredGridPreIntegration.h"

namespace PiecewiseBench
{
namespace
{
template <typename T>
Entry Plain(const char* name)
{
  return { name, [] { return vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>(
                        vtkSmartPointer<T>::New()); } };
}

Entry Adaptive(const char* name, double tolerance)
{
  return { name, [tolerance] {
            auto a = vtkSmartPointer<vtkPiecewiseAdaptiveIntegrator>::New();
            a->SetTolerance(tolerance);
            return vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>(a);
          } };
}

Entry Quadrature(const char* name, int samples, int rule)
{
  return { name, [samples, rule] {
            auto q = vtkSmartPointer<vtkPiecewiseQuadratureIntegrator>::New();
            q->SetNumberOfSamples(samples);
            q->SetRule(rule);
            return vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>(q);
          } };
}
} // namespace

// The parameterisations the chart compares, by registry name; an integrator
// of vtkPiecewiseRayIntegrator's registry not named here is benchmarked at
// its defaults as "Piecewise<Name>".
std::vector<Entry> Variants(const std::string& name)
{
  if (name == "Adaptive")
  {
    return { Adaptive("PiecewiseAdaptive256", 1.0 / 256),
      Adaptive("PiecewiseAdaptive1024", 1.0 / 1024) };
  }
  if (name == "Quadrature")
  {
    return { Quadrature("PiecewiseQuadrature4", 4, vtkPiecewiseQuadratureIntegrator::MIDPOINT),
      Quadrature("PiecewiseQuadrature16", 16, vtkPiecewiseQuadratureIntegrator::MIDPOINT),
      Quadrature("PiecewiseGaussLegendre8", 8, vtkPiecewiseQuadratureIntegrator::GAUSS_LEGENDRE) };
  }
  if (name == "Reference")
  {
    return { { ReferenceName, [] {
                // Its model ten times finer than the others' (10^-6), not its
                // own 10^-9: curved 256-node maps have 10^5 breakpoints at
                // 10^-9 and each piece a segment crosses is a quadrature
                // (hours for viridis at 96 x 96); at 10^-7 the others' model
                // error still shows.
                auto r = vtkSmartPointer<vtkPiecewiseReferenceIntegrator>::New();
                r->SetModelTolerance(1e-7);
                return vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>(r);
              } } };
  }
  return {};
}

std::vector<Entry> AllEntries()
{
  std::vector<Entry> all;
  for (int i = 0; i < vtkPiecewiseRayIntegrator::GetNumberOfIntegratorNames(); ++i)
  {
    const std::string name = vtkPiecewiseRayIntegrator::GetIntegratorName(i);
    std::vector<Entry> variants = Variants(name);
    if (variants.empty())
    {
      variants.push_back({ "Piecewise" + name, [name] {
                            vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> integrator;
                            integrator.TakeReference(
                              vtkPiecewiseRayIntegrator::NewByName(name.c_str()));
                            return integrator;
                          } });
    }
    all.insert(all.end(), variants.begin(), variants.end());
  }
  for (Entry vtk : { Plain<vtkUnstructuredGridHomogeneousRayIntegrator>("VTKHomogeneous"),
         Plain<vtkUnstructuredGridLinearRayIntegrator>("VTKLinear"),
         Plain<vtkUnstructuredGridPartialPreIntegration>("VTKPartialPreIntegration"),
         Plain<vtkUnstructuredGridPreIntegration>("VTKPreIntegration") })
  {
    all.push_back(vtk);
  }
  return all;
}

bool IsVtk(const std::string& name)
{
  return name.compare(0, 3, "VTK") == 0;
}
} // namespace PiecewiseBench
