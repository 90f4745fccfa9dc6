#pragma once
// The sliders: one row per measurement, grouped (heights, lengths, circumferences, breadths).
// A row has a slider and a spin box in the current unit, a pin (pinned = a target is set;
// unpinned = the value is inferred from the pinned ones and shown), a reset, and a badge with
// the achieved value and its error. Slider ranges are the training mean +- 4 SD; the spin box
// takes values beyond them, which are flagged, never refused. Focusing or hovering a row
// highlights its measurement in the viewport. The mouse wheel scrolls the list; it edits a
// slider or spin box only after a click has given it the focus. Beside the name: the value's
// percentile among real people of the population's sex (ANSUR II) with ANSUR's minimum and
// maximum.

#include "ui/DesignSession.h"

#include <QScrollArea>

#include <vector>

class QDoubleSpinBox;
class QLabel;
class QSlider;
class QToolButton;
class QVBoxLayout;

namespace mensura::ui {

class MeasurementRow : public QWidget {
  Q_OBJECT
public:
  MeasurementRow(DesignSession& session, int index, QWidget* parent = nullptr);

  int index() const { return index_; }
  QSlider* slider() const { return slider_; }
  QDoubleSpinBox* spinBox() const { return spin_; }
  QToolButton* pinButton() const { return pin_; }
  QToolButton* resetButton() const { return reset_; }
  QLabel* badge() const { return badge_; }
  QLabel* percentileLabel() const { return percentile_; }
  QLabel* bodyMassIndexLabel() const { return bmi_; } // null but on a body mass's row

  // Shows the session's target (or the inferred value) and the latest result.
  void refresh();
  void setHighlighted(bool on);

signals:
  void highlightRequested(int index); // focus or hover entered the row
  void highlightReleased(int index);  // hover left the row

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  double shownValue() const { return session_.currentValue(index_); }
  int sliderPosition(double mm) const;
  double sliderValue(int position) const;
  void onSlider(int position);
  void onSpin(double value);
  void refreshPercentile(double value);

  DesignSession& session_;
  int index_;
  QLabel* name_ = nullptr;
  QSlider* slider_ = nullptr;
  QDoubleSpinBox* spin_ = nullptr;
  QToolButton* pin_ = nullptr;
  QToolButton* reset_ = nullptr;
  QLabel* badge_ = nullptr;
  QLabel* flag_ = nullptr;
  QLabel* percentile_ = nullptr;
  QLabel* bmi_ = nullptr;
  bool updating_ = false;
  int dragKey_ = 0;
};

class MeasurementPanel : public QScrollArea {
  Q_OBJECT
public:
  explicit MeasurementPanel(DesignSession& session, QWidget* parent = nullptr);

  MeasurementRow* row(int index) const;
  int rowCount() const { return static_cast<int>(rows_.size()); }
  // Scrolls to the row and puts the keyboard focus in its spin box.
  void focusRow(int index);

signals:
  // The measurement to highlight in the viewport (-1: none).
  void highlightChanged(int index);

private:
  void rebuild();
  void refreshAll();
  void setHighlight(int index);

  DesignSession& session_;
  std::vector<MeasurementRow*> rows_;
  int focused_ = -1; // the row with the keyboard focus
  int highlighted_ = -1;
};

// Slider steps across a measurement's range.
inline constexpr int sliderSteps = 1000;

} // namespace mensura::ui
