#include "core/population/AnsurStatistics.h"

#include "core/io/CsvTable.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace mensura {

namespace {

#include "core/population/AnsurStatisticsTable.inc"

// Keep in step with COLUMNS in tools/ansur-statistics.py.
const std::vector<std::string> columnList{
    "stature", "crotchheight", "buttockheight", "waistheightomphalion", "chestheight",
    "acromialheight", "cervicaleheight", "trochanterionheight",
    "lateralfemoralepicondyleheight", "lateralmalleolusheight", "acromionradialelength",
    "radialestylionlength", "biacromialbreadth", "footlength", "footbreadthhorizontal",
    "handlength", "handbreadth", "neckcircumference", "bicepscircumferenceflexed",
    "forearmcircumferenceflexed", "wristcircumference", "thighcircumference",
    "lowerthighcircumference", "calfcircumference", "anklecircumference", "headcircumference",
    "buttockcircumference", "waistcircumference", "chestcircumference", "headbreadth",
    "headlength", "chestbreadth", "chestdepth", "waistbreadth", "waistdepth", "hipbreadth",
    "buttockdepth", "sleeveoutseam"};

AnsurStatistics fromTable(int count, const double* mean, const double* sd,
                          const double* lowerTriangle) {
  const int k = int(columnList.size());
  AnsurStatistics s;
  s.count = count;
  s.columns = columnList;
  s.mean = Eigen::Map<const Eigen::VectorXd>(mean, k);
  s.sd = Eigen::Map<const Eigen::VectorXd>(sd, k);
  s.correlation = Eigen::MatrixXd::Identity(k, k);
  int next = 0;
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < a; ++b) s.correlation(a, b) = s.correlation(b, a) = lowerTriangle[next++];
  return s;
}

static_assert(sizeof(femaleMean) / sizeof(double) == 38 && sizeof(maleSd) / sizeof(double) == 38);
static_assert(sizeof(femaleCorrelation) / sizeof(double) == 38 * 37 / 2);
static_assert(sizeof(maleCorrelation) / sizeof(double) == 38 * 37 / 2);

} // namespace

int AnsurStatistics::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : int(it - columns.begin());
}

const std::vector<std::string>& ansurStatisticsColumns() { return columnList; }

const AnsurStatistics& embeddedAnsurStatistics(Sex sex) {
  static const AnsurStatistics female =
      fromTable(femaleCount, femaleMean, femaleSd, femaleCorrelation);
  static const AnsurStatistics male = fromTable(maleCount, maleMean, maleSd, maleCorrelation);
  return sex == Sex::Male ? male : female;
}

AnsurStatistics computeAnsurStatistics(const std::filesystem::path& csv) {
  const CsvTable table = CsvTable::read(csv);
  const int k = int(columnList.size());
  const int n = int(table.rowCount());
  Eigen::MatrixXd x(n, k);
  for (int j = 0; j < k; ++j) {
    const std::size_t c = table.column(columnList[std::size_t(j)]);
    for (int r = 0; r < n; ++r) x(r, j) = table.number(std::size_t(r), c);
  }
  AnsurStatistics s;
  s.count = n;
  s.columns = columnList;
  s.mean = x.colwise().mean().transpose();
  const Eigen::MatrixXd centred = x.rowwise() - s.mean.transpose();
  const Eigen::MatrixXd covariance = centred.transpose() * centred / double(std::max(n - 1, 1));
  s.sd = covariance.diagonal().cwiseSqrt();
  s.correlation = covariance.array() / (s.sd * s.sd.transpose()).array();
  return s;
}

} // namespace mensura
