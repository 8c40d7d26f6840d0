/**
 * @file   PiecewiseBenchRuns.h
 * @brief  piecewise-bench's runs (library PiecewiseToolsBench, not installed).
 *
 * Owns what is measured: the scene and its camera (SetUpScene), and one
 * colour map's whole run (RunMap): its transfer functions, the recording of
 * one render's Integrate() calls, the render of every integrator with the
 * same camera, image size and transfer functions, timed (median of the
 * repeats after a warm-up; the recorded calls replayed through a fresh
 * instance for the integration alone), the size of its transfer-function
 * model, and its errors against the reference's image. The results it
 * fills (Result, MapRun) are what PiecewiseBenchOutputs.h and
 * PiecewiseBenchChart.h write; the progress bar on stderr is here too.
 */
#ifndef PiecewiseBenchRuns_h
#define PiecewiseBenchRuns_h

#include "PiecewiseBenchEntries.h"
#include "PiecewiseScene.h"

#include "vtkType.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

class vtkCamera;
class vtkStringOutputWindow;

namespace PiecewiseBench
{
/// Progress bar on stderr.
class Progress
{
public:
  explicit Progress(int total)
    : Total(total)
  {
  }
  /// Redraws the bar: `done` of the total, then `what`.
  void Show(int done, const std::string& what);
  void Finish() { std::cerr << "\n" << std::flush; }

private:
  int Total;
  size_t Last = 0;
};

/// One integrator's measures in one colour map's run.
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

/// One colour map's run: the map, how its results are named, its results.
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

/// What the colour maps' runs share.
struct Bench
{
  const PiecewiseScene::Scene* TheScene = nullptr;
  std::string ArrayName;
  std::string Output;
  int Size = 256;
  int Repeats = 5;
  std::vector<Entry> Entries; // the reference first
  bool SeveralMaps = false;
  vtkCamera* Camera = nullptr;
  vtkStringOutputWindow* Messages = nullptr;
};

/**
 * The scene: `file`'s point (else cell) array `arrayName`, or, with an empty
 * `file`, the generated scene (vtkPiecewiseSceneSource at resolution 16; then
 * `arrayName` becomes its array, "Field"); and its default `camera`. On
 * failure (unreadable file, missing array, empty bounding box) returns false
 * with a one-line `error`; VTK's messages go to `messages`.
 */
bool SetUpScene(const std::string& file, std::string& arrayName, vtkStringOutputWindow* messages,
  PiecewiseScene::Scene& scene, vtkCamera* camera, std::string& error);

/**
 * One colour map's whole run: its transfer functions, the recording of the
 * calls to replay, the reference and every integrator, their errors and EXR
 * images (the EXR files' names are appended to `written` or `failedWrites`).
 * The images are written and dropped here, so that memory does not grow with
 * the number of maps. Returns 0, or the exit code with `error`.
 */
int RunMap(const Bench& bench, MapRun& run, Progress& progress, int& done,
  std::vector<std::string>& written, std::vector<std::string>& failedWrites, std::string& error);
} // namespace PiecewiseBench

#endif
