#include "core/io/PredictionParametersJson.h"

#include "core/fit/PredictionParameterTable.h"

#include <stdexcept>
#include <string>

namespace mensura {
namespace {

const ParameterRange& rowOf(std::string_view field) {
  const ParameterRange* row = findParameterRange(field);
  if (!row)
    throw std::logic_error("no prediction parameter is called \"" + std::string(field) + "\"");
  return *row;
}

} // namespace

void readPredictionParameters(const JsonNode& node, std::initializer_list<std::string_view> fields,
                              PredictionParameters& parameters) {
  node.allowOnly(fields);
  for (const std::string_view field : fields) {
    const std::optional<JsonNode> value = node.find(field);
    if (!value) continue;
    if (field == "method") {
      const std::string& name = value->asString();
      const std::optional<Method> method = methodFromString(name);
      if (!method) value->fail("must be " + methodList() + ", not \"" + name + "\"");
      parameters.method = *method;
      continue;
    }
    const ParameterRange& row = rowOf(field);
    const double number = value->asNumber();
    if (const auto why = row.problem(number)) value->fail(*why);
    row.set(parameters, number);
  }
}

JsonValue predictionParametersToJson(const PredictionParameters& parameters,
                                     std::initializer_list<std::string_view> fields) {
  JsonValue object = JsonValue::object();
  for (const std::string_view field : fields) {
    if (field == "method") {
      object.set("method", toString(parameters.method));
      continue;
    }
    const ParameterRange& row = rowOf(field);
    object.set(std::string(field), row.get(parameters));
  }
  return object;
}

} // namespace mensura
