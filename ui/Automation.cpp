#include "ui/Automation.h"

#include "ui/DesignFiles.h"
#include "ui/LatencyProbe.h"
#include "ui/Viewport.h"

#include <QTimer>

#include <cstdio>

namespace mensura::ui {

bool StartupOptions::isAutomated() const {
  return !screenshot.isEmpty() || !windowScreenshot.isEmpty() || quit || latencyRuns > 0;
}

ModelSource StartupOptions::modelSource() const {
  if (!model.isEmpty()) return {ModelSource::Kind::ModelFile, model};
  if (!set.isEmpty()) return {ModelSource::Kind::TrainingSet, set};
  return {ModelSource::Kind::BuiltIn, {}, sex.value_or(synth::SexMix::Mixed)};
}

Automation::Automation(Parts parts, QObject* parent) : QObject(parent), parts_(parts) {
  connect(&parts_.loader, &ModelLoader::loaded, this, &Automation::onModelLoaded);
  connect(&parts_.loader, &ModelLoader::failed, this, &Automation::onModelFailed);
  connect(&parts_.session, &DesignSession::resultChanged, this, [this] { finalPending_ = true; });
  connect(&parts_.viewport, &Viewport::frameDrawn, this, [this] {
    if (!finalPending_) return;
    finalPending_ = false;
    maybeFinish();
  });
}

void Automation::start(const StartupOptions& options) {
  options_ = options;
  modelPending_ = true;
  if (options.noCache) parts_.loader.setCacheDirectory({});
  if (options.unit) parts_.session.setUnit(*options.unit);
  if (options.overlays) parts_.body.setOverlaysVisible(*options.overlays);
}

// Connected after the window's own handler: the session has the model by now.
void Automation::onModelLoaded() {
  if (!modelPending_) return;
  modelPending_ = false;
  bool ok = true;
  if (!options_.design.isEmpty()) ok = parts_.files.openDesign(options_.design) && ok;
  if (!options_.referenceMesh.isEmpty())
    ok = parts_.body.loadReference(options_.referenceMesh) && ok;
  if (options_.colourMap) parts_.body.setColourMap(*options_.colourMap);
  if (options_.view) parts_.viewport.setView(*options_.view);
  if (!ok && options_.quit) {
    emit finished(1);
    return;
  }
  if (options_.latencyRuns > 0) {
    // Start from a settled first body.
    QTimer::singleShot(500, this, &Automation::runLatencyProbe);
    return;
  }
  maybeFinish();
}

void Automation::onModelFailed() {
  if (modelPending_ && options_.quit) emit finished(1);
}

void Automation::maybeFinish() {
  if (done_ || modelPending_ || options_.latencyRuns > 0) return;
  if (options_.screenshot.isEmpty() && options_.windowScreenshot.isEmpty() && !options_.quit)
    return;
  if (!parts_.session.hasModel() || !parts_.session.isFinal()) return;
  done_ = true;
  // Let the final body reach a frame first.
  QTimer::singleShot(50, this, [this] {
    bool ok = true;
    // The window first: saving the view writes the status bar, whose layout would lag a frame.
    if (!options_.windowScreenshot.isEmpty())
      ok = parts_.files.saveWindowScreenshot(options_.windowScreenshot) && ok;
    if (!options_.screenshot.isEmpty()) ok = parts_.files.saveScreenshot(options_.screenshot) && ok;
    if (options_.quit) emit finished(ok ? 0 : 1);
  });
}

void Automation::runLatencyProbe() {
  auto* probe = new LatencyProbe(parts_.session, parts_.body, parts_.viewport, parts_.panel,
                                 options_.latencyRuns, this);
  connect(probe, &LatencyProbe::done, this, [this](QString json) {
    std::printf("%s\n", qPrintable(json));
    std::fflush(stdout);
    emit finished(0);
  });
  probe->start();
}

} // namespace mensura::ui
