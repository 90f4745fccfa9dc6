#pragma once
// What `mensura` does by itself when started for a script (see app/mensura/main.cpp for the
// options): once the startup model is loaded it opens the design and the reference, sets the
// colour map, the view, the unit and the overlays, then either saves the screenshots once the
// prediction is final and its frame drawn (and quits, with --quit), or runs the latency probe
// and prints its JSON. It drives the window's parts, never the window itself; finished(code)
// asks the application to exit.

#include "render/CameraViews.h"
#include "core/common/LengthUnit.h"
#include "ui/BodyView.h"
#include "ui/ModelLoader.h"

#include <QObject>
#include <QString>

#include <optional>

namespace mensura::ui {

class DesignFiles;
class MeasurementPanel;
class Viewport;

// What `mensura` was started with.
struct StartupOptions {
  QString set, model, design, referenceMesh;
  QString screenshot;       // save the viewport once the prediction is final
  QString windowScreenshot; // save the whole window once the prediction is final
  bool quit = false;        // exit after the screenshots (exit code 1 on any error)
  std::optional<ColourMap> colourMap;
  std::optional<bool> overlays;
  std::optional<render::View> view;
  std::optional<LengthUnit> unit;
  bool noCache = false;
  std::optional<synth::SexMix> sex; // the built-in population's; unset: remembered, else both
  int latencyRuns = 0; // > 0: measure slider-to-frame latency this often, print, exit
  QString recoveryFolder; // "" = RecoveryFile::defaultFolder() (interactive starts only)

  // Started by a script (screenshots, --quit, a latency run): no dialogs, no recovery file.
  bool isAutomated() const;
  // The model to open first: the model file, else the set, else the built-in population (of
  // `sex`, both when unset).
  ModelSource modelSource() const;
};

class Automation : public QObject {
  Q_OBJECT
public:
  struct Parts {
    DesignSession& session;
    ModelLoader& loader;
    BodyView& body;
    DesignFiles& files;
    Viewport& viewport;
    MeasurementPanel& panel;
  };
  explicit Automation(Parts parts, QObject* parent = nullptr);

  // Applies the options that need no model (unit, overlays, cache) and waits for the model
  // that the caller opens (options.modelSource()).
  void start(const StartupOptions& options);

signals:
  void finished(int exitCode);

private:
  void onModelLoaded();
  void onModelFailed();
  void maybeFinish();
  void runLatencyProbe();

  Parts parts_;
  StartupOptions options_;
  bool modelPending_ = false; // the startup model has not arrived yet
  bool finalPending_ = false; // a final result has not reached a frame yet
  bool done_ = false;
};

} // namespace mensura::ui
