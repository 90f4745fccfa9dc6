#include "core/population/makehuman/MorphTarget.h"

#include "core/common/InputError.h"

#include <QTemporaryDir>
#include <QtTest>

#include <zlib.h>

#include <fstream>

#include <sys/stat.h>

using namespace mensura;
using namespace mensura::makehuman;

namespace {

const char* sampleText = "# This asset was explicitly released as CC0\n"
                         "# basemesh hm08\n"
                         "3 -.051 -.005 0\n"
                         "17 .41 1.25 -2\n"
                         "20000 1 1 1\n";

// The InputError a parse throws, or an empty message.
InputError parseError(const std::string& text, bool* thrown) {
  try {
    parseMorphTarget(text, "t.target", 13380);
  } catch (const InputError& e) {
    *thrown = true;
    return e;
  }
  *thrown = false;
  return InputError("", "");
}

void writeGz(const std::filesystem::path& path, const std::string& text) {
  gzFile f = gzopen(path.string().c_str(), "wb9");
  QVERIFY(f != nullptr);
  QCOMPARE(gzwrite(f, text.data(), static_cast<unsigned>(text.size())), int(text.size()));
  gzclose(f);
}

} // namespace

class MakeHumanMorphTargetTest : public QObject {
  Q_OBJECT
private slots:
  void parsesOffsetsAndDropsHelperVertices() {
    const MorphTarget t = parseMorphTarget(sampleText, "t.target", 13380);
    QCOMPARE(t.indices, (std::vector<int>{3, 17}));
    QCOMPARE(t.offsets.size(), std::size_t{2});
    QCOMPARE(t.offsets[0].x(), -0.051f);
    QCOMPARE(t.offsets[0].y(), -0.005f);
    QCOMPARE(t.offsets[0].z(), 0.0f);
    QCOMPARE(t.offsets[1].x(), 0.41f);
    QCOMPARE(t.offsets[1].z(), -2.0f);
  }

  void acceptsBlankLinesCrlfAndTabs() {
    const MorphTarget t = parseMorphTarget("# c\r\n\r\n1\t0.5 0 0\r\n  2 0 +0.25 0  \n", "t", 10);
    QCOMPARE(t.indices, (std::vector<int>{1, 2}));
    QCOMPARE(t.offsets[1].y(), 0.25f);
  }

  void headerOnlyFileIsEmpty() { QVERIFY(parseMorphTarget("# basemesh hm08\n", "t", 10).empty()); }

  void malformedLinesNameFileAndLine_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("reason");
    QTest::newRow("three fields") << "# h\n1 0 0 0\n2 0 0\n" << 3 << "found 3 fields";
    QTest::newRow("five fields") << "1 0 0 0 0\n" << 1 << "found 5 fields";
    QTest::newRow("index text") << "a 0 0 0\n" << 1 << "vertex index 'a'";
    QTest::newRow("negative index") << "-1 0 0 0\n" << 1 << "vertex index '-1'";
    QTest::newRow("fractional index") << "1.5 0 0 0\n" << 1 << "vertex index '1.5'";
    QTest::newRow("offset text") << "1 0 x 0\n" << 1 << "offset 'x'";
    QTest::newRow("nan") << "1 0 0 nan\n" << 1 << "offset 'nan'";
    QTest::newRow("inf") << "1 inf 0 0\n" << 1 << "offset 'inf'";
    QTest::newRow("float overflow") << "# h\n1 0 1e300 0\n" << 2
                                    << "offset '1e300' is out of range: a target moves a vertex by "
                                       "at most 1000 units";
    QTest::newRow("absurd") << "1 0 0 -1001\n" << 1 << "offset '-1001' is out of range";
    QTest::newRow("repeated index") << "1 0 0 0\n1 0 0 0\n" << 2 << "does not increase";
    QTest::newRow("decreasing index") << "5 0 0 0\n# c\n4 0 0 0\n" << 3 << "does not increase";
  }
  void malformedLinesNameFileAndLine() {
    QFETCH(QString, text);
    QFETCH(int, line);
    QFETCH(QString, reason);
    bool thrown = false;
    const InputError e = parseError(text.toStdString(), &thrown);
    QVERIFY(thrown);
    QCOMPARE(e.source(), std::string("t.target"));
    QCOMPARE(e.line(), std::optional<long>(line));
    QVERIFY2(QString::fromStdString(e.reason()).contains(reason), e.what());
  }

  void readsPlainAndGzippedFilesAlike() {
    QTemporaryDir dir;
    const std::filesystem::path plain = dir.filePath("a.target").toStdString();
    const std::filesystem::path gz = dir.filePath("b.target.gz").toStdString();
    std::ofstream(plain) << sampleText;
    writeGz(gz, sampleText);
    const MorphTarget a = readMorphTarget(plain, 13380);
    const MorphTarget b = readMorphTarget(gz, 13380);
    QCOMPARE(a.indices, b.indices);
    QCOMPARE(a.offsets, b.offsets);
    QCOMPARE(b.indices.size(), std::size_t{2});
  }

  void errorsInGzippedFilesNameTheFileAndLine() {
    QTemporaryDir dir;
    const std::filesystem::path gz = dir.filePath("bad.target.gz").toStdString();
    writeGz(gz, "# h\n1 0 0 0\n2 0 zero 0\n");
    try {
      readMorphTarget(gz, 100);
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.source(), gz.string());
      QCOMPARE(e.line(), std::optional<long>(3));
    }
  }

  void truncatedGzipIsAnError() {
    QTemporaryDir dir;
    const std::filesystem::path gz = dir.filePath("whole.target.gz").toStdString();
    std::string text;
    for (int i = 0; i < 2000; ++i)
      text += std::to_string(i) + " 0.123 -0.456 0.789\n";
    writeGz(gz, text);
    std::ifstream in(gz, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::filesystem::path cut = dir.filePath("cut.target.gz").toStdString();
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    QVERIFY_THROWS_EXCEPTION(InputError, readMorphTarget(cut, 13380));
  }

  void missingFileIsAnInputError() {
    try {
      readMorphTarget("/nonexistent/x.target.gz", 10);
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.source(), std::string("/nonexistent/x.target.gz"));
    }
  }

  void findsPlainBeforeGzipped() {
    QTemporaryDir dir;
    const std::filesystem::path root = dir.path().toStdString();
    std::filesystem::create_directories(root / "measure");
    QVERIFY(findTargetFile(root, "measure/m").empty());
    writeGz(root / "measure/m.target.gz", "1 0 0 0\n");
    QCOMPARE(findTargetFile(root, "measure/m"), root / "measure/m.target.gz");
    std::ofstream(root / "measure/m.target") << "1 0 0 0\n";
    QCOMPARE(findTargetFile(root, "measure/m"), root / "measure/m.target");
  }

  // A gzip bomb is stopped by the ratio long before the size limit, and past the size limit in
  // any case; with small limits here, the defaults' cases are in tests/app.
  void boundsWhatATargetCanHold() {
    QTemporaryDir dir;
    const std::filesystem::path bomb = dir.filePath("bomb.target.gz").toStdString();
    writeGz(bomb, std::string(3'000'000, ' ')); // 3 MB of blanks, a few kB compressed
    MorphTargetLimits limits;
    limits.ratioFloor = 1000;
    try {
      readMorphTarget(bomb, 10, limits);
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("too large: decompresses to more than"), e.what());
      QVERIFY2(QString(e.what()).contains("more than 100 times its size"), e.what());
    }
    std::string text;
    for (int i = 0; i < 5000; ++i)
      text += std::to_string(i) + " 0.123 -0.456 0.789\n"; // compresses a few times only
    const std::filesystem::path big = dir.filePath("big.target.gz").toStdString();
    writeGz(big, text);
    QCOMPARE(readMorphTarget(big, 10000).indices.size(), std::size_t{5000});
    limits = {};
    limits.maxBytes = 50'000;
    try {
      readMorphTarget(big, 10000, limits);
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("too large: more than 50000 bytes decompressed"), e.what());
    }
  }

  void refusesAFifoAtOnce() {
    QTemporaryDir dir;
    const std::filesystem::path fifo = dir.filePath("pipe.target").toStdString();
    QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
    try {
      readMorphTarget(fifo, 10);
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("is a FIFO"), e.what());
    }
    // Found, so that it is refused rather than reported missing.
    QCOMPARE(findTargetFile(dir.path().toStdString(), "pipe"), fifo);
  }
};

QTEST_APPLESS_MAIN(MakeHumanMorphTargetTest)
#include "MakeHumanMorphTargetTest.moc"
