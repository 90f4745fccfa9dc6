#include "core/fit/PredictionParameterTable.h"

#include "core/common/NumberText.h"

#include <cmath>
#include <stdexcept>

namespace mensura {
namespace {

using P = PredictionParameters;

// The ranges: wide enough for every experiment of the paper and the evaluation, narrow enough
// that no accepted value makes a prediction fail or run without end (s and the iteration limit
// multiply: 100 relinearisations of at most 10,000 iterations each).
const ParameterRange table[] = {
    {"l", "l", 0.1, 100.0, "SD",
     "clamp of the normalised PCA weights, in standard deviations of the training set", &P::l},
    {"lambda", "lambda", 0.0, 0.99, "",
     "weight of the smoothness energy in stage 2 (1 would ignore the measurements)", &P::lambda},
    {"s", "s", 1, 100, "", "relinearisations (geodesic paths, hulls) per stage", nullptr, &P::s},
    {"maxIterations", "iterations", 0, 10000, "", "iteration limit per optimisation", nullptr,
     &P::maxIterations},
    {"gradientTolerance", "gradient-tolerance", 0.0, 1.0, "",
     "stop an optimisation once |gradient| / E(start) is below this (the paper's 1e-8)",
     &P::gradientTolerance},
    {"relativeEnergyTolerance", "energy-tolerance", 0.0, 1.0, "",
     "stop once the energy's relative change is below this (the paper's 1e8 machine epsilon)",
     &P::relativeEnergyTolerance},
    {"lengthTolerance", "length-tolerance", 0.0, 100.0, "mm",
     "also stop once an iteration moves no given length by more than this + misfit-share x the "
     "largest misfit; not in the paper",
     &P::lengthTolerance},
    {"misfitShare", "misfit-share", 0.0, 1.0, "", "see length-tolerance", &P::misfitShare},
    {"stage1MeshInterval", nullptr, 0, 1000, "",
     "stage-1 progress carries a new mesh every this many iterations (0: start and end only)",
     nullptr, &P::stage1MeshInterval},
};

} // namespace

const char* toString(Method method) {
  for (const MethodName& m : methodNames)
    if (m.method == method) return m.name;
  return "?";
}

std::optional<Method> methodFromString(std::string_view text) {
  for (const MethodName& m : methodNames)
    if (text == m.name) return m.method;
  return std::nullopt;
}

std::string methodList() {
  std::string list;
  const std::size_t n = std::size(methodNames);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) list += i + 1 == n ? " or " : ", ";
    list += methodNames[i].name;
  }
  return list;
}

const char* toString(Stage2Solver solver) {
  return solver == Stage2Solver::GaussNewton ? "gauss-newton" : "lbfgs";
}

std::optional<Stage2Solver> stage2SolverFromString(std::string_view text) {
  if (text == "gauss-newton" || text == "gn") return Stage2Solver::GaussNewton;
  if (text == "lbfgs") return Stage2Solver::Lbfgs;
  return std::nullopt;
}

void ParameterRange::set(PredictionParameters& p, double value) const {
  if (real)
    p.*real = value;
  else
    p.*whole = static_cast<int>(value);
}

std::string ParameterRange::rangeText() const {
  std::string text = "from " + shortNumber(min) + " to " + shortNumber(max);
  if (*unit) text += std::string(" ") + unit;
  return text;
}

std::optional<std::string> ParameterRange::problem(double value) const {
  if (!std::isfinite(value) || value < min || value > max ||
      (integer() && value != std::floor(value)))
    return std::string("must be ") + (integer() ? "a whole number " : "") + rangeText();
  return std::nullopt;
}

std::span<const ParameterRange> predictionParameterTable() {
  return table;
}

const ParameterRange* findParameterRange(std::string_view name) {
  for (const ParameterRange& row : table)
    if (name == row.name) return &row;
  return nullptr;
}

void checkPredictionParameters(const PredictionParameters& parameters) {
  if (!methodFromString(toString(parameters.method)))
    throw std::invalid_argument("the method must be " + methodList());
  for (const ParameterRange& row : table) {
    const double value = row.get(parameters);
    if (const auto why = row.problem(value))
      throw std::invalid_argument(std::string(row.name) + " " + *why + ", not " +
                                  shortNumber(value));
  }
}

} // namespace mensura
