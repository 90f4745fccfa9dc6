#include "core/eval/EvaluationResult.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mensura::eval {

double meanError(const MethodOutcome& outcome) {
  double sum = 0.0;
  int count = 0;
  for (const double e : outcome.absoluteErrors)
    if (!std::isnan(e)) {
      sum += e;
      ++count;
    }
  return count ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

MethodSummary summarise(const ProtocolRun& run, std::size_t method) {
  MethodSummary s;
  const std::size_t inputs = run.outcomes.size();
  if (inputs == 0) return s;
  const std::size_t m = run.outcomes.front().at(method).absoluteErrors.size();
  double sum = 0.0, seconds = 0.0;
  long count = 0;
  int outside = 0, pastL = 0, rough = 0;
  double absSum = 0.0, squareSum = 0.0, max = 0.0;
  bool hasVertexError = false;
  std::vector<std::vector<double>> columns(m);
  for (const auto& row : run.outcomes) {
    const MethodOutcome& o = row.at(method);
    for (std::size_t i = 0; i < m; ++i) {
      const double e = o.absoluteErrors[i];
      columns[i].push_back(e);
      if (!std::isnan(e)) {
        sum += e;
        ++count;
      }
    }
    seconds += o.seconds;
    outside += o.verdict.outside();
    pastL += o.verdict.pastL;
    rough += o.verdict.tooRough;
    if (o.vertexError) {
      hasVertexError = true;
      absSum += o.vertexError->meanAbsolute;
      squareSum += o.vertexError->rms * o.vertexError->rms;
      max = std::max(max, o.vertexError->maxAbsolute);
    }
  }
  s.meanError = count ? sum / double(count) : 0.0;
  for (const auto& c : columns)
    s.perMeasurement.push_back(errorStatistics(c));
  const double n = double(inputs);
  if (hasVertexError) s.vertexError = DistanceSummary{absSum / n, std::sqrt(squareSum / n), max};
  s.secondsPerBody = seconds / n;
  s.outsideShare = outside / n;
  s.pastLShare = pastL / n;
  s.tooRoughShare = rough / n;
  return s;
}

} // namespace mensura::eval
