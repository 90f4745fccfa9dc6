#pragma once
// Shared by the mesh I/O tests: paths of the files in tests/data/mesh, the unit cube they hold,
// and the check that a read fails with an InputError naming the file, the reason and the line.

#include "core/common/InputError.h"
#include "core/mesh/TriangleMesh.h"

#include <QtTest>

#include <functional>
#include <optional>
#include <string>

namespace mensura::test {

inline std::string meshData(const QString& name) {
  return std::string(MENSURA_TEST_DATA_DIR) + "/mesh/" + name.toStdString();
}

// The unit cube of the data files: 8 corners, 6 outward quads fanned into 12 triangles.
inline TriangleMesh unitCube() {
  TriangleMesh cube;
  cube.vertices.resize(8, 3);
  cube.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  cube.faces.resize(12, 3);
  cube.faces << 0, 3, 2, 0, 2, 1, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2,
      7, 6, 3, 0, 4, 3, 4, 7;
  return cube;
}

// Runs `read`, which must throw an InputError whose message names `file` (its file name is
// enough), contains `reason`, and carries `line` (a negative line: none expected).
inline void expectInputError(const std::function<void()>& read, const QString& file,
                             const QString& reason, long line) {
  try {
    read();
  } catch (const InputError& e) {
    const QString message = QString::fromStdString(e.what());
    QVERIFY2(message.contains(file), qPrintable("no file name in: " + message));
    QVERIFY2(message.contains(reason), qPrintable("expected '" + reason + "' in: " + message));
    if (line < 0)
      QVERIFY2(!e.line().has_value(), qPrintable("unexpected line in: " + message));
    else
      QCOMPARE(e.line().value_or(-1), line);
    return;
  } catch (const std::exception& e) {
    QFAIL(qPrintable(QString("not an InputError: ") + e.what()));
  }
  QFAIL(qPrintable("no error for " + file));
}

} // namespace mensura::test
