/**
 * @file   PiecewiseBenchChart.h
 * @brief  piecewise-bench's chart (library PiecewiseToolsBench, not installed).
 *
 * Owns DIR/chart.png: relative RMS error against integration time, log-log,
 * one chart for every colour map's run (PiecewiseBenchRuns.h), each point
 * labelled with its integrator, and the chart's title.
 */
#ifndef PiecewiseBenchChart_h
#define PiecewiseBenchChart_h

#include "PiecewiseBenchRuns.h"

#include <string>
#include <vector>

namespace PiecewiseBench
{
/**
 * The chart's title: `scene` (the scene's description, or "generated scene"),
 * the image size and, unless the only map is "default", the maps' labels (a
 * count instead where the list does not fit on one line).
 */
std::string ChartTitle(const std::string& scene, int size, const std::vector<MapRun>& runs);

/**
 * Writes the chart of `runs` to `file`: colour by family (Piecewise, VTK),
 * marker by map (with one map, by family as well), one legend entry per
 * series. The results with no finite time or error are left out and named
 * in `note`. True when a non-empty PNG was written.
 */
bool WriteChart(const std::string& file, const std::vector<MapRun>& runs, const std::string& title,
  std::string& note);
} // namespace PiecewiseBench

#endif
