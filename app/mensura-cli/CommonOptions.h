#pragma once
// Options several subcommands share, read and checked in one place: --seed and --sex.

#include "CommandLine.h"
#include "core/population/synthetic/SyntheticPopulation.h"

#include <cstdint>

namespace mensura::cli {

// --seed: a whole number from 0 to 9e15 (exact in a double, as the option is read), else
// UsageError.
std::uint64_t seedOption(const CommandLine& cl);

// --sex: female, male or mixed, else UsageError naming the three.
synth::SexMix sexOption(const CommandLine& cl);

} // namespace mensura::cli
