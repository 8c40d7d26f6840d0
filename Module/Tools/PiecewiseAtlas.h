/**
 * @file   PiecewiseAtlas.h
 * @brief  The stability atlas sweep (library PiecewiseToolsAtlas, not installed).
 *
 * Shared by TestPiecewiseStabilityAtlas (which asserts the Piecewise
 * outcomes) and piecewise-atlas (which writes Documentation/stability.md and
 * the chart): Run() sweeps every integrator (seven Piecewise ones, VTK's
 * four) through every regime and returns the table.
 *
 * - Per-segment regimes (optical depth from 0 to 1e6, bad lengths, bad
 *   scalars, odd transfer functions, unit distances, data layouts) are driven
 *   through Integrate() with vtkDoubleArray lengths;
 * - mesh regimes are rendered with vtkPiecewiseRayCastImageFilter, and again
 *   through VTK's ray-cast mapper (with vtkPiecewiseRayCastFunction and with
 *   VTK's Bunyk function) and ZSweep, with Piecewise's and VTK's Linear
 *   integrators.
 * vtkPiecewiseReferenceIntegrator is the ground truth of all of them.
 *
 * Every (regime, integrator) runs in a forked child process: a crash is
 * recorded ("crash SIGSEGV") with the ray it happened on, and the child is
 * restarted after that ray, so the sweep itself never dies. Each Piecewise
 * outcome is then checked against the integrator's documented bound or the
 * defined answer to bad input (Documentation/optical-model.md,
 * integrators.md, adaptive.md); a violated expectation (a crash included)
 * becomes a line of Atlas::Failures. VTK's integrators are only reported.
 *
 * Error measure of one ray (or pixel) x against the reference r:
 *   alpha: |x_a - r_a| / r_a;  colour: per channel |x_c - r_c| / r_c, where a
 *   channel whose reference is 0 is measured relative to r_a instead; when the
 *   reference is transparent (r_a = 0) the absolute values count.
 * The table shows the largest of the two over the regime's rays.
 *
 * The library's files, by job: PiecewiseAtlasRun.cxx (Run, the sweep),
 * PiecewiseAtlasIntegrators.cxx (the columns), PiecewiseAtlasSegmentRegimes.cxx
 * and PiecewiseAtlasMeshRegimes.cxx (the regime tables and front ends),
 * PiecewiseAtlasBodies.cxx (what a child process runs), PiecewiseAtlasSandbox.cxx
 * (the fork/pipe runner), PiecewiseAtlasChecks.cxx and
 * PiecewiseAtlasMeshChecks.cxx (bounds, defined answers, the cell texts).
 */
#ifndef PiecewiseAtlas_h
#define PiecewiseAtlas_h

#include "vtkSmartPointer.h"

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

class vtkUnstructuredGridVolumeRayIntegrator;

namespace PiecewiseAtlas
{
/// What is asserted of an integrator against the reference (the reasons are
/// at CheckBound, PiecewiseAtlasChecks.cxx).
enum BoundKind
{
  EXACT,       // relative 1e-6 against the reference (alpha and every channel)
  HOMOGENEOUS, // alpha 1e-6; colour sum_i T_i (t_i/12) alpha_i |dL_i| (exact for constant pieces)
  PARTIAL,     // alpha 1e-6; colour 1e-4 of the light (alpha_ref * L_max)
  ADAPTIVE,    // absolute Tolerance (1/1024) in every channel
  SANE,        // finite, non-negative, alpha in [0, 1]; error reported
  TRUTH,       // the reference itself
  REPORT       // VTK: nothing asserted
};

/// A column of the table: how to make the integrator and what it must meet.
struct Integrator
{
  std::string Name;
  bool Vtk;             // VTK's own integrator: reported, never asserted
  BoundKind Bound;
  std::string BoundText; // the bound as a failure message names it
  /// A new instance under the given opacity model (vtkPiecewiseRayIntegrator's
  /// EXTINCTION or OPACITY_PER_UNIT_DISTANCE; VTK's integrators ignore it).
  std::function<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>(int model)> Make;
};

/// The columns, in table order: exactly one has Bound TRUTH
/// (PiecewiseAtlasIntegrators.cxx).
std::vector<Integrator> Integrators();

/// The front ends of the mapper table.
enum FrontEndKind
{
  RAY_CAST_PIECEWISE, // vtkUnstructuredGridVolumeRayCastMapper + vtkPiecewiseRayCastFunction
  RAY_CAST_BUNYK,     // vtkUnstructuredGridVolumeRayCastMapper + its default Bunyk function
  ZSWEEP              // vtkUnstructuredGridVolumeZSweepMapper
};

/// A column of the mapper table: a front end and an integrator.
struct FrontEnd
{
  std::string Name;
  FrontEndKind Kind;
  bool VtkIntegrator; // VTK's linear integrator (reported) or Piecewise's (asserted)
};

struct Options
{
  int ChartPointsPerDecade = 4;
  int TimeoutSeconds = 120;
  std::ostream* Progress = nullptr; // one line per regime
  bool Mappers = true;              // the mesh regimes through VTK's mappers (need a display)
};

/// One regime: its cells in column order.
struct Row
{
  std::string Group, Name, Defined;
  std::vector<std::string> Cells;
};

/// One integrator's curve of the chart (error against tau_f * l).
struct Series
{
  std::string Name;
  bool Vtk = false;
  std::vector<double> X, AlphaError, ColorError;
  std::vector<int> Failed; // 1: NaN/inf output, 2: crash
};

struct Atlas
{
  std::vector<Integrator> Columns;
  std::vector<Row> Rows;
  std::vector<std::string> Failures;
  std::vector<std::string> Messages; // distinct messages seen (integrator: text)
  std::vector<Series> Chart[2];      // [0] equal ends, [1] 2:1
  std::vector<FrontEnd> MapperColumns;
  std::vector<Row> MapperRows; // the mesh regimes through VTK's mappers
  std::string MapperNote;      // why the mapper regimes did not run, if they did not
  double Seconds = 0.0;
};

/// The whole sweep (PiecewiseAtlasRun.cxx). The mapper regimes run only with
/// options.Mappers and an X display (DISPLAY set: xvfb-run in the tests).
Atlas Run(const Options& options);

/// Text without the patterns ctest treats as failures ("ERROR: ", "ERR|").
std::string Printable(std::string s);
} // namespace PiecewiseAtlas

#endif
