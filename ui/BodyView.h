#pragma once
// What the viewport shows of the design: the newest body, a colour map (signed distance to the
// mean body, to a reference, or what stage 2 moved) with a range that stays put while a
// prediction runs, the measurement overlays of the final body and the highlighted measurement.
// It follows the session by itself; the window only chooses what to show. Problems come back
// as failed(title, message), never as a dialog of its own.

#include "render/ColourMaps.h"
#include "ui/DesignSession.h"

#include <QObject>

#include <optional>

namespace mensura::ui {

class Viewport;

enum class ColourMap { None, DistanceToMean, DistanceToReference, Stage2Displacement };
const char* toString(ColourMap map); // "none", "mean", "reference", "displacement"
std::optional<ColourMap> colourMapFromString(const QString& text);

class BodyView : public QObject {
  Q_OBJECT
public:
  BodyView(DesignSession& session, Viewport& viewport, QObject* parent = nullptr);

  // DistanceToReference without a reference fails (failed()) and keeps the previous map.
  void setColourMap(ColourMap map);
  ColourMap colourMap() const { return colourMap_; }

  // The reference for DistanceToReference: a mesh of the model's topology, or the current body.
  // Both switch the colour map to it. loadReference returns false after failed().
  bool loadReference(const QString& meshFile);
  void pinReference();

  void setOverlaysVisible(bool visible);
  bool overlaysVisible() const;
  void setHighlight(int measurement); // -1: none

  // The newest request whose shape the scene shows (for latency bookkeeping).
  quint64 shownJob() const { return shownJob_; }

signals:
  void colourMapChanged(mensura::ui::ColourMap map);
  void overlaysVisibleChanged(bool visible);
  void failed(QString title, QString message);
  void status(QString message);

private:
  void onModelChanged();
  void onShapeChanged(quint64 id);
  void onResultChanged();
  void updateColourMap(bool recomputeRange);
  void updateOverlays();

  DesignSession& session_;
  Viewport& viewport_;
  ColourMap colourMap_ = ColourMap::None;
  double colourRange_ = 0.0; // mm; kept while a prediction runs so the colours do not jump
  std::optional<Vertices> reference_;
  QString referenceName_;
  int highlight_ = -1;
  quint64 shownJob_ = 0;
};

// The model's mean body.
Vertices meanShape(const Model& model);

} // namespace mensura::ui
