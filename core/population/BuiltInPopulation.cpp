#include "core/population/BuiltInPopulation.h"

#include "core/io/ModelFile.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <system_error>

namespace mensura {

namespace fs = std::filesystem;

synth::SyntheticOptions builtInPopulationOptions(synth::SexMix sex) {
  synth::SyntheticOptions options;
  options.subjects = 200;
  options.seed = 1;
  options.sex = sex;
  options.resolution = synth::Resolution::Medium;
  return options;
}

const char* toString(synth::SexMix sex) {
  switch (sex) {
  case synth::SexMix::Female: return "female";
  case synth::SexMix::Male: return "male";
  case synth::SexMix::Mixed: return "mixed";
  }
  return "mixed";
}

std::optional<synth::SexMix> sexMixFromString(const std::string& text) {
  for (const synth::SexMix s : {synth::SexMix::Female, synth::SexMix::Male, synth::SexMix::Mixed})
    if (text == toString(s)) return s;
  return std::nullopt;
}

std::string builtInPopulationKey(synth::SexMix sex) {
  const synth::SyntheticOptions o = builtInPopulationOptions(sex);
  return std::string(synth::syntheticGeneratorVersion()) + "|mensura=" + MENSURA_VERSION +
         "|subjects=" + std::to_string(o.subjects) + "|seed=" + std::to_string(o.seed) +
         "|sex=" + toString(o.sex) + "|resolution=" + synth::toString(o.resolution);
}

fs::path defaultModelCacheDirectory() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return fs::path(xdg) / "mensura" / "models";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "mensura" / "models";
  return {};
}

namespace {

// FNV-1a: a stable short name for a key (not a defence against anyone).
std::string hashOf(const std::string& key) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : key) h = (h ^ c) * 1099511628211ull;
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string cachePrefix(synth::SexMix sex) {
  return std::string("builtin-") + toString(sex) + "-";
}

void removeOtherVersions(const fs::path& kept, synth::SexMix sex) {
  std::error_code error;
  const std::string prefix = cachePrefix(sex);
  for (const fs::directory_entry& e : fs::directory_iterator(kept.parent_path(), error)) {
    const std::string name = e.path().filename().string();
    if (e.path() != kept && name.rfind(prefix, 0) == 0 && e.path().extension() == modelFileExtension)
      fs::remove(e.path(), error);
  }
}

} // namespace

std::string builtInPopulationName(synth::SexMix sex) {
  return std::string("Mensura built-in population (") +
         (sex == synth::SexMix::Female ? "women" : sex == synth::SexMix::Male ? "men" : "women and men") +
         ")";
}

fs::path builtInModelCacheFile(const fs::path& cacheDirectory, synth::SexMix sex) {
  return cacheDirectory / (cachePrefix(sex) + hashOf(builtInPopulationKey(sex)) + modelFileExtension);
}

std::shared_ptr<const Model> builtInModel(synth::SexMix sex, const fs::path& cacheDirectory,
                                          const TrainingProgress& progress,
                                          const CancellationToken& cancel) {
  // One maker at a time in a process, so that two threads asking for the same model make it once.
  static std::mutex making;
  const std::lock_guard lock(making);
  const fs::path cache = cacheDirectory.empty() ? fs::path() : builtInModelCacheFile(cacheDirectory, sex);
  std::error_code error;
  if (!cache.empty() && fs::is_regular_file(cache, error)) {
    try {
      return std::make_shared<const Model>(readModel(cache));
    } catch (const std::exception&) {
      // A damaged cache is not the user's problem: make the model again and replace it.
    }
  }
  synth::SyntheticOptions options = builtInPopulationOptions(sex);
  options.cancel = cancel;
  if (progress) options.progress = [&](int done, int total) { progress("generating", done, total); };
  TrainingSet set = synth::generateSyntheticPopulation(options);
  set.name = builtInPopulationName(sex);
  auto model = std::make_shared<const Model>(trainModel(set, {}, progress, cancel));
  if (!cache.empty()) {
    try {
      fs::create_directories(cacheDirectory);
      writeModel(cache, *model);
      removeOtherVersions(cache, sex);
    } catch (const std::exception&) {
      // Not cached: the next start makes it again, which is slow but correct.
    }
  }
  return model;
}

} // namespace mensura
