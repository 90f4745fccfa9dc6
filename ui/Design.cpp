#include "ui/Design.h"

#include "core/io/Json.h"

namespace mensura::ui {

bool operator==(const Design& a, const Design& b) {
  const PredictionParameters &p = a.parameters, &q = b.parameters;
  return a.model == b.model && a.targets == b.targets && a.unit == b.unit && p.method == q.method &&
         p.l == q.l && p.lambda == q.lambda && p.s == q.s && p.maxIterations == q.maxIterations;
}

const char* toString(Method method) {
  switch (method) {
  case Method::FeatureAnalysis:
    return "fa";
  case Method::Pca:
    return "pca";
  case Method::Full:
    return "full";
  }
  return "full";
}

std::optional<Method> methodFromString(const std::string& text) {
  for (const Method m : {Method::FeatureAnalysis, Method::Pca, Method::Full})
    if (text == toString(m)) return m;
  return std::nullopt;
}

JsonValue designToJson(const Design& design) {
  JsonValue root = JsonValue::object();
  root.set("format", designFormatId);
  root.set("version", designFormatVersion);
  root.set("model", design.model);
  root.set("unit", render::symbol(design.unit));
  JsonValue parameters = JsonValue::object();
  parameters.set("method", toString(design.parameters.method));
  parameters.set("l", design.parameters.l);
  parameters.set("lambda", design.parameters.lambda);
  parameters.set("s", design.parameters.s);
  parameters.set("maxIterations", design.parameters.maxIterations);
  root.set("parameters", std::move(parameters));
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
    design.unit = *render::lengthUnitFromString(unit->asOneOf({"mm", "cm", "in"}));
  if (const auto p = root.find("parameters")) {
    p->allowOnly({"method", "l", "lambda", "s", "maxIterations"});
    PredictionParameters& out = design.parameters;
    if (const auto m = p->find("method"))
      out.method = *methodFromString(m->asOneOf({"fa", "pca", "full"}));
    if (const auto l = p->find("l")) out.l = l->asNumber(0.1, 100.0);
    if (const auto lambda = p->find("lambda")) out.lambda = lambda->asNumber(0.0, 1e6);
    if (const auto s = p->find("s")) out.s = s->asInt(1, 100);
    if (const auto it = p->find("maxIterations")) out.maxIterations = it->asInt(1, 1000000);
  }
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

Design readDesignFile(const std::filesystem::path& path) {
  return designFromJson(readJsonFile(path));
}

} // namespace mensura::ui
