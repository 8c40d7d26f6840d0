// piecewise-bench's files and summary (PiecewiseBenchOutputs.h): the output
// directory, results.csv, the EXR images and the tables on stdout.
#include "PiecewiseBenchOutputs.h"

#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenEXRWriter.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <sys/stat.h>

namespace PiecewiseBench
{
namespace
{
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
} // namespace

//------------------------------------------------------------------------------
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

// Not commas: --colormap splits at them.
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

bool MakeOutputDirectory(const std::string& output, std::string& error)
{
  if (mkdir(output.c_str(), 0755) != 0 && errno != EEXIST)
  {
    error = "cannot create '" + output + "': " + std::strerror(errno);
    return false;
  }
  struct stat st;
  if (stat(output.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
  {
    error = "'" + output + "' is not a directory";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void WriteImages(const Bench& bench, const MapRun& run, std::vector<std::string>& written,
  std::vector<std::string>& failedWrites)
{
  const int size = bench.Size;
  const std::vector<float>& reference = run.Results[0].Image;
  for (const Result& r : run.Results)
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
}

//------------------------------------------------------------------------------
bool WriteCsv(const std::string& file, const Bench& bench, const std::vector<MapRun>& runs)
{
  const PiecewiseScene::Scene& scene = *bench.TheScene;
  std::string mapNames;
  for (const MapRun& run : runs)
  {
    mapNames += (mapNames.empty() ? "" : ", ") + run.Map;
  }
  std::ofstream csv(file);
  csv << "# piecewise-bench: " << scene.Description << ", " << scene.Data->GetNumberOfCells()
      << " cells, " << bench.Size << "x" << bench.Size << " pixels, " << bench.Repeats
      << " timed repeats, " << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads ("
      << vtkSMPTools::GetBackend() << "), colour maps: " << mapNames << "\n"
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
  return csv.good();
}

//------------------------------------------------------------------------------
void PrintSummary(std::ostream& os, const Bench& bench, const std::vector<MapRun>& runs,
  const std::string& chartNote, const std::vector<std::string>& written)
{
  const PiecewiseScene::Scene& scene = *bench.TheScene;
  os << "Scene: " << scene.Description << ", " << scene.Data->GetNumberOfCells() << " cells; "
     << bench.Size << "x" << bench.Size << " pixels; median of " << bench.Repeats << " renders; "
     << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads (" << vtkSMPTools::GetBackend()
     << ")\n";
  auto model = [](int breakpoints, double ms) {
    return breakpoints < 0
      ? std::string("no model")
      : std::to_string(breakpoints) + " breakpoints (built in " + Number(ms, 3, false) + " ms)";
  };
  for (const MapRun& run : runs)
  {
    os << "\nColour map: " << run.Map
       << (run.Map == "default" ? " (the scene's own transfer functions)" : "") << "\n";
    os << std::left << std::setw(26) << "integrator" << std::right << std::setw(12)
       << "frame [ms]" << std::setw(14) << "ns/segment" << std::setw(15) << "integrate [ms]"
       << std::setw(14) << "ns/segment" << std::setw(15) << "relative RMS"
       << "   (error vs " << ReferenceName
       << "; frame: the whole render; integrate: its calls replayed, one thread)\n";
    const Result* linear = nullptr;
    for (const Result& r : run.Results)
    {
      os << std::left << std::setw(26) << r.Name << std::right << std::setw(12)
         << Number(r.FrameMs, 1, false) << std::setw(14) << Number(r.NsPerSegment(), 1, false)
         << std::setw(15) << Number(r.IntegrateMs, 2, false) << std::setw(14)
         << Number(r.IntegrateNsPerSegment(), 1, false) << std::setw(15)
         << Number(r.Relative, 3, true) << (r.Valid ? "" : "   INVALID: " + r.Note) << "\n";
      linear = r.Name == "PiecewiseLinear" ? &r : linear;
    }
    // PiecewiseLinear's model from its row, else from the instance that
    // recorded the calls (the same transfer functions, the same model).
    const Result& reference = run.Results[0];
    os << "Transfer-function model: " << ReferenceName << " "
       << model(reference.ModelBreakpoints, reference.ModelBuildMs) << ", PiecewiseLinear "
       << (linear ? model(linear->ModelBreakpoints, linear->ModelBuildMs)
                  : model(run.LinearBreakpoints, run.LinearBuildMs))
       << "\n";
  }
  if (!chartNote.empty())
  {
    os << "Note: " << chartNote << "\n";
  }
  os << "Wrote:\n";
  for (const std::string& f : written)
  {
    os << "  " << f << "\n";
  }
}
} // namespace PiecewiseBench
