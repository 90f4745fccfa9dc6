#include "render/BodyScene.h"

#include "render/SurfaceDifference.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mensura::render {

namespace {
vtkSmartPointer<vtkActor> lineActor(double width, double opacity) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->SetRenderLinesAsTubes(true);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  actor->VisibilityOff();
  return actor;
}

void setLines(vtkActor& actor, vtkSmartPointer<vtkPolyData> lines, bool visible) {
  vtkPolyDataMapper::SafeDownCast(actor.GetMapper())->SetInputData(lines);
  actor.SetVisibility(visible && lines->GetNumberOfCells() > 0);
}
} // namespace

BodyScene::BodyScene()
    : renderer_(vtkSmartPointer<vtkRenderer>::New()),
      overlayRenderer_(vtkSmartPointer<vtkRenderer>::New()),
      body_(vtkSmartPointer<vtkPolyData>::New()),
      bodyMapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      bodyActor_(vtkSmartPointer<vtkActor>::New()),
      scalarBar_(vtkSmartPointer<vtkScalarBarActor>::New()),
      scalarTitle_(vtkSmartPointer<vtkTextActor>::New()), overlayActor_(lineActor(3.0, 1.0)),
      overlayXrayActor_(lineActor(2.0, 0.3)), highlightActor_(lineActor(7.0, 1.0)),
      highlightXrayActor_(lineActor(5.0, 0.55)) {
  renderer_->SetLayer(0);
  setBackground({0.74, 0.77, 0.81}, {0.95, 0.96, 0.97});
  vtkNew<vtkLightKit> lights;
  lights->AddLightsToRenderer(renderer_);

  // The x-ray layer draws over the body (its depth is cleared) with the same camera.
  overlayRenderer_->SetLayer(1);
  overlayRenderer_->InteractiveOff();
  overlayRenderer_->SetActiveCamera(renderer_->GetActiveCamera());

  body_->SetPoints(vtkSmartPointer<vtkPoints>::New());
  body_->SetPolys(vtkSmartPointer<vtkCellArray>::New());
  bodyMapper_->SetInputData(body_);
  bodyMapper_->ScalarVisibilityOff();
  bodyActor_->SetMapper(bodyMapper_);
  vtkProperty* p = bodyActor_->GetProperty();
  p->SetColor(bodyColour[0] / 255.0, bodyColour[1] / 255.0, bodyColour[2] / 255.0);
  p->SetInterpolationToPhong();
  p->SetAmbient(0.08);
  p->SetDiffuse(0.9);
  p->SetSpecular(0.12);
  p->SetSpecularPower(20);
  renderer_->AddActor(bodyActor_);

  renderer_->AddActor(overlayActor_);
  renderer_->AddActor(highlightActor_);
  overlayRenderer_->AddActor(overlayXrayActor_);
  overlayRenderer_->AddActor(highlightXrayActor_);

  scalarBar_->SetOrientationToVertical();
  scalarBar_->SetNumberOfLabels(5);
  scalarBar_->SetWidth(0.18);
  scalarBar_->SetHeight(0.78);
  scalarBar_->SetBarRatio(0.22);
  scalarBar_->SetTextPad(4);
  scalarBar_->SetVerticalTitleSeparation(6);
  scalarBar_->UnconstrainedFontSizeOn();
  for (vtkTextProperty* t :
       {scalarBar_->GetTitleTextProperty(), scalarBar_->GetLabelTextProperty()}) {
    t->SetColor(0.12, 0.12, 0.14);
    t->ShadowOff();
    t->BoldOff();
    t->ItalicOff();
    t->SetFontSize(12);
  }
  scalarBar_->SetTitle("");
  scalarBar_->SetPosition(0.80, 0.08);
  // The title is a text of its own, right-aligned above the bar: the bar's own title is centred
  // on it and runs off the window's edge.
  vtkTextProperty* title = scalarTitle_->GetTextProperty();
  title->SetColor(0.12, 0.12, 0.14);
  title->SetFontSize(13);
  title->SetJustificationToRight();
  title->SetVerticalJustificationToTop();
  scalarTitle_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  scalarTitle_->SetPosition(0.975, 0.975);
  scalarTitle_->VisibilityOff();
  overlayRenderer_->AddActor2D(scalarTitle_);
  scalarBar_->VisibilityOff();
  overlayRenderer_->AddActor2D(scalarBar_);
}

BodyScene::~BodyScene() = default;

void BodyScene::attachTo(vtkRenderWindow& window) {
  window.SetNumberOfLayers(2);
  window.AddRenderer(renderer_);
  window.AddRenderer(overlayRenderer_);
}

void BodyScene::detachFrom(vtkRenderWindow& window) {
  renderer_->ReleaseGraphicsResources(&window);
  overlayRenderer_->ReleaseGraphicsResources(&window);
  window.RemoveRenderer(renderer_);
  window.RemoveRenderer(overlayRenderer_);
}

vtkRenderer* BodyScene::renderer() const {
  return renderer_;
}

void BodyScene::checkFinite(const Vertices& vertices) const {
  for (Eigen::Index i = 0; i < vertices.rows(); ++i)
    if (!vertices.row(i).allFinite())
      throw std::invalid_argument("vertex " + std::to_string(i) + " has a non-finite coordinate");
}

void BodyScene::setMesh(const Vertices& vertices, const Faces& faces) {
  checkFinite(vertices);
  Vertices normals = vertexNormals(vertices, faces); // throws for an index out of range
  vertices_ = vertices;
  faces_ = faces;
  normals_ = std::move(normals);

  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(faces.rows(), 3 * faces.rows());
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const vtkIdType ids[3] = {faces(f, 0), faces(f, 1), faces(f, 2)};
    polys->InsertNextCell(3, ids);
  }
  body_->SetPolys(polys);
  colourValues_.reset();
  clearColourMap();
  overlays_.clear();
  highlight_ = -1;
  updateGeometry();
  updateOverlays();
}

void BodyScene::setVertices(const Vertices& vertices) {
  if (vertices.rows() != vertices_.rows())
    throw std::invalid_argument("the shape has " + std::to_string(vertices.rows()) +
                                " vertices, the body " + std::to_string(vertices_.rows()));
  checkFinite(vertices);
  vertices_ = vertices;
  normals_ = vertexNormals(vertices_, faces_);
  updateGeometry();
  updateOverlays();
}

void BodyScene::updateGeometry() {
  const auto n = static_cast<vtkIdType>(vertices_.rows());
  vtkNew<vtkFloatArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      coordinates->SetTypedComponent(i, k, static_cast<float>(vertices_(i, k)));
      normals->SetTypedComponent(i, k, static_cast<float>(normals_(i, k)));
    }
  }
  body_->GetPoints()->SetData(coordinates);
  body_->GetPointData()->SetNormals(normals);
  body_->Modified();
}

Eigen::AlignedBox3d BodyScene::bounds() const {
  Eigen::AlignedBox3d box;
  for (Eigen::Index i = 0; i < vertices_.rows(); ++i)
    box.extend(vertices_.row(i).transpose());
  return box;
}

void BodyScene::setAxes(const Eigen::Vector3d& up, const Eigen::Vector3d& front) {
  up_ = up.normalized();
  front_ = front.normalized();
  updateOverlays();
}

double BodyScene::setColourMap(const Eigen::VectorXd& valuesMm, const std::string& title,
                               LengthUnit unit, double rangeMm) {
  if (valuesMm.size() != vertices_.rows())
    throw std::invalid_argument("the colour map has " + std::to_string(valuesMm.size()) +
                                " values for " + std::to_string(vertices_.rows()) + " vertices");
  Eigen::VectorXd values = valuesMm;
  nonFinite_ = markNonFinite(values);
  const double scale = 1.0 / millimetresPer(unit);
  colourRange_ = rangeMm > 0 && std::isfinite(rangeMm)
                     ? rangeMm
                     : niceNumberAbove(symmetricRange(values, 0.5) * scale) / scale;

  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("map");
  scalars->SetNumberOfTuples(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i)
    scalars->SetValue(i, static_cast<float>(values[i] * scale));
  body_->GetPointData()->SetScalars(scalars);

  const vtkSmartPointer<vtkLookupTable> lut = divergingLookupTable(colourRange_ * scale);
  bodyMapper_->SetLookupTable(lut);
  bodyMapper_->SetScalarRange(-colourRange_ * scale, colourRange_ * scale);
  bodyMapper_->SetScalarModeToUsePointData();
  bodyMapper_->SetColorModeToMapScalars();
  bodyMapper_->InterpolateScalarsBeforeMappingOn();
  bodyMapper_->ScalarVisibilityOn();
  bodyActor_->GetProperty()->SetSpecular(0.05);

  scalarBar_->SetLookupTable(lut);
  scalarTitle_->SetInput((title + " (" + symbol(unit) + ")").c_str());
  scalarTitle_->VisibilityOn();
  // Enough decimals to print the labels (0, +-range/2, +-range) exactly.
  int decimals = 0;
  const double half = 0.5 * colourRange_ * scale;
  while (decimals < 4 && std::abs(half * std::pow(10.0, decimals) -
                                  std::round(half * std::pow(10.0, decimals))) > 1e-6)
    ++decimals;
  const std::string format = "%+." + std::to_string(decimals) + "f";
  scalarBar_->SetLabelFormat(format.c_str());
  scalarBar_->VisibilityOn();
  colourValues_ = std::move(values);
  return colourRange_;
}

void BodyScene::clearColourMap() {
  colourValues_.reset();
  nonFinite_ = 0;
  body_->GetPointData()->SetScalars(nullptr);
  bodyMapper_->ScalarVisibilityOff();
  bodyActor_->GetProperty()->SetSpecular(0.12);
  scalarBar_->VisibilityOff();
  scalarTitle_->VisibilityOff();
}

std::vector<Rgb> BodyScene::vertexColours() const {
  std::vector<Rgb> colours(static_cast<std::size_t>(vertices_.rows()), bodyColour);
  if (colourValues_)
    for (Eigen::Index i = 0; i < colourValues_->size(); ++i)
      colours[static_cast<std::size_t>(i)] = divergingColour((*colourValues_)[i], colourRange_);
  return colours;
}

void BodyScene::setOverlays(std::vector<MeasurementOverlay> overlays) {
  overlays_ = std::move(overlays);
  updateOverlays();
}

void BodyScene::setOverlaysVisible(bool visible) {
  overlaysVisible_ = visible;
  updateOverlays();
}

void BodyScene::setHighlight(int measurement) {
  highlight_ = measurement;
  updateOverlays();
}

void BodyScene::updateOverlays() {
  const Eigen::AlignedBox3d box = bounds();
  const double lift = box.isEmpty() ? 1.0 : 0.002 * box.diagonal().norm();
  pieces_ = overlayPieces(overlays_, vertices_, normals_, up_, front_, lift);
  const vtkSmartPointer<vtkPolyData> all = overlayPolyData(pieces_);
  setLines(*overlayActor_, all, overlaysVisible_);
  setLines(*overlayXrayActor_, all, overlaysVisible_);
  const vtkSmartPointer<vtkPolyData> one =
      highlight_ >= 0 ? overlayPolyData(pieces_, highlight_) : vtkSmartPointer<vtkPolyData>::New();
  setLines(*highlightActor_, one, true);
  setLines(*highlightXrayActor_, one, true);
}

std::optional<int> BodyScene::pickMeasurement(double x, double y, double tolerance) const {
  if (!renderer_->GetRenderWindow()) return std::nullopt;
  const auto toDisplay = [&](const Eigen::Vector3d& p) {
    renderer_->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    renderer_->WorldToDisplay();
    double d[3];
    renderer_->GetDisplayPoint(d);
    return Eigen::Vector2d(d[0], d[1]);
  };
  const Eigen::Vector2d click(x, y);
  std::optional<int> best;
  double bestDistance = tolerance;
  for (const OverlayPiece& piece : pieces_) {
    if (!overlaysVisible_ && piece.measurement != highlight_) continue;
    const Eigen::Vector2d a = toDisplay(piece.from), b = toDisplay(piece.to);
    const Eigen::Vector2d ab = b - a;
    const double t =
        ab.squaredNorm() > 0 ? std::clamp((click - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double distance = (a + t * ab - click).norm();
    if (distance <= bestDistance) {
      bestDistance = distance;
      best = piece.measurement;
    }
  }
  return best;
}

Eigen::AlignedBox3d BodyScene::framingBox() const {
  Eigen::AlignedBox3d box = bounds();
  for (const OverlayPiece& p : pieces_) {
    if (!overlaysVisible_ && p.measurement != highlight_) continue;
    box.extend(p.from);
    box.extend(p.to);
  }
  return box;
}

double BodyScene::framingShare(double aspect) const {
  const Eigen::AlignedBox3d box = framingBox();
  if (box.isEmpty()) return 0.0;
  vtkCamera& camera = *renderer_->GetActiveCamera();
  aspect = aspect > 0 && std::isfinite(aspect) ? aspect : 1.0;
  vtkMatrix4x4* m = camera.GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  // Normalised device coordinates: [-1, 1] on both axes; the scalar bar takes the right part.
  const double barShare = hasColourMap() ? 0.2 : 0.0;
  double share = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d c = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
    double p[4] = {c.x(), c.y(), c.z(), 1.0}, q[4];
    m->MultiplyPoint(p, q);
    if (!(q[3] > 0.0)) return std::numeric_limits<double>::infinity(); // behind the camera
    const double x = q[0] / q[3], y = q[1] / q[3];
    // Centred on the part beside the bar: x in [-1, 1 - 2 barShare].
    const double left = -1.0, right = 1.0 - 2.0 * barShare;
    const double xShare = 2.0 * std::abs(x - 0.5 * (left + right)) / (right - left);
    share = std::max({share, xShare, std::abs(y)});
  }
  return share;
}

void BodyScene::frame(double aspect) {
  const Eigen::AlignedBox3d box = framingBox();
  if (box.isEmpty()) return;
  vtkCamera& camera = *renderer_->GetActiveCamera();
  double position[3], focal[3], up[3];
  camera.GetPosition(position);
  camera.GetFocalPoint(focal);
  camera.GetViewUp(up);
  const Eigen::Vector3d towards =
      Eigen::Vector3d(position[0] - focal[0], position[1] - focal[1], position[2] - focal[2]);
  if (!(towards.norm() > 0)) return;
  const double barShare = hasColourMap() ? 0.2 : 0.0;
  aimCamera(camera, box, {towards.normalized(), Eigen::Vector3d(up[0], up[1], up[2])},
            aspect * (1.0 - barShare));
  camera.SetWindowCenter(barShare, 0.0);
  renderer_->ResetCameraClippingRange();
}

void BodyScene::setView(View view, double aspect, const std::optional<Eigen::AlignedBox3d>& frame) {
  Eigen::AlignedBox3d box = framingBox();
  if (frame) {
    box = *frame;
    box.extend(framingBox()); // the common box, with this scene's overlays
  }
  if (box.isEmpty()) return;
  vtkCamera& camera = *renderer_->GetActiveCamera();
  // With a scalar bar on the right, the body is framed in the rest of the viewport.
  const double barShare = hasColourMap() ? 0.2 : 0.0;
  aimCamera(camera, box, viewDirection(view, up_, front_), aspect * (1.0 - barShare));
  camera.SetWindowCenter(barShare, 0.0);
  renderer_->ResetCameraClippingRange();
}

void BodyScene::setBackground(const Eigen::Vector3d& bottom, const Eigen::Vector3d& top) {
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(bottom.x(), bottom.y(), bottom.z());
  renderer_->SetBackground2(top.x(), top.y(), top.z());
}

} // namespace mensura::render
