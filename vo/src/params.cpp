#include "vo/params.hpp"

namespace ravon::vo {

const char* to_string(Estimator estimator) {
  return estimator == Estimator::kWindow ? "window" : "two-frame";
}

}  // namespace ravon::vo
