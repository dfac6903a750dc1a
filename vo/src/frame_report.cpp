#include "vo/frame_report.hpp"

namespace ravon::vo {

const char* to_string(FailureReason reason) {
  switch (reason) {
    case FailureReason::kNone:
      return "none";
    case FailureReason::kEmptyImage:
      return "empty image";
    case FailureReason::kSizeMismatch:
      return "image size does not match the calibration";
    case FailureReason::kUnsupportedFormat:
      return "pixel format is not 8-bit grey";
    case FailureReason::kBlankImage:
      return "blank image (black, blinded or covered)";
    case FailureReason::kIdenticalFrames:
      return "identical to the previous frame";
    case FailureReason::kTooFewFeatures:
      return "too few tracked stereo features";
    case FailureReason::kTooFewInliers:
      return "too few inliers";
    case FailureReason::kNumericalFailure:
      return "pose estimate is not finite";
  }
  return "unknown";
}

}  // namespace ravon::vo
