#pragma once
// Signed-distance primitives the synthetic body is modelled from (negative inside, mm), and the
// smooth blends that join them. The distances are first-order estimates (value / gradient
// norm) where exact ones are costly; they are exact on the zero level set, which is all the
// mesher and the projection need, and close to metric near it, which the blends need.

#include "core/population/synthetic/Profile.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace mensura::synth {

using Vec3 = Eigen::Vector3d;

// Polynomial smooth minimum (union) with blend radius k >= 0.
inline double smoothMin(double a, double b, double k) {
  if (k <= 0.0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
// Smooth maximum (intersection); smoothMax(a, -b, k) subtracts b from a.
inline double smoothMax(double a, double b, double k) { return -smoothMin(-a, -b, k); }

// An orthonormal frame: world = origin + x * axes.col(0) + y * axes.col(1) + z * axes.col(2).
struct Frame {
  Vec3 origin = Vec3::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();

  Vec3 toLocal(const Vec3& p) const { return axes.transpose() * (p - origin); }
  Vec3 toWorld(const Vec3& q) const { return origin + axes * q; }
  // A frame whose local y axis is `yAxis` and whose local z axis is as close to `zHint` as
  // possible (both in world coordinates, need not be unit).
  static Frame fromYZ(const Vec3& origin, const Vec3& yAxis, const Vec3& zHint);
};

// Axis-aligned box, for culling primitives far from a query point.
struct Box {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void pad(double r) {
    lo.array() -= r;
    hi.array() += r;
  }
  // Lower bound of the distance from p to anything inside the box.
  double distance(const Vec3& p) const {
    return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
  }
};

// Ellipsoid with semi-axes `radii` along the frame axes.
struct Ellipsoid {
  Frame frame;
  Vec3 radii = Vec3::Ones();
  double distance(const Vec3& p) const;
  Box bounds() const;
};

// Cone with spherical caps of radius ra at a and rb at b (a capsule when ra == rb).
struct RoundCone {
  Vec3 a = Vec3::Zero(), b = Vec3::UnitY();
  double ra = 1.0, rb = 1.0;
  double distance(const Vec3& p) const;
  Box bounds() const;
};

// A generalised cylinder: a straight axis along the frame's local y from s0 to s1 (cut flat
// there, with rounded rims; the ends lie inside neighbouring primitives), with a cross-section
// in the local (x, z) plane that varies along the axis. With a = (x - cx) / halfWidth and
// b = (z - cz) / depth (depth = frontDepth where z > cz, backDepth behind), the section is
//   g(a, b) = (1 - q) (a^2 + b^2)^(1/2) + q (a^4 + b^4)^(1/4) = 1,
// an ellipse for squareness q = 0 and a rounded rectangle for q = 1 (superellipse-like without
// pow, which is slow). Local x is the body's lateral direction (or the limb's), local z its
// front.
struct SweptSection {
  Frame frame;
  double s0 = 0.0, s1 = 1.0;
  double capBlend = 0.0; // rounds the rims of the flat ends
  // Channels along s: halfWidth, frontDepth, backDepth, cx, cz, squareness.
  enum Channel { HalfWidth, FrontDepth, BackDepth, CentreX, CentreZ, Squareness };
  Profiles<6> table;

  // The section at height s along the axis.
  struct Slice {
    double halfWidth, frontDepth, backDepth, cx, cz, q;
  };
  Slice slice(double s) const;

  // The section norm g of local point q: 1 on the surface, < 1 inside.
  double normalisedRadius(const Vec3& q) const;
  double distance(const Vec3& p) const;
  Box bounds() const;
};

} // namespace mensura::synth
