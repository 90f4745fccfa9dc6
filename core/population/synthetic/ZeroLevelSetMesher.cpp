#include "core/population/synthetic/ZeroLevelSetMesher.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace mensura::synth {

namespace {

constexpr int blockCells = 8;

// The six tetrahedra of a cube around the diagonal 0-7; corner c has offset (c&1, c>>1&1, c>>2&1).
constexpr int tets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                            {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};

struct Grid {
  int nx, ny, nz;
  Vec3 origin;
  double h;
  std::int64_t index(int i, int j, int k) const {
    return (std::int64_t(k) * ny + j) * nx + i;
  }
  Vec3 point(int i, int j, int k) const { return origin + h * Vec3(i, j, k); }
};

// Keeps the component with the most faces and renumbers its vertices.
TriangleMesh largestComponent(const std::vector<Vec3>& points,
                              const std::vector<std::array<int, 3>>& tris) {
  std::vector<int> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int v) {
    while (parent[std::size_t(v)] != v) {
      parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
      v = parent[std::size_t(v)];
    }
    return v;
  };
  for (const auto& t : tris)
    for (int c = 1; c < 3; ++c) parent[std::size_t(find(t[0]))] = find(t[std::size_t(c)]);
  std::vector<int> faceCount(points.size(), 0);
  for (const auto& t : tris) ++faceCount[std::size_t(find(t[0]))];
  const int root =
      int(std::max_element(faceCount.begin(), faceCount.end()) - faceCount.begin());
  std::vector<int> renumber(points.size(), -1);
  TriangleMesh mesh;
  int nv = 0, nf = 0;
  for (const auto& t : tris)
    if (find(t[0]) == root) ++nf;
  mesh.faces.resize(nf, 3);
  nf = 0;
  std::vector<int> order;
  for (const auto& t : tris) {
    if (find(t[0]) != root) continue;
    for (int c = 0; c < 3; ++c) {
      int& r = renumber[std::size_t(t[std::size_t(c)])];
      if (r < 0) {
        r = nv++;
        order.push_back(t[std::size_t(c)]);
      }
      mesh.faces(nf, c) = r;
    }
    ++nf;
  }
  mesh.vertices.resize(nv, 3);
  for (int v = 0; v < nv; ++v) mesh.vertices.row(v) = points[std::size_t(order[std::size_t(v)])];
  return mesh;
}

} // namespace

TriangleMesh meshZeroLevelSet(const std::function<double(const Vec3&)>& sdf, const Box& box,
                              double spacing, double lipschitz) {
  Grid g;
  g.h = spacing;
  g.origin = box.lo;
  const Vec3 size = box.hi - box.lo;
  // Whole blocks, so that every cell belongs to exactly one block.
  const auto cells = [&](double extent) {
    const int n = int(std::ceil(extent / spacing));
    return (n + blockCells - 1) / blockCells * blockCells;
  };
  const int cx = cells(size.x()), cy = cells(size.y()), cz = cells(size.z());
  g.nx = cx + 1;
  g.ny = cy + 1;
  g.nz = cz + 1;
  const int bx = cx / blockCells, by = cy / blockCells, bz = cz / blockCells;

  std::vector<float> value(std::size_t(g.nx) * std::size_t(g.ny) * std::size_t(g.nz),
                           std::numeric_limits<float>::quiet_NaN());
  std::vector<char> active(std::size_t(bx) * std::size_t(by) * std::size_t(bz), 0);
  const double halfDiagonal = 0.5 * std::sqrt(3.0) * blockCells * spacing;
  for (int k = 0; k < bz; ++k)
    for (int j = 0; j < by; ++j)
      for (int i = 0; i < bx; ++i) {
        const std::size_t b = (std::size_t(k) * by + j) * bx + i;
        const Vec3 c = g.point(i * blockCells, j * blockCells, k * blockCells) +
                       Vec3::Constant(0.5 * blockCells * spacing);
        const double f = sdf(c);
        active[b] = std::abs(f) <= lipschitz * halfDiagonal + spacing;
      }
  // Evaluate active blocks; signs alone fill the rest.
  const auto blockLoop = [&](bool wantActive, auto&& body) {
    for (int k = 0; k < bz; ++k)
      for (int j = 0; j < by; ++j)
        for (int i = 0; i < bx; ++i) {
          const std::size_t b = (std::size_t(k) * by + j) * bx + i;
          if (bool(active[b]) != wantActive) continue;
          body(i, j, k, b);
        }
  };
  blockLoop(true, [&](int i, int j, int k, std::size_t) {
    for (int c = 0; c <= blockCells; ++c)
      for (int b2 = 0; b2 <= blockCells; ++b2)
        for (int a = 0; a <= blockCells; ++a) {
          const int pi = i * blockCells + a, pj = j * blockCells + b2, pk = k * blockCells + c;
          float& v = value[std::size_t(g.index(pi, pj, pk))];
          if (!std::isnan(v)) continue;
          double f = sdf(g.point(pi, pj, pk));
          if (f == 0.0) f = 1e-7; // no vertex exactly on a grid point
          v = float(f);
        }
  });

  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> tris;
  std::unordered_map<std::int64_t, int> edgeVertex;
  const std::int64_t total = std::int64_t(g.nx) * g.ny * g.nz;
  const auto position = [&](std::int64_t id) {
    const int i = int(id % g.nx), j = int((id / g.nx) % g.ny);
    const int k = int(id / (std::int64_t(g.nx) * g.ny));
    return g.point(i, j, k);
  };
  // The vertex on grid edge (a, b), made once and shared by every tetrahedron on that edge.
  const auto vertexOn = [&](std::int64_t a, std::int64_t b, double fa, double fb) {
    if (a > b) {
      std::swap(a, b);
      std::swap(fa, fb);
    }
    const auto [it, inserted] = edgeVertex.try_emplace(a * total + b, int(points.size()));
    if (inserted) {
      const double t = std::clamp(fa / (fa - fb), 1e-3, 1.0 - 1e-3);
      points.push_back(position(a) + t * (position(b) - position(a)));
    }
    return it->second;
  };

  blockLoop(true, [&](int bi, int bj, int bk, std::size_t) {
    for (int c = 0; c < blockCells; ++c)
      for (int b2 = 0; b2 < blockCells; ++b2)
        for (int a = 0; a < blockCells; ++a) {
          const int i = bi * blockCells + a, j = bj * blockCells + b2, k = bk * blockCells + c;
          std::array<std::int64_t, 8> id;
          std::array<double, 8> f;
          std::array<Vec3, 8> p;
          bool anyIn = false, anyOut = false;
          for (int n = 0; n < 8; ++n) {
            const int di = n & 1, dj = (n >> 1) & 1, dk = (n >> 2) & 1;
            id[std::size_t(n)] = g.index(i + di, j + dj, k + dk);
            const float v = value[std::size_t(id[std::size_t(n)])];
            f[std::size_t(n)] = v;
            p[std::size_t(n)] = g.point(i + di, j + dj, k + dk);
            (v < 0 ? anyIn : anyOut) = true;
          }
          if (!anyIn || !anyOut) continue;
          for (const auto& tet : tets) {
            int inside[4], outside[4], ni = 0, no = 0;
            for (int n : tet) (f[std::size_t(n)] < 0 ? inside[ni++] : outside[no++]) = n;
            if (ni == 0 || no == 0) continue;
            const auto v = [&](int a2, int b3) {
              return vertexOn(id[std::size_t(a2)], id[std::size_t(b3)], f[std::size_t(a2)],
                              f[std::size_t(b3)]);
            };
            Vec3 inC = Vec3::Zero(), outC = Vec3::Zero();
            for (int n = 0; n < ni; ++n) inC += p[std::size_t(inside[n])] / ni;
            for (int n = 0; n < no; ++n) outC += p[std::size_t(outside[n])] / no;
            const Vec3 outward = outC - inC;
            const auto emit = [&](int a2, int b3, int c3) {
              const Vec3 n = (points[std::size_t(b3)] - points[std::size_t(a2)])
                                 .cross(points[std::size_t(c3)] - points[std::size_t(a2)]);
              if (n.dot(outward) >= 0) tris.push_back({a2, b3, c3});
              else tris.push_back({a2, c3, b3});
            };
            if (ni == 1 || no == 1) {
              const bool oneIn = ni == 1;
              const int apex = oneIn ? inside[0] : outside[0];
              const int* others = oneIn ? outside : inside;
              emit(v(apex, others[0]), v(apex, others[1]), v(apex, others[2]));
            } else {
              const int a0 = v(inside[0], outside[0]), a1 = v(inside[0], outside[1]);
              const int b0 = v(inside[1], outside[0]), b1 = v(inside[1], outside[1]);
              emit(a0, a1, b1);
              emit(a0, b1, b0);
            }
          }
        }
  });
  return largestComponent(points, tris);
}

} // namespace mensura::synth
