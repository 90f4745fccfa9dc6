// The synthetic template's measurement definitions (TemplateLandmarks.cpp) on sampled subjects:
// each circumference's plane cuts its body part in one closed loop, so the value is the girth
// of that part and cannot jump to another chain (a half torso, a piece of the jaw) when the body
// changes a little, e.g. between a subject and its prediction.
#include "core/population/synthetic/SyntheticPopulation.h"

#include "core/measure/Circumference.h"
#include "core/measure/Measurer.h"
#include "core/measure/PlaneSlice.h"
#include "core/mesh/MeshTopology.h"
#include "core/population/synthetic/BodyTemplate.h"

#include "tests/core/population/ExtremeScores.h"

#include <QtTest>

#include <cmath>
#include <memory>
#include <set>
#include <string>

using namespace mensura;
using namespace mensura::synth;

namespace {

// Circumferences known not to be one loop on every subject yet (none now; the chest was,
// until the template's armpits were raised above its level).
const std::set<std::string> notYetOneLoop{};

// The slice of each circumference's part on `vertices`: "" when it is one closed chain, else
// what it is. set: in, the measurement set; topology: in, of its faces; vertices: in.
std::string sliceProblems(const MeasurementSet& set, const MeshTopology& topology,
                          const Vertices& vertices, const std::string& who) {
  std::string problems;
  for (const MeasurementDefinition& m : set.measurements) {
    const auto* c = std::get_if<CircumferenceDefinition>(&m.shape);
    if (!c || notYetOneLoop.count(m.name)) continue;
    const SliceDomain domain(topology, set.parts[std::size_t(c->part)].faces);
    const VertexPlane plane{c->point, c->normal, c->normalAxis};
    const std::vector<SliceChain> chains = slicePlane(domain, vertices, plane.on(vertices));
    if (chains.size() == 1 && chains.front().closed) continue;
    problems += " " + who + " " + m.name + ": " + std::to_string(chains.size()) + " chain(s)" +
                (chains.empty() || !chains.front().closed ? ", open" : "") + ";";
  }
  return problems;
}

} // namespace

class SynthTemplateLandmarksTest : public QObject {
  Q_OBJECT
private slots:
  void neckPlaneNormalSpansTheNeck() {
    // The neck girth's normal is fixed, the template's line from low on the back of the neck to
    // the top of the head: a few mm apart (both in the neck band) two landmarks tilted it with
    // the mesh noise by 10-25 degrees, and taken on each body it tilted forward as a thick neck
    // grew. It must lie along the neck.
    for (Resolution r : {Resolution::Low, Resolution::Medium}) {
      const auto t = sharedBodyTemplate(r);
      const auto& neck = std::get<CircumferenceDefinition>(
          t->measurementSet.measurements[std::size_t(t->measurementSet.indexOf("neck_circumference"))].shape);
      QVERIFY2(!neck.normalAxis.has_value(), toString(r));
      // Within 12 degrees of the neck's own axis (base to top of the template's skeleton).
      const TemplateSkeleton& k = BodyShape::skeleton();
      const Vec3 along = (k.neckTop - k.neckBase).normalized();
      const double degrees = std::acos(neck.normal.normalized().dot(along)) * 180.0 / M_PI;
      qInfo("%s: neck normal %.1f degrees from the neck axis", toString(r), degrees);
      QVERIFY2(degrees < 12.0, toString(r));
    }
  }

  void circumferencesAreOneClosedLoopInTheirPart() {
    const auto t = sharedBodyTemplate(Resolution::Low);
    const MeshTopology topology(t->mesh.faces, t->mesh.vertexCount());
    std::string problems = sliceProblems(t->measurementSet, topology, t->mesh.vertices, "template");
    SyntheticOptions options;
    options.subjects = 16;
    options.seed = 1;
    options.resolution = Resolution::Low;
    const TrainingSet set = generateSyntheticPopulation(options);
    for (const TrainingSubject& s : set.subjects)
      problems += sliceProblems(set.measurementSet, topology, s.vertices, s.id);
    QVERIFY2(problems.empty(), problems.c_str());
  }

  void chestGirthIsOneTorsoLoopClearOfTheArms() {
    // The chest girth's horizontal plane (at ANSUR's chest height, a few cm below the armpit)
    // must cut the torso in one closed loop and pass under the armpits: the whole body's slice
    // there is three loops, torso and two arms, and the girth is the one asked for. Sampled
    // subjects of both sexes and the +-3 SD extremes.
    const auto t = sharedBodyTemplate(Resolution::Low);
    const BodyFitter fitter(*t);
    const Measurer measurer(t->mesh.faces, t->measurementSet);
    const MeshTopology topology(t->mesh.faces, t->mesh.vertexCount());
    const int chest = t->measurementSet.indexOf("chest_circumference");
    const auto& definition = std::get<CircumferenceDefinition>(t->measurementSet.measurements[std::size_t(chest)].shape);
    QCOMPARE(t->measurementSet.parts[std::size_t(definition.part)].name, std::string("torso"));
    const SliceDomain torso(topology, t->measurementSet.parts[std::size_t(definition.part)].faces);
    std::vector<int> all(std::size_t(t->mesh.faceCount()));
    for (int f = 0; f < t->mesh.faceCount(); ++f) all[std::size_t(f)] = f;
    const SliceDomain body(topology, all);
    const VertexPlane plane{definition.point, definition.normal, definition.normalAxis};

    struct Case {
      std::string name;
      BodyTargets targets;
      double tolerance; // relative, of the chest girth against its target
    };
    std::vector<Case> cases;
    const SubjectSampler sampler(2);
    for (int i = 0; i < 50; ++i) {
      const Sex sex = i % 2 ? Sex::Male : Sex::Female;
      cases.push_back({"subject " + std::to_string(i), sampler.subject(i, sex).targets, 0.01});
    }
    for (Sex sex : {Sex::Female, Sex::Male})
      for (const auto& [name, scores] : testing::extremeScores())
        cases.push_back({std::string(makehuman::toString(sex)) + " " + name,
                         SubjectSampler::targetsFor(sex, scores), 0.03});
    std::string problems;
    for (const Case& c : cases) {
      const Vertices v = fitter.fit(c.targets);
      const std::vector<SliceChain> loops = slicePlane(torso, v, plane.on(v));
      if (loops.size() != 1 || !loops.front().closed)
        problems += " " + c.name + ": torso slice of " + std::to_string(loops.size()) + " chain(s)" +
                    (loops.empty() || !loops.front().closed ? ", open" : "") + ";";
      const std::vector<SliceChain> whole = slicePlane(body, v, plane.on(v));
      if (whole.size() != 3) problems += " " + c.name + ": body slice of " + std::to_string(whole.size()) + " chains;";
      const double target = c.targets.values.at("chestcircumference");
      const double value = measurer.measure(chest, v);
      if (!(std::abs(value / target - 1.0) <= c.tolerance))
        problems += " " + c.name + ": chest " + std::to_string(value) + " mm for " + std::to_string(target) + ";";
    }
    QVERIFY2(problems.empty(), problems.c_str());
  }
};

QTEST_GUILESS_MAIN(SynthTemplateLandmarksTest)
#include "SynthTemplateLandmarksTest.moc"
