#include "ui/ErrorTable.h"

#include "render/ColourMaps.h"
#include "ui/DisplayValue.h"

#include <QHeaderView>

#include <cmath>

namespace mensura::ui {

namespace {
// A cell that sorts by its number, not by its text.
class NumberItem : public QTableWidgetItem {
public:
  NumberItem(double value, const QString& text) : QTableWidgetItem(text) {
    setData(Qt::UserRole, value);
    setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
  bool operator<(const QTableWidgetItem& other) const override {
    return data(Qt::UserRole).toDouble() < other.data(Qt::UserRole).toDouble();
  }
};
} // namespace

ErrorTable::ErrorTable(DesignSession& session, QWidget* parent)
    : QTableWidget(parent), session_(session) {
  setColumnCount(ColumnCount);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  verticalHeader()->hide();
  // Every column as wide as its contents, so that no name is cut ("Lower leg length, left"
  // and "..., right" differ only at the end); a narrow dock scrolls sideways instead.
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setStretchLastSection(true);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  setWordWrap(false);
  setTextElideMode(Qt::ElideNone);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
  setAlternatingRowColors(true);
  // Catalogue order until the user clicks a column header.
  setSortingEnabled(true);
  horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
  connect(&session_, &DesignSession::resultChanged, this, &ErrorTable::refresh);
  connect(&session_, &DesignSession::unitChanged, this, &ErrorTable::refresh);
  connect(&session_, &DesignSession::modelChanged, this, &ErrorTable::refresh);
  // One click on a row goes to its slider.
  connect(this, &QTableWidget::cellClicked, this, [this](int row, int) {
    if (QTableWidgetItem* it = item(row, Name))
      emit measurementActivated(it->data(Qt::UserRole).toInt());
  });
  refresh();
}

int ErrorTable::rowOf(int index) const {
  for (int r = 0; r < rowCount(); ++r)
    if (item(r, Name) && item(r, Name)->data(Qt::UserRole).toInt() == index) return r;
  return -1;
}

void ErrorTable::refresh() {
  const LengthUnit unit = session_.unit();
  const QString u = symbol(unit);
  // Two-line headers keep the number columns narrow, so the names are readable in the dock.
  setHorizontalHeaderLabels({tr("Measurement"), tr("Target\n(%1)").arg(u),
                             tr("Achieved\n(%1)").arg(u), tr("Error\n(%1)").arg(u),
                             tr("Error\n(%)"), tr("Source")});
  const auto result = session_.result();
  const bool sorting = isSortingEnabled();
  setSortingEnabled(false);
  // Column widths follow the contents, but measured once at the end: in ResizeToContents mode
  // every setItem measured every cell of its column again, about 20 ms of GUI thread per
  // refresh with 31 rows, at each intermediate shape while a slider is dragged.
  horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  const auto fitColumns = [&] {
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    setSortingEnabled(sorting);
  };
  setRowCount(result ? session_.count() : 0);
  worst_ = -1;
  if (!result) {
    fitColumns();
    return;
  }

  double worstError = -1;
  bool worstPinned = false;
  for (int i = 0; i < session_.count(); ++i) {
    const MeasurementOutcome& o = result->result.measurements[std::size_t(i)];
    const double error = o.achieved - o.target;
    const bool pinned = !o.inferred;
    const MeasurementDefinition& d = session_.definition(i);
    // Pinned measurements are what the designer asked for: the worst of those is the one to fix.
    // Compared as lengths, so that kilograms never outweigh millimetres by their number.
    const double miss = std::abs(lengthEquivalent(d, o.achieved) - lengthEquivalent(d, o.target));
    if ((pinned && !worstPinned) || (pinned == worstPinned && miss > worstError)) {
      worst_ = i;
      worstError = miss;
      worstPinned = pinned;
    }
    // The headers give the length unit; a mass says its own in every cell.
    const bool withUnit = d.isMass();
    auto* name = new QTableWidgetItem(QString::fromStdString(d.label));
    name->setData(Qt::UserRole, i);
    name->setToolTip(QString::fromStdString(d.name));
    setItem(i, Name, name);
    // An inferred value is an expectation, ± its conditional SD: orange where the body is
    // further from it than that, so that pinning the displayed value would move the body.
    const bool missesExpectation = !pinned && std::abs(error) > o.inferredSd;
    auto* target = new NumberItem(
        o.target, pinned ? formatValue(d, o.target, unit, withUnit)
                         : formatValue(d, o.target, unit, false) + " ± " +
                               formatValue(d, o.inferredSd, unit, withUnit));
    if (!pinned)
      target->setToolTip(tr("Inferred: what bodies with the set measurements have on average, "
                            "± their standard deviation"));
    setItem(i, Target, target);
    setItem(i, Achieved, new NumberItem(o.achieved, formatValue(d, o.achieved, unit, withUnit)));
    auto* e = new NumberItem(std::abs(error), formatSignedValue(d, error, unit, 0, withUnit));
    if (pinned) {
      const render::Rgb c = render::errorColour(error);
      e->setForeground(QColor(c[0], c[1], c[2]).darker(130));
    } else if (missesExpectation) {
      e->setForeground(QColor(200, 110, 0));
      e->setToolTip(tr("Further from the expectation than its standard deviation"));
    }
    setItem(i, ErrorMm, e);
    const double percent = o.target > 0 ? 100.0 * error / o.target : 0.0;
    setItem(i, ErrorPercent, new NumberItem(std::abs(percent), formatSigned(percent, 2)));
    setItem(i, Source, new QTableWidgetItem(pinned ? tr("set") : tr("inferred")));
  }
  if (worst_ >= 0) {
    for (int c = 0; c < ColumnCount; ++c) {
      QTableWidgetItem* it = item(worst_, c);
      QFont f = it->font();
      f.setBold(true);
      it->setFont(f);
      it->setBackground(QColor(255, 225, 215));
      it->setToolTip(tr("The largest error"));
    }
  }
  fitColumns();
}

} // namespace mensura::ui
