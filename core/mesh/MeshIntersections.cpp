#include "core/mesh/MeshIntersections.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace mensura {

namespace {

using Vec3 = Eigen::Vector3d;

bool segmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                            const Vec3& c) {
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-12) return false;
  const Vec3 s = p - a;
  const double u = s.dot(h) / det;
  if (u <= 0 || u >= 1) return false;
  const Vec3 qv = s.cross(e1);
  const double v = d.dot(qv) / det;
  if (v <= 0 || u + v >= 1) return false;
  const double t = e2.dot(qv) / det;
  return t > 0 && t < 1;
}

} // namespace

std::vector<std::array<int, 2>> intersectingTriangles(const Vertices& v, const Faces& f,
                                                      const std::function<bool(int, int)>& consider,
                                                      int maxPairs) {
  std::vector<std::array<int, 2>> found;
  if (f.rows() == 0) return found;
  double edge = 0;
  for (int i = 0; i < f.rows(); ++i) edge += (v.row(f(i, 0)) - v.row(f(i, 1))).norm();
  const double cell = std::max(2.0 * edge / double(f.rows()), 1e-6);
  const auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
  };
  const auto corner = [&](int t, int k) { return Vec3(v.row(f(t, k)).transpose()); };
  // Each triangle's bounding box: a pair whose boxes are apart cannot cross (most pairs of a
  // cell), which spares the six segment tests.
  std::vector<Vec3> boxLo(std::size_t(f.rows())), boxHi(std::size_t(f.rows()));
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  for (int t = 0; t < f.rows(); ++t) {
    boxLo[std::size_t(t)] = corner(t, 0).cwiseMin(corner(t, 1)).cwiseMin(corner(t, 2));
    boxHi[std::size_t(t)] = corner(t, 0).cwiseMax(corner(t, 1)).cwiseMax(corner(t, 2));
    const Vec3 lo = boxLo[std::size_t(t)] / cell;
    const Vec3 hi = boxHi[std::size_t(t)] / cell;
    for (auto i = std::int64_t(std::floor(lo.x())); i <= std::int64_t(std::floor(hi.x())); ++i)
      for (auto j = std::int64_t(std::floor(lo.y())); j <= std::int64_t(std::floor(hi.y())); ++j)
        for (auto k = std::int64_t(std::floor(lo.z())); k <= std::int64_t(std::floor(hi.z())); ++k)
          grid[key(i, j, k)].push_back(t);
  }
  // Visit cells in a fixed order, so the result does not depend on the hash map's.
  std::vector<std::int64_t> keys;
  keys.reserve(grid.size());
  for (const auto& entry : grid) keys.push_back(entry.first);
  std::sort(keys.begin(), keys.end());
  for (const std::int64_t k : keys) {
    const std::vector<int>& cellFaces = grid[k];
    for (std::size_t x = 0; x < cellFaces.size(); ++x)
      for (std::size_t y = x + 1; y < cellFaces.size(); ++y) {
        const int s = std::min(cellFaces[x], cellFaces[y]), t = std::max(cellFaces[x], cellFaces[y]);
        const auto ss = std::size_t(s), ts = std::size_t(t);
        if ((boxLo[ss].array() > boxHi[ts].array()).any() ||
            (boxLo[ts].array() > boxHi[ss].array()).any())
          continue;
        bool shares = false;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) shares = shares || f(s, a) == f(t, b);
        if (shares || (consider && !consider(s, t))) continue;
        bool cross = false;
        for (int e = 0; e < 3 && !cross; ++e)
          cross = segmentCrossesTriangle(corner(s, e), corner(s, (e + 1) % 3), corner(t, 0),
                                         corner(t, 1), corner(t, 2)) ||
                  segmentCrossesTriangle(corner(t, e), corner(t, (e + 1) % 3), corner(s, 0),
                                         corner(s, 1), corner(s, 2));
        if (cross && std::find(found.begin(), found.end(), std::array<int, 2>{s, t}) == found.end()) {
          found.push_back({s, t});
          if (int(found.size()) >= maxPairs) return found;
        }
      }
  }
  return found;
}

bool untangle(Vertices& vertices, const Faces& faces, const MeshTopology& topology,
              int maxRounds) {
  for (int round = 0; round < maxRounds; ++round) {
    const auto hits = intersectingTriangles(vertices, faces, {}, 1000);
    if (hits.empty()) return true;
    std::vector<char> moving(std::size_t(vertices.rows()), 0);
    for (const auto& h : hits)
      for (int f : h)
        for (int k = 0; k < 3; ++k) {
          const int v = faces(f, k);
          moving[std::size_t(v)] = 1;
          for (int u : topology.neighbours(v)) moving[std::size_t(u)] = 1;
        }
    for (int pass = 0; pass < 3; ++pass) {
      Vertices next = vertices;
      for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
        if (!moving[std::size_t(v)]) continue;
        Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
        const auto nb = topology.neighbours(int(v));
        for (int u : nb) c += vertices.row(u);
        next.row(v) = 0.5 * vertices.row(v) + 0.5 * c / double(nb.size());
      }
      vertices.swap(next);
    }
  }
  return intersectingTriangles(vertices, faces, {}, 1).empty();
}

} // namespace mensura
