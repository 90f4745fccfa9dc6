#include "ui/OpenTarget.h"

#include "core/io/MeshFile.h"
#include "core/io/ModelFile.h"

#include <QDir>
#include <QFileInfo>
#include <QObject>

namespace mensura::ui {

OpenTarget classifyOpenTarget(const QString& path) {
  const QFileInfo info(path);
  if (info.isDir())
    return {QDir(path).exists("manifest.json") ? OpenKind::TrainingSet : OpenKind::Unknown, path};
  if (info.fileName() == "manifest.json") return {OpenKind::TrainingSet, info.path()};
  const QString name = info.fileName().toLower();
  if (name.endsWith(modelFileExtension)) return {OpenKind::Model, path};
  if (name.endsWith(".json")) return {OpenKind::Design, path};
  const std::optional<MeshFormat> mesh = meshFormatOf(path.toStdString());
  if (mesh && *mesh != MeshFormat::Glb) return {OpenKind::ReferenceMesh, path};
  return {OpenKind::Unknown, path};
}

QString describe(OpenKind kind) {
  switch (kind) {
  case OpenKind::TrainingSet:
    return QObject::tr("a training-set folder");
  case OpenKind::Model:
    return QObject::tr("a model");
  case OpenKind::Design:
    return QObject::tr("a design");
  case OpenKind::ReferenceMesh:
    return QObject::tr("a reference mesh");
  case OpenKind::Unknown:
    break;
  }
  return QObject::tr("nothing Mensura opens");
}

} // namespace mensura::ui
