#include "core/population/AnsurPercentiles.h"

#include <algorithm>
#include <cmath>

namespace mensura {

namespace {
#include "core/population/AnsurPercentileTable.inc"

const double (*tableOf(AnsurGroup group))[101] {
  switch (group) {
  case AnsurGroup::Female:
    return femalePercentiles;
  case AnsurGroup::Male:
    return malePercentiles;
  case AnsurGroup::Mixed:
    return mixedPercentiles;
  }
  return mixedPercentiles;
}

int columnIndex(const std::string& column) {
  const std::vector<std::string>& columns = ansurPercentileColumns();
  const auto it = std::find(columns.begin(), columns.end(), column);
  return it == columns.end() ? -1 : int(it - columns.begin());
}
} // namespace

const char* toString(AnsurGroup group) {
  switch (group) {
  case AnsurGroup::Female:
    return "female";
  case AnsurGroup::Male:
    return "male";
  case AnsurGroup::Mixed:
    return "mixed";
  }
  return "mixed";
}

const std::vector<std::string>& ansurPercentileColumns() {
  // Keep in step with COLUMNS in tools/ansur-percentiles.py.
  static const std::vector<std::string> columns = {
      "stature", "crotchheight", "footlength", "shoulderlength", "acromionradialelength",
      "radialestylionlength", "sleeveoutseam", "headcircumference", "neckcircumference",
      "chestcircumference", "waistcircumference", "buttockcircumference", "thighcircumference",
      "calfcircumference", "bicepscircumferenceflexed", "wristcircumference", "biacromialbreadth",
      "weightkg"};
  return columns;
}

bool hasAnsurPercentiles(const std::string& column) {
  return columnIndex(column) >= 0;
}

int ansurPercentileCount(AnsurGroup group) {
  switch (group) {
  case AnsurGroup::Female:
    return femalePercentileCount;
  case AnsurGroup::Male:
    return malePercentileCount;
  case AnsurGroup::Mixed:
    return mixedPercentileCount;
  }
  return 0;
}

std::optional<double> ansurQuantile(AnsurGroup group, const std::string& column, double p) {
  const int c = columnIndex(column);
  if (c < 0 || std::isnan(p)) return std::nullopt;
  const double* q = tableOf(group)[c];
  p = std::clamp(p, 0.0, 100.0);
  const int lo = std::min(int(p), 99);
  return q[lo] + (p - lo) * (q[lo + 1] - q[lo]);
}

std::optional<double> ansurPercentile(AnsurGroup group, const std::string& column, double value) {
  const int c = columnIndex(column);
  if (c < 0 || std::isnan(value)) return std::nullopt;
  const double* q = tableOf(group)[c];
  if (value <= q[0]) return 0.0;
  if (value >= q[100]) return 100.0;
  // The first percentile above the value; ties (many subjects with one value) take the middle
  // of the run of equal percentiles.
  const double* above = std::upper_bound(q, q + 101, value);
  const double* from = std::lower_bound(q, q + 101, value);
  if (from != above) return 0.5 * (double(from - q) + double(above - q - 1));
  const int hi = int(above - q), lo = hi - 1;
  return lo + (value - q[lo]) / (q[hi] - q[lo]);
}

} // namespace mensura
