// piecewise-bench's chart (PiecewiseBenchChart.h): its title, the log-log
// vtkChartXY of error against integration time, and the plot that labels
// its points.
#include "PiecewiseBenchChart.h"

#include "PiecewiseChartFile.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContext2D.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkPlotPoints.h"
#include "vtkPoints2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkTransform2D.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace PiecewiseBench
{
namespace
{
//------------------------------------------------------------------------------
// Chart. vtkChartXY has no per-point labels: this invisible plot draws one
// label per point, in screen space, placed greedily so that labels do not
// cover each other or the markers.
class vtkBenchLabelPlot : public vtkPlotPoints
{
public:
  static vtkBenchLabelPlot* New();
  vtkTypeMacro(vtkBenchLabelPlot, vtkPlotPoints);

  std::vector<std::string> Labels;
  std::vector<vtkColor3ub> Colors;

  bool Paint(vtkContext2D* painter) override
  {
    if (!this->Visible || !this->Points || this->Points->GetNumberOfPoints() == 0)
    {
      return false;
    }
    const vtkIdType n = this->Points->GetNumberOfPoints();
    std::vector<float> screen(2 * n);
    painter->GetTransform()->TransformPoints(
      static_cast<float*>(this->Points->GetVoidPointer(0)), screen.data(), static_cast<int>(n));
    // Plot area, in pixels, from the axes.
    float area[4] = { this->XAxis->GetPoint1()[0], this->YAxis->GetPoint1()[1],
      this->XAxis->GetPoint2()[0], this->YAxis->GetPoint2()[1] };

    painter->PushMatrix();
    vtkNew<vtkTransform2D> identity;
    painter->SetTransform(identity);
    vtkTextProperty* text = painter->GetTextProp();
    text->SetFontSize(12);
    text->SetBold(false);
    text->SetJustificationToLeft();
    text->SetVerticalJustificationToBottom();

    struct Box
    {
      float X0, Y0, X1, Y1;
    };
    auto overlap = [](const Box& a, const Box& b) {
      const float w = std::min(a.X1, b.X1) - std::max(a.X0, b.X0);
      const float h = std::min(a.Y1, b.Y1) - std::max(a.Y0, b.Y0);
      return w > 0 && h > 0 ? w * h : 0.0f;
    };
    std::vector<Box> taken;
    for (vtkIdType i = 0; i < n; ++i) // the markers
    {
      taken.push_back({ screen[2 * i] - 6, screen[2 * i + 1] - 6, screen[2 * i] + 6,
        screen[2 * i + 1] + 6 });
    }
    // Place labels of crowded points first (most neighbours within 60 px).
    std::vector<vtkIdType> order(n);
    std::vector<int> crowd(n, 0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      order[i] = i;
      for (vtkIdType j = 0; j < n; ++j)
      {
        crowd[i] += std::hypot(screen[2 * i] - screen[2 * j], screen[2 * i + 1] - screen[2 * j + 1]) < 60;
      }
    }
    std::stable_sort(order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) { return crowd[a] > crowd[b]; });

    for (vtkIdType i : order)
    {
      if (i >= static_cast<vtkIdType>(this->Labels.size()))
      {
        continue;
      }
      const std::string& label = this->Labels[i];
      float bounds[4];
      painter->ComputeStringBounds(label, bounds);
      const float w = bounds[2], h = bounds[3];
      const float px = screen[2 * i], py = screen[2 * i + 1];
      // Candidate boxes around the marker, nearest first, then further out.
      struct Candidate
      {
        float X, Y; // lower left corner
        bool Leader;
      };
      std::vector<Candidate> candidates;
      for (float r : { 8.0f, 20.0f, 34.0f, 50.0f })
      {
        const bool leader = r > 8.0f;
        candidates.push_back({ px + r, py - h / 2, leader });           // right
        candidates.push_back({ px - r - w, py - h / 2, leader });       // left
        candidates.push_back({ px - w / 2, py + r - 2, leader });       // above
        candidates.push_back({ px - w / 2, py - r - h + 2, leader });   // below
        candidates.push_back({ px + r * 0.7f, py + r * 0.7f - 2, leader });         // upper right
        candidates.push_back({ px + r * 0.7f, py - r * 0.7f - h + 2, leader });     // lower right
        candidates.push_back({ px - r * 0.7f - w, py + r * 0.7f - 2, leader });     // upper left
        candidates.push_back({ px - r * 0.7f - w, py - r * 0.7f - h + 2, leader }); // lower left
      }
      float best = -1.0f;
      Candidate chosen = candidates[0];
      for (size_t c = 0; c < candidates.size(); ++c)
      {
        const Box box = { candidates[c].X - 1, candidates[c].Y - 1, candidates[c].X + w + 1,
          candidates[c].Y + h + 1 };
        float cost = 0.0f;
        for (const Box& t : taken)
        {
          cost += overlap(box, t);
        }
        // Outside the plot area: strongly discouraged.
        const float outside = std::max(0.0f, area[0] - box.X0) + std::max(0.0f, box.X1 - area[2]) +
          std::max(0.0f, area[1] - box.Y0) + std::max(0.0f, box.Y1 - area[3]);
        cost += 1000.0f * outside + 0.5f * float(c); // prefer near candidates
        if (best < 0 || cost < best)
        {
          best = cost;
          chosen = candidates[c];
        }
      }
      taken.push_back({ chosen.X - 1, chosen.Y - 1, chosen.X + w + 1, chosen.Y + h + 1 });
      const vtkColor3ub color =
        i < static_cast<vtkIdType>(this->Colors.size()) ? this->Colors[i] : vtkColor3ub(0, 0, 0);
      if (chosen.Leader)
      {
        const float cx = std::min(std::max(px, chosen.X), chosen.X + w);
        const float cy = std::min(std::max(py, chosen.Y), chosen.Y + h);
        painter->GetPen()->SetColor(160, 160, 160, 255);
        painter->GetPen()->SetWidth(1.0f);
        painter->DrawLine(px, py, cx, cy);
      }
      text->SetColor(color[0] / 255.0, color[1] / 255.0, color[2] / 255.0);
      painter->DrawString(chosen.X - bounds[0], chosen.Y - bounds[1], label);
    }
    painter->PopMatrix();
    return true;
  }

protected:
  vtkBenchLabelPlot() = default;
  ~vtkBenchLabelPlot() override = default;

private:
  vtkBenchLabelPlot(const vtkBenchLabelPlot&) = delete;
  void operator=(const vtkBenchLabelPlot&) = delete;
};
vtkStandardNewMacro(vtkBenchLabelPlot);

double FloorPow10(double v)
{
  return std::pow(10.0, std::floor(std::log10(v)));
}

double CeilPow10(double v)
{
  return std::pow(10.0, std::ceil(std::log10(v)));
}
} // namespace

//------------------------------------------------------------------------------
std::string ChartTitle(const std::string& scene, int size, const std::vector<MapRun>& runs)
{
  std::ostringstream title;
  title << "Speed vs accuracy: " << scene << ", " << size << "x" << size;
  if (runs.size() > 1 || runs[0].Map != "default")
  {
    std::string maps = runs.size() > 1 ? ", colour maps " : ", colour map ";
    for (size_t m = 0; m < runs.size(); ++m)
    {
      maps += (m ? ", " : "") + runs[m].Label;
    }
    // The title is one line of 900 pixels: a long list is left to the legend.
    const size_t fits = 95;
    title << (runs.size() == 1 || title.str().size() + maps.size() <= fits
        ? maps
        : ", " + std::to_string(runs.size()) + " colour maps (see the legend)");
  }
  return title.str();
}

bool WriteChart(const std::string& file, const std::vector<MapRun>& runs, const std::string& title,
  std::string& note)
{
  const size_t nmaps = runs.size();
  const bool several = nmaps > 1;
  // Points: finite time and error. Exact zeros (the reference) are drawn at a
  // floor a decade below the smallest non-zero error, at most 1e-9.
  double smallest = HUGE_VAL;
  for (const MapRun& run : runs)
  {
    for (const Result& r : run.Results)
    {
      if (std::isfinite(r.Relative) && r.Relative > 0.0)
      {
        smallest = std::min(smallest, r.Relative);
      }
    }
  }
  const double floor = std::isfinite(smallest) ? std::min(1e-9, FloorPow10(smallest) / 10) : 1e-9;
  auto newTable = [] {
    auto t = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkFloatArray> x, y;
    x->SetName("integration time [ms]");
    y->SetName("relative RMS error");
    t->AddColumn(x);
    t->AddColumn(y);
    return t;
  };
  // tables[family * nmaps + map]: one point series each; `all`: every point,
  // for the labels.
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (size_t i = 0; i < 2 * nmaps; ++i)
  {
    tables.push_back(newTable());
  }
  const vtkSmartPointer<vtkTable> all = newTable();
  vtkNew<vtkBenchLabelPlot> labels;
  const vtkColor3ub colors[2] = { vtkColor3ub(31, 100, 180), vtkColor3ub(205, 60, 20) };
  double xr[2] = { HUGE_VAL, -HUGE_VAL }, yr[2] = { HUGE_VAL, -HUGE_VAL };
  int plotted = 0;
  std::string skipped;
  for (size_t m = 0; m < nmaps; ++m)
  {
    const std::string prefix = several ? runs[m].Label + ": " : std::string();
    for (const Result& r : runs[m].Results)
    {
      if (!(std::isfinite(r.IntegrateMs) && r.IntegrateMs > 0.0 && std::isfinite(r.Relative)))
      {
        skipped += (skipped.empty() ? "" : ", ") + prefix + r.Name;
        continue;
      }
      const double x = r.IntegrateMs;
      const double y = std::max(r.Relative, floor);
      xr[0] = std::min(xr[0], x);
      xr[1] = std::max(xr[1], x);
      yr[0] = std::min(yr[0], y);
      yr[1] = std::max(yr[1], y);
      for (vtkTable* t : { tables[(r.Vtk ? nmaps : 0) + m].Get(), all.Get() })
      {
        const vtkIdType row = t->InsertNextBlankRow();
        t->SetValue(row, 0, vtkVariant(float(x)));
        t->SetValue(row, 1, vtkVariant(float(y)));
      }
      std::string label = prefix + r.Name;
      if (r.Name == ReferenceName)
      {
        label += " (ground truth)";
      }
      else if (r.Relative < floor)
      {
        label += r.Relative == 0.0 ? " (error 0)" : " (below floor)";
      }
      if (!r.Valid)
      {
        label += " (invalid)";
      }
      labels->Labels.push_back(label);
      labels->Colors.push_back(colors[r.Vtk ? 1 : 0]);
      ++plotted;
    }
  }
  if (!skipped.empty())
  {
    note = "not in the chart (no finite error or time): " + skipped;
  }

  vtkNew<vtkContextView> view;
  PiecewiseTools::SetUpChartView(view, 900, 600);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(15);
  chart->GetTitleProperties()->SetBold(true);

  const char* names[2] = { "Piecewise", "VTK" };
  // With one map the families differ in marker too (as before --colormap);
  // with several the marker tells the map, the colour the family. Diamonds
  // and pluses look smaller than circles of the same size.
  const int familyMarkers[2] = { vtkPlotPoints::CIRCLE, vtkPlotPoints::DIAMOND };
  const int mapMarkers[5] = { vtkPlotPoints::CIRCLE, vtkPlotPoints::DIAMOND, vtkPlotPoints::SQUARE,
    vtkPlotPoints::CROSS, vtkPlotPoints::PLUS };
  auto markerSize = [](int marker) {
    return marker == vtkPlotPoints::DIAMOND || marker == vtkPlotPoints::PLUS ? 13.0f : 11.0f;
  };
  for (int f = 0; f < 2; ++f)
  {
    for (size_t m = 0; m < nmaps; ++m)
    {
      vtkTable* table = tables[f * nmaps + m];
      if (table->GetNumberOfRows() == 0)
      {
        continue;
      }
      const int marker = several ? mapMarkers[m % 5] : familyMarkers[f];
      auto* plot = vtkPlotPoints::SafeDownCast(chart->AddPlot(vtkChart::POINTS));
      plot->SetInputData(table, 0, 1);
      plot->SetColor(colors[f][0], colors[f][1], colors[f][2], 255);
      plot->SetMarkerStyle(marker);
      plot->SetMarkerSize(markerSize(marker));
      plot->SetLabel(several ? std::string(names[f]) + ", " + runs[m].Label : names[f]);
    }
  }
  if (plotted)
  {
    labels->SetInputData(all, 0, 1);
    labels->SetMarkerStyle(vtkPlotPoints::NONE);
    labels->SetLegendVisibility(false);
    labels->SetTooltipLabelFormat("");
    chart->AddPlot(labels);
  }
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(13);

  if (!std::isfinite(xr[0]))
  {
    xr[0] = 1.0;
    xr[1] = 10.0;
    yr[0] = floor;
    yr[1] = 1.0;
  }
  vtkAxis* xAxis = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* yAxis = chart->GetAxis(vtkAxis::LEFT);
  xAxis->SetTitle("integration time in ms: the frame's Integrate() calls replayed on one thread (log)");
  std::ostringstream ytitle;
  ytitle << "relative RMS error vs " << ReferenceName << " (log; 0 drawn at " << std::setprecision(1)
         << floor << ")";
  yAxis->SetTitle(ytitle.str());
  for (vtkAxis* axis : { xAxis, yAxis })
  {
    axis->GetTitleProperties()->SetFontSize(13);
    axis->GetLabelProperties()->SetFontSize(12);
    axis->SetLogScale(true);
    axis->SetBehavior(vtkAxis::FIXED);
  }
  // Room around the markers for the labels: a factor on the x axis, whole
  // decades on the y axis.
  const double xpad = std::max(1.6, std::pow(xr[1] / xr[0], 0.08));
  xAxis->SetUnscaledRange(xr[0] / xpad, xr[1] * xpad * 1.3);
  yAxis->SetUnscaledRange(FloorPow10(yr[0] / 1.5), CeilPow10(yr[1] * 3.0));

  return PiecewiseTools::WriteWindowPNG(view->GetRenderWindow(), file);
}
} // namespace PiecewiseBench
