// The atlas's run loop: Run() sweeps every integrator through every
// per-segment regime (the reference first, since every other column is
// compared with it), every mesh regime through the filter and, with a
// display, through VTK's mappers; evaluates each cell, collects the
// failures and the distinct messages, and samples the chart's series
// (relative error against tau_f l). Also Printable, for text that goes to
// ctest's output.
#include "PiecewiseAtlas.h"

#include "PiecewiseAtlasBodies.h"
#include "PiecewiseAtlasChecks.h"
#include "PiecewiseAtlasRegimes.h"
#include "PiecewiseAtlasSandbox.h"

#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <ostream>

namespace PiecewiseAtlas
{
namespace
{
/// Notes "who: message" once.
void NoteMessage(Atlas& atlas, const std::string& who, const std::string& message)
{
  if (message.empty())
  {
    return;
  }
  const std::string line = who + ": " + message;
  if (std::find(atlas.Messages.begin(), atlas.Messages.end(), line) == atlas.Messages.end())
  {
    atlas.Messages.push_back(line);
  }
}

/// One integrator's curve of a chart sweep (`which`: 0 equal ends, where
/// tau_f = 1/2 on Ramp3's 1->2, or 1 for 2:1, where tau_f = 1 on 0->1):
/// tau_f l of each ray, the relative errors against the reference, and
/// whether the ray failed (2: crash, 1: non-finite output).
Series ChartSeries(
  const SegmentCase& c, int which, const Integrator& info, const Outcome& o, const Outcome& ref)
{
  Series s;
  s.Name = info.Name;
  s.Vtk = info.Vtk;
  for (size_t r = 0; r < c.Rays.size(); ++r)
  {
    const Segment& g = c.Rays[r][0];
    s.X.push_back(g.Length * (which == 0 ? 0.5 : 1.0)); // tau_f * l
    const auto& x = o.Colors[r];
    const RayError e = Relative(x, ref.Colors[r]);
    int failed = o.Status[r] != 0 ? 2 : 0;
    for (float v : x)
    {
      failed = failed ? failed : (std::isfinite(v) ? 0 : 1);
    }
    s.Failed.push_back(failed);
    s.AlphaError.push_back(e.Alpha);
    s.ColorError.push_back(e.Color);
  }
  return s;
}
} // namespace

Atlas Run(const Options& options)
{
  const auto t0 = std::chrono::steady_clock::now();
  Atlas atlas;
  atlas.Columns = Integrators();
  const size_t ni = atlas.Columns.size();
  size_t refIndex = 0;
  for (size_t k = 0; k < ni; ++k)
  {
    if (atlas.Columns[k].Bound == TRUTH)
    {
      refIndex = k;
    }
  }
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  for (const SegmentCase& c : SegmentCases(options.ChartPointsPerDecade))
  {
    std::vector<Outcome> outcomes(ni);
    outcomes[refIndex] = RunSegmentCase(c, atlas.Columns[refIndex], options.TimeoutSeconds);
    for (size_t k = 0; k < ni; ++k)
    {
      if (k != refIndex)
      {
        outcomes[k] = RunSegmentCase(c, atlas.Columns[k], options.TimeoutSeconds);
      }
    }
    Row row{ c.Group, c.Name, c.Defined, {} };
    for (size_t k = 0; k < ni; ++k)
    {
      Cell cell = Evaluate(c, atlas.Columns[k], outcomes[k], outcomes[refIndex]);
      row.Cells.push_back(cell.Text);
      atlas.Failures.insert(atlas.Failures.end(), cell.Failures.begin(), cell.Failures.end());
      NoteMessage(atlas, atlas.Columns[k].Name, outcomes[k].FirstMessage);
    }
    if (c.ChartOnly)
    {
      const int which = c.Name == "equal ends" ? 0 : 1;
      for (size_t k = 0; k < ni; ++k)
      {
        if (k != refIndex)
        {
          atlas.Chart[which].push_back(
            ChartSeries(c, which, atlas.Columns[k], outcomes[k], outcomes[refIndex]));
        }
      }
    }
    else
    {
      atlas.Rows.push_back(row);
    }
    if (options.Progress)
    {
      *options.Progress << "[" << std::fixed << std::setprecision(1) << elapsed() << " s] "
                        << c.Group << " / " << c.Name << "\n"
                        << std::flush;
    }
  }

  // The mappers need a display (xvfb-run in the tests).
  const char* display = std::getenv("DISPLAY");
  const bool mappers = options.Mappers && display && *display;
  if (mappers)
  {
    atlas.MapperColumns = FrontEnds();
  }
  else
  {
    atlas.MapperNote = options.Mappers
      ? "not run: no X display (DISPLAY is unset; run under xvfb-run)"
      : "not run: disabled";
  }
  for (const MeshCase& m : MeshCases())
  {
    std::vector<Outcome> outcomes(ni), twins(ni);
    outcomes[refIndex] = RunMesh(m, m.Data, atlas.Columns[refIndex], options.TimeoutSeconds);
    Row row{ "Meshes (vtkPiecewiseRayCastImageFilter)", m.Name, m.Defined, {} };
    for (size_t k = 0; k < ni; ++k)
    {
      if (k != refIndex)
      {
        outcomes[k] = RunMesh(m, m.Data, atlas.Columns[k], options.TimeoutSeconds);
      }
      if (m.Twin && !atlas.Columns[k].Vtk)
      {
        twins[k] = RunMesh(m, m.Twin, atlas.Columns[k], options.TimeoutSeconds);
      }
    }
    for (size_t k = 0; k < ni; ++k)
    {
      Cell cell = EvaluateMesh(m, atlas.Columns[k], outcomes[k], outcomes[refIndex],
        m.Twin && !atlas.Columns[k].Vtk ? &twins[k] : nullptr);
      row.Cells.push_back(cell.Text);
      atlas.Failures.insert(atlas.Failures.end(), cell.Failures.begin(), cell.Failures.end());
      NoteMessage(atlas, atlas.Columns[k].Name, outcomes[k].FirstMessage);
    }
    atlas.Rows.push_back(row);

    // The same case through the mappers, against the filter's reference.
    // A 16-pixel render takes well under a second: a longer one is a hang.
    Row mapperRow{ "Meshes (VTK's mappers)", m.Name, m.Defined, {} };
    const int mapperTimeout = std::min(options.TimeoutSeconds, 10);
    const size_t nf = atlas.MapperColumns.size();
    std::vector<Outcome> runs(nf);
    for (size_t k = 0; k < nf; ++k)
    {
      runs[k] = RunMapper(m, m.Data, atlas.MapperColumns[k], mapperTimeout);
    }
    for (size_t k = 0; k < nf; ++k)
    {
      const FrontEnd& fe = atlas.MapperColumns[k];
      Outcome twin;
      const bool withTwin = m.Twin && fe.Kind == RAY_CAST_PIECEWISE && !fe.VtkIntegrator;
      if (withTwin)
      {
        twin = RunMapper(m, m.Twin, fe, mapperTimeout);
      }
      const Outcome* withVtk = nullptr;
      for (size_t v = 0; v < nf; ++v)
      {
        const FrontEnd& other = atlas.MapperColumns[v];
        withVtk = other.Kind == fe.Kind && other.VtkIntegrator ? &runs[v] : withVtk;
      }
      Cell cell = EvaluateMapper(m, fe, runs[k], outcomes[refIndex], withTwin ? &twin : nullptr,
        fe.VtkIntegrator ? nullptr : withVtk);
      mapperRow.Cells.push_back(cell.Text);
      atlas.Failures.insert(atlas.Failures.end(), cell.Failures.begin(), cell.Failures.end());
      NoteMessage(atlas, fe.Name, runs[k].FirstMessage);
    }
    if (mappers)
    {
      atlas.MapperRows.push_back(mapperRow);
    }
    if (options.Progress)
    {
      *options.Progress << "[" << std::fixed << std::setprecision(1) << elapsed() << " s] mesh / "
                        << m.Name << "\n"
                        << std::flush;
    }
  }
  atlas.Seconds = elapsed();
  return atlas;
}

std::string Printable(std::string s)
{
  for (const char* bad : { "ERROR", "ERR|" })
  {
    for (size_t p = s.find(bad); p != std::string::npos; p = s.find(bad, p + 1))
    {
      s[p + 1] = 'r';
      s[p + 2] = 'r';
    }
  }
  return s;
}
} // namespace PiecewiseAtlas
