#include "PredictionOptions.h"

#include "core/common/NumberText.h"
#include "core/fit/PredictionParameterTable.h"

namespace mensura::cli {

void addPredictionOptions(CommandLine& cl) {
  const PredictionParameters defaults;
  std::string methods;
  for (const MethodName& m : methodNames)
    methods += std::string(methods.empty() ? "" : "; ") + m.name + ": " + m.help;
  cl.option("method", "fa|pca|full", methods, toString(defaults.method))
      .option("solver", "gn|lbfgs", "stage 2: Gauss-Newton or the paper's L-BFGS", "gn");
  for (const ParameterRange& row : predictionParameterTable()) {
    if (!row.option) continue;
    const std::string value = row.integer() ? "N" : *row.unit ? row.unit : "X";
    cl.option(row.option, value == "SD" ? "L" : value,
              std::string(row.help) + "; " + row.rangeText() + ", default " +
                  shortNumber(row.defaultValue()));
  }
  cl.flag("paper-stop", "the paper's criteria (4.3) alone: --length-tolerance 0 --misfit-share 0")
      .flag("unguarded", "keep each stage's body even when it fails a plausibility check that "
                         "its start passes (the paper's stages; default: stage 1 keeps part of "
                         "its step, stage 2 retries with stronger smoothing, else neither is kept)");
}

PredictionParameters predictionParametersFrom(const CommandLine& cl) {
  PredictionParameters p;
  const std::string method = cl.text("method");
  const auto m = methodFromString(method);
  if (!m) throw UsageError("--method must be " + methodList() + ", not '" + method + "'");
  p.method = *m;
  const std::string solver = cl.text("solver");
  const auto s = stage2SolverFromString(solver);
  if (!s) throw UsageError("--solver must be gn or lbfgs, not '" + solver + "'");
  p.stage2Solver = *s;
  // Only the options given: the defaults stay the struct's own (1e8 machine epsilon exactly).
  for (const ParameterRange& row : predictionParameterTable()) {
    if (!row.option || !cl.given(row.option)) continue;
    const std::string text = cl.text(row.option);
    const double value = cl.number(row.option);
    if (const auto why = row.problem(value))
      throw UsageError("--" + std::string(row.option) + " " + *why + ", not '" + text + "'");
    row.set(p, value);
  }
  p.stage2Guard = !cl.given("unguarded");
  if (cl.given("paper-stop")) {
    if (cl.given("length-tolerance") || cl.given("misfit-share"))
      throw UsageError("--paper-stop turns the length test off; give it or the tolerances");
    p.lengthTolerance = p.misfitShare = 0.0;
  }
  return p;
}

} // namespace mensura::cli
