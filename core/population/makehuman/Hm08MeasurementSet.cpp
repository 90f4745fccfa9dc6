#include "core/population/makehuman/Hm08MeasurementSet.h"

#include "core/model/BodyMeasurements.h"
#include "core/population/makehuman/Hm08Landmarks.h"
#include "core/population/makehuman/Hm08Parts.h"

#include <Eigen/Geometry>

#include <stdexcept>

namespace mensura::makehuman {
namespace {

using Eigen::Vector3d;

class Definer {
public:
  Definer(const BaseMesh& base, const MeasurementSet& set) : base_(base), set_(set) {}

  MeasurementShape operator()(const std::string& name) const {
    for (const char* side : {"right", "left"}) {
      const std::string s = side;
      const auto is = [&](const std::string& stem) { return name == stem + "_" + s; };
      const auto l = [&](const std::string& stem) { return lm(stem + "_" + s); };
      if (is("foot_length")) return EuclideanDefinition{l("pternion"), l("acropodion")};
      if (is("lower_leg_length"))
        return EuclideanDefinition{l("lateral_femoral_epicondyle"), l("lateral_malleolus")};
      if (is("upper_leg_length"))
        return EuclideanDefinition{l("trochanterion"), l("lateral_femoral_epicondyle")};
      if (is("shoulder_neck_length")) return EuclideanDefinition{l("trapezius"), l("acromion")};
      if (is("upper_arm_length")) return EuclideanDefinition{l("acromion"), l("radiale")};
      if (is("lower_arm_length")) return EuclideanDefinition{l("radiale"), l("stylion")};
      if (is("knee_circumference"))
        return ring({l("midpatella"), l("lateral_femoral_epicondyle"), l("popliteal"),
                     l("medial_femoral_epicondyle")});
      if (is("arm_circumference"))
        return ring(
            {l("arm_mid_front"), l("arm_mid_lateral"), l("arm_mid_back"), l("arm_mid_medial")});
    }
    const Vector3d up = Vector3d::UnitY();
    if (name == "body_mass") return MassDefinition{hm08BodyDensity};
    if (name == "stature") return HeightDefinition{lm("top_of_head"), -1};
    if (name == "crotch_height") return HeightDefinition{lm("crotch"), -1};
    if (name == "upper_body_length") return EuclideanDefinition{lm("cervicale"), lm("crotch")};
    if (name == "head_neck_length") return EuclideanDefinition{lm("top_of_head"), lm("cervicale")};
    if (name == "arm_length") return EuclideanDefinition{lm("acromion_right"), lm("stylion_right")};
    if (name == "biacromial_breadth")
      return EuclideanDefinition{lm("acromion_left"), lm("acromion_right")};
    if (name == "head_circumference") {
      // The plane through the point above the brows and the back of the head (opisthocranion).
      const Vector3d along = at("opisthocranion") - at("glabella_above");
      return slice("glabella_above", sagittalNormal(along), "head");
    }
    if (name == "neck_circumference") {
      // Perpendicular to the neck's long axis, taken as the mean of the normals of the neck's
      // base (suprasternale-cervicale) and top (throat-inion) planes: the neck leans forward, so
      // the plane rises from the Adam's apple towards the back.
      const Vector3d base = sagittalNormal(at("suprasternale") - at("cervicale"));
      const Vector3d top = sagittalNormal(at("throat") - at("inion"));
      return slice("infrathyroid", (base + top).normalized(), "neck");
    }
    if (name == "chest_circumference") return slice("thelion_right", up, "torso");
    if (name == "waist_circumference") return slice("omphalion", up, "torso");
    if (name == "buttock_circumference") return slice("buttock_point_right", up, "torso");
    if (name == "calf_circumference") return slice("calf_point_right", up, "lower_leg_right");
    if (name == "thigh_circumference")
      return limbSlice("gluteal_furrow_right", "lateral_femoral_epicondyle_right",
                       "trochanterion_right", "thigh_right");
    if (name == "biceps_circumference")
      return limbSlice("arm_mid_front_right", "radiale_right", "acromion_right", "upper_arm_right");
    if (name == "wrist_circumference")
      return limbSlice("stylion_right", "radiale_right", "stylion_right", "arm_right");
    throw std::logic_error("no hm08 definition for the body measurement '" + name + "'");
  }

private:
  int lm(const std::string& name) const { return set_.landmarks.at(name); }
  Vector3d at(const std::string& name) const { return base_.body.vertices.row(lm(name)); }

  int part(const std::string& name) const {
    for (std::size_t i = 0; i < set_.parts.size(); ++i)
      if (set_.parts[i].name == name) return static_cast<int>(i);
    throw std::logic_error("no hm08 part '" + name + "'");
  }

  // The normal of the plane that contains `along` and the left-right axis, pointing up.
  static Vector3d sagittalNormal(const Vector3d& along) {
    Vector3d n = Vector3d::UnitX().cross(along).normalized();
    return n.y() < 0 ? -n : n;
  }

  CircumferenceDefinition slice(const std::string& point, const Vector3d& normal,
                                const std::string& partName) const {
    CircumferenceDefinition d;
    d.point = lm(point);
    d.normal = normal;
    d.part = part(partName);
    return d;
  }

  CircumferenceDefinition limbSlice(const std::string& point, const std::string& axisFrom,
                                    const std::string& axisTo, const std::string& partName) const {
    CircumferenceDefinition d = slice(point, (at(axisTo) - at(axisFrom)).normalized(), partName);
    d.normalAxis = std::array<int, 2>{lm(axisFrom), lm(axisTo)};
    return d;
  }

  static CompositeDefinition ring(const std::array<int, 4>& p) {
    CompositeDefinition d;
    for (int k = 0; k < 4; ++k)
      d.paths.push_back({p[k], p[(k + 1) % 4]});
    return d;
  }

  const BaseMesh& base_;
  const MeasurementSet& set_;
};

} // namespace

MeasurementSet hm08MeasurementSet(const BaseMesh& base) {
  MeasurementSet set;
  set.up = Vector3d::UnitY();
  set.front = Vector3d::UnitZ();
  set.landmarks = hm08Landmarks();
  set.parts = hm08Parts(base, set.landmarks);
  const Definer define(base, set);
  for (const BodyMeasurementInfo& info : bodyMeasurementCatalogue()) {
    MeasurementDefinition d;
    d.name = info.name;
    d.label = info.label;
    d.group = info.group;
    d.ansurColumn = info.ansurColumn;
    d.shape = define(info.name);
    if (d.kind() != info.kind)
      throw std::logic_error("hm08 definition of '" + info.name + "' has the wrong kind");
    set.measurements.push_back(std::move(d));
  }
  return set;
}

} // namespace mensura::makehuman
