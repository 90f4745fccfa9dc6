#pragma once
// Reads a mesh file back with another program, as a user's tool would: `assimp info FILE`
// (Debian's assimp-utils), and returns its counts and bounding box. Tests skip where assimp is
// not installed.

#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QString>

#include <array>
#include <optional>

namespace mensura::test {

struct AssimpInfo {
  int vertices = -1, faces = -1, meshes = -1;
  std::array<double, 3> minimum{}, maximum{}; // printed with 6 decimals
  QString text;                               // the whole output
};

inline bool haveAssimp() { return !QStandardPaths::findExecutable("assimp").isEmpty(); }

// nullopt if assimp fails or prints something else than expected.
inline std::optional<AssimpInfo> assimpInfo(const QString& file) {
  QProcess process;
  process.start("assimp", {"info", file});
  if (!process.waitForFinished(120000) || process.exitCode() != 0) return std::nullopt;
  AssimpInfo info;
  info.text = QString::fromUtf8(process.readAllStandardOutput());
  const auto integer = [&](const char* label) {
    const auto m = QRegularExpression(QString("\\n%1:?\\s+(\\d+)").arg(label)).match(info.text);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
  };
  info.vertices = integer("Vertices");
  info.faces = integer("Faces");
  info.meshes = integer("Meshes");
  const auto point = [&](const char* label, std::array<double, 3>& out) {
    const auto m = QRegularExpression(QString("%1\\s+\\(([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\\)")
                                          .arg(label))
                       .match(info.text);
    for (int k = 0; k < 3 && m.hasMatch(); ++k) out[std::size_t(k)] = m.captured(k + 1).toDouble();
    return m.hasMatch();
  };
  if (info.vertices < 0 || info.faces < 0 || !point("Minimum point", info.minimum) ||
      !point("Maximum point", info.maximum))
    return std::nullopt;
  return info;
}

} // namespace mensura::test
