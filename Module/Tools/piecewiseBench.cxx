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
//
// This file owns main() only: the order of the steps and the exit codes. The
// steps are the library PiecewiseToolsBench's, by job:
//   PiecewiseBenchOptions   the command line: options, usage text, validation
//   PiecewiseBenchEntries   the integrators, from vtkPiecewiseRayIntegrator's registry
//   PiecewiseBenchRuns      the scene, each map's run: renders, timing, errors
//   PiecewiseBenchOutputs   the output directory, results.csv, the EXR images, stdout
//   PiecewiseBenchChart     chart.png
#include "PiecewiseBenchChart.h"
#include "PiecewiseBenchOptions.h"
#include "PiecewiseBenchOutputs.h"
#include "PiecewiseBenchRuns.h"
#include "PiecewiseScene.h"

#include "vtkCamera.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkStringOutputWindow.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  using namespace PiecewiseBench;
  // VTK's messages are collected, not printed: stderr carries only the
  // progress bar, or one line saying what went wrong.
  vtkNew<vtkStringOutputWindow> messages;
  vtkOutputWindow::SetInstance(messages);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  Options options;
  const int parsed = ParseCommandLine(argc, argv, options);
  if (parsed >= 0)
  {
    return parsed;
  }
  std::vector<MapRun>& runs = options.Runs;

  // The scene and the camera, shared by every map's run.
  PiecewiseScene::Scene scene;
  std::string arrayName = options.ArrayName;
  vtkNew<vtkCamera> camera;
  std::string error;
  if (!SetUpScene(options.SceneFile, arrayName, messages, scene, camera, error))
  {
    std::cerr << Program << ": " << error << "\n";
    return 2;
  }
  if (!MakeOutputDirectory(options.Output, error))
  {
    std::cerr << Program << ": " << error << "\n";
    return 1;
  }

  // Every map's whole run, in order.
  Bench bench;
  bench.TheScene = &scene;
  bench.ArrayName = arrayName;
  bench.Output = options.Output;
  bench.Size = options.Size;
  bench.Repeats = options.Repeats;
  bench.Entries = options.Entries;
  bench.SeveralMaps = runs.size() > 1;
  bench.Camera = camera;
  bench.Messages = messages;
  std::vector<std::string> images, failedWrites;
  Progress progress(static_cast<int>(runs.size() * bench.Entries.size()));
  int done = 0;
  for (MapRun& run : runs)
  {
    std::string runError;
    const int code = RunMap(bench, run, progress, done, images, failedWrites, runError);
    if (code != 0)
    {
      progress.Finish();
      std::cerr << Program << ": " << runError << "\n";
      return code;
    }
  }
  progress.Show(done, "done");
  progress.Finish();

  const std::string csvFile = options.Output + "/results.csv";
  if (!WriteCsv(csvFile, bench, runs))
  {
    std::cerr << Program << ": cannot write '" << csvFile << "'\n";
    return 1;
  }
  std::vector<std::string> written = { csvFile };
  written.insert(written.end(), images.begin(), images.end());

  const std::string chartFile = options.Output + "/chart.png";
  std::string chartNote;
  const std::string title = ChartTitle(
    options.HaveScene ? scene.Description : std::string("generated scene"), bench.Size, runs);
  const bool chartOk = WriteChart(chartFile, runs, title, chartNote);
  (chartOk ? written : failedWrites).push_back(chartFile);

  PrintSummary(std::cout, bench, runs, chartNote, written);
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
    std::cerr << Program << ": VTK reported: " << PiecewiseScene::FirstLine(vtkOutput) << "\n";
  }
  return status;
}
