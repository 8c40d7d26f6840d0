// A chart's off-screen view and writing it to PNG, shared by piecewise-bench
// and piecewise-atlas (PiecewiseChartFile.cxx is compiled into both).
#ifndef PiecewiseChartFile_h
#define PiecewiseChartFile_h

#include <string>

class vtkContextView;
class vtkRenderWindow;

namespace PiecewiseTools
{
/// An off-screen, single-sampled white view of width x height pixels.
void SetUpChartView(vtkContextView* view, int width, int height);

/// Renders `window` and writes it to `file`; true when a non-empty file exists.
bool WriteWindowPNG(vtkRenderWindow* window, const std::string& file);
} // namespace PiecewiseTools

#endif
