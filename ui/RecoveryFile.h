#pragma once
// No lost work: while the designer works, the current design is written after every change (at
// most Autosave::delayMs later) to a recovery file, atomically (core/io/AtomicFile.h), and a
// clean exit removes it. A start that finds the recovery file of a session that did not exit
// cleanly (a crash, a kill -9, a power cut) offers to restore it.
//
// Each running Mensura holds one of a few slots, each a QLockFile, so two windows never write
// the same recovery file, and the slot of a process that died (its lock is stale) is taken
// over together with the recovery file it left.
//
//   RecoveryFile recovery;                                   // takes a free slot
//   Autosave autosave(session, recovery);                    // writes after each change
//   if (const auto left = recovery.leftOver()) offerRestore(window, session, recovery, *left);
//   ...
//   recovery.discard();                                      // on a clean exit
//
// SessionRecovery puts these together for the window.

#include "ui/Design.h"

#include <QDateTime>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <optional>

class QWidget;

namespace mensura::ui {

class DesignSession;

inline constexpr const char* recoveryFormatId = "mensura-recovery";
inline constexpr int recoveryFormatVersion = 1;

// What a recovery file holds.
struct Recovery {
  Design design;
  QString designFile; // the design file the work belongs to, or "" for an unsaved design
  QDateTime savedAt;  // UTC
};

class RecoveryFile {
public:
  // folder: in, where the slots live; created if needed. Default: defaultFolder().
  // Reads what a previous session left in the slot at once, so that later saves of this
  // session cannot overwrite it before leftOver() is asked.
  explicit RecoveryFile(const QString& folder = defaultFolder());
  ~RecoveryFile(); // releases the slot and keeps the file: only discard() removes it
  RecoveryFile(const RecoveryFile&) = delete;
  RecoveryFile& operator=(const RecoveryFile&) = delete;

  // <AppLocalDataLocation>/recovery, e.g. ~/.local/share/Mensura/mensura/recovery
  static QString defaultFolder();
  static constexpr int slotCount = 8; // running Mensura windows that each get a recovery file

  // False when no slot could be taken (all held by running windows, or the folder is not
  // writable): save() and discard() then do nothing.
  bool isActive() const { return lock_ != nullptr; }
  QString path() const { return path_; } // this session's recovery file

  // The design a previous session left in this slot without a clean exit, or nullopt. A file
  // that cannot be read is renamed to "<path>.bad" (kept for a bug report, never offered).
  const std::optional<Recovery>& leftOver() const { return leftOver_; }

  // Writes the design atomically. Throws InputError naming the file on an OS error (disk full).
  void save(const Design& design, const QString& designFile);
  // Removes the recovery file (clean exit, declined restore). Never throws.
  void discard();

  // Reads a recovery file. Throws InputError naming the file for one that is not.
  static Recovery read(const QString& path);

private:
  std::unique_ptr<QLockFile> lock_;
  QString path_;
  std::optional<Recovery> leftOver_;
};

// Saves session.design() to the recovery file after every change of the targets, the
// parameters, the unit or the model: at most delayMs after the change, so a slider drag writes
// a few times a second, not for every pixel.
class Autosave : public QObject {
  Q_OBJECT
public:
  static constexpr int delayMs = 500;
  Autosave(DesignSession& session, RecoveryFile& file, QObject* parent = nullptr);

  // The design file the work belongs to ("" when unsaved), stored with the recovery.
  void setDesignFile(const QString& file) { designFile_ = file; }
  // Writes now if a change is pending (before a deliberate exit path, for instance).
  void flush();

signals:
  void failed(QString message); // the recovery file could not be written (the GUI shows it)

private:
  void schedule();
  void save();

  DesignSession& session_;
  RecoveryFile& file_;
  QString designFile_;
  QTimer timer_;
};

// Asks the user whether to restore `recovery` (a QMessageBox with Restore and Discard, naming
// when it was saved and the design file) and applies it to the session on Restore (one undo
// step). On Discard the recovery file is removed. Returns true when restored.
bool offerRestore(QWidget* parent, DesignSession& session, RecoveryFile& file,
                  const Recovery& recovery);

// The window's recovery: takes a slot in `folder`, offers what a session that did not exit
// cleanly left there (at once, or as soon as the session has a model), and only then starts
// the autosave, so that nothing this session saves replaces the left-over design before the
// user has answered. finishCleanly() (a clean close) removes the file.
class SessionRecovery : public QObject {
  Q_OBJECT
public:
  // dialogParent: in, the parent of the restore question.
  SessionRecovery(DesignSession& session, const QString& folder, QWidget* dialogParent,
                  QObject* parent = nullptr);
  ~SessionRecovery() override;

  const RecoveryFile& file() const { return file_; }
  bool isActive() const { return file_.isActive(); }
  // The design file the work belongs to, stored with the recovery.
  void setDesignFile(const QString& file);
  // Call once the session has a model (the offer waits for one).
  void sessionReady();
  // Stops the autosave and removes the recovery file: nothing to recover next time.
  void finishCleanly();

signals:
  void restored(QString designFile); // the left-over design is the session's now
  // The recovery file could not be written; `first` is true for the first failure only (a
  // drag would otherwise raise a dialog every half second).
  void autosaveFailed(QString message, bool first);

private:
  DesignSession& session_;
  RecoveryFile file_;
  QWidget* dialogParent_;
  QString designFile_;
  std::unique_ptr<Autosave> autosave_; // made once a left-over design has been offered
  bool restorePending_ = false;
  bool failedBefore_ = false;
};

} // namespace mensura::ui
