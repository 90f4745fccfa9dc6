#include "core/eval/ManikinFamily.h"

#include "core/common/InputError.h"
#include "core/io/AtomicFile.h"
#include "core/io/MeshFile.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace mensura {

ManikinFamily manikinTargets(const Model& model, const ManikinRequest& request) {
  const int k = int(request.keys.size());
  if (k == 0) throw std::invalid_argument("choose at least one key measurement");
  // Every key checked before any is read: the covariance pairs each key with all the others.
  for (const int i : request.keys)
    if (i < 0 || i >= model.measurementCount())
      throw std::invalid_argument("key measurement " + std::to_string(i) + " is not in the model");
  Eigen::VectorXd mean(k);
  Eigen::MatrixXd covariance(k, k);
  for (int a = 0; a < k; ++a) {
    const int i = request.keys[std::size_t(a)];
    mean[a] = model.measurementStatistics.mean[i];
    for (int b = 0; b < k; ++b)
      covariance(a, b) = model.measurementStatistics.covariance(i, request.keys[std::size_t(b)]);
  }
  return boundaryManikins(mean, covariance, request.coverage, request.layout);
}

std::vector<Manikin> predictManikins(const Predictor& predictor, const ManikinRequest& request,
                                     const std::function<void(int, int)>& progress,
                                     const CancellationToken& cancel) {
  const Model& model = predictor.model();
  const ManikinFamily family = manikinTargets(model, request);
  std::vector<Manikin> manikins;
  const int count = int(family.values.rows());
  for (int body = 0; body < count; ++body) {
    cancel.throwIfCancelled();
    Manikin m;
    m.name = family.names[std::size_t(body)];
    m.targets.assign(std::size_t(model.measurementCount()), std::nullopt);
    for (std::size_t a = 0; a < request.keys.size(); ++a)
      m.targets[std::size_t(request.keys[a])] = family.values(body, Eigen::Index(a));
    m.result = predictor.predict(m.targets, {}, {}, cancel);
    manikins.push_back(std::move(m));
    if (progress) progress(body + 1, count);
  }
  return manikins;
}

std::vector<std::filesystem::path> writeManikins(const std::filesystem::path& folder,
                                                 const Model& model,
                                                 const std::vector<Manikin>& manikins,
                                                 const ManikinRequest& request,
                                                 const std::string& format) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw InputError(folder.string(), "cannot be created: " + error.message());
  std::vector<std::filesystem::path> files;
  std::ostringstream csv;
  csv << "manikin,file,placement,coverage";
  for (const int i : request.keys)
    csv << ",target_" << model.measurementSet.measurements[std::size_t(i)].name;
  for (const MeasurementDefinition& m : model.measurementSet.measurements) csv << "," << m.name;
  csv << "\n";
  csv.setf(std::ios::fixed);
  csv.precision(3);
  for (std::size_t b = 0; b < manikins.size(); ++b) {
    char name[32];
    std::snprintf(name, sizeof name, "manikin-%02d.%s", int(b + 1), format.c_str());
    writeMesh(folder / name, {manikins[b].result.vertices, model.faces});
    files.push_back(folder / name);
    csv << b + 1 << "," << name << "," << manikins[b].name << "," << request.coverage;
    for (const int i : request.keys) csv << "," << *manikins[b].targets[std::size_t(i)];
    for (const MeasurementOutcome& o : manikins[b].result.measurements) csv << "," << o.achieved;
    csv << "\n";
  }
  writeFileAtomically(folder / "manikins.csv", csv.str());
  files.push_back(folder / "manikins.csv");
  return files;
}

} // namespace mensura
