#include "core/population/synthetic/SyntheticPopulation.h"

#include "core/common/ParallelFor.h"
#include "core/measure/Measurer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

namespace mensura::synth {

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

} // namespace

int faceBudget(Resolution r) {
  switch (r) {
  case Resolution::Low: return 12000;
  case Resolution::Medium: return 48000;
  case Resolution::High: return 60000;
  }
  return 48000;
}

const char* toString(Resolution r) {
  return r == Resolution::Low ? "low" : r == Resolution::High ? "high" : "medium";
}

Sex sexOf(SexMix mix, int i) {
  if (mix == SexMix::Male) return Sex::Male;
  if (mix == SexMix::Female) return Sex::Female;
  return i % 2 == 0 ? Sex::Female : Sex::Male;
}

const char* syntheticGeneratorVersion() { return "synth-9"; }

std::shared_ptr<const BodyTemplate> sharedBodyTemplate(Resolution r,
                                                       const CancellationToken& cancel) {
  static std::mutex mutex;
  static std::map<Resolution, std::shared_ptr<const BodyTemplate>> cache;
  const std::lock_guard lock(mutex);
  auto& slot = cache[r];
  if (!slot) slot = std::make_shared<const BodyTemplate>(buildBodyTemplate(faceBudget(r), cancel));
  return slot;
}

TrainingSet generateSyntheticPopulation(const SyntheticOptions& options,
                                        SyntheticReport* report) {
  const auto start = std::chrono::steady_clock::now();
  const std::shared_ptr<const BodyTemplate> t = sharedBodyTemplate(options.resolution, options.cancel);
  const BodyFitter fitter(*t);
  const double secondsTemplate = seconds(start);

  TrainingSet set;
  set.name = "Mensura built-in population";
  set.templateMesh = t->mesh;
  set.measurementSet = t->measurementSet;
  const int n = std::max(options.subjects, 0);
  set.subjects.resize(std::size_t(n));
  std::vector<FitReport> fits(static_cast<std::size_t>(n));
  const SubjectSampler sampler(options.seed);
  std::atomic<int> done{0};
  std::mutex progressMutex;
  int reported = 0;
  const auto subjectStart = std::chrono::steady_clock::now();
  parallelFor(n, options.threads, [&](int i) {
    options.cancel.throwIfCancelled();
    const Sex sex = sexOf(options.sex, i);
    const SampledSubject s = sampler.subject(i, sex);
    TrainingSubject& subject = set.subjects[std::size_t(i)];
    char id[32];
    std::snprintf(id, sizeof id, "synth-%05d", i);
    subject.id = id;
    subject.vertices = fitter.fit(s.targets, &fits[std::size_t(i)]);
    subject.metadata["sex"] = makehuman::toString(sex);
    subject.metadata["seed"] = std::to_string(options.seed);
    ++done;
    if (options.progress) {
      // Under the lock, so calls never overlap and `done` never goes back.
      const std::lock_guard lock(progressMutex);
      const int finished = done.load();
      if (finished > reported) options.progress(reported = finished, n);
    }
  });
  options.cancel.throwIfCancelled();
  if (report) {
    report->secondsTemplate = secondsTemplate;
    report->secondsSubjects = seconds(subjectStart);
    report->sexes.clear();
    const Measurer measurer(set.templateMesh.faces, set.measurementSet);
    report->measurements.resize(n, Eigen::Index(set.measurementSet.measurements.size()));
    for (int i = 0; i < n; ++i) {
      report->sexes.push_back(sexOf(options.sex, i));
      report->measurements.row(i) = measurer.measureAll(set.subjects[std::size_t(i)].vertices).transpose();
      if (fits[std::size_t(i)].worstRelativeError > report->worstFitError) {
        report->worstFitError = fits[std::size_t(i)].worstRelativeError;
        report->worstFitMeasurement = fits[std::size_t(i)].worstMeasurement;
      }
    }
  }
  return set;
}

} // namespace mensura::synth
