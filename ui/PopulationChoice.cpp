#include "ui/PopulationChoice.h"

#include "ui/BuiltInPopulation.h"

#include <QButtonGroup>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QVBoxLayout>

namespace mensura::ui {

bool isMakeHumanDataFolder(const QString& folder) {
  const QDir dir(folder);
  return !folder.isEmpty() && QFileInfo(dir.filePath("base.obj")).isFile() &&
         QFileInfo(dir.filePath("targets")).isDir();
}

QStringList makeHumanCandidateFolders(const QString& home) {
  const QDir h(home);
  QStringList places = {h.filePath("makehuman"),
                        h.filePath("makehuman/v1py3"),
                        h.filePath("makehuman/v1"),
                        h.filePath("Documents/makehuman"),
                        h.filePath("Documents/makehuman/v1py3"),
                        h.filePath("Documents/makehuman/v1"),
                        "/usr/share/makehuman",
                        "/usr/local/share/makehuman",
                        "/opt/makehuman"};
  QStringList candidates;
  for (const QString& p : places) candidates << p << QDir(p).filePath("data");
  return candidates;
}

QStringList findMakeHumanFolders(const QStringList& candidates) {
  QStringList found;
  for (const QString& c : candidates)
    if (isMakeHumanDataFolder(c)) {
      const QString canonical = QFileInfo(c).canonicalFilePath();
      if (!found.contains(canonical)) found << canonical;
    }
  return found;
}

std::optional<ModelSource> rememberedPopulation() {
  QSettings settings;
  const QString kind = settings.value("population/kind").toString();
  if (kind == "builtin")
    return ModelSource{ModelSource::Kind::BuiltIn, {},
                       sexMixFromString(settings.value("population/sex").toString())
                           .value_or(synth::SexMix::Mixed)};
  if (kind == "makehuman") {
    const QString path = settings.value("population/path").toString();
    if (isMakeHumanDataFolder(path)) return ModelSource{ModelSource::Kind::MakeHuman, path};
  }
  return std::nullopt;
}

void rememberPopulation(const ModelSource& source) {
  QSettings settings;
  if (source.kind == ModelSource::Kind::BuiltIn) {
    settings.setValue("population/kind", "builtin");
    settings.setValue("population/sex", toSettingsString(source.sex));
  } else if (source.kind == ModelSource::Kind::MakeHuman) {
    settings.setValue("population/kind", "makehuman");
    settings.setValue("population/path", source.path);
  }
}

PopulationDialog::PopulationDialog(const QStringList& makeHumanFolders, const ModelSource& current,
                                   QWidget* parent)
    : QDialog(parent), folders_(makeHumanFolders) {
  setWindowTitle(tr("Choose a population"));
  setObjectName("populationDialog");
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(
      tr("<b>Which bodies should the designer start from?</b><br>Sliders, percentiles and "
         "presets refer to this population. You can change it later in the File menu."),
      this));
  group_ = new QButtonGroup(this);
  int id = 0;
  const auto add = [&](const QString& text, bool checked) {
    auto* b = new QRadioButton(text, this);
    b->setChecked(checked);
    group_->addButton(b, id++);
    layout->addWidget(b);
  };
  const bool builtIn = current.kind == ModelSource::Kind::BuiltIn;
  add(tr("Built-in synthetic women (ANSUR II statistics)"), builtIn && current.sex == synth::SexMix::Female);
  add(tr("Built-in synthetic men (ANSUR II statistics)"), builtIn && current.sex == synth::SexMix::Male);
  add(tr("Built-in synthetic women and men"), builtIn && current.sex == synth::SexMix::Mixed);
  for (const QString& f : folders_)
    add(tr("MakeHuman bodies from %1").arg(QDir::toNativeSeparators(f)),
        current.kind == ModelSource::Kind::MakeHuman && current.path == f);
  if (folders_.isEmpty()) {
    auto* none = new QLabel(tr("<i>No MakeHuman 1.x data folder was found in the usual places "
                               "(~/makehuman, ~/Documents/makehuman/v1py3/data, "
                               "/usr/share/makehuman).</i>"),
                            this);
    none->setWordWrap(true);
    layout->addWidget(none);
  }
  add(tr("MakeHuman bodies from another folder:"), false);
  auto* otherLine = new QHBoxLayout;
  otherFolder_ = new QLineEdit(this);
  otherFolder_->setPlaceholderText(tr("a MakeHuman data folder with base.obj and targets/"));
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("MakeHuman data folder"));
    if (d.isEmpty()) return;
    otherFolder_->setText(d);
    group_->button(group_->buttons().size() - 1)->setChecked(true);
  });
  otherLine->addWidget(otherFolder_, 1);
  otherLine->addWidget(browse);
  layout->addLayout(otherLine);
  if (!group_->checkedButton()) group_->button(2)->setChecked(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    const ModelSource c = choice();
    if (c.kind == ModelSource::Kind::MakeHuman && !isMakeHumanDataFolder(c.path)) {
      otherFolder_->setStyleSheet("border: 1px solid rgb(200,60,0);");
      otherFolder_->setToolTip(tr("Not a MakeHuman data folder: base.obj and targets/ are missing"));
      return;
    }
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

ModelSource PopulationDialog::choice() const {
  const int id = group_->checkedId();
  if (id == 0) return {ModelSource::Kind::BuiltIn, {}, synth::SexMix::Female};
  if (id == 1) return {ModelSource::Kind::BuiltIn, {}, synth::SexMix::Male};
  if (id == 2) return {ModelSource::Kind::BuiltIn, {}, synth::SexMix::Mixed};
  const int folder = id - 3;
  if (folder >= 0 && folder < folders_.size())
    return {ModelSource::Kind::MakeHuman, folders_[folder]};
  return {ModelSource::Kind::MakeHuman, otherFolder_->text()};
}

} // namespace mensura::ui
