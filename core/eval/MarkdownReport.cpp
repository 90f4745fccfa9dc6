#include "core/eval/MarkdownReport.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace mensura::eval {

const char* methodLabel(Method method) {
  switch (method) {
  case Method::FeatureAnalysis: return "Feature analysis";
  case Method::Sgplvm: return "SGPLVM";
  case Method::Pca: return "Ours, stage 1 (pca)";
  case Method::Full: return "Ours, full";
  }
  return "?";
}

std::string protocolLabel(const Protocol& protocol) {
  return "S_" + protocol.name();
}

namespace {

// Two decimals, or three significant digits in e-notation below 0.01 (as the paper's 2.38e-4).
std::string number(double v) {
  char buffer[32];
  if (v != 0.0 && std::abs(v) < 0.01) std::snprintf(buffer, sizeof buffer, "%.2e", v);
  else std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

std::string percent(double share) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f%%", 100.0 * share);
  return buffer;
}

// One row per method, one column per protocol, each cell cell(summary).
template <typename Cell>
void protocolTable(std::ostringstream& out, const EvaluationResult& r, const Cell& cell) {
  out << "| |";
  for (const ProtocolRun& run : r.protocols)
    out << " " << protocolLabel(run.protocol) << " |";
  out << "\n|---|";
  for (std::size_t p = 0; p < r.protocols.size(); ++p)
    out << "---:|";
  out << "\n";
  for (std::size_t j = 0; j < r.methods.size(); ++j) {
    out << "| " << methodLabel(r.methods[j]) << " |";
    for (const ProtocolRun& run : r.protocols)
      out << " " << cell(summarise(run, j)) << " |";
    out << "\n";
  }
  out << "\n";
}

// Table 3: per measurement Avg / Std / Max for each method.
void perMeasurementTable(std::ostringstream& out, const std::vector<MeasurementDefinition>& ms,
                         const std::vector<Method>& methods, const ProtocolRun& run) {
  std::vector<MethodSummary> summaries;
  for (std::size_t j = 0; j < methods.size(); ++j)
    summaries.push_back(summarise(run, j));
  out << "| Measurement |";
  for (const Method m : methods)
    out << " " << methodLabel(m) << " Avg. | Std. | Max. |";
  out << "\n|---|";
  for (std::size_t j = 0; j < methods.size(); ++j)
    out << "---:|---:|---:|";
  out << "\n";
  for (std::size_t i = 0; i < ms.size(); ++i) {
    if (summaries.empty() || summaries.front().perMeasurement[i].count == 0) continue;
    out << "| " << ms[i].label << (ms[i].kind() == MeasurementKind::Composite ? " *" : "") << " |";
    for (const MethodSummary& s : summaries) {
      const ErrorStatistics& e = s.perMeasurement[i];
      out << " " << number(e.mean) << " | " << number(e.std) << " | " << number(e.max) << " |";
    }
    out << "\n";
  }
  out << "\n";
}

void vertexTable(std::ostringstream& out, const std::vector<Method>& methods,
                 const ProtocolRun& run) {
  out << "| | mean abs. | RMS | max |\n|---|---:|---:|---:|\n";
  for (std::size_t j = 0; j < methods.size(); ++j) {
    const MethodSummary s = summarise(run, j);
    if (!s.vertexError) continue;
    out << "| " << methodLabel(methods[j]) << " | " << number(s.vertexError->meanAbsolute)
        << " | " << number(s.vertexError->rms) << " | " << number(s.vertexError->maxAbsolute)
        << " |\n";
  }
  out << "\n";
}

std::string parameters(const PredictionParameters& p) {
  std::ostringstream out;
  out << "l = " << p.l << ", lambda = " << p.lambda << ", s = " << p.s;
  return out.str();
}

} // namespace

std::string evaluationMarkdown(const EvaluationResult& r, const SmallSetResult* small,
                               const std::vector<MarkdownFigure>& figures) {
  std::ostringstream out;
  out << "# Evaluation on " << r.setName << "\n\n"
      << r.trainingSubjects << " training subjects, " << r.heldOutSubjects
      << " held out; " << r.pcaComponents << " PCA components";
  if (r.sgplvmLatentDimensions > 0)
    out << "; SGPLVM with " << r.sgplvmLatentDimensions << " latent dimensions over "
        << r.sgplvmComponents << " PCA components";
  out << ". Seed " << r.seed << ", " << r.threads << " threads, " << number(r.totalSeconds)
      << " s in all (" << number(r.trainingSeconds) << " s training).\n\n";
  for (const ProtocolRun& run : r.protocols)
    out << "- " << protocolLabel(run.protocol) << ": " << run.inputs.size() << " inputs, "
        << parameters(run.parameters) << "\n";
  out << "\n## Mean error in mm over all measurements (layout of Table 2)\n\n";
  protocolTable(out, r, [](const MethodSummary& s) { return number(s.meanError); });
  out << "## Share of bodies outside the shape space\n\n"
         "Projection past l standard deviations on one of the leading "
      << r.checkedComponents << " PCA components (99.9% of the shape variance), or Laplacian "
         "energy above 1.2 times the roughest training mesh; in brackets: past l / too rough.\n\n";
  protocolTable(out, r, [](const MethodSummary& s) {
    return percent(s.outsideShare) + " (" + percent(s.pastLShare) + " / " +
           percent(s.tooRoughShare) + ")";
  });
  out << "## Seconds per body\n\n";
  protocolTable(out, r, [](const MethodSummary& s) { return number(s.secondsPerBody); });
  for (const ProtocolRun& run : r.protocols) {
    if (!run.protocol.hasTruthMesh()) continue;
    out << "## Signed distance of the predicted vertices from the true surface on "
        << protocolLabel(run.protocol) << " (mm)\n\n";
    vertexTable(out, r.methods, run);
    out << "## Per measurement on " << protocolLabel(run.protocol)
        << " in mm (layout of Table 3)\n\n"
           "\\* composite circumference: as in Table 3, the sum of the absolute errors of its "
           "geodesics against the true body.\n\n";
    perMeasurementTable(out, r.measurements, r.methods, run);
  }
  for (const ProtocolRun& run : r.protocols) {
    if (run.protocol.kind != Protocol::Kind::Meas) continue;
    out << "## Per measurement on " << protocolLabel(run.protocol)
        << " (ANSUR II tape measurements, mapped measurements only) in mm\n\n";
    perMeasurementTable(out, r.measurements, r.methods, run);
  }
  if (small) {
    out << "## Small training set (paper §5.3, Fig. 8)\n\n"
        << small->trainingIds.size() << " typical " << small->sex
        << " bodies train (Mahalanobis distance of their measurements up to "
        << number(small->trainingMahalanobis.empty() ? 0.0 : small->trainingMahalanobis.back())
        << "); the " << small->testIds.size() << " most atypical are predicted with "
        << parameters(small->run.parameters) << ".\n\n"
        << "| | mean error (mm) | vertex mean abs. (mm) | vertex max (mm) | outside |\n"
           "|---|---:|---:|---:|---:|\n";
    for (std::size_t j = 0; j < small->methods.size(); ++j) {
      const MethodSummary s = summarise(small->run, j);
      out << "| " << methodLabel(small->methods[j]) << " | " << number(s.meanError) << " | "
          << number(s.vertexError ? s.vertexError->meanAbsolute : 0.0) << " | "
          << number(s.vertexError ? s.vertexError->maxAbsolute : 0.0) << " | "
          << percent(s.outsideShare) << " |\n";
    }
    out << "\nTest subjects (Mahalanobis distance from the small set's Gaussian):";
    for (std::size_t k = 0; k < small->testIds.size(); ++k)
      out << (k ? ", " : " ") << small->testIds[k] << " (" << number(small->run.inputs[k].mahalanobis)
          << ")";
    out << ".\n\n";
  }
  for (const MarkdownFigure& f : figures)
    out << "![" << f.caption << "](" << f.path << ")\n\n";
  return out.str();
}

} // namespace mensura::eval
