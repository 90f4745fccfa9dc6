#include "render/MeasurementOverlay.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace mensura::render {

namespace {
Eigen::Vector3d liftedPosition(const SurfacePoint& p, const Vertices& vertices,
                               const Vertices& normals, double lift) {
  Eigen::Vector3d n =
      (1.0 - p.t) * normals.row(p.a).transpose() + p.t * normals.row(p.b).transpose();
  if (n.norm() > 0) n.normalize();
  return p.position(vertices) + lift * n;
}

bool valid(const SurfacePoint& p, Eigen::Index n) {
  return p.a >= 0 && p.b >= 0 && p.a < n && p.b < n;
}
} // namespace

std::vector<OverlayPiece> overlayPieces(const std::vector<MeasurementOverlay>& overlays,
                                        const Vertices& vertices, const Vertices& normals,
                                        const Eigen::Vector3d& up, const Eigen::Vector3d& front,
                                        double lift, const ErrorScale& scale) {
  std::vector<OverlayPiece> pieces;
  if (vertices.rows() == 0) return pieces;
  // Heights stand in front of the body and beside its right side, one rod beside the other,
  // so that they are clear of the body in both the front and the side view.
  const Eigen::Vector3d right = front.cross(up).normalized();
  const double frontPlane = (vertices * front).maxCoeff() + 4.0 * lift;
  double rightPlane = (vertices * right).maxCoeff() + 4.0 * lift;
  const double rodSpacing = 8.0 * lift;

  for (const MeasurementOverlay& o : overlays) {
    const Rgb colour = o.errorMm ? errorColour(*o.errorMm, scale) : neutralOverlayColour;
    const auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      pieces.push_back({a, b, o.measurement, colour});
    };
    for (const Segment& s : o.linearisation.segments) {
      if (!valid(s.from, vertices.rows()) || !valid(s.to, vertices.rows())) continue;
      if (const auto& axis = o.linearisation.axis) {
        const Eigen::Vector3d u = axis->normalized();
        const bool fromIsTop = u.dot(s.from.position(vertices)) >= u.dot(s.to.position(vertices));
        const SurfacePoint& landmark = fromIsTop ? s.from : s.to;
        const Eigen::Vector3d top = landmark.position(vertices);
        const Eigen::Vector3d bottom = (fromIsTop ? s.to : s.from).position(vertices);
        const Eigen::Vector3d rodTop =
            top + (frontPlane - front.dot(top)) * front + (rightPlane - right.dot(top)) * right;
        const Eigen::Vector3d rodBottom = rodTop - u.dot(top - bottom) * u;
        add(rodTop, rodBottom);
        add(liftedPosition(landmark, vertices, normals, lift), rodTop);
        rightPlane += rodSpacing;
      } else {
        add(liftedPosition(s.from, vertices, normals, lift),
            liftedPosition(s.to, vertices, normals, lift));
      }
    }
  }
  return pieces;
}

vtkSmartPointer<vtkPolyData> overlayPolyData(const std::vector<OverlayPiece>& pieces, int only) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("colour");
  colours->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> ids;
  ids->SetName("measurement");
  for (const OverlayPiece& p : pieces) {
    if (only >= 0 && p.measurement != only) continue;
    const vtkIdType a = points->InsertNextPoint(p.from.data());
    const vtkIdType b = points->InsertNextPoint(p.to.data());
    const vtkIdType line[2] = {a, b};
    lines->InsertNextCell(2, line);
    colours->InsertNextTypedTuple(p.colour.data());
    ids->InsertNextValue(p.measurement);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetCellData()->SetScalars(colours);
  poly->GetCellData()->AddArray(ids);
  return poly;
}

} // namespace mensura::render
