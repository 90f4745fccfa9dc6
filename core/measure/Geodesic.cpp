#include "core/measure/Geodesic.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace mensura {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// Per-thread arrays sized to the mesh, reset after each search for only the vertices it touched,
// so a search costs its neighbourhood, not the whole mesh.
struct Scratch {
  std::vector<double> distance;
  std::vector<int> viaEdge;
  std::vector<char> settled;
  std::vector<int> touched;
  std::vector<std::pair<double, int>> heap; // (distance + estimate, vertex), a min-heap

  void prepare(std::size_t n) {
    if (distance.size() < n) {
      distance.assign(n, infinity);
      viaEdge.assign(n, -1);
      settled.assign(n, 0);
    }
  }
  void reset() {
    for (const int v : touched) {
      const auto i = static_cast<std::size_t>(v);
      distance[i] = infinity;
      viaEdge[i] = -1;
      settled[i] = 0;
    }
    touched.clear();
    heap.clear();
  }
};

struct ResetOnExit {
  Scratch& scratch;
  ~ResetOnExit() { scratch.reset(); }
};

} // namespace

std::optional<EdgePath> shortestEdgePath(const MeshTopology& topology, const Vertices& vertices,
                                         int from, int to) {
  thread_local Scratch scratch;
  scratch.prepare(static_cast<std::size_t>(topology.vertexCount()));
  const ResetOnExit guard{scratch};

  const auto position = [&](int v) { return vertices.row(v).transpose(); };
  const Eigen::Vector3d target = position(to);
  const auto estimate = [&](int v) { return (position(v) - target).norm(); };
  const auto later = [](const std::pair<double, int>& x, const std::pair<double, int>& y) {
    return x.first > y.first;
  };

  scratch.distance[static_cast<std::size_t>(from)] = 0.0;
  scratch.touched.push_back(from);
  scratch.heap.emplace_back(estimate(from), from);
  bool reached = false;
  while (!scratch.heap.empty()) {
    std::pop_heap(scratch.heap.begin(), scratch.heap.end(), later);
    const int u = scratch.heap.back().second;
    scratch.heap.pop_back();
    const auto ui = static_cast<std::size_t>(u);
    if (scratch.settled[ui]) continue;
    scratch.settled[ui] = 1;
    if (u == to) {
      reached = true;
      break;
    }
    const auto edges = topology.incidentEdges(u);
    const auto others = topology.neighbours(u);
    for (std::size_t k = 0; k < others.size(); ++k) {
      const int w = others[k];
      const auto wi = static_cast<std::size_t>(w);
      if (scratch.settled[wi]) continue;
      const double d = scratch.distance[ui] + (position(w) - position(u)).norm();
      if (d < scratch.distance[wi]) {
        if (scratch.distance[wi] == infinity) scratch.touched.push_back(w);
        scratch.distance[wi] = d;
        scratch.viaEdge[wi] = edges[k];
        scratch.heap.emplace_back(d + estimate(w), w);
        std::push_heap(scratch.heap.begin(), scratch.heap.end(), later);
      }
    }
  }
  if (!reached) return std::nullopt;

  EdgePath path;
  for (int v = to; v != from;) {
    const int e = scratch.viaEdge[static_cast<std::size_t>(v)];
    path.vertices.push_back(v);
    path.edges.push_back(e);
    const auto& ends = topology.edge(e);
    v = ends[0] == v ? ends[1] : ends[0];
  }
  path.vertices.push_back(from);
  std::reverse(path.vertices.begin(), path.vertices.end());
  std::reverse(path.edges.begin(), path.edges.end());
  for (std::size_t i = 0; i + 1 < path.vertices.size(); ++i)
    path.length += (position(path.vertices[i + 1]) - position(path.vertices[i])).norm();
  return path;
}

} // namespace mensura
