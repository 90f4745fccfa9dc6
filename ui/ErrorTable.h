#pragma once
// The error table: every measurement with its full name, its target, the achieved value and the
// error in the display unit and in %, and its source (set by the designer, or inferred).
// Sortable by any column; the worst pinned measurement is highlighted. A click on a row asks to
// focus that measurement's slider.

#include "ui/DesignSession.h"

#include <QTableWidget>

namespace mensura::ui {

class ErrorTable : public QTableWidget {
  Q_OBJECT
public:
  enum Column { Name, Target, Achieved, ErrorMm, ErrorPercent, Source, ColumnCount };

  explicit ErrorTable(DesignSession& session, QWidget* parent = nullptr);

  // The measurement with the largest |error| among the pinned ones (else among all), or -1.
  int worstMeasurement() const { return worst_; }
  // The table row showing measurement `index` (rows move when sorted), or -1.
  int rowOf(int index) const;

signals:
  void measurementActivated(int index);

private:
  void refresh();
  DesignSession& session_;
  int worst_ = -1;
};

} // namespace mensura::ui
