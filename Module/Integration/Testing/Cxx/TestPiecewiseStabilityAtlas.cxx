// The stability atlas as a test: every integrator through every regime of
// the PiecewiseToolsAtlas library (Module/Tools/PiecewiseAtlas.h, the sweep
// piecewise-atlas charts in Documentation/stability.md).
//
// Asserted, for each Piecewise integrator and regime: no crash; no NaN,
// infinite or negative output and alpha in [0, 1]; the error events and
// warning events the documentation defines (and no message printed instead);
// the defined answer to bad input (transparent, clamped, "contributes
// nothing", the same as an equivalent input); and the documented bound
// against vtkPiecewiseReferenceIntegrator:
// - Linear: relative 1e-6 in alpha and every channel;
// - Homogeneous: alpha 1e-6, colour sum_i T_i (t_i/12) alpha_i |dL_i| over
//   the pieces (computed from the analytic transfer function; exact for
//   constant pieces);
// - PartialPre: alpha 1e-6, colour 1e-4 of the light (alpha * L_max);
// - Adaptive (tolerance 1/1024): absolute 1/1024 in every channel;
// - Pre and Quadrature (4 samples): sane only, their error is reported.
// VTK's four integrators run the same sweep in forked children and are only
// reported (a crash is recorded, never fatal).
//
// The mesh regimes also run through VTK's ray-cast mapper (with
// vtkPiecewiseRayCastFunction and with VTK's Bunyk function) and ZSweep, with
// Piecewise's Linear integrator: asserted sane in every front end, and within
// 1/255 of the reference (8-bit rounding) with the Piecewise function; VTK's
// Linear integrator in VTK's front ends is reported.
//
// Errors and warnings are observed as events (the sweep's MessageCounter,
// which is PiecewiseTest::EventCounter: PiecewiseScene.h), so nothing is
// printed that ctest would take for a failure.
#include "PiecewiseTestSupport.h"

#include "PiecewiseAtlas.h"
#include "vtkPiecewiseReferenceIntegrator.h"

#include <cstdlib>
#include <iostream>
#include <string>

int TestPiecewiseStabilityAtlas(int argc, char* argv[])
{
  bool verbose = false;
  for (int i = 1; i < argc; ++i)
  {
    verbose = verbose || std::string(argv[i]) == "--verbose";
  }
  PiecewiseAtlas::Options options;
  options.ChartPointsPerDecade = 2; // the tool draws 4 per decade
  options.TimeoutSeconds = 60;
  // `./run harden` sets this: its sanitizer build runs without a display
  // (Mesa is not instrumented). Everywhere else the mapper regimes must run.
  const char* skip = std::getenv("PIECEWISE_ATLAS_SKIP_MAPPERS");
  options.Mappers = !(skip && std::string(skip) == "1");
  if (verbose)
  {
    options.Progress = &std::cout;
  }
  const PiecewiseAtlas::Atlas atlas = PiecewiseAtlas::Run(options);

  // The table, as the atlas shows it (VTK's columns are reports).
  std::cout << "stability atlas: " << atlas.Rows.size() << " regimes x " << atlas.Columns.size()
            << " integrators in " << atlas.Seconds << " s\n";
  for (const PiecewiseAtlas::Row& row : atlas.Rows)
  {
    std::cout << "- " << PiecewiseAtlas::Printable(row.Name) << "\n";
    for (size_t k = 0; k < row.Cells.size(); ++k)
    {
      std::cout << "    " << atlas.Columns[k].Name << ": "
                << PiecewiseAtlas::Printable(row.Cells[k]) << "\n";
    }
  }

  std::cout << "through VTK's mappers: " << atlas.MapperRows.size() << " mesh regimes x "
            << atlas.MapperColumns.size() << " front ends\n";
  for (const PiecewiseAtlas::Row& row : atlas.MapperRows)
  {
    std::cout << "- " << PiecewiseAtlas::Printable(row.Name) << "\n";
    for (size_t k = 0; k < row.Cells.size(); ++k)
    {
      std::cout << "    " << atlas.MapperColumns[k].Name << ": "
                << PiecewiseAtlas::Printable(row.Cells[k]) << "\n";
    }
  }

  PiecewiseTest::Check(atlas.Rows.size() >= 50, "the sweep covers every regime");
  if (options.Mappers)
  {
    // ctest runs under xvfb-run: the mapper regimes must have run.
    PiecewiseTest::Check(atlas.MapperNote.empty(), "mapper regimes ran: " + atlas.MapperNote);
    PiecewiseTest::Check(atlas.MapperRows.size() >= 12 && atlas.MapperColumns.size() == 5,
      "every mesh regime through 3 front ends (5 columns)");
  }
  else
  {
    std::cout << "mapper regimes skipped (PIECEWISE_ATLAS_SKIP_MAPPERS=1)\n";
  }
  size_t vtkColumns = 0;
  for (const PiecewiseAtlas::Integrator& c : atlas.Columns)
  {
    vtkColumns += c.Vtk;
  }
  PiecewiseTest::Check(atlas.Columns.size() == 11 && vtkColumns == 4, "7 Piecewise + 4 VTK integrators");
  PiecewiseTest::Check(atlas.Chart[0].size() == 10 && atlas.Chart[1].size() == 10,
    "the chart sweeps ran for every integrator but the reference");
  for (const std::string& failure : atlas.Failures)
  {
    PiecewiseTest::Check(false, PiecewiseAtlas::Printable(failure));
  }
  return PiecewiseTest::Result();
}
