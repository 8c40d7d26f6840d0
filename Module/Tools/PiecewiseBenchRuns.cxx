// piecewise-bench's runs (PiecewiseBenchRuns.h): the scene, the rendering
// and timing of each integrator, the recorded calls' replay, the reference
// and the error measures.
#include "PiecewiseBenchRuns.h"

#include "PiecewiseBenchOutputs.h"
#include "PiecewiseColorMaps.h"
#include "PiecewiseRecorder.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseLinearIntegrator.h"
#include "vtkPiecewiseRayCastImageFilter.h"
#include "vtkPiecewiseRayIntegrator.h"
#include "vtkPiecewiseSceneSource.h"
#include "vtkPiecewiseTransferFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStringOutputWindow.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace PiecewiseBench
{
//------------------------------------------------------------------------------
void Progress::Show(int done, const std::string& what)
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

namespace
{
using PiecewiseScene::FirstLine;
using PiecewiseScene::Scene;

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
} // namespace

//------------------------------------------------------------------------------
bool SetUpScene(const std::string& file, std::string& arrayName, vtkStringOutputWindow* messages,
  Scene& scene, vtkCamera* camera, std::string& error)
{
  if (!file.empty())
  {
    if (!PiecewiseScene::Load(file, arrayName, messages, scene, error))
    {
      return false;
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
  vtkNew<vtkVolumeProperty> property;
  if (!PiecewiseScene::DefaultView(scene, property, camera))
  {
    error = "the scene has an empty bounding box";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int RunMap(const Bench& bench, MapRun& run, Progress& progress, int& done,
  std::vector<std::string>& written, std::vector<std::string>& failedWrites, std::string& error)
{
  const Scene& scene = *bench.TheScene;
  const int size = bench.Size;
  // A fresh default property per map: a map replaces functions of it.
  vtkNew<vtkVolumeProperty> property;
  PiecewiseScene::DefaultView(scene, property, bench.Camera); // SetUpScene checked its box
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

  WriteImages(bench, run, written, failedWrites);
  for (Result& r : results)
  {
    std::vector<float>().swap(r.Image);
  }
  return 0;
}
} // namespace PiecewiseBench
