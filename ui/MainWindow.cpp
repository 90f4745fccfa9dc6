#include "ui/MainWindow.h"

#include "core/common/InputError.h"
#include "core/io/AtomicFile.h"
#include "core/io/CsvTable.h"
#include "core/io/Json.h"
#include "core/io/MeshFile.h"
#include "render/SurfaceDifference.h"
#include "ui/ErrorTable.h"
#include "ui/Icons.h"
#include "ui/LatencyProbe.h"
#include "ui/MeasurementPanel.h"
#include "ui/ParametersPanel.h"
#include "ui/RecoveryFile.h"
#include "ui/Report.h"
#include "ui/Viewport.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QBuffer>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cstdio>
#include <iostream>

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

Vertices meanShape(const Model& model) {
  Vertices v(model.vertexCount(), 3);
  asShapeVector(v) = model.shapeSpace.mean;
  return v;
}

bool writeImage(const QImage& image, const QString& file, QString* error) {
  if (image.isNull()) {
    *error = QObject::tr("nothing to save: the view is empty");
    return false;
  }
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  try {
    writeFileAtomically(file.toStdString(),
                        std::string_view(bytes.constData(), std::size_t(bytes.size())));
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}
} // namespace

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

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowIcon(appIcon());
  viewport_ = new Viewport(this);
  setCentralWidget(viewport_);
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

  const QString cache = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  loader_.setCacheDirectory(cache.isEmpty() ? QString() : QDir(cache).filePath("models"));
  connect(&loader_, &ModelLoader::progress, this, [this](QString step, int done, int total) {
    statusText_->setText(step + QString::fromUtf8("\u2026"));
    progress_->show();
    progress_->setRange(0, std::max(total, 1));
    progress_->setValue(done);
  });
  connect(&loader_, &ModelLoader::loaded, this, &MainWindow::onModelLoaded);
  connect(&loader_, &ModelLoader::failed, this, &MainWindow::onModelFailed);

  connect(&session_, &DesignSession::shapeChanged, this, &MainWindow::onShapeChanged);
  connect(&session_, &DesignSession::resultChanged, this, &MainWindow::onResultChanged);
  connect(&session_, &DesignSession::busyChanged, this, &MainWindow::updateStatus);
  connect(&session_, &DesignSession::predictionFailed, this, [this](QString message) {
    reportError(tr("Prediction failed"), tr("The body could not be predicted: %1").arg(message));
    updateStatus();
  });
  connect(&session_, &DesignSession::unitChanged, this, [this] {
    QSettings().setValue("unit", render::symbol(session_.unit()));
    unitBox_->setCurrentIndex(unitBox_->findData(int(session_.unit())));
    updateColourMap(false);
    viewport_->refresh();
  });
  connect(&session_, &DesignSession::modelChanged, this, [this] {
    const Model& m = session_.model();
    viewport_->scene().setMesh(meanShape(m), m.faces);
    viewport_->scene().setAxes(m.measurementSet.up, m.measurementSet.front);
    if (reference_ && reference_->rows() != m.vertexCount()) {
      reference_.reset();
      if (colourMap_ == ColourMap::DistanceToReference) setColourMap(ColourMap::None);
    }
    highlight_ = -1;
    shownJob_ = firstFrameFrom_ = session_.latestRequest();
    viewport_->resetView();
    updateTitle();
  });
  connect(viewport_, &Viewport::frameDrawn, this, &MainWindow::onFrameDrawn);
  connect(viewport_, &Viewport::measurementPicked, this, [this](int i) { panel_->focusRow(i); });
  connect(panel_, &MeasurementPanel::highlightChanged, this, [this](int i) {
    highlight_ = i;
    viewport_->scene().setHighlight(i);
    viewport_->refresh();
  });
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
  for (const render::LengthUnit u :
       {render::LengthUnit::Millimetre, render::LengthUnit::Centimetre, render::LengthUnit::Inch})
    unitBox_->addItem(render::symbol(u), int(u));
  unitBox_->setToolTip(tr("The unit of the sliders, the table and the colour scale"));
  connect(unitBox_, &QComboBox::currentIndexChanged, this, [this] {
    session_.setUnit(static_cast<render::LengthUnit>(unitBox_->currentData().toInt()));
  });
  auto* resetAll = new QPushButton(tr("Reset all"), leftContent);
  resetAll->setToolTip(tr("Unpin every measurement (undoable)"));
  connect(resetAll, &QPushButton::clicked, &session_, &DesignSession::resetAll);
  bar->addWidget(new QLabel(tr("Unit"), leftContent));
  bar->addWidget(unitBox_);
  bar->addStretch(1);
  bar->addWidget(resetAll);
  leftLayout->addLayout(bar);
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

  file->addAction(tr("Open &built-in population"), this, [this] {
    openModelSource({ModelSource::Kind::BuiltIn, {}});
  });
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
  QAction* openDesignAction = file->addAction(tr("&Open design..."), this, [this] {
    const QString f =
        QFileDialog::getOpenFileName(this, tr("Open a design"), {}, tr("Designs (*.json)"));
    if (!f.isEmpty()) openDesign(f);
  });
  openDesignAction->setShortcut(QKeySequence::Open);
  QAction* save = file->addAction(tr("&Save design"), this, [this] {
    QString f = designFile_;
    if (f.isEmpty())
      f = QFileDialog::getSaveFileName(this, tr("Save the design"), "design.mensura-design.json",
                                       tr("Designs (*.json)"));
    if (!f.isEmpty()) saveDesign(f);
  });
  save->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save design &as..."), this,
                  [this] {
                    const QString f = QFileDialog::getSaveFileName(this, tr("Save the design"),
                                                                   "design.mensura-design.json",
                                                                   tr("Designs (*.json)"));
                    if (!f.isEmpty()) saveDesign(f);
                  })
      ->setShortcut(QKeySequence::SaveAs);
  recentMenu_ = file->addMenu(tr("Recent"));
  rebuildRecentMenu();
  file->addSeparator();
  file->addAction(tr("&Import measurements from CSV..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(
        this, tr("Import measurements (ANSUR II columns)"), {}, tr("CSV (*.csv)"));
    if (f.isEmpty()) return;
    bool ok = false;
    const int row = QInputDialog::getInt(this, tr("Import measurements"),
                                         tr("Data row to import (1 = the first subject):"), 1, 1,
                                         1000000, 1, &ok);
    if (ok) importMeasurements(f, row - 1);
  });
  file->addAction(tr("&Export body..."), this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export the body"), "body.ply",
                                                   tr("Meshes (*.ply *.obj)"));
    if (!f.isEmpty()) exportBody(f, false);
  });
  file->addAction(tr("Export body with &colours..."), this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export the body with the colour map"),
                                                   "body.ply", tr("Meshes (*.ply *.obj)"));
    if (!f.isEmpty()) exportBody(f, true);
  });
  file->addAction(tr("Export &report..."), this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export the measurement report"),
                                                   "report.csv", tr("Reports (*.csv *.json)"));
    if (!f.isEmpty()) exportReport(f);
  });
  QAction* shot = file->addAction(tr("Save &screenshot..."), this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save the view"), "mensura.png",
                                                   tr("PNG images (*.png)"));
    if (!f.isEmpty()) saveScreenshot(f);
  });
  shot->setShortcut(QKeySequence(tr("Ctrl+P")));
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = session_.undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = session_.undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("Reset &all measurements"), &session_, &DesignSession::resetAll);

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

  overlaysAction_ = view->addAction(tr("Measurement &overlays"));
  overlaysAction_->setCheckable(true);
  overlaysAction_->setChecked(true);
  overlaysAction_->setShortcut(QKeySequence(tr("Ctrl+M")));
  connect(overlaysAction_, &QAction::toggled, this, &MainWindow::setOverlaysVisible);
  tools->addAction(overlaysAction_);

  colourBox_ = new QComboBox(this);
  colourBox_->addItem(tr("No colour map"), int(ColourMap::None));
  colourBox_->addItem(tr("Distance to the mean body"), int(ColourMap::DistanceToMean));
  colourBox_->addItem(tr("Distance to the reference"), int(ColourMap::DistanceToReference));
  colourBox_->addItem(tr("Stage-2 displacement"), int(ColourMap::Stage2Displacement));
  colourBox_->setToolTip(tr("Colour the body by a signed distance (blue inside, red outside)"));
  connect(colourBox_, &QComboBox::activated, this,
          [this] { setColourMap(static_cast<ColourMap>(colourBox_->currentData().toInt())); });
  tools->addWidget(colourBox_);
  QAction* pinRef =
      view->addAction(tr("&Pin this body as the reference"), this, &MainWindow::pinReference);
  pinRef->setToolTip(tr("Keep the current body to compare later designs with"));
  tools->addAction(pinRef);
  view->addAction(tr("&Load a reference mesh..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Reference mesh of the same topology"),
                                                   {}, tr("Meshes (*.ply *.obj *.off *.stl)"));
    if (!f.isEmpty()) loadReferenceMesh(f);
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
          render::lengthUnitFromString(settings.value("unit", "cm").toString().toStdString()))
    session_.setUnit(*u);
  unitBox_->setCurrentIndex(unitBox_->findData(int(session_.unit())));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Unsaved work (edits since the last save or open): ask, as the recovery file goes now.
  if (interactive_ && recovery_ && !session_.undoStack()->isClean() &&
      !session_.design().targets.empty()) {
    const auto answer = QMessageBox::question(
        this, tr("Save the design?"), tr("The design has changes that are not saved."),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) {
      event->ignore();
      return;
    }
    if (answer == QMessageBox::Save) {
      const QString f = !designFile_.isEmpty()
                            ? designFile_
                            : QFileDialog::getSaveFileName(this, tr("Save the design"),
                                                           "design.mensura-design.json",
                                                           tr("Designs (*.json)"));
      if (f.isEmpty() || !saveDesign(f)) {
        event->ignore();
        return;
      }
    }
  }
  // A clean exit: nothing to recover next time.
  autosave_.reset();
  if (recovery_) recovery_->discard();
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  QMainWindow::closeEvent(event);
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
  if (!designFile_.isEmpty())
    title += QString::fromUtf8(" \u2014 ") + QFileInfo(designFile_).fileName();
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
                               openDesign(path);
                             else if (kind == "set")
                               openModelSource({ModelSource::Kind::TrainingSet, path});
                             else if (kind == "model")
                               openModelSource({ModelSource::Kind::ModelFile, path});
                           });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::start(const StartupOptions& options) {
  startup_ = options;
  startupPending_ = true;
  if (options.noCache) loader_.setCacheDirectory({});
  if (options.unit) session_.setUnit(*options.unit);
  if (options.overlays) overlaysAction_->setChecked(*options.overlays);
  latencyRunsLeft_ = options.latencyRuns;
  if (!options.screenshot.isEmpty() || !options.windowScreenshot.isEmpty() || options.quit ||
      options.latencyRuns > 0)
    setInteractive(false);
  if (interactive_)
    enableRecovery(options.recoveryFolder.isEmpty() ? RecoveryFile::defaultFolder()
                                                    : options.recoveryFolder);
  if (!options.model.isEmpty())
    openModelSource({ModelSource::Kind::ModelFile, options.model});
  else if (!options.set.isEmpty())
    openModelSource({ModelSource::Kind::TrainingSet, options.set});
  else
    openModelSource({ModelSource::Kind::BuiltIn, {}});
}

void MainWindow::openModelSource(const ModelSource& source) {
  statusText_->setText(tr("Opening %1").arg(source.describe()));
  loader_.load(source);
  if (source.kind == ModelSource::Kind::TrainingSet) addRecent("set", source.path);
  if (source.kind == ModelSource::Kind::ModelFile) addRecent("model", source.path);
}

void MainWindow::onModelLoaded(std::shared_ptr<const LoadedModel> model, bool fromCache) {
  progress_->hide();
  session_.setModel(*model);
  statusText_->setText(fromCache ? tr("Opened %1 (cached model)").arg(model->source)
                                 : tr("Opened %1").arg(model->source));
  emit modelReady();
  if (startupPending_) afterStartupModel();
  maybeOfferRestore();
}

void MainWindow::onModelFailed(const QString& message) {
  progress_->hide();
  statusText_->setText(tr("No model"));
  reportError(tr("Could not open the training set"), message);
  if (startupPending_ && startup_.quit) QApplication::exit(1);
}

void MainWindow::afterStartupModel() {
  startupPending_ = false;
  bool ok = true;
  if (!startup_.design.isEmpty()) ok = openDesign(startup_.design) && ok;
  if (!startup_.referenceMesh.isEmpty()) ok = loadReferenceMesh(startup_.referenceMesh) && ok;
  if (startup_.colourMap) setColourMap(*startup_.colourMap);
  if (startup_.view) viewport_->setView(*startup_.view);
  if (!ok && startup_.quit) {
    QApplication::exit(1);
    return;
  }
  if (latencyRunsLeft_ > 0) {
    // Start from a settled first body.
    QTimer::singleShot(500, this, &MainWindow::runLatencyProbe);
    return;
  }
  maybeFinishAutomation();
}

void MainWindow::maybeFinishAutomation() {
  if (automationDone_ || startupPending_ || latencyRunsLeft_ > 0) return;
  if (startup_.screenshot.isEmpty() && startup_.windowScreenshot.isEmpty() && !startup_.quit)
    return;
  if (!session_.hasModel() || !session_.isFinal()) return;
  automationDone_ = true;
  // Let the final body reach a frame first.
  QTimer::singleShot(50, this, [this] {
    bool ok = true;
    // The window first: saving the view writes the status bar, whose layout would lag a frame.
    if (!startup_.windowScreenshot.isEmpty())
      ok = saveWindowScreenshot(startup_.windowScreenshot) && ok;
    if (!startup_.screenshot.isEmpty()) ok = saveScreenshot(startup_.screenshot) && ok;
    if (startup_.quit) QApplication::exit(ok ? 0 : 1);
  });
}

void MainWindow::onShapeChanged(quint64 id, Stage, bool) {
  if (const auto shape = session_.shape()) {
    try {
      viewport_->scene().setVertices(*shape);
    } catch (const std::exception& e) {
      reportError(tr("Prediction failed"),
                  tr("The predicted body cannot be drawn: %1").arg(e.what()));
      return;
    }
  }
  shownJob_ = std::max(shownJob_, id);
  updateColourMap(false);
  updateStatus();
  viewport_->refresh();
}

void MainWindow::onResultChanged() {
  onShapeChanged(session_.result()->id, session_.shapeStage(), true);
  updateColourMap(true);
  const bool firstOverlays = viewport_->scene().overlays().empty();
  updateOverlays();
  if (firstOverlays) viewport_->reframe(); // the height rods beside the body
  finalPending_ = true;
  updateStatus();
  viewport_->refresh();
}

void MainWindow::onFrameDrawn() {
  const qint64 now = session_.now();
  for (quint64 r = firstFrameFrom_ + 1; r <= shownJob_; ++r)
    if (const qint64 t = session_.requestTime(r); t >= 0)
      latency_.firstFrame.push_back(double(now - t));
  firstFrameFrom_ = std::max(firstFrameFrom_, shownJob_);
  if (finalPending_ && session_.result()) {
    finalPending_ = false;
    if (const qint64 t = session_.requestTime(session_.result()->id); t >= 0)
      latency_.finalFrame.push_back(double(now - t));
    maybeFinishAutomation();
  }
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
    progress_->setValue(std::min(done, 3));
  } else if (session_.result()) {
    progress_->hide();
    progress_->setFormat("%p%");
    const PredictionResult& r = session_.result()->result;
    const double ms =
        r.featureAnalysis.milliseconds + r.stage1.milliseconds + r.stage2.milliseconds;
    statusText_->setText(
        tr("Done in %1 ms (method %2)").arg(ms, 0, 'f', 0).arg(toString(r.method)));
    const double sd = r.mahalanobis;
    shapeNote_->setText(tr("%1 SD from the average body").arg(sd, 0, 'f', 1));
    // Past this the body is unlike any in the training set: say so, do not refuse.
    const double unusual = 1.5 * std::sqrt(double(session_.model().componentCount()));
    shapeNote_->setStyleSheet(sd > unusual ? "color: rgb(200,90,0); font-weight: bold;" : "");
    shapeNote_->setToolTip(sd > unusual ? tr("Far outside the training population") : QString());
    // A permanent status-bar widget keeps the width of its first text unless told otherwise.
    shapeNote_->setMinimumWidth(shapeNote_->sizeHint().width());
  }
}

void MainWindow::setColourMap(ColourMap map) {
  if (map == ColourMap::DistanceToReference && !reference_) {
    reportError(tr("No reference"),
                tr("Pin a body as the reference or load a reference mesh first."));
    map = colourMap_ == ColourMap::DistanceToReference ? ColourMap::None : colourMap_;
  }
  const bool barChanged = (map == ColourMap::None) != (colourMap_ == ColourMap::None);
  colourMap_ = map;
  colourBox_->setCurrentIndex(colourBox_->findData(int(map)));
  updateColourMap(true);
  if (barChanged) viewport_->reframe(); // the body moves aside for the scalar bar
  viewport_->refresh();
}

void MainWindow::updateColourMap(bool recomputeRange) {
  render::BodyScene& scene = viewport_->scene();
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

void MainWindow::updateOverlays() {
  const auto result = session_.result();
  if (!result) return;
  std::vector<render::MeasurementOverlay> overlays;
  for (std::size_t i = 0; i < result->linearisations.size(); ++i) {
    const MeasurementOutcome& o = result->result.measurements[i];
    overlays.push_back({int(i), result->linearisations[i],
                        o.inferred ? std::nullopt : std::optional<double>(o.achieved - o.target)});
  }
  viewport_->scene().setOverlays(std::move(overlays));
  viewport_->scene().setHighlight(highlight_);
}

void MainWindow::setOverlaysVisible(bool visible) {
  if (overlaysAction_->isChecked() != visible) overlaysAction_->setChecked(visible);
  viewport_->scene().setOverlaysVisible(visible);
  viewport_->refresh();
}

bool MainWindow::openDesign(const QString& file) {
  if (!session_.hasModel()) {
    reportError(tr("No model"), tr("Open a training set before opening a design."));
    return false;
  }
  try {
    const Design design = readDesignFile(file.toStdString());
    const QStringList unknown = session_.applyDesign(design);
    setDesignFile(file);
    addRecent("design", file);
    updateTitle();
    if (!unknown.isEmpty())
      reportError(tr("Design opened with changes"),
                  tr("%1: this model has no measurement named %2; those targets were left out.")
                      .arg(file, unknown.join(", ")));
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Could not open the design"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::saveDesign(const QString& file) {
  try {
    writeDesignFile(file.toStdString(), session_.design());
    setDesignFile(file);
    addRecent("design", file);
    session_.undoStack()->setClean();
    updateTitle();
    statusText_->setText(tr("Saved %1").arg(file));
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Could not save the design"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::importMeasurements(const QString& csvFile, int row) {
  if (!session_.hasModel()) {
    reportError(tr("No model"), tr("Open a training set before importing measurements."));
    return false;
  }
  try {
    const CsvTable table = CsvTable::read(csvFile.toStdString());
    if (row < 0 || std::size_t(row) >= table.rowCount())
      throw InputError(csvFile.toStdString(), "has " + std::to_string(table.rowCount()) +
                                                  " data rows; row " + std::to_string(row + 1) +
                                                  " does not exist");
    std::vector<std::pair<int, double>> values;
    for (int i = 0; i < session_.count(); ++i) {
      const MeasurementDefinition& d = session_.definition(i);
      // An ANSUR II column, or a column named like the measurement itself.
      std::optional<std::size_t> column;
      if (!d.ansurColumn.empty()) column = table.findColumn(d.ansurColumn);
      if (!column) column = table.findColumn(d.name);
      if (column) values.emplace_back(i, table.number(std::size_t(row), *column));
    }
    if (values.empty())
      throw InputError(csvFile.toStdString(), "has no column that matches a measurement of this "
                                              "model (ANSUR II names such as \"stature\" or the "
                                              "measurement names)");
    session_.undoStack()->beginMacro(
        tr("Import measurements from %1").arg(QFileInfo(csvFile).fileName()));
    for (const auto& [i, mm] : values)
      session_.setTarget(i, mm);
    session_.undoStack()->endMacro();
    statusText_->setText(tr("Imported %1 measurements from row %2 of %3")
                             .arg(values.size())
                             .arg(row + 1)
                             .arg(QFileInfo(csvFile).fileName()));
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Could not import the measurements"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::exportBody(const QString& file, bool withColours) {
  if (!session_.shape()) {
    reportError(tr("Nothing to export"), tr("There is no body yet."));
    return false;
  }
  try {
    TriangleMesh mesh{*session_.shape(), session_.model().faces};
    MeshWriteOptions options;
    VertexColors colours;
    if (withColours) {
      const std::vector<render::Rgb> rgb = viewport_->scene().vertexColours();
      colours.resize(Eigen::Index(rgb.size()), 3);
      for (std::size_t i = 0; i < rgb.size(); ++i)
        for (int k = 0; k < 3; ++k)
          colours(Eigen::Index(i), k) = rgb[i][std::size_t(k)];
      options.colors = &colours;
    }
    writeMesh(file.toStdString(), mesh, options);
    statusText_->setText(tr("Exported %1").arg(file));
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Could not export the body"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::exportReport(const QString& file) {
  if (!session_.result()) {
    reportError(tr("Nothing to export"), tr("There is no prediction yet."));
    return false;
  }
  try {
    const Report report =
        makeReport(session_.model(), session_.result()->result, session_.design());
    if (file.endsWith(".json", Qt::CaseInsensitive)) {
      writeJsonFile(file.toStdString(), reportToJson(report));
    } else {
      writeFileAtomically(file.toStdString(), reportToCsv(report, session_.unit()));
    }
    statusText_->setText(tr("Exported %1").arg(file));
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Could not export the report"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::saveScreenshot(const QString& file) {
  QString error;
  if (!writeImage(viewport_->grabFramebuffer(), file, &error)) {
    reportError(tr("Could not save the screenshot"), file + ": " + error);
    return false;
  }
  statusText_->setText(tr("Saved %1").arg(file));
  return true;
}

bool MainWindow::saveWindowScreenshot(const QString& file) {
  QString error;
  if (!writeImage(grab().toImage(), file, &error)) {
    reportError(tr("Could not save the screenshot"), file + ": " + error);
    return false;
  }
  return true;
}

bool MainWindow::loadReferenceMesh(const QString& file) {
  try {
    const TriangleMesh mesh = readMesh(file.toStdString());
    if (session_.hasModel() && mesh.vertexCount() != session_.model().vertexCount())
      throw InputError(file.toStdString(), "has " + std::to_string(mesh.vertexCount()) +
                                               " vertices; the model's bodies have " +
                                               std::to_string(session_.model().vertexCount()) +
                                               " (a reference must have the same topology)");
    reference_ = mesh.vertices;
    referenceName_ = QFileInfo(file).fileName();
    setColourMap(ColourMap::DistanceToReference);
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Could not load the reference"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::pinReference() {
  if (!session_.shape()) return;
  reference_ = *session_.shape();
  referenceName_ = tr("the pinned body");
  setColourMap(ColourMap::DistanceToReference);
  statusText_->setText(tr("The current body is the reference now"));
}

void MainWindow::setDesignFile(const QString& file) {
  designFile_ = file;
  if (autosave_) autosave_->setDesignFile(file);
}

void MainWindow::enableRecovery(const QString& folder) {
  if (recovery_) return;
  recovery_ = std::make_unique<RecoveryFile>(folder);
  if (!recovery_->isActive()) {
    statusText_->setText(tr("Autosave is off: no recovery file could be made in %1").arg(folder));
    return;
  }
  restorePending_ = recovery_->leftOver().has_value();
  maybeOfferRestore();
}

// The left-over design is offered before the autosave starts, so that nothing this session
// saves can replace it before the user has answered.
void MainWindow::maybeOfferRestore() {
  if (!recovery_ || !recovery_->isActive() || autosave_ || !session_.hasModel()) return;
  if (restorePending_) {
    restorePending_ = false;
    const Recovery left = *recovery_->leftOver();
    if (offerRestore(this, session_, *recovery_, left)) {
      setDesignFile(left.designFile);
      updateTitle();
      statusText_->setText(tr("Restored the design of the last session"));
    }
  }
  autosave_ = std::make_unique<Autosave>(session_, *recovery_);
  autosave_->setDesignFile(designFile_);
  const auto failed = [this](const QString& message) {
    // Once as a dialog; a drag would otherwise raise one every half second.
    const bool first = !autosaveFailed_;
    autosaveFailed_ = true;
    if (first) reportError(tr("Autosave failed"), message);
    statusText_->setText(tr("Autosave failed: %1").arg(message));
  };
  connect(autosave_.get(), &Autosave::failed, this, failed);
  // Work done before the autosave started (a restore, a design opened at start) is saved too.
  try {
    if (!session_.design().targets.empty()) recovery_->save(session_.design(), designFile_);
  } catch (const std::exception& e) {
    failed(QString::fromStdString(e.what()));
  }
}

void MainWindow::runLatencyProbe() {
  auto* probe = new LatencyProbe(*this, latencyRunsLeft_);
  latencyRunsLeft_ = 0;
  connect(probe, &LatencyProbe::done, this, [](QString json) {
    std::printf("%s\n", qPrintable(json));
    std::fflush(stdout);
    QApplication::exit(0);
  });
  probe->start();
}

} // namespace mensura::ui
