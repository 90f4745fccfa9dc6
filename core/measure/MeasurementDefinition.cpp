#include "core/measure/MeasurementDefinition.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <utility>

namespace mensura {
namespace {
constexpr std::array kindNames{"euclidean", "geodesic", "circumference", "composite", "height",
                               "mass"};
constexpr std::array groupNames{"heights", "lengths", "circumferences", "breadths", "mass"};

template <typename Enum, std::size_t N>
std::optional<Enum> fromName(const std::array<const char*, N>& names, const std::string& text) {
  for (std::size_t i = 0; i < N; ++i)
    if (text == names[i]) return static_cast<Enum>(i);
  return std::nullopt;
}
} // namespace

int MeasurementSet::indexOf(const std::string& name) const {
  for (std::size_t i = 0; i < measurements.size(); ++i)
    if (measurements[i].name == name) return static_cast<int>(i);
  return -1;
}

int MeasurementSet::otherSideOf(int index) const {
  if (index < 0 || std::size_t(index) >= measurements.size()) return -1;
  const std::string& name = measurements[std::size_t(index)].name;
  for (const auto& [from, to] : {std::pair<std::string_view, std::string_view>{"_left", "_right"},
                                 std::pair<std::string_view, std::string_view>{"_right", "_left"}})
    if (name.size() > from.size() && name.ends_with(from))
      return indexOf(name.substr(0, name.size() - from.size()) + std::string(to));
  return -1;
}

double missLimit(const MeasurementDefinition& measurement, double target) {
  if (measurement.isMass()) return 0.01 * target;
  const MeasurementKind kind = measurement.kind();
  return kind == MeasurementKind::Circumference || kind == MeasurementKind::Composite ? 10.0 : 1.0;
}

double lengthEquivalent(const MeasurementDefinition& measurement, double value) {
  if (const auto* m = std::get_if<MassDefinition>(&measurement.shape))
    return std::cbrt(std::max(value, 0.0) / m->kilogramsPerCubicMillimetre());
  return value;
}

const char* toString(MeasurementKind kind) { return kindNames[static_cast<std::size_t>(kind)]; }
const char* toString(MeasurementGroup group) { return groupNames[static_cast<std::size_t>(group)]; }

std::optional<MeasurementKind> measurementKindFromString(const std::string& text) {
  return fromName<MeasurementKind>(kindNames, text);
}
std::optional<MeasurementGroup> measurementGroupFromString(const std::string& text) {
  return fromName<MeasurementGroup>(groupNames, text);
}

} // namespace mensura
