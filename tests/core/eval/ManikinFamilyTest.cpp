// A model's boundary-manikin family: its targets are the keys' Gaussian from the model's own
// statistics, every body is predicted to meet its keys and reported as it goes, a cancel stops
// it, and the written folder holds one mesh of the model's topology per body and a CSV of the
// targets and achieved values; bad keys and unwritable folders are refused with a reason.
#include "core/eval/ManikinFamily.h"

#include "../model/ToyPopulation.h"
#include "core/common/InputError.h"
#include "core/io/CsvTable.h"
#include "core/io/MeshFile.h"
#include "core/model/Training.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

using namespace mensura;

class ManikinFamilyTest : public QObject {
  Q_OBJECT
  std::shared_ptr<const Model> model_;
  std::unique_ptr<Predictor> predictor_;
  ManikinRequest request_;

  int index(const std::string& name) const { return model_->measurementSet.indexOf(name); }

private slots:
  void initTestCase() {
    model_ = std::make_shared<const Model>(trainModel(test::toyTrainingSet(30, 1500, 3)));
    predictor_ = std::make_unique<Predictor>(model_);
    request_.keys = {index("stature"), index("waist")};
    request_.coverage = 0.9;
  }

  void targetsComeFromTheModelsStatistics() {
    const ManikinFamily family = manikinTargets(*model_, request_);
    QCOMPARE(int(family.values.rows()), 4); // 2 keys, axis ends
    // Chi-squared with 2 degrees of freedom: r^2 = -2 ln(1 - coverage).
    QVERIFY(std::abs(family.radius - std::sqrt(-2.0 * std::log(0.1))) < 1e-9);
    const MeasurementStatistics& s = model_->measurementStatistics;
    Eigen::Matrix2d covariance;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        covariance(a, b) =
            s.covariance(request_.keys[std::size_t(a)], request_.keys[std::size_t(b)]);
    const Eigen::Vector2d mean(s.mean[request_.keys[0]], s.mean[request_.keys[1]]);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (Eigen::Index body = 0; body < family.values.rows(); ++body) {
      const Eigen::Vector2d d = family.values.row(body).transpose() - mean;
      QVERIFY(std::abs(std::sqrt(d.dot(covariance.ldlt().solve(d))) - family.radius) < 1e-6);
      sum += d;
    }
    QVERIFY(sum.norm() < 1e-6 * mean.norm()); // the axis ends pair up about the mean
  }

  void badKeysAreRefused() {
    ManikinRequest none = request_;
    none.keys.clear();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, manikinTargets(*model_, none));
    ManikinRequest outside = request_;
    outside.keys.push_back(model_->measurementCount());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, manikinTargets(*model_, outside));
    ManikinRequest coverage = request_;
    coverage.coverage = 1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, manikinTargets(*model_, coverage));
  }

  void everyBodyMeetsItsKeys() {
    std::vector<std::pair<int, int>> reported;
    const std::vector<Manikin> family = predictManikins(
        *predictor_, request_, [&](int done, int total) { reported.emplace_back(done, total); });
    const ManikinFamily targets = manikinTargets(*model_, request_);
    QCOMPARE(int(family.size()), 4);
    QCOMPARE(reported, (std::vector<std::pair<int, int>>{{1, 4}, {2, 4}, {3, 4}, {4, 4}}));
    for (std::size_t b = 0; b < family.size(); ++b) {
      QCOMPARE(family[b].name, targets.names[b]);
      for (std::size_t a = 0; a < request_.keys.size(); ++a) {
        const auto key = std::size_t(request_.keys[a]);
        QCOMPARE(*family[b].targets[key], targets.values(Eigen::Index(b), Eigen::Index(a)));
        const double achieved = family[b].result.measurements[key].achieved;
        QVERIFY2(std::abs(achieved - *family[b].targets[key]) < 1.0,
                 qPrintable(QString("%1: %2 for %3")
                                .arg(family[b].name.c_str())
                                .arg(achieved)
                                .arg(*family[b].targets[key])));
      }
      // The other measurements are inferred, not set.
      QCOMPARE(std::count_if(family[b].targets.begin(), family[b].targets.end(),
                             [](const auto& t) { return t.has_value(); }),
               std::ptrdiff_t(2));
    }
  }

  void cancelStopsTheFamily() {
    CancellationSource source;
    int done = 0;
    QVERIFY_THROWS_EXCEPTION(Cancelled, predictManikins(
                                            *predictor_, request_,
                                            [&](int d, int) {
                                              done = d;
                                              source.cancel();
                                            },
                                            source.token()));
    QCOMPARE(done, 1); // the body after the cancel was not predicted
  }

  void theFolderHoldsMeshesAndTheirMeasurements() {
    const std::vector<Manikin> family = predictManikins(*predictor_, request_);
    QTemporaryDir dir;
    const std::filesystem::path folder = std::filesystem::path(dir.path().toStdString()) / "family";
    const std::vector<std::filesystem::path> files =
        writeManikins(folder, *model_, family, request_, "obj");
    QCOMPARE(int(files.size()), 5);
    for (std::size_t b = 0; b < family.size(); ++b) {
      const TriangleMesh mesh = readMesh(files[b]);
      QCOMPARE(mesh.faces, model_->faces);
      QVERIFY((mesh.vertices - family[b].result.vertices).cwiseAbs().maxCoeff() < 1e-3);
    }
    QCOMPARE(files[0].filename().string(), std::string("manikin-01.obj"));
    const CsvTable csv = CsvTable::read(files.back());
    QCOMPARE(int(csv.rowCount()), 4);
    for (std::size_t b = 0; b < family.size(); ++b) {
      QCOMPARE(csv.cell(b, csv.column("placement")), family[b].name);
      const double stature = csv.number(b, csv.column("target_stature"));
      QVERIFY(std::abs(stature - *family[b].targets[std::size_t(index("stature"))]) < 1e-3);
      const double waist = csv.number(b, csv.column("waist"));
      QVERIFY(std::abs(waist -
                       family[b].result.measurements[std::size_t(index("waist"))].achieved) < 1e-3);
    }
  }

  void anUnwritableFolderIsNamed() {
    QTemporaryDir dir;
    const std::filesystem::path file = std::filesystem::path(dir.path().toStdString()) / "file";
    std::ofstream(file) << "not a folder";
    try {
      writeManikins(file / "family", *model_, {}, request_);
      QFAIL("a folder inside a file was written");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("family"), e.what());
    }
  }
};

QTEST_GUILESS_MAIN(ManikinFamilyTest)
#include "ManikinFamilyTest.moc"
