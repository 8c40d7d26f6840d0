/**
 * @file   PiecewiseBenchOptions.h
 * @brief  piecewise-bench's command line (library PiecewiseToolsBench, not installed).
 *
 * Owns the options, the usage text and their validation: the values, the
 * integrators chosen from PiecewiseBenchEntries.h (the reference first, each
 * once), and the colour maps (each checked with PiecewiseColorMaps::Apply
 * before anything is loaded or rendered, each once, in order) with the
 * labels and file-name prefixes of their runs.
 */
#ifndef PiecewiseBenchOptions_h
#define PiecewiseBenchOptions_h

#include "PiecewiseBenchEntries.h"
#include "PiecewiseBenchRuns.h"

#include <ostream>
#include <string>
#include <vector>

namespace PiecewiseBench
{
/// The name messages start with.
inline const char* const Program = "piecewise-bench";

/// A valid command line.
struct Options
{
  std::string Output;
  std::string SceneFile; // empty: the generated scene
  std::string ArrayName; // with SceneFile
  bool HaveScene = false;
  int Size = 256;
  int Repeats = 5;
  std::vector<Entry> Entries; // the reference first, then the list's, each once
  std::vector<MapRun> Runs;   // one per colour map, in order, named, without results
};

/// The usage text, with the integrators' and the colour maps' names.
void Usage(std::ostream& os);

/**
 * Reads argv into `options`. Returns -1 for a valid command line; otherwise
 * the exit code, the message (and for a usage error the usage text) printed
 * on stderr: 2; or 0 after --help (the usage text on stdout).
 */
int ParseCommandLine(int argc, char* argv[], Options& options);
} // namespace PiecewiseBench

#endif
