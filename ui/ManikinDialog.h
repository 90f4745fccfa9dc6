#pragma once
// Boundary manikins from the designer: choose the key measurements, the coverage (90, 95 or
// 99 %) and the layout (the 2k axis ends or the 2^k corners) and a folder; the family is
// predicted off the GUI thread with progress (cancellable), listed with each body's key values,
// and written as one mesh per body plus manikins.csv (core/eval/ManikinFamily.h, the same as
// `mensura-cli manikins`).

#include "core/eval/ManikinFamily.h"
#include "ui/DesignSession.h"

#include <QDialog>

#include <optional>
#include <thread>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace mensura::ui {

class ManikinDialog : public QDialog {
  Q_OBJECT
public:
  ManikinDialog(const LoadedModel& model, LengthUnit unit, QWidget* parent = nullptr);
  ~ManikinDialog() override; // cancels and joins

  // What the controls ask for; start() runs it into folder().
  ManikinRequest request() const;
  QString folder() const;
  void setFolder(const QString& folder);
  void setCoverage(double coverage); // one of 0.90, 0.95, 0.99
  void setLayout(ManikinLayout layout);
  void start();
  bool running() const { return thread_.joinable() && !finished_; }
  QTableWidget* table() const { return table_; }
  QStringList writtenFiles() const { return written_; }

signals:
  void done(bool ok, QString message);

private:
  void finish(std::vector<Manikin> manikins, QString error);

  LoadedModel model_;
  LengthUnit unit_;
  QListWidget* keys_ = nullptr;
  QComboBox* coverage_ = nullptr;
  QComboBox* layout_ = nullptr;
  QLineEdit* folder_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* generate_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QTableWidget* table_ = nullptr;
  std::thread thread_;
  std::optional<CancellationSource> cancelSource_;
  bool finished_ = true;
  QStringList written_;
};

} // namespace mensura::ui
