// The evaluation's summaries on a hand-made result with known numbers: summarise() (mean over
// every given error, per-measurement mean / sample std / max, pooled vertex error, the outside
// share).
#include "core/eval/EvaluationResult.h"

#include "HandMadeEvaluation.h"

#include <QtTest>

using namespace mensura::eval;
using namespace mensura::eval::test;

class EvaluationResultTest : public QObject {
  Q_OBJECT
private slots:
  void summariesHaveTheKnownValues() {
    const EvaluationResult r = handMade();
    const MethodSummary fa = summarise(r.protocols[0], 0), full = summarise(r.protocols[0], 1);
    QCOMPARE(fa.meanError, 3.0);                      // (1 + 3 + 2 + 6) / 4
    QVERIFY(std::abs(full.meanError - 0.2) < 1e-12); // (0.1 + 0.3 + 0.2) / 3: NaN skipped
    QCOMPARE(fa.perMeasurement[1].mean, 4.5);
    QVERIFY(std::abs(fa.perMeasurement[1].std - std::sqrt(4.5)) < 1e-12); // sample std of 3, 6
    QCOMPARE(fa.perMeasurement[1].max, 6.0);
    QCOMPARE(full.perMeasurement[1].count, 1);
    QCOMPARE(fa.secondsPerBody, 0.02);
    QCOMPARE(full.outsideShare, 0.5);
    QCOMPARE(full.pastLShare, 0.5);
    QVERIFY(!fa.vertexError);
    const MethodSummary realFa = summarise(r.protocols[1], 0);
    QVERIFY(realFa.vertexError);
    QCOMPARE(realFa.vertexError->meanAbsolute, 3.0);          // mean of 2, 4
    QCOMPARE(realFa.vertexError->rms, std::sqrt(12.5));       // sqrt((9 + 16) / 2)
    QCOMPARE(realFa.vertexError->maxAbsolute, 10.0);
  }
};

QTEST_APPLESS_MAIN(EvaluationResultTest)
#include "EvaluationResultTest.moc"
