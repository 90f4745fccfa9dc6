#include "core/eval/SmallTrainingSet.h"

#include "core/common/InputError.h"
#include "core/eval/Evaluation.h"
#include "core/eval/MeasurementGaussian.h"
#include "core/measure/Measurer.h"
#include "core/model/MeasurementInference.h"
#include "core/model/Training.h"

#include <algorithm>
#include <numeric>

namespace mensura::eval {

SmallSetResult runSmallTrainingSet(const TrainingSet& set, const SmallSetOptions& options) {
  if (options.typical < 3 || options.atypical < 1)
    throw std::invalid_argument("the small-set experiment needs >= 3 typical and >= 1 atypical");
  const auto sexOf = [](const TrainingSubject& s) {
    const auto it = s.metadata.find("sex");
    return it == s.metadata.end() ? std::string() : it->second;
  };
  std::string sex = options.sex;
  if (sex.empty()) {
    int men = 0, women = 0;
    for (const TrainingSubject& s : set.subjects) {
      men += sexOf(s) == "male";
      women += sexOf(s) == "female";
    }
    if (men + women == 0)
      throw InputError(set.name, "the small-set experiment needs \"sex\" in the subjects' metadata");
    sex = men >= women ? "male" : "female";
  }
  std::vector<int> ofSex;
  for (std::size_t i = 0; i < set.subjects.size(); ++i)
    if (sexOf(set.subjects[i]) == sex) ofSex.push_back(int(i));
  if (int(ofSex.size()) < options.typical + options.atypical)
    throw InputError(set.name, "has " + std::to_string(ofSex.size()) + " " + sex +
                                   " subjects; the small-set experiment needs " +
                                   std::to_string(options.typical + options.atypical));

  // Rank the subjects of that sex by how unusual their measurements are.
  const Measurer measurer(set.templateMesh.faces, set.measurementSet);
  Eigen::MatrixXd values(Eigen::Index(ofSex.size()), measurer.count());
  parallelFor(int(ofSex.size()), options.threads, [&](int i) {
    values.row(i) = measurer.measureAll(set.subjects[std::size_t(ofSex[std::size_t(i)])].vertices)
                        .transpose();
  });
  const MeasurementGaussian gaussian(measurementStatistics(values));
  std::vector<std::pair<double, int>> ranked;
  for (std::size_t i = 0; i < ofSex.size(); ++i)
    ranked.emplace_back(gaussian.mahalanobis(values.row(Eigen::Index(i)).transpose()), ofSex[i]);
  std::sort(ranked.begin(), ranked.end());

  SmallSetResult result;
  result.setName = set.name;
  result.sex = sex;
  std::vector<int> training;
  for (int i = 0; i < options.typical; ++i) {
    training.push_back(ranked[std::size_t(i)].second);
    result.trainingIds.push_back(set.subjects[std::size_t(ranked[std::size_t(i)].second)].id);
    result.trainingMahalanobis.push_back(ranked[std::size_t(i)].first);
  }
  const TrainingSet small = subsetOf(set, training);
  TrainingOptions trainingOptions;
  trainingOptions.threads = options.threads;
  const auto model = std::make_shared<const Model>(trainModel(small, trainingOptions));
  const bool withSgplvm =
      std::find(options.methods.begin(), options.methods.end(), Method::Sgplvm) !=
      options.methods.end();
  SharedGplvmOptions gplvmOptions = options.sgplvm;
  gplvmOptions.latentDimensions = std::min(gplvmOptions.latentDimensions, options.typical - 1);
  const auto sgplvm = withSgplvm ? trainSgplvm(model, small, gplvmOptions,
                                               options.sgplvmVarianceShare)
                                 : nullptr;
  const MethodSuite suite(model, options.methods, sgplvm);

  result.measurements = model->measurementSet.measurements;
  result.methods = options.methods;
  result.faces = model->faces;
  result.up = model->measurementSet.up;
  result.front = model->measurementSet.front;
  result.run.protocol = {Protocol::Kind::Real, 0.0};
  result.run.parameters = options.parameters;
  const MeasurementGaussian trainingGaussian(model->measurementStatistics);
  for (int k = 0; k < options.atypical; ++k) {
    const auto& [distance, index] = ranked[ranked.size() - 1 - std::size_t(k)];
    (void)distance;
    const TrainingSubject& subject = set.subjects[std::size_t(index)];
    result.testIds.push_back(subject.id);
    result.truths.push_back(subject.vertices);
    const Eigen::VectorXd x = suite.measurer().measureAll(subject.vertices);
    Targets targets;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      targets.emplace_back(x(i));
    result.run.inputs.push_back({"subject " + subject.id, targets, trainingGaussian.mahalanobis(x)});
  }
  result.run.outcomes.resize(result.run.inputs.size());
  parallelFor(options.atypical, options.threads, [&](int k) {
    const SurfaceDistance surface(result.truths[std::size_t(k)], model->faces);
    result.run.outcomes[std::size_t(k)] =
        suite.run(result.run.inputs[std::size_t(k)].targets, options.parameters,
                  &result.truths[std::size_t(k)], &surface, true);
  });
  return result;
}

} // namespace mensura::eval
