#include "core/population/makehuman/AnsurComparison.h"

#include "core/io/CsvTable.h"
#include "core/io/MeasurementTargetsFile.h"

#include <cmath>
#include <cstdio>
#include <map>

namespace mensura::makehuman {
namespace {

SampleStatistics statistics(const std::vector<double>& x) {
  SampleStatistics s;
  s.count = static_cast<int>(x.size());
  if (x.empty()) return s;
  for (double v : x)
    s.mean += v;
  s.mean /= static_cast<double>(x.size());
  double ss = 0;
  for (double v : x)
    ss += (v - s.mean) * (v - s.mean);
  s.sd = x.size() > 1 ? std::sqrt(ss / static_cast<double>(x.size() - 1)) : 0.0;
  return s;
}

bool hasRightTwin(const MeasurementSet& set, const std::string& name) {
  const std::string suffix = "_left";
  return name.size() > suffix.size() && name.ends_with(suffix) &&
         set.indexOf(name.substr(0, name.size() - suffix.size()) + "_right") >= 0;
}

std::string percent(double a, double b) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%+.1f%%", b != 0 ? 100.0 * (a / b - 1.0) : 0.0);
  return buffer;
}

} // namespace

std::vector<AnsurComparisonRow> compareWithAnsur(const MeasurementSet& set,
                                                 const Eigen::MatrixXd& values,
                                                 const std::vector<Sex>& sexes,
                                                 const std::filesystem::path& ansurDir) {
  std::vector<AnsurComparisonRow> rows;
  for (Sex sex : {Sex::Female, Sex::Male}) {
    const CsvTable table = CsvTable::read(
        ansurDir / (sex == Sex::Male ? "ANSUR II MALE Public.csv" : "ANSUR II FEMALE Public.csv"));
    for (int m = 0; m < static_cast<int>(set.measurements.size()); ++m) {
      const MeasurementDefinition& d = set.measurements[m];
      if (d.ansurColumn.empty() || hasRightTwin(set, d.name)) continue;
      std::vector<double> ours, theirs;
      for (int i = 0; i < static_cast<int>(sexes.size()); ++i)
        if (sexes[i] == sex) ours.push_back(values(i, m));
      if (ours.empty()) continue;
      const std::size_t column = table.column(d.ansurColumn);
      for (std::size_t r = 0; r < table.rowCount(); ++r)
        theirs.push_back(valueFromAnsurCell(d, table.number(r, column)));
      rows.push_back({d.name, d.ansurColumn, sex, statistics(ours), statistics(theirs)});
    }
  }
  return rows;
}

std::string comparisonMarkdown(const std::vector<AnsurComparisonRow>& rows) {
  std::string out;
  char line[512];
  Sex current = Sex::Female;
  bool first = true;
  for (const AnsurComparisonRow& r : rows) {
    if (first || r.sex != current) {
      std::snprintf(line, sizeof line,
                    "%s### %s (n = %d; ANSUR II n = %d)\n\n"
                    "| measurement | ANSUR II column | mean | SD | ANSUR mean | ANSUR SD | mean "
                    "diff | SD diff |\n|---|---|---:|---:|---:|---:|---:|---:|\n",
                    first ? "" : "\n", r.sex == Sex::Male ? "Men" : "Women", r.population.count,
                    r.ansur.count);
      out += line;
      current = r.sex;
      first = false;
    }
    std::snprintf(line, sizeof line, "| %s | %s | %.1f | %.1f | %.1f | %.1f | %s | %s |\n",
                  r.measurement.c_str(), r.ansurColumn.c_str(), r.population.mean, r.population.sd,
                  r.ansur.mean, r.ansur.sd, percent(r.population.mean, r.ansur.mean).c_str(),
                  percent(r.population.sd, r.ansur.sd).c_str());
    out += line;
  }
  return out;
}

} // namespace mensura::makehuman
