// A chart's off-screen view and writing it to PNG, shared by piecewise-bench
// and piecewise-atlas.
#ifndef PiecewiseChartFile_h
#define PiecewiseChartFile_h

#include "vtkContextView.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"

#include <string>
#include <sys/stat.h>

namespace PiecewiseTools
{
/// An off-screen, single-sampled white view of width x height pixels.
inline void SetUpChartView(vtkContextView* view, int width, int height)
{
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
}

/// Renders `window` and writes it to `file`; true when a non-empty file exists.
inline bool WriteWindowPNG(vtkRenderWindow* window, const std::string& file)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(file.c_str());
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  struct stat st;
  return stat(file.c_str(), &st) == 0 && st.st_size > 0;
}
} // namespace PiecewiseTools

#endif
