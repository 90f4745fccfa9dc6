// Bodies in the wrong unit are refused with their height, the unit they look like and the fix;
// heights are taken along the set's up axis; real sizes pass.
#include "core/population/BodySize.h"

#include "core/common/InputError.h"
#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

using namespace mensura;

namespace {

// A standing "body" of the given height along +Y, in the set's unit.
TrainingSet setOfHeights(std::initializer_list<double> heights) {
  TrainingSet set;
  set.templateMesh = cappedCylinder(150.0, 1700.0, 8, 3);
  for (const double h : heights) {
    TrainingSubject s;
    s.id = "s"; // then appended: '"s" + to_string' makes GCC 12 warn falsely (-Wrestrict)
    s.id += std::to_string(set.subjects.size() + 1);
    s.vertices = cappedCylinder(0.1 * h, h, 8, 3).vertices;
    set.subjects.push_back(s);
  }
  return set;
}

QString refusal(const TrainingSet& set) {
  try {
    requirePlausibleBodySizes("my-set", set);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

} // namespace

class BodySizeTest : public QObject {
  Q_OBJECT
private slots:
  void measuresAlongTheUpAxis() {
    const TriangleMesh c = cappedCylinder(100.0, 1600.0, 12, 4);
    QCOMPARE(bodyHeight(c.vertices, Eigen::Vector3d::UnitY()), 1600.0);
    QCOMPARE(bodyHeight(c.vertices, Eigen::Vector3d::UnitX()), 200.0);
    QCOMPARE(bodyHeight(c.vertices, -Eigen::Vector3d::UnitY()), 1600.0);
  }

  void realSizesPass() {
    QCOMPARE(refusal(setOfHeights({1500, 1890, 650, 2400})), QString());
  }

  void metresAreRefusedWithTheFix() {
    const QString m = refusal(setOfHeights({1700, 1.62, 1.75}));
    QVERIFY2(m.startsWith("my-set: subject 's2' is 1.62 mm tall"), qPrintable(m));
    QVERIFY2(m.contains("look like metres (1620 mm)"), qPrintable(m));
    QVERIFY2(m.contains("mensura-cli convert --from-units m"), qPrintable(m));
    QVERIFY2(m.contains("(and 1 more subjects like it)"), qPrintable(m));
    QVERIFY2(!m.contains('\n'), qPrintable(m));
  }

  void centimetresInchesAndMicrometres() {
    QVERIFY(refusal(setOfHeights({170})).contains("look like centimetres (1700 mm)"));
    QVERIFY(refusal(setOfHeights({20})).contains("look like inches (508 mm)"));
    // A child in centimetres or an adult in inches: both are said.
    const QString both = refusal(setOfHeights({66}));
    QVERIFY2(both.contains("look like centimetres (660 mm) or inches (1676 mm)") &&
                 both.contains("--from-units cm|in"),
             qPrintable(both));
    QVERIFY(refusal(setOfHeights({1.7e6})).contains("look like micrometres"));
    QVERIFY(refusal(setOfHeights({1e9})).contains("Check the unit of the meshes"));
  }

  void theTemplateIsCheckedToo() {
    TrainingSet set = setOfHeights({1700});
    set.templateMesh.vertices /= 1000.0;
    QVERIFY2(refusal(set).startsWith("my-set: the template is 1.7 mm tall"), qPrintable(refusal(set)));
    QVERIFY_THROWS_EXCEPTION(InputError, requirePlausibleBodySize("m.ply", "the mesh",
                                                                  set.templateMesh.vertices,
                                                                  Eigen::Vector3d::UnitY()));
  }
};

QTEST_APPLESS_MAIN(BodySizeTest)
#include "BodySizeTest.moc"
