#include "timesync/lookup_status.hpp"

namespace ravon::timesync {

const char* to_string(LookupStatus status) {
  switch (status) {
    case LookupStatus::kPose:
      return "pose";
    case LookupStatus::kNotYet:
      return "not yet";
    case LookupStatus::kTooOld:
      return "too old";
    case LookupStatus::kGap:
      return "gap";
  }
  return "unknown";
}

}  // namespace ravon::timesync
