#include "ui/DesignFiles.h"

#include "core/common/InputError.h"
#include "core/io/AtomicFile.h"
#include "core/io/CsvTable.h"
#include "core/io/Json.h"
#include "core/io/MeasurementTargetsFile.h"
#include "core/io/MeshExport.h"
#include "ui/ExportDialog.h"
#include "ui/Report.h"
#include "ui/Viewport.h"

#include <QBuffer>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QInputDialog>
#include <QWidget>

namespace mensura::ui {

namespace {
void writePng(const QImage& image, const QString& file) {
  if (image.isNull())
    throw InputError(file.toStdString(), "nothing to save: the view is empty");
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  writeFileAtomically(file.toStdString(),
                      std::string_view(bytes.constData(), std::size_t(bytes.size())));
}

const char* designFilter = "Designs (*.json)";
} // namespace

DesignFiles::DesignFiles(DesignSession& session, Viewport& viewport, QWidget& window,
                         QObject* parent)
    : QObject(parent), session_(session), viewport_(viewport), window_(window) {}

bool DesignFiles::tryReport(const QString& title, const std::function<void()>& work) {
  try {
    work();
    return true;
  } catch (const std::exception& e) {
    emit failed(title, QString::fromStdString(e.what()));
    return false;
  }
}

void DesignFiles::setDesignFile(const QString& file) {
  designFile_ = file;
  emit designFileChanged(file);
}

bool DesignFiles::openDesign(const QString& file) {
  if (!session_.hasModel()) {
    emit failed(tr("No model"), tr("Open a training set before opening a design."));
    return false;
  }
  QStringList unknown;
  if (!tryReport(tr("Could not open the design"), [&] {
        const Design design = readDesignFile(file.toStdString(), &session_.model().measurementSet);
        // A target the session would refuse is the file's error, said before anything changes.
        for (const auto& [name, mm] : design.targets)
          if (const int i = session_.model().measurementSet.indexOf(name); i >= 0)
            if (const QString why = session_.targetProblem(i, mm); !why.isEmpty())
              throw InputError(file.toStdString(), "\"" + name + "\": " + why.toStdString());
        unknown = session_.applyDesign(design);
      }))
    return false;
  setDesignFile(file);
  emit fileUsed("design", file);
  if (!unknown.isEmpty())
    emit failed(tr("Design opened with changes"),
                tr("%1: this model has no measurement named %2; those targets were left out.")
                    .arg(file, unknown.join(", ")));
  return true;
}

bool DesignFiles::saveDesign(const QString& file) {
  if (!tryReport(tr("Could not save the design"),
                 [&] { writeDesignFile(file.toStdString(), session_.design()); }))
    return false;
  session_.undoStack()->setClean();
  setDesignFile(file);
  emit fileUsed("design", file);
  emit status(tr("Saved %1").arg(file));
  return true;
}

bool DesignFiles::importMeasurements(const QString& csvFile, int row) {
  if (!session_.hasModel()) {
    emit failed(tr("No model"), tr("Open a training set before importing measurements."));
    return false;
  }
  Targets targets;
  if (!tryReport(tr("Could not import the measurements"), [&] {
        const Model& model = session_.model();
        if (row < 0) throw InputError(csvFile.toStdString(), "has no data row " + std::to_string(row + 1));
        targets = targetsFromCsvRow(CsvTable::read(csvFile.toStdString()), std::size_t(row),
                                    model.measurementSet, &model.measurementStatistics);
        if (std::none_of(targets.begin(), targets.end(), [](const auto& t) { return t.has_value(); }))
          throw InputError(csvFile.toStdString(),
                           "has no filled column that matches a measurement of this model "
                           "(ANSUR II names such as \"stature\" or \"waistcircumference\")");
      }))
    return false;
  const QString name = QFileInfo(csvFile).fileName();
  int imported = 0;
  session_.undoStack()->beginMacro(tr("Import measurements from %1").arg(name));
  for (std::size_t i = 0; i < targets.size(); ++i)
    if (targets[i]) {
      session_.setTarget(int(i), *targets[i]);
      ++imported;
    }
  session_.undoStack()->endMacro();
  emit status(tr("Imported %1 measurements from row %2 of %3").arg(imported).arg(row + 1).arg(name));
  return true;
}

bool DesignFiles::exportBody(const QString& file, bool withColours,
                             const ExportOptions& options) {
  if (!session_.shape()) {
    emit failed(tr("Nothing to export"), tr("There is no body yet."));
    return false;
  }
  if (!tryReport(tr("Could not export the body"), [&] {
        const TriangleMesh mesh{*session_.shape(), session_.model().faces};
        ExportOptions exporting = options;
        VertexColours colours;
        if (withColours) {
          const std::vector<render::Rgb> rgb = viewport_.scene().vertexColours();
          colours.resize(Eigen::Index(rgb.size()), 3);
          for (std::size_t i = 0; i < rgb.size(); ++i)
            for (int k = 0; k < 3; ++k)
              colours(Eigen::Index(i), k) = rgb[i][std::size_t(k)];
          exporting.colours = &colours;
        }
        const MeasurementSet& set = session_.model().measurementSet;
        exportMesh(file.toStdString(), mesh, {set.up, set.front}, exporting);
      }))
    return false;
  emit status(tr("Exported %1").arg(file));
  return true;
}

bool DesignFiles::exportReport(const QString& file) {
  if (!session_.result()) {
    emit failed(tr("Nothing to export"), tr("There is no prediction yet."));
    return false;
  }
  if (!tryReport(tr("Could not export the report"), [&] {
        const PredictionResult& result = session_.result()->result;
        if (file.endsWith(".json", Qt::CaseInsensitive))
          writeJsonFile(file.toStdString(), reportToJson(session_.model(), result, session_.design()));
        else
          writeFileAtomically(file.toStdString(),
                              reportToCsv(session_.model(), result, session_.unit()));
      }))
    return false;
  emit status(tr("Exported %1").arg(file));
  return true;
}

bool DesignFiles::saveScreenshot(const QString& file) {
  viewport_.frameBody(); // a screenshot shows the whole body, whatever the camera did
  if (!tryReport(tr("Could not save the screenshot"),
                 [&] { writePng(viewport_.finishedFrame(), file); }))
    return false;
  emit status(tr("Saved %1").arg(file));
  return true;
}

bool DesignFiles::saveWindowScreenshot(const QString& file) {
  return tryReport(tr("Could not save the screenshot"), [&] {
    const QImage image = viewport_.whileFinished([&] { return window_.grab().toImage(); });
    writePng(image, file);
  });
}

QString DesignFiles::askDesignFileToSave() {
  return QFileDialog::getSaveFileName(&window_, tr("Save the design"),
                                      "design.mensura-design.json", tr(designFilter));
}

void DesignFiles::askOpenDesign() {
  const QString f = QFileDialog::getOpenFileName(&window_, tr("Open a design"), {}, tr(designFilter));
  if (!f.isEmpty()) openDesign(f);
}

bool DesignFiles::saveDesignInPlace() {
  const QString f = designFile_.isEmpty() ? askDesignFileToSave() : designFile_;
  return !f.isEmpty() && saveDesign(f);
}

void DesignFiles::askSaveDesignAs() {
  if (const QString f = askDesignFileToSave(); !f.isEmpty()) saveDesign(f);
}

void DesignFiles::askImportMeasurements() {
  const QString f = QFileDialog::getOpenFileName(
      &window_, tr("Import measurements (ANSUR II columns)"), {}, tr("CSV (*.csv)"));
  if (f.isEmpty()) return;
  bool ok = false;
  const int row = QInputDialog::getInt(&window_, tr("Import measurements"),
                                       tr("Data row to import (1 = the first subject):"), 1, 1,
                                       1000000, 1, &ok);
  if (ok) importMeasurements(f, row - 1);
}

void DesignFiles::askExportBody(bool withColours) {
  const QString setUp =
      session_.hasModel()
          ? QString::fromStdString(upAxisName(
                {session_.model().measurementSet.up, session_.model().measurementSet.front},
                ExportUp::AsIs))
          : QString("+y");
  const bool coloursShown = viewport_.scene().hasColourMap();
  if (const auto c = ExportDialog::ask(&window_, coloursShown, withColours, setUp))
    exportBody(c->file, c->colours, c->options);
}

void DesignFiles::askExportReport() {
  const QString f = QFileDialog::getSaveFileName(&window_, tr("Export the measurement report"),
                                                 "report.csv", tr("Reports (*.csv *.json)"));
  if (!f.isEmpty()) exportReport(f);
}

void DesignFiles::askSaveScreenshot() {
  const QString f = QFileDialog::getSaveFileName(&window_, tr("Save the view"), "mensura.png",
                                                 tr("PNG images (*.png)"));
  if (!f.isEmpty()) saveScreenshot(f);
}

} // namespace mensura::ui
