#pragma once
// The panel over the 3D view while a model loads: what is being done, a bar, and how fast it
// goes and how long is left (core/common/ProgressEstimate.h, as the command line says it). On a
// fresh home folder the designer generates and trains its built-in population first, which
// takes a minute; the status bar alone was easy to miss.

#include <QElapsedTimer>
#include <QFrame>

class QLabel;
class QProgressBar;

namespace mensura::ui {

class LoadingPanel : public QFrame {
  Q_OBJECT
public:
  // over: in, the widget the panel is centred on (its parent)
  explicit LoadingPanel(QWidget* over);

  // Shows the panel with a heading and a note, the bar busy until the first progress.
  void begin(const QString& heading, const QString& note);
  // step: in, what is done now; done, total: in, units so far (total <= 0: unknown).
  void progress(const QString& step, int done, int total);
  void end(); // hides it

  // What the panel says now, line by line (for tests and screen readers).
  QString text() const;

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void recentre();

  QLabel* heading_ = nullptr;
  QLabel* note_ = nullptr;
  QLabel* step_ = nullptr;
  QLabel* estimate_ = nullptr;
  QProgressBar* bar_ = nullptr;
  QString currentStep_;
  QElapsedTimer stepTimer_;
  int stepStartDone_ = 0;
};

} // namespace mensura::ui
