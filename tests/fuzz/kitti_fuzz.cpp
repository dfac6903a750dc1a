// The KITTI readers (calib.txt, times.txt, poses): any text is refused with a message or read into values
// that keep the readers' promises.
#include <cmath>
#include <cstdint>

#include "fuzz_input.hpp"
#include "mocks/dataset/kitti.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ravon;
  const auto input = fuzz::select(data, size);
  switch (input.selector % 3) {
    case 0: {
      auto calib = mocks::dataset::parse_kitti_calib(input.text, "calib.txt");
      if (!calib) break;
      for (double v : calib->left) fuzz::require(std::isfinite(v), "calib.txt value not finite");
      auto stereo = mocks::dataset::kitti_stereo_calibration(*calib, 1226, 370, "calib.txt");
      if (stereo) fuzz::require(stereo->left.fx > 0, "accepted a non-positive focal length");
      break;
    }
    case 1: {
      auto times = mocks::dataset::parse_kitti_times(input.text, "times.txt");
      if (!times) break;
      for (std::size_t i = 1; i < times->size(); ++i)
        fuzz::require((*times)[i] >= (*times)[i - 1], "times.txt accepted decreasing times");
      break;
    }
    default: {
      auto poses = mocks::dataset::parse_kitti_poses(input.text, "06.txt");
      if (!poses) break;
      for (const auto& pose : *poses)
        for (double v : pose.translation) fuzz::require(std::isfinite(v), "pose translation not finite");
      break;
    }
  }
  return 0;
}
