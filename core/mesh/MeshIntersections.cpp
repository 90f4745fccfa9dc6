#include "core/mesh/MeshIntersections.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mensura {

namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kCellEdges = 2.0; // grid cell width in mean edge lengths

struct Box {
  float lo[3], hi[3];
};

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
  const auto faceCount = std::size_t(f.rows());
  if (faceCount == 0) return found;
  const auto corner = [&](int t, int k) { return Vec3(v.row(f(t, k)).transpose()); };
  // Each triangle's bounding box (in float, widened by a rounding step) and plane: a pair whose
  // boxes are apart, or one of which lies wholly on one side of the other's plane, cannot cross,
  // which spares most pairs of a cell the six segment tests.
  std::vector<Box> box(faceCount);
  std::vector<Vec3> normal(faceCount);
  std::vector<double> offset(faceCount);
  double edge = 0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (int t = 0; t < f.rows(); ++t) {
    const Vec3 a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
    const Vec3 boxLo = a.cwiseMin(b).cwiseMin(c), boxHi = a.cwiseMax(b).cwiseMax(c);
    const auto ts = std::size_t(t);
    for (int k = 0; k < 3; ++k) {
      box[ts].lo[k] = std::nextafter(float(boxLo(k)), -std::numeric_limits<float>::max());
      box[ts].hi[k] = std::nextafter(float(boxHi(k)), std::numeric_limits<float>::max());
    }
    normal[ts] = (b - a).cross(c - a);
    offset[ts] = normal[ts].dot(a);
    lo = lo.cwiseMin(boxLo);
    hi = hi.cwiseMax(boxHi);
    edge += (a - b).norm();
  }
  if (!lo.allFinite() || !hi.allFinite()) return found;
  // t's corners all strictly on one side of s's plane.
  const auto oneSide = [&](int s, int t) {
    const auto ss = std::size_t(s);
    int above = 0, below = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = normal[ss].dot(corner(t, k)) - offset[ss];
      above += d > 0;
      below += d < 0;
    }
    return above == 3 || below == 3;
  };
  // A dense grid of cells two mean edges wide over the mesh's box (coarser where that would
  // make more cells than a few per triangle), each triangle listed in every cell its box
  // touches, stored by counting (no hashing, no allocation per cell).
  double cell = std::max(kCellEdges * edge / double(faceCount), 1e-6);
  const Vec3 extent = (hi - lo).cwiseMax(1e-9);
  cell = std::max(cell, std::cbrt(extent.prod() / (4.0 * double(faceCount) + 64.0)));
  const Eigen::Array3i cells = (extent / cell).array().floor().cast<int>() + 1;
  const double perCell = 1.0 / cell;
  const auto cellOf = [&](double x, double y, double z) {
    const auto along = [&](double p, int axis) {
      return std::clamp(int((p - lo(axis)) * perCell), 0, cells(axis) - 1); // p >= lo
    };
    return Eigen::Array3i(along(x, 0), along(y, 1), along(z, 2));
  };
  const auto index = [&](const Eigen::Array3i& c) {
    return (std::size_t(c.z()) * std::size_t(cells.y()) + std::size_t(c.y())) *
               std::size_t(cells.x()) +
           std::size_t(c.x());
  };
  std::vector<int> start(std::size_t(cells.prod()) + 1, 0);
  const auto forEachCell = [&](std::size_t t, const auto& visit) {
    const Box& b = box[t];
    const Eigen::Array3i from = cellOf(b.lo[0], b.lo[1], b.lo[2]),
                         to = cellOf(b.hi[0], b.hi[1], b.hi[2]);
    for (int z = from.z(); z <= to.z(); ++z)
      for (int y = from.y(); y <= to.y(); ++y)
        for (int x = from.x(); x <= to.x(); ++x) visit(index({x, y, z}));
  };
  for (std::size_t t = 0; t < faceCount; ++t) forEachCell(t, [&](std::size_t c) { ++start[c + 1]; });
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<int> member(std::size_t(start.back()));
  std::vector<int> next(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < faceCount; ++t)
    forEachCell(t, [&](std::size_t c) { member[std::size_t(next[c]++)] = int(t); });

  // Cells in index order, triangles in ascending order within a cell: a fixed order, so the
  // result does not depend on the grid's layout. A pair is tested only in the cell holding the
  // low corner of its boxes' overlap, which both are listed in, so once.
  // Most pairs of a cell are apart, and most of the others are neighbours. This loop is most of
  // the test's time: a cell's boxes and corners are copied side by side, and the pairs worth a
  // closer look are picked without a branch, so that the compiler can vectorise it.
  std::array<std::vector<float>, 6> bounds; // of the cell's triangles: lo x y z, hi x y z
  std::array<std::vector<int>, 3> corners;   // and their corners' vertex indices
  std::vector<unsigned char> worthALook;     // per triangle of the cell: its pair with x is
  std::vector<int> candidates;               // those triangles, in order
  for (std::size_t c = 0; c + 1 < start.size(); ++c) {
    const int first = start[c], n = start[c + 1] - first;
    if (n < 2) continue;
    for (auto& b : bounds) b.resize(std::size_t(n));
    for (auto& k : corners) k.resize(std::size_t(n));
    worthALook.resize(std::size_t(n));
    candidates.resize(std::size_t(n));
    for (int k = 0; k < n; ++k) {
      const auto t = member[std::size_t(first + k)];
      const Box& b = box[std::size_t(t)];
      for (int a = 0; a < 3; ++a) {
        bounds[std::size_t(a)][std::size_t(k)] = b.lo[a];
        bounds[std::size_t(a + 3)][std::size_t(k)] = b.hi[a];
        corners[std::size_t(a)][std::size_t(k)] = f(t, a);
      }
    }
    const float *lx = bounds[0].data(), *ly = bounds[1].data(), *lz = bounds[2].data(),
                *hx = bounds[3].data(), *hy = bounds[4].data(), *hz = bounds[5].data();
    const int *k0 = corners[0].data(), *k1 = corners[1].data(), *k2 = corners[2].data();
    unsigned char* pick = worthALook.data();
    for (int x = 0; x + 1 < n; ++x) {
      const float px = lx[x], py = ly[x], pz = lz[x], qx = hx[x], qy = hy[x], qz = hz[x];
      const int a = k0[x], b = k1[x], d = k2[x];
      // Boxes that overlap, of triangles that share no corner.
      for (int y = x + 1; y < n; ++y) {
        const bool overlap = (px <= hx[y]) & (lx[y] <= qx) & (py <= hy[y]) & (ly[y] <= qy) &
                             (pz <= hz[y]) & (lz[y] <= qz);
        const bool shares = (a == k0[y]) | (a == k1[y]) | (a == k2[y]) | (b == k0[y]) |
                            (b == k1[y]) | (b == k2[y]) | (d == k0[y]) | (d == k1[y]) |
                            (d == k2[y]);
        pick[y] = overlap & !shares;
      }
      int count = 0;
      for (int y = x + 1; y < n; ++y) {
        candidates[std::size_t(count)] = y;
        count += pick[y];
      }
      const int s = member[std::size_t(first + x)];
      const auto ss = std::size_t(s);
      for (int k = 0; k < count; ++k) {
        const int t = member[std::size_t(first + candidates[std::size_t(k)])];
        const auto ts = std::size_t(t);
        const Box &p = box[ss], &q = box[ts];
        if (index(cellOf(std::max(p.lo[0], q.lo[0]), std::max(p.lo[1], q.lo[1]),
                         std::max(p.lo[2], q.lo[2]))) != c)
          continue;
        if (oneSide(s, t) || oneSide(t, s) || (consider && !consider(s, t))) continue;
        bool cross = false;
        for (int e = 0; e < 3 && !cross; ++e)
          cross = segmentCrossesTriangle(corner(s, e), corner(s, (e + 1) % 3), corner(t, 0),
                                         corner(t, 1), corner(t, 2)) ||
                  segmentCrossesTriangle(corner(t, e), corner(t, (e + 1) % 3), corner(s, 0),
                                         corner(s, 1), corner(s, 2));
        if (cross) {
          found.push_back({s, t});
          if (int(found.size()) >= maxPairs) return found;
        }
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
