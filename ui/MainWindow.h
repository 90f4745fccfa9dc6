#pragma once
// The designer's window: the viewport in the middle, the measurement sliders on the left, the
// error table and the parameters on the right, menus, settings, the title and a status bar with
// the prediction's stage. It builds the parts and wires them; the work is theirs:
//   - DesignSession: the design, its undo history and the predictions;
//   - BodyView: what the viewport shows (colour map, reference, overlays, highlight);
//   - DesignFiles: designs, CSV import, exports and screenshots;
//   - Automation: what a scripted start does (screenshots, --quit, the latency probe);
//   - SessionRecovery: the autosave and the offer to restore after a crash.
// None of them calls back into the window: it listens to their signals.

#include "ui/DesignSession.h"
#include "ui/ModelLoader.h"

#include <QMainWindow>

#include <memory>
#include <optional>

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;

namespace mensura::ui {

class Automation;
class BodyView;
class DesignFiles;
class ErrorTable;
class LoadingPanel;
class MeasurementPanel;
class ParametersPanel;
class SessionRecovery;
class Viewport;
class ManikinDialog;
struct Preset;
struct StartupOptions;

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
  BodyView& bodyView() { return *body_; }
  DesignFiles& files() { return *files_; }
  LoadingPanel* loadingPanel() const { return loading_; }

  // Opens the startup model and lets Automation do what the options ask. An interactive start
  // without --set or --model opens the remembered population, or asks on the first start.
  void start(const StartupOptions& options);
  void openModelSource(const ModelSource& source);
  const std::optional<ModelSource>& modelSource() const { return source_; } // the last opened
  // A set folder, model, design or reference mesh, told apart by ui/OpenTarget (drops onto the
  // window). A design given while a model loads opens once it has loaded.
  bool openPath(const QString& path);

  // The population dialog (File menu, first start): opens and remembers what is chosen.
  void choosePopulation();
  // A 5th/50th/95th percentile woman or man (ui/Presets.h): switches the built-in population
  // to the preset's sex first when the built-in population of another sex is open.
  void applyPreset(const Preset& preset);
  // File > Boundary manikins: the dialog, not modal (null before a model is loaded).
  ManikinDialog* showManikinDialog();

  // No lost work (ui/RecoveryFile.h): start() calls it for interactive starts; automation
  // (screenshots, latency runs) neither offers nor saves.
  void enableRecovery(const QString& folder);
  const SessionRecovery* recovery() const { return recovery_.get(); }

  // Errors go to dialogs (true, the default) or to stderr (automation).
  void setInteractive(bool interactive) { interactive_ = interactive; }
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
  void showStatus(const QString& message);
  void addRecent(const QString& kind, const QString& path);
  void rebuildRecentMenu();
  void updateTitle();
  void updateStatus();
  void setProgressValue(int value); // without QProgressBar's synchronous repaint
  void onModelLoaded(std::shared_ptr<const LoadedModel> model, bool fromCache);
  void onModelFailed(const QString& message);

  DesignSession session_;
  ModelLoader loader_;
  Viewport* viewport_ = nullptr;
  MeasurementPanel* panel_ = nullptr;
  ErrorTable* errorTable_ = nullptr;
  ParametersPanel* parameters_ = nullptr;
  BodyView* body_ = nullptr;
  DesignFiles* files_ = nullptr;
  Automation* automation_ = nullptr;
  LoadingPanel* loading_ = nullptr;
  QString pendingDesign_; // opened when the model that is loading is ready
  std::unique_ptr<SessionRecovery> recovery_;

  QLabel* statusText_ = nullptr;
  QLabel* shapeNote_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QComboBox* colourBox_ = nullptr;
  QComboBox* unitBox_ = nullptr;
  QAction* overlaysAction_ = nullptr;
  QAction* autoFrameAction_ = nullptr;
  QComboBox* populationBox_ = nullptr;
  QPushButton* cancelLoad_ = nullptr;
  QMenu* recentMenu_ = nullptr;

  bool interactive_ = true;
  QString lastError_;
  std::optional<ModelSource> source_;
  std::unique_ptr<Preset> pendingPreset_; // applied once its population has loaded
  ManikinDialog* manikins_ = nullptr;
};

} // namespace mensura::ui
