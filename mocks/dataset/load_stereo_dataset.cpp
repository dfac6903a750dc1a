#include <system_error>

#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/kitti.hpp"
#include "mocks/dataset/stereo_dataset.hpp"

namespace ravon::mocks::dataset {

hal::Result<StereoDataset> load_stereo_dataset(const std::filesystem::path& folder, PairingPolicy pairing) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    return hal::make_error(hal::ErrorCode::kIo, "dataset folder " + folder.string() + " does not exist");
  }
  if (std::filesystem::exists(folder / "calib.txt", error) &&
      std::filesystem::is_directory(folder / "image_0", error)) {
    return load_kitti_sequence(folder);
  }
  if (find_asl_root(folder)) return load_euroc_sequence(folder, pairing);
  return hal::make_error(hal::ErrorCode::kConfig,
                         folder.string() +
                             ": neither a KITTI sequence (calib.txt, image_0/) nor an ASL/EuRoC "
                             "folder (cam0/ or mav0/cam0/)");
}

}  // namespace ravon::mocks::dataset
