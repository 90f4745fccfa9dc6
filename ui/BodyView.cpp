#include "ui/BodyView.h"

#include "core/common/InputError.h"
#include "core/io/MeshFile.h"
#include "render/SurfaceDifference.h"
#include "ui/Viewport.h"

#include <QFileInfo>

namespace mensura::ui {

const char* toString(ColourMap map) {
  switch (map) {
  case ColourMap::None:
    return "none";
  case ColourMap::DistanceToMean:
    return "mean";
  case ColourMap::DistanceToReference:
    return "reference";
  case ColourMap::Stage2Displacement:
    return "displacement";
  }
  return "none";
}

std::optional<ColourMap> colourMapFromString(const QString& text) {
  for (const ColourMap m : {ColourMap::None, ColourMap::DistanceToMean,
                            ColourMap::DistanceToReference, ColourMap::Stage2Displacement})
    if (text == toString(m)) return m;
  return std::nullopt;
}

Vertices meanShape(const Model& model) {
  Vertices v(model.vertexCount(), 3);
  asShapeVector(v) = model.shapeSpace.mean;
  return v;
}

BodyView::BodyView(DesignSession& session, Viewport& viewport, QObject* parent)
    : QObject(parent), session_(session), viewport_(viewport) {
  connect(&session_, &DesignSession::modelChanged, this, &BodyView::onModelChanged);
  connect(&session_, &DesignSession::shapeChanged, this,
          [this](quint64 id, Stage, bool) { onShapeChanged(id); });
  connect(&session_, &DesignSession::resultChanged, this, &BodyView::onResultChanged);
  // Nothing more is coming: finish the frame of the body shown.
  connect(&session_, &DesignSession::busyChanged, this, [this](bool busy) {
    if (!busy) viewport_.setDraft(false);
  });
  connect(&session_, &DesignSession::unitChanged, this, [this] {
    updateColourMap(false);
    viewport_.refresh();
  });
}

void BodyView::onModelChanged() {
  const Model& m = session_.model();
  viewport_.scene().setMesh(meanShape(m), m.faces);
  viewport_.scene().setAxes(m.measurementSet.up, m.measurementSet.front);
  if (reference_ && reference_->rows() != m.vertexCount()) {
    reference_.reset();
    if (colourMap_ == ColourMap::DistanceToReference) setColourMap(ColourMap::None);
  }
  highlight_ = -1;
  shownJob_ = session_.latestRequest();
  viewport_.resetView();
}

void BodyView::onShapeChanged(quint64 id) {
  if (const auto shape = session_.shape()) {
    try {
      viewport_.scene().setVertices(*shape);
    } catch (const std::exception& e) {
      emit failed(tr("Prediction failed"), tr("The predicted body cannot be drawn: %1").arg(e.what()));
      return;
    }
  }
  shownJob_ = std::max(shownJob_, id);
  updateColourMap(false);
  viewport_.keepFramed(); // a tall or wide body stays in view
  viewport_.setDraft(!session_.isFinal()); // drawn fast until the body is final
  viewport_.refresh();
}

void BodyView::onResultChanged() {
  onShapeChanged(session_.result()->id);
  updateColourMap(true);
  const bool firstOverlays = viewport_.scene().overlays().empty();
  updateOverlays();
  if (firstOverlays) viewport_.reframe(); // the height rods beside the body
  viewport_.keepFramed();
  viewport_.refresh();
}

void BodyView::setColourMap(ColourMap map) {
  if (map == ColourMap::DistanceToReference && !reference_) {
    emit failed(tr("No reference"), tr("Pin a body as the reference or load a reference mesh first."));
    map = colourMap_ == ColourMap::DistanceToReference ? ColourMap::None : colourMap_;
  }
  const bool barChanged = (map == ColourMap::None) != (colourMap_ == ColourMap::None);
  colourMap_ = map;
  updateColourMap(true);
  if (barChanged) viewport_.reframe(); // the body moves aside for the scalar bar
  viewport_.refresh();
  emit colourMapChanged(map);
}

void BodyView::updateColourMap(bool recomputeRange) {
  render::BodyScene& scene = viewport_.scene();
  if (colourMap_ == ColourMap::None || !session_.hasModel() || scene.vertices().rows() == 0) {
    scene.clearColourMap();
    return;
  }
  const Vertices& shape = scene.vertices();
  const Faces& faces = scene.faces();
  Eigen::VectorXd values;
  QString title;
  switch (colourMap_) {
  case ColourMap::DistanceToMean:
    values = render::signedDistance(shape, meanShape(session_.model()), faces);
    title = tr("Distance to the mean body");
    break;
  case ColourMap::DistanceToReference:
    values = render::signedDistance(shape, *reference_, faces);
    title = tr("Distance to %1").arg(referenceName_);
    break;
  case ColourMap::Stage2Displacement: {
    const auto stage1 = session_.stage1Shape();
    values = stage1 && session_.shapeStage() == Stage::Stage2
                 ? render::signedDistance(shape, *stage1, faces)
                 : Eigen::VectorXd::Zero(shape.rows());
    title = tr("Stage-2 displacement");
    break;
  }
  case ColourMap::None:
    break;
  }
  if (recomputeRange || colourRange_ <= 0) colourRange_ = 0; // let the scene pick a round range
  colourRange_ = scene.setColourMap(values, title.toStdString(), session_.unit(), colourRange_);
}

void BodyView::updateOverlays() {
  const auto result = session_.result();
  if (!result) return;
  std::vector<render::MeasurementOverlay> overlays;
  const std::vector<Linearisation>& linearisations = result->result.linearisations;
  for (std::size_t i = 0; i < linearisations.size(); ++i) {
    const MeasurementOutcome& o = result->result.measurements[i];
    overlays.push_back({int(i), linearisations[i],
                        o.inferred ? std::nullopt : std::optional<double>(o.achieved - o.target)});
  }
  viewport_.scene().setOverlays(std::move(overlays));
  viewport_.scene().setHighlight(highlight_);
}

void BodyView::setOverlaysVisible(bool visible) {
  const bool changed = visible != overlaysVisible();
  viewport_.scene().setOverlaysVisible(visible);
  viewport_.refresh();
  if (changed) emit overlaysVisibleChanged(visible);
}

bool BodyView::overlaysVisible() const {
  return viewport_.scene().overlaysVisible();
}

void BodyView::setHighlight(int measurement) {
  highlight_ = measurement;
  viewport_.scene().setHighlight(measurement);
  viewport_.refresh();
}

bool BodyView::loadReference(const QString& file) {
  try {
    const TriangleMesh mesh = readMesh(file.toStdString());
    if (session_.hasModel() && mesh.vertexCount() != session_.model().vertexCount())
      throw InputError(file.toStdString(), "has " + std::to_string(mesh.vertexCount()) +
                                               " vertices; the model's bodies have " +
                                               std::to_string(session_.model().vertexCount()) +
                                               " (a reference must have the same topology)");
    reference_ = mesh.vertices;
    referenceName_ = QFileInfo(file).fileName();
  } catch (const std::exception& e) {
    emit failed(tr("Could not load the reference"), QString::fromStdString(e.what()));
    return false;
  }
  setColourMap(ColourMap::DistanceToReference);
  return true;
}

void BodyView::pinReference() {
  if (!session_.shape()) return;
  reference_ = *session_.shape();
  referenceName_ = tr("the pinned body");
  setColourMap(ColourMap::DistanceToReference);
  emit status(tr("The current body is the reference now"));
}

} // namespace mensura::ui
