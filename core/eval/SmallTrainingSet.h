#pragma once
// Paper §5.3's last experiment: train on a few typical bodies of one sex and predict bodies far
// from them. The subjects of that sex are ranked by the Mahalanobis distance of their
// measurements from the Gaussian of all of them; the `typical` nearest train (paper: 35 men),
// the `atypical` farthest are measured digitally and predicted (paper: 5) with l = 3 and s = 10.
// The predicted bodies are kept for the picture strip (paper Fig. 8: truth, ours, SGPLVM, fa).

#include "core/eval/EvaluationResult.h"
#include "core/eval/SharedGplvm.h"
#include "core/model/TrainingSet.h"

#include <string>
#include <vector>

namespace mensura::eval {

struct SmallSetOptions {
  int typical = 35;
  int atypical = 5;
  std::string sex; // "male" / "female"; empty: the sex with more subjects (men on a tie)
  PredictionParameters parameters = defaultParameters();
  std::vector<Method> methods = {Method::Full, Method::Sgplvm, Method::FeatureAnalysis};
  SharedGplvmOptions sgplvm;
  double sgplvmVarianceShare = 0.999;
  int threads = 0;

  static PredictionParameters defaultParameters() {
    PredictionParameters p;
    p.l = 3.0;
    p.s = 10;
    return p;
  }
};

struct SmallSetResult {
  std::string setName;
  std::string sex;
  std::vector<std::string> trainingIds;
  std::vector<double> trainingMahalanobis; // of each training subject, ascending
  std::vector<std::string> testIds;
  std::vector<Vertices> truths; // of the test subjects
  std::vector<MeasurementDefinition> measurements;
  std::vector<Method> methods;
  ProtocolRun run; // protocol `real` on the test subjects; outcomes keep their vertices
  Faces faces;
  Eigen::Vector3d up = Eigen::Vector3d::UnitY(), front = Eigen::Vector3d::UnitZ();
};

// Throws InputError when the set has too few subjects of the sex (typical + atypical) or no
// "sex" metadata while options.sex is empty.
SmallSetResult runSmallTrainingSet(const TrainingSet& set, const SmallSetOptions& options = {});

} // namespace mensura::eval
