#include "core/io/MeasurementSetFile.h"

#include "core/common/InputError.h"
#include "core/model/BodyMeasurements.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mensura {
namespace {

// Resolves landmark references ("name" or a vertex index) and part names while parsing.
class Resolver {
public:
  Resolver(const MeasurementSet& set, std::optional<TopologySize> topology)
      : set_(set), topology_(topology) {}

  int vertex(const JsonNode& node) const {
    if (node.type() == JsonValue::Type::Number) {
      const std::size_t count = topology_ ? static_cast<std::size_t>(topology_->vertexCount)
                                          : static_cast<std::size_t>(INT32_MAX);
      return node.asIndex(count, "vertices of the template");
    }
    if (node.type() != JsonValue::Type::String)
      node.fail(std::string("must be a landmark name or a vertex index, not ") +
                toString(node.type()));
    const auto it = set_.landmarks.find(node.asString());
    if (it == set_.landmarks.end())
      node.fail("refers to the landmark \"" + node.asString() + "\", which is not defined");
    return it->second;
  }

  int part(const JsonNode& node) const {
    const std::string& name = node.asNonEmptyString();
    for (std::size_t i = 0; i < set_.parts.size(); ++i)
      if (set_.parts[i].name == name) return static_cast<int>(i);
    node.fail("refers to the body part \"" + name + "\", which is not defined");
  }

private:
  const MeasurementSet& set_;
  std::optional<TopologySize> topology_;
};

MeasurementGroup defaultGroup(MeasurementKind kind) {
  switch (kind) {
  case MeasurementKind::Height:
    return MeasurementGroup::Heights;
  case MeasurementKind::Circumference:
  case MeasurementKind::Composite:
    return MeasurementGroup::Circumferences;
  case MeasurementKind::Euclidean:
  case MeasurementKind::Geodesic:
    return MeasurementGroup::Lengths;
  case MeasurementKind::Mass:
    return MeasurementGroup::Mass;
  }
  return MeasurementGroup::Lengths;
}

Eigen::Vector3d unitVector(const JsonNode& node) {
  const std::vector<JsonNode> xyz = node.elements(3, 3);
  const Eigen::Vector3d v(xyz[0].asNumber(), xyz[1].asNumber(), xyz[2].asNumber());
  const double length = v.norm();
  if (!(length > 1e-12) || !std::isfinite(length)) node.fail("must be a non-zero vector");
  // Dividing a unit vector by its norm again can move it by an ulp, so a file would change at
  // every save and load (the model fuzzer found it); a vector already unit is kept as written.
  if (std::abs(length - 1.0) <= 8 * std::numeric_limits<double>::epsilon()) return v;
  return v / length;
}

MeasurementDefinition parseMeasurement(const JsonNode& node, const Resolver& resolve,
                                       const Limits& limits) {
  MeasurementDefinition m;
  m.name = node.get("name").asNonEmptyString();
  const MeasurementKind kind = *measurementKindFromString(
      node.get("kind").asOneOf(
          {"euclidean", "geodesic", "circumference", "composite", "height", "mass"}));

  switch (kind) {
  case MeasurementKind::Euclidean:
  case MeasurementKind::Geodesic: {
    node.allowOnly({"name", "label", "group", "ansur_column", "kind", "from", "to"});
    const int from = resolve.vertex(node.get("from"));
    const int to = resolve.vertex(node.get("to"));
    if (kind == MeasurementKind::Euclidean)
      m.shape = EuclideanDefinition{from, to};
    else
      m.shape = GeodesicDefinition{from, to};
    break;
  }
  case MeasurementKind::Circumference: {
    node.allowOnly({"name", "label", "group", "ansur_column", "kind", "point", "normal",
                    "normal_along", "part"});
    CircumferenceDefinition c;
    c.point = resolve.vertex(node.get("point"));
    const auto normal = node.find("normal");
    const auto along = node.find("normal_along");
    if (normal.has_value() == along.has_value())
      node.fail("needs exactly one of \"normal\" (a vector) and \"normal_along\" (two landmarks)");
    if (normal) {
      c.normal = unitVector(*normal);
    } else {
      const std::vector<JsonNode> ends = along->elements(2, 2);
      const int a = resolve.vertex(ends[0]);
      const int b = resolve.vertex(ends[1]);
      if (a == b) along->fail("must name two different vertices");
      c.normalAxis = std::array<int, 2>{a, b};
    }
    if (const auto part = node.find("part")) c.part = resolve.part(*part);
    m.shape = c;
    break;
  }
  case MeasurementKind::Composite: {
    node.allowOnly({"name", "label", "group", "ansur_column", "kind", "paths"});
    CompositeDefinition c;
    for (const JsonNode& path : node.get("paths").elements(1, limits.maxLandmarks)) {
      const std::vector<JsonNode> ends = path.elements(2, 2);
      c.paths.push_back({resolve.vertex(ends[0]), resolve.vertex(ends[1])});
    }
    m.shape = c;
    break;
  }
  case MeasurementKind::Height: {
    node.allowOnly({"name", "label", "group", "ansur_column", "kind", "top", "bottom"});
    HeightDefinition h;
    h.top = resolve.vertex(node.get("top"));
    if (const auto bottom = node.find("bottom")) h.bottom = resolve.vertex(*bottom);
    m.shape = h;
    break;
  }
  case MeasurementKind::Mass: {
    node.allowOnly({"name", "label", "group", "ansur_column", "kind", "density"});
    // Bodies are 900-1100 kg/m^3 (fat to lean); the range refuses a density in g/cm^3 or kg/L.
    m.shape = MassDefinition{node.get("density").asNumber(500.0, 2000.0)};
    break;
  }
  }

  // Without a label, a name from the body measurement catalogue gets the catalogue's label.
  const BodyMeasurementInfo* known = findBodyMeasurement(m.name);
  m.label = known ? known->label : m.name;
  if (const auto label = node.find("label")) m.label = label->asNonEmptyString();
  m.group = defaultGroup(kind);
  if (const auto group = node.find("group"))
    m.group = *measurementGroupFromString(
        group->asOneOf({"heights", "lengths", "circumferences", "breadths", "mass"}));
  if (const auto column = node.find("ansur_column")) m.ansurColumn = column->asString();
  return m;
}

} // namespace

std::vector<int> indexRangesFromJson(const JsonNode& node, std::size_t count, std::size_t maxTotal,
                                     std::string_view ofWhat) {
  const std::vector<JsonNode> entries = node.elements();
  // Check every range and the expanded total before allocating anything.
  std::vector<std::pair<int, int>> ranges;
  ranges.reserve(entries.size());
  std::size_t total = 0;
  for (const JsonNode& entry : entries) {
    int first, last;
    if (entry.type() == JsonValue::Type::Array) {
      const std::vector<JsonNode> ends = entry.elements(2, 2);
      first = ends[0].asIndex(count, ofWhat);
      last = ends[1].asIndex(count, ofWhat);
      if (last < first) entry.fail("is a range whose end comes before its start");
    } else if (entry.type() == JsonValue::Type::Number) {
      first = last = entry.asIndex(count, ofWhat);
    } else {
      entry.fail(std::string("must be an index or a [first, last] range, not ") +
                 toString(entry.type()));
    }
    total += static_cast<std::size_t>(last - first) + 1;
    if (total > maxTotal)
      entry.fail("takes the face count past the limit of " + std::to_string(maxTotal));
    ranges.emplace_back(first, last);
  }
  std::vector<int> indices;
  indices.reserve(total);
  for (const auto& [first, last] : ranges)
    for (int i = first; i <= last; ++i)
      indices.push_back(i);
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  return indices;
}

JsonValue indexRangesToJson(const std::vector<int>& sortedIndices) {
  JsonValue ranges = JsonValue::array();
  for (std::size_t i = 0; i < sortedIndices.size();) {
    std::size_t j = i;
    while (j + 1 < sortedIndices.size() && sortedIndices[j + 1] == sortedIndices[j] + 1)
      ++j;
    if (j == i)
      ranges.push(sortedIndices[i]);
    else
      ranges.push(JsonValue::array({sortedIndices[i], sortedIndices[j]}));
    i = j + 1;
  }
  return ranges;
}

MeasurementSet parseMeasurementSet(const JsonDocument& doc, std::optional<TopologySize> topology,
                                   const Limits& limits) {
  const JsonNode root = doc.root();
  root.allowOnly({"format", "version", "landmarks", "parts", "measurements"});
  const JsonNode format = root.get("format");
  if (format.asString() != measurementSetFormatId)
    format.fail(std::string("must be \"") + measurementSetFormatId + "\", not \"" +
                format.asString() + "\"");
  const JsonNode version = root.get("version");
  if (version.asInt() != measurementSetFormatVersion)
    version.fail("is " + std::to_string(version.asInt()) + "; this Mensura reads version " +
                 std::to_string(measurementSetFormatVersion));

  MeasurementSet set;
  if (const auto landmarks = root.find("landmarks")) {
    if (landmarks->size() > limits.maxLandmarks)
      landmarks->fail("has " + std::to_string(landmarks->size()) +
                      " landmarks, more than the limit of " + std::to_string(limits.maxLandmarks));
    const std::size_t vertexCount = topology ? static_cast<std::size_t>(topology->vertexCount)
                                             : static_cast<std::size_t>(INT32_MAX);
    for (const auto& [name, index] : landmarks->members()) {
      if (name.empty()) index.fail("is a landmark without a name");
      set.landmarks[name] = index.asIndex(vertexCount, "vertices of the template");
    }
  }

  if (const auto parts = root.find("parts")) {
    if (parts->size() > limits.maxBodyParts)
      parts->fail("has " + std::to_string(parts->size()) + " body parts, more than the limit of " +
                  std::to_string(limits.maxBodyParts));
    const std::size_t faceCount = topology ? static_cast<std::size_t>(topology->faceCount)
                                           : std::min<std::size_t>(limits.maxFaces, INT32_MAX);
    std::size_t total = 0; // faces of all parts together, also bounded by maxFaces
    for (const auto& [name, faces] : parts->members()) {
      if (name.empty()) faces.fail("is a body part without a name");
      BodyPart part{name,
                    indexRangesFromJson(faces, faceCount, limits.maxFaces, "faces of the template")};
      if (part.faces.empty()) faces.fail("is a body part without faces");
      total += part.faces.size();
      if (total > limits.maxFaces)
        faces.fail("takes the faces of all body parts past the limit of " +
                   std::to_string(limits.maxFaces));
      set.parts.push_back(std::move(part));
    }
  }

  const JsonNode measurements = root.get("measurements");
  if (measurements.size() > limits.maxMeasurements)
    measurements.fail("has " + std::to_string(measurements.size()) +
                      " measurements, more than the limit of " +
                      std::to_string(limits.maxMeasurements));
  const Resolver resolve(set, topology);
  std::vector<MeasurementDefinition> parsed;
  for (const JsonNode& node : measurements.elements()) {
    MeasurementDefinition m = parseMeasurement(node, resolve, limits);
    for (const MeasurementDefinition& earlier : parsed)
      if (earlier.name == m.name)
        node.get("name").fail("repeats the measurement name \"" + m.name + "\"");
    parsed.push_back(std::move(m));
  }
  set.measurements = std::move(parsed);
  return set;
}

MeasurementSet readMeasurementSetFile(const std::filesystem::path& file,
                                      std::optional<TopologySize> topology, const Limits& limits) {
  return parseMeasurementSet(readJsonFile(file, limits), topology, limits);
}

namespace {

class Namer {
public:
  explicit Namer(const MeasurementSet& set) : set_(set) {
    for (const auto& [name, index] : set.landmarks)
      byVertex_.emplace(index, name); // first wins
  }
  JsonValue vertex(int index) const {
    const auto it = byVertex_.find(index);
    return it != byVertex_.end() ? JsonValue(it->second) : JsonValue(index);
  }
  JsonValue part(int index) const {
    if (index < 0 || static_cast<std::size_t>(index) >= set_.parts.size())
      throw std::invalid_argument("measurement refers to body part " + std::to_string(index) +
                                  " of " + std::to_string(set_.parts.size()));
    return JsonValue(set_.parts[static_cast<std::size_t>(index)].name);
  }

private:
  const MeasurementSet& set_;
  std::map<int, std::string> byVertex_;
};

JsonValue measurementToJson(const MeasurementDefinition& m, const Namer& name) {
  JsonValue out = JsonValue::object();
  out.set("name", m.name);
  if (!m.label.empty()) out.set("label", m.label);
  out.set("group", toString(m.group));
  if (!m.ansurColumn.empty()) out.set("ansur_column", m.ansurColumn);
  out.set("kind", toString(m.kind()));
  std::visit(
      [&](const auto& shape) {
        using Shape = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<Shape, EuclideanDefinition> ||
                      std::is_same_v<Shape, GeodesicDefinition>) {
          out.set("from", name.vertex(shape.from));
          out.set("to", name.vertex(shape.to));
        } else if constexpr (std::is_same_v<Shape, CircumferenceDefinition>) {
          out.set("point", name.vertex(shape.point));
          if (shape.normalAxis)
            out.set("normal_along", JsonValue::array({name.vertex((*shape.normalAxis)[0]),
                                                      name.vertex((*shape.normalAxis)[1])}));
          else
            out.set("normal", JsonValue::numbers(shape.normal));
          if (shape.part >= 0) out.set("part", name.part(shape.part));
        } else if constexpr (std::is_same_v<Shape, CompositeDefinition>) {
          JsonValue& paths = out.set("paths", JsonValue::array());
          for (const GeodesicDefinition& g : shape.paths)
            paths.push(JsonValue::array({name.vertex(g.from), name.vertex(g.to)}));
        } else if constexpr (std::is_same_v<Shape, HeightDefinition>) {
          out.set("top", name.vertex(shape.top));
          if (shape.bottom >= 0) out.set("bottom", name.vertex(shape.bottom));
        } else {
          out.set("density", shape.density);
        }
      },
      m.shape);
  return out;
}

} // namespace

JsonValue measurementSetToJson(const MeasurementSet& set) {
  JsonValue doc = JsonValue::object();
  doc.set("format", measurementSetFormatId);
  doc.set("version", measurementSetFormatVersion);
  JsonValue& landmarks = doc.set("landmarks", JsonValue::object());
  for (const auto& [name, index] : set.landmarks)
    landmarks.set(name, index);
  JsonValue& parts = doc.set("parts", JsonValue::object());
  for (const BodyPart& part : set.parts) {
    std::vector<int> faces = part.faces;
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    parts.set(part.name, indexRangesToJson(faces));
  }
  const Namer namer(set);
  JsonValue& measurements = doc.set("measurements", JsonValue::array());
  for (const MeasurementDefinition& m : set.measurements)
    measurements.push(measurementToJson(m, namer));
  return doc;
}

void writeMeasurementSetFile(const std::filesystem::path& file, const MeasurementSet& set) {
  writeJsonFile(file, measurementSetToJson(set));
}

} // namespace mensura
