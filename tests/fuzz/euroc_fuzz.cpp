// The EuRoC/ASL readers (data.csv, sensor.yaml, ground truth CSV and TUM): any text is refused with a
// message or read into values that keep the readers' promises.
#include <cmath>
#include <cstdint>

#include "fuzz_input.hpp"
#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/trajectory_files.hpp"

namespace {

void check_increasing(const std::vector<ravon::hal::StampedPose>& poses) {
  for (std::size_t i = 1; i < poses.size(); ++i)
    ravon::fuzz::require(poses[i].t_ns > poses[i - 1].t_ns, "trajectory accepted non-increasing times");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ravon;
  const auto input = fuzz::select(data, size);
  switch (input.selector % 4) {
    case 0: {
      auto entries = mocks::dataset::parse_image_stream_csv(input.text, "data.csv");
      if (!entries) break;
      for (std::size_t i = 1; i < entries->size(); ++i)
        fuzz::require((*entries)[i].t_ns > (*entries)[i - 1].t_ns, "data.csv accepted non-increasing times");
      break;
    }
    case 1: {
      auto sensor = mocks::dataset::parse_asl_camera_yaml(input.text, "sensor.yaml");
      if (sensor)
        fuzz::require(sensor->intrinsics.width > 0 && std::isfinite(sensor->intrinsics.fx),
                      "sensor.yaml accepted a bad resolution or focal length");
      break;
    }
    case 2: {
      auto poses = mocks::dataset::parse_euroc_groundtruth_csv(input.text, "data.csv");
      if (poses) check_increasing(*poses);
      break;
    }
    default: {
      auto poses = mocks::dataset::parse_tum_trajectory(input.text, "groundtruth_tum.txt");
      if (poses) check_increasing(*poses);
      break;
    }
  }
  return 0;
}
