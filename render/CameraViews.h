#pragma once
// The standard views of a body, from the measurement set's up and front axes (whatever axis
// convention the training set uses): front, the body's right side, back and top.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

class vtkCamera;

namespace mensura::render {

enum class View { Front, Side, Back, Top };

const char* toString(View view); // "front", "side", "back", "top"
std::optional<View> viewFromString(const std::string& text);

// Unit vector from the body towards the camera, and the camera's up vector, for a view.
// up, front: in, unit and orthogonal (the MeasurementSet's axes).
struct ViewDirection {
  Eigen::Vector3d towardsCamera;
  Eigen::Vector3d viewUp;
};
ViewDirection viewDirection(View view, const Eigen::Vector3d& up, const Eigen::Vector3d& front);

// Points `camera` at `box` from the view's direction and sets the distance so that the box fills
// a viewport of aspect width/height with `margin` (a fraction) to spare on the tighter side.
void aimCamera(vtkCamera& camera, const Eigen::AlignedBox3d& box, const ViewDirection& direction,
               double aspect, double margin = 0.05);

} // namespace mensura::render
