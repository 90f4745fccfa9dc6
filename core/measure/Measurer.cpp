#include "core/measure/Measurer.h"

#include "core/measure/Circumference.h"
#include "core/measure/EnclosedVolume.h"
#include "core/measure/Geodesic.h"
#include "core/measure/Height.h"
#include "core/measure/PlaneSlice.h"
#include "core/measure/SegmentGradient.h"
#include "core/mesh/MeshTopology.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mensura {
namespace {

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

// Connected components of the edge graph (union-find), so that a geodesic between vertices that
// no path joins is refused when the set is loaded rather than when it is measured.
std::vector<int> components(const MeshTopology& topology) {
  std::vector<int> parent(static_cast<std::size_t>(topology.vertexCount()));
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v)
      v = parent[static_cast<std::size_t>(v)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    return v;
  };
  for (int e = 0; e < topology.edgeCount(); ++e)
    parent[static_cast<std::size_t>(root(topology.edge(e)[0]))] = root(topology.edge(e)[1]);
  for (int v = 0; v < topology.vertexCount(); ++v)
    parent[static_cast<std::size_t>(v)] = root(v);
  return parent;
}

} // namespace

struct Measurer::Impl {
  Faces faces;
  MeasurementSet set;
  MeshTopology topology;
  // One slice domain per body part used by a circumference; wholeMesh for part -1.
  std::vector<std::unique_ptr<SliceDomain>> partDomains;
  std::unique_ptr<SliceDomain> wholeMesh;

  Impl(Faces f, MeasurementSet s) : faces(std::move(f)), set(std::move(s)), topology(faces) {}

  [[noreturn]] void fail(const MeasurementDefinition& m, const std::string& reason) const {
    throw std::invalid_argument("measurement '" + m.name + "': " + reason);
  }
  void checkVertex(const MeasurementDefinition& m, int v, const char* role) const {
    if (v < 0 || v >= topology.vertexCount())
      fail(m, std::string(role) + " vertex " + std::to_string(v) + " out of range (the mesh has " +
                  std::to_string(topology.vertexCount()) + " vertices)");
  }
  void validate();

  const SliceDomain& domainOf(const CircumferenceDefinition& c) const {
    return c.part < 0 ? *wholeMesh : *partDomains[static_cast<std::size_t>(c.part)];
  }
  Linearisation linearise(const MeasurementDefinition& m, const Vertices& v) const;
};

void Measurer::Impl::validate() {
  if (!set.up.allFinite() || set.up.norm() == 0.0)
    throw std::invalid_argument("measurement set: the up axis must be finite and not zero");
  set.up.normalize();
  const std::vector<int> component = components(topology);
  const auto connected = [&](int a, int b) {
    return component[static_cast<std::size_t>(a)] == component[static_cast<std::size_t>(b)];
  };
  const auto checkGeodesic = [&](const MeasurementDefinition& m, const GeodesicDefinition& g) {
    checkVertex(m, g.from, "from");
    checkVertex(m, g.to, "to");
    if (!connected(g.from, g.to))
      fail(m, "no edge path joins vertices " + std::to_string(g.from) + " and " +
                  std::to_string(g.to));
  };
  partDomains.resize(set.parts.size());
  int masses = 0;
  for (const MeasurementDefinition& m : set.measurements) {
    if (m.isMass() && ++masses > 1) fail(m, "a measurement set defines at most one body mass");
    std::visit(Overloaded{
                   [&](const EuclideanDefinition& d) {
                     checkVertex(m, d.from, "from");
                     checkVertex(m, d.to, "to");
                   },
                   [&](const GeodesicDefinition& d) { checkGeodesic(m, d); },
                   [&](const CompositeDefinition& d) {
                     if (d.paths.empty()) fail(m, "a composite needs at least one geodesic");
                     for (const GeodesicDefinition& g : d.paths)
                       checkGeodesic(m, g);
                   },
                   [&](const HeightDefinition& d) {
                     checkVertex(m, d.top, "top");
                     if (d.bottom != -1) checkVertex(m, d.bottom, "bottom");
                   },
                   [&](const MassDefinition& d) {
                     if (!(d.density > 0.0) || !std::isfinite(d.density))
                       fail(m, "the density must be a positive number");
                     int open = 0;
                     for (int e = 0; e < topology.edgeCount(); ++e)
                       open += topology.isBoundaryEdge(e) ? 1 : 0;
                     if (open > 0)
                       fail(m, "a mass needs a closed mesh, and this one has " +
                                   std::to_string(open) + " boundary edges");
                   },
                   [&](const CircumferenceDefinition& d) {
                     checkVertex(m, d.point, "point");
                     if (d.normalAxis) {
                       checkVertex(m, (*d.normalAxis)[0], "normal axis");
                       checkVertex(m, (*d.normalAxis)[1], "normal axis");
                       if ((*d.normalAxis)[0] == (*d.normalAxis)[1])
                         fail(m, "the normal axis needs two different vertices");
                     } else if (!d.normal.allFinite() || d.normal.norm() == 0.0) {
                       fail(m, "the plane normal must be finite and not zero");
                     }
                     if (d.part < -1 || d.part >= static_cast<int>(set.parts.size()))
                       fail(m, "body part " + std::to_string(d.part) +
                                   " out of range (the set has " +
                                   std::to_string(set.parts.size()) + " parts)");
                     if (d.part == -1) {
                       if (!wholeMesh) {
                         std::vector<int> all(static_cast<std::size_t>(topology.faceCount()));
                         std::iota(all.begin(), all.end(), 0);
                         wholeMesh = std::make_unique<SliceDomain>(topology, std::move(all));
                       }
                       return;
                     }
                     const BodyPart& part = set.parts[static_cast<std::size_t>(d.part)];
                     if (part.faces.empty()) fail(m, "body part '" + part.name + "' has no faces");
                     auto& domain = partDomains[static_cast<std::size_t>(d.part)];
                     if (!domain) {
                       try {
                         domain = std::make_unique<SliceDomain>(topology, part.faces);
                       } catch (const std::invalid_argument& e) {
                         fail(m, "body part '" + part.name + "': " + e.what());
                       }
                     }
                   },
               },
               m.shape);
  }
}

Linearisation Measurer::Impl::linearise(const MeasurementDefinition& m, const Vertices& v) const {
  const auto pathSegments = [&](const GeodesicDefinition& g, Linearisation& lin) {
    // validate() checked that an edge path exists, so only NaN coordinates can hide the target.
    const std::optional<EdgePath> p = shortestEdgePath(topology, v, g.from, g.to);
    if (!p) {
      lin.value = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    for (std::size_t i = 0; i + 1 < p->vertices.size(); ++i) {
      lin.segments.push_back(
          {{p->vertices[i], p->vertices[i], 0.0}, {p->vertices[i + 1], p->vertices[i + 1], 0.0}});
      lin.value += lin.segmentLength(lin.segments.back(), v);
    }
  };
  return std::visit(Overloaded{
                        [&](const EuclideanDefinition& d) {
                          Linearisation lin;
                          lin.segments.push_back({{d.from, d.from, 0.0}, {d.to, d.to, 0.0}});
                          lin.value = lin.segmentLength(lin.segments.front(), v);
                          return lin;
                        },
                        [&](const GeodesicDefinition& d) {
                          Linearisation lin;
                          pathSegments(d, lin);
                          return lin;
                        },
                        [&](const CompositeDefinition& d) {
                          Linearisation lin;
                          for (const GeodesicDefinition& g : d.paths)
                            pathSegments(g, lin);
                          return lin;
                        },
                        [&](const HeightDefinition& d) {
                          return heightLinearisation(v, set.up, d.top, d.bottom);
                        },
                        [&](const MassDefinition& d) {
                          // No segments: the energies take a mass whole (core/fit/MassEnergy.h).
                          Linearisation lin;
                          lin.value = d.kilogramsPerCubicMillimetre() * enclosedVolume(faces, v);
                          return lin;
                        },
                        [&](const CircumferenceDefinition& d) {
                          const VertexPlane plane{d.point, d.normal, d.normalAxis};
                          const CircumferenceHull hull = circumferenceHull(
                              domainOf(d), v, plane.on(v), v.row(d.point).transpose());
                          Linearisation lin = hullLinearisation(hull, v);
                          lin.defect = girthDefect(hull, d.part < 0);
                          return lin;
                        },
                    },
                    m.shape);
}

Measurer::Measurer(Faces faces, MeasurementSet set) {
  if (faces.size() > 0 && faces.minCoeff() < 0)
    throw std::invalid_argument("measurement topology: a face refers to a negative vertex index");
  impl_ = std::make_unique<Impl>(std::move(faces), std::move(set));
  impl_->validate();
}
Measurer::~Measurer() = default;
Measurer::Measurer(Measurer&&) noexcept = default;
Measurer& Measurer::operator=(Measurer&&) noexcept = default;

int Measurer::count() const {
  return static_cast<int>(impl_->set.measurements.size());
}
const MeasurementSet& Measurer::set() const {
  return impl_->set;
}
const Faces& Measurer::faces() const {
  return impl_->faces;
}

namespace {
void checkCall(int index, int count, const Vertices& vertices, int vertexCount) {
  if (index < 0 || index >= count)
    throw std::out_of_range("measurement index " + std::to_string(index) + " out of range (" +
                            std::to_string(count) + " measurements)");
  if (vertices.rows() < vertexCount)
    throw std::invalid_argument("measure: " + std::to_string(vertices.rows()) +
                                " vertices given, the topology needs " +
                                std::to_string(vertexCount));
}
} // namespace

Linearisation Measurer::linearise(int index, const Vertices& vertices) const {
  checkCall(index, count(), vertices, impl_->topology.vertexCount());
  return impl_->linearise(impl_->set.measurements[static_cast<std::size_t>(index)], vertices);
}

double Measurer::measure(int index, const Vertices& vertices) const {
  return linearise(index, vertices).value;
}

Eigen::VectorXd Measurer::measureAll(const Vertices& vertices) const {
  Eigen::VectorXd values(count());
  for (int i = 0; i < count(); ++i)
    values[i] = measure(i, vertices);
  return values;
}

VertexGradient Measurer::gradient(int index, const Vertices& vertices) const {
  checkCall(index, count(), vertices, impl_->topology.vertexCount());
  const MeasurementDefinition& m = impl_->set.measurements[static_cast<std::size_t>(index)];
  if (const auto* c = std::get_if<CircumferenceDefinition>(&m.shape)) {
    const VertexPlane plane{c->point, c->normal, c->normalAxis};
    const CircumferenceHull hull = circumferenceHull(
        impl_->domainOf(*c), vertices, plane.on(vertices), vertices.row(c->point).transpose());
    return circumferenceGradient(hull, vertices, plane);
  }
  if (const auto* mass = std::get_if<MassDefinition>(&m.shape)) {
    Vertices dense;
    enclosedVolumeGradient(impl_->faces, vertices.topRows(impl_->topology.vertexCount()), dense);
    VertexGradient out;
    out.reserve(std::size_t(dense.rows()));
    for (Eigen::Index v = 0; v < dense.rows(); ++v)
      out.emplace_back(int(v), mass->kilogramsPerCubicMillimetre() * dense.row(v).transpose());
    return out;
  }
  return segmentLengthGradient(impl_->linearise(m, vertices), vertices);
}

} // namespace mensura
