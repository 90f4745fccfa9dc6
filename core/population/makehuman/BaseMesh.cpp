#include "core/population/makehuman/BaseMesh.h"

#include "core/common/InputError.h"
#include "core/io/MeshFile.h"

#include <algorithm>
#include <vector>

namespace mensura::makehuman {

BaseMesh readBaseMesh(const std::filesystem::path& objPath) {
  const std::string source = objPath.string();
  const MeshContents contents = readMeshContents(objPath);
  const auto hasBody = std::find(contents.groupNames.begin(), contents.groupNames.end(),
                                 std::string("body")) != contents.groupNames.end();
  if (!hasBody) throw InputError(source, "has no face group 'body' (not a MakeHuman base mesh?)");

  BaseMesh base;
  std::vector<int> vertexMap;
  base.body = extractGroup(contents, "body", &vertexMap);
  for (int i = 0; i < static_cast<int>(vertexMap.size()); ++i)
    if (vertexMap[i] != i)
      throw InputError(source, "the 'body' vertices are not the first vertices of the file, so "
                               "MakeHuman targets would not index them");
  base.body.vertices *= millimetresPerUnit;

  // Joint centres: the mean of the vertices each joint-* cube's triangles use.
  std::vector<std::vector<int>> used(contents.groupNames.size());
  const Faces& f = contents.mesh.faces;
  for (int t = 0; t < f.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      used[contents.triangleGroups[t]].push_back(f(t, k));
  for (std::size_t g = 0; g < contents.groupNames.size(); ++g) {
    const std::string& name = contents.groupNames[g];
    if (!name.starts_with("joint-") || used[g].empty()) continue;
    std::sort(used[g].begin(), used[g].end());
    used[g].erase(std::unique(used[g].begin(), used[g].end()), used[g].end());
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v : used[g])
      c += contents.mesh.vertices.row(v).transpose();
    base.joints[name.substr(6)] = c / static_cast<double>(used[g].size()) * millimetresPerUnit;
  }
  return base;
}

} // namespace mensura::makehuman
