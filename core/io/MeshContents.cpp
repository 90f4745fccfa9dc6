#include "core/io/MeshContents.h"

#include <algorithm>
#include <stdexcept>

namespace mensura {

TriangleMesh extractGroup(const MeshContents& contents, std::string_view group,
                          std::vector<int>* vertexMap, std::vector<int>* triangleMap) {
  const auto found = std::find(contents.groupNames.begin(), contents.groupNames.end(), group);
  if (found == contents.groupNames.end())
    throw std::invalid_argument("the mesh has no face group '" + std::string(group) + "'");
  const int groupIndex = static_cast<int>(found - contents.groupNames.begin());

  const TriangleMesh& mesh = contents.mesh;
  std::vector<int> triangles;
  std::vector<int> newIndex(static_cast<std::size_t>(mesh.vertexCount()), -1);
  for (int t = 0; t < mesh.faceCount(); ++t)
    if (contents.triangleGroups[static_cast<std::size_t>(t)] == groupIndex) {
      triangles.push_back(t);
      for (int k = 0; k < 3; ++k)
        newIndex[static_cast<std::size_t>(mesh.faces(t, k))] = 0;
    }
  std::vector<int> kept;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (newIndex[static_cast<std::size_t>(v)] == 0) {
      newIndex[static_cast<std::size_t>(v)] = static_cast<int>(kept.size());
      kept.push_back(v);
    }

  TriangleMesh result;
  result.vertices.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i)
    result.vertices.row(static_cast<Eigen::Index>(i)) = mesh.vertices.row(kept[i]);
  result.faces.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      result.faces(static_cast<Eigen::Index>(i), k) =
          newIndex[static_cast<std::size_t>(mesh.faces(triangles[i], k))];
  if (vertexMap) *vertexMap = std::move(kept);
  if (triangleMap) *triangleMap = std::move(triangles);
  return result;
}

std::vector<std::string> unitComments(const MeshWriteOptions& options) {
  std::vector<std::string> lines;
  if (!options.unit.empty()) lines.push_back("units: " + options.unit);
  if (!options.up.empty()) lines.push_back("up: " + options.up);
  return lines;
}

} // namespace mensura
