#include "core/population/synthetic/SdfPrimitives.h"

namespace mensura::synth {

Frame Frame::fromYZ(const Vec3& origin, const Vec3& yAxis, const Vec3& zHint) {
  Frame f;
  f.origin = origin;
  const Vec3 y = yAxis.normalized();
  const Vec3 z = (zHint - zHint.dot(y) * y).normalized();
  f.axes.col(0) = y.cross(z);
  f.axes.col(1) = y;
  f.axes.col(2) = z;
  return f;
}

double Ellipsoid::distance(const Vec3& p) const {
  const Vec3 q = frame.toLocal(p);
  const double k0 = q.cwiseQuotient(radii).norm();
  const double k1 = q.cwiseQuotient(radii.cwiseProduct(radii)).norm();
  if (k1 < 1e-12) return -radii.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

Box Ellipsoid::bounds() const {
  Box box;
  for (int i = 0; i < 3; ++i) {
    const double extent = (frame.axes.row(i).cwiseAbs().transpose().cwiseProduct(radii)).sum();
    box.lo[i] = frame.origin[i] - extent;
    box.hi[i] = frame.origin[i] + extent;
  }
  return box;
}

double RoundCone::distance(const Vec3& p) const {
  // Exact distance to a round cone (I. Quilez, "sdRoundCone", arbitrary endpoints).
  const Vec3 ba = b - a;
  const double l2 = ba.squaredNorm();
  const double rr = ra - rb;
  const double a2 = l2 - rr * rr;
  const double il2 = 1.0 / l2;
  const Vec3 pa = p - a;
  const double y = pa.dot(ba);
  const double z = y - l2;
  const double x2 = (pa * l2 - ba * y).squaredNorm();
  const double y2 = y * y * l2;
  const double z2 = z * z * l2;
  const double k = (rr >= 0 ? 1.0 : -1.0) * rr * rr * x2;
  if ((z >= 0 ? 1.0 : -1.0) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - rb;
  if ((y >= 0 ? 1.0 : -1.0) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - ra;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - ra;
}

Box RoundCone::bounds() const {
  Box box;
  box.extend(a - Vec3::Constant(ra));
  box.extend(a + Vec3::Constant(ra));
  box.extend(b - Vec3::Constant(rb));
  box.extend(b + Vec3::Constant(rb));
  return box;
}

SweptSection::Slice SweptSection::slice(double s) const {
  const auto v = table.evaluate(s);
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

namespace {
// The section norm g(a, b) and its partial derivatives.
double sectionNorm(double a, double b, double q, double* ga, double* gb) {
  const double a2 = a * a, b2 = b * b;
  const double g2 = std::sqrt(a2 + b2);
  const double s4 = a2 * a2 + b2 * b2;
  const double g4 = std::sqrt(std::sqrt(s4));
  if (ga) {
    if (g2 < 1e-12) {
      *ga = *gb = 0.0;
    } else {
      const double g43 = g4 * g4 * g4;
      *ga = (1 - q) * a / g2 + q * a2 * a / g43;
      *gb = (1 - q) * b / g2 + q * b2 * b / g43;
    }
  }
  return (1 - q) * g2 + q * g4;
}
} // namespace

double SweptSection::normalisedRadius(const Vec3& p) const {
  const Slice c = slice(std::clamp(p.y(), s0, s1));
  const double dz = p.z() - c.cz;
  return sectionNorm((p.x() - c.cx) / c.halfWidth, dz / (dz > 0 ? c.frontDepth : c.backDepth),
                     c.q, nullptr, nullptr);
}

double SweptSection::distance(const Vec3& p) const {
  const Vec3 q = frame.toLocal(p);
  const double s = std::clamp(q.y(), s0, s1);
  Profiles<6>::Values dv;
  const Profiles<6>::Values v = table.evaluate(s, &dv);
  const double w = v[HalfWidth], fr = v[FrontDepth], bk = v[BackDepth];
  const double cx = v[CentreX], cz = v[CentreZ], sq = v[Squareness];
  const double dw = dv[HalfWidth], dfr = dv[FrontDepth], dbk = dv[BackDepth];
  const double dcx = dv[CentreX], dcz = dv[CentreZ];
  const double dz = q.z() - cz;
  const bool isFront = dz > 0;
  const double d = isFront ? fr : bk;
  const double dd = isFront ? dfr : dbk;
  const double a = (q.x() - cx) / w, b = dz / d;
  double ga, gb;
  const double g = sectionNorm(a, b, sq, &ga, &gb);
  double side;
  if (g < 1e-9) {
    side = -std::min(w, d);
  } else {
    const double gx = ga / w, gz = gb / d;
    // The axial term is taken at the surface point of the same direction (a / g, b / g), so
    // that the estimate is (radial gap) x cos(surface slope) rather than shrinking with the
    // distance from the axis: the latter made far-away tapers look close and inflated blends.
    const double gs = (q.y() > s0 && q.y() < s1)
                          ? ga * (-dcx / w - a / g * dw / w) + gb * (-dcz / d - b / g * dd / d)
                          : 0.0;
    side = (g - 1.0) / std::sqrt(gx * gx + gz * gz + gs * gs);
  }
  return smoothMax(smoothMax(side, s0 - q.y(), capBlend), q.y() - s1, capBlend);
}

Box SweptSection::bounds() const {
  // Sample the profiles; the monotone splines stay within their knot values.
  double maxW = 0, maxF = 0, maxB = 0, minCx = 0, maxCx = 0, minCz = 0, maxCz = 0;
  for (int i = 0; i <= 64; ++i) {
    const Slice c = slice(s0 + (s1 - s0) * i / 64.0);
    maxW = std::max(maxW, c.halfWidth);
    maxF = std::max(maxF, c.frontDepth);
    maxB = std::max(maxB, c.backDepth);
    minCx = std::min(minCx, c.cx);
    maxCx = std::max(maxCx, c.cx);
    minCz = std::min(minCz, c.cz);
    maxCz = std::max(maxCz, c.cz);
  }
  Box box;
  for (double x : {minCx - maxW, maxCx + maxW})
    for (double y : {s0, s1})
      for (double z : {minCz - maxB, maxCz + maxF}) box.extend(frame.toWorld(Vec3(x, y, z)));
  return box;
}

} // namespace mensura::synth
