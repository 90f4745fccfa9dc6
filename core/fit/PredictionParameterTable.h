#pragma once
// The vocabulary of the prediction parameters, written once for every reader: the names of the
// methods (fa, pca, full) and of the stage-2 solvers, and one table of every numeric field of
// PredictionParameters with its range, unit and a line of help. Its default is the struct's own
// (Prediction.h). The predictor checks against the table; the CLI's options (predict, bench),
// design files (core/io/PredictionParametersJson) and the designer's panel take their ranges
// and help from it, so a value one of them accepts is one the others accept.

#include "core/fit/Prediction.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mensura {

struct MethodName {
  Method method;
  const char* name; // in files, options and reports
  const char* help;
};
inline constexpr MethodName methodNames[] = {
    {Method::FeatureAnalysis, "fa", "feature analysis only"},
    {Method::Pca, "pca", "feature analysis, then stage 1 in the shape space"},
    {Method::Full, "full", "feature analysis, stage 1, then stage 2 over the vertices"},
};

const char* toString(Method method);                           // "fa", "pca", "full"
std::optional<Method> methodFromString(std::string_view text); // nullopt for any other text
std::string methodList();                                      // "fa, pca or full"

const char* toString(Stage2Solver solver); // "gauss-newton", "lbfgs"
// "gauss-newton" (or "gn") and "lbfgs"; nullopt for any other text.
std::optional<Stage2Solver> stage2SolverFromString(std::string_view text);

// One numeric field of PredictionParameters. Exactly one of `real` and `whole` is set.
struct ParameterRange {
  const char* name;   // as in design files and reports: "lambda", "maxIterations"
  const char* option; // the CLI option ("iterations"), or nullptr where the CLI has none
  double min, max;    // the closed range of accepted values
  const char* unit;   // for help texts and spin boxes: "SD", "mm", or "" (a pure number)
  const char* help;
  double PredictionParameters::*real = nullptr;
  int PredictionParameters::*whole = nullptr;

  bool integer() const { return whole != nullptr; }
  double get(const PredictionParameters& p) const { return real ? p.*real : p.*whole; }
  void set(PredictionParameters& p, double value) const; // value: in, within the range
  double defaultValue() const { return get(PredictionParameters{}); }
  // Why `value` is not accepted ("must be from 1 to 100"), or nullopt when it is.
  std::optional<std::string> problem(double value) const;
  std::string rangeText() const; // "from 1 to 100", "from 0 to 0.99 mm"
};

// Every numeric field, in the order of PredictionParameters.
std::span<const ParameterRange> predictionParameterTable();
// The row of `name`; nullptr for a name the table does not have.
const ParameterRange* findParameterRange(std::string_view name);

// Throws std::invalid_argument naming the first field outside its range and the range
// ("s must be from 1 to 100, not 1000000000").
void checkPredictionParameters(const PredictionParameters& parameters);

} // namespace mensura
