// Where the real data (KITTI and EuRoC excerpts) lies for tests and benchmarks.
#pragma once

#include <cstdlib>
#include <filesystem>

namespace ravon::test_support {

// $RAVON_SHARED_DATA when set (ctest sets it), else ../shared/data next to the source tree. The folder
// may be absent: callers check the part they need and skip, naming it, when it is not there.
inline std::filesystem::path shared_data() {
  const char* root = std::getenv("RAVON_SHARED_DATA");
  return std::filesystem::path(root != nullptr ? root : RAVON_SHARED_DATA_DEFAULT);
}

}  // namespace ravon::test_support
