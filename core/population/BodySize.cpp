#include "core/population/BodySize.h"

#include "core/common/InputError.h"
#include "core/common/LengthUnit.h"

#include <cstdio>

namespace mensura {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, value < 10 ? "%.3g" : "%.0f", value);
  return text;
}

// The message for a height outside the limits: how tall, the likely unit, the fix.
std::string explain(const std::string& body, double height) {
  std::string message = body + " is " + number(height) +
                        " mm tall along the set's up axis; a person is " +
                        number(minimumBodyHeight) + " to " + number(maximumBodyHeight) + " mm";
  std::string looks, flags;
  for (const LengthUnit u : {LengthUnit::Metre, LengthUnit::Centimetre, LengthUnit::Inch}) {
    const double inMillimetres = toMillimetres(height, u);
    if (inMillimetres < minimumBodyHeight || inMillimetres > maximumBodyHeight) continue;
    looks += std::string(looks.empty() ? "" : " or ") + unitName(u) + " (" +
             number(inMillimetres) + " mm)";
    flags += std::string(flags.empty() ? "" : "|") + symbol(u);
  }
  if (!looks.empty())
    return message + ". The meshes look like " + looks +
           ": convert each to millimetres (mensura-cli convert --from-units " + flags +
           " --in IN --out OUT) and keep \"units\": \"mm\"";
  if (height > maximumBodyHeight && height / 1000.0 >= minimumBodyHeight &&
      height / 1000.0 <= maximumBodyHeight)
    return message + ". The meshes look like micrometres: divide the coordinates by 1000";
  return message + ". Check the unit of the meshes (Mensura's sets are in millimetres) and the "
                   "\"up\" axis in manifest.json";
}

} // namespace

double bodyHeight(const Vertices& vertices, const Eigen::Vector3d& up) {
  if (vertices.rows() == 0) return 0.0;
  const Eigen::VectorXd along = vertices * up;
  return along.maxCoeff() - along.minCoeff();
}

void requirePlausibleBodySize(const std::string& source, const std::string& body,
                              const Vertices& vertices, const Eigen::Vector3d& up) {
  const double height = bodyHeight(vertices, up);
  if (!(height >= minimumBodyHeight && height <= maximumBodyHeight))
    throw InputError(source, explain(body, height));
}

void requirePlausibleBodySizes(const std::string& source, const TrainingSet& set) {
  const Eigen::Vector3d& up = set.measurementSet.up;
  requirePlausibleBodySize(source, "the template", set.templateMesh.vertices, up);
  for (std::size_t i = 0; i < set.subjects.size(); ++i) {
    const double height = bodyHeight(set.subjects[i].vertices, up);
    if (height >= minimumBodyHeight && height <= maximumBodyHeight) continue;
    std::size_t more = 0;
    for (std::size_t j = i + 1; j < set.subjects.size(); ++j) {
      const double h = bodyHeight(set.subjects[j].vertices, up);
      if (!(h >= minimumBodyHeight && h <= maximumBodyHeight)) ++more;
    }
    std::string message = explain("subject '" + set.subjects[i].id + "'", height);
    if (more > 0) message += " (and " + std::to_string(more) + " more subjects like it)";
    throw InputError(source, message);
  }
}

} // namespace mensura
