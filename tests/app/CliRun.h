#pragma once
// Runs the real mensura-cli binary (MENSURA_CLI) for the tests of app/.

#include <QProcess>
#include <QString>
#include <QStringList>

namespace mensura::test {

struct CliRun {
  int exitCode = -1; // -1: did not finish in time; -2: crashed
  QString out;
  QString err;
};

// arguments: in, everything after the program name; timeoutMs: in.
inline CliRun runCli(const QStringList& arguments, int timeoutMs = 60000) {
  QProcess process;
  process.start(MENSURA_CLI, arguments);
  if (!process.waitForFinished(timeoutMs)) {
    process.kill();
    return {};
  }
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2,
          QString::fromUtf8(process.readAllStandardOutput()),
          QString::fromUtf8(process.readAllStandardError())};
}

} // namespace mensura::test
