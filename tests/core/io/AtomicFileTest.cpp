#include "core/io/AtomicFile.h"

#include "core/common/InputError.h"

#include <QtTest>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using mensura::InputError;
using mensura::writeFileAtomically;

namespace {

std::string contentsOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void writePlain(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Everything in the folder except `keep`: leftovers of a failed write.
std::vector<fs::path> othersIn(const fs::path& folder, const fs::path& keep) {
  std::vector<fs::path> others;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().filename() != keep.filename()) others.push_back(entry.path());
  return others;
}

} // namespace

class AtomicFileTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  fs::path folder() const { return dir_.path().toStdString(); }

private slots:
  void init() {
    for (const auto& entry : fs::directory_iterator(folder()))
      fs::remove_all(entry.path());
  }

  void createsANewFile() {
    const fs::path target = folder() / "new.txt";
    writeFileAtomically(target, [](std::ostream& out) { out << "hello\n" << 42; });
    QCOMPARE(contentsOf(target), std::string("hello\n42"));
    QVERIFY(othersIn(folder(), target).empty());
  }

  void writesBytesAndLargeBlocks() {
    const fs::path target = folder() / "blob.bin";
    std::string big(300'000, '\0');
    for (std::size_t i = 0; i < big.size(); ++i)
      big[i] = static_cast<char>(i * 7);
    writeFileAtomically(target, big);
    QCOMPARE(contentsOf(target), big);
    // Through the stream: small pieces and a block larger than the stream's buffer.
    writeFileAtomically(target, [&](std::ostream& out) {
      out << 'a';
      out.write(big.data(), static_cast<std::streamsize>(big.size()));
      out << 'z';
    });
    QCOMPARE(contentsOf(target), "a" + big + "z");
  }

  void replacesAndKeepsPermissions() {
    const fs::path target = folder() / "design.json";
    writePlain(target, "old");
    ::chmod(target.c_str(), 0640);
    writeFileAtomically(target, std::string_view("new"));
    QCOMPARE(contentsOf(target), std::string("new"));
    struct stat info {};
    QCOMPARE(::stat(target.c_str(), &info), 0);
    QCOMPARE(info.st_mode & 07777, 0640u);
  }

  void newFilesFollowTheUmask() {
    const mode_t previous = ::umask(022);
    const fs::path target = folder() / "export.obj";
    writeFileAtomically(target, std::string_view("v 0 0 0\n"));
    ::umask(previous);
    struct stat info {};
    QCOMPARE(::stat(target.c_str(), &info), 0);
    QCOMPARE(info.st_mode & 07777, 0644u);
  }

  void replacesTheFileBehindASymlink() {
    const fs::path real = folder() / "real.txt";
    const fs::path link = folder() / "link.txt";
    writePlain(real, "old");
    fs::create_symlink(real, link);
    writeFileAtomically(link, std::string_view("new"));
    QVERIFY(fs::is_symlink(link));
    QCOMPARE(contentsOf(real), std::string("new"));
  }

  void aThrowingWriterLeavesTheOldFile() {
    const fs::path target = folder() / "model.bin";
    writePlain(target, "the good old file");
    try {
      writeFileAtomically(target, [](std::ostream& out) {
        out << std::string(200'000, 'x'); // already on disk in the temporary file
        throw std::runtime_error("boom");
      });
      QFAIL("the writer's exception was swallowed");
    } catch (const std::runtime_error& e) {
      QCOMPARE(std::string(e.what()), std::string("boom")); // rethrown unchanged
    }
    QCOMPARE(contentsOf(target), std::string("the good old file"));
    QVERIFY(othersIn(folder(), target).empty()); // the temporary file is gone
  }

  void aMissingFolderIsAnInputError() {
    const fs::path target = folder() / "no-such-folder" / "x.ply";
    try {
      writeFileAtomically(target, std::string_view("data"));
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.source(), target.string());
      QVERIFY2(QString(e.what()).contains("No such file or directory"), e.what());
    }
  }

  // What refuses the write even to root (the README's commands run as root): a file where the
  // folder should be. The file stays as it was.
  void aFileInPlaceOfTheFolderIsAnInputError() {
    const fs::path notAFolder = folder() / "not-a-folder";
    writePlain(notAFolder, "a file");
    const fs::path target = notAFolder / "x.ply";
    try {
      writeFileAtomically(target, std::string_view("data"));
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.source(), target.string());
      QVERIFY2(QString(e.what()).contains("Not a directory"), e.what());
    }
    QCOMPARE(contentsOf(notAFolder), std::string("a file"));
  }

  void aReadOnlyFolderIsAnInputError() {
    if (::geteuid() == 0) QSKIP("running as root: permissions are not enforced");
    const fs::path locked = folder() / "locked";
    fs::create_directory(locked);
    const fs::path target = locked / "x.ply";
    writePlain(target, "old");
    ::chmod(locked.c_str(), 0500);
    bool threw = false;
    try {
      writeFileAtomically(target, std::string_view("new"));
    } catch (const InputError& e) {
      threw = QString(e.what()).contains("Permission denied");
    }
    ::chmod(locked.c_str(), 0700);
    QVERIFY(threw);
    QCOMPARE(contentsOf(target), std::string("old"));
  }

  // A full disk, simulated with a file-size limit in a child process: the write fails with the
  // OS reason, the old file survives and no temporary file is left behind.
  void aFullDiskLeavesTheOldFile() {
    const fs::path target = folder() / "big.ply";
    writePlain(target, "old contents");
    const pid_t child = ::fork();
    QVERIFY(child >= 0);
    if (child == 0) {
      ::signal(SIGXFSZ, SIG_IGN); // get EFBIG instead of being killed
      const rlimit limit{64 * 1024, 64 * 1024};
      ::setrlimit(RLIMIT_FSIZE, &limit);
      int code = 1;
      try {
        writeFileAtomically(target, [](std::ostream& out) { out << std::string(1 << 20, 'x'); });
      } catch (const InputError& e) {
        const std::string message = e.what();
        code = message.find(target.string()) != std::string::npos &&
                       message.find("File too large") != std::string::npos
                   ? 0
                   : 2;
      } catch (...) {
        code = 3;
      }
      ::_exit(code);
    }
    int status = 0;
    QCOMPARE(::waitpid(child, &status, 0), child);
    QVERIFY(WIFEXITED(status));
    QCOMPARE(WEXITSTATUS(status), 0);
    QCOMPARE(contentsOf(target), std::string("old contents"));
    QVERIFY(othersIn(folder(), target).empty());
  }

  // kill -9 in the middle of a write: the old file must survive, byte for byte.
  void aKilledWriterLeavesTheOldFile() {
    const fs::path target = folder() / "design.json";
    const std::string old = "{\"the\": \"old design\"}\n";
    writePlain(target, old);
    const pid_t child = ::fork();
    QVERIFY(child >= 0);
    if (child == 0) {
      try {
        writeFileAtomically(target, [](std::ostream& out) {
          const std::string chunk(64 * 1024, 'n');
          for (int i = 0; i < 100'000; ++i) { // far longer than the parent waits
            out << chunk;
            out.flush();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
        });
      } catch (...) {
      }
      ::_exit(0);
    }
    // Wait until the child has written a good part of its temporary file, then kill it.
    std::uintmax_t written = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (written < 2'000'000 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      for (const fs::path& other : othersIn(folder(), target)) {
        std::error_code error;
        const std::uintmax_t size = fs::file_size(other, error);
        if (!error) written = std::max(written, size);
      }
    }
    ::kill(child, SIGKILL);
    int status = 0;
    QCOMPARE(::waitpid(child, &status, 0), child);
    QVERIFY(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    QVERIFY2(written >= 2'000'000, "the child never got far into its write");

    QCOMPARE(contentsOf(target), old); // unchanged, not replaced by the half-written file
    // What is left is the hidden temporary file, which the next write ignores.
    const auto leftovers = othersIn(folder(), target);
    QCOMPARE(leftovers.size(), std::size_t{1});
    QVERIFY(leftovers.front().filename().string().starts_with(".design.json.tmp-"));
    writeFileAtomically(target, std::string_view("{}"));
    QCOMPARE(contentsOf(target), std::string("{}"));
  }
};

QTEST_APPLESS_MAIN(AtomicFileTest)
#include "AtomicFileTest.moc"
