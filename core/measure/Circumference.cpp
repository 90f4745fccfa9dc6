#include "core/measure/Circumference.h"

#include "core/measure/ConvexHull2D.h"
#include "core/measure/SegmentGradient.h"
#include "core/mesh/MeshTopology.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace mensura {
namespace {

double distanceToSegment(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double lengthSquared = ab.squaredNorm();
  const double s = lengthSquared > 0 ? std::clamp((x - a).dot(ab) / lengthSquared, 0.0, 1.0) : 0.0;
  return (a + s * ab - x).norm();
}

// Distance from x to the chain, and whether the chain has any length: a vertex exactly on the
// plane with all its neighbours below gives a loop of crossings that all sit on that vertex.
struct ChainDistance {
  double distance = std::numeric_limits<double>::infinity();
  bool degenerate = true;
};

ChainDistance distanceToChain(const SliceChain& chain, const Vertices& v,
                              const Eigen::Vector3d& x) {
  ChainDistance d;
  const std::size_t n = chain.points.size();
  if (n == 1) return {(chain.points[0].position(v) - x).norm(), true};
  const std::size_t segments = chain.closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Eigen::Vector3d a = chain.points[i].position(v);
    const Eigen::Vector3d b = chain.points[(i + 1) % n].position(v);
    d.distance = std::min(d.distance, distanceToSegment(x, a, b));
    if (a != b) d.degenerate = false;
  }
  return d;
}

} // namespace

CircumferenceHull circumferenceHull(const SliceDomain& domain, const Vertices& vertices,
                                    const Plane& plane, const Eigen::Vector3d& near) {
  const std::vector<SliceChain> chains = slicePlane(domain, vertices, plane);
  CircumferenceHull hull;
  hull.chainCount = static_cast<int>(chains.size());
  if (chains.empty()) return hull;

  // The chain through `near` (distance 0) or the nearest; a chain of real length before a
  // degenerate one.
  const SliceChain* chosen = &chains.front();
  ChainDistance best = distanceToChain(*chosen, vertices, near);
  for (std::size_t i = 1; i < chains.size(); ++i) {
    const ChainDistance d = distanceToChain(chains[i], vertices, near);
    if (d.degenerate != best.degenerate ? best.degenerate : d.distance < best.distance) {
      best = d;
      chosen = &chains[i];
    }
  }
  hull.closedChain = chosen->closed;
  hull.distanceToNear = best.distance;
  for (const SliceChain& chain : chains)
    hull.loopCount += distanceToChain(chain, vertices, near).degenerate ? 0 : 1;

  // The hull in a 2D frame of the plane; the chain points lie in it by construction.
  const Eigen::Vector3d n = plane.normal.normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), w = n.cross(u); // (u, w, n) right-handed
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(chosen->points.size());
  for (const SurfacePoint& p : chosen->points) {
    const Eigen::Vector3d x = p.position(vertices) - plane.origin;
    flat.emplace_back(u.dot(x), w.dot(x));
  }
  for (const int i : convexHull2D(flat))
    hull.corners.push_back(chosen->points[static_cast<std::size_t>(i)]);
  hull.perimeter = hullLinearisation(hull, vertices).value;
  return hull;
}

MeasurementDefect girthDefect(const CircumferenceHull& hull, bool wholeMesh) {
  // The plane passes through the point's vertex, so a chain through it has distance 0 up to
  // rounding of the crossings; a micrometre is far above that and far below any mesh edge.
  constexpr double throughPoint = 1e-3;
  if (hull.chainCount == 0 || hull.loopCount == 0) return MeasurementDefect::NoSlice;
  if (hull.distanceToNear > throughPoint) return MeasurementDefect::MissesPoint;
  if (!hull.closedChain) return MeasurementDefect::OpenChain;
  if (!wholeMesh && hull.loopCount > 1) return MeasurementDefect::SeveralLoops;
  return MeasurementDefect::None;
}

Linearisation hullLinearisation(const CircumferenceHull& hull, const Vertices& vertices) {
  Linearisation lin;
  const std::size_t n = hull.corners.size();
  if (n < 2) return lin;
  for (std::size_t i = 0; i < n; ++i) {
    lin.segments.push_back({hull.corners[i], hull.corners[(i + 1) % n]});
    lin.value += lin.segmentLength(lin.segments.back(), vertices);
  }
  return lin;
}

Plane VertexPlane::on(const Vertices& vertices) const {
  Plane plane;
  plane.origin = vertices.row(point).transpose();
  plane.normal = normalAxis ? Eigen::Vector3d(vertices.row((*normalAxis)[1]).transpose() -
                                              vertices.row((*normalAxis)[0]).transpose())
                            : normal;
  return plane;
}

VertexGradient circumferenceGradient(const CircumferenceHull& hull, const Vertices& vertices,
                                     const VertexPlane& vertexPlane) {
  VertexGradient out;
  const std::size_t n = hull.corners.size();
  if (n < 2) return out;
  const Plane plane = vertexPlane.on(vertices);
  const auto at = [&](int v) { return Eigen::Vector3d(vertices.row(v).transpose()); };

  for (std::size_t i = 0; i < n; ++i) {
    // d perimeter / d corner i: the unit vectors from its two hull neighbours.
    const SurfacePoint& q = hull.corners[i];
    const Eigen::Vector3d x = q.position(vertices);
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const std::size_t j : {(i + n - 1) % n, (i + 1) % n}) {
      const Eigen::Vector3d d = x - hull.corners[j].position(vertices);
      if (const double length = d.norm(); length > 0) g += d / length;
    }
    if (q.a == q.b) {
      out.emplace_back(q.a, g);
      continue;
    }
    // q = Va + t (Vb - Va) with t = da / (da - db), d = n . (V - Vp): q slides along its edge.
    const Eigen::Vector3d va = at(q.a), vb = at(q.b), edge = vb - va;
    const double da = plane.signedDistance(va), db = plane.signedDistance(vb);
    const double denominator = da - db;
    addSurfacePointGradient(q, g, out); // the (1 - t), t part with t fixed
    if (denominator == 0.0) continue;
    const double s = edge.dot(g); // d perimeter / d t
    const double squared = denominator * denominator;
    const Eigen::Vector3d& normal = plane.normal;
    out.emplace_back(q.a, s * (-db / squared) * normal);
    out.emplace_back(q.b, s * (da / squared) * normal);
    out.emplace_back(vertexPlane.point, s * (-1.0 / denominator) * normal);
    if (vertexPlane.normalAxis) {
      // d t / d normal, and normal = V[axis 1] - V[axis 0].
      const Eigen::Vector3d dt = (-db * (va - plane.origin) + da * (vb - plane.origin)) / squared;
      out.emplace_back((*vertexPlane.normalAxis)[1], s * dt);
      out.emplace_back((*vertexPlane.normalAxis)[0], -s * dt);
    }
  }
  compactGradient(out);
  return out;
}

AdHocCircumference measureCircumference(const TriangleMesh& mesh, const Eigen::Vector3d& point,
                                        const Eigen::Vector3d& normal) {
  if (!normal.allFinite() || normal.norm() == 0.0)
    throw std::invalid_argument("circumference: the plane normal must be finite and not zero");
  if (!point.allFinite()) throw std::invalid_argument("circumference: the point must be finite");
  const MeshTopology topology(mesh.faces, mesh.vertexCount());
  std::vector<int> all(static_cast<std::size_t>(mesh.faceCount()));
  for (int f = 0; f < mesh.faceCount(); ++f)
    all[static_cast<std::size_t>(f)] = f;
  const SliceDomain domain(topology, std::move(all));
  const CircumferenceHull hull = circumferenceHull(domain, mesh.vertices, {point, normal}, point);
  if (hull.chainCount == 0)
    throw std::invalid_argument("circumference: the plane does not cut the mesh");
  AdHocCircumference result;
  result.perimeter = hull.perimeter;
  result.chainCount = hull.chainCount;
  result.closedChain = hull.closedChain;
  for (const SurfacePoint& p : hull.corners)
    result.corners.push_back(p.position(mesh.vertices));
  return result;
}

} // namespace mensura
