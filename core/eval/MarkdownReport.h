#pragma once
// The evaluation as Markdown tables in the layout of the paper: Table 2 (mean error in mm over
// all measurements, one column per protocol, one row per method), the share of bodies outside
// the shape space and the time per body in the same layout, the signed distance of the vertices
// from the true surface on `real`, then Table 3 (per measurement mean, std and max on `real`,
// one column group per method). The small-training-set experiment, when given, follows.

#include "core/eval/EvaluationResult.h"
#include "core/eval/SmallTrainingSet.h"

#include <string>
#include <vector>

namespace mensura::eval {

struct MarkdownFigure {
  std::string caption;
  std::string path; // relative to the Markdown file
};

// small: in, optional. figures: in, pictures to link under the tables.
std::string evaluationMarkdown(const EvaluationResult& result, const SmallSetResult* small = nullptr,
                               const std::vector<MarkdownFigure>& figures = {});

// "Feature analysis", "SGPLVM", "Ours, stage 1 (pca)", "Ours, full"
const char* methodLabel(Method method);
// "S_close", "S_2", "S_real", "S_meas"
std::string protocolLabel(const Protocol& protocol);

} // namespace mensura::eval
