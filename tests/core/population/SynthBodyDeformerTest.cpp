// The subject deformer on the low-resolution template, against known answers: the template's
// pose gives the template; a morph at amplitude a adds a times its offsets and nothing else;
// every segment's frame moved and turned alike moves and turns the whole body alike, since a
// vertex's segment weights sum to one; sections 1.1 times as wide keep the stature and hold
// about 1.1^2 the volume.
#include "core/population/synthetic/BodyDeformer.h"

#include "core/measure/EnclosedVolume.h"
#include "core/population/synthetic/SyntheticPopulation.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <thread>

using namespace mensura;
using namespace mensura::synth;

namespace {
// The segment weights are floats: they sum to one to about 1e-7, a tenth of a micrometre a
// metre from the origin.
constexpr double weightRounding = 2e-4; // mm
} // namespace

class SynthBodyDeformerTest : public QObject {
  Q_OBJECT
  std::shared_ptr<const BodyTemplate> template_;

  double largestMove(const Vertices& a, const Vertices& b) const {
    return (a - b).rowwise().norm().maxCoeff();
  }

private slots:
  void initTestCase() { template_ = sharedBodyTemplate(Resolution::Low); }

  void theTemplatesPoseGivesTheTemplate() {
    const BodyDeformer deformer(*template_);
    const Vertices v = deformer.deform(deformer.templatePose());
    QCOMPARE(v.rows(), template_->mesh.vertices.rows());
    QVERIFY2(largestMove(v, template_->mesh.vertices) < weightRounding,
             qPrintable(QString::number(largestMove(v, template_->mesh.vertices))));
  }

  void aMorphAddsItsOffsets() {
    const BodyDeformer deformer(*template_);
    for (int m = 0; m < morphCount; ++m) {
      SubjectPose pose = deformer.templatePose();
      pose.morphs[std::size_t(m)] = 0.7;
      const Vertices expected = template_->mesh.vertices + 0.7 * template_->morphs[std::size_t(m)];
      QVERIFY(template_->morphs[std::size_t(m)].cwiseAbs().maxCoeff() > 1.0); // a real morph
      QVERIFY(largestMove(deformer.deform(pose), expected) < weightRounding);
    }
  }

  void frameMovedAlikeMovesTheBodyAlike() {
    const BodyDeformer deformer(*template_);
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Vec3 shift(12.0, -40.0, 7.5);
    SubjectPose pose = deformer.templatePose();
    for (SegmentPose& s : pose.segments) {
      s.frame.origin = turn * s.frame.origin + shift;
      s.frame.axes = turn * s.frame.axes;
    }
    const Vertices moved = deformer.deform(pose);
    Vertices expected = (template_->mesh.vertices * turn.transpose()).rowwise() + shift.transpose();
    QVERIFY2(largestMove(moved, expected) < weightRounding,
             qPrintable(QString::number(largestMove(moved, expected))));
  }

  void widerSectionsKeepTheHeights() {
    // Scaled 1 across and along, every segment keeps the template; scaled 1.1 across only, the
    // body widens but keeps its stature (the sections grow about the segments' axes).
    const BodyDeformer deformer(*template_);
    SubjectPose pose = deformer.templatePose();
    for (SegmentPose& segment : pose.segments) segment.setUniformScale(1.0, 1.0);
    QVERIFY(largestMove(deformer.deform(pose), template_->mesh.vertices) < weightRounding);
    for (SegmentPose& segment : pose.segments) segment.setUniformScale(1.1, 1.0);
    const Vertices wider = deformer.deform(pose);
    const Vertices& t = template_->mesh.vertices;
    QVERIFY(largestMove(wider, t) > 5.0);
    const auto extent = [](const Vertices& v, int axis) {
      return v.col(axis).maxCoeff() - v.col(axis).minCoeff();
    };
    QVERIFY2(std::abs(extent(wider, 1) / extent(t, 1) - 1.0) < 0.01,
             qPrintable(QString("%1 -> %2").arg(extent(t, 1)).arg(extent(wider, 1))));
    // Sections 1.1 times as wide and deep, lengths kept: about 1.1^2 the volume.
    const double ratio = enclosedVolume(template_->mesh.faces, wider) /
                         enclosedVolume(template_->mesh.faces, t);
    QVERIFY2(std::abs(ratio - 1.21) < 0.03, qPrintable(QString::number(ratio)));
  }

  void deformIsThreadSafe() {
    const BodyDeformer deformer(*template_);
    SubjectPose pose = deformer.templatePose();
    pose.morphs[0] = 1.0;
    Vertices a, b;
    std::thread one([&] { a = deformer.deform(pose); });
    std::thread two([&] { b = deformer.deform(pose); });
    one.join();
    two.join();
    QVERIFY(a == b);
  }
};

QTEST_APPLESS_MAIN(SynthBodyDeformerTest)
#include "SynthBodyDeformerTest.moc"
