#pragma once
// The built-in population: the synthetic template built once at a resolution, then one subject
// per sampled ANSUR II measurement vector (SubjectSampler), fitted by BodyFitter. Every subject
// shares the template's faces. Deterministic for a seed, whatever the thread count.

#include "core/common/Cancellation.h"
#include "core/io/TrainingSetFile.h"
#include "core/population/synthetic/SubjectSampler.h"

#include <cstdint>
#include <memory>
#include <string>

namespace mensura::synth {

enum class Resolution { Low, Medium, High };
// Triangles of the template at a resolution: low 12,000, medium 48,000 (24k vertices), high
// 60,000 (as in the paper).
int faceBudget(Resolution r);
const char* toString(Resolution r);

enum class SexMix { Mixed, Male, Female };

struct SyntheticOptions {
  int subjects = 100;
  std::uint64_t seed = 1;
  SexMix sex = SexMix::Mixed; // mixed: even subjects women, odd men
  Resolution resolution = Resolution::Medium;
  int threads = 0;            // 0: one per core
  LoadProgress progress;      // optional: subjects done of total; called from the workers,
                              // one call at a time, done increasing
  CancellationToken cancel;
};

struct SyntheticReport {
  double secondsTemplate = 0, secondsSubjects = 0;
  std::vector<Sex> sexes;       // per subject
  Eigen::MatrixXd measurements; // subjects x measurementSet.measurements
  double worstFitError = 0;     // relative, over all subjects and fitted targets
  std::string worstFitMeasurement;
};

// The sex of subject i under a mix.
Sex sexOf(SexMix mix, int i);

// A version string of the generator; change it with any change to the template, the sampler
// or the fitter (the GUI's model cache keys on it).
const char* syntheticGeneratorVersion();

// The template at a resolution, built once per process and kept (thread-safe).
std::shared_ptr<const BodyTemplate> sharedBodyTemplate(Resolution r,
                                                       const CancellationToken& cancel = {});

// options: in; report: out, optional. Throws Cancelled if cancelled.
TrainingSet generateSyntheticPopulation(const SyntheticOptions& options,
                                        SyntheticReport* report = nullptr);

} // namespace mensura::synth
