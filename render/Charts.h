#pragma once
// Charts drawn with VTK's 2D charts (vtkChartXY), offscreen, as pictures for reports: grouped
// bars (one group per category, one bar per series) and scatter plots. Like Snapshot.h this
// needs an X display (Xvfb will do). Non-finite values are dropped before drawing (a bar of NaN
// height or a point at infinity would poison the axis ranges).

#include "render/ColourMaps.h"
#include "render/Snapshot.h"

#include <string>
#include <vector>

namespace mensura::render {

struct ChartSeries {
  std::string name;
  Rgb colour{0, 0, 0};
  std::vector<double> x; // scatter only
  std::vector<double> y; // bar heights (one per category) or scatter ordinates
};

struct Chart {
  std::string title;
  std::string xLabel;
  std::string yLabel;
  std::vector<std::string> categories; // bar charts: one label per group, drawn turned
  std::vector<ChartSeries> series;
  bool logY = false; // a logarithmic value axis (values <= 0 are dropped)
};

// width, height: in, pixels (> 0). Throws std::invalid_argument for a bar series whose size is
// not the category count or a scatter series with x and y of different sizes; std::runtime_error
// without a display.
Image renderBarChart(const Chart& chart, int width, int height);
Image renderScatterChart(const Chart& chart, int width, int height);

// Distinct colours for up to 8 series (then they repeat), readable on white.
Rgb seriesColour(int index);

} // namespace mensura::render
