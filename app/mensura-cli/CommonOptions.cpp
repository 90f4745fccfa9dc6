#include "CommonOptions.h"

#include "core/population/BuiltInPopulation.h"

namespace mensura::cli {

std::uint64_t seedOption(const CommandLine& cl) {
  const double seed = cl.number("seed");
  if (seed < 0 || seed > 9.0e15 || seed != static_cast<double>(static_cast<long long>(seed)))
    throw UsageError("--seed must be a whole number from 0 to 9e15");
  return static_cast<std::uint64_t>(seed);
}

synth::SexMix sexOption(const CommandLine& cl) {
  const std::string text = cl.text("sex");
  const auto sex = sexMixFromString(text);
  if (!sex) throw UsageError("--sex must be female, male or mixed, not '" + text + "'");
  return *sex;
}

} // namespace mensura::cli
