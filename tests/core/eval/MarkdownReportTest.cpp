// The evaluation's Markdown report on a hand-made result with known numbers: the tables in the
// layout of the paper's Tables 2 and 3.
#include "core/eval/MarkdownReport.h"

#include "HandMadeEvaluation.h"

#include <QtTest>

using namespace mensura::eval;
using namespace mensura::eval::test;

class MarkdownReportTest : public QObject {
  Q_OBJECT
private slots:
  void markdownHasTheTablesOfThePaper() {
    const std::string md = evaluationMarkdown(handMade(), nullptr, {{"A chart", "plots/a.png"}});
    const QString text = QString::fromStdString(md);
    // Table 2: one column per protocol, one row per method.
    QVERIFY2(text.contains("| | S_close | S_real |\n|---|---:|---:|\n"
                           "| Feature analysis | 3.00 | 7.50 |\n"
                           "| Ours, full | 0.20 | 1.00 |\n"),
             qPrintable(text));
    // Outside the shape space, with the checked component count.
    QVERIFY(text.contains("leading 4 PCA components"));
    QVERIFY(text.contains("| Ours, full | 50% (50% / 0%) | 0% (0% / 0%) |"));
    // Vertex distances on real.
    QVERIFY(text.contains("| Feature analysis | 3.00 | 3.54 | 10.00 |"));
    // Table 3 on real: Avg, Std, Max per method; small values in e-notation as the paper.
    QVERIFY(text.contains("| Measurement | Feature analysis Avg. | Std. | Max. | Ours, full Avg. "
                          "| Std. | Max. |"));
    QVERIFY2(text.contains("| Stature | 5.00 | 1.41 | 6.00 | 3.00e-03 | 1.41e-03 | 4.00e-03 |"),
             qPrintable(text));
    QVERIFY(text.contains("![A chart](plots/a.png)"));
  }
};

QTEST_APPLESS_MAIN(MarkdownReportTest)
#include "MarkdownReportTest.moc"
