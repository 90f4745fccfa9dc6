#pragma once
// The designer's window: the viewport in the middle, the measurement sliders on the left, the
// error table and the parameters on the right, menus for files, editing and views, and a status
// bar with the prediction's stage. It owns the DesignSession and the ModelLoader and keeps the
// viewport's scene in step with them (shape, colour map, overlays, highlight).

#include "render/CameraViews.h"
#include "render/ColorMaps.h"
#include "ui/DesignSession.h"
#include "ui/ModelLoader.h"

#include <QMainWindow>

#include <memory>
#include <optional>
#include <vector>

class QAction;
class QActionGroup;
class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;

namespace mensura::ui {

class Autosave;
class ErrorTable;
class MeasurementPanel;
class RecoveryFile;
class ParametersPanel;
class Viewport;

enum class ColourMap { None, DistanceToMean, DistanceToReference, Stage2Displacement };
const char* toString(ColourMap map); // "none", "mean", "reference", "displacement"
std::optional<ColourMap> colourMapFromString(const QString& text);

// What `mensura` was started with (see app/mensura/main.cpp for the options).
struct StartupOptions {
  QString set, model, design, referenceMesh;
  QString screenshot;       // save the viewport once the prediction is final
  QString windowScreenshot; // save the whole window once the prediction is final
  bool quit = false;        // exit after the screenshots (exit code 1 on any error)
  std::optional<ColourMap> colourMap;
  std::optional<bool> overlays;
  std::optional<render::View> view;
  std::optional<render::LengthUnit> unit;
  bool noCache = false;
  int latencyRuns = 0; // > 0: measure slider-to-frame latency this often, print, exit
  QString recoveryFolder; // "" = RecoveryFile::defaultFolder() (interactive starts only)
};

// Slider-to-frame latencies in ms, one entry per request that reached the frame.
struct LatencyLog {
  std::vector<double> firstFrame; // slider move -> first frame showing a newer body
  std::vector<double> finalFrame; // slider move -> the frame showing its final body
};

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  DesignSession& session() { return session_; }
  ModelLoader& loader() { return loader_; }
  Viewport* viewport() const { return viewport_; }
  MeasurementPanel* measurementPanel() const { return panel_; }
  ErrorTable* errorTable() const { return errorTable_; }
  ParametersPanel* parametersPanel() const { return parameters_; }

  // Starts loading the model and then does what the options ask.
  void start(const StartupOptions& options);

  // Files. Each returns false after telling the user why (a dialog, or stderr when
  // non-interactive).
  void openModelSource(const ModelSource& source);
  bool openDesign(const QString& file);
  bool saveDesign(const QString& file);
  bool importMeasurements(const QString& csvFile, int row); // row: 0-based data row
  bool exportBody(const QString& file, bool withColours);
  bool exportReport(const QString& file); // .csv or .json
  bool saveScreenshot(const QString& file);
  bool saveWindowScreenshot(const QString& file);
  bool loadReferenceMesh(const QString& file);
  void pinReference(); // the current body becomes the reference

  void setColourMap(ColourMap map);
  ColourMap colourMap() const { return colourMap_; }
  void setOverlaysVisible(bool visible);
  bool hasReference() const { return reference_.has_value(); }

  // No lost work (ui/RecoveryFile.h): takes a recovery slot in `folder`, offers to restore what
  // a session that did not exit cleanly left there (at once, or once a model is loaded), then
  // autosaves the design after every change. A clean close removes the file. start() calls it
  // for interactive starts; automation (screenshots, latency runs) neither offers nor saves.
  void enableRecovery(const QString& folder);
  const RecoveryFile* recoveryFile() const { return recovery_.get(); }

  // Errors go to dialogs (true, the default) or to stderr (automation).
  void setInteractive(bool interactive) { interactive_ = interactive; }
  const LatencyLog& latency() const { return latency_; }
  QString lastError() const { return lastError_; }

signals:
  void modelReady();
  void errorReported(QString message);

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  void buildActions();
  void buildDocks();
  void restoreSettings();
  void reportError(const QString& title, const QString& message);
  void addRecent(const QString& kind, const QString& path);
  void rebuildRecentMenu();
  void updateTitle();

  void onModelLoaded(std::shared_ptr<const LoadedModel> model, bool fromCache);
  void onModelFailed(const QString& message);
  void onShapeChanged(quint64 id, Stage stage, bool stageFinished);
  void onResultChanged();
  void onFrameDrawn();
  void updateColourMap(bool recomputeRange);
  void updateOverlays();
  void updateStatus();
  void afterStartupModel();
  void maybeFinishAutomation();
  void runLatencyProbe();
  void maybeOfferRestore();
  void setDesignFile(const QString& file);

  DesignSession session_;
  ModelLoader loader_;
  Viewport* viewport_ = nullptr;
  MeasurementPanel* panel_ = nullptr;
  ErrorTable* errorTable_ = nullptr;
  ParametersPanel* parameters_ = nullptr;

  QLabel* statusText_ = nullptr;
  QLabel* shapeNote_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QComboBox* colourBox_ = nullptr;
  QComboBox* unitBox_ = nullptr;
  QAction* overlaysAction_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QString designFile_;

  ColourMap colourMap_ = ColourMap::None;
  double colourRange_ = 0.0; // mm; kept while a prediction runs so the colours do not jump
  std::optional<Vertices> reference_;
  QString referenceName_;
  int highlight_ = -1;

  bool interactive_ = true;
  QString lastError_;
  StartupOptions startup_;
  bool startupPending_ = false;
  bool automationDone_ = false;

  // Latency measurement: requests waiting for their first / final frame.
  quint64 shownJob_ = 0;       // the job whose shape the scene shows
  quint64 firstFrameFrom_ = 0; // requests after this have not had their first frame
  bool finalPending_ = false;
  LatencyLog latency_;
  int latencyRunsLeft_ = 0;

  std::unique_ptr<RecoveryFile> recovery_;
  std::unique_ptr<Autosave> autosave_; // made once a left-over design has been offered
  bool restorePending_ = false;
  bool autosaveFailed_ = false;
};

} // namespace mensura::ui
