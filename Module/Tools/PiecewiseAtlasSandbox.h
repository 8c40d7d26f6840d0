// Internal to PiecewiseToolsAtlas: the sandbox (PiecewiseAtlasSandbox.cxx).
// A body runs in a forked child and reports each ray (or pixel) to the parent
// as a fixed-size Record through a pipe; the parent collects the records into
// an Outcome and notes how the child ended (crash signal, timeout).
#ifndef PiecewiseAtlasSandbox_h
#define PiecewiseAtlasSandbox_h

#include "PiecewiseScene.h" // MessageCounter (header-only)

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkStringOutputWindow;

namespace PiecewiseAtlas
{
/// Counts the events it observes and keeps the first message (the tests'
/// counter too: PiecewiseScene.h).
using MessageCounter = PiecewiseScene::MessageCounter;

/// The outcome of one integrator on one regime (or mesh, or front end).
struct Outcome
{
  std::vector<std::array<float, 4>> Colors; // per ray (or pixel)
  std::vector<int> Status;                  // 0 ok, >0 crash signal, -1 not run
  int Errors = 0, Warnings = 0, Stray = 0;  // events observed; messages printed by others
  int FilterErrors = 0;                     // the filter's or mapper's events
  std::string FirstMessage;
  bool Valid = true; // Piecewise: IsValid() after Initialize
  int CrashSignal = 0;
  int CrashCount = 0;
  bool CrashInInitialize = false;
  std::vector<std::array<float, 4>> TwinColors; // the twin regime's rays (in process)
};

/// What a Record reports.
enum RecordKind
{
  RECORD_INITIALIZED = 1, // Initialize (or the filter's set-up) returned
  RECORD_RAY = 2,         // one ray or pixel of the case
  RECORD_DONE = 3,        // the body returned
  RECORD_TWIN = 4         // one ray of the twin regime
};

/// The child -> parent record (plain data: written to the pipe as bytes).
struct Record
{
  int32_t Kind; // a RecordKind
  int32_t Index;
  float Rgba[4];
  int32_t Errors, Warnings, Stray, FilterErrors, Valid;
  char Message[160];
};

using Emit = std::function<void(const Record&)>;

/// What runs in a child: reports through `emit`; `stray` is the child's
/// output window (anything VTK printed instead of raising an event).
using Body = std::function<void(const Emit& emit, vtkStringOutputWindow* stray)>;
/// The same for a body that starts at ray `first` (after a crash on first - 1).
using RestartableBody =
  std::function<void(size_t first, const Emit& emit, vtkStringOutputWindow* stray)>;

/// A record of the counts so far and the first message (the errors' first,
/// else the warnings', else the printed text, else the filter's), one line
/// without VTK's "vtkClass (0x...): " prefix.
Record MakeRecord(int kind, int index, const float* rgba, const MessageCounter* e,
  const MessageCounter* w, vtkStringOutputWindow* stray, const MessageCounter* fe = nullptr);

/// Runs `body` over rays [0, n) in children: after a crash on ray k a new
/// child resumes at k + 1 (ray k is marked with the signal); a crash before
/// RECORD_INITIALIZED marks every remaining ray. At most 65 children.
Outcome RunRestarting(size_t n, const RestartableBody& body, int timeoutSeconds);

/// Runs `body`, which reports n pixels, in one child: a crash marks every
/// pixel it did not report.
Outcome RunPixels(int n, const Body& body, int timeoutSeconds);

/// "SIGSEGV", ..., "timeout" (SIGALRM), "signal N".
std::string SignalName(int s);
} // namespace PiecewiseAtlas

#endif
