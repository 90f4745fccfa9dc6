#pragma once
// Which population the designer works on: the built-in synthetic one (women, men, or both), or
// MakeHuman bodies imported from a MakeHuman 1.x data folder. The choice is offered on the
// first start and from the File menu, remembered in the settings, and its model is cached like
// the built-in one (ModelLoader).

#include "ui/ModelLoader.h"

#include <QDialog>
#include <QString>
#include <QStringList>

#include <optional>

class QButtonGroup;
class QLineEdit;

namespace mensura::ui {

// A MakeHuman 1.x data folder the importer can read: base.obj and targets/ inside.
bool isMakeHumanDataFolder(const QString& folder);

// Where MakeHuman 1.x keeps its data on Linux, for a home folder: ~/makehuman,
// ~/makehuman/v1py3/data, ~/Documents/makehuman/v1py3/data, ~/Documents/makehuman/data,
// /usr/share/makehuman, /usr/share/makehuman/data, /opt/makehuman/data, ... (each place and its
// data/ subfolder).
QStringList makeHumanCandidateFolders(const QString& home);
// The candidates that are MakeHuman data folders, without duplicates (canonical paths).
QStringList findMakeHumanFolders(const QStringList& candidates);

// The remembered choice ("population/..." in QSettings), or nullopt before the first choice.
std::optional<ModelSource> rememberedPopulation();
void rememberPopulation(const ModelSource& source);

// The dialog: built-in women / men / both, each MakeHuman folder found, or another folder.
class PopulationDialog : public QDialog {
  Q_OBJECT
public:
  PopulationDialog(const QStringList& makeHumanFolders, const ModelSource& current,
                   QWidget* parent = nullptr);
  ModelSource choice() const;

private:
  QButtonGroup* group_ = nullptr;
  QLineEdit* otherFolder_ = nullptr;
  QStringList folders_;
};

} // namespace mensura::ui
