// The atlas's columns: every integrator of vtkPiecewiseRayIntegrator's
// registry, then VTK's four, and the bound each Piecewise one must meet
// (PiecewiseAtlas.h: Integrator, BoundKind). The sweep makes its instances
// through Integrator::Make.
#include "PiecewiseAtlas.h"

#include "vtkPiecewiseRayIntegrator.h"
#include "vtkUnstructuredGridHomogeneousRayIntegrator.h"
#include "vtkUnstructuredGridLinearRayIntegrator.h"
#include "vtkUnstructuredGridPartialPreIntegration.h"
#include "vtkUnstructuredGridPreIntegration.h"

#include <string>

namespace PiecewiseAtlas
{
namespace
{
/// How the atlas checks a registry integrator at its defaults: the
/// documented bound (vtkPiecewiseRayIntegrator::GetIntegratorBound), as far
/// as float output and the 1e-6 transfer-function model let a check hold it.
struct Check
{
  const char* Name;   // registry name
  const char* Column; // the atlas's column (its defaults named)
  BoundKind Kind;
  const char* Text;
};
const Check Checks[] = {
  { "Adaptive", "Adaptive1024", ADAPTIVE, "absolute 1/1024" },
  { "Homogeneous", "Homogeneous", HOMOGENEOUS, "(t/12)·α·|ΔL| per piece" },
  { "Linear", "Linear", EXACT, "relative 1e-6" },
  { "PartialPre", "PartialPre", PARTIAL, "1e-4 of α·L_max" },
  // Tables and quadrature have no a-priori bound over these regimes: their
  // error is reported, their answers must be sane.
  { "Pre", "Pre", SANE, "sane; error reported" },
  { "Quadrature", "Quadrature4", SANE, "sane; error reported" },
  { "Reference", "Reference", TRUTH, "ground truth" },
};
} // namespace

std::vector<Integrator> Integrators()
{
  using P = vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>;
  std::vector<Integrator> columns;
  for (int i = 0; i < vtkPiecewiseRayIntegrator::GetNumberOfIntegratorNames(); ++i)
  {
    const std::string name = vtkPiecewiseRayIntegrator::GetIntegratorName(i);
    // An integrator the table does not know yet is swept and held to sanity.
    Check check{ nullptr, nullptr, SANE, "sane; error reported" };
    for (const Check& c : Checks)
    {
      check = name == c.Name ? c : check;
    }
    columns.push_back({ check.Column ? check.Column : name, false, check.Kind, check.Text,
      [name](int model) {
        vtkSmartPointer<vtkPiecewiseRayIntegrator> integrator;
        integrator.TakeReference(vtkPiecewiseRayIntegrator::NewByName(name.c_str()));
        integrator->SetOpacityModel(model);
        return P(integrator);
      } });
  }
  columns.push_back({ "VTK Homogeneous", true, REPORT, "reported",
    [](int) { return P(vtkSmartPointer<vtkUnstructuredGridHomogeneousRayIntegrator>::New()); } });
  columns.push_back({ "VTK Linear", true, REPORT, "reported",
    [](int) { return P(vtkSmartPointer<vtkUnstructuredGridLinearRayIntegrator>::New()); } });
  columns.push_back({ "VTK PartialPre", true, REPORT, "reported",
    [](int) { return P(vtkSmartPointer<vtkUnstructuredGridPartialPreIntegration>::New()); } });
  columns.push_back({ "VTK Pre", true, REPORT, "reported",
    [](int) { return P(vtkSmartPointer<vtkUnstructuredGridPreIntegration>::New()); } });
  return columns;
}
} // namespace PiecewiseAtlas
