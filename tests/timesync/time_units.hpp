#pragma once
#include <cstdint>

namespace ravon::timesync::testing {

inline constexpr std::int64_t kMs = 1'000'000;  // ns

}  // namespace ravon::timesync::testing
