#include "core/population/makehuman/Hm08Parts.h"

#include "core/common/InputError.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <functional>
#include <set>
#include <stdexcept>
#include <tuple>

namespace mensura::makehuman {
namespace {

using Eigen::Vector3d;

// Triangle centroids and edge adjacency of one mesh, for growing connected regions.
class TriangleRegions {
public:
  explicit TriangleRegions(const TriangleMesh& mesh) {
    const int n = mesh.faceCount();
    centroids_.resize(n);
    neighbours_.resize(n);
    std::vector<std::tuple<int, int, int>> edges; // (lo, hi, triangle)
    edges.reserve(3 * n);
    for (int t = 0; t < n; ++t) {
      centroids_[t] = Vector3d::Zero();
      for (int k = 0; k < 3; ++k) {
        const int a = mesh.faces(t, k), b = mesh.faces(t, (k + 1) % 3);
        centroids_[t] += mesh.vertices.row(a).transpose() / 3.0;
        edges.emplace_back(std::min(a, b), std::max(a, b), t);
      }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
      const auto [a0, b0, t0] = edges[i];
      const auto [a1, b1, t1] = edges[i + 1];
      if (a0 == a1 && b0 == b1) {
        neighbours_[t0].push_back(t1);
        neighbours_[t1].push_back(t0);
      }
    }
  }

  int count() const { return static_cast<int>(centroids_.size()); }
  const Vector3d& centroid(int t) const { return centroids_[t]; }

  int nearest(const Vector3d& p) const {
    int best = 0;
    for (int t = 1; t < count(); ++t)
      if ((centroids_[t] - p).squaredNorm() < (centroids_[best] - p).squaredNorm()) best = t;
    return best;
  }

  // The connected set of allowed triangles that contains the triangle nearest `seedPoint`.
  std::set<int> grow(const Vector3d& seedPoint, const std::function<bool(int)>& allowed) const {
    const int seed = nearest(seedPoint);
    if (!allowed(seed)) throw std::logic_error("hm08 part cut: the seed triangle is excluded");
    std::set<int> region{seed};
    std::vector<int> stack{seed};
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int u : neighbours_[t])
        if (!region.count(u) && allowed(u)) {
          region.insert(u);
          stack.push_back(u);
        }
    }
    return region;
  }

private:
  std::vector<Vector3d> centroids_;
  std::vector<std::vector<int>> neighbours_;
};

struct Plane {
  Vector3d point, normal;
  bool beyond(const Vector3d& p) const { return (p - point).dot(normal) > 0.0; }
};

// The plane through a and b that contains the direction `along`, its normal towards `towards`.
Plane planeThrough(const Vector3d& a, const Vector3d& b, const Vector3d& along,
                   const Vector3d& towards) {
  Vector3d n = along.cross(b - a).normalized();
  if (n.dot(towards) < 0) n = -n;
  return {a, n};
}

std::set<int> minus(std::set<int> a, const std::set<int>& b) {
  for (int t : b)
    a.erase(t);
  return a;
}

BodyPart toPart(const std::string& name, const std::set<int>& faces) {
  return {name, std::vector<int>(faces.begin(), faces.end())};
}

} // namespace

std::vector<BodyPart> hm08Parts(const BaseMesh& base, const std::map<std::string, int>& landmarks) {
  const TriangleRegions regions(base.body);
  const Vertices& V = base.body.vertices;
  const auto joint = [&](const std::string& name) -> Vector3d {
    const auto it = base.joints.find(name);
    if (it == base.joints.end())
      throw InputError("base.obj", "has no joint marker 'joint-" + name + "' to cut parts at");
    return it->second;
  };
  const auto landmark = [&](const std::string& name) -> Vector3d {
    return V.row(landmarks.at(name)).transpose();
  };
  const auto c = [&](int t) -> const Vector3d& { return regions.centroid(t); };
  const Vector3d up = Vector3d::UnitY(), front = Vector3d::UnitZ(), lateralAxis = Vector3d::UnitX();

  std::vector<BodyPart> parts;
  std::vector<BodyPart> limbs, unions;
  std::set<int> claimed;
  struct Side {
    std::string name, jointPrefix;
    double sign; // of x on this side
  };
  for (const Side& s : {Side{"right", "r-", -1.0}, Side{"left", "l-", 1.0}}) {
    const std::string& side = s.name;
    const double sign = s.sign;
    const auto j = [&](const std::string& name) { return joint(s.jointPrefix + name); };
    const auto onSide = [&](int t) { return c(t).x() * sign > 0.0; };
    const Vector3d shoulder = j("shoulder"), elbow = j("elbow"), wrist = j("hand");
    const Vector3d hip = j("upper-leg"), knee = j("knee"), ankle = j("ankle");
    const Vector3d upperArm = (elbow - shoulder).normalized(),
                   forearm = (wrist - elbow).normalized();
    const Vector3d thighAxis = (knee - hip).normalized(), shank = (ankle - knee).normalized();

    const Plane wristCut{wrist, forearm};
    const Plane elbowCut{elbow, (upperArm + forearm).normalized()};
    const Plane armscye = planeThrough(landmark("axilla_" + side), landmark("acromion_" + side),
                                       front, sign * lateralAxis);
    const Plane ankleCut{ankle, shank};
    const Plane kneeCut{knee, (thighAxis + shank).normalized()};
    const Plane crotchCut{landmark("crotch"), thighAxis};

    const std::set<int> hand =
        regions.grow(j("finger-3-4"), [&](int t) { return onSide(t) && wristCut.beyond(c(t)); });
    const std::set<int> fore =
        minus(regions.grow(wrist, [&](int t) { return onSide(t) && elbowCut.beyond(c(t)); }), hand);
    // Beyond the armscye plane alone would also take the flank below the armpit: keep to
    // within 100 mm of the upper arm's bone line.
    const auto nearUpperArm = [&](int t) {
      const Vector3d r = c(t) - shoulder;
      return (r - r.dot(upperArm) * upperArm).norm() < 100.0;
    };
    const std::set<int> upper =
        minus(minus(regions.grow(elbow,
                                 [&](int t) {
                                   return onSide(t) && armscye.beyond(c(t)) && nearUpperArm(t);
                                 }),
                    hand),
              fore);
    const std::set<int> foot =
        regions.grow(j("toe-3-4"), [&](int t) { return onSide(t) && ankleCut.beyond(c(t)); });
    const std::set<int> lower =
        minus(regions.grow(ankle, [&](int t) { return onSide(t) && kneeCut.beyond(c(t)); }), foot);
    const std::set<int> thigh =
        minus(minus(regions.grow(knee, [&](int t) { return onSide(t) && crotchCut.beyond(c(t)); }),
                    lower),
              foot);

    const std::pair<const char*, const std::set<int>*> segments[] = {
        {"upper_arm_", &upper}, {"forearm_", &fore},    {"hand_", &hand},
        {"thigh_", &thigh},     {"lower_leg_", &lower}, {"foot_", &foot}};
    for (const auto& segment : segments) {
      limbs.push_back(toPart(segment.first + side, *segment.second));
      claimed.insert(segment.second->begin(), segment.second->end());
    }
    std::set<int> arm = upper, leg = thigh;
    arm.insert(fore.begin(), fore.end());
    arm.insert(hand.begin(), hand.end());
    leg.insert(lower.begin(), lower.end());
    leg.insert(foot.begin(), foot.end());
    unions.push_back(toPart("arm_" + side, arm));
    unions.push_back(toPart("leg_" + side, leg));
  }

  const Plane headCut = planeThrough(landmark("throat"), landmark("inion"), lateralAxis, up);
  const Plane neckCut =
      planeThrough(landmark("suprasternale"), landmark("cervicale"), lateralAxis, up);
  const std::set<int> head =
      regions.grow(landmark("top_of_head"), [&](int t) { return headCut.beyond(c(t)); });
  const std::set<int> neck = regions.grow(landmark("infrathyroid"), [&](int t) {
    return neckCut.beyond(c(t)) && !head.count(t) && !claimed.count(t);
  });
  claimed.insert(head.begin(), head.end());
  claimed.insert(neck.begin(), neck.end());
  std::set<int> torso;
  for (int t = 0; t < regions.count(); ++t)
    if (!claimed.count(t)) torso.insert(t);

  parts.push_back(toPart("head", head));
  parts.push_back(toPart("neck", neck));
  parts.push_back(toPart("torso", torso));
  parts.insert(parts.end(), limbs.begin(), limbs.end());
  parts.insert(parts.end(), unions.begin(), unions.end());
  return parts;
}

} // namespace mensura::makehuman
