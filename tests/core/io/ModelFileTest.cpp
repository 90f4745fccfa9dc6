#include "core/io/ModelFile.h"

#include "core/common/InputError.h"
#include "tests/fuzz/SeedModel.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cstring>
#include <fstream>

using namespace mensura;

namespace {

void writeBytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

// The message of the InputError that reading `file` throws, or "".
QString readError(const std::filesystem::path& file, const Limits& limits = defaultLimits) {
  try {
    readModel(file, limits);
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

} // namespace

class ModelFileTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string good_; // the cylinders set's model, encoded

  std::filesystem::path path(const char* name) const {
    return std::filesystem::path(dir_.filePath(name).toStdString());
  }

private slots:
  void initTestCase() { good_ = fuzz::makeSeedModel(); }

  void roundTripsByteForByte() {
    const Model model = decodeModel(good_, "seed");
    const std::filesystem::path file = path("round.mensura-model");
    writeModel(file, model);
    const Model back = readModel(file);
    QCOMPARE(encodeModel(back), good_);
    QCOMPARE(back.name, model.name);
    QVERIFY(back.faces == model.faces);
    QVERIFY(back.shapeSpace.basis == model.shapeSpace.basis);
    QVERIFY(back.featureAnalysis.coefficients == model.featureAnalysis.coefficients);
    QCOMPARE(back.measurementCount(), model.measurementCount());
  }

  void refusesDamagedFiles_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("reason");
    const QByteArray good = QByteArray::fromStdString(good_);
    QTest::newRow("empty") << QByteArray() << "too short";
    QTest::newRow("truncated") << good.left(good.size() - 100) << "is truncated";
    QByteArray trailing = good;
    trailing.append("junk");
    QTest::newRow("trailing bytes") << trailing << "4 unexpected bytes";
    QByteArray magic = good;
    magic[0] = 'X';
    QTest::newRow("other format") << magic << "bad magic bytes";
    QByteArray version = good;
    const std::uint32_t future = 99;
    std::memcpy(version.data() + 8, &future, sizeof future);
    QTest::newRow("other version") << version << "format version 99";
    QByteArray flipped = good;
    flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
    QTest::newRow("one bit flipped") << flipped << "checksum mismatch";
  }

  void refusesDamagedFiles() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, reason);
    const std::filesystem::path file = path("damaged.mensura-model");
    writeBytes(file, bytes.toStdString());
    const QString message = readError(file);
    QVERIFY2(message.contains(reason), qPrintable(message));
    QVERIFY2(message.contains(QString::fromStdString(file.string())), qPrintable(message));
  }

  void refusesAnInconsistentModelBehindAGoodChecksum() {
    // A writer that skipped checkModel: the sizes and checksum are right, a SD is negative.
    Model model = decodeModel(good_, "seed");
    std::string bytes = good_;
    const double sd = model.shapeSpace.sd(0);
    const std::size_t at = bytes.rfind(std::string(reinterpret_cast<const char*>(&sd), sizeof sd));
    QVERIFY(at != std::string::npos);
    const double negative = -sd;
    std::memcpy(bytes.data() + at, &negative, sizeof negative);
    fuzz::fixModelSizeAndChecksum(bytes);
    const std::filesystem::path file = path("inconsistent.mensura-model");
    writeBytes(file, bytes);
    const QString message = readError(file);
    QVERIFY2(message.contains("standard deviation is not positive"), qPrintable(message));
  }

  void namesAMissingFile() {
    const QString message = readError(path("absent.mensura-model"));
    QVERIFY2(message.contains("absent.mensura-model"), qPrintable(message));
  }

  void refusesAFilePastTheSizeLimit() {
    const std::filesystem::path file = path("big.mensura-model");
    writeBytes(file, good_);
    Limits limits;
    limits.maxFileBytes = 1000;
    const QString message = readError(file, limits);
    QVERIFY2(message.contains("too large") && message.contains("1000"), qPrintable(message));
  }

  void writeRefusesAnInconsistentModel() {
    Model model = decodeModel(good_, "seed");
    model.shapeSpace.sd(0) = -1.0;
    const std::filesystem::path file = path("refused.mensura-model");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, writeModel(file, model));
    QVERIFY(!std::filesystem::exists(file));
  }
};

QTEST_APPLESS_MAIN(ModelFileTest)
#include "ModelFileTest.moc"
