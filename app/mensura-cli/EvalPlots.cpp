#include "EvalPlots.h"

#include "core/eval/MarkdownReport.h"
#include "render/Charts.h"
#include "render/PictureStrip.h"

#include <cmath>

namespace mensura::cli {

using namespace mensura::eval;

namespace {

render::Chart errorPerMeasurement(const EvaluationResult& r, const ProtocolRun& run) {
  render::Chart chart;
  chart.title = "Mean absolute error per measurement, " + protocolLabel(run.protocol) + " (" +
                r.setName + ")";
  // Linear: VTK's bar plots ignore a logarithmic axis (the bars still start at 0).
  chart.yLabel = "mean |error| (mm)";
  std::vector<MethodSummary> summaries;
  for (std::size_t j = 0; j < r.methods.size(); ++j)
    summaries.push_back(summarise(run, j));
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < r.measurements.size(); ++i)
    if (!summaries.empty() && summaries.front().perMeasurement[i].count > 0) {
      shown.push_back(i);
      chart.categories.push_back(r.measurements[i].name);
    }
  for (std::size_t j = 0; j < r.methods.size(); ++j) {
    render::ChartSeries s;
    s.name = methodLabel(r.methods[j]);
    s.colour = render::seriesColour(int(j));
    for (const std::size_t i : shown)
      s.y.push_back(summaries[j].perMeasurement[i].mean);
    chart.series.push_back(std::move(s));
  }
  return chart;
}

render::Chart errorAgainstMahalanobis(const EvaluationResult& r) {
  render::Chart chart;
  chart.title = "Mean error of each body against its input's distance from the training set (" +
                r.setName + ")";
  chart.xLabel = "Mahalanobis distance of the input measurements";
  chart.yLabel = "mean |error| over the measurements (mm), log scale";
  chart.logY = true;
  for (std::size_t j = 0; j < r.methods.size(); ++j) {
    render::ChartSeries s;
    s.name = methodLabel(r.methods[j]);
    s.colour = render::seriesColour(int(j));
    for (const ProtocolRun& run : r.protocols)
      for (std::size_t i = 0; i < run.inputs.size(); ++i) {
        s.x.push_back(run.inputs[i].mahalanobis);
        s.y.push_back(meanError(run.outcomes[i][j]));
      }
    chart.series.push_back(std::move(s));
  }
  return chart;
}

} // namespace

std::vector<PlotFile> writeEvaluationPlots(const EvaluationResult& r, const SmallSetResult* small,
                                           const std::filesystem::path& dir) {
  std::vector<PlotFile> files;
  for (const ProtocolRun& run : r.protocols) {
    const auto path = dir / ("error-per-measurement-" + run.protocol.name() + ".png");
    render::writePng(render::renderBarChart(errorPerMeasurement(r, run), 1400, 700), path);
    files.push_back({"Mean error per measurement and method on " + protocolLabel(run.protocol), path});
  }
  const auto scatter = dir / "error-vs-mahalanobis.png";
  render::writePng(render::renderScatterChart(errorAgainstMahalanobis(r), 1000, 650), scatter);
  files.push_back({"Mean error of each body against the Mahalanobis distance of its input", scatter});
  if (small) {
    std::vector<render::StripRow> rows;
    rows.push_back({"ground truth", small->truths, small->testIds});
    for (std::size_t j = 0; j < small->methods.size(); ++j) {
      render::StripRow row;
      row.label = methodLabel(small->methods[j]);
      for (const auto& outcomes : small->run.outcomes) {
        row.bodies.push_back(outcomes[j].vertices);
        char caption[64];
        std::snprintf(caption, sizeof caption, "mean error %.1f mm", meanError(outcomes[j]));
        row.captions.push_back(caption);
      }
      rows.push_back(std::move(row));
    }
    const auto strip = dir / "small-training-set.png";
    render::writePng(render::renderPictureStrip(rows, small->faces, small->up, small->front, 180,
                                                290),
                     strip);
    files.push_back({"Small training set (Fig. 8): ground truth, then each method, per atypical "
                     "subject",
                     strip});
  }
  return files;
}

} // namespace mensura::cli
