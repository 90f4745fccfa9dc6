#pragma once
// The paper's Table 3 error of a knee or arm circumference: the sum of the absolute errors of
// the geodesics it is made of, each measured on the prediction and on the true body. (Mensura
// fits the sum as one measurement, so its parts may err in opposite directions; this error
// shows that, where the composite's own error would hide it.) Needs the true mesh, so it applies
// to the `real` protocol.

#include "core/measure/Measurer.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace mensura::eval {

class CompositePartErrors {
public:
  // faces, set: in, the topology and the measurement set of the model.
  CompositePartErrors(const Faces& faces, const MeasurementSet& set);

  // Per measurement of `set`: for a composite, sum over its paths of
  // |path(predicted) - path(truth)|; nullopt for every other kind.
  std::vector<std::optional<double>> errors(const Vertices& predicted, const Vertices& truth) const;
  bool any() const { return !owners_.empty(); }

private:
  std::optional<Measurer> parts_; // one geodesic per composite path
  std::vector<int> owners_;       // for each part, the index of its composite in `set`
  int measurementCount_ = 0;
};

} // namespace mensura::eval
