#pragma once
// Compares a sampled population's measurements with ANSUR II, per sex: mean and SD of every
// measurement that maps to an ANSUR II column (the right side where a left one also exists),
// ANSUR's from its public CSVs ("ANSUR II MALE Public.csv", "ANSUR II FEMALE Public.csv").

#include "core/measure/MeasurementDefinition.h"
#include "core/population/makehuman/AdultSampler.h"

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace mensura::makehuman {

struct SampleStatistics {
  int count = 0;
  double mean = 0;
  double sd = 0; // sample SD (n - 1)
};

struct AnsurComparisonRow {
  std::string measurement; // set measurement name
  std::string ansurColumn;
  Sex sex = Sex::Female;
  SampleStatistics population, ansur;
};

// set:      in, the measurements (names and ANSUR columns)
// values:   in, subjects x set.measurements, mm
// sexes:    in, one per subject
// ansurDir: in, the folder with the two ANSUR II CSV files
// Throws InputError if a CSV is missing or malformed, or lacks a column the set maps to.
std::vector<AnsurComparisonRow> compareWithAnsur(const MeasurementSet& set,
                                                 const Eigen::MatrixXd& values,
                                                 const std::vector<Sex>& sexes,
                                                 const std::filesystem::path& ansurDir);

// The rows as a Markdown table (per sex: mean, SD, ANSUR mean, SD, differences in %).
std::string comparisonMarkdown(const std::vector<AnsurComparisonRow>& rows);

} // namespace mensura::makehuman
