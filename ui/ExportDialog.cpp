#include "ui/ExportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>

namespace mensura::ui {
namespace {

struct Format {
  const char* extension;
  const char* name;
};
constexpr Format formats[] = {{"glb", "glTF 2.0 binary (.glb): Blender, game engines, the web"},
                              {"stl", "STL, binary (.stl): CAD, 3D printing"},
                              {"obj", "Wavefront OBJ (.obj): garment CAD, most tools"},
                              {"ply", "PLY (.ply): MeshLab, F3D, point-cloud tools"}};

bool isGltf(const QString& extension) { return extension == "glb"; }
bool hasColours(const QString& extension) { return extension != "stl"; }

} // namespace

ExportDialog::ExportDialog(QWidget* parent, bool coloursShown, bool wantColours,
                           const QString& setUp)
    : QDialog(parent), coloursShown_(coloursShown) {
  setWindowTitle(tr("Export the body"));
  QSettings settings;
  auto* form = new QFormLayout;

  auto* fileRow = new QHBoxLayout;
  file_ = new QLineEdit(this);
  auto* browse = new QPushButton(tr("Browse") + QString::fromUtf8("\u2026"), this);
  connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
  fileRow->addWidget(file_, 1);
  fileRow->addWidget(browse);
  form->addRow(tr("File"), fileRow);

  format_ = new QComboBox(this);
  for (const Format& f : formats) format_->addItem(tr(f.name), QString(f.extension));
  form->addRow(tr("Format"), format_);

  unit_ = new QComboBox(this);
  for (const auto& [unit, text] :
       {std::pair{LengthUnit::Millimetre, tr("millimetres (mm)")},
        std::pair{LengthUnit::Centimetre, tr("centimetres (cm)")},
        std::pair{LengthUnit::Metre, tr("metres (m)")}, std::pair{LengthUnit::Inch, tr("inches (in)")}})
    unit_->addItem(text, int(unit));
  form->addRow(tr("Unit"), unit_);

  up_ = new QComboBox(this);
  up_->addItem(tr("As the training set has it (%1 up)").arg(setUp), int(ExportUp::AsIs));
  up_->addItem(tr("Y up, front +Z (glTF, Maya, game engines)"), int(ExportUp::Y));
  up_->addItem(tr("Z up, front -Y (Blender, CAD)"), int(ExportUp::Z));
  form->addRow(tr("Up axis"), up_);

  normals_ = new QCheckBox(tr("Vertex normals (smooth shading in other tools)"), this);
  form->addRow(QString(), normals_);
  colours_ = new QCheckBox(tr("The colour map as vertex colours"), this);
  form->addRow(QString(), colours_);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  form->addRow(QString(), note_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);

  unit_->setCurrentIndex(std::max(0, unit_->findData(settings.value("export/unit", 0).toInt())));
  up_->setCurrentIndex(std::max(0, up_->findData(settings.value("export/up", 0).toInt())));
  normals_->setChecked(settings.value("export/normals", true).toBool());
  colours_->setChecked(wantColours && coloursShown);
  const QString extension = settings.value("export/format", "glb").toString();
  format_->setCurrentIndex(std::max(0, format_->findData(extension)));
  file_->setText(QDir::home().filePath("body." + format_->currentData().toString()));
  connect(format_, &QComboBox::currentIndexChanged, this, &ExportDialog::onFormatChanged);
  connect(file_, &QLineEdit::textEdited, this, [this](const QString& text) {
    const int i = format_->findData(QFileInfo(text).suffix().toLower());
    if (i >= 0 && i != format_->currentIndex()) format_->setCurrentIndex(i);
  });
  onFormatChanged();
}

std::optional<ExportChoice> ExportDialog::ask(QWidget* parent, bool coloursShown,
                                              bool wantColours, const QString& setUp) {
  ExportDialog dialog(parent, coloursShown, wantColours, setUp);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  return dialog.choice();
}

void ExportDialog::onFormatChanged() {
  const QString extension = format_->currentData().toString();
  // The file name follows the format.
  const QFileInfo info(file_->text());
  if (!file_->text().isEmpty() && info.suffix().toLower() != extension)
    file_->setText(QDir(info.path()).filePath(info.completeBaseName() + "." + extension));
  const bool gltf = isGltf(extension);
  if (gltf) {
    unit_->setCurrentIndex(unit_->findData(int(LengthUnit::Metre)));
    up_->setCurrentIndex(up_->findData(int(ExportUp::Y)));
  }
  unit_->setEnabled(!gltf);
  up_->setEnabled(!gltf);
  normals_->setEnabled(extension != "stl"); // STL stores a normal per facet anyway
  colours_->setEnabled(coloursShown_ && hasColours(extension));
  note_->setText(gltf ? tr("glTF is always in metres with Y up (its specification).")
                 : !coloursShown_ ? tr("Choose a colour map to export it as vertex colours.")
                                  : QString());
}

void ExportDialog::browse() {
  const QString f = QFileDialog::getSaveFileName(
      this, tr("Export the body"), file_->text(),
      tr("glTF binary (*.glb);;STL (*.stl);;OBJ (*.obj);;PLY (*.ply)"),
      nullptr, QFileDialog::DontConfirmOverwrite);
  if (!f.isEmpty()) setFile(f);
}

void ExportDialog::setFile(const QString& file) {
  file_->setText(file);
  const int i = format_->findData(QFileInfo(file).suffix().toLower());
  if (i >= 0) format_->setCurrentIndex(i);
  onFormatChanged();
}

void ExportDialog::setUnit(LengthUnit unit) { unit_->setCurrentIndex(unit_->findData(int(unit))); }
void ExportDialog::setUp(ExportUp up) { up_->setCurrentIndex(up_->findData(int(up))); }

ExportChoice ExportDialog::choice() const {
  ExportChoice c;
  c.file = file_->text();
  c.options.unit = static_cast<LengthUnit>(unit_->currentData().toInt());
  c.options.up = static_cast<ExportUp>(up_->currentData().toInt());
  c.options.normals = normals_->isChecked() && normals_->isEnabled();
  c.colours = colours_->isChecked() && colours_->isEnabled();
  return c;
}

void ExportDialog::accept() {
  if (file_->text().trimmed().isEmpty()) return;
  QSettings settings;
  settings.setValue("export/format", format_->currentData());
  settings.setValue("export/unit", unit_->currentData());
  settings.setValue("export/up", up_->currentData());
  settings.setValue("export/normals", normals_->isChecked());
  QDialog::accept();
}

} // namespace mensura::ui
