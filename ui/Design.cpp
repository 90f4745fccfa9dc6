#include "ui/Design.h"

#include "core/common/InputError.h"
#include "core/io/Json.h"
#include "core/io/MeasurementTargetsFile.h"
#include "core/io/PredictionParametersJson.h"

namespace mensura::ui {

bool operator==(const Design& a, const Design& b) {
  const PredictionParameters &p = a.parameters, &q = b.parameters;
  return a.model == b.model && a.targets == b.targets && a.unit == b.unit && p.method == q.method &&
         p.l == q.l && p.lambda == q.lambda && p.s == q.s && p.maxIterations == q.maxIterations;
}

namespace {
// The parameters a design keeps: the ones the designer's panel edits.
const std::initializer_list<std::string_view> designParameters = {"method", "l", "lambda", "s",
                                                                  "maxIterations"};
} // namespace

JsonValue designToJson(const Design& design) {
  JsonValue root = JsonValue::object();
  root.set("format", designFormatId);
  root.set("version", designFormatVersion);
  root.set("model", design.model);
  root.set("unit", symbol(design.unit));
  root.set("parameters", predictionParametersToJson(design.parameters, designParameters));
  JsonValue targets = JsonValue::object();
  for (const auto& [name, value] : design.targets)
    targets.set(name, value);
  root.set("targets", std::move(targets));
  return root;
}

Design designFromJson(const JsonDocument& document) {
  const JsonNode root = document.root();
  root.allowOnly({"format", "version", "model", "unit", "parameters", "targets"});
  if (root.get("format").asString() != designFormatId)
    root.get("format").fail("must be \"" + std::string(designFormatId) + "\"");
  const int version = root.get("version").asInt(1, 1000);
  if (version > designFormatVersion)
    root.get("version").fail("is " + std::to_string(version) + "; this Mensura reads version " +
                             std::to_string(designFormatVersion) + " (made by a newer Mensura?)");
  Design design;
  if (const auto model = root.find("model")) design.model = model->asString();
  if (const auto unit = root.find("unit"))
    design.unit = *lengthUnitFromString(unit->asOneOf({"mm", "cm", "in"}));
  if (const auto p = root.find("parameters"))
    readPredictionParameters(*p, designParameters, design.parameters);
  if (const auto targets = root.find("targets")) {
    for (const auto& [name, value] : targets->members()) {
      const double mm = value.asNumber();
      if (!(mm > 0)) value.fail("must be a positive length in mm");
      design.targets[name] = mm;
    }
  }
  return design;
}

void writeDesignFile(const std::filesystem::path& path, const Design& design) {
  writeJsonFile(path, designToJson(design));
}

Design readDesignFile(const std::filesystem::path& path, const MeasurementSet* set) {
  const JsonDocument document = readJsonFile(path);
  if (!isMeasurementTargets(document)) return designFromJson(document);
  if (!set) throw InputError(path.string(), "is a measurements file, not a design; open a model first");
  const Targets targets = parseMeasurementTargets(document, *set);
  Design design;
  for (std::size_t i = 0; i < targets.size(); ++i)
    if (targets[i]) design.targets[set->measurements[i].name] = *targets[i];
  if (const auto unit = tapeUnitFromString(document.root().get("units").asString()))
    design.unit = *unit;
  return design;
}

} // namespace mensura::ui
