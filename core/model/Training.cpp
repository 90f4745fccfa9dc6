#include "core/model/Training.h"

#include "core/common/InputError.h"
#include "core/common/ParallelFor.h"
#include "core/measure/Measurer.h"
#include "core/mesh/MeshTopology.h"
#include "core/model/FeatureAnalysis.h"
#include "core/model/MeasurementInference.h"
#include "core/model/Roughness.h"
#include "core/model/ShapeSpace.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mensura {
namespace {

// The name of the set in messages: the file it came from, else (a generated set) its name.
const std::string& sourceOf(const TrainingSet& set) {
  return set.source.empty() ? set.name : set.source;
}

void checkSubjects(const TrainingSet& set) {
  if (set.subjects.size() < 2)
    throw InputError(sourceOf(set), "a model needs at least two training subjects, the set has " +
                                   std::to_string(set.subjects.size()));
  if (set.measurementSet.measurements.empty())
    throw InputError(sourceOf(set), "the set defines no measurements");
  const Eigen::Index rows = set.templateMesh.vertices.rows();
  for (const TrainingSubject& s : set.subjects) {
    if (s.vertices.rows() != rows)
      throw InputError(sourceOf(set), "subject '" + s.id + "' has " + std::to_string(s.vertices.rows()) +
                                     " vertices, the template " + std::to_string(rows));
    if (!s.vertices.allFinite())
      throw InputError(sourceOf(set), "subject '" + s.id + "' has non-finite coordinates");
  }
}

// Row i: every measurement of subject i; each subject's Laplacian energy, and per vertex the
// largest bend of any subject there; in parallel.
void measureSubjects(const TrainingSet& set, const Measurer& measurer,
                     const MeshTopology& topology, int threads, const TrainingProgress& progress,
                     const CancellationToken& cancel, Eigen::MatrixXd& measurements,
                     Eigen::VectorXd& roughness, Eigen::VectorXf& bend) {
  const int n = static_cast<int>(set.subjects.size());
  measurements.resize(n, measurer.count());
  roughness.resize(n);
  std::vector<Eigen::VectorXd> bends(static_cast<std::size_t>(n));
  ParallelOptions parallel;
  parallel.threads = threads;
  parallel.cancel = cancel;
  parallel.skipAfterFailure = true;
  if (progress) parallel.progress = [&](int done, int total) { progress("measuring", done, total); };
  parallelFor(
      n,
      [&](int i) {
        const Vertices& v = set.subjects[static_cast<std::size_t>(i)].vertices;
        measurements.row(i) = measurer.measureAll(v).transpose();
        bends[std::size_t(i)] = umbrellaMagnitudes(topology, v);
        roughness(i) = bends[std::size_t(i)].squaredNorm();
      },
      parallel);
  Eigen::VectorXd largest = Eigen::VectorXd::Zero(topology.vertexCount());
  for (const Eigen::VectorXd& b : bends) largest = largest.cwiseMax(b);
  bend = largest.cast<float>();
}

// "female" or "male" when every subject's metadata says so, "mixed" when both occur, "" when
// some subject does not say.
std::string sexOfSubjects(const TrainingSet& set) {
  std::string sex;
  for (const TrainingSubject& s : set.subjects) {
    const auto it = s.metadata.find("sex");
    if (it == s.metadata.end() || (it->second != "female" && it->second != "male")) return "";
    if (sex.empty()) sex = it->second;
    else if (sex != it->second) sex = "mixed";
  }
  return sex;
}

} // namespace

Model trainModel(const TrainingSet& set, const TrainingOptions& options,
                 const TrainingProgress& progress, const CancellationToken& cancel) {
  checkSubjects(set);
  const Measurer measurer(set.templateMesh.faces, set.measurementSet);
  const MeshTopology topology(set.templateMesh.faces, set.templateMesh.vertexCount());

  Model model;
  model.name = set.name;
  model.faces = set.templateMesh.faces;
  model.measurementSet = measurer.set(); // with the up axis normalised
  model.sex = sexOfSubjects(set);
  Eigen::VectorXd roughness;
  measureSubjects(set, measurer, topology, options.threads, progress, cancel,
                  model.trainingMeasurements, roughness, model.plausibility.vertexBend);
  for (Eigen::Index i = 0; i < model.trainingMeasurements.rows(); ++i)
    for (Eigen::Index j = 0; j < model.trainingMeasurements.cols(); ++j) {
      const double value = model.trainingMeasurements(i, j);
      if (!std::isfinite(value) || value <= 0.0)
        throw InputError(sourceOf(set), "measurement '" +
                                       model.measurementSet.measurements[std::size_t(j)].name +
                                       "' is " + std::to_string(value) + " on subject '" +
                                       set.subjects[std::size_t(i)].id +
                                       "' (it must be finite and positive)");
    }
  std::sort(roughness.begin(), roughness.end());
  model.plausibility.roughness = roughness;
  model.measurementStatistics = measurementStatistics(model.trainingMeasurements);

  std::vector<const Vertices*> shapes;
  for (const TrainingSubject& s : set.subjects)
    shapes.push_back(&s.vertices);
  PrincipalComponents pc;
  try {
    pc = principalComponents(shapes, options.varianceShare, cancel);
  } catch (const std::invalid_argument& e) {
    throw InputError(sourceOf(set), e.what());
  }
  if (progress) progress("pca", 1, 1);
  model.shapeSpace = std::move(pc.space);

  const Eigen::MatrixXd normalised =
      pc.weights.array().rowwise() / model.shapeSpace.sd.transpose().array();
  PlausibilityReference& reference = model.plausibility;
  reference.leadingComponents = componentsCarrying(model.shapeSpace.sd, 0.999);
  reference.leadingMahalanobis = normalised.leftCols(reference.leadingComponents).rowwise().norm();
  std::sort(reference.leadingMahalanobis.begin(), reference.leadingMahalanobis.end());
  model.featureAnalysis = fitFeatureAnalysis(model.trainingMeasurements, normalised);
  if (progress) progress("feature analysis", 1, 1);
  return model;
}

} // namespace mensura
