#include "core/population/synthetic/BodyFitter.h"

#include "core/mesh/MeshIntersections.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <functional>

namespace mensura::synth {

namespace {

constexpr double pi = 3.14159265358979323846;
Vec3 mirrorX(const Vec3& p) { return {-p.x(), p.y(), p.z()}; }
Eigen::Matrix3d mirrorAxes(const Eigen::Matrix3d& a) {
  Eigen::Matrix3d m = a;
  m.row(0) = -m.row(0);
  return m;
}
// The rotation mirrored in x, M R M with M = diag(-1, 1, 1): the right limb's of a left one's.
Eigen::Matrix3d mirrorRotation(const Eigen::Matrix3d& r) {
  Eigen::Matrix3d m = r;
  m.row(0) = -m.row(0);
  m.col(0) = -m.col(0);
  return m;
}

// Torso stations (template heights from landmarks, see Geometry).
enum TorsoStation { TCrotch, TButtock, THip, TWaist, TNatural, TUnderbust, TChest, TAxilla,
                    TShoulder, TTop, torsoStations };

using K3 = std::array<double, 3>; // width, front depth, back depth factors

K3 mix(const K3& a, const K3& b, double wa) {
  K3 r;
  for (int i = 0; i < 3; ++i) r[std::size_t(i)] = std::pow(a[std::size_t(i)], wa) * std::pow(b[std::size_t(i)], 1 - wa);
  return r;
}
double mean3(const K3& k) { return std::cbrt(k[0] * k[1] * k[2]); }

// Horizontal extent of the slice of some faces at height y: x and z ranges.
struct Extent {
  double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
  double breadth() const { return xmax - xmin; }
  double depth() const { return zmax - zmin; }
};
Extent sliceExtent(const Vertices& v, const Faces& f, const std::vector<int>& faces, double y) {
  Extent e;
  for (int face : faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f(face, k), b = f(face, (k + 1) % 3);
      const double ya = v(a, 1), yb = v(b, 1);
      if ((ya - y) * (yb - y) > 0 || ya == yb) continue;
      const double t = (y - ya) / (yb - ya);
      const double x = v(a, 0) + t * (v(b, 0) - v(a, 0)), z = v(a, 2) + t * (v(b, 2) - v(a, 2));
      e.xmin = std::min(e.xmin, x);
      e.xmax = std::max(e.xmax, x);
      e.zmin = std::min(e.zmin, z);
      e.zmax = std::max(e.zmax, z);
    }
  return e;
}

// Rotation taking unit vector a to unit vector b by the shortest arc.
Eigen::Matrix3d rotationBetween(const Vec3& a, const Vec3& b) {
  return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
}

} // namespace

struct BodyFitter::Geometry {
  // Template heights of the torso anchors (landmarks).
  double crotch, buttock, waist, chest, acromion, cervicale, vertex;
  std::array<double, torsoStations> torsoY;
  TemplateSkeleton k;
  double trochanterion, kneeLandmark, malleolus; // landmark heights
  double upperArm, forearm, thigh, shank, neck;  // joint-to-joint lengths
  double neckMid, bicepsS, forearmMaxS, furrowS, supraS, calfS, ankleS;
  double acromionX;
  // Template slice proportions at the aspect stations (breadth / depth).
  double chestAspect, waistAspect, buttockAspect;
  Eigen::VectorXd measured; // the template's fit-set values
  std::map<std::string, int> index; // fit-set measurement name -> index
  Eigen::VectorXd diagonal; // of the Jacobian of the driver measurements, at the template
};

struct BodyFitter::Parameters {
  // The section factors (width, front, back) of torso station i.
  K3 torso(int i) const {
    const double a = std::sqrt(torsoAspect[std::size_t(i)]);
    return {torsoSize[std::size_t(i)] * a, torsoSize[std::size_t(i)] / a, torsoSize[std::size_t(i)] / a};
  }
  double headWidth() const { return headSize * std::sqrt(headAspect); }
  double headLength() const { return headSize / std::sqrt(headAspect); }

  double crotch, buttock, waist, chest, acromion, cervicale, stature;
  double hipY, kneeY, ankleY;
  double shoulderDx = 0, upperArm, forearm;
  // The elbow's extension in degrees (negative: flexed forwards), about its hinge. It sets the
  // sleeve outseam (acromion - stylion, straight) against the two arm lengths, whose sum
  // exceeds it by 10 +- 8.5 mm in ANSUR II; the pose is otherwise the same for every body.
  double elbowExtension = 0;
  double armAbduction = kArmAbductionDegrees, legSpread = kLegSpreadMm; // the pose (BodyFitter.h)
  // Torso sections at the buttock, waist and chest: size and breadth / depth, relative to the
  // template.
  std::array<double, 3> torsoSize{1, 1, 1}, torsoAspect{1, 1, 1};
  double neck = 1, biceps = 1, forearmMax = 1, wrist = 1;
  double thighFurrow = 1, thighLower = 1, calf = 1, ankle = 1;
  double headSize = 1, headAspect = 1, handLength = 1, handBreadth = 1;
  double footLength = 1, footBreadth = 1;
  std::array<double, morphCount> morphs{};
};

namespace {

// One fitted quantity: a target column, the fit-set measurement that realises it, and the
// parameter that mainly drives it (in mm, or as a factor, fitted in log space).
struct Driver {
  const char* column;
  const char* measurement;
  double& (*parameter)(BodyFitter::Parameters&);
  bool multiplicative;
};

#define MENSURA_DRIVER(column, measurement, field, multiplicative)                                \
  Driver {                                                                                        \
    column, measurement, [](BodyFitter::Parameters& q) -> double& { return q.field; },          \
        multiplicative                                                                            \
  }

const std::vector<Driver>& drivers() {
  static const std::vector<Driver> d{
      MENSURA_DRIVER("stature", "stature", stature, false),
      MENSURA_DRIVER("crotchheight", "crotch_height", crotch, false),
      MENSURA_DRIVER("buttockheight", "buttock_height", buttock, false),
      MENSURA_DRIVER("waistheightomphalion", "waist_height", waist, false),
      MENSURA_DRIVER("chestheight", "chest_height", chest, false),
      MENSURA_DRIVER("acromialheight", "acromial_height", acromion, false),
      MENSURA_DRIVER("cervicaleheight", "cervicale_height", cervicale, false),
      MENSURA_DRIVER("trochanterionheight", "trochanterion_height", hipY, false),
      MENSURA_DRIVER("lateralfemoralepicondyleheight", "knee_height", kneeY, false),
      MENSURA_DRIVER("lateralmalleolusheight", "lateral_malleolus_height", ankleY, false),
      MENSURA_DRIVER("acromionradialelength", "upper_arm_length_right", upperArm, false),
      MENSURA_DRIVER("radialestylionlength", "lower_arm_length_right", forearm, false),
      MENSURA_DRIVER("biacromialbreadth", "biacromial_breadth", shoulderDx, false),
      MENSURA_DRIVER("footlength", "foot_length_right", footLength, true),
      MENSURA_DRIVER("footbreadthhorizontal", "foot_breadth", footBreadth, true),
      MENSURA_DRIVER("handlength", "hand_length", handLength, true),
      MENSURA_DRIVER("handbreadth", "hand_breadth", handBreadth, true),
      MENSURA_DRIVER("neckcircumference", "neck_circumference", neck, true),
      MENSURA_DRIVER("bicepscircumferenceflexed", "biceps_circumference", biceps, true),
      MENSURA_DRIVER("forearmcircumferenceflexed", "forearm_circumference", forearmMax, true),
      MENSURA_DRIVER("wristcircumference", "wrist_circumference", wrist, true),
      MENSURA_DRIVER("thighcircumference", "thigh_circumference", thighFurrow, true),
      MENSURA_DRIVER("lowerthighcircumference", "lower_thigh_circumference", thighLower, true),
      MENSURA_DRIVER("calfcircumference", "calf_circumference", calf, true),
      MENSURA_DRIVER("anklecircumference", "ankle_circumference", ankle, true),
      MENSURA_DRIVER("headcircumference", "head_circumference", headSize, true),
      MENSURA_DRIVER("buttockcircumference", "buttock_circumference", torsoSize[0], true),
      MENSURA_DRIVER("waistcircumference", "waist_circumference", torsoSize[1], true),
      MENSURA_DRIVER("chestcircumference", "chest_circumference", torsoSize[2], true),
  };
  return d;
}
#undef MENSURA_DRIVER

// A driver's coordinate: mm, or the log of a factor or of a measurement.
double coordinate(const Driver& d, double value) { return d.multiplicative ? std::log(value) : value; }

} // namespace

BodyFitter::BodyFitter(const BodyTemplate& t)
    : t_(t), deformer_(t), measurer_(t.mesh.faces, t.fitSet),
      topology_(t.mesh.faces, t.mesh.vertexCount()) {
  auto g = std::make_shared<Geometry>();
  const auto y = [&](const char* n) { return t.landmarkPosition(n).y(); };
  g->k = BodyShape::skeleton();
  g->crotch = y("crotch");
  g->buttock = y("buttock_point_right");
  g->waist = y("omphalion");
  g->chest = y("chest_point_right");
  g->acromion = y("acromion_right");
  g->cervicale = y("cervicale");
  g->vertex = y("vertex");
  g->torsoY = {g->crotch, g->buttock, 0.5 * (g->buttock + g->waist), g->waist,
               g->waist + 0.4 * (g->chest - g->waist), g->chest - 55, g->chest,
               g->chest + 50, g->acromion - 45, g->cervicale};
  g->trochanterion = y("trochanterion_right");
  g->kneeLandmark = y("knee_right");
  g->malleolus = y("lateral_malleolus_right");
  g->upperArm = (g->k.elbow - g->k.shoulder).norm();
  g->forearm = (g->k.wrist - g->k.elbow).norm();
  g->thigh = (g->k.knee - g->k.hip).norm();
  g->shank = (g->k.ankle - g->k.knee).norm();
  g->neck = (g->k.neckTop - g->k.neckBase).norm();
  const auto along = [&](Segment s, const char* n) {
    return t.shape.segment(s).core.frame.toLocal(t.landmarkPosition(n)).y();
  };
  g->neckMid = along(Segment::Neck, "infrathyroid");
  g->bicepsS = along(Segment::UpperArmRight, "biceps_point_right");
  g->forearmMaxS = along(Segment::ForearmRight, "forearm_max_right");
  g->furrowS = along(Segment::ThighRight, "gluteal_furrow_right");
  g->supraS = along(Segment::ThighRight, "suprapatella_right");
  g->calfS = along(Segment::LowerLegRight, "calf_right");
  g->ankleS = along(Segment::LowerLegRight, "ankle_front_right");
  g->acromionX = t.landmarkPosition("acromion_left").x();
  for (std::size_t i = 0; i < t.fitSet.measurements.size(); ++i)
    g->index[t.fitSet.measurements[i].name] = int(i);
  g->measured = measurer_.measureAll(t.mesh.vertices);
  const std::vector<int>& torsoFaces = t.fitSet.parts[std::size_t(index(Segment::Torso))].faces;
  const auto aspect = [&](double yy) {
    const Extent e = sliceExtent(t.mesh.vertices, t.mesh.faces, torsoFaces, yy);
    return e.breadth() / e.depth();
  };
  g->chestAspect = aspect(g->chest);
  g->waistAspect = aspect(g->waist);
  g->buttockAspect = aspect(g->buttock);

  g_ = g;

  // The Jacobian of the driver measurements in the driver parameters at the template, by
  // forward differences, factorised once for the quasi-Newton steps of every fit.
  const auto& ds = drivers();
  const Parameters base = initialParameters(BodyTargets{});
  const Eigen::VectorXd m0 = driverMeasurements(deformer_.deform(pose(base)));
  Eigen::MatrixXd jac(m0.size(), m0.size());
  for (std::size_t j = 0; j < ds.size(); ++j) {
    Parameters q = base;
    double& x = ds[j].parameter(q);
    const double delta = ds[j].multiplicative ? 0.04 : 8.0;
    x = ds[j].multiplicative ? x * std::exp(delta) : x + delta;
    const Eigen::VectorXd m = driverMeasurements(deformer_.deform(pose(q)));
    for (std::size_t i = 0; i < ds.size(); ++i)
      jac(Eigen::Index(i), Eigen::Index(j)) =
          (coordinate(ds[i], m[Eigen::Index(i)]) - coordinate(ds[i], m0[Eigen::Index(i)])) / delta;
  }
  g->diagonal = jac.diagonal();
}

BodyFitter::Parameters BodyFitter::initialParameters(const BodyTargets& targets) const {
  const Geometry& g = *g_;
  Parameters p;
  const auto target = [&](const char* column, double fallback) {
    const auto it = targets.values.find(column);
    return it == targets.values.end() ? fallback : it->second;
  };
  const auto m = [&](const char* name) { return g.measured[g.index.at(name)]; };
  p.stature = target("stature", g.vertex);
  p.crotch = target("crotchheight", g.crotch);
  p.buttock = target("buttockheight", g.buttock);
  p.waist = target("waistheightomphalion", g.waist);
  p.chest = target("chestheight", g.chest);
  p.acromion = target("acromialheight", g.acromion);
  p.cervicale = target("cervicaleheight", g.cervicale);
  p.hipY = g.k.hip.y() + target("trochanterionheight", g.trochanterion) - g.trochanterion;
  p.kneeY = g.k.knee.y() + target("lateralfemoralepicondyleheight", g.kneeLandmark) - g.kneeLandmark;
  p.ankleY = g.k.ankle.y() + target("lateralmalleolusheight", g.malleolus) - g.malleolus;
  p.upperArm = g.upperArm + target("acromionradialelength", m("upper_arm_length_right")) -
               m("upper_arm_length_right");
  p.forearm = g.forearm + target("radialestylionlength", m("lower_arm_length_right")) -
              m("lower_arm_length_right");
  p.shoulderDx = 0.5 * (target("biacromialbreadth", m("biacromial_breadth")) - m("biacromial_breadth"));
  const auto ratio = [&](const char* column, const char* name) { return target(column, m(name)) / m(name); };
  const double rc = ratio("chestcircumference", "chest_circumference");
  const double rw = ratio("waistcircumference", "waist_circumference");
  const double rb = ratio("buttockcircumference", "buttock_circumference");
  p.torsoSize = {rb, rw, rc};
  p.neck = ratio("neckcircumference", "neck_circumference");
  p.biceps = ratio("bicepscircumferenceflexed", "biceps_circumference");
  p.forearmMax = ratio("forearmcircumferenceflexed", "forearm_circumference");
  p.wrist = ratio("wristcircumference", "wrist_circumference");
  p.thighFurrow = ratio("thighcircumference", "thigh_circumference");
  p.thighLower = ratio("lowerthighcircumference", "lower_thigh_circumference");
  p.calf = ratio("calfcircumference", "calf_circumference");
  p.ankle = ratio("anklecircumference", "ankle_circumference");
  p.headSize = ratio("headcircumference", "head_circumference");
  p.handLength = ratio("handlength", "hand_length");
  p.handBreadth = ratio("handbreadth", "hand_breadth");
  p.footLength = ratio("footlength", "foot_length_right");
  p.footBreadth = ratio("footbreadthhorizontal", "foot_breadth");
  p.morphs = targets.morphs;
  return p;
}

SubjectPose BodyFitter::pose(const Parameters& p) const {
  const Geometry& g = *g_;
  const TemplateSkeleton& k = g.k;
  SubjectPose pose = deformer_.templatePose();
  pose.morphs = p.morphs;
  const auto core = [&](Segment s) -> const SweptSection& { return t_.shape.segment(s).core; };
  const auto set = [&](Segment s) -> SegmentPose& { return pose.segments[std::size_t(index(s))]; };

  // Torso: heights through the anchors (kept increasing), sections by station.
  {
    SegmentPose& tp = set(Segment::Torso);
    const double from[] = {g.crotch, g.buttock, g.waist, g.chest, g.acromion, g.cervicale};
    const double to[] = {p.crotch, p.buttock, p.waist, p.chest, p.acromion, p.cervicale};
    tp.axial.clear();
    double last = -1e300;
    for (int i = 0; i < 6; ++i) {
      const double v = std::max(to[i], last + 0.3 * (from[i] - (i ? from[i - 1] : from[i] - 100)));
      tp.axial.emplace_back(from[i], v);
      last = v;
    }
    const K3 b = p.torso(0), w = p.torso(1), c = p.torso(2);
    const double shoulder = (g.acromionX + p.shoulderDx) / g.acromionX;
    const K3 sh = mix(c, K3{shoulder, shoulder, shoulder}, 0.5);
    const K3 nk{p.neck, p.neck, p.neck};
    const std::array<K3, torsoStations> ks{mix(b, w, 0.85), b, mix(b, w, 0.5), w, mix(w, c, 0.6),
                                            mix(c, w, 0.75), c, mix(c, sh, 0.6), sh, mix(sh, nk, 0.5)};
    tp.stations.assign(g.torsoY.begin(), g.torsoY.end());
    tp.scales.clear();
    for (const K3& s : ks) tp.scales.push_back({s[0], s[1], s[2], 0.0, 0.0});
  }
  const SegmentMap torsoMap(core(Segment::Torso), set(Segment::Torso));

  // Head: moved to stature and scaled about its centre.
  const double kh = p.headSize;
  {
    SegmentPose& hp = set(Segment::Head);
    hp.frame.origin = Vec3(0, p.stature - (g.vertex - k.headCentre.y()) * kh, k.headCentre.z());
    hp.axial = {{-1.0, -kh}, {1.0, kh}};
    hp.stations = {0.0};
    hp.scales = {{p.headWidth(), p.headLength(), p.headLength(), 0.0, 0.0}};
  }
  const SegmentMap headMap(core(Segment::Head), set(Segment::Head));

  // Neck: between where the torso and the head took its ends.
  {
    const Vec3 base = torsoMap(k.neckBase), top = headMap(k.neckTop);
    SegmentPose& np = set(Segment::Neck);
    const Vec3 axis0 = core(Segment::Neck).frame.axes.col(1);
    np.frame.origin = base;
    np.frame.axes = rotationBetween(axis0, (top - base).normalized()) * core(Segment::Neck).frame.axes;
    np.axial = {{0.0, 0.0}, {g.neck, (top - base).norm()}};
    const double kb = std::sqrt(p.neck * mean3(mix(p.torso(2), K3{p.neck, p.neck, p.neck}, 0.3)));
    np.stations = {0.0, g.neckMid, g.neck};
    np.scales = {{kb, kb, kb, 0, 0}, {p.neck, p.neck, p.neck, 0, 0}, {p.neck, p.neck, p.neck, 0, 0}};
  }

  // Limbs, left then mirrored right.
  const double hipScale = std::sqrt(p.torso(0)[0]);
  for (double sigma : {1.0, -1.0}) {
    const auto side = [&](Segment left) { return sigma > 0 ? left : mirrored(left); };
    const auto M = [&](const Vec3& v) { return sigma > 0 ? v : mirrorX(v); };
    const auto MA = [&](const Eigen::Matrix3d& a) { return sigma > 0 ? a : mirrorAxes(a); };
    const Eigen::Matrix3d abduct =
        Eigen::AngleAxisd(sigma * p.armAbduction * pi / 180.0, Vec3::UnitZ()).toRotationMatrix();
    // Arm: the shoulder joint follows the acromion; segments turn out by the abduction.
    const Vec3 shoulder = M(k.shoulder) + Vec3(sigma * p.shoulderDx, p.acromion - g.acromion, 0);
    const Vec3 elbow = shoulder + p.upperArm * (abduct * M(k.elbow - k.shoulder).normalized());
    // The forearm: the fixed carrying angle, then the elbow's extension about its hinge (the
    // upper arm's x axis), built for the left arm and mirrored for the right.
    const Eigen::Matrix3d abductLeft =
        Eigen::AngleAxisd(p.armAbduction * pi / 180.0, Vec3::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d forearmLeft =
        Eigen::AngleAxisd(p.elbowExtension * pi / 180.0, abductLeft * Vec3::UnitX()).toRotationMatrix() *
        Eigen::AngleAxisd(kCarryingAngleDegrees * pi / 180.0, Vec3::UnitZ()).toRotationMatrix() * abductLeft;
    const Eigen::Matrix3d carry = sigma > 0 ? forearmLeft : mirrorRotation(forearmLeft);
    const Vec3 wrist = elbow + p.forearm * (carry * M(k.wrist - k.elbow).normalized());
    const auto limb = [&](Segment s, const Vec3& origin, const Eigen::Matrix3d& rot, double len0,
                          double len, double before) {
      SegmentPose& sp = set(side(s));
      sp.frame.origin = origin;
      sp.frame.axes = rot * MA(core(s).frame.axes);
      sp.axial = {{-before, -before}, {0.0, 0.0}, {len0, len}};
      return &sp;
    };
    const auto station = [](double kk, double shiftX) {
      return std::array<double, 5>{kk, kk, kk, shiftX, 0.0};
    };
    const auto w0 = [&](Segment s, double at) { return core(s).slice(at).halfWidth; };
    const double elbowK = std::sqrt(p.biceps * p.forearmMax);
    const double topK = std::pow(p.biceps, 0.6) * std::pow(mean3(p.torso(2)), 0.4);
    {
      SegmentPose* sp = limb(Segment::UpperArmLeft, shoulder, abduct, g.upperArm, p.upperArm, 100);
      const double lowerK = std::pow(p.biceps, 0.6) * std::pow(elbowK, 0.4);
      // Arms grow outwards rather than into the torso: the centre line shifts laterally.
      const auto out = [&](double s, double kk) { return (kk - 1.0) * w0(Segment::UpperArmLeft, s) * 0.6; };
      sp->stations = {0.0, g.bicepsS, 220.0, g.upperArm};
      sp->scales = {station(topK, out(0, topK)), station(p.biceps, out(g.bicepsS, p.biceps)),
                    station(lowerK, out(220, lowerK)), station(elbowK, out(g.upperArm, elbowK))};
    }
    {
      SegmentPose* sp = limb(Segment::ForearmLeft, elbow, carry, g.forearm, p.forearm, 60);
      const double midK = std::sqrt(p.forearmMax * p.wrist);
      sp->stations = {0.0, g.forearmMaxS, 130.0, g.forearm};
      sp->scales = {station(elbowK, 0), station(p.forearmMax, 0), station(midK, 0),
                    station(p.wrist, 0)};
    }
    {
      SegmentPose& hp = set(side(Segment::HandLeft));
      hp.frame.origin = wrist;
      hp.frame.axes = carry * MA(core(Segment::HandLeft).frame.axes);
      hp.axial = {{0.0, 0.0}, {100.0, 100.0 * p.handLength}};
      hp.stations = {0.0};
      const double thick = std::sqrt(p.handBreadth * p.wrist);
      hp.scales = {{thick, p.handBreadth, p.handBreadth, 0.0, 0.0}};
    }
    // Leg: hip joints follow the pelvis width; knees and ankles move apart by the spread.
    const Vec3 hip = M(Vec3(k.hip.x() * hipScale, p.hipY, k.hip.z()));
    const Vec3 knee = M(Vec3(k.knee.x() * hipScale + p.legSpread, p.kneeY, k.knee.z()));
    const Vec3 ankle = M(Vec3(k.ankle.x() * hipScale + 1.3 * p.legSpread, p.ankleY, k.ankle.z()));
    const Vec3 thighAxis0 = M(k.knee - k.hip).normalized(), shankAxis0 = M(k.ankle - k.knee).normalized();
    const double kneeK = std::sqrt(p.thighLower * p.calf);
    {
      SegmentPose* sp = limb(Segment::ThighLeft, hip, rotationBetween(thighAxis0, (knee - hip).normalized()),
                             g.thigh, (knee - hip).norm(), 100);
      // The thigh's top follows the crotch, not the hip joint: where the trochanter sits high
      // above the crotch, a thigh moved up with it would carry its inner side over the crotch
      // (and the thigh girth's plane with it). The part between joint and crotch stretches.
      const double crotch0 = (k.hip.y() - g.crotch) / std::abs(thighAxis0.y());
      const double along = std::abs((knee - hip).normalized().y());
      const double crotch = std::clamp((hip.y() - p.crotch) / along, 0.3 * crotch0, 0.5 * g.thigh);
      sp->axial = {{-100.0, -100.0}, {0.0, 0.0}, {crotch0, crotch}, {g.thigh, (knee - hip).norm()}};
      const double topK = std::pow(p.thighFurrow, 0.7) * std::pow(mean3(p.torso(0)), 0.3);
      const double midK = std::sqrt(p.thighFurrow * p.thighLower);
      // The inner thigh stays where it is near the crotch: the thigh grows outwards there.
      const auto out = [&](double s, double kk, double pin) { return (kk - 1.0) * w0(Segment::ThighLeft, s) * pin; };
      sp->stations = {0.0, g.furrowS, 150.0, g.supraS, g.thigh};
      sp->scales = {station(topK, out(0, topK, 1.0)),
                    station(p.thighFurrow, out(g.furrowS, p.thighFurrow, 1.0)),
                    station(midK, out(150, midK, 0.6)), station(p.thighLower, out(g.supraS, p.thighLower, 0.3)),
                    station(kneeK, 0.0)};
    }
    {
      SegmentPose* sp = limb(Segment::LowerLegLeft, knee, rotationBetween(shankAxis0, (ankle - knee).normalized()),
                             g.shank, (ankle - knee).norm(), 60);
      const double lowerK = std::sqrt(p.calf * p.ankle);
      sp->stations = {0.0, g.calfS, 260.0, g.ankleS, g.shank};
      sp->scales = {station(kneeK, 0), station(p.calf, 0), station(lowerK, 0),
                    station(p.ankle, 0), station(p.ankle, 0)};
    }
    {
      SegmentPose& fp = set(side(Segment::FootLeft));
      const SweptSection& fc = core(side(Segment::FootLeft));
      fp.frame = fc.frame;
      fp.frame.origin += Vec3(ankle.x() - M(k.ankle).x(), 0, 0);
      fp.axial = {{0.0, 0.0}, {100.0, 100.0 * p.footLength}};
      fp.stations = {0.0};
      const double height = (p.ankleY - 12.0) / (k.ankle.y() - 12.0);
      fp.scales = {{p.footBreadth, height, 1.0, 0.0, 0.0}};
    }
  }
  return pose;
}

Eigen::VectorXd BodyFitter::driverMeasurements(const Vertices& v) const {
  const auto& ds = drivers();
  Eigen::VectorXd r(Eigen::Index(ds.size()));
  for (std::size_t i = 0; i < ds.size(); ++i)
    r[Eigen::Index(i)] = measurer_.measure(g_->index.at(ds[i].measurement), v);
  return r;
}

double BodyFitter::correct(Parameters& p, const BodyTargets& targets, const Vertices& v,
                           std::string& worstName) const {
  const Geometry& g = *g_;
  const auto& ds = drivers();
  const Eigen::VectorXd m = driverMeasurements(v);
  // Residuals in driver coordinates; absent targets and broken measurements (a slice that
  // lost its loop) ask for no change.
  Eigen::VectorXd residual = Eigen::VectorXd::Zero(m.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const auto it = targets.values.find(ds[i].column);
    const double mi = m[Eigen::Index(i)];
    if (it == targets.values.end() || !std::isfinite(mi) || mi <= 0.0) continue;
    residual[Eigen::Index(i)] = coordinate(ds[i], it->second) - coordinate(ds[i], mi);
    const double error = std::abs(it->second - mi) / it->second;
    if (error > worst) {
      worst = error;
      worstName = ds[i].measurement;
    }
  }
  // A quasi-Newton step with the template's Jacobian, limited per parameter.
  // Each parameter by its own measurement's sensitivity (the Jacobian's diagonal): the coupled
  // solve amplified the cross terms into steps that left the body's valid range.
  Eigen::VectorXd step(residual.size());
  for (Eigen::Index i = 0; i < residual.size(); ++i)
    step[i] = residual[i] / std::clamp(g.diagonal[i], 0.3, 3.0);
  for (std::size_t i = 0; i < ds.size(); ++i) {
    double& x = ds[i].parameter(p);
    const double limit = ds[i].multiplicative ? 0.2 : 60.0;
    const double s = std::clamp(step[Eigen::Index(i)], -limit, limit);
    // Factors stay within 0.1-2 of the template (thin necks need 0.2, as the template's neck
    // band takes in the trapezius' flare; a +3 SD man's waist 1.5): a measurement the pose
    // cannot reach must not grow its section without bound (a short heavy man's neck grew to
    // 15 times the template's, a disc).
    x = ds[i].multiplicative ? std::clamp(x * std::exp(s), 0.1, 2.0) : x + s;
  }
  // The elbow by the triangle acromion - radiale - stylion: turned by the change of its angle at
  // the radiale that makes the third side the sleeve outseam (the hinge is nearly normal to the
  // triangle). Kept between a bend of 35 degrees and a hyperextension of 12, past which the
  // outseam shrinks again, about 1 mm short of the arm lengths' sum; a target beyond that is
  // left unmet and not counted as the worst.
  if (const auto it = targets.values.find("sleeveoutseam"); it != targets.values.end()) {
    const double a = measurer_.measure(g.index.at("upper_arm_length_right"), v);
    const double b = measurer_.measure(g.index.at("lower_arm_length_right"), v);
    const double c = measurer_.measure(g.index.at("arm_length"), v);
    const auto angleAtRadiale = [&](double chord) {
      return std::acos(std::clamp((a * a + b * b - chord * chord) / (2 * a * b), -1.0, 1.0));
    };
    const double wanted = p.elbowExtension + (angleAtRadiale(it->second) - angleAtRadiale(c)) * 180.0 / pi;
    p.elbowExtension = std::clamp(wanted, -35.0, 12.0);
    const double error = std::abs(it->second - c) / it->second;
    if (p.elbowExtension == wanted && error > worst) {
      worst = error;
      worstName = "arm_length";
    }
  }
  // The torso's height anchors in the order pose() keeps them, so that a height the body
  // cannot reach leaves its anchor at the limit instead of running off (the buttock height's
  // ran to -3000 mm while the crotch still followed a thigh).
  const double templateGap[] = {0.0, g.buttock - g.crotch, g.waist - g.buttock, g.chest - g.waist,
                                g.acromion - g.chest, g.cervicale - g.acromion};
  double* anchors[] = {&p.crotch, &p.buttock, &p.waist, &p.chest, &p.acromion, &p.cervicale};
  for (int i = 1; i < 6; ++i) *anchors[i] = std::max(*anchors[i], *anchors[i - 1] + 0.3 * templateGap[i]);
  // Proportions by plain ratios: head breadth over length, and torso breadth over depth at the
  // three girth stations.
  const auto ratioOf = [&](const char* column, const char* name) {
    const auto it = targets.values.find(column);
    if (it == targets.values.end()) return 1.0;
    const double mm = measurer_.measure(g.index.at(name), v);
    return std::isfinite(mm) && mm > 0 ? it->second / mm : 1.0;
  };
  p.headAspect *= std::sqrt(ratioOf("headbreadth", "head_breadth") / ratioOf("headlength", "head_length"));
  const std::vector<int>& torsoFaces = t_.fitSet.parts[std::size_t(index(Segment::Torso))].faces;
  const struct {
    const char* level; // landmark whose height the station is at
    double aspect;     // wanted breadth / depth
  } sections[] = {{"buttock_point_right", g.buttockAspect * targets.buttockAspect},
                  {"omphalion", g.waistAspect * targets.waistAspect},
                  {"chest_point_right", g.chestAspect * targets.chestAspect}};
  for (int s = 0; s < 3; ++s) {
    const Extent e = sliceExtent(v, t_.mesh.faces, torsoFaces, v(t_.landmark(sections[s].level), 1));
    if (e.breadth() > 0 && e.depth() > 0)
      p.torsoAspect[std::size_t(s)] *= std::sqrt(sections[s].aspect / (e.breadth() / e.depth()));
  }
  return worst;
}

int BodyFitter::limbContacts(const Vertices& v) const {
  // Triangles of an arm cutting the trunk or a leg, or of one leg cutting the other.
  enum Kind : char { Other, Arm, Trunk, Leg };
  const auto kindOf = [&](int face) {
    const Segment s = Segment(t_.faceSegment[std::size_t(face)]);
    switch (s) {
    case Segment::UpperArmLeft: case Segment::ForearmLeft: case Segment::HandLeft:
    case Segment::UpperArmRight: case Segment::ForearmRight: case Segment::HandRight:
      return Arm;
    case Segment::Torso: return Trunk;
    case Segment::ThighLeft: case Segment::ThighRight: case Segment::LowerLegLeft:
    case Segment::LowerLegRight: case Segment::FootLeft: case Segment::FootRight:
      return Leg;
    default: return Other;
    }
  };
  const auto isLeft = [&](int face) {
    const Segment s = Segment(t_.faceSegment[std::size_t(face)]);
    return s == Segment::ThighLeft || s == Segment::LowerLegLeft || s == Segment::FootLeft;
  };
  const auto armPair = [&](int a, int b) {
    const Kind ka = kindOf(a), kb = kindOf(b);
    return (ka == Arm && (kb == Trunk || kb == Leg)) || (kb == Arm && (ka == Trunk || ka == Leg));
  };
  const auto legPair = [&](int a, int b) {
    return kindOf(a) == Leg && kindOf(b) == Leg && isLeft(a) != isLeft(b);
  };
  return int(intersectingTriangles(v, t_.mesh.faces, [&](int a, int b) {
           return armPair(a, b) || legPair(a, b);
         }, 1000).size());
}

Vertices BodyFitter::fit(const BodyTargets& targets, FitReport* report) const {
  Parameters p = initialParameters(targets);
  Vertices v;
  std::string worstName;
  double worst = 1.0;
  int iterations = 0;
  // Fixed-point steps until the measurements match.
  for (; iterations < 60 && worst >= 1e-3; ++iterations) {
    v = deformer_.deform(pose(p));
    worst = correct(p, targets, v, worstName);
  }
  v = deformer_.deform(pose(p));
  // Where surfaces nearly touch (the nape under a big skull on a long neck) the blend of two
  // segment maps can fold; relaxing the few vertices there opens it without moving landmarks.
  untangle(v, t_.mesh.faces, topology_);
  if (report) {
    report->iterations = iterations;
    report->worstRelativeError = worst;
    report->worstMeasurement = worstName;
    report->limbContacts = limbContacts(v);
  }
  return v;
}

} // namespace mensura::synth
