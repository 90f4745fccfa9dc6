// Reading input files (core/io/FileBytes): a FIFO, a socket, a device or a folder is refused at
// once with a message naming the path, whatever the reader (here through readFileBytes and
// ReadableFile; tests/app/HostileInputTests.cmake goes through every command); a symlink to a
// regular file is read like the file.
#include "core/io/FileBytes.h"

#include "MeshTestSupport.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace mensura;
using mensura::test::expectInputError;

class FileBytesTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  fs::path temp(const std::string& name) const { return fs::path(dir_.path().toStdString()) / name; }

private slots:
  void readsAFileAndALinkToIt() {
    std::ofstream(temp("a.txt"), std::ios::binary) << "hello\n";
    fs::create_symlink("a.txt", temp("link.txt"));
    QCOMPARE(readFileBytes(temp("a.txt"), 100), std::string("hello\n"));
    QCOMPARE(readFileBytes(temp("link.txt"), 100), std::string("hello\n"));
    QCOMPARE(ReadableFile(temp("link.txt")).size(), std::size_t{6});
    expectInputError([&] { readFileBytes(temp("a.txt"), 5); }, "a.txt",
                     "too large: 6 bytes, limit 5", -1);
  }

  void refusesAFifoWithoutWaitingForAWriter() {
    const fs::path fifo = temp("pipe.obj");
    QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
    QElapsedTimer clock;
    clock.start();
    expectInputError([&] { readFileBytes(fifo, 100); }, "pipe.obj",
                     "is a FIFO (named pipe), not a regular file", -1);
    expectInputError([&] { ReadableFile{fifo}; }, "pipe.obj", "is a FIFO", -1);
    // A link to a FIFO is the FIFO.
    fs::create_symlink("pipe.obj", temp("pipe-link.obj"));
    expectInputError([&] { readFileBytes(temp("pipe-link.obj"), 100); }, "pipe-link.obj",
                     "is a FIFO", -1);
    QVERIFY2(clock.elapsed() < 5000, "the reads waited for a writer");
  }

  void refusesSocketsDevicesAndFolders() {
    const fs::path socketPath = temp("s.sock");
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socketPath.c_str());
    QCOMPARE(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
    // A socket cannot even be opened as a file.
    expectInputError([&] { readFileBytes(socketPath, 100); }, "s.sock", "cannot open", -1);
    ::close(fd);
    expectInputError([] { readFileBytes("/dev/zero", 100); }, "/dev/zero",
                     "is a device, not a regular file", -1);
    expectInputError([&] { readFileBytes(dir_.path().toStdString(), 100); },
                     QString::fromStdString(dir_.path().toStdString()), "is a folder, not a file",
                     -1);
    expectInputError([&] { readFileBytes(temp("absent.obj"), 100); }, "absent.obj",
                     "file not found", -1);
  }

  void releaseHandsTheDescriptorOver() {
    std::ofstream(temp("b.txt")) << "x";
    ReadableFile file(temp("b.txt"));
    const int fd = file.release();
    QVERIFY(fd >= 0);
    QCOMPARE(file.descriptor(), -1);
    QCOMPARE(::close(fd), 0); // still open: the destructor did not close it
  }
};

QTEST_APPLESS_MAIN(FileBytesTest)
#include "FileBytesTest.moc"
