#include "core/mesh/AnalyticShapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mensura {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("analytic shape: ") + what);
}

// A ring of `n` points at height y, radius(angle), counter-clockwise seen from +Y.
template <typename Radius> std::vector<Eigen::Vector3d> ring(int n, double y, Radius radius) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const double a = 2.0 * std::numbers::pi * j / n;
    const double r = radius(a, j);
    points.emplace_back(r * std::cos(a), y, -r * std::sin(a));
  }
  return points;
}

} // namespace

TriangleMesh loftedRings(const std::vector<std::vector<Eigen::Vector3d>>& rings,
                         const Eigen::Vector3d& bottomCentre, const Eigen::Vector3d& topCentre) {
  require(!rings.empty(), "at least one ring");
  const int n = static_cast<int>(rings.front().size());
  require(n >= 3, "at least 3 points per ring");
  for (const auto& r : rings)
    require(static_cast<int>(r.size()) == n, "rings of equal size");
  const int m = static_cast<int>(rings.size());

  TriangleMesh mesh;
  mesh.vertices.resize(m * n + 2, 3);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < n; ++j)
      mesh.vertices.row(k * n + j) =
          rings[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
  const int bottom = m * n, top = m * n + 1;
  mesh.vertices.row(bottom) = bottomCentre;
  mesh.vertices.row(top) = topCentre;

  mesh.faces.resize(2 * n * (m - 1) + 2 * n, 3);
  int f = 0;
  const auto at = [n](int k, int j) { return k * n + (j % n); };
  for (int k = 0; k + 1 < m; ++k)
    for (int j = 0; j < n; ++j) {
      mesh.faces.row(f++) << at(k, j), at(k, j + 1), at(k + 1, j + 1);
      mesh.faces.row(f++) << at(k, j), at(k + 1, j + 1), at(k + 1, j);
    }
  for (int j = 0; j < n; ++j) {
    mesh.faces.row(f++) << bottom, at(0, j + 1), at(0, j);
    mesh.faces.row(f++) << top, at(m - 1, j), at(m - 1, j + 1);
  }
  return mesh;
}

TriangleMesh cappedCylinder(double radius, double height, int segments, int rings) {
  require(radius > 0 && height > 0, "positive radius and height");
  require(rings >= 2, "at least 2 rings");
  std::vector<std::vector<Eigen::Vector3d>> all;
  for (int k = 0; k < rings; ++k)
    all.push_back(ring(segments, height * k / (rings - 1), [&](double, int) { return radius; }));
  return loftedRings(all, {0, 0, 0}, {0, height, 0});
}

TriangleMesh uvSphere(double radius, int segments, int stacks) {
  require(radius > 0, "positive radius");
  require(stacks >= 2, "at least 2 stacks");
  std::vector<std::vector<Eigen::Vector3d>> all;
  for (int k = 1; k < stacks; ++k) {
    const double polar = std::numbers::pi * k / stacks; // from the bottom pole
    all.push_back(ring(segments, -radius * std::cos(polar),
                       [&](double, int) { return radius * std::sin(polar); }));
  }
  return loftedRings(all, {0, -radius, 0}, {0, radius, 0});
}

TriangleMesh flatGrid(int nx, int ny, double spacing) {
  require(nx >= 1 && ny >= 1 && spacing > 0, "at least one cell and a positive spacing");
  TriangleMesh mesh;
  mesh.vertices.resize((nx + 1) * (ny + 1), 3);
  const auto at = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      mesh.vertices.row(at(i, j)) << i * spacing, j * spacing, 0.0;
  mesh.faces.resize(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      mesh.faces.row(f++) << at(i, j), at(i + 1, j), at(i + 1, j + 1);
      mesh.faces.row(f++) << at(i, j), at(i + 1, j + 1), at(i, j + 1);
    }
  return mesh;
}

TriangleMesh starPrism(int points, double innerRadius, double outerRadius, double height,
                       int rings) {
  require(points >= 3, "at least 3 star points");
  require(innerRadius > 0 && outerRadius > innerRadius && height > 0,
          "0 < inner radius < outer radius and a positive height");
  require(rings >= 2, "at least 2 rings");
  std::vector<std::vector<Eigen::Vector3d>> all;
  for (int k = 0; k < rings; ++k)
    all.push_back(ring(2 * points, height * k / (rings - 1),
                       [&](double, int j) { return j % 2 == 0 ? outerRadius : innerRadius; }));
  return loftedRings(all, {0, 0, 0}, {0, height, 0});
}

TriangleMesh box(const Eigen::Vector3d& size, int divisions) {
  require((size.array() > 0).all(), "positive size");
  require(divisions >= 1, "at least one division");
  const int d = divisions, side = d + 1;
  // Lattice points (i, j, k) on the surface, numbered as they are first met.
  std::vector<int> index(static_cast<std::size_t>(side * side * side), -1);
  std::vector<Eigen::Vector3d> positions;
  const auto vertex = [&](const std::array<int, 3>& p) {
    int& slot = index[static_cast<std::size_t>((p[2] * side + p[1]) * side + p[0])];
    if (slot < 0) {
      slot = static_cast<int>(positions.size());
      positions.emplace_back(size.x() * p[0] / d, size.y() * p[1] / d, size.z() * p[2] / d);
    }
    return slot;
  };
  std::vector<std::array<int, 3>> triangles;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3; // e_u x e_v = e_axis
    for (const int level : {0, d})
      for (int iu = 0; iu < d; ++iu)
        for (int iv = 0; iv < d; ++iv) {
          std::array<std::array<int, 3>, 4> corner{};
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int c = 0; c < 4; ++c) {
            corner[static_cast<std::size_t>(c)][static_cast<std::size_t>(axis)] = level;
            corner[static_cast<std::size_t>(c)][static_cast<std::size_t>(u)] = iu + du[c];
            corner[static_cast<std::size_t>(c)][static_cast<std::size_t>(v)] = iv + dv[c];
          }
          int q[4];
          for (int c = 0; c < 4; ++c)
            q[c] = vertex(corner[static_cast<std::size_t>(c)]);
          if (level == d) { // counter-clockwise about +e_axis
            triangles.push_back({q[0], q[1], q[2]});
            triangles.push_back({q[0], q[2], q[3]});
          } else {
            triangles.push_back({q[0], q[2], q[1]});
            triangles.push_back({q[0], q[3], q[2]});
          }
        }
  }
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(positions.size()), 3);
  for (std::size_t i = 0; i < positions.size(); ++i)
    mesh.vertices.row(static_cast<Eigen::Index>(i)) = positions[i];
  mesh.faces.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t i = 0; i < triangles.size(); ++i)
    mesh.faces.row(static_cast<Eigen::Index>(i)) << triangles[i][0], triangles[i][1],
        triangles[i][2];
  return mesh;
}

TriangleMesh translated(const TriangleMesh& mesh, const Eigen::Vector3d& offset) {
  TriangleMesh out = mesh;
  out.vertices.rowwise() += offset.transpose();
  return out;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh out;
  out.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
  out.vertices << a.vertices, b.vertices;
  out.faces.resize(a.faces.rows() + b.faces.rows(), 3);
  out.faces << a.faces, (b.faces.array() + a.vertexCount()).matrix();
  return out;
}

int bodySizedTestMeshSegments(int approxVertices) {
  require(approxVertices >= 1000, "at least 1000 vertices");
  // About square cells: the girth (~950 mm) over the height (1700 mm).
  return std::max(8, static_cast<int>(std::lround(std::sqrt(0.56 * approxVertices))));
}

TriangleMesh bodySizedTestMesh(int approxVertices) {
  const int segments = bodySizedTestMeshSegments(approxVertices);
  const int rings = std::max(2, static_cast<int>(std::lround(double(approxVertices) / segments)));
  const double height = 1700.0;
  std::vector<std::vector<Eigen::Vector3d>> all;
  for (int k = 0; k < rings; ++k) {
    const double y = height * k / (rings - 1);
    const double alongHeight = 1.0 + 0.18 * std::sin(2.0 * std::numbers::pi * y / 650.0);
    all.push_back(ring(segments, y, [&](double a, int) {
      return 150.0 * alongHeight * (1.0 + 0.12 * std::cos(3.0 * a) + 0.05 * std::sin(5.0 * a));
    }));
  }
  return loftedRings(all, {0, 0, 0}, {0, height, 0});
}

} // namespace mensura
