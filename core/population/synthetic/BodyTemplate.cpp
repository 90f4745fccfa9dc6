#include "core/population/synthetic/BodyTemplate.h"

#include "core/mesh/MeshTopology.h"
#include "core/model/BodyMeasurements.h"
#include "core/mesh/MeshIntersections.h"
#include "core/population/synthetic/SurfaceRemesher.h"
#include "core/population/synthetic/TemplateLandmarks.h"
#include "core/population/synthetic/ZeroLevelSetMesher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mensura::synth {

namespace {

// The marching-tetrahedra grid: fine enough for the gaps between thumb, fingers and ears at
// every budget (the remesher then sets the resolution).
constexpr double meshingGrid = 8.0;

// Smaller triangles where there is detail: hands, face and ears, feet.
std::function<double(const Vec3&)> sizingOf(const BodyShape& shape) {
  struct Region {
    Box box;
    double size;
  };
  std::vector<Region> regions;
  for (Segment s : {Segment::HandLeft, Segment::HandRight})
    regions.push_back({shape.segment(s).box, 0.5});
  for (Segment s : {Segment::FootLeft, Segment::FootRight})
    regions.push_back({shape.segment(s).box, 0.7});
  regions.push_back({shape.segment(Segment::Head).box, 0.65});
  return [regions](const Vec3& p) {
    double r = 1.0;
    for (const Region& g : regions) {
      const double t = std::clamp(1.0 - g.box.distance(p) / 40.0, 0.0, 1.0);
      r = std::min(r, 1.0 - (1.0 - g.size) * t);
    }
    return r;
  };
}

std::vector<Vec3> vertexNormals(const TriangleMesh& mesh) {
  std::vector<Vec3> n(std::size_t(mesh.vertexCount()), Vec3::Zero());
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Vec3 a = mesh.vertices.row(mesh.faces(f, 0)), b = mesh.vertices.row(mesh.faces(f, 1)),
               c = mesh.vertices.row(mesh.faces(f, 2));
    const Vec3 fn = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) n[std::size_t(mesh.faces(f, k))] += fn;
  }
  for (Vec3& v : n) v.normalize();
  return n;
}

// Segments whose maps may act on a vertex of segment s: itself and its neighbours in the
// body's tree (a left-thigh vertex is never moved by the right thigh).
bool adjacent(Segment a, Segment b) {
  if (a == b) return true;
  const auto& chains = BodyShape::chains();
  for (const auto& chain : chains)
    for (std::size_t i = 0; i < chain.size(); ++i) {
      const Segment parent = i == 0 ? Segment::Torso : chain[i - 1];
      if ((chain[i] == a && parent == b) || (chain[i] == b && parent == a)) return true;
    }
  return false;
}

// Per-vertex segment weights: a falloff of each segment's own distance beyond the nearest
// one, limited to neighbours of the nearest, smoothed over the mesh and renormalised.
std::vector<VertexWeights> segmentWeights(const BodyShape& shape, const TriangleMesh& mesh,
                                          const MeshTopology& topology,
                                          std::vector<int>& dominant) {
  const int n = mesh.vertexCount();
  constexpr double falloff = 28.0; // mm beyond the nearest segment at which a weight vanishes
  std::vector<std::array<double, segmentCount>> w(static_cast<std::size_t>(n));
  dominant.assign(std::size_t(n), 0);
  for (int v = 0; v < n; ++v) {
    const Vec3 p = mesh.vertices.row(v);
    std::array<double, segmentCount> d;
    for (int s = 0; s < segmentCount; ++s)
      d[std::size_t(s)] = shape.segment(Segment(s)).box.distance(p) > 2 * falloff
                              ? 1e9
                              : shape.segmentDistance(Segment(s), p);
    const int best = int(std::min_element(d.begin(), d.end()) - d.begin());
    dominant[std::size_t(v)] = best;
    for (int s = 0; s < segmentCount; ++s) {
      const double t = std::clamp(1.0 - (d[std::size_t(s)] - d[std::size_t(best)]) / falloff,
                                  0.0, 1.0);
      w[std::size_t(v)][std::size_t(s)] =
          adjacent(Segment(best), Segment(s)) ? t * t * (3.0 - 2.0 * t) : 0.0;
    }
  }
  // Smooth: rounds of neighbour averaging, so the maps blend without kinks; about 20 mm of
  // spread whatever the resolution (a round spreads by about an edge length's square).
  double edge = 0.0;
  for (int e = 0; e < topology.edgeCount(); ++e)
    edge += (mesh.vertices.row(topology.edge(e)[0]) - mesh.vertices.row(topology.edge(e)[1])).norm();
  edge /= topology.edgeCount();
  const int rounds = std::clamp(int(std::lround(2.0 * (20.0 / edge) * (20.0 / edge))), 2, 24);
  for (int round = 0; round < rounds; ++round) {
    std::vector<std::array<double, segmentCount>> next(w.size());
    for (int v = 0; v < n; ++v) {
      auto acc = w[std::size_t(v)];
      const auto nb = topology.neighbours(v);
      for (int u : nb)
        for (int s = 0; s < segmentCount; ++s) acc[std::size_t(s)] += w[std::size_t(u)][std::size_t(s)];
      for (double& a : acc) a /= double(nb.size() + 1);
      next[std::size_t(v)] = acc;
    }
    w.swap(next);
  }
  // Between the legs the thighs hand over to the torso: a thigh's weight fades to nothing at the
  // midline. Otherwise the crotch followed the thigh on its side (half its weight on the
  // template), rose and shifted as that thigh grew, and the torso's crotch anchor had to run
  // far from the crotch height to bring it back, squeezing the buttocks' station above it.
  // Mirrored thigh maps also disagree in x at the midline, which the fade hides.
  constexpr double midlineFade = 40.0; // mm from the midline at which a thigh has full weight
  for (int v = 0; v < n; ++v) {
    const double t = std::clamp(std::abs(mesh.vertices(v, 0)) / midlineFade, 0.0, 1.0);
    const double keep = t * t * (3.0 - 2.0 * t);
    for (Segment thigh : {Segment::ThighLeft, Segment::ThighRight}) {
      double& wt = w[std::size_t(v)][std::size_t(index(thigh))];
      w[std::size_t(v)][std::size_t(index(Segment::Torso))] += (1.0 - keep) * wt;
      wt *= keep;
    }
  }
  std::vector<VertexWeights> out(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    auto& ws = w[std::size_t(v)];
    const Segment own = Segment(dominant[std::size_t(v)]);
    std::array<int, segmentCount> order;
    for (int s = 0; s < segmentCount; ++s) {
      order[std::size_t(s)] = s;
      if (!adjacent(own, Segment(s))) ws[std::size_t(s)] = 0.0;
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return ws[std::size_t(a)] > ws[std::size_t(b)] || (ws[std::size_t(a)] == ws[std::size_t(b)] && a < b);
    });
    double total = 0.0;
    for (int k = 0; k < 4; ++k) total += ws[std::size_t(order[std::size_t(k)])];
    int kept = 0;
    double sum = 0.0;
    while (kept < 4 && ws[std::size_t(order[std::size_t(kept)])] > 1e-4 * total)
      sum += ws[std::size_t(order[std::size_t(kept++)])];
    VertexWeights& vw = out[std::size_t(v)];
    for (int k = 0; k < kept; ++k) {
      const int s = order[std::size_t(k)];
      vw.segment[std::size_t(k)] = std::int8_t(s);
      vw.weight[std::size_t(k)] = float(ws[std::size_t(s)] / sum);
    }
    if (vw.segment[0] < 0) {
      vw.segment[0] = std::int8_t(own);
      vw.weight[0] = 1.0f;
    }
  }
  return out;
}

// The displacement of every vertex to the surface of the template with one feature added,
// along the vertex normals (zero where the feature does not reach).
Vertices morphField(const BodyShape& base, const BodyShape& withFeature, const TriangleMesh& mesh,
                    const std::vector<Vec3>& normals, const MeshTopology& topology) {
  const int n = mesh.vertexCount();
  Vertices d = Vertices::Zero(n, 3);
  for (int v = 0; v < n; ++v) {
    const Vec3 p = mesh.vertices.row(v);
    const double f0 = withFeature.distance(p);
    if (std::abs(f0 - base.distance(p)) < 1e-6) continue;
    const Vec3& nv = normals[std::size_t(v)];
    double t = 0.0, f = f0;
    for (int it = 0; it < 12 && std::abs(f) > 1e-3; ++it) {
      const double h = 0.25;
      const double slope =
          (withFeature.distance(p + (t + h) * nv) - withFeature.distance(p + (t - h) * nv)) /
          (2 * h);
      if (slope < 0.2) break; // grazing: leave it to the smoothing below
      t = std::clamp(t - f / slope, -40.0, 90.0);
      f = withFeature.distance(p + t * nv);
    }
    d.row(v) = t * nv.transpose();
  }
  // Two rounds of smoothing remove the noise of the root finding at the feature's rim.
  for (int round = 0; round < 2; ++round) {
    Vertices next = d;
    for (int v = 0; v < n; ++v) {
      Eigen::RowVector3d acc = d.row(v);
      const auto nb = topology.neighbours(v);
      for (int u : nb) acc += d.row(u);
      next.row(v) = acc / double(nb.size() + 1);
    }
    d.swap(next);
  }
  return d;
}

int genusOf(const TriangleMesh& mesh, const MeshTopology& topology) {
  const int chi = mesh.vertexCount() - topology.edgeCount() + mesh.faceCount();
  return (2 - chi) / 2;
}

} // namespace

int BodyTemplate::landmark(const std::string& name) const {
  const auto it = fitSet.landmarks.find(name);
  if (it == fitSet.landmarks.end()) throw std::out_of_range("no landmark '" + name + "'");
  return it->second;
}

Vec3 BodyTemplate::landmarkPosition(const std::string& name) const {
  return mesh.vertices.row(landmark(name)).transpose();
}

BodyTemplate buildBodyTemplate(int faceBudget, const CancellationToken& cancel) {
  BodyTemplate t;
  t.shape = BodyShape::makeTemplate();
  Box box = t.shape.bounds();
  box.lo.y() = -2.0 * meshingGrid; // the soles are cut flat at y = 0
  const auto sdf = [&](const Vec3& p) { return t.shape.distance(p); };
  const TriangleMesh raw = meshZeroLevelSet(sdf, box, meshingGrid);
  cancel.throwIfCancelled();
  RemeshOptions remesh;
  remesh.targetFaces = faceBudget;
  remesh.relativeEdgeLength = sizingOf(t.shape);
  t.mesh = remeshOntoSurface(raw, sdf, remesh);
  cancel.throwIfCancelled();

  const MeshTopology topology(t.mesh.faces, t.mesh.vertexCount());
  for (int e = 0; e < topology.edgeCount(); ++e)
    if (topology.edgeFaces(e).size() != 2)
      throw std::runtime_error("synthetic template: the remeshed body is not a closed manifold");
  if (genusOf(t.mesh, topology) != 0)
    throw std::runtime_error("synthetic template: the body mesh has genus " +
                             std::to_string(genusOf(t.mesh, topology)) + ", not 0");

  if (!untangle(t.mesh.vertices, t.mesh.faces, topology))
    throw std::runtime_error("synthetic template: the remeshed body intersects itself");

  std::vector<int> dominant;
  t.weights = segmentWeights(t.shape, t.mesh, topology, dominant);
  cancel.throwIfCancelled();
  defineParts(t, dominant);
  defineLandmarks(t); // may move landmark vertices slightly, so normals come after

  const std::vector<Vec3> normals = vertexNormals(t.mesh);
  for (int m = 0; m < morphCount; ++m) {
    ShapeFeatures f;
    (m == 0 ? f.bust : m == 1 ? f.belly : m == 2 ? f.buttocks : f.muscle) = 1.0;
    t.morphs[std::size_t(m)] =
        morphField(t.shape, BodyShape::makeTemplate(f), t.mesh, normals, topology);
    cancel.throwIfCancelled();
  }
  defineMeasurements(t);
  return t;
}

} // namespace mensura::synth
