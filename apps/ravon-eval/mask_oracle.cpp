#include "mask_oracle.hpp"

#include <cmath>

namespace ravon::eval {
namespace {

bool marked(const cv::Mat& mask, const vo::StereoObservation& seen) {
  const int u = static_cast<int>(std::lround(seen.u_left));
  const int v = static_cast<int>(std::lround(seen.v));
  return u >= 0 && v >= 0 && u < mask.cols && v < mask.rows && mask.at<std::uint8_t>(v, u) != 0;
}

}  // namespace

void MaskOracle::classify(std::span<const vo::Correspondence> correspondences,
                          const vo::MotionPrior& /*prior*/, const vo::StereoGeometry& /*geometry*/,
                          std::span<vo::TrackClass> verdicts) {
  for (std::size_t k = 0; k < correspondences.size(); ++k) {
    const vo::Correspondence& c = correspondences[k];
    verdicts[k] = marked(keyframe_, c.previous) || marked(current_, c.current) ? vo::TrackClass::kWrongFlow
                                                                               : vo::TrackClass::kConsistent;
  }
}

}  // namespace ravon::eval
