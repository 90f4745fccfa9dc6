// The temporaries of atomic writes (core/io/TemporaryPath): their names, and the removal of
// those a killed writer left behind, files and folders, while a living writer's stay.
#include "core/io/TemporaryPath.h"

#include "core/io/AtomicFile.h"

#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>

#include <csignal>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace mensura;

namespace {

// The id of a process that has ended (and been reaped): no process has it now.
long deadProcess() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

} // namespace

class TemporaryPathTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  fs::path folder() const { return dir_.path().toStdString(); }

private slots:
  void namesCarryTheWritersProcess() {
    const fs::path path = temporaryPathBeside("/some/where/body.ply", 1234567891234);
    QCOMPARE(path.parent_path(), fs::path("/some/where"));
    const std::string name = path.filename().string();
    QVERIFY(name.starts_with(".body.ply.tmp-" + std::to_string(::getpid()) + "-"));
    QCOMPARE(temporaryOwner(name), std::optional<long>(::getpid()));
    QCOMPARE(temporaryOwner(".my.set.tmp-42-7"), std::optional<long>(42));
    for (const char* other : {"body.ply", ".body.ply", ".x.tmp-", ".x.tmp-12", ".x.tmp-12-",
                              ".x.tmp-a-1", ".x.tmp-1-b", "x.tmp-1-2", ".tmp-1-2"})
      QVERIFY2(!temporaryOwner(other), other);
  }

  void removesWhatDeadWritersLeftAndNothingElse() {
    const fs::path here = folder() / "one";
    fs::create_directories(here);
    const long dead = deadProcess();
    const fs::path staleFile = here / (".body.ply.tmp-" + std::to_string(dead) + "-1");
    const fs::path staleFolder = here / (".my-set.tmp-" + std::to_string(dead) + "-2");
    const fs::path living = here / (".body.ply.tmp-" + std::to_string(::getppid()) + "-3");
    const fs::path mine = here / (".body.ply.tmp-" + std::to_string(::getpid()) + "-4");
    const fs::path user = here / ".hidden-user-file";
    for (const fs::path& p : {staleFile, living, mine, user})
      std::ofstream(p) << "x";
    fs::create_directories(staleFolder / "subjects");
    std::ofstream(staleFolder / "subjects" / "a.ply") << "x";

    removeStaleTemporaries(here);
    QVERIFY(!fs::exists(staleFile));
    QVERIFY(!fs::exists(staleFolder));
    QVERIFY(fs::exists(living)); // the parent process runs
    QVERIFY(fs::exists(mine));
    QVERIFY(fs::exists(user));
  }

  void anAtomicWriteCleansItsFolderOnce() {
    const fs::path here = folder() / "two";
    fs::create_directories(here);
    const fs::path stale = here / (".model.tmp-" + std::to_string(deadProcess()) + "-9");
    std::ofstream(stale) << "half a model";
    writeFileAtomically(here / "model", std::string("whole"));
    QVERIFY(!fs::exists(stale));
    // Once per folder and process: a stale file appearing later waits for the next process.
    std::ofstream(stale) << "half a model";
    writeFileAtomically(here / "model", std::string("whole again"));
    QVERIFY(fs::exists(stale));
  }

  void theNextWriteRemovesWhatAKilledWriterLeft() {
    const fs::path here = folder() / "three";
    fs::create_directories(here);
    const pid_t child = ::fork();
    if (child == 0) {
      try {
        writeFileAtomically(here / "body.ply", [](std::ostream& out) {
          out << std::string(100000, 'x');
          out.flush();
          ::kill(::getpid(), SIGKILL); // killed mid-write, as by kill -9 or the OOM killer
        });
      } catch (...) {
      }
      ::_exit(3);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    QVERIFY(WIFSIGNALED(status));
    std::vector<fs::path> left;
    for (const auto& entry : fs::directory_iterator(here))
      left.push_back(entry.path());
    QCOMPARE(left.size(), std::size_t{1});
    QCOMPARE(temporaryOwner(left.front().filename().string()), std::optional<long>(child));

    writeFileAtomically(here / "other.txt", std::string("next write"));
    QVERIFY(!fs::exists(left.front()));
    QVERIFY(!fs::exists(here / "body.ply"));
  }
};

QTEST_APPLESS_MAIN(TemporaryPathTest)
#include "TemporaryPathTest.moc"
