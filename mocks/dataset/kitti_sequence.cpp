#include <string>
#include <system_error>

#include "mocks/dataset/image_files.hpp"
#include "mocks/dataset/kitti.hpp"
#include "mocks/dataset/text.hpp"

namespace ravon::mocks::dataset {
namespace {

namespace fs = std::filesystem;

hal::Status same_names(const std::vector<fs::path>& left, const fs::path& left_folder,
                       const std::vector<fs::path>& right, const fs::path& right_folder) {
  const std::string counts = " (" + left_folder.string() + " has " + std::to_string(left.size()) +
                             " images, " + right_folder.string() + " has " + std::to_string(right.size()) +
                             " images)";
  for (std::size_t i = 0; i < std::min(left.size(), right.size()); ++i) {
    if (left[i].filename() != right[i].filename()) {
      const bool left_first = left[i].filename() < right[i].filename();
      const fs::path& lonely = left_first ? left[i] : right[i];
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             lonely.string() + " has no image of the same name in the other camera" + counts);
    }
  }
  if (left.size() != right.size()) {
    const fs::path& lonely = left.size() > right.size() ? left[right.size()] : right[left.size()];
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           lonely.string() + " has no image of the same name in the other camera" + counts);
  }
  if (left.empty())
    return hal::make_error(hal::ErrorCode::kInvalidData, left_folder.string() + ": no PNG images");
  return {};
}

hal::Result<std::vector<hal::StampedPose>> load_poses(const fs::path& file,
                                                      const std::vector<std::int64_t>& times) {
  auto text = read_text_file(file);
  if (!text) return tl::unexpected(text.error());
  auto poses = parse_kitti_poses(*text, file.string());
  if (!poses) return tl::unexpected(poses.error());
  if (poses->size() != times.size()) {
    return hal::make_error(hal::ErrorCode::kInvalidData, file.string() + ": " +
                                                             std::to_string(poses->size()) + " poses for " +
                                                             std::to_string(times.size()) + " frames");
  }
  std::vector<hal::StampedPose> stamped;
  stamped.reserve(poses->size());
  for (std::size_t i = 0; i < poses->size(); ++i) stamped.push_back({times[i], (*poses)[i]});
  return stamped;
}

}  // namespace

hal::Result<StereoDataset> load_kitti_sequence(const fs::path& sequence_folder) {
  const fs::path folder =
      sequence_folder.filename().empty() ? sequence_folder.parent_path() : sequence_folder;
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    return hal::make_error(hal::ErrorCode::kIo,
                           "KITTI sequence folder " + folder.string() + " does not exist");
  }
  const fs::path left_folder = folder / "image_0";
  const fs::path right_folder = folder / "image_1";
  auto left = list_files(left_folder, ".png");
  if (!left) return tl::unexpected(left.error());
  auto right = list_files(right_folder, ".png");
  if (!right) return tl::unexpected(right.error());
  if (auto status = same_names(*left, left_folder, *right, right_folder); !status) {
    return tl::unexpected(status.error());
  }

  const fs::path times_file = folder / "times.txt";
  auto times_text = read_text_file(times_file);
  if (!times_text) return tl::unexpected(times_text.error());
  auto times = parse_kitti_times(*times_text, times_file.string());
  if (!times) return tl::unexpected(times.error());
  if (times->size() != left->size()) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           times_file.string() + ": " + std::to_string(times->size()) + " time stamps for " +
                               std::to_string(left->size()) + " image pairs in " + left_folder.string());
  }

  const fs::path calib_file = folder / "calib.txt";
  auto calib_text = read_text_file(calib_file);
  if (!calib_text) return tl::unexpected(calib_text.error());
  auto projections = parse_kitti_calib(*calib_text, calib_file.string());
  if (!projections) return tl::unexpected(projections.error());
  ImageFileReader reader;
  auto first = reader.read(left->front());
  if (!first) return tl::unexpected(first.error());
  auto calibration =
      kitti_stereo_calibration(*projections, first->width(), first->height(), calib_file.string());
  if (!calibration) return tl::unexpected(calibration.error());

  StereoDataset dataset;
  dataset.description = "KITTI odometry " + folder.string();
  dataset.calibration = *calibration;
  dataset.ground_truth_frame = GroundTruthFrame::kLeftCamera;
  dataset.pairs.reserve(left->size());
  for (std::size_t i = 0; i < left->size(); ++i) {
    PlaybackPair pair;
    pair.left_file = (*left)[i];
    pair.right_file = (*right)[i];
    pair.left_stamps = pair.right_stamps = dataset_stamps((*times)[i]);
    pair.left_frame_id = pair.right_frame_id = pair.sequence = i;
    dataset.pairs.push_back(std::move(pair));
  }

  const fs::path poses_file =
      folder.parent_path().parent_path() / "poses" / (folder.filename().string() + ".txt");
  if (fs::exists(poses_file, error)) {
    auto poses = load_poses(poses_file, *times);
    if (!poses) return tl::unexpected(poses.error());
    dataset.ground_truth = std::move(*poses);
  }
  return dataset;
}

}  // namespace ravon::mocks::dataset
