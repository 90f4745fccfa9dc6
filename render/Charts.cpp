#include "render/Charts.h"

#include "render/Snapshot.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace mensura::render {
namespace {

vtkSmartPointer<vtkDoubleArray> column(const std::string& name, const std::vector<double>& v) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name.c_str());
  for (const double x : v)
    a->InsertNextValue(x);
  return a;
}

void style(vtkChartXY& chart, const Chart& c) {
  chart.SetTitle(c.title.c_str());
  chart.GetTitleProperties()->SetFontSize(16);
  chart.SetShowLegend(true);
  chart.GetLegend()->GetLabelProperties()->SetFontSize(13);
  vtkAxis* x = chart.GetAxis(vtkAxis::BOTTOM);
  vtkAxis* y = chart.GetAxis(vtkAxis::LEFT);
  x->SetTitle(c.xLabel.c_str());
  y->SetTitle(c.yLabel.c_str());
  for (vtkAxis* a : {x, y}) {
    a->GetTitleProperties()->SetFontSize(14);
    a->GetLabelProperties()->SetFontSize(12);
  }
  if (c.logY) y->SetLogScale(true);
}

Image draw(vtkContextView& view, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("the chart size must be positive");
  if (const auto problem = offscreenRenderingProblem()) throw std::runtime_error(*problem);
  vtkRenderWindow* window = view.GetRenderWindow();
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->SetMultiSamples(8);
  view.GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  window->Render();
  return grabImage(*window);
}

bool keep(double v, bool logScale) {
  return std::isfinite(v) && (!logScale || v > 0.0);
}

} // namespace

Rgb seriesColour(int index) {
  static const Rgb colours[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},
                                {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};
  return colours[std::size_t(index) % 8];
}

Image renderBarChart(const Chart& c, int width, int height) {
  const std::size_t n = c.categories.size();
  vtkNew<vtkTable> table;
  std::vector<double> positions;
  for (std::size_t i = 0; i < n; ++i)
    positions.push_back(double(i));
  table->AddColumn(column("position", positions));
  for (const ChartSeries& s : c.series) {
    if (s.y.size() != n)
      throw std::invalid_argument("renderBarChart: series '" + s.name +
                                  "' needs one value per category");
    std::vector<double> y;
    for (const double v : s.y)
      y.push_back(keep(v, c.logY) ? v : (c.logY ? 1e-300 : 0.0)); // dropped: no bar
    table->AddColumn(column(s.name, y));
  }
  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  style(*chart, c);
  chart->SetBarWidthFraction(0.85f);
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    vtkPlot* plot = chart->AddPlot(vtkChart::BAR);
    plot->SetInputData(table, 0, vtkIdType(k + 1));
    const Rgb colour = c.series[k].colour;
    plot->SetColor(colour[0], colour[1], colour[2], 255);
    plot->SetLabel(c.series[k].name);
  }
  vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> labels;
  for (std::size_t i = 0; i < n; ++i) {
    ticks->InsertNextValue(double(i));
    labels->InsertNextValue(c.categories[i]);
  }
  x->SetCustomTickPositions(ticks, labels);
  x->GetLabelProperties()->SetOrientation(90);
  x->GetLabelProperties()->SetJustificationToRight();
  x->GetLabelProperties()->SetVerticalJustificationToCentered();
  x->SetBehavior(vtkAxis::FIXED);
  x->SetRange(-0.75, double(n) - 0.25);
  return draw(*view, width, height);
}

Image renderScatterChart(const Chart& c, int width, int height) {
  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  style(*chart, c);
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const ChartSeries& s = c.series[k];
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("renderScatterChart: series '" + s.name +
                                  "' has x and y of different sizes");
    std::vector<double> x, y;
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && keep(s.y[i], c.logY)) {
        x.push_back(s.x[i]);
        y.push_back(s.y[i]);
      }
    if (x.empty()) continue;
    auto table = vtkSmartPointer<vtkTable>::New();
    table->AddColumn(column(s.name + " x", x));
    table->AddColumn(column(s.name, y));
    tables.push_back(table);
    vtkPlot* plot = chart->AddPlot(vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    plot->SetColor(s.colour[0], s.colour[1], s.colour[2], 200);
    plot->SetLabel(s.name);
    if (auto* points = vtkPlotPoints::SafeDownCast(plot)) {
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      points->SetMarkerSize(5.0f);
    }
  }
  return draw(*view, width, height);
}

} // namespace mensura::render
