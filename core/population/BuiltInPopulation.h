#pragma once
// The populations Mensura ships: synthetic adults made by its own code (no download), women,
// men or both, trained into models and cached on disk, so that the designer and the CLI start
// on the same bodies and only the first start pays for generating them (about a minute each).

#include "core/common/Cancellation.h"
#include "core/model/Model.h"
#include "core/model/Training.h"
#include "core/population/synthetic/SyntheticPopulation.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace mensura {

// 200 subjects of the sex at medium resolution (24k vertices), seed 1: many PCA modes, and a
// couple of minutes to make on two cores.
synth::SyntheticOptions builtInPopulationOptions(synth::SexMix sex);

// Changes whenever the population or the model trained from it would (the generator's version,
// the options, Mensura's version): the cache key.
std::string builtInPopulationKey(synth::SexMix sex);

// "female", "male", "mixed"; and back (nullopt for anything else).
const char* toString(synth::SexMix sex);
std::optional<synth::SexMix> sexMixFromString(const std::string& text);

// Where models are cached: $XDG_CACHE_HOME/mensura/models, else ~/.cache/mensura/models; empty
// when neither is set (then nothing is cached).
std::filesystem::path defaultModelCacheDirectory();

// "Mensura built-in population (men)": the set's and so the model's name.
std::string builtInPopulationName(synth::SexMix sex);

// The cache file of a sex's built-in model in `cacheDirectory`, shared by the CLI and the
// designer.
std::filesystem::path builtInModelCacheFile(const std::filesystem::path& cacheDirectory,
                                            synth::SexMix sex);

// The trained built-in model of `sex`: read from cacheDirectory when its file is there and
// sound, else generated, trained and written there (replacing other versions' built-in models of
// that sex, ~70 MB each). An empty cacheDirectory caches nothing. progress: in, optional, the
// step ("generating", then the training steps) and how far it is; called on this thread or the
// generator's workers, one call at a time. Throws Cancelled; a cache that cannot be written is
// not an error (the model is returned).
std::shared_ptr<const Model> builtInModel(synth::SexMix sex,
                                          const std::filesystem::path& cacheDirectory,
                                          const TrainingProgress& progress = {},
                                          const CancellationToken& cancel = {});

} // namespace mensura
