#include "render/CameraViews.h"

#include <vtkCamera.h>

#include <algorithm>
#include <cmath>

namespace mensura::render {

const char* toString(View view) {
  switch (view) {
  case View::Front:
    return "front";
  case View::Side:
    return "side";
  case View::Back:
    return "back";
  case View::Top:
    return "top";
  }
  return "front";
}

std::optional<View> viewFromString(const std::string& text) {
  for (const View v : {View::Front, View::Side, View::Back, View::Top})
    if (text == toString(v)) return v;
  return std::nullopt;
}

ViewDirection viewDirection(View view, const Eigen::Vector3d& up, const Eigen::Vector3d& front) {
  switch (view) {
  case View::Front:
    return {front, up};
  case View::Back:
    return {-front, up};
  case View::Side: // the body's right side, so that the profile faces right in the picture
    return {front.cross(up).normalized(), up};
  case View::Top: // looking down, the front at the top of the picture
    return {up, front};
  }
  return {front, up};
}

void aimCamera(vtkCamera& camera, const Eigen::AlignedBox3d& box, const ViewDirection& direction,
               double aspect, double margin) {
  const Eigen::Vector3d centre = box.center();
  const Eigen::Vector3d back = direction.towardsCamera.normalized();
  const Eigen::Vector3d up = (direction.viewUp - direction.viewUp.dot(back) * back).normalized();
  const Eigen::Vector3d right = up.cross(back);

  double halfWidth = 0, halfHeight = 0, nearest = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d d =
        box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)) - centre;
    halfWidth = std::max(halfWidth, std::abs(d.dot(right)));
    halfHeight = std::max(halfHeight, std::abs(d.dot(up)));
    nearest = std::max(nearest, d.dot(back));
  }
  constexpr double viewAngle = 30.0; // degrees, VTK's default
  const double tanHalf = std::tan(viewAngle * 0.5 * M_PI / 180.0);
  aspect = aspect > 0 && std::isfinite(aspect) ? aspect : 1.0;
  const double fit = std::max({halfHeight / tanHalf, halfWidth / (tanHalf * aspect), 1e-6});
  const double distance = nearest + fit * (1.0 + margin);

  const Eigen::Vector3d position = centre + distance * back;
  camera.SetViewAngle(viewAngle);
  camera.SetFocalPoint(centre.x(), centre.y(), centre.z());
  camera.SetPosition(position.x(), position.y(), position.z());
  camera.SetViewUp(up.x(), up.y(), up.z());
}

} // namespace mensura::render
