#include "core/eval/AnsurSample.h"

#include "core/common/InputError.h"
#include "core/io/CsvTable.h"
#include "core/io/MeasurementTargetsFile.h"
#include "core/population/makehuman/Random.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mensura::eval {

std::vector<bool> ansurMapped(const MeasurementSet& set) {
  std::vector<bool> mapped;
  for (const MeasurementDefinition& m : set.measurements)
    mapped.push_back(!ansurColumnOf(m).empty());
  return mapped;
}

namespace {

// `count` distinct data rows of `table`, in a seeded shuffled order.
std::vector<std::size_t> pickRows(const CsvTable& table, int count, makehuman::Random& random) {
  if (std::size_t(count) > table.rowCount())
    throw InputError(table.source(), "has " + std::to_string(table.rowCount()) +
                                         " rows, fewer than the " + std::to_string(count) +
                                         " asked for");
  std::vector<std::size_t> rows(table.rowCount());
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  for (std::size_t i = 0; i < std::size_t(count); ++i) { // partial Fisher-Yates
    const std::size_t j = i + std::size_t(random.nextU64() % (rows.size() - i));
    std::swap(rows[i], rows[j]);
  }
  rows.resize(std::size_t(count));
  return rows;
}

} // namespace

std::vector<AnsurSample> sampleAnsurRows(const std::filesystem::path& folder,
                                         const MeasurementSet& set, double femaleShare, int count,
                                         std::uint64_t seed) {
  const std::vector<bool> mapped = ansurMapped(set);
  if (std::none_of(mapped.begin(), mapped.end(), [](bool b) { return b; }))
    throw InputError(folder.string(), "no measurement of the set has an ANSUR II column");
  const int women = int(std::lround(std::clamp(femaleShare, 0.0, 1.0) * count));
  makehuman::Random random(seed);
  std::vector<AnsurSample> samples;
  const auto take = [&](const char* file, const char* sex, int n) {
    if (n <= 0) return;
    const CsvTable table = CsvTable::read(folder / file);
    for (const std::size_t row : pickRows(table, n, random)) {
      AnsurSample s;
      s.source = std::string(file) + " row " + std::to_string(row + 1);
      s.sex = sex;
      s.targets = targetsFromCsvRow(table, row, set);
      samples.push_back(std::move(s));
    }
  };
  take("ANSUR II FEMALE Public.csv", "female", women);
  take("ANSUR II MALE Public.csv", "male", count - women);
  return samples;
}

} // namespace mensura::eval
