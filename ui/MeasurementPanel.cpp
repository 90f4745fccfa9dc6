#include "ui/MeasurementPanel.h"

#include "render/ColourMaps.h"
#include "ui/DisplayValue.h"
#include "ui/Icons.h"
#include "core/io/MeasurementTargetsFile.h"

#include <QAbstractScrollArea>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QToolTip>
#include <QVBoxLayout>

#include <cmath>

namespace mensura::ui {

namespace {
QString groupTitle(MeasurementGroup g) {
  switch (g) {
  case MeasurementGroup::Heights:
    return QObject::tr("Heights");
  case MeasurementGroup::Lengths:
    return QObject::tr("Lengths");
  case MeasurementGroup::Circumferences:
    return QObject::tr("Circumferences");
  case MeasurementGroup::Breadths:
    return QObject::tr("Breadths");
  case MeasurementGroup::Mass:
    return QObject::tr("Weight");
  }
  return {};
}

QString cssColour(const render::Rgb& c) {
  return QString("rgb(%1,%2,%3)").arg(c[0]).arg(c[1]).arg(c[2]);
}
} // namespace

MeasurementRow::MeasurementRow(DesignSession& session, int index, QWidget* parent)
    : QWidget(parent), session_(session), index_(index) {
  const MeasurementDefinition& d = session.definition(index);
  setObjectName(QString::fromStdString(d.name));
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  layout->setHorizontalSpacing(4);
  layout->setVerticalSpacing(0);

  name_ = new QLabel(QString::fromStdString(d.label), this);
  name_->setToolTip(QString::fromStdString(d.name));
  badge_ = new QLabel(this);
  badge_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  badge_->setMinimumWidth(150);
  flag_ = new QLabel(QString::fromUtf8("\u26a0"), this);
  flag_->setToolTip(tr("Beyond 4 SD of the training population: the body may look unrealistic"));
  flag_->setStyleSheet("color: rgb(200,120,0); font-weight: bold;");
  flag_->hide();
  percentile_ = new QLabel(this);
  percentile_->setStyleSheet("color: rgb(90,90,90);");
  percentile_->setObjectName("percentile");
  QFont small = percentile_->font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  percentile_->setFont(small);

  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, sliderSteps);
  slider_->setPageStep(sliderSteps / 20);
  spin_ = new QDoubleSpinBox(this);
  spin_->setKeyboardTracking(false); // a typed value applies on Enter or when leaving the box
  spin_->setRange(1.0, 1e5);         // anything positive the user types is accepted
  spin_->setMinimumWidth(90);
  spin_->setAccelerated(true);

  pin_ = new QToolButton(this);
  pin_->setCheckable(true);
  pin_->setIcon(pinIcon());
  pin_->setToolTip(
      tr("Pinned: this measurement is a target. Unpinned: inferred from the pinned ones"));
  pin_->setAutoRaise(true);
  reset_ = new QToolButton(this);
  reset_->setText(QString::fromUtf8("\u21BA"));
  reset_->setToolTip(tr("Reset: unpin, and let the value be inferred"));
  reset_->setAutoRaise(true);

  layout->addWidget(name_, 0, 0, 1, d.isMass() ? 1 : 2);
  if (d.isMass()) {
    bmi_ = new QLabel(this);
    bmi_->setObjectName("bmi");
    bmi_->setStyleSheet("color: rgb(90,90,90); padding-left: 8px;");
    bmi_->setToolTip(tr("Body mass index: weight in kg over the square of stature in m. WHO's "
                        "adult classes: under 18.5 underweight, to 25 normal, to 30 "
                        "overweight, 30 and over obese. It says nothing of build: a muscular "
                        "body can be \"overweight\"."));
    layout->addWidget(bmi_, 0, 1);
  }
  layout->addWidget(flag_, 0, 2);
  layout->addWidget(percentile_, 2, 0, 1, 6);
  layout->addWidget(badge_, 0, 3, 1, 3);
  layout->addWidget(slider_, 1, 0, 1, 3);
  layout->addWidget(spin_, 1, 3);
  layout->addWidget(pin_, 1, 4);
  layout->addWidget(reset_, 1, 5);
  layout->setColumnStretch(1, 1);

  // In a scrolling list the wheel scrolls: a slider or spin box takes wheel edits only once it
  // has the focus from a click or the keyboard, never from the wheel itself (Qt's guidance for
  // widgets in scroll areas).
  slider_->setFocusPolicy(Qt::StrongFocus);
  spin_->setFocusPolicy(Qt::StrongFocus);
  for (QWidget* w : std::initializer_list<QWidget*>{slider_, spin_, pin_, reset_})
    w->installEventFilter(this);

  connect(slider_, &QSlider::sliderPressed, this, [this] {
    static int key = 0;
    dragKey_ = ++key;
  });
  connect(slider_, &QSlider::sliderReleased, this, [this] { dragKey_ = 0; });
  connect(slider_, &QSlider::valueChanged, this, &MeasurementRow::onSlider);
  connect(spin_, &QDoubleSpinBox::valueChanged, this, &MeasurementRow::onSpin);
  connect(pin_, &QToolButton::toggled, this, [this](bool on) {
    if (updating_) return;
    session_.setTarget(index_, on ? std::optional<double>(shownValue()) : std::nullopt);
  });
  connect(reset_, &QToolButton::clicked, this,
          [this] { session_.setTarget(index_, std::nullopt); });
  refresh();
}

int MeasurementRow::sliderPosition(double mm) const {
  const MeasurementRange& r = session_.range(index_);
  const double t = (mm - r.low) / (r.high - r.low);
  return static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * sliderSteps));
}

double MeasurementRow::sliderValue(int position) const {
  const MeasurementRange& r = session_.range(index_);
  return r.low + (r.high - r.low) * position / double(sliderSteps);
}

void MeasurementRow::onSlider(int position) {
  if (updating_) return;
  session_.setTarget(index_, sliderValue(position), dragKey_);
}

void MeasurementRow::onSpin(double value) {
  if (updating_) return;
  const DisplayScale scale = displayScale(session_.definition(index_), session_.unit());
  const double stored = value / scale.perStored;
  // A value the spin box shows rounded must not re-pin at the rounded value by itself.
  if (const auto& t = session_.targets()[std::size_t(index_)];
      t && std::abs(*t * scale.perStored - value) < 0.5 * std::pow(10.0, -spin_->decimals()))
    return;
  if (const QString why = session_.targetProblem(index_, stored); !why.isEmpty()) {
    // Refused, as the CLI and design files refuse it: say why where it was typed, and show the
    // value that holds.
    QToolTip::showText(spin_->mapToGlobal(QPoint(0, spin_->height())), why, spin_);
    refresh();
    return;
  }
  session_.setTarget(index_, stored);
}

void MeasurementRow::refresh() {
  updating_ = true;
  const LengthUnit unit = session_.unit();
  const auto& target = session_.targets()[std::size_t(index_)];
  const double value = shownValue();
  const MeasurementDefinition& d = session_.definition(index_);
  const DisplayScale scale = displayScale(d, unit);
  spin_->setDecimals(scale.decimals);
  spin_->setSuffix(" " + scale.symbol);
  spin_->setSingleStep(d.isMass() ? 0.5 : unit == LengthUnit::Millimetre ? 1.0 : 0.1);
  spin_->setRange(1.0 * scale.perStored, 1e5 * scale.perStored);
  spin_->setValue(value * scale.perStored);
  if (!slider_->isSliderDown()) slider_->setValue(sliderPosition(value));
  pin_->setChecked(target.has_value());
  reset_->setEnabled(target.has_value());
  QFont font = spin_->font();
  font.setItalic(!target);
  spin_->setFont(font);
  spin_->setToolTip(target ? tr("Target") : tr("Inferred from the pinned measurements"));

  const MeasurementRange& r = session_.range(index_);
  flag_->setVisible(target && !r.contains(*target));

  refreshPercentile(value);
  if (bmi_) {
    const int stature = session_.indexOf("stature");
    bmi_->setText(stature < 0 ? QString()
                              : formatBodyMassIndex(value, session_.currentValue(stature)));
  }
  if (const auto& result = session_.result()) {
    const MeasurementOutcome& o = result->result.measurements[std::size_t(index_)];
    if (target && (o.inferred || o.target != *target)) {
      // The result is of an older target: say so at once rather than show its error.
      badge_->setText(QString("<span style=\"color:gray;\">%1</span>").arg(tr("predicting\u2026")));
      badge_->setToolTip(tr("The body for this value is being predicted"));
    } else if (target) {
      const double error = o.achieved - o.target;
      const render::Rgb c = render::errorColour(error);
      badge_->setText(QString("%1  <span style=\"background:%2; color:white; border-radius:3px;\">"
                              "&nbsp;%3&nbsp;</span>")
                          .arg(formatValue(d, o.achieved, unit), cssColour(c),
                               formatSignedValue(d, error, unit)));
      badge_->setToolTip(tr("Achieved %1, error %2")
                             .arg(formatValue(d, o.achieved, unit), formatSignedValue(d, error, unit, 1)));
    } else {
      badge_->setText(
          QString("<span style=\"color:gray;\">%1</span>").arg(formatValue(d, o.achieved, unit)));
      badge_->setToolTip(tr("Not a target: the body's measurement"));
    }
  } else {
    badge_->setText(QString());
  }
  updating_ = false;
}

void MeasurementRow::refreshPercentile(double value) {
  const MeasurementDefinition& d = session_.definition(index_);
  const std::string column = ansurColumnOf(d);
  const AnsurGroup group = session_.populationSex();
  const auto p = session_.percentile(index_, value);
  if (!p) {
    percentile_->clear();
    percentile_->setToolTip(QString());
  } else {
    const double low = *ansurQuantile(group, column, 0), high = *ansurQuantile(group, column, 100);
    const LengthUnit unit = session_.unit();
    const QString who = group == AnsurGroup::Female ? tr("women")
                        : group == AnsurGroup::Male ? tr("men")
                                                    : tr("women and men");
    // Whole units are enough for the range: it only places the value among people.
    const DisplayScale scale = displayScale(d, unit);
    const int decimals = unit == LengthUnit::Inch ? 1 : 0;
    const QString range = QString("%1\u2013%2 %3")
                              .arg(low * scale.perStored, 0, 'f', decimals)
                              .arg(high * scale.perStored, 0, 'f', decimals)
                              .arg(scale.symbol);
    percentile_->setText(tr("P%1 of ANSUR II %2 \u00b7 %3").arg(std::lround(*p)).arg(who, range));
    percentile_->setToolTip(
        tr("%1 of ANSUR II %2 (%3 US Army personnel measured in 2012) are below this value; "
           "P50 is the median. The range is ANSUR's smallest to largest.")
            .arg(QString::number(*p, 'f', 0) + " %", who)
            .arg(ansurPercentileCount(group)));
  }
}

void MeasurementRow::setHighlighted(bool on) {
  setAutoFillBackground(on);
  QPalette p = palette();
  p.setColor(QPalette::Window,
             on ? QColor(255, 244, 200) : parentWidget()->palette().color(QPalette::Window));
  setPalette(p);
}

bool MeasurementRow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::FocusIn) emit highlightRequested(index_);
  if (event->type() == QEvent::Wheel && (watched == slider_ || watched == spin_) &&
      !static_cast<QWidget*>(watched)->hasFocus()) {
    // Not for the widget: the list it is in scrolls.
    for (QWidget* w = parentWidget(); w; w = w->parentWidget())
      if (auto* list = qobject_cast<QAbstractScrollArea*>(w)) {
        QCoreApplication::sendEvent(list->viewport(), event);
        return true;
      }
    event->ignore();
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

void MeasurementRow::enterEvent(QEnterEvent* event) {
  emit highlightRequested(index_);
  QWidget::enterEvent(event);
}

void MeasurementRow::leaveEvent(QEvent* event) {
  emit highlightReleased(index_);
  QWidget::leaveEvent(event);
}

MeasurementPanel::MeasurementPanel(DesignSession& session, QWidget* parent)
    : QScrollArea(parent), session_(session) {
  setWidgetResizable(true);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setMinimumWidth(400);
  connect(&session_, &DesignSession::modelChanged, this, &MeasurementPanel::rebuild);
  connect(&session_, &DesignSession::targetChanged, this, [this](int i) {
    if (MeasurementRow* r = row(i)) r->refresh();
    if (i != session_.indexOf("stature")) return;
    for (MeasurementRow* r : rows_) // a weight's BMI reads the stature
      if (r && r->bodyMassIndexLabel()) r->refresh();
  });
  // The inferred values and badges of every row change with each result.
  connect(&session_, &DesignSession::resultChanged, this, &MeasurementPanel::refreshAll);
  connect(&session_, &DesignSession::unitChanged, this, &MeasurementPanel::refreshAll);
  connect(&session_, &DesignSession::populationSexChanged, this, &MeasurementPanel::refreshAll);
  rebuild();
}

MeasurementRow* MeasurementPanel::row(int index) const {
  return index >= 0 && index < rowCount() ? rows_[std::size_t(index)] : nullptr;
}

void MeasurementPanel::rebuild() {
  rows_.clear();
  focused_ = highlighted_ = -1;
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  rows_.assign(std::size_t(session_.count()), nullptr);
  // Weight first: with stature it is what designers set before anything else.
  for (const MeasurementGroup g : {MeasurementGroup::Mass, MeasurementGroup::Heights,
                                   MeasurementGroup::Lengths, MeasurementGroup::Circumferences,
                                   MeasurementGroup::Breadths}) {
    bool any = false;
    for (int i = 0; i < session_.count(); ++i) {
      if (session_.definition(i).group != g) continue;
      if (!any) {
        auto* title = new QLabel("<b>" + groupTitle(g) + "</b>", content);
        title->setContentsMargins(6, 10, 6, 2);
        layout->addWidget(title);
        any = true;
      }
      auto* r = new MeasurementRow(session_, i, content);
      connect(r, &MeasurementRow::highlightRequested, this, [this](int index) {
        if (MeasurementRow* row = this->row(index);
            row && row->isAncestorOf(QApplication::focusWidget()))
          focused_ = index;
        setHighlight(index);
      });
      connect(r, &MeasurementRow::highlightReleased, this, [this](int) { setHighlight(focused_); });
      rows_[std::size_t(i)] = r;
      layout->addWidget(r);
    }
  }
  layout->addStretch(1);
  setWidget(content);
  emit highlightChanged(-1);
}

void MeasurementPanel::refreshAll() {
  for (MeasurementRow* r : rows_)
    r->refresh();
}

void MeasurementPanel::setHighlight(int index) {
  if (index == highlighted_) return;
  if (MeasurementRow* old = row(highlighted_)) old->setHighlighted(false);
  highlighted_ = index;
  if (MeasurementRow* r = row(index)) r->setHighlighted(true);
  emit highlightChanged(index);
}

void MeasurementPanel::focusRow(int index) {
  MeasurementRow* r = row(index);
  if (!r) return;
  ensureWidgetVisible(r);
  r->spinBox()->setFocus(Qt::OtherFocusReason);
  r->spinBox()->selectAll();
  focused_ = index;
  setHighlight(index);
}

} // namespace mensura::ui
