#include "mask_oracle.hpp"

#include <cmath>

namespace ravon::sweep {

void MaskOracle::classify(std::span<const vo::Correspondence> correspondences,
                          const vo::MotionPrior& /*prior*/, const vo::StereoGeometry& /*geometry*/,
                          std::span<vo::TrackClass> verdicts) {
  for (std::size_t k = 0; k < correspondences.size(); ++k) {
    const vo::StereoObservation& seen = correspondences[k].previous;
    const int u = static_cast<int>(std::lround(seen.u_left));
    const int v = static_cast<int>(std::lround(seen.v));
    const bool on_disturber =
        u >= 0 && v >= 0 && u < mask_.cols && v < mask_.rows && mask_.at<std::uint8_t>(v, u) != 0;
    verdicts[k] = on_disturber ? vo::TrackClass::kWrongFlow : vo::TrackClass::kConsistent;
  }
}

}  // namespace ravon::sweep
