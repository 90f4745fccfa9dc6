#include "core/population/synthetic/TemplateLandmarks.h"

#include "core/model/BodyMeasurements.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>

namespace mensura::synth {

namespace {

const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ();
// Parts after the segments' own (defineParts), for girths whose planes cross segment boundaries.
const char* const thighGirthPartName = "thigh_girth_right";
const char* const buttockGirthPartName = "buttock_girth";
constexpr int thighGirthPart = segmentCount, buttockGirthPart = segmentCount + 1;

Vec3 mirrorX(const Vec3& p) { return {-p.x(), p.y(), p.z()}; }

// The left-side segment for sigma = +1, its mirror image for sigma = -1.
Segment onSide(Segment left, double sigma) { return sigma > 0 ? left : mirrored(left); }

Vec3 centroid(const TriangleMesh& m, int f) {
  return (m.vertices.row(m.faces(f, 0)) + m.vertices.row(m.faces(f, 1)) +
          m.vertices.row(m.faces(f, 2)))
             .transpose() /
         3.0;
}

// A point given in a segment core's local coordinates (x lateral, s along, z front).
Vec3 onCore(const BodyTemplate& t, Segment s, double x, double along, double z) {
  return t.shape.segment(s).core.frame.toWorld(Vec3(x, along, z));
}
SweptSection::Slice coreSlice(const BodyTemplate& t, Segment s, double along) {
  return t.shape.segment(s).core.slice(along);
}
double coreLength(const BodyTemplate& t, Segment s) { return t.shape.segment(s).core.s1; }

// Searches over the template's vertices.
class Finder {
public:
  explicit Finder(const BodyTemplate& t) : t_(t), segment_(std::size_t(t.mesh.vertexCount()), -1) {
    double total = 0.0;
    for (int f = 0; f < t.mesh.faceCount(); ++f)
      total += (t.mesh.vertices.row(t.mesh.faces(f, 0)) - t.mesh.vertices.row(t.mesh.faces(f, 1))).norm();
    edge_ = total / t.mesh.faceCount();
    // A vertex belongs to the part of most of its faces (ties: the lower segment index).
    std::vector<std::array<int, segmentCount>> votes(segment_.size(), std::array<int, segmentCount>{});
    for (int f = 0; f < t.mesh.faceCount(); ++f)
      for (int k = 0; k < 3; ++k)
        ++votes[std::size_t(t.mesh.faces(f, k))][std::size_t(t.faceSegment[std::size_t(f)])];
    for (std::size_t v = 0; v < segment_.size(); ++v)
      segment_[v] = int(std::max_element(votes[v].begin(), votes[v].end()) - votes[v].begin());
  }

  Vec3 at(int v) const { return t_.mesh.vertices.row(v).transpose(); }
  // Half-width of the bands that landmark searches look in: wide enough to hold vertices at
  // any resolution.
  double band(double atLeast) const { return std::max(atLeast, 0.6 * edge_); }
  bool in(int v, std::initializer_list<Segment> segs) const {
    for (Segment s : segs)
      if (segment_[std::size_t(v)] == index(s)) return true;
    return false;
  }

  // The vertex furthest along `dir` among those passing `keep`.
  int extreme(const Vec3& dir, const std::function<bool(int, const Vec3&)>& keep,
              const char* what) const {
    int best = -1;
    double bestValue = -1e300;
    for (int v = 0; v < t_.mesh.vertexCount(); ++v) {
      const Vec3 p = at(v);
      if (!keep(v, p)) continue;
      const double value = dir.dot(p);
      if (value > bestValue) {
        bestValue = value;
        best = v;
      }
    }
    if (best < 0) throw std::runtime_error(std::string("synthetic template: no vertex for ") + what);
    return best;
  }
  // The vertex nearest to `p` among those passing `keep`.
  int nearest(const Vec3& target, const std::function<bool(int, const Vec3&)>& keep,
              const char* what) const {
    int best = -1;
    double bestValue = 1e300;
    for (int v = 0; v < t_.mesh.vertexCount(); ++v) {
      const Vec3 p = at(v);
      if (!keep(v, p)) continue;
      const double value = (p - target).squaredNorm();
      if (value < bestValue) {
        bestValue = value;
        best = v;
      }
    }
    if (best < 0) throw std::runtime_error(std::string("synthetic template: no vertex for ") + what);
    return best;
  }

private:
  const BodyTemplate& t_;
  std::vector<int> segment_;
  double edge_ = 1.0;
};

// The lowest vertex near the midline between the legs.
int crotchVertex(const TriangleMesh& m) {
  double edge = 0.0;
  for (int f = 0; f < m.faceCount(); ++f)
    edge += (m.vertices.row(m.faces(f, 0)) - m.vertices.row(m.faces(f, 1))).norm() / m.faceCount();
  int best = -1;
  for (int v = 0; v < m.vertexCount(); ++v) {
    const Vec3 p = m.vertices.row(v);
    if (std::abs(p.x()) > std::max(6.0, 0.6 * edge) || p.y() < 500 || p.y() > 950 || std::abs(p.z()) > 120) continue;
    if (best < 0 || p.y() < m.vertices(best, 1)) best = v;
  }
  if (best < 0) throw std::runtime_error("synthetic template: no crotch vertex");
  return best;
}

// Moves vertex v of the template to `target` unless a face around it would turn over or
// degenerate. Returns whether it moved.
bool moveVertex(TriangleMesh& m, int v, const Vec3& target) {
  for (int f = 0; f < m.faceCount(); ++f) {
    int corner = -1;
    for (int k = 0; k < 3; ++k)
      if (m.faces(f, k) == v) corner = k;
    if (corner < 0) continue;
    const Vec3 a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)),
               c = m.vertices.row(m.faces(f, 2));
    const Vec3 before = (b - a).cross(c - a);
    Vec3 q[3] = {a, b, c};
    q[corner] = target;
    const Vec3 after = (q[1] - q[0]).cross(q[2] - q[0]);
    if (after.norm() < 0.05 * before.norm() || before.dot(after) < 0.5 * before.norm() * after.norm())
      return false;
  }
  m.vertices.row(v) = target.transpose();
  return true;
}

// Newton steps onto the zero level set.
Vec3 ontoSurface(const BodyShape& shape, Vec3 p) {
  for (int i = 0; i < 4; ++i) {
    const Vec3 g = shape.gradient(p);
    if (g.squaredNorm() < 1e-12) break;
    p -= shape.distance(p) * g / g.squaredNorm();
  }
  return p;
}

} // namespace

void defineParts(BodyTemplate& t, const std::vector<int>& dominant) {
  const TriangleMesh& m = t.mesh;
  const TemplateSkeleton& k = BodyShape::skeleton();
  t.faceSegment.assign(std::size_t(m.faceCount()), 0);
  for (int f = 0; f < m.faceCount(); ++f) {
    const int a = dominant[std::size_t(m.faces(f, 0))], b = dominant[std::size_t(m.faces(f, 1))],
              c = dominant[std::size_t(m.faces(f, 2))];
    t.faceSegment[std::size_t(f)] = (b == c) ? b : a;
  }
  // Clean boundaries where circumferences are taken: the thigh starts at a plane just above
  // the crotch, perpendicular to the thigh (so the hips and buttocks stay torso and the thigh
  // girth at the gluteal furrow stays thigh), the hand at a plane just past the wrist.
  const double crotchY = m.vertices(crotchVertex(m), 1);
  for (double sigma : {1.0, -1.0}) {
    const Vec3 hip = sigma > 0 ? k.hip : mirrorX(k.hip), knee = sigma > 0 ? k.knee : mirrorX(k.knee);
    const Vec3 up = (hip - knee).normalized();
    const Vec3 thighPoint(hip.x(), crotchY + 12.0, hip.z());
    const Segment thigh = onSide(Segment::ThighLeft, sigma);
    const Vec3 elbow = sigma > 0 ? k.elbow : mirrorX(k.elbow);
    const Vec3 wrist = sigma > 0 ? k.wrist : mirrorX(k.wrist);
    const Vec3 down = (wrist - elbow).normalized();
    const Vec3 wristPoint = wrist + 15.0 * down;
    const Segment forearm = onSide(Segment::ForearmLeft, sigma), hand = onSide(Segment::HandLeft, sigma);
    for (int f = 0; f < m.faceCount(); ++f) {
      int& s = t.faceSegment[std::size_t(f)];
      const Vec3 c = centroid(m, f);
      if ((s == index(Segment::Torso) || s == index(thigh)) && sigma * c.x() > 0)
        s = index((c - thighPoint).dot(up) < 0 ? thigh : Segment::Torso);
      if (s == index(forearm) || s == index(hand))
        s = index((c - wristPoint).dot(down) > 0 ? hand : forearm);
    }
  }
  // The neck is a band along its axis around the level of the Adam's apple (where its girth is
  // taken), whatever the trapezius and jaw blends make of the dominance there. It reaches 130 mm
  // from the axis because at the sides the neck flares into the trapezius: at 90 mm the girth's
  // plane left the band there on most subjects, and its slice fell apart into open pieces. It
  // starts 40 mm below the apple, as the plane's back drops that far on a subject whose back of
  // the neck tilts forward (17 degrees on one of 120).
  const Vec3 neckAxis = (k.neckTop - k.neckBase).normalized();
  const double apple = 28.0; // the infrathyroid's station along the neck (defineLandmarks)
  for (int f = 0; f < m.faceCount(); ++f) {
    int& s = t.faceSegment[std::size_t(f)];
    const Vec3 c = centroid(m, f) - k.neckBase;
    const double along = c.dot(neckAxis);
    const double radial = (c - along * neckAxis).norm();
    // Behind the axis the band reaches further up and down: the plane's back rises that far on
    // a short subject whose head sits forward, and drops on one whose neck tilts forward. In
    // front it stays below the chin.
    const double back = std::clamp(-c.z() / 60.0, 0.0, 1.0);
    const bool inBand = along > apple - 40.0 - 20.0 * back && along < apple + 40.0 + 50.0 * back &&
                        radial < 130.0;
    if (inBand && (s == index(Segment::Torso) || s == index(Segment::Neck) || s == index(Segment::Head)))
      s = index(Segment::Neck);
    else if (s == index(Segment::Neck))
      s = along < apple ? index(Segment::Torso) : index(Segment::Head);
  }
  std::vector<BodyPart> parts(segmentCount);
  for (int s = 0; s < segmentCount; ++s) parts[std::size_t(s)].name = std::string(nameOf(Segment(s)));
  for (int f = 0; f < m.faceCount(); ++f)
    parts[std::size_t(t.faceSegment[std::size_t(f)])].faces.push_back(f);
  // Girths get parts of their own, wide enough that their planes stay inside on every body the
  // population and the models make, so that each slice is one closed loop around the limb.
  const auto girthPart = [&](const char* name, const std::function<bool(int segment, const Vec3& centroid)>& keep) {
    BodyPart part{name, {}};
    for (int f = 0; f < m.faceCount(); ++f)
      if (keep(t.faceSegment[std::size_t(f)], centroid(m, f))) part.faces.push_back(f);
    parts.push_back(std::move(part));
  };
  // The thigh girth's plane, normal to the thigh at the gluteal furrow, climbs over the greater
  // trochanter to well above the thigh's own upper boundary, and at the inner thigh comes close
  // to the groin: the right thigh plus the torso's right side up to 150 mm above the crotch.
  girthPart(thighGirthPartName, [&](int segment, const Vec3& c) {
    return segment == index(Segment::ThighRight) ||
           (segment == index(Segment::Torso) && c.x() < -5.0 && c.y() < crotchY + 150.0);
  });
  // The buttock girth is horizontal at the buttocks' furthest point, on some people only a
  // centimetre above the crotch, where the thighs have long joined the trunk: the trunk with
  // the top of both thighs, from 120 mm below the crotch to below the navel (a tape there goes
  // round buttocks and hips, never an arm).
  girthPart(buttockGirthPartName, [&](int segment, const Vec3& c) {
    const bool trunk = segment == index(Segment::Torso) || segment == index(Segment::ThighLeft) ||
                       segment == index(Segment::ThighRight);
    return trunk && c.y() > crotchY - 120.0 && c.y() < crotchY + 200.0;
  });
  t.measurementSet.parts = parts;
  t.fitSet.parts = parts;
}

void defineLandmarks(BodyTemplate& t) {
  const Finder find(t);
  const TemplateSkeleton& k = BodyShape::skeleton();
  std::map<std::string, int> lm;
  using S = Segment;

  // Head and neck (on the midline).
  const Vec3 c = k.headCentre;
  lm["vertex"] = find.extreme(Y, [&](int v, const Vec3&) { return find.in(v, {S::Head}); }, "vertex");
  lm["head_front"] = find.extreme(Z, [&](int v, const Vec3& p) {
    return find.in(v, {S::Head}) && std::abs(p.x()) < find.band(6) && std::abs(p.y() - (c.y() + 7)) < find.band(5);
  }, "head front");
  lm["head_back"] = find.extreme(-Z, [&](int v, const Vec3& p) {
    return find.in(v, {S::Head}) && std::abs(p.x()) < find.band(6) && p.y() > c.y() - 10 && p.y() < c.y() + 30;
  }, "head back");
  for (double sigma : {1.0, -1.0})
    lm[sigma > 0 ? "head_side_left" : "head_side_right"] = find.extreme(sigma * X, [&](int v, const Vec3& p) {
      return find.in(v, {S::Head}) && p.y() > c.y() + 15 && p.y() < c.y() + 40;
    }, "head side");
  const auto neckB = [&](double s) { return coreSlice(t, S::Neck, s).backDepth; };
  const auto midline = [&](std::initializer_list<S> segs) {
    return [&find, segs](int v, const Vec3& p) { return find.in(v, segs) && std::abs(p.x()) < find.band(6); };
  };
  lm["cervicale"] = find.nearest(onCore(t, S::Neck, 0, 35, -neckB(35)), midline({S::Neck, S::Torso}), "cervicale");
  lm["infrathyroid"] = find.nearest(onCore(t, S::Neck, 0, 28, coreSlice(t, S::Neck, 28).frontDepth), // see defineParts
                                    midline({S::Neck}), "infrathyroid");
  // The neck girth's normal is the template's line from this one, low on the back of the neck,
  // to the vertex of the head (defineMeasurements).
  lm["neck_back_low"] = find.nearest(onCore(t, S::Neck, 0, 50, -neckB(50)), midline({S::Neck}), "neck back");

  // Trunk.
  const int crotch = crotchVertex(t.mesh);
  lm["crotch"] = crotch;
  const double crotchY = find.at(crotch).y();
  lm["crotch_back"] = find.extreme(-Z, [&](int, const Vec3& p) {
    return std::abs(p.x()) < find.band(6) && std::abs(p.y() - (crotchY + 15)) < find.band(8);
  }, "crotch back");
  const int navel = find.nearest(Vec3(0, 1018, 106), midline({S::Torso}), "omphalion");
  lm["omphalion"] = navel;
  const double navelY = find.at(navel).y();
  const auto torsoAt = [&](double y, double tol) {
    return [&find, y, tol](int v, const Vec3& p) { return find.in(v, {S::Torso}) && std::abs(p.y() - y) < tol; };
  };
  lm["omphalion_back"] = find.extreme(-Z, [&](int v, const Vec3& p) {
    return torsoAt(navelY, find.band(6))(v, p) && std::abs(p.x()) < find.band(6);
  }, "omphalion back");
  for (double sigma : {1.0, -1.0}) {
    const std::string side = sigma > 0 ? "_left" : "_right";
    lm["waist_side" + side] = find.extreme(sigma * X, torsoAt(navelY, find.band(6)), "waist side");
    lm["chest_point" + side] = find.extreme(Z, [&](int v, const Vec3& p) {
      return torsoAt(1232, find.band(6))(v, p) && sigma * p.x() > 70 && sigma * p.x() < 110;
    }, "chest point");
  }
  const double chestY = find.at(lm["chest_point_right"]).y();
  lm["chest_back"] = find.extreme(-Z, [&](int v, const Vec3& p) {
    return torsoAt(chestY, find.band(6))(v, p) && std::abs(p.x()) < find.band(6);
  }, "chest back");
  for (double sigma : {1.0, -1.0}) {
    const std::string side = sigma > 0 ? "_left" : "_right";
    lm["chest_side" + side] = find.extreme(sigma * X, torsoAt(chestY, find.band(6)), "chest side");
    lm["buttock_point" + side] = find.extreme(-Z, [&](int v, const Vec3& p) {
      return find.in(v, {S::Torso}) && sigma * p.x() > 20 && sigma * p.x() < 110 && p.y() > 830 &&
             p.y() < 900;
    }, "buttock point");
  }
  const double buttockY = find.at(lm["buttock_point_right"]).y();
  lm["buttock_front"] = find.extreme(Z, [&](int v, const Vec3& p) {
    return torsoAt(buttockY, find.band(6))(v, p) && std::abs(p.x()) < find.band(6);
  }, "buttock front");

  // Limbs, left then right (mirrored designs).
  for (double sigma : {1.0, -1.0}) {
    const std::string side = sigma > 0 ? "_left" : "_right";
    const auto M = [&](const Vec3& p) { return sigma > 0 ? p : mirrorX(p); };
    const S torso = S::Torso, neck = S::Neck;
    const S upper = onSide(S::UpperArmLeft, sigma), fore = onSide(S::ForearmLeft, sigma),
            hand = onSide(S::HandLeft, sigma), thigh = onSide(S::ThighLeft, sigma),
            lower = onSide(S::LowerLegLeft, sigma), foot = onSide(S::FootLeft, sigma);
    const auto inSegs = [&](std::initializer_list<S> segs) {
      return [&find, segs](int v, const Vec3&) { return find.in(v, segs); };
    };
    const double lateral = sigma; // world x direction that is lateral on this side

    lm["neck_point" + side] = find.nearest(
        onCore(t, neck, lateral * coreSlice(t, neck, 15).halfWidth, 15, -10), inSegs({neck, torso}),
        "neck point");
    lm["acromion" + side] = find.nearest(M(Vec3(198, 1408, -22)), inSegs({torso, upper}), "acromion");

    const double ua = coreLength(t, upper) - 28.0; // the joint-to-joint length
    const auto uaSlice = [&](double s) { return coreSlice(t, upper, s); };
    lm["biceps_point" + side] =
        find.nearest(onCore(t, upper, 0, 130, uaSlice(130).frontDepth), inSegs({upper}), "biceps point");
    const double mid = 0.5 * ua;
    const auto u = uaSlice(mid);
    lm["arm_front" + side] = find.nearest(onCore(t, upper, 0, mid, u.frontDepth), inSegs({upper}), "arm");
    lm["arm_lateral" + side] = find.nearest(onCore(t, upper, u.halfWidth, mid, 0), inSegs({upper}), "arm");
    lm["arm_back" + side] = find.nearest(onCore(t, upper, 0, mid, -u.backDepth), inSegs({upper}), "arm");
    lm["arm_medial" + side] = find.nearest(onCore(t, upper, -u.halfWidth, mid, 0), inSegs({upper}), "arm");

    const double fa = coreLength(t, fore) - 18.0;
    lm["radiale" + side] = find.nearest(onCore(t, fore, coreSlice(t, fore, 0).halfWidth, 0, 0),
                                        inSegs({fore, upper}), "radiale");
    lm["forearm_max" + side] =
        find.nearest(onCore(t, fore, 0, 50, coreSlice(t, fore, 50).frontDepth), inSegs({fore}), "forearm");
    lm["stylion" + side] = find.nearest(onCore(t, fore, 0, fa - 4, coreSlice(t, fore, fa).frontDepth),
                                        inSegs({fore, hand}), "stylion");
    const SweptSection& handCore = t.shape.segment(hand).core;
    const Vec3 handAxis = handCore.frame.axes.col(1), handFront = handCore.frame.axes.col(2),
               handBack = handCore.frame.axes.col(0);
    lm["fingertip" + side] = find.extreme(handAxis, inSegs({hand}), "fingertip");
    for (double dir : {1.0, -1.0})
      lm[(dir > 0 ? "hand_front" : "hand_back") + side] = find.extreme(dir * handFront, [&](int v, const Vec3& p) {
        const Vec3 q = handCore.frame.toLocal(p);
        return find.in(v, {hand}) && q.y() > 75 && q.y() < 90 && (p - handCore.frame.origin).dot(handBack) > 0;
      }, "hand breadth");

    const Vec3 hip = M(k.hip), knee = M(k.knee), ankle = M(k.ankle);
    lm["trochanterion" + side] = find.extreme(lateral * X, [&](int v, const Vec3& p) {
      return find.in(v, {torso, thigh}) && lateral * p.x() > 0 && std::abs(p.y() - hip.y()) < find.band(15) &&
             std::abs(p.z() - hip.z()) < 40;
    }, "trochanterion");
    const double th = coreLength(t, thigh) - 35.0;
    const auto thF = [&](double s) { return coreSlice(t, thigh, s).frontDepth; };
    lm["thigh_axis_top" + side] = find.nearest(onCore(t, thigh, 0, 70, thF(70)), inSegs({thigh}), "thigh axis");
    lm["thigh_axis_bottom" + side] =
        find.nearest(onCore(t, thigh, 0, th - 90, thF(th - 90)), inSegs({thigh}), "thigh axis");
    lm["suprapatella" + side] =
        find.nearest(onCore(t, thigh, 0, th - 45, thF(th - 45)), inSegs({thigh}), "suprapatella");
    lm["gluteal_furrow" + side] = find.extreme(-Z, [&](int v, const Vec3& p) {
      return find.in(v, {thigh}) && std::abs(p.y() - (crotchY - 15)) < find.band(6) &&
             std::abs(p.x() - hip.x()) < 40;
    }, "gluteal furrow");
    const auto kneeBand = [&](double y) {
      return [&find, y, thigh, lower](int v, const Vec3& p) {
        return find.in(v, {thigh, lower}) && std::abs(p.y() - y) < find.band(6);
      };
    };
    lm["knee" + side] = find.extreme(lateral * X, kneeBand(knee.y()), "knee");
    const double patella = knee.y() + 8;
    lm["knee_front" + side] = find.extreme(Z, [&](int v, const Vec3& p) {
      return kneeBand(patella)(v, p) && std::abs(p.x() - knee.x()) < 20;
    }, "knee front");
    lm["knee_back" + side] = find.extreme(-Z, [&](int v, const Vec3& p) {
      return kneeBand(patella)(v, p) && std::abs(p.x() - knee.x()) < 20;
    }, "knee back");
    lm["knee_lateral" + side] = find.extreme(lateral * X, kneeBand(patella), "knee lateral");
    lm["knee_medial" + side] = find.extreme(-lateral * X, [&](int v, const Vec3& p) {
      return kneeBand(patella)(v, p) && lateral * p.x() > 20;
    }, "knee medial");
    lm["calf" + side] = find.extreme(-Z, [&](int v, const Vec3& p) {
      return find.in(v, {lower}) && p.y() > knee.y() - 140 && p.y() < knee.y() - 70;
    }, "calf");
    const double sh = coreLength(t, lower) - 20.0;
    lm["ankle_front" + side] = find.nearest(
        onCore(t, lower, 0, sh - 70, coreSlice(t, lower, sh - 70).frontDepth), inSegs({lower}), "ankle");
    lm["lateral_malleolus" + side] = find.extreme(lateral * X, [&](int v, const Vec3& p) {
      return find.in(v, {lower, foot}) && std::abs(p.y() - (ankle.y() - 8)) < find.band(8) &&
             std::abs(p.z() - ankle.z()) < 25;
    }, "lateral malleolus");
    const Vec3 forward = sigma > 0 ? k.footForward : mirrorX(k.footForward);
    const Vec3 footLateral = Y.cross(forward).normalized() * (Y.cross(forward).x() * lateral > 0 ? 1.0 : -1.0);
    lm["heel" + side] = find.extreme(-forward, [&](int v, const Vec3& p) {
      return find.in(v, {foot}) && p.y() < 50;
    }, "heel");
    lm["toe_tip" + side] = find.extreme(forward, inSegs({foot}), "toe tip");
    for (double dir : {1.0, -1.0})
      lm[(dir > 0 ? "foot_lateral" : "foot_medial") + side] = find.extreme(dir * footLateral, [&](int v, const Vec3& p) {
        const double along = (p - ankle).dot(forward);
        return find.in(v, {foot}) && along > 100 && along < 150 && p.y() < 45;
      }, "foot breadth");
  }
  // The body is symmetric, its mesh only nearly: put midline landmarks on the midline and each
  // right landmark at the mirror image of the left one, so that left and right measurements
  // agree. The moves are under an edge length and keep every face the right way up.
  for (const auto& [name, v] : lm) {
    const std::size_t at = name.rfind("_left");
    if (at != std::string::npos && at + 5 == name.size()) {
      const auto right = lm.find(name.substr(0, at) + "_right");
      if (right != lm.end()) moveVertex(t.mesh, right->second, mirrorX(find.at(v)));
    } else if (name.rfind("_right") == std::string::npos) {
      Vec3 p = find.at(v);
      p.x() = 0.0;
      moveVertex(t.mesh, v, ontoSurface(t.shape, p));
    }
  }
  t.measurementSet.landmarks = lm;
  t.fitSet.landmarks = lm;
}

namespace {

MeasurementDefinition fromCatalogue(const std::string& name, MeasurementShape shape) {
  const BodyMeasurementInfo* info = findBodyMeasurement(name);
  if (!info) throw std::logic_error("not in the body measurement catalogue: " + name);
  MeasurementDefinition m;
  m.name = info->name;
  m.label = info->label;
  m.group = info->group;
  m.ansurColumn = info->ansurColumn;
  m.shape = std::move(shape);
  if (m.kind() != info->kind) throw std::logic_error("measurement kind differs from the catalogue: " + name);
  return m;
}

MeasurementDefinition internal(const std::string& name, const std::string& label,
                               MeasurementGroup group, const std::string& column,
                               MeasurementShape shape) {
  MeasurementDefinition m;
  m.name = name;
  m.label = label;
  m.group = group;
  m.ansurColumn = column;
  m.shape = std::move(shape);
  return m;
}

} // namespace

void defineMeasurements(BodyTemplate& t) {
  const auto L = [&](const std::string& n) { return t.landmark(n); };
  const auto part = [](Segment s) { return index(s); };
  const auto euclid = [&](const std::string& a, const std::string& b) {
    return MeasurementShape(EuclideanDefinition{L(a), L(b)});
  };
  const auto height = [&](const std::string& a) { return MeasurementShape(HeightDefinition{L(a), -1}); };
  const auto horizontal = [&](const std::string& p, Segment s) {
    CircumferenceDefinition c;
    c.point = L(p);
    c.normal = Vec3::UnitY();
    c.part = part(s);
    return MeasurementShape(c);
  };
  const auto alongAxis = [&](const std::string& p, const std::string& a, const std::string& b, Segment s) {
    CircumferenceDefinition c;
    c.point = L(p);
    c.normalAxis = std::array<int, 2>{L(a), L(b)};
    c.part = part(s);
    return MeasurementShape(c);
  };
  const auto around = [&](const std::string& stem, const std::string& side) {
    const char* order[] = {"_front", "_lateral", "_back", "_medial", "_front"};
    CompositeDefinition c;
    for (int i = 0; i < 4; ++i)
      c.paths.push_back({L(stem + order[i] + side), L(stem + order[i + 1] + side)});
    return MeasurementShape(c);
  };
  // The head girth's plane: through the forehead and the back of the head, level across.
  const Vec3 frontToBack = t.landmarkPosition("head_back") - t.landmarkPosition("head_front");
  CircumferenceDefinition head;
  head.point = L("head_front");
  head.normal = Vec3::UnitX().cross(frontToBack).normalized();
  if (head.normal.y() < 0) head.normal = -head.normal;
  head.part = part(Segment::Head);

  std::vector<MeasurementDefinition> m;
  m.push_back(fromCatalogue("stature", height("vertex")));
  m.push_back(fromCatalogue("crotch_height", height("crotch")));
  for (const std::string side : {"left", "right"}) {
    const std::string s = "_" + side;
    m.push_back(fromCatalogue("foot_length" + s, euclid("heel" + s, "toe_tip" + s)));
    m.push_back(fromCatalogue("lower_leg_length" + s, euclid("knee" + s, "lateral_malleolus" + s)));
    m.push_back(fromCatalogue("upper_leg_length" + s, euclid("trochanterion" + s, "knee" + s)));
  }
  m.push_back(fromCatalogue("upper_body_length", euclid("cervicale", "crotch_back")));
  for (const std::string side : {"left", "right"}) {
    const std::string s = "_" + side;
    m.push_back(fromCatalogue("shoulder_neck_length" + s, euclid("neck_point" + s, "acromion" + s)));
    m.push_back(fromCatalogue("upper_arm_length" + s, euclid("acromion" + s, "radiale" + s)));
    m.push_back(fromCatalogue("lower_arm_length" + s, euclid("radiale" + s, "stylion" + s)));
  }
  m.push_back(fromCatalogue("head_neck_length", euclid("vertex", "cervicale")));
  m.push_back(fromCatalogue("arm_length", euclid("acromion_right", "stylion_right")));
  m.push_back(fromCatalogue("head_circumference", head));
  // The neck girth's plane is normal to the template's line from the low back of the neck to
  // the vertex of the head, 10 degrees from the neck's axis, on every body. A normal taken on
  // each body from two landmarks tilted forward as a thick neck grew (the lower one follows the
  // neck's section, the upper one the head): with two 80 mm apart on the back of the neck a
  // short heavy man's growing neck tilted it from 23 to 45 degrees, with the vertex as the upper
  // one a thick neck still tilted it enough that its girth fell as the neck grew, so the fit
  // ran the neck to its limit. Fixed, the girth grows with the neck.
  CircumferenceDefinition neck;
  neck.point = L("infrathyroid");
  neck.normal = (t.landmarkPosition("vertex") - t.landmarkPosition("neck_back_low")).normalized();
  neck.part = part(Segment::Neck);
  m.push_back(fromCatalogue("neck_circumference", neck));
  m.push_back(fromCatalogue("chest_circumference", horizontal("chest_point_right", Segment::Torso)));
  m.push_back(fromCatalogue("waist_circumference", horizontal("omphalion", Segment::Torso)));
  CircumferenceDefinition buttock =
      std::get<CircumferenceDefinition>(horizontal("buttock_point_right", Segment::Torso));
  buttock.part = buttockGirthPart;
  m.push_back(fromCatalogue("buttock_circumference", buttock));
  // Normal to the template's thigh axis on every body, as the neck's: taken on each body from
  // two landmarks on the front of the thigh, it tilted with a heavy thigh's front until its
  // inner side rose over the crotch.
  CircumferenceDefinition thigh;
  thigh.point = L("gluteal_furrow_right");
  thigh.normal = (t.landmarkPosition("thigh_axis_top_right") - t.landmarkPosition("thigh_axis_bottom_right")).normalized();
  thigh.part = thighGirthPart;
  m.push_back(fromCatalogue("thigh_circumference", thigh));
  m.push_back(fromCatalogue("calf_circumference", horizontal("calf_right", Segment::LowerLegRight)));
  m.push_back(fromCatalogue("biceps_circumference",
                            alongAxis("biceps_point_right", "radiale_right", "acromion_right",
                                      Segment::UpperArmRight)));
  m.push_back(fromCatalogue("wrist_circumference",
                            alongAxis("stylion_right", "forearm_max_right", "stylion_right",
                                      Segment::ForearmRight)));
  m.push_back(fromCatalogue("knee_circumference_left", around("knee", "_left")));
  m.push_back(fromCatalogue("knee_circumference_right", around("knee", "_right")));
  m.push_back(fromCatalogue("arm_circumference_left", around("arm", "_left")));
  m.push_back(fromCatalogue("arm_circumference_right", around("arm", "_right")));
  m.push_back(fromCatalogue("biacromial_breadth", euclid("acromion_left", "acromion_right")));
  m.push_back(fromCatalogue("body_mass", MassDefinition{builtInBodyDensity}));
  // Every catalogue entry is defined, in catalogue order.
  std::vector<MeasurementDefinition> ordered;
  for (const BodyMeasurementInfo& info : bodyMeasurementCatalogue()) {
    const auto it = std::find_if(m.begin(), m.end(), [&](const auto& d) { return d.name == info.name; });
    if (it == m.end()) throw std::logic_error("synthetic template does not define " + info.name);
    ordered.push_back(*it);
  }
  t.measurementSet.measurements = ordered;

  // What the generator fits besides: station heights and the ANSUR II girths and lengths the
  // catalogue lacks.
  using G = MeasurementGroup;
  std::vector<MeasurementDefinition> extra{
      internal("cervicale_height", "Cervicale height", G::Heights, "cervicaleheight", height("cervicale")),
      internal("acromial_height", "Acromial height", G::Heights, "acromialheight", height("acromion_right")),
      internal("chest_height", "Chest height", G::Heights, "chestheight", height("chest_point_right")),
      internal("waist_height", "Waist height (omphalion)", G::Heights, "waistheightomphalion", height("omphalion")),
      internal("buttock_height", "Buttock height", G::Heights, "buttockheight", height("buttock_point_right")),
      internal("trochanterion_height", "Trochanterion height", G::Heights, "trochanterionheight",
               height("trochanterion_right")),
      internal("knee_height", "Lateral femoral epicondyle height", G::Heights,
               "lateralfemoralepicondyleheight", height("knee_right")),
      internal("lateral_malleolus_height", "Lateral malleolus height", G::Heights,
               "lateralmalleolusheight", height("lateral_malleolus_right")),
      internal("lower_thigh_circumference", "Lower thigh circumference", G::Circumferences,
               "lowerthighcircumference", horizontal("suprapatella_right", Segment::ThighRight)),
      internal("forearm_circumference", "Forearm circumference", G::Circumferences,
               "forearmcircumferenceflexed",
               alongAxis("forearm_max_right", "forearm_max_right", "stylion_right", Segment::ForearmRight)),
      internal("ankle_circumference", "Ankle circumference", G::Circumferences, "anklecircumference",
               horizontal("ankle_front_right", Segment::LowerLegRight)),
      internal("hand_length", "Hand length", G::Lengths, "handlength", euclid("stylion_right", "fingertip_right")),
      internal("hand_breadth", "Hand breadth", G::Breadths, "handbreadth",
               euclid("hand_front_right", "hand_back_right")),
      internal("foot_breadth", "Foot breadth", G::Breadths, "footbreadthhorizontal",
               euclid("foot_lateral_right", "foot_medial_right")),
      internal("head_breadth", "Head breadth", G::Breadths, "headbreadth",
               euclid("head_side_left", "head_side_right")),
      internal("head_length", "Head length", G::Lengths, "headlength", euclid("head_front", "head_back")),
  };
  t.fitSet.measurements = ordered; // but the mass: it follows from the fitted shape
  std::erase_if(t.fitSet.measurements, [](const MeasurementDefinition& d) { return d.isMass(); });
  t.fitSet.measurements.insert(t.fitSet.measurements.end(), extra.begin(), extra.end());
}

} // namespace mensura::synth
