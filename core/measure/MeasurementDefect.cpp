#include "core/measure/MeasurementDefect.h"

namespace mensura {

const char* describe(MeasurementDefect defect) {
  switch (defect) {
  case MeasurementDefect::None: return "none";
  case MeasurementDefect::NoSlice: return "the plane does not cut the body part";
  case MeasurementDefect::OpenChain: return "the plane leaves the body part (open slice)";
  case MeasurementDefect::SeveralLoops: return "the plane cuts the body part in several loops";
  case MeasurementDefect::MissesPoint: return "the measurement's point is not on its body part";
  }
  return "unknown";
}

} // namespace mensura
