// The atlas's checks on the mesh regimes: the analytic answer (the chord
// of a pixel's ray through boxes of constant opacity: PixelRay and Chord,
// in PiecewiseAtlasMeshRegimes.cxx), the failures every asserted mesh
// outcome is checked for, and the cells of the two mesh tables: through
// vtkPiecewiseRayCastImageFilter (EvaluateMesh) and through VTK's mappers
// (EvaluateMapper).
#include "PiecewiseAtlasChecks.h"
#include "PiecewiseConstantScene.h"

#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace PiecewiseAtlas
{
namespace
{
/// alpha = 1 - exp(-Tau * chord) of pixel p's ray through the case's boxes.
double AnalyticAlpha(const MeshCase& m, int p, double& chord)
{
  double o3[3], d3[3];
  PiecewiseScene::PixelRay(m.Position, m.Focal, m.Up, m.Parallel, m.Parallel ? m.Scale : m.Angle, m.Size, m.Size,
    p % m.Size, p / m.Size, o3, d3);
  chord = 0.0;
  for (const Box& b : m.Boxes)
  {
    chord += PiecewiseScene::Chord(o3, d3, b.Lo, b.Hi);
  }
  return -std::expm1(-m.Tau * chord);
}

/// Pixels that broke one expectation: how many, and the first.
struct Tally
{
  int Count = 0;
  std::string First;
  void Add(const std::string& what)
  {
    if (!this->Count++)
    {
      this->First = what;
    }
  }
  void Report(
    std::vector<std::string>& fail, const std::string& where, const std::string& what) const
  {
    if (this->Count)
    {
      fail.push_back(where + ": " + std::to_string(this->Count) + " " + what +
        (this->First.empty() ? "" : "; first " + this->First));
    }
  }
};

/// "pixel (i, j)" of pixel index p (rows of m.Size pixels).
std::string PixelName(const MeshCase& m, int p)
{
  return "pixel (" + std::to_string(p % m.Size) + ", " + std::to_string(p / m.Size) + ")";
}

/// On a case of boxes: pixel p's alpha against the analytic 1 - e^(-tau
/// chord), into `bad` when scale * |alpha - expected| > relative * expected
/// + absolute.
void CheckChord(const MeshCase& m, int p, float alpha, double scale, double relative,
  double absolute, Tally& bad)
{
  if (m.Boxes.empty())
  {
    return;
  }
  double chord;
  const double expected = AnalyticAlpha(m, p, chord);
  const double tol = relative * expected + absolute;
  if (!(scale * std::abs(double(alpha) - expected) <= tol))
  {
    std::ostringstream os;
    os << PixelName(m, p) << ": alpha " << alpha << ", expected " << expected << " (chord "
       << chord << ")";
    bad.Add(os.str());
  }
}

/// The failures every asserted outcome is checked for: a crash (unless
/// excused), insane pixels, printed messages (unless excused) and the
/// integrator's errors and warnings (warnings unless excused).
void CommonFailures(const std::string& where, const Outcome& o, const Flags& f,
  bool crashExcused, bool printExcused, bool warningExcused, std::vector<std::string>& fail)
{
  if (o.CrashSignal && !crashExcused)
  {
    fail.push_back(where + ": crash " + SignalName(o.CrashSignal));
  }
  if (f.Any())
  {
    fail.push_back(where + ": non-finite, negative or alpha > 1 pixels");
  }
  if (o.Stray && !printExcused)
  {
    fail.push_back(where + ": a message was printed: " + o.FirstMessage);
  }
  if (o.Errors || (o.Warnings && !warningExcused))
  {
    fail.push_back(where + ": integrator reported " + std::to_string(o.Errors) + " errors, " +
      std::to_string(o.Warnings) + " warnings (" + o.FirstMessage + ")");
  }
}

/// Largest absolute difference over the channels, in 1/255 (NaN if any is).
double Absolute255(const std::array<float, 4>& a, const std::array<float, 4>& b)
{
  double d = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    const double e = std::abs(double(a[c]) - double(b[c]));
    d = MaxOrNaN(d, e);
  }
  return 255.0 * d;
}
} // namespace

/// One cell of the filter's mesh table: the largest relative error against
/// the reference (Relative). Asserted for a Piecewise integrator: no crash,
/// sane pixels, no printed message, no integrator error or warning, exactly
/// the filter errors the regime defines, a transparent image where defined,
/// CheckBound against the reference (constant pieces make every kernel
/// exact, Homogeneous included), the twin mesh's image within 1e-6 (the same
/// integrator on an equivalent mesh: rounding only), and on boxes of
/// constant opacity alpha = 1 - e^(-tau chord) within 1e-5 relative + 1e-7
/// (every kernel's alpha is exact; what is left is float compositing over
/// the ray's segments), or within its tolerance 1/1024 for Adaptive.
Cell EvaluateMesh(const MeshCase& m, const Integrator& info, const Outcome& o,
  const Outcome& ref, const Outcome* twin)
{
  Seen seen;
  const int n = m.Size * m.Size;
  Tally outside, twinDiff, analyticBad;
  for (int p = 0; p < n; ++p)
  {
    if (o.Status[p] != 0)
    {
      continue;
    }
    const auto& x = o.Colors[p];
    seen.Add(x, ref.Colors[p]);
    if (ref.Status[p] == 0)
    {
      const RayError e = Relative(x, ref.Colors[p]);
      seen.Compare(std::max(e.Alpha, e.Color));
    }
    if (info.Vtk)
    {
      continue;
    }
    if (m.ExpectZero && !IsZero(x))
    {
      outside.Add(PixelName(m, p) + " is not transparent");
    }
    const BoundKind kind =
      (info.Bound == HOMOGENEOUS && m.ConstantPieces) ? EXACT : info.Bound;
    const std::string why = CheckBound(kind, x, ref.Colors[p], nullptr, ref.Colors[p][3], m.Lmax,
      m.ConstantPieces);
    if (!why.empty())
    {
      outside.Add(PixelName(m, p) + ": " + why);
    }
    if (twin && twin->Status[p] == 0 && !Close(x, twin->Colors[p], 1e-6))
    {
      twinDiff.Add(PixelName(m, p));
    }
    if (info.Bound == ADAPTIVE)
    {
      CheckChord(m, p, x[3], 1.0, 0.0, 1.0 / 1024, analyticBad);
    }
    else
    {
      CheckChord(m, p, x[3], 1.0, 1e-5, 1e-7, analyticBad);
    }
  }
  Cell cell = DescribedCell(info, o, seen, true, n);
  if (info.Vtk)
  {
    return cell;
  }
  const std::string where = "mesh / " + m.Name + " / " + info.Name;
  std::vector<std::string>& fail = cell.Failures;
  CommonFailures(where, o, seen.F, false, false, false, fail);
  if (o.FilterErrors != m.ExpectFilterErrors)
  {
    fail.push_back(where + ": " + std::to_string(o.FilterErrors) + " filter errors, expected " +
      std::to_string(m.ExpectFilterErrors));
  }
  outside.Report(fail, where, "pixels outside the bound or not zero");
  twinDiff.Report(fail, where, "pixels differ from the defined answer (" + m.TwinText + ")");
  analyticBad.Report(fail, where, "pixels with alpha off the analytic chord");
  MarkFailed(cell);
  return cell;
}

/// One cell of the mapper table. Asserted for the Piecewise integrator in
/// every front end: no error from the integrator, finite non-negative pixels
/// with alpha in [0, 1], a transparent image where the answer is
/// transparent, and mapper errors exactly where VTK's mapper refuses the
/// input (no scalars, no cells). With the Piecewise front end besides: no
/// crash, no warning, no printed message, every pixel within 1/255 (the
/// 8-bit image's rounding) of the reference and of the analytic chord, and
/// the twin mesh's image identical. In VTK's front ends (their traversal is
/// theirs) the integrator may warn only of the NaN scalars the front end hands
/// it (the defined answer: those segments are transparent), their printed
/// messages and errors are reported, and a crash counts against Piecewise
/// only when the same front end survives the case with VTK's integrator
/// (withVtkIntegrator). VTK's integrator is only reported.
Cell EvaluateMapper(const MeshCase& m, const FrontEnd& fe, const Outcome& o,
  const Outcome& ref, const Outcome* twin, const Outcome* withVtkIntegrator)
{
  Seen seen;
  double sum = 0.0;
  Tally beyond, analyticBad, twinDiff, notZero;
  const int n = m.Size * m.Size;
  const bool exact = fe.Kind == RAY_CAST_PIECEWISE && !fe.VtkIntegrator;
  const double bound = 1.0 + 1e-3; // in 1/255: the rounding to 8 bits, with float slack
  for (int p = 0; p < n; ++p)
  {
    if (o.Status[p] != 0)
    {
      continue;
    }
    const auto& x = o.Colors[p];
    seen.Add(x, ref.Colors[p]);
    if (m.ExpectZero && !IsZero(x))
    {
      notZero.Add(PixelName(m, p));
    }
    if (ref.Status[p] != 0)
    {
      continue;
    }
    const double e = Absolute255(x, ref.Colors[p]);
    seen.Compare(e);
    sum += e;
    if (!exact)
    {
      continue;
    }
    if (!(e <= bound))
    {
      beyond.Add(PixelName(m, p) + ": " + std::to_string(e) + "/255 from the reference");
    }
    if (twin && twin->Status[p] == 0 && Absolute255(x, twin->Colors[p]) != 0.0)
    {
      twinDiff.Add(PixelName(m, p));
    }
    CheckChord(m, p, x[3], 255.0, 0.0, bound, analyticBad);
  }
  Cell cell;
  cell.MaxError = seen.Worst;
  {
    Outcome shown = o;
    shown.FilterErrors = 0; // the mapper's errors are named below
    Seen flagsOnly = seen;
    flagsOnly.Compared = 0; // the error is written here, in 1/255
    std::string text = Describe(shown, flagsOnly, true, n);
    if (!(seen.AllZero && n > 0) && seen.Compared > 0)
    {
      std::ostringstream os;
      os << std::setprecision(2) << "max " << seen.Worst << ", mean " << sum / seen.Compared
         << " (/255)";
      text = (text == "-" || text.empty()) ? os.str() : os.str() + ", " + text;
    }
    if (o.FilterErrors)
    {
      text += " + " + std::to_string(o.FilterErrors) + " mapper error" +
        (o.FilterErrors == 1 ? "" : "s");
    }
    cell.Text = text;
  }
  if (fe.VtkIntegrator)
  {
    return cell;
  }
  const std::string where = "mapper / " + m.Name + " / " + fe.Name;
  std::vector<std::string>& fail = cell.Failures;
  const bool vtkFrontEnd = fe.Kind != RAY_CAST_PIECEWISE;
  const bool survivesWithVtk = withVtkIntegrator && !withVtkIntegrator->CrashSignal;
  const bool nanWarning = o.Errors == 0 && o.FirstMessage.find("NaN scalars") != std::string::npos;
  CommonFailures(where, o, seen.F, vtkFrontEnd && !survivesWithVtk, vtkFrontEnd,
    vtkFrontEnd && nanWarning, fail);
  const bool refused = m.ExpectFilterErrors > 0 || m.Data->GetNumberOfCells() == 0;
  if ((o.FilterErrors > 0) != refused && !(vtkFrontEnd && o.CrashSignal))
  {
    fail.push_back(where + ": " + std::to_string(o.FilterErrors) + " mapper errors, expected " +
      (refused ? "VTK's refusal" : "none"));
  }
  if (refused && !seen.AllZero)
  {
    notZero.Add("");
  }
  notZero.Report(fail, where, "pixels not transparent");
  beyond.Report(fail, where, "pixels beyond 1/255 of the reference");
  twinDiff.Report(fail, where, "pixels differ from the defined answer (" + m.TwinText + ")");
  analyticBad.Report(fail, where, "pixels with alpha off the analytic chord by more than 1/255");
  MarkFailed(cell);
  return cell;
}
} // namespace PiecewiseAtlas
