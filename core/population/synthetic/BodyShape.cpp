#include "core/population/synthetic/BodyShape.h"

#include <cassert>
#include <cmath>

namespace mensura::synth {

namespace {

constexpr double pi = 3.14159265358979323846;
double deg(double d) { return d * pi / 180.0; }

// One row of a section table: station s along the axis and the section there.
struct Station {
  double s, halfWidth, frontDepth, backDepth, cx, cz, squareness;
};

SweptSection makeSection(const Frame& frame, const std::vector<Station>& rows) {
  SweptSection sec;
  sec.frame = frame;
  sec.s0 = rows.front().s;
  sec.s1 = rows.back().s;
  std::vector<double> s;
  std::vector<Profiles<6>::Values> v;
  for (const Station& r : rows) {
    s.push_back(r.s);
    v.push_back({r.halfWidth, r.frontDepth, r.backDepth, r.cx, r.cz, r.squareness});
  }
  sec.table = Profiles<6>(s, v);
  return sec;
}

// A frame for a left-side limb: local y along `along`, local z towards `front`, local x
// lateral (towards +x in the world).
Frame limbFrame(const Vec3& origin, const Vec3& along, const Vec3& front) {
  Frame f = Frame::fromYZ(origin, along, front);
  if (f.axes(0, 0) < 0) f.axes.col(0) = -f.axes.col(0);
  return f;
}

Ellipsoid ellipsoid(const Vec3& centre, const Vec3& radii, const Eigen::Matrix3d& axes =
                                                               Eigen::Matrix3d::Identity()) {
  Ellipsoid e;
  e.frame.origin = centre;
  e.frame.axes = axes;
  e.radii = radii;
  return e;
}

RoundCone cone(const Vec3& a, double ra, const Vec3& b, double rb) {
  RoundCone c;
  c.a = a;
  c.b = b;
  c.ra = ra;
  c.rb = rb;
  return c;
}

Eigen::Matrix3d rotationX(double radians) {
  return Eigen::AngleAxisd(radians, Vec3::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rotationY(double radians) {
  return Eigen::AngleAxisd(radians, Vec3::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rotationZ(double radians) {
  return Eigen::AngleAxisd(radians, Vec3::UnitZ()).toRotationMatrix();
}

// x -> -x for every kind of primitive.
Frame mirror(const Frame& f) {
  Frame m = f;
  m.origin.x() = -m.origin.x();
  m.axes.row(0) = -m.axes.row(0);
  return m;
}
Primitive mirror(const Primitive& p) {
  Primitive m = p;
  std::visit(
      [](auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, RoundCone>) {
          s.a.x() = -s.a.x();
          s.b.x() = -s.b.x();
        } else {
          s.frame = mirror(s.frame);
        }
      },
      m.shape);
  return m;
}

void add(SegmentShape& seg, auto shape, double blend, Primitive::Op op = Primitive::Op::Union) {
  Primitive p;
  p.shape = std::move(shape);
  p.op = op;
  p.blend = blend;
  seg.primitives.push_back(std::move(p));
}

// The design of the template's left limbs and their joints (mm).
TemplateSkeleton makeSkeleton() {
  TemplateSkeleton k;
  k.shoulder = Vec3(180, 1346, -22);
  k.elbow = k.shoulder + 284.0 * Vec3(std::sin(deg(15)), -std::cos(deg(15)), -0.04).normalized();
  k.wrist = k.elbow + 246.0 * Vec3(std::sin(deg(11)), -std::cos(deg(11)), 0.07).normalized();
  k.hip = Vec3(84, 878, 0);
  k.knee = Vec3(96, 474, 6);
  k.ankle = Vec3(110, 80, -8);
  k.neckBase = Vec3(0, 1415, -30);
  k.neckTop = Vec3(0, 1600, 4);
  k.headCentre = Vec3(0, 1606, 4);
  k.handAxis = Vec3(std::sin(deg(7)), -1, 0.03).normalized();
  k.footForward = Eigen::AngleAxisd(deg(7), Vec3::UnitY()) * Vec3::UnitZ();
  return k;
}
using Skeleton = TemplateSkeleton;

SegmentShape torso(const ShapeFeatures& features) {
  SegmentShape seg;
  // y = height; half width, front and back depth about the centre line cz; squareness.
  const std::vector<Station> rows{
      {812, 46, 34, 44, 0, -8, 0},        {830, 110, 64, 74, 0, -9, 0.1},
      {852, 150, 84, 96, 0, -10, 0.15},   {866, 158, 94, 104, 0, -10, 0.2},
      {930, 156, 102, 100, 0, -6, 0.2},   {1000, 158, 116, 104, 0, -4, 0.15},
      {1050, 150, 114, 102, 0, -6, 0.15}, {1100, 146, 110, 102, 0, -9, 0.25},
      {1175, 150, 118, 112, 0, -12, 0.35}, {1232, 150, 126, 122, 0, -14, 0.35},
      {1290, 132, 118, 122, 0, -17, 0.35}, {1340, 142, 100, 116, 0, -21, 0.35},
      {1390, 132, 76, 100, 0, -26, 0.2},  {1430, 88, 56, 76, 0, -30, 0.1},
      {1470, 56, 44, 56, 0, -32, 0},      {1490, 46, 40, 48, 0, -32, 0}};
  seg.core = makeSection(Frame{}, rows);
  seg.core.capBlend = 24.0;
  add(seg, seg.core, 0.0);
  // Buttocks.
  for (double side : {1.0, -1.0})
    add(seg, ellipsoid({side * 60, 866, -66}, {74, 86, 68}, rotationZ(side * deg(-10))), 28.0);
  // Pectoral / chest volume and the lower belly.
  for (double side : {1.0, -1.0})
    add(seg, ellipsoid({side * 68, 1250, 45}, {70, 55, 62}, rotationZ(side * deg(12))), 24.0);
  add(seg, ellipsoid({0, 975, 30}, {110, 85, 68}), 40.0);
  // Shoulder girdle: trapezius slope from the neck to the acromion, and the shoulder blades.
  for (double side : {1.0, -1.0}) {
    add(seg, cone({side * 46, 1425, -34}, 38, {side * 180, 1370, -24}, 24), 30.0);
    add(seg, ellipsoid({side * 78, 1310, -72}, {56, 80, 45}, rotationZ(side * deg(-15))), 30.0);
  }
  // Morph volumes: breasts, lower belly, fuller buttocks, larger pectorals.
  if (features.bust > 0)
    for (double side : {1.0, -1.0})
      add(seg, ellipsoid({side * 88, 1226, 98}, Vec3(58, 56, 44) * std::cbrt(features.bust),
                         rotationY(side * deg(-14)) * rotationX(deg(8))),
          26.0);
  if (features.belly > 0)
    add(seg, ellipsoid({0, 990, 62}, Vec3(112, 92, 62) * std::cbrt(features.belly)), 40.0);
  if (features.buttocks > 0)
    for (double side : {1.0, -1.0})
      add(seg, ellipsoid({side * 62, 862, -84}, Vec3(66, 74, 56) * std::cbrt(features.buttocks),
                         rotationZ(side * deg(-10))),
          30.0);
  if (features.muscle > 0)
    for (double side : {1.0, -1.0})
      add(seg, ellipsoid({side * 76, 1262, 70}, Vec3(66, 46, 40) * std::cbrt(features.muscle),
                         rotationZ(side * deg(14))),
          26.0);
  // Navel: a small dimple.
  add(seg, ellipsoid({0, 1018, 112}, {6, 7, 8}), 5.0, Primitive::Op::Subtract);
  return seg;
}

SegmentShape neck(const Skeleton& k) {
  SegmentShape seg;
  const Vec3 base = k.neckBase, top = k.neckTop;
  const Frame frame = Frame::fromYZ(base, top - base, Vec3::UnitZ());
  seg.core = makeSection(frame, {{-30, 48, 44, 48, 0, 0, 0},
                                 {0, 62, 58, 62, 0, 0, 0.1},
                                 {40, 56, 52, 56, 0, 0, 0.05},
                                 {100, 52, 48, 52, 0, 2, 0},
                                 {185, 46, 42, 46, 0, 0, 0}});
  seg.core.capBlend = 14.0;
  add(seg, seg.core, 0.0);
  seg.join = 34.0;
  return seg;
}

SegmentShape head(const Skeleton& k) {
  SegmentShape seg;
  // Head frame: origin at the centre of the cranium, y up, z to the face.
  const Vec3 c = k.headCentre;
  const Frame frame = Frame::fromYZ(c, Vec3::UnitY(), Vec3::UnitZ());
  // The core: the cranium's horizontal sections (half breadth, front and back lengths).
  seg.core = makeSection(frame, {{-120, 40, 40, 45, 0, 0, 0},
                                 {-40, 70, 82, 90, 0, 0, 0},
                                 {10, 76, 92, 100, 0, 0, 0},
                                 {60, 62, 74, 84, 0, 0, 0},
                                 {86, 30, 40, 45, 0, 0, 0}});
  // Cranium.
  add(seg, ellipsoid(c + Vec3(0, 4, -8), {76, 82, 98}), 0.0);
  // Face: maxilla and cheeks, cheekbones, the mouth's muzzle, jaw angles, chin.
  add(seg, ellipsoid(c + Vec3(0, -42, 32), {60, 52, 58}), 20.0);
  for (double side : {1.0, -1.0})
    add(seg, ellipsoid(c + Vec3(side * 44, -34, 52), {20, 15, 22}), 12.0);
  add(seg, ellipsoid(c + Vec3(0, -72, 62), {34, 26, 34}), 16.0);
  for (double side : {1.0, -1.0})
    add(seg, ellipsoid(c + Vec3(side * 48, -78, 8), {14, 26, 30}), 16.0);
  add(seg, ellipsoid(c + Vec3(0, -92, 46), {42, 24, 40}), 18.0);
  add(seg, ellipsoid(c + Vec3(0, -103, 76), {19, 15, 13}), 12.0);
  // Brow ridge; eye sockets with the eyes in them.
  add(seg, cone(c + Vec3(-36, -6, 84), 9, c + Vec3(36, -6, 84), 9), 12.0);
  for (double side : {1.0, -1.0}) {
    add(seg, ellipsoid(c + Vec3(side * 31, -21, 93), {14, 9, 11}), 8.0, Primitive::Op::Subtract);
    add(seg, ellipsoid(c + Vec3(side * 31, -22, 80), {12, 11, 12}), 3.0);
  }
  // Nose: bridge to tip, its wings; lips.
  add(seg, cone(c + Vec3(0, -14, 90), 5, c + Vec3(0, -52, 110), 7.5), 8.0);
  add(seg, ellipsoid(c + Vec3(0, -42, 100), {11, 18, 9}), 6.0);
  for (double side : {1.0, -1.0})
    add(seg, ellipsoid(c + Vec3(side * 12, -56, 100), {8, 6.5, 8}), 5.0);
  add(seg, ellipsoid(c + Vec3(0, -73, 92), {20, 5, 7}), 5.0);
  add(seg, ellipsoid(c + Vec3(0, -82, 90), {17, 5.5, 7}), 5.0);
  // Ears.
  for (double side : {1.0, -1.0})
    add(seg, ellipsoid(c + Vec3(side * 76, -22, -6), {9, 30, 18}, rotationY(side * deg(20))),
        6.0);
  seg.join = 26.0;
  return seg;
}

SegmentShape upperArm(const Skeleton& k, const ShapeFeatures& features) {
  SegmentShape seg;
  const Vec3 axis = k.elbow - k.shoulder;
  const double l = axis.norm();
  const Frame frame = limbFrame(k.shoulder, axis, Vec3::UnitZ());
  seg.core = makeSection(frame, {{-30, 38, 40, 42, 0, 0, 0},
                                 {40, 43, 50, 48, 0, 0, 0},
                                 {130, 45, 58, 50, 0, 0, 0},
                                 {220, 41, 44, 44, 0, 0, 0},
                                 {l, 37, 35, 38, 0, 0, 0},
                                 {l + 28, 29, 27, 30, 0, 0, 0}});
  seg.core.capBlend = 10.0;
  add(seg, seg.core, 0.0);
  // Deltoid over the shoulder joint.
  add(seg, ellipsoid(k.shoulder + Vec3(16, -6, 0), {44, 68, 50}, frame.axes), 24.0);
  if (features.muscle > 0)
    add(seg,
        ellipsoid(k.shoulder + Vec3(22, -30, 0), Vec3(40, 56, 46) * std::cbrt(features.muscle),
                  frame.axes),
        24.0);
  seg.join = 16.0;
  return seg;
}

SegmentShape forearm(const Skeleton& k) {
  SegmentShape seg;
  const Vec3 axis = k.wrist - k.elbow;
  const double l = axis.norm();
  const Frame frame = limbFrame(k.elbow, axis, Vec3::UnitZ());
  seg.core = makeSection(frame, {{-28, 30, 27, 30, 0, 0, 0},
                                 {0, 38, 34, 38, 0, 0, 0},
                                 {50, 44, 45, 44, 0, 0, 0},
                                 {130, 35, 33, 33, 0, 0, 0},
                                 {210, 24, 28, 28, 0, 0, 0},
                                 {l, 21, 30, 29, 0, 0, 0.1},
                                 {l + 18, 17, 25, 24, 0, 0, 0.1}});
  seg.core.capBlend = 8.0;
  add(seg, seg.core, 0.0);
  add(seg, ellipsoid(k.elbow + frame.axes * Vec3(-4, 4, -30), {20, 22, 16}, frame.axes), 12.0);
  seg.join = 26.0;
  return seg;
}

SegmentShape hand(const Skeleton& k) {
  SegmentShape seg;
  // Hand frame: y down the hand, z forward (thumb side), x lateral (back of the hand).
  const Frame frame = limbFrame(k.wrist, k.handAxis, Vec3::UnitZ());
  const auto at = [&](double x, double y, double z) { return frame.toWorld(Vec3(x, y, z)); };
  seg.core = makeSection(frame, {{-12, 16, 26, 25, 0, 0, 0.2},
                                 {30, 16, 38, 36, 0, 0, 0.4},
                                 {85, 14, 41, 39, 0, 0, 0.5},
                                 {102, 12, 39, 37, 0, 0, 0.3}});
  seg.core.capBlend = 6.0;
  add(seg, seg.core, 0.0);
  // Fingers: index (front) to little finger, side by side and joined up to near the tips (in
  // the survey posture they hang together), in two phalanx cones each, slightly curled towards
  // the palm (-x). Parallel axes and radii that only shrink keep the gaps between them opening
  // monotonically towards the tips: no tunnels between fingers.
  const double zs[4] = {26, 9, -8, -24};
  const double lengths[4] = {72, 80, 76, 60};
  const double radii[4] = {9.6, 10.0, 9.6, 8.6};
  for (int i = 0; i < 4; ++i) {
    const Vec3 a = at(-1, 96, zs[i]);
    const Vec3 m = at(-3, 96 + lengths[i] * 0.55, zs[i]);
    const Vec3 b = at(-8, 96 + lengths[i], zs[i]);
    add(seg, cone(a, radii[i], m, radii[i] * 0.92), 4.0);
    add(seg, cone(m, radii[i] * 0.92, b, radii[i] * 0.8), 3.0);
  }
  // Thumb: thenar eminence on the palm side, then two phalanges along the front edge, clear
  // of the index finger.
  add(seg, ellipsoid(at(-8, 38, 22), {14, 30, 18}, frame.axes), 10.0);
  add(seg, cone(at(-6, 30, 34), 12, at(-14, 70, 52), 10.5), 6.0);
  add(seg, cone(at(-14, 70, 52), 10.5, at(-20, 98, 55), 8.5), 4.0);
  seg.join = 16.0;
  return seg;
}

SegmentShape thigh(const Skeleton& k) {
  SegmentShape seg;
  const Vec3 axis = k.knee - k.hip;
  const double l = axis.norm();
  const Frame frame = limbFrame(k.hip, axis, Vec3::UnitZ());
  seg.core = makeSection(frame, {{-70, 48, 50, 58, 6, -4, 0.1},
                                 {-30, 74, 76, 88, 8, -3, 0.1},
                                 {0, 82, 88, 100, 9, -2, 0.1},
                                 {50, 84, 98, 112, 9, 2, 0.1},
                                 {120, 80, 96, 104, 7, 2, 0.1},
                                 {250, 66, 76, 72, 3, 0, 0.1},
                                 {330, 61, 66, 62, -3, 0, 0.1}, // vastus medialis above the knee
                                 {l, 51, 52, 54, 0, 0, 0.1},
                                 {l + 35, 40, 40, 42, 0, 0, 0.1}});
  seg.core.capBlend = 14.0;
  add(seg, seg.core, 0.0);
  // Greater trochanter bulge.
  add(seg, ellipsoid(k.hip + Vec3(50, -10, -4), {34, 55, 50}), 30.0);
  seg.join = 28.0;
  return seg;
}

SegmentShape lowerLeg(const Skeleton& k, const ShapeFeatures& features) {
  SegmentShape seg;
  const Vec3 axis = k.ankle - k.knee;
  const double l = axis.norm();
  const Frame frame = limbFrame(k.knee, axis, Vec3::UnitZ());
  // The calf: the gastrocnemius bulges back and, more, inwards (its medial head is the larger
  // and lower), then tapers fast to a slim Achilles region above the ankle.
  seg.core = makeSection(frame, {{-36, 40, 40, 42, 0, 0, 0.1},
                                 {0, 50, 52, 50, 0, 0, 0.1},
                                 {60, 56, 51, 68, -4, -3, 0.1},
                                 {110, 59, 51, 77, -6, -5, 0.1},
                                 {175, 47, 43, 60, -4, -5, 0.1},
                                 {250, 36, 36, 40, -1, -2, 0.1},
                                 {330, 32, 35, 34, 0, 0, 0.1},
                                 {l, 33, 36, 36, 0, 0, 0.1},
                                 {l + 20, 27, 30, 30, 0, 0, 0.1}});
  seg.core.capBlend = 12.0;
  add(seg, seg.core, 0.0);
  // Patella in front of the knee joint, and the malleoli (the lateral one lower).
  add(seg, ellipsoid(k.knee + Vec3(0, 6, 44), {24, 26, 14}), 14.0);
  add(seg, ellipsoid(k.ankle + Vec3(28, -8, -4), {12, 16, 14}), 10.0);
  add(seg, ellipsoid(k.ankle + Vec3(-26, 2, 2), {12, 16, 14}), 10.0);
  if (features.muscle > 0)
    add(seg,
        ellipsoid(k.knee + frame.axes * Vec3(-8, 100, -42),
                  Vec3(34, 70, 36) * std::cbrt(features.muscle), frame.axes),
        24.0);
  seg.join = 24.0;
  return seg;
}

SegmentShape foot(const Skeleton& k) {
  SegmentShape seg;
  // Foot frame: y along the foot (toeing out 7 degrees), z up, x lateral.
  const Vec3 forward = k.footForward;
  const Frame frame = limbFrame(Vec3(k.ankle.x(), k.ankle.y(), k.ankle.z()), forward,
                                Vec3::UnitY());
  const auto at = [&](double x, double y, double z) { return frame.toWorld(Vec3(x, y, z)); };
  const double h = k.ankle.y(); // the sole is `h` below the axis
  // The core runs along the foot 12 mm above the floor: depth above it is the foot's height,
  // below it the sole.
  const Frame coreFrame = limbFrame(Vec3(k.ankle.x(), 12, k.ankle.z()), forward, Vec3::UnitY());
  seg.core = makeSection(coreFrame, {{-85, 30, 50, 12, 0, 0, 0},
                                     {-40, 36, 64, 12, 0, 0, 0},
                                     {60, 44, 40, 12, 0, 0, 0},
                                     {130, 50, 26, 12, 0, 0, 0},
                                     {175, 42, 16, 12, 0, 0, 0}});
  add(seg, ellipsoid(at(0, -42, -h + 36), {31, 40, 36}, frame.axes), 0.0);        // heel
  add(seg, ellipsoid(at(-2, 40, -h + 28), {44, 100, 28}, frame.axes), 22.0);      // sole
  add(seg, cone(at(0, -10, -10), 36, at(-4, 110, -h + 34), 20), 24.0);           // instep
  add(seg, ellipsoid(at(-4, 128, -h + 21), {50, 36, 21}, frame.axes), 14.0);      // ball
  // Toes: big toe medial (-x), then four smaller ones.
  add(seg, cone(at(-28, 140, -h + 18), 14, at(-30, 168, -h + 15), 12.5), 6.0);
  const double toeX[4] = {-7, 10, 25, 37}, toeEnd[4] = {160, 154, 146, 136};
  for (int i = 0; i < 4; ++i)
    add(seg, cone(at(toeX[i], 132, -h + 14), 9.5 - i * 0.8,
                  at(toeX[i] + 2, toeEnd[i], -h + 10), 8 - i * 0.8),
        4.0);
  // The sole stands flat on the floor: cut everything below y = 0.
  Ellipsoid floorCut = ellipsoid(Vec3(k.ankle.x(), -500, k.ankle.z()), {1500, 500, 1500});
  add(seg, floorCut, 6.0, Primitive::Op::Subtract);
  seg.join = 18.0;
  return seg;
}

} // namespace

const std::vector<std::vector<Segment>>& BodyShape::chains() {
  using S = Segment;
  static const std::vector<std::vector<Segment>> c{
      {S::Neck, S::Head},
      {S::UpperArmLeft, S::ForearmLeft, S::HandLeft},
      {S::UpperArmRight, S::ForearmRight, S::HandRight},
      {S::ThighLeft, S::LowerLegLeft, S::FootLeft},
      {S::ThighRight, S::LowerLegRight, S::FootRight}};
  return c;
}

const TemplateSkeleton& BodyShape::skeleton() {
  static const TemplateSkeleton k = makeSkeleton();
  return k;
}

BodyShape BodyShape::makeTemplate(const ShapeFeatures& features) {
  const Skeleton& k = skeleton();
  BodyShape b;
  auto set = [&](Segment s, SegmentShape shape) { b.segments_[std::size_t(index(s))] = shape; };
  set(Segment::Torso, torso(features));
  set(Segment::Neck, neck(k));
  set(Segment::Head, head(k));
  set(Segment::UpperArmLeft, upperArm(k, features));
  set(Segment::ForearmLeft, forearm(k));
  set(Segment::HandLeft, hand(k));
  set(Segment::ThighLeft, thigh(k));
  set(Segment::LowerLegLeft, lowerLeg(k, features));
  set(Segment::FootLeft, foot(k));
  for (Segment s : {Segment::UpperArmLeft, Segment::ForearmLeft, Segment::HandLeft,
                    Segment::ThighLeft, Segment::LowerLegLeft, Segment::FootLeft}) {
    const SegmentShape& left = b.segment(s);
    SegmentShape right;
    for (const Primitive& p : left.primitives) right.primitives.push_back(mirror(p));
    right.core = left.core;
    right.core.frame = mirror(left.core.frame);
    right.join = left.join;
    set(mirrored(s), right);
  }
  b.finish();
  return b;
}

void BodyShape::finish() {
  for (SegmentShape& seg : segments_) {
    seg.bounds.clear();
    seg.box = Box{};
    for (const Primitive& p : seg.primitives) {
      Box box = p.bounds();
      box.pad(p.blend);
      if (p.op == Primitive::Op::Union) {
        seg.bounds.push_back(box);
        seg.box.extend(box.lo);
        seg.box.extend(box.hi);
      } else {
        seg.bounds.push_back(box); // subtractions only matter inside their own box
      }
    }
  }
  chainBoxes_.clear();
  for (const auto& chain : chains()) {
    Box box;
    for (Segment s : chain) {
      box.extend(segment(s).box.lo);
      box.extend(segment(s).box.hi);
    }
    box.pad(segment(chain.front()).join);
    chainBoxes_.push_back(box);
  }
}

double BodyShape::segmentValue(const SegmentShape& seg, const Vec3& p, double cutoff) const {
  // Primitives whose padded box is farther than `cutoff` cannot change the result near the
  // surface; their box distance stands in for them (a lower bound, so the union stays right).
  double f = 1e300;
  for (std::size_t i = 0; i < seg.primitives.size(); ++i) {
    const Primitive& prim = seg.primitives[i];
    const double lower = seg.bounds[i].distance(p);
    switch (prim.op) {
    case Primitive::Op::Union:
      if (lower > std::min(f, cutoff) + prim.blend) {
        f = std::min(f, std::max(lower, f)); // unchanged
        continue;
      }
      f = i == 0 ? prim.distance(p) : smoothMin(f, prim.distance(p), prim.blend);
      break;
    case Primitive::Op::Subtract:
      if (lower > 0.0) continue;
      f = smoothMax(f, -prim.distance(p), prim.blend);
      break;
    case Primitive::Op::Intersect:
      f = smoothMax(f, prim.distance(p), prim.blend);
      break;
    }
  }
  return f;
}

double BodyShape::segmentDistance(Segment s, const Vec3& p) const {
  return segmentValue(segment(s), p, 1e300);
}

double BodyShape::distance(const Vec3& p) const {
  const SegmentShape& t = segments_[0];
  const double boxTorso = t.box.distance(p);
  double torso = boxTorso > 60.0 ? boxTorso : segmentValue(t, p, 1e300);
  double f = torso;
  const auto& cs = chains();
  for (std::size_t c = 0; c < cs.size(); ++c) {
    const double lower = chainBoxes_[c].distance(p);
    if (lower > f + 60.0) continue;
    double chain = 1e300;
    for (std::size_t i = 0; i < cs[c].size(); ++i) {
      const SegmentShape& seg = segment(cs[c][i]);
      const double segLower = seg.box.distance(p);
      const double next = i + 1 < cs[c].size() ? segment(cs[c][i + 1]).join : 0.0;
      if (segLower > chain + std::max(seg.join, next) + 30.0 && segLower > 60.0) {
        chain = std::min(chain, std::max(segLower, chain));
        continue;
      }
      const double d = segmentValue(seg, p, 1e300);
      chain = i == 0 ? d : smoothMin(chain, d, seg.join);
    }
    f = std::min(f, smoothMin(torso, chain, segment(cs[c].front()).join));
  }
  return f;
}

Vec3 BodyShape::gradient(const Vec3& p, double h) const {
  Vec3 g;
  for (int i = 0; i < 3; ++i) {
    Vec3 a = p, b = p;
    a[i] += h;
    b[i] -= h;
    g[i] = (distance(a) - distance(b)) / (2 * h);
  }
  return g;
}

Box BodyShape::bounds() const {
  Box box;
  for (const SegmentShape& s : segments_) {
    box.extend(s.box.lo);
    box.extend(s.box.hi);
  }
  return box;
}

} // namespace mensura::synth
