// A chart's off-screen view and its PNG file (PiecewiseChartFile.h).
#include "PiecewiseChartFile.h"

#include "vtkContextView.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <sys/stat.h>

namespace PiecewiseTools
{
//------------------------------------------------------------------------------
void SetUpChartView(vtkContextView* view, int width, int height)
{
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
}

//------------------------------------------------------------------------------
bool WriteWindowPNG(vtkRenderWindow* window, const std::string& file)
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
