#include "ui/ManikinDialog.h"

#include "ui/DisplayValue.h"

#include <algorithm>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>

namespace mensura::ui {

namespace {
// The designer's first four, where the model has them.
const char* defaultKeys[] = {"stature", "chest_circumference", "waist_circumference",
                             "buttock_circumference"};
} // namespace

ManikinDialog::ManikinDialog(const LoadedModel& model, LengthUnit unit, QWidget* parent)
    : QDialog(parent), model_(model), unit_(unit) {
  setWindowTitle(tr("Boundary manikins"));
  setObjectName("manikinDialog");
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(
      tr("The bodies on the boundary of the ellipsoid that holds the chosen share of the "
         "population's key measurements (their Gaussian in the training population). A product "
         "that fits them fits that share, as far as those measurements go."),
      this);
  intro->setWordWrap(true);
  layout->addWidget(intro);

  auto* form = new QFormLayout;
  keys_ = new QListWidget(this);
  const Model& m = *model_.model;
  for (int i = 0; i < m.measurementCount(); ++i) {
    const MeasurementDefinition& d = m.measurementSet.measurements[std::size_t(i)];
    auto* item = new QListWidgetItem(QString::fromStdString(d.label), keys_);
    item->setData(Qt::UserRole, i);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    const bool key = std::find_if(std::begin(defaultKeys), std::end(defaultKeys),
                                  [&](const char* n) { return d.name == n; }) != std::end(defaultKeys);
    item->setCheckState(key ? Qt::Checked : Qt::Unchecked);
  }
  keys_->setMaximumHeight(150);
  form->addRow(tr("Key measurements"), keys_);
  coverage_ = new QComboBox(this);
  for (const double c : {0.90, 0.95, 0.99}) coverage_->addItem(QString("%1 %").arg(100 * c), c);
  coverage_->setCurrentIndex(1);
  form->addRow(tr("Coverage"), coverage_);
  layout_ = new QComboBox(this);
  layout_->addItem(tr("Axis ends (2 per key measurement)"), int(ManikinLayout::AxisEnds));
  layout_->addItem(tr("Corners (2 to the power of the key count)"), int(ManikinLayout::Corners));
  form->addRow(tr("Bodies"), layout_);
  auto* folderLine = new QHBoxLayout;
  folder_ = new QLineEdit(QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
                              .filePath("manikins"),
                          this);
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Folder for the manikins"));
    if (!d.isEmpty()) folder_->setText(d);
  });
  folderLine->addWidget(folder_, 1);
  folderLine->addWidget(browse);
  form->addRow(tr("Folder"), folderLine);
  layout->addLayout(form);

  auto* run = new QHBoxLayout;
  generate_ = new QPushButton(tr("Generate and export"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  run->addWidget(generate_);
  run->addWidget(cancel_);
  run->addWidget(progress_, 1);
  layout->addLayout(run);
  connect(generate_, &QPushButton::clicked, this, &ManikinDialog::start);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    if (cancelSource_) cancelSource_->cancel();
  });
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  table_ = new QTableWidget(this);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(table_, 1);
  auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(close);
  resize(720, 640);
}

ManikinDialog::~ManikinDialog() {
  if (cancelSource_) cancelSource_->cancel();
  if (thread_.joinable()) thread_.join();
}

ManikinRequest ManikinDialog::request() const {
  ManikinRequest r;
  for (int row = 0; row < keys_->count(); ++row)
    if (keys_->item(row)->checkState() == Qt::Checked)
      r.keys.push_back(keys_->item(row)->data(Qt::UserRole).toInt());
  r.coverage = coverage_->currentData().toDouble();
  r.layout = static_cast<ManikinLayout>(layout_->currentData().toInt());
  return r;
}

QString ManikinDialog::folder() const {
  return folder_->text();
}
void ManikinDialog::setFolder(const QString& folder) {
  folder_->setText(folder);
}
void ManikinDialog::setCoverage(double coverage) {
  coverage_->setCurrentIndex(std::max(0, coverage_->findData(coverage)));
}
void ManikinDialog::setLayout(ManikinLayout layout) {
  layout_->setCurrentIndex(layout_->findData(int(layout)));
}

void ManikinDialog::start() {
  if (running()) return;
  if (thread_.joinable()) thread_.join();
  const ManikinRequest request = this->request();
  try {
    const ManikinFamily family = manikinTargets(*model_.model, request); // checks the choice
    progress_->setRange(0, int(family.values.rows()));
  } catch (const std::invalid_argument& e) {
    status_->setText(tr("Cannot make this family: %1").arg(e.what()));
    emit done(false, status_->text());
    return;
  }
  progress_->setValue(0);
  status_->setText(tr("Predicting the manikins\u2026"));
  generate_->setEnabled(false);
  cancel_->setEnabled(true);
  written_.clear();
  finished_ = false;
  cancelSource_.emplace();
  const CancellationToken token = cancelSource_->token();
  const std::string folder = folder_->text().toStdString();
  thread_ = std::thread([this, request, token, folder, predictor = model_.predictor,
                         model = model_.model] {
    std::vector<Manikin> manikins;
    QString error;
    try {
      manikins = predictManikins(
          *predictor, request,
          [this](int done, int) {
            QMetaObject::invokeMethod(this, [this, done] { progress_->setValue(done); });
          },
          token);
      writeManikins(folder, *model, manikins, request);
    } catch (const Cancelled&) {
      error = tr("Cancelled");
      manikins.clear();
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
      manikins.clear();
    }
    QMetaObject::invokeMethod(this, [this, manikins = std::move(manikins), error]() mutable {
      finish(std::move(manikins), error);
    });
  });
}

void ManikinDialog::finish(std::vector<Manikin> manikins, QString error) {
  finished_ = true;
  generate_->setEnabled(true);
  cancel_->setEnabled(false);
  if (!error.isEmpty()) {
    status_->setText(error);
    emit done(false, error);
    return;
  }
  const ManikinRequest r = request();
  const Model& m = *model_.model;
  table_->clear();
  table_->setRowCount(int(manikins.size()));
  table_->setColumnCount(int(r.keys.size()) + 2);
  QStringList headers{tr("File"), tr("Placement")};
  for (const int i : r.keys)
    headers << QString::fromStdString(m.measurementSet.measurements[std::size_t(i)].label);
  table_->setHorizontalHeaderLabels(headers);
  for (int b = 0; b < int(manikins.size()); ++b) {
    written_ << QDir(folder()).filePath(QString("manikin-%1.ply").arg(b + 1, 2, 10, QChar('0')));
    table_->setItem(b, 0, new QTableWidgetItem(QFileInfo(written_.back()).fileName()));
    table_->setItem(b, 1, new QTableWidgetItem(QString::fromStdString(manikins[std::size_t(b)].name)));
    for (int k = 0; k < int(r.keys.size()); ++k) {
      const int i = r.keys[std::size_t(k)];
      const MeasurementOutcome& o = manikins[std::size_t(b)].result.measurements[std::size_t(i)];
      table_->setItem(b, k + 2, new QTableWidgetItem(formatValue(
                                    m.measurementSet.measurements[std::size_t(i)], o.achieved, unit_)));
    }
  }
  written_ << QDir(folder()).filePath("manikins.csv");
  status_->setText(tr("Wrote %1 bodies and manikins.csv to %2").arg(manikins.size()).arg(folder()));
  emit done(true, status_->text());
}

} // namespace mensura::ui
