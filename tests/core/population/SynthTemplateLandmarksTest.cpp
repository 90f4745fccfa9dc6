// The synthetic template's measurement definitions (TemplateLandmarks.cpp) on sampled subjects:
// each circumference's plane cuts its body part in one closed loop, so the value is the girth
// of that part and cannot jump to another chain (a half torso, a piece of the jaw) when the body
// changes a little, e.g. between a subject and its prediction.
#include "core/population/synthetic/SyntheticPopulation.h"

#include "core/measure/Circumference.h"
#include "core/measure/PlaneSlice.h"
#include "core/mesh/MeshTopology.h"
#include "core/population/synthetic/BodyTemplate.h"

#include <QtTest>

#include <memory>
#include <set>
#include <string>

using namespace mensura;
using namespace mensura::synth;

namespace {

// Circumferences known not to be one loop on every subject yet, and why:
//  - chest: on a quarter of the subjects the level of the chest point meets the armpit, where
//    the torso part ends, so the torso's slice there is open (front and back halves, or one
//    side missing); the whole mesh's slice there runs around an arm too.
const std::set<std::string> notYetOneLoop{"chest_circumference"};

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
    // The neck girth's normal runs between two landmarks on the back of the neck; a few mm
    // apart (both pulled into the neck band) it tilts with the mesh noise by 10-25 degrees.
    for (Resolution r : {Resolution::Low, Resolution::Medium}) {
      const auto t = sharedBodyTemplate(r);
      const Vec3 axis = t->landmarkPosition("neck_back_high") - t->landmarkPosition("neck_back_low");
      QVERIFY2(axis.norm() > 60.0, toString(r));
      // Within 10 degrees of the neck's own axis (base to top of the template's skeleton).
      const TemplateSkeleton& k = BodyShape::skeleton();
      const Vec3 neck = (k.neckTop - k.neckBase).normalized();
      QVERIFY2(axis.normalized().dot(neck) > std::cos(10.0 * M_PI / 180.0), toString(r));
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
};

QTEST_GUILESS_MAIN(SynthTemplateLandmarksTest)
#include "SynthTemplateLandmarksTest.moc"
