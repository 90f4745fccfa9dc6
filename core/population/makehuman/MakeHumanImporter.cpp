#include "core/population/makehuman/MakeHumanImporter.h"

#include "core/common/InputError.h"
#include "core/common/Limits.h"
#include "core/measure/Measurer.h"
#include "core/population/makehuman/Hm08MeasurementSet.h"
#include "core/population/makehuman/MorphModel.h"

#include <chrono>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace mensura::makehuman {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f", v);
  return buffer;
}

std::string subjectId(int index, Sex sex) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "mh%04d-%s", index + 1, toString(sex));
  return buffer;
}

std::map<std::string, std::string> metadataOf(const AdultSubject& s) {
  const MacroSettings& m = s.macros;
  std::map<std::string, std::string> meta{
      {"sex", toString(s.sex)},
      {"age", number(s.ageYears)},
      {"makehuman.gender", number(m.gender)},
      {"makehuman.age", number(m.age)},
      {"makehuman.muscle", number(m.muscle)},
      {"makehuman.weight", number(m.weight)},
      {"makehuman.height", number(m.height)},
      {"makehuman.proportions", number(m.proportions)},
      {"makehuman.african", number(m.african)},
      {"makehuman.asian", number(m.asian)},
      {"makehuman.caucasian", number(m.caucasian)},
  };
  if (s.sex == Sex::Female) {
    meta["makehuman.breastsize"] = number(m.breastSize);
    meta["makehuman.breastfirmness"] = number(m.breastFirmness);
  }
  const std::vector<DetailModifier>& modifiers = detailModifiers();
  for (std::size_t k = 0; k < modifiers.size(); ++k)
    if (s.modifierValues[k] != 0.0)
      meta["makehuman." + modifiers[k].name] = number(s.modifierValues[k]);
  return meta;
}

} // namespace

TrainingSet importMakeHuman(const MakeHumanImportOptions& options, MakeHumanImportReport* report) {
  if (options.subjects < 1 ||
      static_cast<std::size_t>(options.subjects) > defaultLimits.maxSubjects)
    throw std::invalid_argument("import-makehuman: the number of subjects must be 1.." +
                                std::to_string(defaultLimits.maxSubjects));
  const Clock::time_point start = Clock::now();
  MorphModel model(options.dataDir);
  const TriangleMesh& base = model.base().body;
  if (base.vertexCount() != hm08BodyVertexCount)
    throw InputError((options.dataDir / "base.obj").string(),
                     "its body has " + std::to_string(base.vertexCount()) +
                         " vertices; the hm08 landmarks are defined for " +
                         std::to_string(hm08BodyVertexCount));

  TrainingSet set;
  set.name = "makehuman-hm08-seed" + std::to_string(options.seed);
  set.templateMesh = base;
  set.measurementSet = hm08MeasurementSet(model.base());

  // Draw every subject first, so that each target file is parsed once.
  const AdultSampler sampler(options.seed, options.detailModifiers);
  std::vector<AdultSubject> drawn;
  std::set<std::string> needed;
  for (int i = 0; i < options.subjects; ++i) {
    const Sex sex = options.sex ? *options.sex : (i % 2 == 0 ? Sex::Female : Sex::Male);
    drawn.push_back(sampler.subject(i, sex));
    for (const WeightedTarget& w : drawn.back().targetWeights())
      needed.insert(w.name);
  }
  for (const std::string& name : model.load({needed.begin(), needed.end()}))
    if (!isNeutralMacroTarget(name))
      throw InputError((options.dataDir / "targets" / (name + ".target.gz")).string(),
                       "missing: neither " + name + ".target nor " + name +
                           ".target.gz exists, and the sampled bodies need it");
  const double loading = secondsSince(start);

  const Clock::time_point building = Clock::now();
  const Measurer measurer(base.faces, set.measurementSet);
  Eigen::MatrixXd values(options.subjects, measurer.count());
  std::vector<Sex> sexes;
  for (int i = 0; i < options.subjects; ++i) {
    options.cancel.throwIfCancelled();
    TrainingSubject subject;
    subject.id = subjectId(i, drawn[i].sex);
    subject.vertices = model.morph(drawn[i].targetWeights());
    subject.metadata = metadataOf(drawn[i]);
    values.row(i) = measurer.measureAll(subject.vertices).transpose();
    sexes.push_back(drawn[i].sex);
    set.subjects.push_back(std::move(subject));
    if (options.progress) options.progress(i + 1, options.subjects);
  }
  if (report) {
    report->targetsParsed = model.targetCount();
    report->secondsLoading = loading;
    report->secondsBuilding = secondsSince(building);
    report->sexes = std::move(sexes);
    report->measurements = std::move(values);
  }
  return set;
}

} // namespace mensura::makehuman
