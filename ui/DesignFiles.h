#pragma once
// The designer's files: designs (open, save, save as), measurements imported from one row of an
// ANSUR II style CSV (through core's targetsFromCsvRow, so the designer and `predict --csv`
// accept the same files), the body and the report exported, and screenshots of the view or the
// window (a screenshot of the view frames the whole body first). Each operation returns false after reporting why as failed(title, message) (the
// window shows a dialog or writes stderr); successes are announced by status(). The ask*
// functions show the file dialog first and do nothing when it is cancelled.

#include "core/io/MeshExport.h"
#include "ui/DesignSession.h"

#include <QObject>
#include <QString>

#include <functional>

class QWidget;

namespace mensura::ui {

class Viewport;

class DesignFiles : public QObject {
  Q_OBJECT
public:
  // window: in, the parent of the file dialogs and what saveWindowScreenshot grabs.
  DesignFiles(DesignSession& session, Viewport& viewport, QWidget& window,
              QObject* parent = nullptr);

  // The design file the work belongs to ("" while unsaved).
  const QString& designFile() const { return designFile_; }
  void setDesignFile(const QString& file);

  bool openDesign(const QString& file);
  bool saveDesign(const QString& file);
  bool importMeasurements(const QString& csvFile, int row); // row: 0-based data row
  // file: .glb, .stl, .obj or .ply; options: unit, up axis, normals (core/io/MeshExport.h).
  bool exportBody(const QString& file, bool withColours, const ExportOptions& options = {});
  bool exportReport(const QString& file); // .csv or .json
  bool saveScreenshot(const QString& file);
  bool saveWindowScreenshot(const QString& file);

  // With a dialog. saveDesignInPlace saves to designFile() and asks only when there is none;
  // it returns false when the dialog was cancelled or the save failed.
  void askOpenDesign();
  bool saveDesignInPlace();
  void askSaveDesignAs();
  void askImportMeasurements();
  void askExportBody(bool withColours);
  void askExportReport();
  void askSaveScreenshot();

signals:
  void failed(QString title, QString message);
  void status(QString message);
  void designFileChanged(QString file);
  void fileUsed(QString kind, QString path); // "design": for the recent-files menu

private:
  // Runs work; an exception becomes failed(title, its message) and false.
  bool tryReport(const QString& title, const std::function<void()>& work);
  QString askDesignFileToSave();

  DesignSession& session_;
  Viewport& viewport_;
  QWidget& window_;
  QString designFile_;
};

} // namespace mensura::ui
