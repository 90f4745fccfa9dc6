// The one table of prediction parameters (core/fit/PredictionParameterTable): every default
// inside its range, the names unique, the check accepting each bound and refusing beyond it with
// the name and the range, and the method and solver vocabularies. ParametersPanelTest walks the
// same table through the predictor, the CLI, design files and the designer's panel.
#include "core/fit/PredictionParameterTable.h"

#include "core/common/NumberText.h"

#include <QtTest>

#include <cmath>
#include <set>

using namespace mensura;

class PredictionParameterTableTest : public QObject {
  Q_OBJECT
private slots:
  void rowsAreConsistent() {
    std::set<std::string> names, options;
    for (const ParameterRange& row : predictionParameterTable()) {
      QVERIFY2(names.insert(row.name).second, row.name);
      if (row.option) QVERIFY2(options.insert(row.option).second, row.option);
      QVERIFY2((row.real == nullptr) != (row.whole == nullptr), row.name);
      QVERIFY2(row.min < row.max, row.name);
      QVERIFY2(!row.problem(row.defaultValue()), row.name); // the defaults are inside
      QVERIFY2(*row.help, row.name);
      QCOMPARE(findParameterRange(row.name), &row);
    }
    // Every number of PredictionParameters: l, lambda, s, the iteration limit, four
    // tolerances and the stage-1 mesh interval.
    QCOMPARE(names.size(), std::size_t{9});
    QVERIFY(!findParameterRange("nonsense"));
  }

  void checksEachBound() {
    QVERIFY((checkPredictionParameters(PredictionParameters{}), true));
    for (const ParameterRange& row : predictionParameterTable()) {
      for (const double inside : {row.min, row.max}) {
        PredictionParameters p;
        row.set(p, inside);
        checkPredictionParameters(p); // throws on failure
      }
      const double step = row.integer() ? 1.0 : (row.max - row.min) * 1e-6;
      for (const double outside : {row.min - step, row.max + step, std::nan("")}) {
        PredictionParameters p;
        if (row.integer() && std::isnan(outside)) continue;
        row.set(p, outside);
        try {
          checkPredictionParameters(p);
          QFAIL(qPrintable(QString(row.name) + " accepted " + QString::number(outside)));
        } catch (const std::invalid_argument& e) {
          const QString message = e.what();
          QVERIFY2(message.startsWith(QString(row.name) + " must be "), e.what());
          QVERIFY2(message.contains(QString::fromStdString(row.rangeText())), e.what());
        }
      }
    }
    PredictionParameters p;
    p.s = 1000000000;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, checkPredictionParameters(p));
    QCOMPARE(findParameterRange("s")->problem(2.5).value_or(""),
             std::string("must be a whole number from 1 to 100"));
    QCOMPARE(findParameterRange("l")->rangeText(), std::string("from 0.1 to 100 SD"));
  }

  void namesTheMethodsAndSolvers() {
    for (const MethodName& m : methodNames) {
      QCOMPARE(methodFromString(m.name), std::optional<Method>(m.method));
      QCOMPARE(std::string(toString(m.method)), std::string(m.name));
    }
    QVERIFY(!methodFromString("gradient"));
    QVERIFY(!methodFromString("FA"));
    QCOMPARE(methodList(), std::string("fa, pca or full"));
    QCOMPARE(stage2SolverFromString("gn"), std::optional(Stage2Solver::GaussNewton));
    QCOMPARE(stage2SolverFromString(toString(Stage2Solver::GaussNewton)),
             std::optional(Stage2Solver::GaussNewton));
    QCOMPARE(stage2SolverFromString(toString(Stage2Solver::Lbfgs)), std::optional(Stage2Solver::Lbfgs));
    QVERIFY(!stage2SolverFromString("newton"));
    QCOMPARE(shortNumber(2.220446049250313e-8), std::string("2.22045e-08"));
  }
};

QTEST_APPLESS_MAIN(PredictionParameterTableTest)
#include "PredictionParameterTableTest.moc"
