// The options every subcommand shares through CommandLine, run on the real mensura-cli: each
// subcommand answers --version as the top level does and lists --version and --help; an
// unknown option is a usage error (exit 2) naming the subcommand's --help; an alias is read as
// its option.
#include "tests/app/CliRun.h"

#include <QRegularExpression>
#include <QtTest>

namespace {
using Run = mensura::test::CliRun;

QStringList subcommands() {
  const Run run = mensura::test::runCli({"--help"});
  QStringList names;
  const QString commands = run.out.section("Commands:\n", 1).section("\n\n", 0, 0);
  for (const QString& line : commands.split('\n', Qt::SkipEmptyParts))
    names << line.trimmed().section(' ', 0, 0);
  return names;
}
} // namespace

class CommandLineTest : public QObject {
  Q_OBJECT
private slots:
  void everySubcommandAnswersVersion() {
    const Run top = mensura::test::runCli({"--version"});
    QCOMPARE(top.exitCode, 0);
    QVERIFY(QRegularExpression("^mensura-cli \\d+\\.\\d+\\.\\d+\n$").match(top.out).hasMatch());
    const QStringList names = subcommands();
    QVERIFY2(names.size() >= 9 && names.contains("convert") && names.contains("measurements"),
             qPrintable(names.join(' ')));
    for (const QString& name : names) {
      const Run run = mensura::test::runCli({name, "--version"});
      QVERIFY2(run.exitCode == 0 && run.out == top.out, qPrintable(name + ": " + run.out + run.err));
      if (name == "bench") continue; // lists suites, each with its own options
      const Run help = mensura::test::runCli({name, "--help"});
      QVERIFY2(help.out.contains("  --version ") && help.out.contains("  --help "), qPrintable(name));
    }
  }

  void unknownOptionsAreUsageErrors() {
    const Run run = mensura::test::runCli({"convert", "--colour", "red"});
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.err.contains("unknown option --colour (see mensura-cli convert --help)"),
             qPrintable(run.err));
  }

  // One spelling, "colour", in options as in the rest; the American one is read as it, and
  // not listed.
  void anAliasIsReadAsItsOption() {
    const Run help = mensura::test::runCli({"render", "--help"});
    QVERIFY(help.out.contains("  --colours MAP") && !help.out.contains("--colors"));
    for (const char* spelling : {"--colours", "--colors"}) {
      const Run run = mensura::test::runCli({"render", "--mesh", "absent.obj", spelling, "paint"});
      QCOMPARE(run.exitCode, 2);
      QVERIFY2(run.err.contains("--colours must be none or reference, not 'paint'"),
               qPrintable(run.err));
    }
  }
};

QTEST_GUILESS_MAIN(CommandLineTest)
#include "CommandLineTest.moc"
