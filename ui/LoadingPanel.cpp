#include "ui/LoadingPanel.h"

#include "core/common/ProgressEstimate.h"

#include <QEvent>
#include <QLabel>
#include <QProgressBar>
#include <QVBoxLayout>

#include <algorithm>

namespace mensura::ui {

LoadingPanel::LoadingPanel(QWidget* over) : QFrame(over) {
  setObjectName("loadingPanel");
  setAutoFillBackground(true);
  setFrameShape(QFrame::StyledPanel);
  setStyleSheet("#loadingPanel { background: palette(window); border: 1px solid palette(mid); "
                "border-radius: 6px; }");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(24, 18, 24, 18);
  layout->setSpacing(8);
  heading_ = new QLabel(this);
  QFont bold = heading_->font();
  bold.setBold(true);
  bold.setPointSizeF(bold.pointSizeF() * 1.25);
  heading_->setFont(bold);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  step_ = new QLabel(this);
  bar_ = new QProgressBar(this);
  bar_->setTextVisible(true);
  estimate_ = new QLabel(this);
  for (QWidget* w : std::initializer_list<QWidget*>{heading_, note_, step_, bar_, estimate_})
    layout->addWidget(w);
  over->installEventFilter(this);
  hide();
}

void LoadingPanel::begin(const QString& heading, const QString& note) {
  heading_->setText(heading);
  note_->setText(note);
  note_->setVisible(!note.isEmpty());
  currentStep_.clear();
  step_->setText(tr("Starting") + QString::fromUtf8("\u2026"));
  estimate_->clear();
  bar_->setRange(0, 0); // busy
  adjustSize();
  recentre();
  show();
  raise();
}

void LoadingPanel::progress(const QString& step, int done, int total) {
  if (step != currentStep_) {
    currentStep_ = step;
    stepTimer_.start();
    stepStartDone_ = done;
  }
  step_->setText(step + QString::fromUtf8("\u2026"));
  if (total > 1) {
    bar_->setRange(0, total);
    bar_->setValue(done);
    bar_->setFormat(tr("%1 of %2").arg(done).arg(total));
  } else {
    bar_->setRange(0, 0);
  }
  const auto estimate = estimateProgress(done, total, stepTimer_.elapsed() / 1000.0, stepStartDone_);
  if (estimate && total > 1) {
    QString text = tr("%1 per second").arg(estimate->perSecond, 0, 'f', estimate->perSecond < 10 ? 1 : 0);
    if (estimate->secondsLeft)
      text += tr(", about %1 left").arg(QString::fromStdString(formatDuration(*estimate->secondsLeft)));
    estimate_->setText(text);
  } else {
    estimate_->clear();
  }
}

void LoadingPanel::end() { hide(); }

QString LoadingPanel::text() const {
  QStringList lines{heading_->text()};
  for (const QLabel* label : {note_, step_})
    if (!label->text().isEmpty()) lines << label->text();
  if (bar_->maximum() > 0) lines << bar_->text();
  if (!estimate_->text().isEmpty()) lines << estimate_->text();
  return lines.join('\n');
}

bool LoadingPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == parent() && event->type() == QEvent::Resize) recentre();
  return QFrame::eventFilter(watched, event);
}

void LoadingPanel::recentre() {
  const QWidget* over = parentWidget();
  setFixedWidth(std::clamp(over->width() - 32, 240, 460)); // inside a narrow view too
  adjustSize();
  move((over->width() - width()) / 2, (over->height() - height()) / 3);
}

} // namespace mensura::ui
