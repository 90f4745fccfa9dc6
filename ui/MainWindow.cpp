#include "ui/MainWindow.h"

#include "ui/Automation.h"
#include "ui/BuiltInPopulation.h"
#include "ui/BodyView.h"
#include "ui/DesignFiles.h"
#include "ui/DropOpener.h"
#include "ui/ErrorTable.h"
#include "ui/Icons.h"
#include "ui/LoadingPanel.h"
#include "ui/ManikinDialog.h"
#include "ui/MeasurementPanel.h"
#include "ui/OpenTarget.h"
#include "ui/ParametersPanel.h"
#include "ui/PopulationChoice.h"
#include "ui/Presets.h"
#include "ui/RecoveryFile.h"
#include "ui/Viewport.h"

#include "core/model/TargetContradictions.h"
#include "core/population/BuiltInPopulation.h"

#include <QAction>
#include <QCheckBox>
#include <QDir>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <utility>

namespace mensura::ui {

namespace {
constexpr int maxRecent = 8;

const char* stageName(Stage s) {
  switch (s) {
  case Stage::FeatureAnalysis:
    return "feature analysis";
  case Stage::Stage1:
    return "stage 1 (shape space)";
  case Stage::Stage2:
    return "stage 2 (vertices)";
  }
  return "";
}
} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowIcon(appIcon());
  viewport_ = new Viewport(this);
  setCentralWidget(viewport_);
  body_ = new BodyView(session_, *viewport_, this);
  files_ = new DesignFiles(session_, *viewport_, *this, this);
  buildDocks();
  buildActions();

  statusText_ = new QLabel(this);
  shapeNote_ = new QLabel(this);
  progress_ = new QProgressBar(this);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->hide();
  statusBar()->addWidget(statusText_, 1);
  statusBar()->addPermanentWidget(shapeNote_);
  statusBar()->addPermanentWidget(progress_);
  cancelLoad_ = new QPushButton(tr("Cancel"), this);
  cancelLoad_->setToolTip(tr("Stop opening the population; the current one stays"));
  cancelLoad_->hide();
  statusBar()->addPermanentWidget(cancelLoad_);
  loading_ = new LoadingPanel(viewport_);
  new DropOpener(this, [this](const QString& path) { openPath(path); });
  connect(cancelLoad_, &QPushButton::clicked, this, [this] {
    loader_.cancel();
    cancelLoad_->hide();
    progress_->hide();
    loading_->end();
    pendingDesign_.clear();
    statusText_->setText(tr("Opening cancelled"));
  });

  // The CLI's folder ($XDG_CACHE_HOME/mensura/models), so that a built-in model made by one is
  // read by the other.
  loader_.setCacheDirectory(QString::fromStdString(defaultModelCacheDirectory().string()));
  connect(&loader_, &ModelLoader::progress, this, [this](QString step, int done, int total) {
    statusText_->setText(step + QString::fromUtf8("\u2026"));
    progress_->show();
    progress_->setRange(0, std::max(total, 1));
    setProgressValue(done);
    cancelLoad_->show();
    loading_->progress(step, done, total);
  });
  connect(&loader_, &ModelLoader::loaded, this, &MainWindow::onModelLoaded);
  connect(&loader_, &ModelLoader::failed, this, &MainWindow::onModelFailed);
  // After the window's own handlers: the session has the model when Automation hears of it.
  automation_ = new Automation({session_, loader_, *body_, *files_, *viewport_, *panel_}, this);
  connect(automation_, &Automation::finished, this, [](int code) { QApplication::exit(code); });

  connect(&session_, &DesignSession::shapeChanged, this, &MainWindow::updateStatus);
  connect(&session_, &DesignSession::resultChanged, this, &MainWindow::updateStatus);
  connect(&session_, &DesignSession::busyChanged, this, &MainWindow::updateStatus);
  connect(&session_, &DesignSession::predictionFailed, this, [this](QString message) {
    reportError(tr("Prediction failed"), tr("The body could not be predicted: %1").arg(message));
    updateStatus();
  });
  connect(&session_, &DesignSession::unitChanged, this, [this] {
    QSettings().setValue("unit", symbol(session_.unit()));
    unitBox_->setCurrentIndex(unitBox_->findData(int(session_.unit())));
  });
  connect(&session_, &DesignSession::modelChanged, this, &MainWindow::updateTitle);

  connect(body_, &BodyView::failed, this, &MainWindow::reportError);
  connect(body_, &BodyView::status, this, &MainWindow::showStatus);
  connect(body_, &BodyView::colourMapChanged, this,
          [this](ColourMap map) { colourBox_->setCurrentIndex(colourBox_->findData(int(map))); });
  connect(body_, &BodyView::overlaysVisibleChanged, overlaysAction_, &QAction::setChecked);
  connect(files_, &DesignFiles::failed, this, &MainWindow::reportError);
  connect(files_, &DesignFiles::status, this, &MainWindow::showStatus);
  connect(files_, &DesignFiles::fileUsed, this, &MainWindow::addRecent);
  connect(files_, &DesignFiles::designFileChanged, this, [this](const QString& file) {
    if (recovery_) recovery_->setDesignFile(file);
    updateTitle();
  });

  connect(viewport_, &Viewport::measurementPicked, this, [this](int i) { panel_->focusRow(i); });
  connect(panel_, &MeasurementPanel::highlightChanged, body_, &BodyView::setHighlight);
  connect(errorTable_, &ErrorTable::measurementActivated, this,
          [this](int i) { panel_->focusRow(i); });

  restoreSettings();
  updateTitle();
  updateStatus();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
  setDockNestingEnabled(true);
  auto* left = new QDockWidget(tr("Measurements"), this);
  left->setObjectName("measurements");
  auto* leftContent = new QWidget(left);
  auto* leftLayout = new QVBoxLayout(leftContent);
  leftLayout->setContentsMargins(2, 2, 2, 2);
  auto* bar = new QHBoxLayout;
  unitBox_ = new QComboBox(leftContent);
  for (const LengthUnit u : tapeUnits)
    unitBox_->addItem(symbol(u), int(u));
  unitBox_->setToolTip(tr("The unit of the sliders, the table and the colour scale"));
  connect(unitBox_, &QComboBox::currentIndexChanged, this, [this] {
    session_.setUnit(static_cast<LengthUnit>(unitBox_->currentData().toInt()));
  });
  auto* resetAll = new QPushButton(tr("Reset all"), leftContent);
  resetAll->setToolTip(tr("Unpin every measurement (undoable)"));
  connect(resetAll, &QPushButton::clicked, &session_, &DesignSession::resetAll);
  bar->addWidget(new QLabel(tr("Unit"), leftContent));
  bar->addWidget(unitBox_);
  bar->addStretch(1);
  bar->addWidget(resetAll);
  leftLayout->addLayout(bar);
  // The population: who the body, the sliders' ranges and the percentiles are of.
  auto* people = new QHBoxLayout;
  populationBox_ = new QComboBox(leftContent);
  populationBox_->setObjectName("population");
  for (const synth::SexMix s : {synth::SexMix::Female, synth::SexMix::Male, synth::SexMix::Mixed})
    populationBox_->addItem(tr("Built-in: %1").arg(describe(s)), int(s));
  populationBox_->setToolTip(tr("The built-in population of women, of men or of both: the "
                                "body, the slider ranges and the percentiles follow it"));
  connect(populationBox_, &QComboBox::activated, this, [this] {
    const QVariant sex = populationBox_->currentData();
    if (!sex.isValid()) return; // the "other" entry
    const ModelSource s{ModelSource::Kind::BuiltIn, {}, static_cast<synth::SexMix>(sex.toInt())};
    rememberPopulation(s);
    openModelSource(s);
  });
  auto* link = new QCheckBox(tr("Link left and right"), leftContent);
  link->setObjectName("symmetry");
  link->setChecked(session_.symmetric());
  link->setToolTip(tr("Editing a left or right measurement sets the other side too. Turn it off "
                      "for an asymmetric body."));
  connect(link, &QCheckBox::toggled, &session_, &DesignSession::setSymmetric);
  connect(&session_, &DesignSession::symmetricChanged, link, &QCheckBox::setChecked);
  people->addWidget(new QLabel(tr("Population"), leftContent));
  people->addWidget(populationBox_, 1);
  people->addWidget(link);
  leftLayout->addLayout(people);
  panel_ = new MeasurementPanel(session_, leftContent);
  leftLayout->addWidget(panel_, 1);
  left->setWidget(leftContent);
  addDockWidget(Qt::LeftDockWidgetArea, left);

  auto* errors = new QDockWidget(tr("Errors"), this);
  errors->setObjectName("errors");
  errorTable_ = new ErrorTable(session_, errors);
  errors->setWidget(errorTable_);
  addDockWidget(Qt::RightDockWidgetArea, errors);

  auto* params = new QDockWidget(tr("Parameters"), this);
  params->setObjectName("parameters");
  parameters_ = new ParametersPanel(session_, params);
  params->setWidget(parameters_);
  addDockWidget(Qt::RightDockWidgetArea, params);
  tabifyDockWidget(errors, params);
  errors->raise();
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QToolBar* tools = addToolBar(tr("Tools"));
  tools->setObjectName("tools");

  file->addAction(tr("Choose &population..."), this, &MainWindow::choosePopulation);
  QAction* openSet = file->addAction(tr("Open &training set..."), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a training-set folder"));
    if (!dir.isEmpty()) openModelSource({ModelSource::Kind::TrainingSet, dir});
  });
  openSet->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
  file->addAction(tr("Open &model file..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open a trained model"), {},
                                                   tr("Mensura models (*.mensura-model)"));
    if (!f.isEmpty()) openModelSource({ModelSource::Kind::ModelFile, f});
  });
  file->addSeparator();
  file->addAction(tr("&Open design..."), files_, &DesignFiles::askOpenDesign)
      ->setShortcut(QKeySequence::Open);
  file->addAction(tr("&Save design"), files_, &DesignFiles::saveDesignInPlace)
      ->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save design &as..."), files_, &DesignFiles::askSaveDesignAs)
      ->setShortcut(QKeySequence::SaveAs);
  recentMenu_ = file->addMenu(tr("Recent"));
  rebuildRecentMenu();
  file->addSeparator();
  file->addAction(tr("&Import measurements from CSV..."), files_,
                  &DesignFiles::askImportMeasurements);
  file->addAction(tr("&Export body..."), files_, [this] { files_->askExportBody(false); });
  file->addAction(tr("Export body with &colours..."), files_,
                  [this] { files_->askExportBody(true); });
  file->addAction(tr("Export &report..."), files_, &DesignFiles::askExportReport);
  file->addAction(tr("Boundary &manikins..."), this, &MainWindow::showManikinDialog);
  // No shortcut: Ctrl+P is Print everywhere else.
  file->addAction(tr("Save &screenshot..."), files_, &DesignFiles::askSaveScreenshot);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = session_.undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = session_.undoStack()->createRedoAction(this, tr("&Redo"));
  // Linux desktops use both: Ctrl+Shift+Z (GNOME, KDE) and Ctrl+Y (the habit from elsewhere).
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Reset &all measurements"), &session_, &DesignSession::resetAll);
  QMenu* presets = edit->addMenu(tr("&Presets"));
  presets->setToolTipsVisible(true);
  for (const Preset& p : standardPresets()) {
    QAction* a = presets->addAction(p.name(), this, [this, p] { applyPreset(p); });
    a->setToolTip(tr("Stature %1 (ANSUR II), the rest inferred").arg(p.statureMm() / 10, 0, 'f', 1));
  }

  QMenu* view = menuBar()->addMenu(tr("&View"));
  const struct {
    const char* text;
    render::View view;
    const char* key;
  } views[] = {{"&Front", render::View::Front, "Ctrl+1"},
               {"&Side", render::View::Side, "Ctrl+2"},
               {"&Back", render::View::Back, "Ctrl+3"},
               {"&Top", render::View::Top, "Ctrl+4"}};
  for (const auto& v : views) {
    QAction* a =
        view->addAction(tr(v.text), this, [this, which = v.view] { viewport_->setView(which); });
    a->setShortcut(QKeySequence(tr(v.key)));
    tools->addAction(a);
  }
  QAction* resetView = view->addAction(tr("&Reset view"), this, [this] { viewport_->resetView(); });
  resetView->setShortcut(QKeySequence(tr("Ctrl+0")));
  tools->addAction(resetView);
  view->addSeparator();
  tools->addSeparator();

  autoFrameAction_ = view->addAction(tr("&Auto-frame"));
  autoFrameAction_->setCheckable(true);
  autoFrameAction_->setChecked(true);
  autoFrameAction_->setToolTip(tr("Keep the whole body in view as it changes"));
  connect(autoFrameAction_, &QAction::toggled, this, [this](bool on) {
    viewport_->setAutoFrame(on);
    QSettings().setValue("view/autoFrame", on);
  });
  tools->addAction(autoFrameAction_);

  overlaysAction_ = view->addAction(tr("Measurement &overlays"));
  overlaysAction_->setCheckable(true);
  overlaysAction_->setChecked(true);
  overlaysAction_->setShortcut(QKeySequence(tr("Ctrl+M")));
  connect(overlaysAction_, &QAction::toggled, body_, &BodyView::setOverlaysVisible);
  tools->addAction(overlaysAction_);

  colourBox_ = new QComboBox(this);
  colourBox_->addItem(tr("No colour map"), int(ColourMap::None));
  colourBox_->addItem(tr("Distance to the mean body"), int(ColourMap::DistanceToMean));
  colourBox_->addItem(tr("Distance to the reference"), int(ColourMap::DistanceToReference));
  colourBox_->addItem(tr("Stage-2 displacement"), int(ColourMap::Stage2Displacement));
  colourBox_->setToolTip(tr("Colour the body by a signed distance (blue inside, red outside)"));
  connect(colourBox_, &QComboBox::activated, this,
          [this] { body_->setColourMap(static_cast<ColourMap>(colourBox_->currentData().toInt())); });
  tools->addWidget(colourBox_);
  QAction* pinRef =
      view->addAction(tr("&Pin this body as the reference"), body_, &BodyView::pinReference);
  pinRef->setToolTip(tr("Keep the current body to compare later designs with"));
  tools->addAction(pinRef);
  view->addAction(tr("&Load a reference mesh..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Reference mesh of the same topology"),
                                                   {}, tr("Meshes (*.ply *.obj *.off *.stl)"));
    if (!f.isEmpty()) body_->loadReference(f);
  });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Mensura"), this, [this] {
    QMessageBox::about(this, tr("About Mensura"),
                       tr("<h3>Mensura %1</h3><p>Realistic 3D human bodies from anthropometric "
                          "measurements (Wuhrer &amp; Shu, <i>Estimating 3D human shapes from "
                          "measurements</i>).</p><p>Drag a slider: the body follows at once "
                          "(feature analysis) and refines itself (stage 1, stage 2).</p>")
                           .arg(MENSURA_VERSION));
  });
}

void MainWindow::restoreSettings() {
  QSettings settings;
  if (!restoreGeometry(settings.value("window/geometry").toByteArray())) resize(1400, 900);
  if (!restoreState(settings.value("window/state").toByteArray())) {
    const QList<QDockWidget*> docks = findChildren<QDockWidget*>();
    QList<QDockWidget*> left, right;
    for (QDockWidget* d : docks) (dockWidgetArea(d) == Qt::LeftDockWidgetArea ? left : right) << d;
    resizeDocks(left, QList<int>(left.size(), 410), Qt::Horizontal);
    resizeDocks(right, QList<int>(right.size(), 530), Qt::Horizontal); // the table's names
  }
  if (const auto u =
          tapeUnitFromString(settings.value("unit", "cm").toString().toStdString()))
    session_.setUnit(*u);
  unitBox_->setCurrentIndex(unitBox_->findData(int(session_.unit())));
  autoFrameAction_->setChecked(settings.value("view/autoFrame", true).toBool());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Unsaved work (edits since the last save or open): ask, as the recovery file goes now.
  if (interactive_ && recovery_ && !session_.undoStack()->isClean() &&
      !session_.design().targets.empty()) {
    const auto answer = QMessageBox::question(
        this, tr("Save the design?"), tr("The design has changes that are not saved."),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !files_->saveDesignInPlace())) {
      event->ignore();
      return;
    }
  }
  if (recovery_) recovery_->finishCleanly();
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  QMainWindow::closeEvent(event);
}

void MainWindow::showStatus(const QString& message) {
  statusText_->setText(message);
}

void MainWindow::reportError(const QString& title, const QString& message) {
  lastError_ = message;
  emit errorReported(message);
  if (interactive_) {
    QMessageBox::critical(this, title, message);
  } else {
    std::cerr << "mensura: " << message.toStdString() << std::endl;
  }
}

void MainWindow::updateTitle() {
  QString title = "Mensura";
  if (session_.hasModel()) title += QString::fromUtf8(" \u2014 ") + session_.loadedModel().source;
  if (!files_->designFile().isEmpty())
    title += QString::fromUtf8(" \u2014 ") + QFileInfo(files_->designFile()).fileName();
  setWindowTitle(title);
}

void MainWindow::addRecent(const QString& kind, const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  const QString entry = kind + ":" + QFileInfo(path).absoluteFilePath();
  recent.removeAll(entry);
  recent.prepend(entry);
  while (recent.size() > maxRecent)
    recent.removeLast();
  settings.setValue("recentFiles", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& entry : recent) {
    const QString kind = entry.section(':', 0, 0), path = entry.section(':', 1);
    recentMenu_->addAction(QString("%1 (%2)").arg(QFileInfo(path).fileName(), kind), this,
                           [this, kind, path] {
                             if (kind == "design")
                               files_->openDesign(path);
                             else if (kind == "set")
                               openModelSource({ModelSource::Kind::TrainingSet, path});
                             else if (kind == "model")
                               openModelSource({ModelSource::Kind::ModelFile, path});
                           });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::setProgressValue(int value) {
  // QProgressBar::setValue repaints at once, which flushes the whole window and with it draws
  // the 3D view: 14-44 ms on the GUI thread at every stage of every prediction. With updates
  // off it only schedules a paint, drawn with the next frame.
  progress_->setUpdatesEnabled(false);
  progress_->setValue(value);
  progress_->setUpdatesEnabled(true);
}

void MainWindow::updateStatus() {
  if (!session_.hasModel()) return;
  const bool busy = !session_.isFinal();
  if (busy) {
    statusText_->setText(tr("Predicting: %1").arg(stageName(session_.shapeStage())));
    progress_->show();
    progress_->setRange(0, 3);
    progress_->setFormat(tr("%v of 3 stages"));
    const int done = session_.shape() ? int(session_.shapeStage()) + 1 : 0;
    setProgressValue(std::min(done, 3));
  } else if (session_.result()) {
    progress_->hide();
    progress_->setFormat("%p%");
    const PredictionResult& r = session_.result()->result;
    const double ms =
        r.featureAnalysis.milliseconds + r.stage1.milliseconds + r.stage2.milliseconds;
    statusText_->setText(
        tr("Done in %1 ms (method %2)").arg(ms, 0, 'f', 0).arg(toString(r.method)));
    // How unusual the body is: where its measurements' distance from the training mean ranks
    // among the training subjects' own. (The shape's distance over all PCA components is no
    // guide: with 199 components a typical subject lies 14 SD out.)
    Eigen::VectorXd achieved(Eigen::Index(r.measurements.size()));
    for (std::size_t i = 0; i < r.measurements.size(); ++i) achieved[Eigen::Index(i)] = r.measurements[i].achieved;
    const double share = session_.typicalityPercentile(achieved);
    const bool unusual = share >= 99.0;
    shapeNote_->setText(unusual ? tr("Body: beyond P99") : tr("Body: P%1").arg(int(std::floor(share))));
    shapeNote_->setStyleSheet(unusual ? "color: rgb(200,90,0); font-weight: bold;" : "");
    shapeNote_->setToolTip(
        tr("How unusual this body is: %1 % of the %2 training bodies are closer to the average "
           "body, measuring by all %3 measurements together (their Mahalanobis distance). "
           "P50 is a typical body.%4")
            .arg(share, 0, 'f', 0)
            .arg(session_.model().trainingMeasurements.rows())
            .arg(session_.count())
            .arg(unusual ? tr(" Beyond P99 the body is unlike every training body and may "
                              "look unrealistic.")
                         : QString()));
    // A body that fails a plausibility check (a fin, a surface through itself, legs of two
    // lengths) is wrong to the eye whatever its errors: say so first, and what failed.
    if (!r.plausibility.checks.empty() && !r.plausibility.plausible()) {
      QStringList failures;
      for (const std::string& f : r.plausibility.failures())
        failures << QString::fromStdString(f);
      shapeNote_->setText(tr("Body: not plausible"));
      shapeNote_->setStyleSheet("color: rgb(200,0,0); font-weight: bold;");
      shapeNote_->setToolTip(tr("The body fails these checks against the training bodies: %1. "
                                "Its measurements may be met, but it does not look like a "
                                "person; check the targets for values that contradict each "
                                "other.")
                                 .arg(failures.join("; ")));
    }
    // Targets that no training body could have together (a crotch near the stature): the body
    // cannot meet them all, whatever the stages do.
    const std::vector<TargetContradiction> contradictions =
        findTargetContradictions(session_.model(), session_.targets());
    if (!contradictions.empty()) {
      shapeNote_->setText(tr("Targets contradict"));
      shapeNote_->setStyleSheet("color: rgb(200,0,0); font-weight: bold;");
      shapeNote_->setToolTip(
          tr("These targets cannot be one person's: %1")
              .arg(QString::fromStdString(
                  contradictions.front().describe(session_.model(), session_.targets()))));
    }
    // Targets no body can meet together (the sleeve longer than the two arm lengths): what was
    // fitted instead, so that the misses in the error table have their reason.
    if (!r.adjustedTargets.empty()) {
      QStringList moved;
      for (const TargetAdjustment& a : r.adjustedTargets)
        moved << tr("%1 fitted to %2 mm, not %3")
                     .arg(QString::fromStdString(
                         session_.model().measurementSet.measurements[std::size_t(a.measurement)].label))
                     .arg(a.fitted, 0, 'f', 1)
                     .arg(a.given, 0, 'f', 1);
      shapeNote_->setText(tr("Targets contradict"));
      shapeNote_->setStyleSheet("color: rgb(200,0,0); font-weight: bold;");
      shapeNote_->setToolTip(tr("No body can meet these targets together: %1. %2.")
                                 .arg(QString::fromStdString(r.adjustedTargets.front().reason))
                                 .arg(moved.join("; ")));
    }
    if (r.stage2.rejected)
      statusText_->setText(statusText_->text() +
                           tr("; stage 2 not kept: %1")
                               .arg(QString::fromStdString(r.stage2.rejectedBecause)));
    else if (r.stage2.lambda > session_.parameters().lambda)
      statusText_->setText(statusText_->text() +
                           tr("; stage 2 smoothed harder (lambda %1) to keep the body human")
                               .arg(r.stage2.lambda, 0, 'f', 2));
    // A permanent status-bar widget keeps the width of its first text unless told otherwise.
    shapeNote_->setMinimumWidth(shapeNote_->sizeHint().width());
  }
}

void MainWindow::start(const StartupOptions& options) {
  if (options.isAutomated()) setInteractive(false);
  if (interactive_)
    enableRecovery(options.recoveryFolder.isEmpty() ? RecoveryFile::defaultFolder()
                                                    : options.recoveryFolder);
  automation_->start(options);
  ModelSource source = options.modelSource();
  if (interactive_ && options.model.isEmpty() && options.set.isEmpty() && !options.sex) {
    if (const auto remembered = rememberedPopulation()) {
      source = *remembered;
    } else {
      // First start: ask once the window is up (the dialog's default is the built-in both).
      QTimer::singleShot(0, this, &MainWindow::choosePopulation);
      return;
    }
  }
  openModelSource(source);
}

void MainWindow::choosePopulation() {
  const QStringList found = findMakeHumanFolders(makeHumanCandidateFolders(QDir::homePath()));
  PopulationDialog dialog(found, source_.value_or(ModelSource{}), this);
  if (dialog.exec() != QDialog::Accepted) {
    if (!session_.hasModel() && !loader_.busy()) openModelSource(ModelSource{}); // first start
    return;
  }
  const ModelSource chosen = dialog.choice();
  rememberPopulation(chosen);
  openModelSource(chosen);
}

void MainWindow::applyPreset(const Preset& preset) {
  const synth::SexMix sex = preset.sex == AnsurGroup::Male ? synth::SexMix::Male : synth::SexMix::Female;
  if (source_ && source_->kind == ModelSource::Kind::BuiltIn && source_->sex != sex) {
    pendingPreset_ = std::make_unique<Preset>(preset);
    openModelSource({ModelSource::Kind::BuiltIn, {}, sex});
    return;
  }
  if (!ui::applyPreset(session_, preset)) {
    reportError(tr("No preset"), tr("This model has no stature measurement."));
    return;
  }
  statusText_->setText(tr("Preset: %1").arg(preset.name()));
}

ManikinDialog* MainWindow::showManikinDialog() {
  if (!session_.hasModel()) {
    reportError(tr("No model"), tr("Open a population before making manikins."));
    return nullptr;
  }
  delete manikins_;
  manikins_ = new ManikinDialog(session_.loadedModel(), session_.unit(), this);
  connect(manikins_, &ManikinDialog::done, this, [this](bool, const QString& m) { showStatus(m); });
  manikins_->show();
  return manikins_;
}

bool MainWindow::openPath(const QString& path) {
  const OpenTarget target = classifyOpenTarget(path);
  switch (target.kind) {
  case OpenKind::TrainingSet:
    openModelSource({ModelSource::Kind::TrainingSet, target.path});
    return true;
  case OpenKind::Model:
    openModelSource({ModelSource::Kind::ModelFile, target.path});
    return true;
  case OpenKind::Design:
    if (loader_.busy()) { // dropped with its set, or while the built-in one loads
      pendingDesign_ = target.path;
      return true;
    }
    return files_->openDesign(target.path);
  case OpenKind::ReferenceMesh:
    return body_->loadReference(target.path);
  case OpenKind::Unknown:
    break;
  }
  reportError(tr("Cannot open"), tr("%1: not a design, a model, a training-set folder or a mesh")
                                     .arg(QDir::toNativeSeparators(path)));
  return false;
}

void MainWindow::openModelSource(const ModelSource& source) {
  source_ = source;
  statusText_->setText(tr("Opening %1").arg(source.describe()));
  const bool firstBuiltIn = source.kind == ModelSource::Kind::BuiltIn &&
                            !QFileInfo::exists(loader_.cacheFile(source));
  loading_->begin(firstBuiltIn ? tr("Preparing the built-in population")
                               : tr("Opening %1").arg(source.describe()),
                  firstBuiltIn ? tr("The first start generates the built-in bodies and learns "
                                    "their shape model, which takes a minute or two. The model "
                                    "is cached: later starts open at once.")
                               : QString());
  loader_.load(source);
  if (source.kind == ModelSource::Kind::TrainingSet) addRecent("set", source.path);
  if (source.kind == ModelSource::Kind::ModelFile) addRecent("model", source.path);
}

void MainWindow::onModelLoaded(std::shared_ptr<const LoadedModel> model, bool fromCache) {
  progress_->hide();
  cancelLoad_->hide();
  loading_->end();
  session_.setPopulationSex(source_ ? source_->ansurGroup() : AnsurGroup::Mixed);
  session_.setModel(*model);
  // The population control shows a built-in population's sex, else the source by name.
  if (populationBox_->count() > 3) populationBox_->removeItem(3);
  if (source_ && source_->kind == ModelSource::Kind::BuiltIn) {
    populationBox_->setCurrentIndex(populationBox_->findData(int(source_->sex)));
  } else {
    populationBox_->addItem(model->source);
    populationBox_->setCurrentIndex(3);
  }
  if (pendingPreset_) {
    const Preset preset = *pendingPreset_;
    pendingPreset_.reset();
    applyPreset(preset);
  }
  statusText_->setText(fromCache ? tr("Opened %1 (cached model)").arg(model->source)
                                 : tr("Opened %1").arg(model->source));
  emit modelReady();
  if (!pendingDesign_.isEmpty()) files_->openDesign(std::exchange(pendingDesign_, QString()));
  if (recovery_) recovery_->sessionReady();
}

void MainWindow::onModelFailed(const QString& message) {
  progress_->hide();
  cancelLoad_->hide();
  loading_->end();
  pendingDesign_.clear();
  pendingPreset_.reset();
  statusText_->setText(tr("No model"));
  reportError(tr("Could not open the training set"), message);
}

void MainWindow::enableRecovery(const QString& folder) {
  if (recovery_) return;
  recovery_ = std::make_unique<SessionRecovery>(session_, folder, this);
  if (!recovery_->isActive()) {
    statusText_->setText(tr("Autosave is off: no recovery file could be made in %1").arg(folder));
    return;
  }
  recovery_->setDesignFile(files_->designFile());
  connect(recovery_.get(), &SessionRecovery::restored, this, [this](const QString& designFile) {
    files_->setDesignFile(designFile);
    statusText_->setText(tr("Restored the design of the last session"));
  });
  connect(recovery_.get(), &SessionRecovery::autosaveFailed, this,
          [this](const QString& message, bool first) {
            if (first) reportError(tr("Autosave failed"), message);
            statusText_->setText(tr("Autosave failed: %1").arg(message));
          });
  recovery_->sessionReady();
}

} // namespace mensura::ui
