#include "ui/RecoveryFile.h"

#include "core/common/InputError.h"
#include "core/io/Json.h"
#include "ui/DesignSession.h"

#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardPaths>

namespace mensura::ui {

// ---- RecoveryFile -----------------------------------------------------------------------------

RecoveryFile::RecoveryFile(const QString& folder) {
  if (!QDir().mkpath(folder)) return;
  for (int slot = 0; slot < slotCount && !lock_; ++slot) {
    auto lock =
        std::make_unique<QLockFile>(QDir(folder).filePath(QString("slot-%1.lock").arg(slot)));
    lock->setStaleLockTime(0); // held for the whole session: only a dead owner makes it stale
    // tryLock takes over the lock of a process that is no longer running; removeStaleLockFile
    // covers a dead owner whose process id was reused (it fails while a live owner holds it).
    if (lock->tryLock(0) || (lock->error() == QLockFile::LockFailedError &&
                             lock->removeStaleLockFile() && lock->tryLock(0))) {
      lock_ = std::move(lock);
      path_ = QDir(folder).filePath(QString("recovery-%1.json").arg(slot));
    }
  }
  if (!lock_ || !QFile::exists(path_)) return;
  try {
    leftOver_ = read(path_);
  } catch (const InputError&) {
    QFile::remove(path_ + ".bad");
    QFile::rename(path_, path_ + ".bad");
  }
}

RecoveryFile::~RecoveryFile() = default; // QLockFile's destructor unlocks

QString RecoveryFile::defaultFolder() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation))
      .filePath("recovery");
}

void RecoveryFile::save(const Design& design, const QString& designFile) {
  if (!isActive()) return;
  JsonValue root = JsonValue::object();
  root.set("format", recoveryFormatId);
  root.set("version", recoveryFormatVersion);
  root.set("savedAt", QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString());
  root.set("designFile", designFile.toStdString());
  root.set("design", designToJson(design));
  writeJsonFile(path_.toStdString(), root);
}

void RecoveryFile::discard() {
  if (isActive()) QFile::remove(path_);
}

Recovery RecoveryFile::read(const QString& path) {
  const JsonDocument document = readJsonFile(path.toStdString());
  const JsonNode root = document.root();
  root.allowOnly({"format", "version", "savedAt", "designFile", "design"});
  if (root.get("format").asString() != recoveryFormatId)
    root.get("format").fail(std::string("must be \"") + recoveryFormatId + "\"");
  if (root.get("version").asInt() != recoveryFormatVersion)
    root.get("version").fail("is not " + std::to_string(recoveryFormatVersion));
  Recovery recovery;
  recovery.savedAt = QDateTime::fromString(QString::fromStdString(root.get("savedAt").asString()),
                                           Qt::ISODateWithMs);
  if (!recovery.savedAt.isValid()) root.get("savedAt").fail("is not a date and time");
  recovery.designFile = QString::fromStdString(root.get("designFile").asString());
  recovery.design = designFromJson(JsonDocument{document.source, root.get("design").value()});
  return recovery;
}

// ---- Autosave ---------------------------------------------------------------------------------

Autosave::Autosave(DesignSession& session, RecoveryFile& file, QObject* parent)
    : QObject(parent), session_(session), file_(file) {
  timer_.setSingleShot(true);
  timer_.setInterval(delayMs);
  connect(&timer_, &QTimer::timeout, this, &Autosave::save);
  connect(&session_, &DesignSession::targetChanged, this, &Autosave::schedule);
  connect(&session_, &DesignSession::parametersChanged, this, &Autosave::schedule);
  connect(&session_, &DesignSession::unitChanged, this, &Autosave::schedule);
  connect(&session_, &DesignSession::modelChanged, this, &Autosave::schedule);
}

// Not restarted by further changes: a long drag still saves every delayMs.
void Autosave::schedule() {
  if (!timer_.isActive()) timer_.start();
}

void Autosave::flush() {
  if (!timer_.isActive()) return;
  timer_.stop();
  save();
}

void Autosave::save() {
  const Design design = session_.design();
  try {
    // A design with nothing pinned has no work to lose (a reset-all removes the file).
    if (design.targets.empty())
      file_.discard();
    else
      file_.save(design, designFile_);
  } catch (const InputError& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

// ---- offerRestore -----------------------------------------------------------------------------

bool offerRestore(QWidget* parent, DesignSession& session, RecoveryFile& file,
                  const Recovery& recovery) {
  if (!session.hasModel()) return false; // asked again once a model is loaded
  const QString when = recovery.savedAt.toLocalTime().toString("d MMM yyyy, HH:mm");
  const int pinned = static_cast<int>(recovery.design.targets.size());
  QString text = QObject::tr("Mensura did not close properly last time. The design you were "
                             "working on was saved on %1, with %n pinned measurement(s).",
                             nullptr, pinned)
                     .arg(when);
  if (!recovery.designFile.isEmpty())
    text += "\n" + QObject::tr("It belongs to %1, with changes that were not saved there.")
                       .arg(QDir::toNativeSeparators(recovery.designFile));
  QMessageBox box(QMessageBox::Question, QObject::tr("Restore your work?"), text,
                  QMessageBox::NoButton, parent);
  box.setObjectName("recoveryOffer");
  QPushButton* restore = box.addButton(QObject::tr("Restore"), QMessageBox::AcceptRole);
  box.addButton(QObject::tr("Discard"), QMessageBox::DestructiveRole);
  box.setDefaultButton(restore);
  box.exec();
  if (box.clickedButton() != restore) {
    file.discard();
    return false;
  }
  session.applyDesign(recovery.design);
  return true;
}

// ---- SessionRecovery --------------------------------------------------------------------------

SessionRecovery::SessionRecovery(DesignSession& session, const QString& folder,
                                 QWidget* dialogParent, QObject* parent)
    : QObject(parent), session_(session), file_(folder), dialogParent_(dialogParent) {
  restorePending_ = file_.leftOver().has_value();
}

SessionRecovery::~SessionRecovery() = default;

void SessionRecovery::setDesignFile(const QString& file) {
  designFile_ = file;
  if (autosave_) autosave_->setDesignFile(file);
}

void SessionRecovery::sessionReady() {
  if (!file_.isActive() || autosave_ || !session_.hasModel()) return;
  if (restorePending_) {
    restorePending_ = false;
    const Recovery left = *file_.leftOver();
    if (offerRestore(dialogParent_, session_, file_, left)) {
      setDesignFile(left.designFile);
      emit restored(left.designFile);
    }
  }
  autosave_ = std::make_unique<Autosave>(session_, file_);
  autosave_->setDesignFile(designFile_);
  const auto failed = [this](const QString& message) {
    emit autosaveFailed(message, !failedBefore_);
    failedBefore_ = true;
  };
  connect(autosave_.get(), &Autosave::failed, this, failed);
  // Work done before the autosave started (a restore, a design opened at start) is saved too.
  try {
    if (!session_.design().targets.empty()) file_.save(session_.design(), designFile_);
  } catch (const std::exception& e) {
    failed(QString::fromStdString(e.what()));
  }
}

void SessionRecovery::finishCleanly() {
  autosave_.reset();
  file_.discard();
}

} // namespace mensura::ui
