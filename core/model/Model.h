#pragma once
// What `mensura-cli train` learns from a TrainingSet and what every prediction reads: the PCA
// shape space, the feature-analysis map (paper §3.2), the training measurements' statistics
// and the topology with its measurement set. Immutable once built; shared read-only by threads.

#include "core/measure/MeasurementDefinition.h"
#include "core/mesh/TriangleMesh.h"

#include <Eigen/Core>
#include <string>

namespace mensura {

// X = mean + basis * W, with W the PCA weights; component i has standard deviation sd[i].
struct ShapeSpace {
  Eigen::VectorXd mean;  // 3m, flattened row-major vertices
  Eigen::MatrixXd basis; // 3m x k, orthonormal columns, by decreasing variance
  Eigen::VectorXd sd;    // k, standard deviation of each weight over the training set
};

// Normalised weights W/sd = coefficients * [P; 1] for a full measurement vector P (in mm).
struct FeatureAnalysis {
  Eigen::MatrixXd coefficients; // k x (M + 1); the last column is the intercept
  double ridge = 0.0;           // Tikhonov weight used when the system was ill-conditioned
                                // (the median of componentRidges)
  Eigen::VectorXd componentRidges; // k: the Tikhonov weight of each component (GCV, see
                                   // core/model/FeatureAnalysis.h)
};

// Of the training subjects' measurements: slider ranges, inference of unset measurements and
// the evaluation protocols' Gaussian all come from here.
struct MeasurementStatistics {
  Eigen::VectorXd mean;       // M
  Eigen::MatrixXd covariance; // M x M
  Eigen::VectorXd min;        // M
  Eigen::VectorXd max;        // M
};

// What training keeps of its bodies so that any body can be judged against them
// (core/model/Plausibility): how rough, how far from the mean and how sharply bent they are.
struct PlausibilityReference {
  Eigen::VectorXd roughness;          // each training body's Laplacian energy (mm^2), ascending
  int leadingComponents = 0;          // the components carrying 99.9% of the shape variance
  Eigen::VectorXd leadingMahalanobis; // each training body's |z| over those, ascending
  Eigen::VectorXf vertexBend;         // per vertex: the largest |umbrella Laplacian| (mm) of
                                      // the training bodies there
};

struct Model {
  std::string name;              // of the training set
  std::string sex;               // of its subjects: "female", "male", "mixed" or "" (unknown)
  Faces faces;                   // the template topology
  MeasurementSet measurementSet; // definitions valid for `faces`
  ShapeSpace shapeSpace;
  FeatureAnalysis featureAnalysis;
  MeasurementStatistics measurementStatistics;
  Eigen::MatrixXd trainingMeasurements; // n x M, row i = subject i
  PlausibilityReference plausibility;

  int measurementCount() const { return static_cast<int>(measurementSet.measurements.size()); }
  int componentCount() const { return static_cast<int>(shapeSpace.sd.size()); }
  int vertexCount() const { return static_cast<int>(shapeSpace.mean.size() / 3); }
  // The largest Laplacian energy of a training mesh.
  double maxTrainingRoughness() const {
    return plausibility.roughness.size() > 0 ? plausibility.roughness.maxCoeff() : 0.0;
  }
};

} // namespace mensura
