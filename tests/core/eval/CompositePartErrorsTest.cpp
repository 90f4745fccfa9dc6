// The Table-3 error of a composite circumference: zero for the true body itself, nullopt for
// every other kind, and for a body whose parts change in opposite directions (sum unchanged) the
// sum of the part errors, where the composite's own error would be zero.
#include "core/eval/CompositePartErrors.h"

#include "tests/core/model/ToyPopulation.h"

#include <QtTest>

using namespace mensura;
using namespace mensura::eval;

class CompositePartErrorsTest : public QObject {
  Q_OBJECT
private slots:
  void sumsThePartErrors() {
    const TrainingSet set = test::toyTrainingSet(1, 1500, 3);
    const Faces& faces = set.templateMesh.faces;
    const CompositePartErrors parts(faces, set.measurementSet);
    QVERIFY(parts.any());
    const Vertices& truth = set.subjects[0].vertices;
    const auto same = parts.errors(truth, truth);
    std::size_t composites = 0;
    for (std::size_t i = 0; i < same.size(); ++i) {
      const bool composite = set.measurementSet.measurements[i].kind() == MeasurementKind::Composite;
      QCOMPARE(same[i].has_value(), composite);
      if (composite) {
        ++composites;
        QCOMPARE(*same[i], 0.0);
      }
    }
    QCOMPARE(composites, std::size_t(1));
    // Stretch x and shrink z: the front/back quarter arcs shorten, the side ones lengthen.
    Vertices body = truth;
    body.col(0) *= 1.1;
    body.col(2) /= 1.1;
    const Measurer whole(faces, set.measurementSet), single(faces, [&] {
      MeasurementSet one;
      for (const auto& path : std::get<CompositeDefinition>(set.measurementSet.measurements[6].shape).paths) {
        MeasurementDefinition m;
        m.name = "part" + std::to_string(one.measurements.size());
        m.label = m.name;
        m.shape = path;
        one.measurements.push_back(m);
      }
      return one;
    }());
    const Eigen::VectorXd a = single.measureAll(body), b = single.measureAll(truth);
    const double expected = (a - b).cwiseAbs().sum();
    const auto e = parts.errors(body, truth);
    QVERIFY(std::abs(*e[6] - expected) < 1e-9);
    // The parts' errors do not cancel, unlike the composite's own.
    const double own = std::abs(whole.measureAll(body)(6) - whole.measureAll(truth)(6));
    QVERIFY2(*e[6] > own, qPrintable(QString("%1 vs %2").arg(*e[6]).arg(own)));
  }
};

QTEST_APPLESS_MAIN(CompositePartErrorsTest)
#include "CompositePartErrorsTest.moc"
