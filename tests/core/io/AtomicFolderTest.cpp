// Writing a folder as a whole (core/io/AtomicFolder): a new folder appears complete, an existing
// one is replaced in one step, a failed or abandoned write leaves the old folder as it was and no
// temporary folder behind, and a folder that cannot be written is refused before any work.
#include "core/io/AtomicFolder.h"

#include "core/common/InputError.h"
#include "core/io/TemporaryPath.h"

#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace mensura;

namespace {

std::string contentsOf(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<std::string> namesIn(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

} // namespace

class AtomicFolderTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  fs::path folder() const { return dir_.path().toStdString(); }

private slots:
  void init() {
    for (const auto& entry : fs::directory_iterator(folder()))
      fs::remove_all(entry.path());
  }

  void aNewFolderAppearsWhole() {
    const fs::path target = folder() / "deep" / "set";
    {
      AtomicFolder writing(target);
      QVERIFY(!fs::exists(target));
      QCOMPARE(writing.path().parent_path(), target.parent_path());
      QVERIFY(temporaryOwner(writing.path().filename().string()));
      std::ofstream(writing.path() / "a.txt") << "a";
      QVERIFY(!fs::exists(target)); // nothing shows before the commit
      writing.commit();
    }
    QCOMPARE(contentsOf(target / "a.txt"), std::string("a"));
    QCOMPARE(namesIn(target.parent_path()), std::vector<std::string>{"set"});
  }

  void anExistingFolderIsReplacedNotMixed() {
    const fs::path target = folder() / "set";
    fs::create_directories(target / "subjects");
    std::ofstream(target / "manifest.json") << "old";
    std::ofstream(target / "subjects" / "old-only.ply") << "old";
    {
      AtomicFolder writing(target / "."); // the same folder, however it is spelled
      fs::create_directories(writing.path() / "subjects");
      std::ofstream(writing.path() / "manifest.json") << "new";
      std::ofstream(writing.path() / "subjects" / "new.ply") << "new";
      writing.commit();
    }
    QCOMPARE(contentsOf(target / "manifest.json"), std::string("new"));
    QCOMPARE(namesIn(target / "subjects"), std::vector<std::string>{"new.ply"});
    QCOMPARE(namesIn(folder()), std::vector<std::string>{"set"}); // the old one is gone
  }

  void anAbandonedWriteLeavesTheOldFolder() {
    const fs::path target = folder() / "set";
    fs::create_directories(target);
    std::ofstream(target / "manifest.json") << "old";
    try {
      AtomicFolder writing(target);
      std::ofstream(writing.path() / "manifest.json") << "half";
      throw std::runtime_error("the disk is full");
    } catch (const std::runtime_error&) {
    }
    QCOMPARE(contentsOf(target / "manifest.json"), std::string("old"));
    QCOMPARE(namesIn(folder()), std::vector<std::string>{"set"});
  }

  void followsALinkToAFolder() {
    fs::create_directories(folder() / "real");
    fs::create_directory_symlink("real", folder() / "link");
    {
      AtomicFolder writing(folder() / "link");
      std::ofstream(writing.path() / "a.txt") << "through the link";
      writing.commit();
    }
    QVERIFY(fs::is_symlink(folder() / "link"));
    QCOMPARE(contentsOf(folder() / "real" / "a.txt"), std::string("through the link"));
  }

  void refusesWhatItCannotWriteAtOnce() {
    std::ofstream(folder() / "a-file") << "x";
    QVERIFY_THROWS_EXCEPTION(InputError, AtomicFolder(folder() / "a-file"));
    try {
      AtomicFolder writing(folder() / "a-file" / "set");
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("a-file/set: cannot create the folder"), e.what());
    }
  }
};

QTEST_APPLESS_MAIN(AtomicFolderTest)
#include "AtomicFolderTest.moc"
