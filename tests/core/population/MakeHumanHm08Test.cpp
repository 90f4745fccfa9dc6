// The hm08 landmarks, parts and measurement set on MakeHuman's real base mesh and on bodies
// built from its real targets. Skips when ../shared/data/makehuman is absent.
#include "core/measure/Measurer.h"
#include "core/model/BodyMeasurements.h"
#include "core/population/makehuman/Hm08Landmarks.h"
#include "core/population/makehuman/Hm08MeasurementSet.h"
#include "core/population/makehuman/MakeHumanImporter.h"
#include "core/population/makehuman/MorphModel.h"

#include <QtTest>

#include <memory>
#include <set>

using namespace mensura;
using namespace mensura::makehuman;

namespace {

const std::filesystem::path dataDir = std::filesystem::path(MENSURA_SHARED_DATA_DIR) / "makehuman";

const BodyPart& partNamed(const MeasurementSet& set, const std::string& name) {
  for (const BodyPart& p : set.parts)
    if (p.name == name) return p;
  qFatal("no part %s", name.c_str());
}

// Number of edge-connected components of a triangle set.
int components(const Faces& faces, const std::vector<int>& part) {
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (int t : part)
    for (int k = 0; k < 3; ++k) {
      const int a = faces(t, k), b = faces(t, (k + 1) % 3);
      edges[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  std::map<int, int> parent;
  for (int t : part)
    parent[t] = t;
  const std::function<int(int)> find = [&](int t) {
    return parent[t] == t ? t : parent[t] = find(parent[t]);
  };
  for (const auto& [edge, ts] : edges)
    for (std::size_t i = 1; i < ts.size(); ++i)
      parent[find(ts[i])] = find(ts[0]);
  std::set<int> roots;
  for (int t : part)
    roots.insert(find(t));
  return static_cast<int>(roots.size());
}

} // namespace

class MakeHumanHm08Test : public QObject {
  Q_OBJECT
  std::unique_ptr<MorphModel> model_;
  MeasurementSet set_;

private slots:
  void initTestCase() {
    if (!std::filesystem::exists(dataDir / "base.obj"))
      QSKIP(qPrintable("MakeHuman data not found at " + QString::fromStdString(dataDir.string()) +
                       " (MENSURA_SHARED_DATA_DIR/makehuman); CI has it"));
    model_ = std::make_unique<MorphModel>(dataDir);
    set_ = hm08MeasurementSet(model_->base());
  }

  void baseBodyIsTheHm08SkinInMillimetres() {
    const TriangleMesh& body = model_->base().body;
    QCOMPARE(body.vertexCount(), hm08BodyVertexCount);
    QCOMPARE(body.faceCount(), 2 * 13378); // quads 0..13377, each split in two
    // PROVENANCE.md: body-only bounding box y -8.168..8.491 dm.
    QVERIFY(std::abs(body.vertices.col(1).minCoeff() - -816.8) < 0.1);
    QVERIFY(std::abs(body.vertices.col(1).maxCoeff() - 849.1) < 0.1);
    QVERIFY(std::abs(body.vertices.col(0).maxCoeff() - 496.3) < 0.1);
    QCOMPARE(model_->base().joints.size(), std::size_t{125});
    QVERIFY(model_->base().joints.count("r-knee"));
  }

  void landmarksAreMirrorPairsOrOnTheMidline() {
    const Vertices& v = model_->base().body.vertices;
    std::set<std::string> names;
    for (const Hm08Landmark& l : hm08LandmarkTable()) {
      QVERIFY2(names.insert(l.name).second, l.name.c_str());
      QVERIFY(l.right >= 0 && l.right < hm08BodyVertexCount);
      if (l.left < 0) {
        QVERIFY2(v(l.right, 0) == 0.0, l.name.c_str());
        continue;
      }
      QVERIFY2(v(l.right, 0) < 0.0, l.name.c_str()); // the body's right is -x
      QVERIFY2(v(l.left, 0) == -v(l.right, 0), l.name.c_str());
      QVERIFY2(v(l.left, 1) == v(l.right, 1) && v(l.left, 2) == v(l.right, 2), l.name.c_str());
    }
    QCOMPARE(set_.landmarks.at("top_of_head"), 881);
    QCOMPARE(set_.landmarks.at("acromion_left"), 8276);
  }

  void partsPartitionTheSurfaceIntoConnectedPieces() {
    const Faces& faces = model_->base().body.faces;
    std::vector<int> owner(faces.rows(), -1);
    const std::vector<std::string> partition = {
        "head",          "neck",           "torso",           "upper_arm_right",
        "forearm_right", "hand_right",     "upper_arm_left",  "forearm_left",
        "hand_left",     "thigh_right",    "lower_leg_right", "foot_right",
        "thigh_left",    "lower_leg_left", "foot_left"};
    for (std::size_t p = 0; p < partition.size(); ++p) {
      const BodyPart& part = partNamed(set_, partition[p]);
      QVERIFY2(part.faces.size() > 100, part.name.c_str());
      QVERIFY2(std::is_sorted(part.faces.begin(), part.faces.end()), part.name.c_str());
      QCOMPARE(components(faces, part.faces), 1);
      for (int t : part.faces) {
        QVERIFY2(owner[t] < 0, (part.name + " overlaps an earlier part").c_str());
        owner[t] = static_cast<int>(p);
      }
    }
    QVERIFY(std::count(owner.begin(), owner.end(), -1) == 0);
    for (const char* side : {"right", "left"}) {
      const std::string s = side;
      QCOMPARE(partNamed(set_, "arm_" + s).faces.size(),
               partNamed(set_, "upper_arm_" + s).faces.size() +
                   partNamed(set_, "forearm_" + s).faces.size() +
                   partNamed(set_, "hand_" + s).faces.size());
      QCOMPARE(partNamed(set_, "leg_" + s).faces.size(),
               partNamed(set_, "thigh_" + s).faces.size() +
                   partNamed(set_, "lower_leg_" + s).faces.size() +
                   partNamed(set_, "foot_" + s).faces.size());
    }
    QCOMPARE(partNamed(set_, "thigh_left").faces.size(),
             partNamed(set_, "thigh_right").faces.size());
    // Geometry: the thigh lies below the crotch (its cut rises 20-30 mm towards the hip, being
    // perpendicular to the thigh), the head above the throat.
    const Vertices& v = model_->base().body.vertices;
    const double crotch = v(set_.landmarks.at("crotch"), 1);
    for (int t : partNamed(set_, "thigh_right").faces)
      QVERIFY(v(faces(t, 0), 1) < crotch + 40.0);
    for (int t : partNamed(set_, "head").faces)
      QVERIFY(v(faces(t, 0), 1) > 590.0);
  }

  void everyCatalogueMeasurementIsDefined() {
    const auto& catalogue = bodyMeasurementCatalogue();
    QCOMPARE(set_.measurements.size(), catalogue.size());
    for (std::size_t i = 0; i < catalogue.size(); ++i) {
      QCOMPARE(set_.measurements[i].name, catalogue[i].name);
      QCOMPARE(set_.measurements[i].kind(), catalogue[i].kind);
      QCOMPARE(set_.measurements[i].ansurColumn, catalogue[i].ansurColumn);
    }
    QCOMPARE(set_.up, Eigen::Vector3d::UnitY());
    QCOMPARE(set_.front, Eigen::Vector3d::UnitZ());
    const auto& thigh = std::get<CircumferenceDefinition>(
        set_.measurements[set_.indexOf("thigh_circumference")].shape);
    QVERIFY(thigh.normalAxis.has_value()); // perpendicular to the thigh, from two landmarks
    QCOMPARE(set_.parts[thigh.part].name, std::string("thigh_right"));
    const auto& knee = std::get<CompositeDefinition>(
        set_.measurements[set_.indexOf("knee_circumference_left")].shape);
    QCOMPARE(knee.paths.size(), std::size_t{4});
  }

  void averageYoungAdultsHaveProvenanceStature() {
    // PROVENANCE.md sanity check: young, other macros default, 173.0 cm (male) and 159.0 cm
    // (female); with the young-averagemuscle-averageweight maxheight target at weight 1:
    // 245.3 / 231.2 cm, minheight: 136.4 / 122.3 cm.
    const Measurer measurer(model_->base().body.faces, set_);
    const int stature = set_.indexOf("stature");
    const auto statureOf = [&](double gender, double height) {
      MacroSettings s;
      s.gender = gender;
      s.height = height;
      const std::vector<WeightedTarget> w = macroTargetWeights(s);
      std::vector<std::string> names;
      for (const WeightedTarget& t : w)
        names.push_back(t.name);
      model_->load(names);
      return measurer.measure(stature, model_->morph(w));
    };
    QVERIFY(std::abs(statureOf(1.0, 0.5) - 1730.0) < 2.0);
    QVERIFY(std::abs(statureOf(0.0, 0.5) - 1590.0) < 2.0);
    QVERIFY(std::abs(statureOf(1.0, 1.0) - 2453.0) < 2.0);
    QVERIFY(std::abs(statureOf(0.0, 1.0) - 2312.0) < 2.0);
    QVERIFY(std::abs(statureOf(1.0, 0.0) - 1364.0) < 2.0);
    QVERIFY(std::abs(statureOf(0.0, 0.0) - 1223.0) < 2.0);
  }

  void landmarksStaySensibleOnSampledBodies() {
    MakeHumanImportOptions options;
    options.dataDir = dataDir;
    options.subjects = 24;
    options.seed = 2024;
    MakeHumanImportReport report;
    const TrainingSet set = importMakeHuman(options, &report);
    const auto& L = set.measurementSet.landmarks;
    std::vector<int> midline;
    for (int i = 0; i < hm08BodyVertexCount; ++i)
      if (set.templateMesh.vertices(i, 0) == 0.0) midline.push_back(i);
    for (const TrainingSubject& s : set.subjects) {
      const Vertices& v = s.vertices;
      const auto y = [&](const char* n) { return v(L.at(n), 1); };
      const QByteArray id = QByteArray::fromStdString(s.id);
      // Stature's landmark stays the top of the head.
      QVERIFY2(v.col(1).maxCoeff() - y("top_of_head") < 2.0, id);
      // The crotch stays at the bottom of the trunk's midline (within the genital bulge).
      double lowest = 1e9;
      for (int i : midline)
        if (v(i, 1) < y("omphalion")) lowest = std::min(lowest, v(i, 1));
      QVERIFY2(y("crotch") - lowest < 30.0, id);
      QVERIFY2(y("crotch") < y("trochanterion_right") && y("crotch") > y("midpatella_right"), id);
      // Heel and toe tip stay the foot's back and front.
      double minZ = 1e9, maxZ = -1e9;
      for (int i = 0; i < v.rows(); ++i)
        if (v(i, 0) < 0 && v(i, 1) < y("lateral_malleolus_right")) {
          minZ = std::min(minZ, v(i, 2));
          maxZ = std::max(maxZ, v(i, 2));
        }
      QVERIFY2(v(L.at("pternion_right"), 2) - minZ < 5.0, id);
      QVERIFY2(maxZ - v(L.at("acropodion_right"), 2) < 2.0, id);
      // Shoulder landmarks keep their order: axilla below acromion, trapezius medial of it.
      QVERIFY2(y("acromion_right") - y("axilla_right") > 50.0, id);
      QVERIFY2(v(L.at("trapezius_right"), 0) > v(L.at("acromion_right"), 0) + 60.0, id);
      // Levels from top to bottom.
      QVERIFY2(y("cervicale") > y("thelion_right") && y("thelion_right") > y("omphalion") &&
                   y("omphalion") > y("buttock_point_right") &&
                   y("buttock_point_right") > y("gluteal_furrow_right") &&
                   y("midpatella_right") > y("calf_point_right") &&
                   y("calf_point_right") > y("lateral_malleolus_right"),
               id);
    }
    // The bodies are symmetric, so are left and right measurements.
    const MeasurementSet& m = set.measurementSet;
    for (const char* stem : {"foot_length", "lower_leg_length", "upper_leg_length",
                             "upper_arm_length", "knee_circumference", "arm_circumference"})
      for (int i = 0; i < report.measurements.rows(); ++i)
        QVERIFY(std::abs(report.measurements(i, m.indexOf(std::string(stem) + "_left")) -
                         report.measurements(i, m.indexOf(std::string(stem) + "_right"))) < 0.5);
  }
};

QTEST_APPLESS_MAIN(MakeHumanHm08Test)
#include "MakeHumanHm08Test.moc"
