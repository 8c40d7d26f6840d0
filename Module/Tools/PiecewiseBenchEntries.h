/**
 * @file   PiecewiseBenchEntries.h
 * @brief  piecewise-bench's integrators (library PiecewiseToolsBench, not installed).
 *
 * Owns the list piecewise-bench compares, by name, in the order of its
 * default list: every integrator of vtkPiecewiseRayIntegrator's registry, in
 * the registry's order (as the parameterisations of Variants() where the
 * chart compares several, else at its defaults as "Piecewise<Name>"), then
 * VTK's four. The reference (ReferenceName) is one of them.
 */
#ifndef PiecewiseBenchEntries_h
#define PiecewiseBenchEntries_h

#include "vtkSmartPointer.h"
#include "vtkUnstructuredGridVolumeRayIntegrator.h"

#include <functional>
#include <string>
#include <vector>

namespace PiecewiseBench
{
/// The ground truth: always rendered, first, and every error is against it.
inline const char* const ReferenceName = "PiecewiseReference";

/// An integrator of the list: its name and a factory of fresh instances.
struct Entry
{
  std::string Name;
  std::function<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>()> Make;
};

/**
 * The parameterisations the chart compares of the registry's integrator
 * `name` (Adaptive, Quadrature, Reference); empty for any other, which is
 * benchmarked at its defaults.
 */
std::vector<Entry> Variants(const std::string& name);

/// Every entry, in the order of the default list.
std::vector<Entry> AllEntries();

/// Whether `name` is one of VTK's integrators (the "VTK" family).
bool IsVtk(const std::string& name);
} // namespace PiecewiseBench

#endif
