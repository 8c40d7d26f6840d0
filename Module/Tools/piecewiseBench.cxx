// piecewise-bench: speed against accuracy of every ray integrator.
//
// Renders one scene (the generated default, or a .vtk/.vtu/.ex2 dataset with
// a named point or cell array) into float images with
// vtkPiecewiseRayCastImageFilter, once per integrator, with the same camera,
// image size and transfer functions, and compares each image with the one of
// vtkPiecewiseReferenceIntegrator (always rendered, as ground truth). With
// --colormap LIST the whole run is repeated for each colour map of
// PiecewiseColorMaps.h (the scene's default transfer functions are "default").
// Writes
//   DIR/results.csv        one row per (colour map, integrator): time, error,
//                          validity, size of the transfer-function model
//   DIR/chart.png          relative RMS error against integration time, log-log
//   DIR/<name>.exr         the float RGBA image (vtkOpenEXRWriter)
//   DIR/<name>-error.exr   the per-pixel RMS (over RGBA) difference to the reference
// (with several maps <map>-<name>.exr and <map>-<name>-error.exr) and prints a
// summary table per map on stdout. Progress goes to stderr.
//
// Exit codes: 0 success, 2 usage error or unusable scene (missing or
// unreadable file, missing array, unknown colour map or unreadable preset
// file), 1 when the output cannot be written.
#include "vtkAxis.h"
#include "PiecewiseChartFile.h"
#include "PiecewiseColorMaps.h"
#include "PiecewiseRecorder.h"
#include "PiecewiseScene.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkCompositeDataIterator.h"
#include "vtkContext2D.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDataSetReader.h"
#include "vtkDoubleArray.h"
#include "vtkExodusIIReader.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenEXRWriter.h"
#include "vtkPen.h"
#include "vtkPiecewiseAdaptiveIntegrator.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseQuadratureIntegrator.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseReferenceIntegrator.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPiecewiseTransferFunction.h"
#include "vtkPlotPoints.h"
#include "vtkPointData.h"
#include "vtkPoints2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringOutputWindow.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkTransform2D.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkUnstructuredGridHomogeneousRayIntegrator.h"
#include "vtkUnstructuredGridLinearRayIntegrator.h"
#include "vtkUnstructuredGridPartialPreIntegration.h"
#include "vtkUnstructuredGridPreIntegration.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace
{
const char* const Program = "piecewise-bench";
const char* const ReferenceName = "PiecewiseReference";

//------------------------------------------------------------------------------
// The integrators, in the order of the default list.
struct Entry
{
  std::string Name;
  std::function<vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator>()> Make;
};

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

//------------------------------------------------------------------------------
void Usage(std::ostream& os)
{
  os << "usage: " << Program
     << " --output DIR [--size N] [--scene FILE --array NAME] [--integrators LIST]"
        " [--colormap LIST] [--repeats K]\n"
        "  --output DIR       directory for results.csv, chart.png and the EXR images\n"
        "  --size N           image of N x N pixels (default 256)\n"
        "  --scene FILE       a .vtk, .vtu or .ex2 dataset (default: the generated scene)\n"
        "  --array NAME       its point array (else cell array) to render; needs --scene\n"
        "  --integrators LIST comma-separated names (default: all); "
     << ReferenceName
     << " is always rendered\n"
        "  --colormap LIST    comma-separated colour maps, one whole run each, in order\n"
        "                     (default: default, the scene's own transfer functions)\n"
        "  --repeats K        timed renders per integrator, median reported (default 5)\n"
        "integrators:";
  for (const Entry& e : AllEntries())
  {
    os << " " << e.Name;
  }
  os << "\ncolour maps:";
  for (const std::string& name : PiecewiseColorMaps::Names())
  {
    os << " " << name;
  }
  os << ",\n  or FILE.json[:NAME]: preset NAME of a ParaView preset file (without :NAME, its"
        " first)\n";
}

int UsageError(const std::string& message)
{
  std::cerr << Program << ": " << message << "\n";
  Usage(std::cerr);
  return 2;
}

bool ParseInt(const char* text, int lo, int hi, int& value)
{
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (errno || end == text || *end || v < lo || v > hi)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

using PiecewiseScene::FirstLine;
using PiecewiseScene::Scene;

//------------------------------------------------------------------------------
// Progress bar on stderr.
class Progress
{
public:
  explicit Progress(int total)
    : Total(total)
  {
  }
  void Show(int done, const std::string& what)
  {
    const int width = 20;
    const int filled = this->Total ? done * width / this->Total : width;
    std::string line = "[" + std::string(filled, '#') + std::string(width - filled, '-') + "] " +
      std::to_string(done) + "/" + std::to_string(this->Total) + " " + what;
    const size_t length = line.size();
    if (line.size() < this->Last)
    {
      line += std::string(this->Last - line.size(), ' ');
    }
    this->Last = length;
    std::cerr << "\r" << line << std::flush;
  }
  void Finish() { std::cerr << "\n" << std::flush; }

private:
  int Total;
  size_t Last = 0;
};

//------------------------------------------------------------------------------
struct Result
{
  std::string Name;
  bool Vtk = false;
  double FrameMs = std::nan("");
  double IntegrateMs = std::nan(""); // replay of the recorded calls, one thread
  vtkIdType Segments = 0;
  vtkIdType ReplayedSegments = 0;
  double Rms = std::nan("");
  double Max = std::nan("");
  double Relative = std::nan("");
  bool Valid = false;
  std::string Note; // why it is invalid
  // The transfer-function model (component 0) of a Piecewise integrator: its
  // breakpoints and build time; -1 and NaN for VTK's integrators.
  int ModelBreakpoints = -1;
  double ModelBuildMs = std::nan("");
  std::vector<float> Image;
  double NsPerSegment() const
  {
    return this->Segments > 0 ? this->FrameMs * 1e6 / double(this->Segments) : std::nan("");
  }
  double IntegrateNsPerSegment() const
  {
    return this->ReplayedSegments > 0 ? this->IntegrateMs * 1e6 / double(this->ReplayedSegments)
                                      : std::nan("");
  }
};

// What a Piecewise integrator modelled after Initialize(): the breakpoints of
// the model of component 0 and its build time (the model is built once, at
// the warm-up render, and kept while the property is unchanged).
void ModelSize(vtkUnstructuredGridVolumeRayIntegrator* integrator, int& breakpoints, double& ms)
{
  breakpoints = -1;
  ms = std::nan("");
  auto* piecewise = vtkPiecewiseRayIntegrator::SafeDownCast(integrator);
  const vtkPiecewiseTransferFunction* model =
    piecewise && piecewise->IsValid() ? piecewise->GetTransferFunctionModel(0) : nullptr;
  if (model)
  {
    breakpoints = model->GetNumberOfBreakpoints();
    ms = 1e3 * model->GetBuildTime();
  }
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? std::nan("") : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

void Render(vtkPiecewiseRayCastImageFilter* filter, const Entry& entry, int repeats,
  PiecewiseTools::vtkCallRecorder* calls, vtkVolume* replayVolume, vtkDataArray* scalars,
  vtkStringOutputWindow* messages, Result& result)
{
  result.Name = entry.Name;
  result.Vtk = IsVtk(entry.Name);
  const size_t before = messages->GetOutput().size();
  try
  {
    // Kept to read its transfer-function model after the renders.
    const vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> integrator = entry.Make();
    filter->SetRayIntegrator(integrator);
    // Warm-up: builds the integrator's tables and the filter's tetrahedra.
    filter->Modified();
    filter->Update();
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r)
    {
      filter->Modified(); // force the filter to cast the rays again
      const auto t0 = std::chrono::steady_clock::now();
      filter->Update();
      times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    result.FrameMs = Median(times);
    result.Segments = filter->GetNumberOfSegments();
    ModelSize(integrator, result.ModelBreakpoints, result.ModelBuildMs);
    auto* rgba =
      vtkFloatArray::SafeDownCast(filter->GetOutput()->GetPointData()->GetArray("RGBA"));
    const int* size = filter->GetImageSize();
    const vtkIdType expected = vtkIdType(4) * size[0] * size[1];
    if (!rgba || rgba->GetNumberOfComponents() != 4 || rgba->GetNumberOfValues() != expected)
    {
      result.Note = "no RGBA image";
    }
    else
    {
      result.Image.assign(rgba->GetPointer(0), rgba->GetPointer(0) + expected);
    }
    // The integration alone: the recorded calls through a fresh instance.
    auto replayed = entry.Make();
    replayed->Initialize(replayVolume, scalars);
    result.IntegrateMs = calls->TimeReplay(replayed, repeats);
    result.ReplayedSegments = calls->NumberOfSegments();
  }
  catch (const std::exception& e)
  {
    result.Note = std::string("exception: ") + e.what();
  }
  catch (...)
  {
    result.Note = "unknown exception";
  }
  filter->SetRayIntegrator(nullptr);
  const std::string error = FirstLine(messages->GetOutput().substr(before));
  if (!error.empty() && result.Note.empty() &&
    messages->GetOutput().find("ERROR", before) != std::string::npos)
  {
    result.Note = "VTK error: " + error;
    result.Image.clear();
  }
}

// Errors against the reference; validity (no NaN, infinity or negative value).
void Compare(const std::vector<float>& reference, double referenceRms, Result& result)
{
  if (result.Image.empty() || result.Image.size() != reference.size())
  {
    result.Valid = false;
    if (result.Note.empty())
    {
      result.Note = "empty image";
    }
    return;
  }
  double sum = 0.0, worst = 0.0;
  size_t nonFinite = 0, negative = 0;
  float lowest = 0.0f;
  for (size_t i = 0; i < reference.size(); ++i)
  {
    const float v = result.Image[i];
    if (!std::isfinite(v))
    {
      ++nonFinite;
    }
    else if (v < 0.0f)
    {
      ++negative;
      lowest = std::min(lowest, v);
    }
    const double d = double(v) - double(reference[i]);
    sum += d * d;
    worst = std::isnan(d) ? d : std::max(worst, std::abs(d));
  }
  result.Rms = std::sqrt(sum / double(reference.size()));
  result.Max = worst;
  result.Relative = referenceRms > 0.0 ? result.Rms / referenceRms : std::nan("");
  result.Valid = nonFinite == 0 && negative == 0;
  if (!result.Valid)
  {
    std::ostringstream note;
    if (nonFinite)
    {
      note << nonFinite << " NaN or infinite values";
    }
    if (negative)
    {
      note << (nonFinite ? ", " : "") << negative << " negative values (lowest "
           << std::setprecision(3) << lowest << ")";
    }
    note << " among the RGBA values";
    result.Note = note.str();
  }
}

//------------------------------------------------------------------------------
// One colour map's run: the map, how its results are named, its results.
struct MapRun
{
  std::string Map;             // as given to --colormap
  std::string Label;           // short name, for the chart and the progress bar
  std::string Prefix;          // of its EXR files: "" with one map, else "<sanitized name>-"
  std::vector<Result> Results; // the reference first
  // The model of the PiecewiseLinear instance that recorded the calls: the
  // summary reports PiecewiseLinear's model even when it is not in the list.
  int LinearBreakpoints = -1;
  double LinearBuildMs = std::nan("");
};

// The map without a preset file's directory: NAME of FILE.json:NAME, the
// file's base name without ".json" for FILE.json (split as
// PiecewiseColorMaps::Apply splits it).
std::string ShortName(const std::string& map)
{
  const size_t dot = map.rfind(".json");
  if (dot == std::string::npos)
  {
    return map;
  }
  if (dot + 6 < map.size())
  {
    return map.substr(dot + 6);
  }
  const std::string path = map.substr(0, dot);
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A file-name part: characters other than [A-Za-z0-9_-] become '_'.
std::string Sanitize(const std::string& name)
{
  std::string s = name.empty() ? std::string("map") : name;
  for (char& c : s)
  {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
      c == '_' || c == '-';
    c = keep ? c : '_';
  }
  return s;
}

// A CSV field, quoted when needed: a preset's file name or NAME can hold
// quotes or spaces (not commas: --colormap splits at them).
std::string CsvField(const std::string& s)
{
  if (s.find_first_of(",\"\r\n") == std::string::npos)
  {
    return s;
  }
  std::string quoted = "\"";
  for (char c : s)
  {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + "\"";
}

//------------------------------------------------------------------------------
// EXR output.
bool WriteExr(const std::string& file, vtkImageData* image, const std::string& integrator,
  vtkCamera* camera)
{
  std::remove(file.c_str());
  vtkNew<vtkOpenEXRWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(image);
  writer->SetIntegratorName(integrator.c_str());
  writer->SetCamera(camera);
  writer->SetDataTypeToFloat();
  writer->Write();
  struct stat st;
  return stat(file.c_str(), &st) == 0 && st.st_size > 0;
}

vtkSmartPointer<vtkImageData> MakeImage(int size, const std::vector<float>& values,
  int components, const char* name)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(size, size, 1);
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(vtkIdType(size) * size);
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  image->GetPointData()->SetScalars(array);
  return image;
}

//------------------------------------------------------------------------------
// Chart. vtkChartXY has no per-point labels: this invisible plot draws one
// label per point, in screen space, placed greedily so that labels do not
// cover each other or the markers.
class vtkBenchLabelPlot : public vtkPlotPoints
{
public:
  static vtkBenchLabelPlot* New();
  vtkTypeMacro(vtkBenchLabelPlot, vtkPlotPoints);

  std::vector<std::string> Labels;
  std::vector<vtkColor3ub> Colors;

  bool Paint(vtkContext2D* painter) override
  {
    if (!this->Visible || !this->Points || this->Points->GetNumberOfPoints() == 0)
    {
      return false;
    }
    const vtkIdType n = this->Points->GetNumberOfPoints();
    std::vector<float> screen(2 * n);
    painter->GetTransform()->TransformPoints(
      static_cast<float*>(this->Points->GetVoidPointer(0)), screen.data(), static_cast<int>(n));
    // Plot area, in pixels, from the axes.
    float area[4] = { this->XAxis->GetPoint1()[0], this->YAxis->GetPoint1()[1],
      this->XAxis->GetPoint2()[0], this->YAxis->GetPoint2()[1] };

    painter->PushMatrix();
    vtkNew<vtkTransform2D> identity;
    painter->SetTransform(identity);
    vtkTextProperty* text = painter->GetTextProp();
    text->SetFontSize(12);
    text->SetBold(false);
    text->SetJustificationToLeft();
    text->SetVerticalJustificationToBottom();

    struct Box
    {
      float X0, Y0, X1, Y1;
    };
    auto overlap = [](const Box& a, const Box& b) {
      const float w = std::min(a.X1, b.X1) - std::max(a.X0, b.X0);
      const float h = std::min(a.Y1, b.Y1) - std::max(a.Y0, b.Y0);
      return w > 0 && h > 0 ? w * h : 0.0f;
    };
    std::vector<Box> taken;
    for (vtkIdType i = 0; i < n; ++i) // the markers
    {
      taken.push_back({ screen[2 * i] - 6, screen[2 * i + 1] - 6, screen[2 * i] + 6,
        screen[2 * i + 1] + 6 });
    }
    // Place labels of crowded points first (most neighbours within 60 px).
    std::vector<vtkIdType> order(n);
    std::vector<int> crowd(n, 0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      order[i] = i;
      for (vtkIdType j = 0; j < n; ++j)
      {
        crowd[i] += std::hypot(screen[2 * i] - screen[2 * j], screen[2 * i + 1] - screen[2 * j + 1]) < 60;
      }
    }
    std::stable_sort(order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) { return crowd[a] > crowd[b]; });

    for (vtkIdType i : order)
    {
      if (i >= static_cast<vtkIdType>(this->Labels.size()))
      {
        continue;
      }
      const std::string& label = this->Labels[i];
      float bounds[4];
      painter->ComputeStringBounds(label, bounds);
      const float w = bounds[2], h = bounds[3];
      const float px = screen[2 * i], py = screen[2 * i + 1];
      // Candidate boxes around the marker, nearest first, then further out.
      struct Candidate
      {
        float X, Y; // lower left corner
        bool Leader;
      };
      std::vector<Candidate> candidates;
      for (float r : { 8.0f, 20.0f, 34.0f, 50.0f })
      {
        const bool leader = r > 8.0f;
        candidates.push_back({ px + r, py - h / 2, leader });           // right
        candidates.push_back({ px - r - w, py - h / 2, leader });       // left
        candidates.push_back({ px - w / 2, py + r - 2, leader });       // above
        candidates.push_back({ px - w / 2, py - r - h + 2, leader });   // below
        candidates.push_back({ px + r * 0.7f, py + r * 0.7f - 2, leader });         // upper right
        candidates.push_back({ px + r * 0.7f, py - r * 0.7f - h + 2, leader });     // lower right
        candidates.push_back({ px - r * 0.7f - w, py + r * 0.7f - 2, leader });     // upper left
        candidates.push_back({ px - r * 0.7f - w, py - r * 0.7f - h + 2, leader }); // lower left
      }
      float best = -1.0f;
      Candidate chosen = candidates[0];
      for (size_t c = 0; c < candidates.size(); ++c)
      {
        const Box box = { candidates[c].X - 1, candidates[c].Y - 1, candidates[c].X + w + 1,
          candidates[c].Y + h + 1 };
        float cost = 0.0f;
        for (const Box& t : taken)
        {
          cost += overlap(box, t);
        }
        // Outside the plot area: strongly discouraged.
        const float outside = std::max(0.0f, area[0] - box.X0) + std::max(0.0f, box.X1 - area[2]) +
          std::max(0.0f, area[1] - box.Y0) + std::max(0.0f, box.Y1 - area[3]);
        cost += 1000.0f * outside + 0.5f * float(c); // prefer near candidates
        if (best < 0 || cost < best)
        {
          best = cost;
          chosen = candidates[c];
        }
      }
      taken.push_back({ chosen.X - 1, chosen.Y - 1, chosen.X + w + 1, chosen.Y + h + 1 });
      const vtkColor3ub color =
        i < static_cast<vtkIdType>(this->Colors.size()) ? this->Colors[i] : vtkColor3ub(0, 0, 0);
      if (chosen.Leader)
      {
        const float cx = std::min(std::max(px, chosen.X), chosen.X + w);
        const float cy = std::min(std::max(py, chosen.Y), chosen.Y + h);
        painter->GetPen()->SetColor(160, 160, 160, 255);
        painter->GetPen()->SetWidth(1.0f);
        painter->DrawLine(px, py, cx, cy);
      }
      text->SetColor(color[0] / 255.0, color[1] / 255.0, color[2] / 255.0);
      painter->DrawString(chosen.X - bounds[0], chosen.Y - bounds[1], label);
    }
    painter->PopMatrix();
    return true;
  }

protected:
  vtkBenchLabelPlot() = default;
  ~vtkBenchLabelPlot() override = default;

private:
  vtkBenchLabelPlot(const vtkBenchLabelPlot&) = delete;
  void operator=(const vtkBenchLabelPlot&) = delete;
};
vtkStandardNewMacro(vtkBenchLabelPlot);

double FloorPow10(double v)
{
  return std::pow(10.0, std::floor(std::log10(v)));
}

double CeilPow10(double v)
{
  return std::pow(10.0, std::ceil(std::log10(v)));
}

// One chart for every colour map: colour by family (Piecewise, VTK), marker
// by map (with one map, by family as well), one legend entry per series.
bool WriteChart(const std::string& file, const std::vector<MapRun>& runs, const std::string& title,
  std::string& note)
{
  const size_t nmaps = runs.size();
  const bool several = nmaps > 1;
  // Points: finite time and error. Exact zeros (the reference) are drawn at a
  // floor a decade below the smallest non-zero error, at most 1e-9.
  double smallest = HUGE_VAL;
  for (const MapRun& run : runs)
  {
    for (const Result& r : run.Results)
    {
      if (std::isfinite(r.Relative) && r.Relative > 0.0)
      {
        smallest = std::min(smallest, r.Relative);
      }
    }
  }
  const double floor = std::isfinite(smallest) ? std::min(1e-9, FloorPow10(smallest) / 10) : 1e-9;
  auto newTable = [] {
    auto t = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkFloatArray> x, y;
    x->SetName("integration time [ms]");
    y->SetName("relative RMS error");
    t->AddColumn(x);
    t->AddColumn(y);
    return t;
  };
  // tables[family * nmaps + map]: one point series each; `all`: every point,
  // for the labels.
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (size_t i = 0; i < 2 * nmaps; ++i)
  {
    tables.push_back(newTable());
  }
  const vtkSmartPointer<vtkTable> all = newTable();
  vtkNew<vtkBenchLabelPlot> labels;
  const vtkColor3ub colors[2] = { vtkColor3ub(31, 100, 180), vtkColor3ub(205, 60, 20) };
  double xr[2] = { HUGE_VAL, -HUGE_VAL }, yr[2] = { HUGE_VAL, -HUGE_VAL };
  int plotted = 0;
  std::string skipped;
  for (size_t m = 0; m < nmaps; ++m)
  {
    const std::string prefix = several ? runs[m].Label + ": " : std::string();
    for (const Result& r : runs[m].Results)
    {
      if (!(std::isfinite(r.IntegrateMs) && r.IntegrateMs > 0.0 && std::isfinite(r.Relative)))
      {
        skipped += (skipped.empty() ? "" : ", ") + prefix + r.Name;
        continue;
      }
      const double x = r.IntegrateMs;
      const double y = std::max(r.Relative, floor);
      xr[0] = std::min(xr[0], x);
      xr[1] = std::max(xr[1], x);
      yr[0] = std::min(yr[0], y);
      yr[1] = std::max(yr[1], y);
      for (vtkTable* t : { tables[(r.Vtk ? nmaps : 0) + m].Get(), all.Get() })
      {
        const vtkIdType row = t->InsertNextBlankRow();
        t->SetValue(row, 0, vtkVariant(float(x)));
        t->SetValue(row, 1, vtkVariant(float(y)));
      }
      std::string label = prefix + r.Name;
      if (r.Name == ReferenceName)
      {
        label += " (ground truth)";
      }
      else if (r.Relative < floor)
      {
        label += r.Relative == 0.0 ? " (error 0)" : " (below floor)";
      }
      if (!r.Valid)
      {
        label += " (invalid)";
      }
      labels->Labels.push_back(label);
      labels->Colors.push_back(colors[r.Vtk ? 1 : 0]);
      ++plotted;
    }
  }
  if (!skipped.empty())
  {
    note = "not in the chart (no finite error or time): " + skipped;
  }

  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(900, 600);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(15);
  chart->GetTitleProperties()->SetBold(true);

  const char* names[2] = { "Piecewise", "VTK" };
  // With one map the families differ in marker too (as before --colormap);
  // with several the marker tells the map, the colour the family. Diamonds
  // and pluses look smaller than circles of the same size.
  const int familyMarkers[2] = { vtkPlotPoints::CIRCLE, vtkPlotPoints::DIAMOND };
  const int mapMarkers[5] = { vtkPlotPoints::CIRCLE, vtkPlotPoints::DIAMOND, vtkPlotPoints::SQUARE,
    vtkPlotPoints::CROSS, vtkPlotPoints::PLUS };
  auto markerSize = [](int marker) {
    return marker == vtkPlotPoints::DIAMOND || marker == vtkPlotPoints::PLUS ? 13.0f : 11.0f;
  };
  for (int f = 0; f < 2; ++f)
  {
    for (size_t m = 0; m < nmaps; ++m)
    {
      vtkTable* table = tables[f * nmaps + m];
      if (table->GetNumberOfRows() == 0)
      {
        continue;
      }
      const int marker = several ? mapMarkers[m % 5] : familyMarkers[f];
      auto* plot = vtkPlotPoints::SafeDownCast(chart->AddPlot(vtkChart::POINTS));
      plot->SetInputData(table, 0, 1);
      plot->SetColor(colors[f][0], colors[f][1], colors[f][2], 255);
      plot->SetMarkerStyle(marker);
      plot->SetMarkerSize(markerSize(marker));
      plot->SetLabel(several ? std::string(names[f]) + ", " + runs[m].Label : names[f]);
    }
  }
  if (plotted)
  {
    labels->SetInputData(all, 0, 1);
    labels->SetMarkerStyle(vtkPlotPoints::NONE);
    labels->SetLegendVisibility(false);
    labels->SetTooltipLabelFormat("");
    chart->AddPlot(labels);
  }
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(13);

  if (!std::isfinite(xr[0]))
  {
    xr[0] = 1.0;
    xr[1] = 10.0;
    yr[0] = floor;
    yr[1] = 1.0;
  }
  vtkAxis* xAxis = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* yAxis = chart->GetAxis(vtkAxis::LEFT);
  xAxis->SetTitle("integration time in ms: the frame's Integrate() calls replayed on one thread (log)");
  std::ostringstream ytitle;
  ytitle << "relative RMS error vs " << ReferenceName << " (log; 0 drawn at " << std::setprecision(1)
         << floor << ")";
  yAxis->SetTitle(ytitle.str());
  for (vtkAxis* axis : { xAxis, yAxis })
  {
    axis->GetTitleProperties()->SetFontSize(13);
    axis->GetLabelProperties()->SetFontSize(12);
    axis->SetLogScale(true);
    axis->SetBehavior(vtkAxis::FIXED);
  }
  // Room around the markers for the labels: a factor on the x axis, whole
  // decades on the y axis.
  const double xpad = std::max(1.6, std::pow(xr[1] / xr[0], 0.08));
  xAxis->SetUnscaledRange(xr[0] / xpad, xr[1] * xpad * 1.3);
  yAxis->SetUnscaledRange(FloorPow10(yr[0] / 1.5), CeilPow10(yr[1] * 3.0));

  return PiecewiseTools::WriteWindowPNG(view->GetRenderWindow(), file);
}

std::string Number(double v, int precision, bool scientific)
{
  if (!std::isfinite(v))
  {
    return "nan";
  }
  std::ostringstream os;
  if (scientific)
  {
    os << std::scientific;
  }
  else
  {
    os << std::fixed;
  }
  os << std::setprecision(precision) << v;
  return os.str();
}

//------------------------------------------------------------------------------
// What the colour maps' runs share.
struct Bench
{
  const Scene* TheScene = nullptr;
  std::string ArrayName;
  std::string Output;
  int Size = 256;
  int Repeats = 5;
  std::vector<Entry> Entries; // the reference first
  bool SeveralMaps = false;
  vtkCamera* Camera = nullptr;
  vtkStringOutputWindow* Messages = nullptr;
};

// One colour map's whole run: its transfer functions, the recording of the
// calls to replay, the reference and every integrator, their errors and EXR
// images. The images are written and dropped here, so that memory does not
// grow with the number of maps. Returns 0, or the exit code with `error`.
int RunMap(const Bench& bench, MapRun& run, Progress& progress, int& done,
  std::vector<std::string>& written, std::vector<std::string>& failedWrites, std::string& error)
{
  const Scene& scene = *bench.TheScene;
  const int size = bench.Size;
  // A fresh default property per map: a map replaces functions of it.
  vtkNew<vtkVolumeProperty> property;
  PiecewiseScene::DefaultView(scene, property, bench.Camera); // main checked its bounding box
  if (!PiecewiseColorMaps::Apply(run.Map, scene.Range[0], scene.Range[1], property, error))
  {
    error = "--colormap: " + error;
    return 2;
  }

  vtkNew<vtkPiecewiseRayCastImageFilter> filter;
  filter->SetInputData(scene.Data);
  filter->SetInputArrayToProcess(0, 0, 0, scene.Association, bench.ArrayName.c_str());
  filter->SetCamera(bench.Camera);
  filter->SetImageSize(size, size);
  filter->SetVolumeProperty(property);

  // The calls to replay, and a volume for the replayed integrators'
  // Initialize (with a mapper on the scene: VTK's pre-integration reads it).
  // Recorded through the exact integrator: rays stop where the real colour
  // is opaque, and the replay carries colours within pixels. Per map, since
  // where rays stop depends on the transfer functions.
  vtkNew<PiecewiseTools::vtkCallRecorder> calls;
  const auto recording = vtkSmartPointer<vtkPiecewiseLinearIntegrator>::New();
  calls->Inner = recording;
  filter->SetRayIntegrator(calls);
  filter->Update();
  filter->SetRayIntegrator(nullptr);
  calls->Finish();
  ModelSize(recording, run.LinearBreakpoints, run.LinearBuildMs);
  vtkNew<vtkUnstructuredGridVolumeRayCastMapper> replayMapper;
  replayMapper->SetInputData(scene.Data);
  vtkNew<vtkVolume> replayVolume;
  replayVolume->SetMapper(replayMapper);
  replayVolume->SetProperty(property);
  vtkDataArray* replayScalars = scene.Association == vtkDataObject::FIELD_ASSOCIATION_CELLS
    ? scene.Data->GetCellData()->GetArray(bench.ArrayName.c_str())
    : scene.Data->GetPointData()->GetArray(bench.ArrayName.c_str());

  // Render everything.
  const std::vector<Entry>& entries = bench.Entries;
  const std::string label = bench.SeveralMaps ? run.Label + ": " : std::string();
  run.Results.assign(entries.size(), Result());
  for (size_t i = 0; i < entries.size(); ++i)
  {
    progress.Show(done, label + entries[i].Name);
    // The reference is the ground truth, not a contender: timed once (with
    // curved dense maps one of its renders takes longer than all the rest).
    const int repeats = entries[i].Name == ReferenceName ? 1 : bench.Repeats;
    Render(filter, entries[i], repeats, calls, replayVolume, replayScalars, bench.Messages,
      run.Results[i]);
    ++done;
  }

  std::vector<Result>& results = run.Results;
  const std::vector<float>& reference = results[0].Image;
  double referenceRms = 0.0;
  for (float v : reference)
  {
    referenceRms += double(v) * v;
  }
  referenceRms = reference.empty() ? 0.0 : std::sqrt(referenceRms / double(reference.size()));
  if (reference.empty())
  {
    error = "the reference integrator produced no image (" + results[0].Note + ")" +
      (bench.SeveralMaps ? " with colour map " + run.Map : std::string());
    return 1;
  }
  for (Result& r : results)
  {
    Compare(reference, referenceRms, r);
  }

  // EXR images.
  for (const Result& r : results)
  {
    if (r.Image.size() != reference.size())
    {
      continue;
    }
    const std::string file = bench.Output + "/" + run.Prefix + r.Name + ".exr";
    auto image = MakeImage(size, r.Image, 4, "RGBA");
    (WriteExr(file, image, r.Name, bench.Camera) ? written : failedWrites).push_back(file);

    std::vector<float> difference(size_t(size) * size);
    for (size_t p = 0; p < difference.size(); ++p)
    {
      double s = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        const double d = double(r.Image[4 * p + c]) - double(reference[4 * p + c]);
        s += d * d;
      }
      difference[p] = static_cast<float>(std::sqrt(s / 4.0));
    }
    const std::string errorFile = bench.Output + "/" + run.Prefix + r.Name + "-error.exr";
    auto errorImage = MakeImage(size, difference, 1, "error");
    (WriteExr(errorFile, errorImage, r.Name, bench.Camera) ? written : failedWrites)
      .push_back(errorFile);
  }
  for (Result& r : results)
  {
    std::vector<float>().swap(r.Image);
  }
  return 0;
}
} // namespace

//------------------------------------------------------------------------------
int main(int argc, char* argv[])
{
  // VTK's messages are collected, not printed: stderr carries only the
  // progress bar, or one line saying what went wrong.
  vtkNew<vtkStringOutputWindow> messages;
  vtkOutputWindow::SetInstance(messages);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  std::string output, sceneFile, arrayName, list, mapList;
  bool haveScene = false, haveArray = false;
  int size = 256, repeats = 5;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      Usage(std::cout);
      return 0;
    }
    const bool hasValue = i + 1 < argc;
    if (arg == "--output" && hasValue)
    {
      output = argv[++i];
    }
    else if (arg == "--size" && hasValue)
    {
      if (!ParseInt(argv[++i], 1, 16384, size))
      {
        return UsageError(std::string("--size: expected an integer in [1, 16384], got '") +
          argv[i] + "'");
      }
    }
    else if (arg == "--repeats" && hasValue)
    {
      if (!ParseInt(argv[++i], 1, 1000, repeats))
      {
        return UsageError(std::string("--repeats: expected an integer in [1, 1000], got '") +
          argv[i] + "'");
      }
    }
    else if (arg == "--scene" && hasValue)
    {
      sceneFile = argv[++i];
      haveScene = true;
    }
    else if (arg == "--array" && hasValue)
    {
      arrayName = argv[++i];
      haveArray = true;
    }
    else if (arg == "--integrators" && hasValue)
    {
      list = argv[++i];
    }
    else if (arg == "--colormap" && hasValue)
    {
      mapList = argv[++i];
    }
    else if (arg.compare(0, 2, "--") == 0 && !hasValue &&
      (arg == "--output" || arg == "--size" || arg == "--repeats" || arg == "--scene" ||
        arg == "--array" || arg == "--integrators" || arg == "--colormap"))
    {
      return UsageError(arg + " needs a value");
    }
    else
    {
      return UsageError("unknown argument '" + arg + "'");
    }
  }
  if (output.empty())
  {
    return UsageError("--output DIR is required");
  }
  if (haveScene != haveArray)
  {
    return UsageError(haveScene ? "--scene needs --array NAME" : "--array needs --scene FILE");
  }
  if (haveScene && (sceneFile.empty() || arrayName.empty()))
  {
    return UsageError("--scene and --array need non-empty values");
  }

  // Integrators: the reference first (it is the ground truth), then the list.
  const std::vector<Entry> all = AllEntries();
  std::vector<Entry> entries;
  auto find = [&](const std::string& name) -> const Entry* {
    for (const Entry& e : all)
    {
      if (e.Name == name)
      {
        return &e;
      }
    }
    return nullptr;
  };
  entries.push_back(*find(ReferenceName));
  if (list.empty())
  {
    for (const Entry& e : all)
    {
      if (e.Name != ReferenceName)
      {
        entries.push_back(e);
      }
    }
  }
  else
  {
    std::istringstream in(list);
    std::string name;
    while (std::getline(in, name, ','))
    {
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      if (name.empty())
      {
        continue;
      }
      const Entry* e = find(name);
      if (!e)
      {
        std::string valid;
        for (const Entry& v : all)
        {
          valid += (valid.empty() ? "" : ", ") + v.Name;
        }
        std::cerr << Program << ": unknown integrator '" << name << "'; valid names: " << valid
                  << "\n";
        return 2;
      }
      const bool duplicate = std::any_of(
        entries.begin(), entries.end(), [&](const Entry& x) { return x.Name == name; });
      if (!duplicate)
      {
        entries.push_back(*e);
      }
    }
  }

  // Colour maps, in order, each once; all checked now, so that a typo or an
  // unreadable preset file costs no scene loading and no rendering.
  std::vector<MapRun> runs;
  {
    std::istringstream in(mapList);
    std::string name;
    while (std::getline(in, name, ','))
    {
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      if (name.empty() ||
        std::any_of(runs.begin(), runs.end(), [&](const MapRun& r) { return r.Map == name; }))
      {
        continue;
      }
      vtkNew<vtkVolumeProperty> scratch;
      std::string error;
      if (!PiecewiseColorMaps::Apply(name, 0.0, 1.0, scratch, error))
      {
        std::cerr << Program << ": --colormap: " << error << "\n";
        return 2;
      }
      MapRun run;
      run.Map = name;
      runs.push_back(run);
    }
    if (runs.empty())
    {
      runs.emplace_back();
      runs.back().Map = "default";
    }
  }
  // Labels (the short name, or the whole spec where two short names clash)
  // and, with several maps, unique file-name prefixes.
  for (MapRun& run : runs)
  {
    run.Label = ShortName(run.Map);
    const int same = static_cast<int>(std::count_if(
      runs.begin(), runs.end(), [&](const MapRun& r) { return ShortName(r.Map) == run.Label; }));
    if (same > 1)
    {
      run.Label = run.Map;
    }
  }
  if (runs.size() > 1)
  {
    std::vector<std::string> stems;
    for (MapRun& run : runs)
    {
      const std::string base = Sanitize(ShortName(run.Map));
      std::string stem = base;
      for (int k = 2; std::find(stems.begin(), stems.end(), stem) != stems.end(); ++k)
      {
        stem = base + "_" + std::to_string(k);
      }
      stems.push_back(stem);
      run.Prefix = stem + "-";
    }
  }
  std::string mapNames;
  for (const MapRun& run : runs)
  {
    mapNames += (mapNames.empty() ? "" : ", ") + run.Map;
  }

  // The scene.
  Scene scene;
  if (haveScene)
  {
    std::string error;
    if (!PiecewiseScene::Load(sceneFile, arrayName, messages, scene, error))
    {
      std::cerr << Program << ": " << error << "\n";
      return 2;
    }
  }
  else
  {
    vtkNew<vtkPiecewiseSceneSource> source;
    source->SetResolution(16);
    source->Update();
    scene.Data = source->GetOutput();
    scene.Data->GetPointData()->GetArray("Field")->GetRange(scene.Range, 0);
    scene.Data->GetPointData()->SetActiveScalars("Field");
    scene.Description = "generated scene (vtkPiecewiseSceneSource, resolution 16, point array Field)";
    arrayName = "Field";
  }
  // The camera, shared by every map's run; each run takes its own property.
  vtkNew<vtkCamera> camera;
  {
    vtkNew<vtkVolumeProperty> property;
    if (!PiecewiseScene::DefaultView(scene, property, camera))
    {
      std::cerr << Program << ": the scene has an empty bounding box\n";
      return 2;
    }
  }

  // The output directory.
  if (mkdir(output.c_str(), 0755) != 0 && errno != EEXIST)
  {
    std::cerr << Program << ": cannot create '" << output << "': " << std::strerror(errno) << "\n";
    return 1;
  }
  struct stat st;
  if (stat(output.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
  {
    std::cerr << Program << ": '" << output << "' is not a directory\n";
    return 1;
  }

  // Every map's whole run, in order.
  Bench bench;
  bench.TheScene = &scene;
  bench.ArrayName = arrayName;
  bench.Output = output;
  bench.Size = size;
  bench.Repeats = repeats;
  bench.Entries = entries;
  bench.SeveralMaps = runs.size() > 1;
  bench.Camera = camera;
  bench.Messages = messages;
  std::vector<std::string> images, failedWrites;
  Progress progress(static_cast<int>(runs.size() * entries.size()));
  int done = 0;
  for (MapRun& run : runs)
  {
    std::string error;
    const int code = RunMap(bench, run, progress, done, images, failedWrites, error);
    if (code != 0)
    {
      progress.Finish();
      std::cerr << Program << ": " << error << "\n";
      return code;
    }
  }
  progress.Show(done, "done");
  progress.Finish();

  // results.csv
  const std::string csvFile = output + "/results.csv";
  {
    std::ofstream csv(csvFile);
    csv << "# piecewise-bench: " << scene.Description << ", " << scene.Data->GetNumberOfCells()
        << " cells, " << size << "x" << size << " pixels, " << repeats << " timed repeats, "
        << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads (" << vtkSMPTools::GetBackend()
        << "), colour maps: " << mapNames << "\n"
        << "# colormap: the transfer functions of the row's run, as given to --colormap: default = "
           "the scene's own (vtkPiecewiseSceneSource::ConfigureProperty over the array's range); "
           "any other map replaces the colour function over the same range and keeps that "
           "opacity, except paraview, which also sets ParaView's opacity ramp; each map is a "
           "whole run, its errors are against its own reference image\n"
        << "# frame_ms: median wall time of vtkPiecewiseRayCastImageFilter::Update() over the "
           "repeats, after one untimed warm-up render; it is the whole render (tile binning, "
           "ray-tetrahedron intersection, sorting and integration), not the integration alone\n"
        << "# ns_per_segment = frame_ms / segments: whole-render cost per segment; segments = "
           "segments handed to the integrator (fewer when rays stop early at opacity)\n"
        << "# integrate_ms: median time of replaying, on one thread, every Integrate() call of one "
           "render (recorded once per colour map through PiecewiseLinear) through a fresh "
           "instance: the integration alone, the x axis of chart.png; integrate_ns_per_segment = "
           "integrate_ms / the replayed segments\n"
        << "# rms_error, max_error: over all RGBA values (premultiplied, linear) against "
        << ReferenceName
        << "; relative_rms = rms_error / RMS of the reference image; valid = 0: NaN, infinite or "
           "negative pixels, an empty image or a failed render\n"
        << "# model_breakpoints: breakpoints of the piecewise-linear model a Piecewise integrator "
           "built of the transfer functions (component 0: colour and opacity nodes, the steps of "
           "a discretized map, and the refinement of non-RGB colour spaces); model_build_ms: "
           "wall time of that build; -1 and nan for VTK's integrators\n";
    csv << "colormap,integrator,family,frame_ms,ns_per_segment,segments,rms_error,max_error,"
           "relative_rms,valid,integrate_ms,integrate_ns_per_segment,model_breakpoints,"
           "model_build_ms\n";
    for (const MapRun& run : runs)
    {
      for (const Result& r : run.Results)
      {
        csv << CsvField(run.Map) << "," << r.Name << "," << (r.Vtk ? "VTK" : "Piecewise") << ","
            << Number(r.FrameMs, 3, false) << "," << Number(r.NsPerSegment(), 2, false) << ","
            << r.Segments << "," << Number(r.Rms, 6, true) << "," << Number(r.Max, 6, true) << ","
            << Number(r.Relative, 6, true) << "," << (r.Valid ? 1 : 0) << ","
            << Number(r.IntegrateMs, 3, false) << "," << Number(r.IntegrateNsPerSegment(), 2, false)
            << "," << r.ModelBreakpoints << "," << Number(r.ModelBuildMs, 4, false) << "\n";
      }
    }
    if (!csv.good())
    {
      std::cerr << Program << ": cannot write '" << csvFile << "'\n";
      return 1;
    }
  }
  std::vector<std::string> written = { csvFile };
  written.insert(written.end(), images.begin(), images.end());

  // chart.png
  const std::string chartFile = output + "/chart.png";
  std::string chartNote;
  std::ostringstream title;
  title << "Speed vs accuracy: " << (haveScene ? scene.Description : std::string("generated scene"))
        << ", " << size << "x" << size;
  if (runs.size() > 1 || runs[0].Map != "default")
  {
    std::string maps = runs.size() > 1 ? ", colour maps " : ", colour map ";
    for (size_t m = 0; m < runs.size(); ++m)
    {
      maps += (m ? ", " : "") + runs[m].Label;
    }
    // The title is one line of 900 pixels: a long list is left to the legend.
    const size_t fits = 95;
    title << (runs.size() == 1 || title.str().size() + maps.size() <= fits
        ? maps
        : ", " + std::to_string(runs.size()) + " colour maps (see the legend)");
  }
  const bool chartOk = WriteChart(chartFile, runs, title.str(), chartNote);
  (chartOk ? written : failedWrites).push_back(chartFile);

  // Summary on stdout: per map, a table and the size of the models.
  std::cout << "Scene: " << scene.Description << ", " << scene.Data->GetNumberOfCells()
            << " cells; " << size << "x" << size << " pixels; median of " << repeats
            << " renders; " << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads ("
            << vtkSMPTools::GetBackend() << ")\n";
  auto model = [](int breakpoints, double ms) {
    return breakpoints < 0
      ? std::string("no model")
      : std::to_string(breakpoints) + " breakpoints (built in " + Number(ms, 3, false) + " ms)";
  };
  for (const MapRun& run : runs)
  {
    std::cout << "\nColour map: " << run.Map
              << (run.Map == "default" ? " (the scene's own transfer functions)" : "") << "\n";
    std::cout << std::left << std::setw(26) << "integrator" << std::right << std::setw(12)
              << "frame [ms]" << std::setw(14) << "ns/segment" << std::setw(15) << "integrate [ms]"
              << std::setw(14) << "ns/segment" << std::setw(15) << "relative RMS"
              << "   (error vs " << ReferenceName
              << "; frame: the whole render; integrate: its calls replayed, one thread)\n";
    const Result* linear = nullptr;
    for (const Result& r : run.Results)
    {
      std::cout << std::left << std::setw(26) << r.Name << std::right << std::setw(12)
                << Number(r.FrameMs, 1, false) << std::setw(14)
                << Number(r.NsPerSegment(), 1, false) << std::setw(15)
                << Number(r.IntegrateMs, 2, false) << std::setw(14)
                << Number(r.IntegrateNsPerSegment(), 1, false) << std::setw(15)
                << Number(r.Relative, 3, true) << (r.Valid ? "" : "   INVALID: " + r.Note) << "\n";
      linear = r.Name == "PiecewiseLinear" ? &r : linear;
    }
    // PiecewiseLinear's model from its row, else from the instance that
    // recorded the calls (the same transfer functions, the same model).
    const Result& reference = run.Results[0];
    std::cout << "Transfer-function model: " << ReferenceName << " "
              << model(reference.ModelBreakpoints, reference.ModelBuildMs) << ", PiecewiseLinear "
              << (linear ? model(linear->ModelBreakpoints, linear->ModelBuildMs)
                         : model(run.LinearBreakpoints, run.LinearBuildMs))
              << "\n";
  }
  if (!chartNote.empty())
  {
    std::cout << "Note: " << chartNote << "\n";
  }
  std::cout << "Wrote:\n";
  for (const std::string& f : written)
  {
    std::cout << "  " << f << "\n";
  }
  int status = 0;
  if (!failedWrites.empty())
  {
    std::string files;
    for (const std::string& f : failedWrites)
    {
      files += " " + f;
    }
    std::cerr << Program << ": could not write" << files << "\n";
    status = 1;
  }
  // VTK errors that did not fail a render outright are passed on.
  const std::string vtkOutput = messages->GetOutput();
  if (vtkOutput.find("ERROR") != std::string::npos)
  {
    std::cerr << Program << ": VTK reported: " << FirstLine(vtkOutput) << "\n";
  }
  return status;
}
