#pragma once
// The prediction parameters as command-line options, for every subcommand that predicts
// (predict, bench --suite pipeline): --method, --solver, --paper-stop and one option per row
// of core's parameter table (core/fit/PredictionParameterTable.h), each with its range and
// default in --help and refused outside that range.

#include "CommandLine.h"

#include "core/fit/Prediction.h"

namespace mensura::cli {

// cl: in/out, gets the options.
void addPredictionOptions(CommandLine& cl);

// The parameters given on `cl` (the struct's defaults for those not given). Throws UsageError
// naming the option and its range: "--s must be a whole number from 1 to 100, not '1e9'".
PredictionParameters predictionParametersFrom(const CommandLine& cl);

} // namespace mensura::cli
