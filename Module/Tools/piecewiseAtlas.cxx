// piecewise-atlas: the stability atlas of every ray integrator.
//
// Runs the sweep of the PiecewiseToolsAtlas library (PiecewiseAtlas.h, the one
// TestPiecewiseStabilityAtlas asserts) with the chart's optical-depth sweeps
// sampled more finely, and writes
//   DIR/stability.md         regime x integrator table (max relative error or
//                            the failure), findings, messages seen
//   DIR/stability-chart.png  relative error of alpha and colour against tau*l,
//                            per integrator, log-log, Piecewise beside VTK
// Documentation/stability.md and Documentation/images/stability-chart.png are
// this tool's output (the regeneration command is at the top of the file).
//
// The chart is drawn with VTK Charts in an offscreen render window (under
// xvfb-run where there is no display). Exit codes: 0 success (also when some
// Piecewise expectation failed: the atlas reports it), 2 usage error, 1 when
// the output cannot be written.
#include "PiecewiseAtlas.h"
#include "PiecewiseChartFile.h"

#include "vtkAxis.h"
#include "vtkChart.h"
#include "vtkChartLegend.h"
#include "vtkChartMatrix.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkFloatArray.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkVector.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
const char* const Program = "piecewise-atlas";
const double Floor = 1e-17;   // exact zeros are drawn here
const double Ceiling = 1e9;   // NaN, infinite and crashed results are drawn here

void Usage(std::ostream& os)
{
  os << "usage: " << Program
     << " --output DIR [--chart-link PATH] [--points-per-decade N] [--command TEXT]\n"
        "  --output DIR            directory for stability.md and stability-chart.png\n"
        "  --chart-link PATH       how stability.md links the chart (default "
        "stability-chart.png)\n"
        "  --points-per-decade N   samples of the chart's tau*l sweeps (default 4)\n"
        "  --command TEXT          the regeneration command quoted at the top of stability.md\n";
}

std::string Escape(const std::string& s)
{
  std::string out;
  for (char c : s)
  {
    if (c == '|')
    {
      out += "\\|";
    }
    else
    {
      out += c;
    }
  }
  return out;
}

//------------------------------------------------------------------------------
bool WriteChart(const std::string& file, const PiecewiseAtlas::Atlas& atlas, std::string& note)
{
  vtkNew<vtkContextView> view;
  PiecewiseTools::SetUpChartView(view, 1500, 1900);
  vtkNew<vtkChartMatrix> matrix;
  view->GetScene()->AddItem(matrix);
  matrix->SetSize(vtkVector2i(2, 4));
  matrix->SetGutter(vtkVector2f(70.0f, 80.0f));
  matrix->SetBorders(80, 60, 30, 50);

  const unsigned char palette[7][3] = { { 31, 100, 180 }, { 230, 120, 20 }, { 40, 150, 60 },
    { 200, 40, 40 }, { 140, 90, 190 }, { 120, 80, 60 }, { 220, 100, 180 } };
  // Rows from the top: alpha equal ends, colour equal ends, alpha 2:1, colour 2:1.
  const char* quantity[2] = { "alpha", "colour" };
  const char* sweep[2] = { "equal ends (tau_f = tau_b, L 1 -> 0)", "2:1 (tau_f = 2 tau_b, L 0 -> 1)" };
  std::vector<std::string> failedNames;
  for (int which = 0; which < 2; ++which)
  {
    for (int q = 0; q < 2; ++q)
    {
      const int row = 3 - (2 * which + q);
      for (int family = 0; family < 2; ++family)
      {
        auto* chart = vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(family, row)));
        if (!chart)
        {
          continue;
        }
        std::ostringstream title;
        title << (family ? "VTK" : "Piecewise") << ": relative error of " << quantity[q] << ", "
              << sweep[which];
        chart->SetTitle(title.str());
        chart->GetTitleProperties()->SetFontSize(15);
        chart->GetTitleProperties()->SetBold(true);
        int color = 0;
        for (const PiecewiseAtlas::Series& s : atlas.Chart[which])
        {
          if (s.Vtk != (family == 1))
          {
            continue;
          }
          vtkNew<vtkTable> table;
          vtkNew<vtkFloatArray> x, y;
          x->SetName("tau l");
          y->SetName(s.Name.c_str());
          table->AddColumn(x);
          table->AddColumn(y);
          table->SetNumberOfRows(static_cast<vtkIdType>(s.X.size()));
          for (size_t i = 0; i < s.X.size(); ++i)
          {
            double e = q == 0 ? s.AlphaError[i] : s.ColorError[i];
            if (s.Failed[i] || !std::isfinite(e))
            {
              e = Ceiling;
              if (std::find(failedNames.begin(), failedNames.end(), s.Name) == failedNames.end())
              {
                failedNames.push_back(s.Name);
              }
            }
            e = std::min(Ceiling, std::max(Floor, e));
            table->SetValue(static_cast<vtkIdType>(i), 0, vtkVariant(float(s.X[i])));
            table->SetValue(static_cast<vtkIdType>(i), 1, vtkVariant(float(e)));
          }
          vtkPlot* line = chart->AddPlot(vtkChart::LINE);
          line->SetInputData(table, 0, 1);
          const unsigned char* c = palette[color % 7];
          line->SetColor(c[0], c[1], c[2], 255);
          line->SetWidth(2.5f);
          line->SetLabel(s.Name);
          ++color;
        }
        chart->SetShowLegend(true);
        chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
        chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
        chart->GetLegend()->GetLabelProperties()->SetFontSize(12);
        vtkAxis* xAxis = chart->GetAxis(vtkAxis::BOTTOM);
        vtkAxis* yAxis = chart->GetAxis(vtkAxis::LEFT);
        xAxis->SetTitle("tau_f * l, front optical depth (log)");
        yAxis->SetTitle("relative error (log; 0 at 1e-17, NaN/crash at 1e9)");
        for (vtkAxis* axis : { xAxis, yAxis })
        {
          axis->GetTitleProperties()->SetFontSize(12);
          axis->GetLabelProperties()->SetFontSize(11);
          axis->SetLogScale(true);
          axis->SetBehavior(vtkAxis::FIXED);
        }
        xAxis->SetUnscaledRange(1e-12, 1e6);
        yAxis->SetUnscaledRange(Floor / 2, Ceiling * 2);
      }
    }
  }
  if (!failedNames.empty())
  {
    note = "drawn at 1e9 (NaN, infinite or crashed) somewhere:";
    for (const std::string& n : failedNames)
    {
      note += " " + n;
    }
  }
  return PiecewiseTools::WriteWindowPNG(view->GetRenderWindow(), file);
}

//------------------------------------------------------------------------------
/// One bullet of the findings: the regimes whose cell in column k names one
/// of the kinds of failure.
void WriteFailureKinds(std::ostream& md, const std::string& name,
  const std::vector<PiecewiseAtlas::Row>& rows, size_t k, std::initializer_list<const char*> names,
  const char* none)
{
  std::map<std::string, std::vector<std::string>> kinds;
  for (const PiecewiseAtlas::Row& row : rows)
  {
    const std::string& cell = row.Cells[k];
    for (const char* kind : names)
    {
      if (cell.find(kind) != std::string::npos)
      {
        kinds[kind].push_back(row.Name);
      }
    }
    if (cell.find("transparent (reference is not)") != std::string::npos)
    {
      kinds["transparent where the reference is not"].push_back(row.Name);
    }
  }
  md << "- **" << name << "**:";
  if (kinds.empty())
  {
    md << " " << none << ".\n";
    return;
  }
  md << "\n";
  for (const auto& kv : kinds)
  {
    md << "  - " << kv.first << " (" << kv.second.size() << "): ";
    for (size_t i = 0; i < kv.second.size(); ++i)
    {
      md << (i ? "; " : "") << kv.second[i];
    }
    md << "\n";
  }
}

//------------------------------------------------------------------------------
bool WriteMarkdown(const std::string& file, const PiecewiseAtlas::Atlas& atlas,
  const std::string& command, const std::string& chartLink, const std::string& chartNote,
  int perDecade)
{
  std::ofstream md(file);
  md << "# Stability atlas: where each integrator fails\n\n"
     << "Generated by `piecewise-atlas` (Module/Tools/piecewiseAtlas.cxx); do not edit by hand. "
        "Regenerate with:\n\n```sh\n"
     << command << "\n```\n\n";
  md << "Every ray integrator meets every regime below: the seven Piecewise integrators "
        "(`vtkPiecewise…Integrator`; Quadrature with 4 midpoint samples, Adaptive with "
        "tolerance 1/1024) and VTK 9.1's four (`vtkUnstructuredGrid…`). The same sweep "
        "(the PiecewiseToolsAtlas library, Module/Tools/PiecewiseAtlas*.cxx) is "
        "`TestPiecewiseStabilityAtlas`, which "
        "**asserts** the Piecewise outcomes and only reports VTK's. Ground truth is "
        "`vtkPiecewiseReferenceIntegrator` (adaptive Gauss–Legendre in long double).\n\n"
     << "- **Per-segment regimes** call `Initialize()` once with every scalar tuple the "
        "regime uses (as a mapper passes the data set's scalars) and `Integrate()` once per "
        "ray (`vtkDoubleArray` lengths, near/far scalars in the regime's type); the volume "
        "has a mapper on a 6-tetrahedron cube, since VTK's pre-integration reads its bounds.\n"
     << "- **Mesh regimes** render a small image (7² to 16² pixels) with "
        "`vtkPiecewiseRayCastImageFilter`; VTK's integrators get a forwarding wrapper whose "
        "volume has a mapper on the mesh (the filter's own volume has none, and "
        "`vtkUnstructuredGridPreIntegration` dereferences it); and again through VTK's "
        "ray-cast mapper (with `vtkPiecewiseRayCastFunction` and with VTK's Bunyk function) "
        "and ZSweep, with Piecewise's and VTK's Linear integrators (the last table).\n"
     << "- Every (regime, integrator) runs in a forked child process; a crash is recorded "
        "with the ray it happened on and the child restarted after it, so one crash does not "
        "hide the rest of the regime.\n\n"
     << "**Cells**: the largest relative error over the regime's rays (or pixels): alpha "
        "|x_α − r_α|/r_α and, per colour channel, |x_c − r_c|/r_c (a channel whose reference "
        "is 0 relative to r_α; absolute values where the reference is transparent); then "
        "what went wrong: `NaN`, `inf`, `negative (lowest value)`, `alpha>1`, "
        "`crash SIGSEGV k/n` (k of the n rays crashed; \"in Initialize\": before any ray), "
        "`timeout`, and the error/warning events the integrator raised over the regime "
        "(`+ 1 error`), `printed message` when something was printed instead of raised. "
        "`transparent` means every ray came back (0, 0, 0, 0). **FAIL** marks a Piecewise "
        "cell whose asserted outcome did not hold (listed under Findings). Relative colour "
        "errors far above 1 for Homogeneous, Quadrature4 or VTK's integrators on thick "
        "segments come from channels whose reference is tiny (light from the back of an "
        "opaque piece): per channel, not per pixel, and still within Homogeneous's absolute "
        "bound (t/12)·α·|ΔL|.\n\n"
     << "**Asserted for Piecewise** (Documentation/integrators.md, optical-model.md, "
        "adaptive.md): never NaN, inf, negative colour, alpha outside [0, 1] or a crash; the "
        "error and warning events the documentation defines; the defined answer of the "
        "\"defined\" column (compared with the same integrator on an equivalent input); and "
        "against the reference:\n\n"
     << "| integrator | asserted bound against the reference |\n|---|---|\n";
  for (const PiecewiseAtlas::Integrator& c : atlas.Columns)
  {
    if (!c.Vtk)
    {
      std::string b;
      switch (c.Bound)
      {
        case PiecewiseAtlas::EXACT:
          b = "relative 1e-6 in alpha and every channel";
          break;
        case PiecewiseAtlas::HOMOGENEOUS:
          b = "alpha relative 1e-6; colour Σᵢ Tᵢ (tᵢ/12) αᵢ |ΔLᵢ| over the pieces "
              "(single-component regimes with an analytic transfer function; exact for "
              "constant pieces), else sanity only";
          break;
        case PiecewiseAtlas::PARTIAL:
          b = "alpha relative 1e-6; colour 1e-4 · α · L_max";
          break;
        case PiecewiseAtlas::ADAPTIVE:
          b = "absolute 1/1024 in every channel";
          break;
        case PiecewiseAtlas::SANE:
          b = "sanity only; the error is reported";
          break;
        default:
          b = "ground truth (its defined answers are asserted)";
      }
      md << "| " << c.Name << " | " << b << " |\n";
    }
  }
  md << "\n";

  // Findings.
  md << "## Findings\n\n### Piecewise expectations that did not hold\n\n";
  if (atlas.Failures.empty())
  {
    md << "None: every asserted outcome held.\n\n";
  }
  else
  {
    for (const std::string& f : atlas.Failures)
    {
      md << "- " << f << "\n";
    }
    md << "\n";
  }
  md << "### VTK's integrators: regimes with a failure\n\n";
  const size_t ni = atlas.Columns.size();
  for (size_t k = 0; k < ni; ++k)
  {
    if (atlas.Columns[k].Vtk)
    {
      WriteFailureKinds(md, atlas.Columns[k].Name, atlas.Rows, k,
        { "crash", "NaN", "inf", "negative", "alpha>1", "timeout" },
        "no crash, NaN, negative or out-of-range alpha");
    }
  }
  md << "\n";

  // The front ends, from the mapper table.
  md << "### VTK's mappers: regimes with a failure of the front end\n\n";
  for (size_t k = 0; k < atlas.MapperColumns.size(); ++k)
  {
    WriteFailureKinds(md, atlas.MapperColumns[k].Name, atlas.MapperRows, k,
      { "crash", "timeout", "NaN", "negative", "warning", "printed message" }, "none");
  }
  if (atlas.MapperColumns.empty())
  {
    md << "Not in this run: " << atlas.MapperNote << ".\n";
  }
  md << "\n";

  // The table, one per group.
  md << "## The table\n";
  std::string group;
  for (const PiecewiseAtlas::Row& row : atlas.Rows)
  {
    if (row.Group != group)
    {
      group = row.Group;
      md << "\n### " << group << "\n\n| regime | defined answer / assertion |";
      for (const PiecewiseAtlas::Integrator& c : atlas.Columns)
      {
        md << " " << c.Name << " |";
      }
      md << "\n|---|---|";
      for (size_t k = 0; k < ni; ++k)
      {
        md << "---|";
      }
      md << "\n";
    }
    md << "| " << Escape(row.Name) << " | " << Escape(row.Defined) << " |";
    for (const std::string& cell : row.Cells)
    {
      md << " " << Escape(cell) << " |";
    }
    md << "\n";
  }

  // The mesh regimes through VTK's mappers.
  md << "\n### Meshes through VTK's mappers\n\n"
     << "The mesh regimes again, rendered by `vtkUnstructuredGridVolumeRayCastMapper` "
        "(with `vtkPiecewiseRayCastFunction` or VTK's default Bunyk function) and by "
        "`vtkUnstructuredGridVolumeZSweepMapper`, in an off-screen window of the same "
        "size. Each front end gets the camera that makes its rays the filter's: the filter "
        "casts pixel i of a W-pixel image at (i+½)/W of the viewport; "
        "`vtkPiecewiseRayCastFunction` casts where the mapper displays texel i, i/(W−1), "
        "and ZSweep rasterises there too (camera narrowed by (W−1)/W); VTK's Bunyk function "
        "casts at i/W, half a pixel from where its texel is shown (window centre moved by "
        "half a pixel). The mapper's own image is read (8-bit for the ray-cast mapper, "
        "ZSweep's float image), not the window. **Cells**: the largest and the mean "
        "absolute difference over pixels and channels to the filter's reference image, in "
        "1/255, then the failures as above (`mapper error`: error events of the mapper). "
        "With Piecewise's Linear integrator (exact, so any difference is the front end's) "
        "every front end **asserts** no integrator error, finite non-negative pixels with "
        "alpha in [0, 1], transparency where the answer is transparent, and mapper errors "
        "exactly where VTK's mapper refuses the input (no cells, no scalars). With the "
        "Piecewise ray-cast function also no crash, no warning, no printed message, every "
        "pixel within 1/255 (the rounding to 8 bits) of the reference and of the analytic "
        "chord, and the twin mesh's image identical. In VTK's front ends the integrator may "
        "warn only of the NaN scalars the front end hands it (its defined answer: those "
        "segments are transparent); their own printed messages and differences are "
        "reported, and a crash or hang counts against Piecewise only if the same front end "
        "survives the case with VTK's Linear integrator. VTK's Linear integrator is "
        "reported.\n\n";
  if (atlas.MapperColumns.empty())
  {
    md << "Not in this run: " << atlas.MapperNote << ".\n";
  }
  else
  {
    md << "| regime |";
    for (const PiecewiseAtlas::FrontEnd& fe : atlas.MapperColumns)
    {
      md << " " << fe.Name << " |";
    }
    md << "\n|---|";
    for (size_t k = 0; k < atlas.MapperColumns.size(); ++k)
    {
      md << "---|";
    }
    md << "\n";
    for (const PiecewiseAtlas::Row& row : atlas.MapperRows)
    {
      md << "| " << Escape(row.Name) << " |";
      for (const std::string& cell : row.Cells)
      {
        md << " " << Escape(cell) << " |";
      }
      md << "\n";
    }
  }

  md << "\n## Error against optical depth\n\n![relative error of alpha and colour against "
        "τℓ, per integrator]("
     << chartLink
     << ")\n\n"
        "One segment on a linear transfer function (colour R 0↔1, G 1↔0, B ½), front "
        "optical depth τ_f ℓ from 1e-12 to 1e6 ("
     << perDecade
     << " samples per decade), for equal ends and a 2:1 ratio; relative error of alpha and "
        "of colour (largest channel, each relative to its own reference value) against the "
        "reference integrator. Log-log; an error of exactly 0 is drawn at 1e-17 and NaN, "
        "infinite or crashed results at 1e9.";
  if (!chartNote.empty())
  {
    md << " In this run, " << chartNote << ".";
  }
  md << "\n\n## Messages the integrators raised\n\n";
  if (atlas.Messages.empty())
  {
    md << "None.\n";
  }
  // "integrator: message" lines, grouped by message.
  std::vector<std::pair<std::string, std::string>> byMessage;
  for (const std::string& m : atlas.Messages)
  {
    const size_t colon = m.find(": ");
    const std::string who = m.substr(0, colon), what = m.substr(colon + 2);
    auto it = std::find_if(byMessage.begin(), byMessage.end(),
      [&](const std::pair<std::string, std::string>& p) { return p.first == what; });
    if (it == byMessage.end())
    {
      byMessage.emplace_back(what, who);
    }
    else
    {
      it->second += ", " + who;
    }
  }
  for (const auto& m : byMessage)
  {
    md << "- \"" << Escape(m.first) << "\" (" << m.second << ")\n";
  }
  md << "\nThe sweep took " << std::fixed << std::setprecision(1) << atlas.Seconds << " s.\n";
  md.close();
  return md.good();
}
} // namespace

//------------------------------------------------------------------------------
int main(int argc, char* argv[])
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  std::string output, chartLink = "stability-chart.png";
  std::string command;
  int perDecade = 4;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      Usage(std::cout);
      return 0;
    }
    if (i + 1 >= argc)
    {
      std::cerr << Program << ": " << arg << (arg.compare(0, 2, "--") ? ": unknown argument" : " needs a value") << "\n";
      Usage(std::cerr);
      return 2;
    }
    const std::string value = argv[++i];
    if (arg == "--output")
    {
      output = value;
    }
    else if (arg == "--chart-link")
    {
      chartLink = value;
    }
    else if (arg == "--command")
    {
      command = value;
    }
    else if (arg == "--points-per-decade")
    {
      char* end = nullptr;
      const long v = std::strtol(value.c_str(), &end, 10);
      if (!end || *end || v < 1 || v > 64)
      {
        std::cerr << Program << ": --points-per-decade: expected 1 to 64, got '" << value << "'\n";
        return 2;
      }
      perDecade = static_cast<int>(v);
    }
    else
    {
      std::cerr << Program << ": unknown argument '" << arg << "'\n";
      Usage(std::cerr);
      return 2;
    }
  }
  if (output.empty())
  {
    std::cerr << Program << ": --output DIR is required\n";
    Usage(std::cerr);
    return 2;
  }
  if (command.empty())
  {
    // How Documentation/stability.md is made, from the source tree's root.
    command = "cmake --build build --target piecewise-atlas && \\\n"
              "  xvfb-run -a ./build/bin/piecewise-atlas --output build/atlas "
              "--chart-link images/stability-chart.png && \\\n"
              "  cp build/atlas/stability.md Documentation/ && \\\n"
              "  mkdir -p Documentation/images && cp build/atlas/stability-chart.png "
              "Documentation/images/";
  }
  if (mkdir(output.c_str(), 0755) != 0 && errno != EEXIST)
  {
    std::cerr << Program << ": cannot create '" << output << "': " << std::strerror(errno) << "\n";
    return 1;
  }

  PiecewiseAtlas::Options options;
  options.ChartPointsPerDecade = perDecade;
  options.Progress = &std::cerr;
  const PiecewiseAtlas::Atlas atlas = PiecewiseAtlas::Run(options);

  std::string chartNote;
  const std::string chartFile = output + "/stability-chart.png";
  const bool chartOk = WriteChart(chartFile, atlas, chartNote);
  const std::string mdFile = output + "/stability.md";
  const bool mdOk = WriteMarkdown(mdFile, atlas, command, chartLink, chartNote, perDecade);
  std::cout << atlas.Rows.size() << " regimes x " << atlas.Columns.size() << " integrators in "
            << std::fixed << std::setprecision(1) << atlas.Seconds << " s; "
            << atlas.Failures.size() << " Piecewise expectation(s) not met\n";
  for (const std::string& f : atlas.Failures)
  {
    std::cout << "  " << f << "\n";
  }
  std::cout << "Wrote " << mdFile << (mdOk ? "" : " (FAILED)") << "\n      " << chartFile
            << (chartOk ? "" : " (FAILED)") << "\n";
  return chartOk && mdOk ? 0 : 1;
}
