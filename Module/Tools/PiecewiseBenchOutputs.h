/**
 * @file   PiecewiseBenchOutputs.h
 * @brief  piecewise-bench's files and summary (library PiecewiseToolsBench, not installed).
 *
 * Owns what piecewise-bench writes of its runs (PiecewiseBenchRuns.h),
 * except the chart (PiecewiseBenchChart.h): the output directory,
 * DIR/results.csv (its '#' comments say what each column measures), the EXR
 * images DIR/<prefix><name>.exr (the float RGBA image) and
 * DIR/<prefix><name>-error.exr (the per-pixel RMS over RGBA of its
 * difference to the reference), and the summary on stdout (a table per
 * colour map, the size of the transfer-function models, the files written).
 */
#ifndef PiecewiseBenchOutputs_h
#define PiecewiseBenchOutputs_h

#include "PiecewiseBenchRuns.h"

#include <ostream>
#include <string>
#include <vector>

namespace PiecewiseBench
{
/// `v` with `precision` digits, fixed or scientific; "nan" when not finite.
std::string Number(double v, int precision, bool scientific);

/// A CSV field, quoted when needed (a preset's file name or NAME can hold quotes).
std::string CsvField(const std::string& s);

/// Creates the directory `output` unless it exists; false with `error` when
/// it cannot be created or is not a directory.
bool MakeOutputDirectory(const std::string& output, std::string& error);

/**
 * The EXR images of `run`'s results that have an image of the reference's
 * size, in bench.Output with run.Prefix; each file's name is appended to
 * `written` or to `failedWrites`.
 */
void WriteImages(const Bench& bench, const MapRun& run, std::vector<std::string>& written,
  std::vector<std::string>& failedWrites);

/// results.csv of every map's run, in order, into `file`; false when it cannot be written.
bool WriteCsv(const std::string& file, const Bench& bench, const std::vector<MapRun>& runs);

/// The summary on stdout: the scene, per map its table and models, the chart's
/// `chartNote` (if any) and the `written` files.
void PrintSummary(std::ostream& os, const Bench& bench, const std::vector<MapRun>& runs,
  const std::string& chartNote, const std::vector<std::string>& written);
} // namespace PiecewiseBench

#endif
