#include "core/eval/SurfaceDistance.h"

#include <Eigen/Geometry> // cross(): without it the template is declared but never instantiated

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace mensura::eval {
namespace {

using Vec = Eigen::Vector3d;

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5), and
// the feature it lies on: 0..2 = vertex a, b, c; 3..5 = edge ab, bc, ca; 6 = the face.
std::pair<Vec, int> closestOnTriangle(const Vec& p, const Vec& a, const Vec& b, const Vec& c) {
  const Vec ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, 0};
  const Vec bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, 3};
  }
  const Vec cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, 5};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), 4};
  }
  const double denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0.0)) return {a, 0}; // degenerate: all corners coincide
  const double v = vb / denominator, w = vc / denominator;
  return {a + ab * v + ac * w, 6};
}

double boxDistanceSquared(const Vec& p, const Vec& lo, const Vec& hi) {
  const Vec d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

} // namespace

SurfaceDistance::SurfaceDistance(Vertices vertices, Faces faces)
    : vertices_(std::move(vertices)), faces_(std::move(faces)) {
  const int nv = int(vertices_.rows()), nf = int(faces_.rows());
  if (nf == 0) throw std::invalid_argument("SurfaceDistance: the surface has no face");
  if (!vertices_.allFinite()) throw std::invalid_argument("SurfaceDistance: non-finite vertex");
  if (faces_.minCoeff() < 0 || faces_.maxCoeff() >= nv)
    throw std::invalid_argument("SurfaceDistance: face index out of range");

  faceNormals_.setZero(nf, 3);
  vertexNormals_.setZero(nv, 3);
  edgeNormals_.assign(std::size_t(nf) * 3, Vec::Zero());
  std::map<std::pair<int, int>, Vec> edgeSums;
  for (int f = 0; f < nf; ++f) {
    const Vec a = vertices_.row(faces_(f, 0)), b = vertices_.row(faces_(f, 1)),
              c = vertices_.row(faces_(f, 2));
    const Vec n = (b - a).cross(c - a);
    if (!(n.norm() > 0.0)) continue;
    const Vec unit = n.normalized();
    faceNormals_.row(f) = unit;
    const Vec corner[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const Vec e1 = corner[(k + 1) % 3] - corner[k], e2 = corner[(k + 2) % 3] - corner[k];
      const double cosine = std::clamp(e1.normalized().dot(e2.normalized()), -1.0, 1.0);
      vertexNormals_.row(faces_(f, k)) += std::acos(cosine) * unit.transpose();
      const int i = faces_(f, k), j = faces_(f, (k + 1) % 3);
      edgeSums[{std::min(i, j), std::max(i, j)}] += unit;
    }
  }
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = faces_(f, k), j = faces_(f, (k + 1) % 3);
      edgeNormals_[std::size_t(3 * f + k)] = edgeSums[{std::min(i, j), std::max(i, j)}];
    }

  order_.resize(std::size_t(nf));
  for (int f = 0; f < nf; ++f)
    order_[std::size_t(f)] = f;
  nodes_.reserve(std::size_t(2 * nf));
  build(0, nf);
}

int SurfaceDistance::build(int first, int count) {
  const int index = int(nodes_.size());
  nodes_.emplace_back();
  Vec lo = Vec::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int t = first; t < first + count; ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec v = vertices_.row(faces_(order_[std::size_t(t)], k));
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  nodes_[std::size_t(index)].lo = lo;
  nodes_[std::size_t(index)].hi = hi;
  if (count <= 4) {
    nodes_[std::size_t(index)].first = first;
    nodes_[std::size_t(index)].count = count;
    return index;
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const auto centroid = [&](int f) {
    return vertices_(faces_(f, 0), axis) + vertices_(faces_(f, 1), axis) +
           vertices_(faces_(f, 2), axis);
  };
  const auto begin = order_.begin() + first, middle = begin + count / 2,
             end = begin + count;
  std::nth_element(begin, middle, end, [&](int a, int b) {
    const double ca = centroid(a), cb = centroid(b);
    return ca < cb || (ca == cb && a < b);
  });
  const int left = build(first, count / 2);
  const int right = build(first + count / 2, count - count / 2);
  nodes_[std::size_t(index)].left = left;
  nodes_[std::size_t(index)].right = right;
  return index;
}

SurfaceDistance::Closest SurfaceDistance::closest(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  Vec bestPoint = Vec::Zero();
  int bestFace = -1, bestFeature = 6;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[std::size_t(stack[--top])];
    if (boxDistanceSquared(p, node.lo, node.hi) >= best) continue;
    if (node.left < 0) {
      for (int t = node.first; t < node.first + node.count; ++t) {
        const int f = order_[std::size_t(t)];
        const auto [q, feature] =
            closestOnTriangle(p, vertices_.row(faces_(f, 0)), vertices_.row(faces_(f, 1)),
                              vertices_.row(faces_(f, 2)));
        const double d = (p - q).squaredNorm();
        if (d < best) {
          best = d;
          bestPoint = q;
          bestFace = f;
          bestFeature = feature;
        }
      }
      continue;
    }
    // Nearer child last, so it is searched first.
    const Node& l = nodes_[std::size_t(node.left)];
    const Node& r = nodes_[std::size_t(node.right)];
    const bool leftFirst =
        boxDistanceSquared(p, l.lo, l.hi) <= boxDistanceSquared(p, r.lo, r.hi);
    stack[top++] = leftFirst ? node.right : node.left;
    stack[top++] = leftFirst ? node.left : node.right;
  }
  Vec normal;
  if (bestFeature < 3) normal = vertexNormals_.row(faces_(bestFace, bestFeature));
  else if (bestFeature < 6) normal = edgeNormals_[std::size_t(3 * bestFace + bestFeature - 3)];
  else normal = faceNormals_.row(bestFace);
  const double distance = std::sqrt(best);
  return {(p - bestPoint).dot(normal) < 0.0 ? -distance : distance, bestPoint, bestFace};
}

Eigen::VectorXd SurfaceDistance::signedDistances(const Vertices& points) const {
  Eigen::VectorXd d(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    d(i) = signedDistance(points.row(i).transpose());
  return d;
}

DistanceSummary summariseDistances(const Eigen::VectorXd& distances) {
  if (distances.size() == 0) return {};
  const double n = double(distances.size());
  return {distances.cwiseAbs().sum() / n, std::sqrt(distances.squaredNorm() / n),
          distances.cwiseAbs().maxCoeff()};
}

} // namespace mensura::eval
