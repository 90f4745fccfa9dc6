#include "core/population/synthetic/SurfaceRemesher.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace mensura::synth {

namespace {

struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status);
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;
using P = OpenMesh::Vec3d;

Vec3 toEigen(const P& p) { return {p[0], p[1], p[2]}; }
P toOm(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

class Remesher {
public:
  Remesher(const TriangleMesh& input, const std::function<double(const Vec3&)>& sdf,
           const RemeshOptions& options)
      : sdf_(sdf), options_(options) {
    mesh_.add_property(size_);
    std::vector<Mesh::VertexHandle> vh;
    vh.reserve(std::size_t(input.vertexCount()));
    for (int i = 0; i < input.vertexCount(); ++i)
      vh.push_back(mesh_.add_vertex(toOm(input.vertices.row(i).transpose())));
    for (int f = 0; f < input.faceCount(); ++f)
      mesh_.add_face(vh[std::size_t(input.faces(f, 0))], vh[std::size_t(input.faces(f, 1))],
                     vh[std::size_t(input.faces(f, 2))]);
    // Average edge length for the budget: an equilateral triangle of side L has area
    // sqrt(3)/4 L^2, weighted by the local relative size.
    double weightedArea = 0.0;
    for (const auto f : mesh_.faces()) {
      auto it = mesh_.cfv_iter(f);
      const P a = mesh_.point(*it), b = mesh_.point(*++it), c = mesh_.point(*++it);
      const double area = 0.5 * ((b - a) % (c - a)).norm();
      const double r = relative(toEigen((a + b + c) / 3.0));
      weightedArea += area / (r * r);
    }
    base_ = std::sqrt(weightedArea / (std::sqrt(3.0) / 4.0 * options.targetFaces));
    updateSizes();
  }

  TriangleMesh run() {
    for (int i = 0; i < options_.iterations; ++i) {
      splitLongEdges();
      collapseShortEdges();
      equaliseValences();
      relax();
      project(1);
    }
    if (options_.exactFaceCount) meetBudget();
    for (int i = 0; i < 2; ++i) {
      equaliseValences();
      relax();
      project(2);
    }
    project(3);
    return extract();
  }

private:
  double relative(const Vec3& p) const {
    return options_.relativeEdgeLength ? options_.relativeEdgeLength(p) : 1.0;
  }
  // Target edge lengths are cached per vertex (refreshed at each projection) and averaged
  // along edges; a vertex made by a split takes its edge's value.
  void updateSizes() {
    for (const auto v : mesh_.vertices())
      mesh_.property(size_, v) = base_ * relative(toEigen(mesh_.point(v)));
  }
  double target(Mesh::VertexHandle v) const { return mesh_.property(size_, v); }
  double target(Mesh::EdgeHandle e) const {
    const auto h = mesh_.halfedge_handle(e, 0);
    return 0.5 * (target(mesh_.to_vertex_handle(h)) + target(mesh_.from_vertex_handle(h)));
  }

  void splitLongEdges() {
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto e : mesh_.edges()) {
        if (mesh_.status(e).deleted()) continue;
        if (mesh_.calc_edge_length(e) > 4.0 / 3.0 * target(e)) {
          splitEdge(e);
          changed = true;
        }
      }
    }
  }

  void splitEdge(Mesh::EdgeHandle e) {
    const auto h = mesh_.halfedge_handle(e, 0);
    const P mid = 0.5 * (mesh_.point(mesh_.to_vertex_handle(h)) +
                         mesh_.point(mesh_.from_vertex_handle(h)));
    const double size = target(e);
    const auto v = mesh_.split(e, mid);
    mesh_.property(size_, v) = size;
  }

  // Face normal (unnormalised) of (a, b, c).
  static P normal(const P& a, const P& b, const P& c) { return (b - a) % (c - a); }

  // Moving v to `to` keeps every face around v (except those in `skip`) facing the same way
  // and away from degenerate.
  bool moveIsSafe(Mesh::VertexHandle v, const P& to, Mesh::FaceHandle skip0,
                  Mesh::FaceHandle skip1) const {
    for (const auto h : mesh_.voh_range(v)) {
      const auto f = mesh_.face_handle(h);
      if (!f.is_valid() || f == skip0 || f == skip1) continue;
      const P& b = mesh_.point(mesh_.to_vertex_handle(h));
      const P& c = mesh_.point(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h)));
      const P before = normal(mesh_.point(v), b, c), after = normal(to, b, c);
      const double nb = before.norm(), na = after.norm();
      if (na < 1e-12 * (1.0 + nb)) return false;
      if ((before | after) < 0.5 * nb * na) return false; // turned by more than 60 degrees
    }
    return true;
  }

  bool tryCollapse(Mesh::HalfedgeHandle h, double maxLength) {
    if (!mesh_.is_collapse_ok(h)) return false;
    const auto from = mesh_.from_vertex_handle(h), to = mesh_.to_vertex_handle(h);
    const P& p = mesh_.point(to);
    for (const auto n : mesh_.vv_range(from))
      if ((mesh_.point(n) - p).norm() > maxLength) return false;
    const auto f0 = mesh_.face_handle(h), f1 = mesh_.face_handle(mesh_.opposite_halfedge_handle(h));
    if (!moveIsSafe(from, p, f0, f1)) return false;
    mesh_.collapse(h);
    return true;
  }

  void collapseShortEdges() {
    for (int pass = 0; pass < 3; ++pass) {
      bool changed = false;
      for (const auto e : mesh_.edges()) {
        if (mesh_.status(e).deleted()) continue;
        const double l = target(e);
        if (mesh_.calc_edge_length(e) >= 0.8 * l) continue;
        const auto h0 = mesh_.halfedge_handle(e, 0), h1 = mesh_.halfedge_handle(e, 1);
        // Keep the vertex of higher valence, which tends towards 6 afterwards.
        const bool firstIntoSecond =
            mesh_.valence(mesh_.to_vertex_handle(h0)) >= mesh_.valence(mesh_.to_vertex_handle(h1));
        if (tryCollapse(firstIntoSecond ? h0 : h1, 4.0 / 3.0 * l) ||
            tryCollapse(firstIntoSecond ? h1 : h0, 4.0 / 3.0 * l))
          changed = true;
      }
      if (!changed) break;
    }
    mesh_.garbage_collection();
  }

  void equaliseValences() {
    for (int pass = 0; pass < 2; ++pass)
      for (const auto e : mesh_.edges()) {
        if (!mesh_.is_flip_ok(e)) continue;
        const auto h0 = mesh_.halfedge_handle(e, 0), h1 = mesh_.halfedge_handle(e, 1);
        const auto v0 = mesh_.to_vertex_handle(h0), v1 = mesh_.to_vertex_handle(h1);
        const auto a = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h0));
        const auto b = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h1));
        const auto dev = [&](Mesh::VertexHandle v, int delta) {
          const int d = int(mesh_.valence(v)) + delta - 6;
          return d * d;
        };
        const int before = dev(v0, 0) + dev(v1, 0) + dev(a, 0) + dev(b, 0);
        const int after = dev(v0, -1) + dev(v1, -1) + dev(a, 1) + dev(b, 1);
        if (after >= before) continue;
        // Geometry: only between nearly coplanar faces, and the new faces must face the
        // same way. Quad (v0, a, v1, b) counter-clockwise; new diagonal a-b.
        const P &p0 = mesh_.point(v0), &p1 = mesh_.point(v1), &pa = mesh_.point(a),
                &pb = mesh_.point(b);
        const P n0 = normal(p1, p0, pa), n1 = normal(p0, p1, pb);
        if ((n0 | n1) < 0.7 * n0.norm() * n1.norm()) continue;
        const P m0 = normal(pa, pb, p0), m1 = normal(pb, pa, p1);
        const P avg = n0.normalized() + n1.normalized();
        if ((m0 | avg) <= 0.2 * m0.norm() || (m1 | avg) <= 0.2 * m1.norm()) continue;
        mesh_.flip(e);
      }
  }

  P vertexNormal(Mesh::VertexHandle v) const {
    P n(0, 0, 0);
    for (const auto h : mesh_.voh_range(v)) {
      if (!mesh_.face_handle(h).is_valid()) continue;
      const P& b = mesh_.point(mesh_.to_vertex_handle(h));
      const P& c = mesh_.point(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h)));
      n += normal(mesh_.point(v), b, c);
    }
    const double len = n.norm();
    return len > 0 ? n / len : n;
  }

  void relax() {
    std::vector<P> next(mesh_.n_vertices());
    for (const auto v : mesh_.vertices()) {
      P c(0, 0, 0);
      int k = 0;
      for (const auto n : mesh_.vv_range(v)) {
        c += mesh_.point(n);
        ++k;
      }
      const P& p = mesh_.point(v);
      if (k == 0) {
        next[v.idx()] = p;
        continue;
      }
      c /= double(k);
      const P n = vertexNormal(v);
      const P moved = c + n * ((p - c) | n); // the centroid, in the tangent plane
      next[v.idx()] = moveIsSafe(v, moved, Mesh::FaceHandle(), Mesh::FaceHandle()) ? moved : p;
    }
    for (const auto v : mesh_.vertices()) mesh_.set_point(v, next[v.idx()]);
  }

  // Newton steps onto the zero level set, with a tetrahedral gradient stencil (4 evaluations
  // give the value and the gradient).
  void project(int steps) {
    const double h = 0.2;
    static const Vec3 k[4] = {{1, -1, -1}, {-1, -1, 1}, {-1, 1, -1}, {1, 1, 1}};
    for (const auto v : mesh_.vertices()) {
      Vec3 p = toEigen(mesh_.point(v));
      const Vec3 start = p;
      mesh_.property(size_, v) = base_ * relative(p);
      for (int s = 0; s < steps; ++s) {
        double value = 0.0;
        Vec3 grad = Vec3::Zero();
        for (const Vec3& d : k) {
          const double f = sdf_(p + h * d);
          value += 0.25 * f;
          grad += f * d / (4.0 * h);
        }
        const double g2 = grad.squaredNorm();
        if (g2 < 1e-12) break;
        p -= value * grad / g2;
        if (std::abs(value) < 1e-4) break;
      }
      // A vertex never jumps far (that would tangle the mesh near thin features).
      const Vec3 step = p - start;
      const double limit = 0.5 * target(v);
      if (step.norm() > limit) p = start + step * (limit / step.norm());
      const P to = toOm(p);
      if (moveIsSafe(v, to, Mesh::FaceHandle(), Mesh::FaceHandle())) mesh_.set_point(v, to);
    }
  }

  // Splits the longest or collapses the shortest edges until the face count is the budget.
  void meetBudget() {
    const int target = (options_.targetFaces + 1) / 2 * 2;
    while (int(mesh_.n_faces()) != target) {
      const bool grow = int(mesh_.n_faces()) < target;
      const int steps = std::abs(target - int(mesh_.n_faces())) / 2;
      std::vector<std::pair<double, int>> edges;
      for (const auto e : mesh_.edges())
        if (!mesh_.status(e).deleted())
          edges.emplace_back(mesh_.calc_edge_length(e) / this->target(e), e.idx());
      if (grow) std::sort(edges.begin(), edges.end(), std::greater<>());
      else std::sort(edges.begin(), edges.end());
      int done = 0;
      std::vector<char> touched(mesh_.n_vertices() + 2 * std::size_t(steps) + 8, 0);
      for (const auto& [ratio, idx] : edges) {
        if (done >= steps) break;
        const auto e = mesh_.edge_handle(idx);
        if (mesh_.status(e).deleted()) continue;
        const auto h = mesh_.halfedge_handle(e, 0);
        const auto a = mesh_.to_vertex_handle(h), b = mesh_.from_vertex_handle(h);
        if (touched[std::size_t(a.idx())] || touched[std::size_t(b.idx())]) continue;
        touched[std::size_t(a.idx())] = touched[std::size_t(b.idx())] = 1;
        if (grow) {
          splitEdge(e);
          ++done;
        } else if (tryCollapse(h, 2.0 * this->target(e)) ||
                   tryCollapse(mesh_.opposite_halfedge_handle(h), 2.0 * this->target(e))) {
          ++done;
        }
      }
      mesh_.garbage_collection();
      if (done == 0) break; // cannot happen on a closed mesh of reasonable size
    }
  }

  TriangleMesh extract() {
    mesh_.garbage_collection();
    TriangleMesh out;
    out.vertices.resize(int(mesh_.n_vertices()), 3);
    for (const auto v : mesh_.vertices()) out.vertices.row(v.idx()) = toEigen(mesh_.point(v));
    out.faces.resize(int(mesh_.n_faces()), 3);
    for (const auto f : mesh_.faces()) {
      int c = 0;
      for (const auto v : mesh_.fv_range(f)) out.faces(f.idx(), c++) = v.idx();
    }
    return out;
  }

  Mesh mesh_;
  const std::function<double(const Vec3&)>& sdf_;
  const RemeshOptions& options_;
  double base_ = 1.0;
  OpenMesh::VPropHandleT<double> size_;
};

} // namespace

TriangleMesh remeshOntoSurface(const TriangleMesh& input,
                               const std::function<double(const Vec3&)>& sdf,
                               const RemeshOptions& options) {
  return Remesher(input, sdf, options).run();
}

} // namespace mensura::synth
