#include "vo/params.hpp"

#include <string_view>

namespace ravon::vo {

const char* to_string(Estimator estimator) {
  return estimator == Estimator::kWindow ? "window" : "two-frame";
}

bool parse_estimator(const char* text, Estimator& estimator) {
  const std::string_view t(text);
  if (t == "window") {
    estimator = Estimator::kWindow;
  } else if (t == "two-frame") {
    estimator = Estimator::kTwoFrame;
  } else {
    return false;
  }
  return true;
}

}  // namespace ravon::vo
