#include <string>
#include <system_error>

#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/text.hpp"
#include "mocks/dataset/trajectory_files.hpp"

namespace ravon::mocks::dataset {
namespace {

namespace fs = std::filesystem;

struct AslCamera {
  std::vector<ImageStreamEntry> entries;
  AslCameraSensor sensor;
  fs::path csv_file;
};

hal::Result<AslCamera> load_camera(const fs::path& camera_folder) {
  AslCamera camera;
  camera.csv_file = camera_folder / "data.csv";
  auto csv = read_text_file(camera.csv_file);
  if (!csv) return tl::unexpected(csv.error());
  auto entries = parse_image_stream_csv(*csv, camera.csv_file.string());
  if (!entries) return tl::unexpected(entries.error());
  camera.entries = std::move(*entries);
  const fs::path yaml_file = camera_folder / "sensor.yaml";
  auto yaml = read_text_file(yaml_file);
  if (!yaml) return tl::unexpected(yaml.error());
  auto sensor = parse_asl_camera_yaml(*yaml, yaml_file.string());
  if (!sensor) return tl::unexpected(sensor.error());
  camera.sensor = *sensor;
  return camera;
}

}  // namespace

hal::Result<fs::path> find_asl_root(const fs::path& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    return hal::make_error(hal::ErrorCode::kIo, "ASL folder " + folder.string() + " does not exist");
  }
  for (const fs::path& candidate : {folder, folder / "mav0"}) {
    if (fs::is_directory(candidate / "cam0", error)) return candidate;
  }
  return hal::make_error(
      hal::ErrorCode::kIo,
      folder.string() + ": neither it nor its mav0/ holds a cam0/ folder (ASL/EuRoC layout)");
}

hal::Result<StereoDataset> load_euroc_sequence(const fs::path& folder, PairingPolicy pairing) {
  auto root = find_asl_root(folder);
  if (!root) return tl::unexpected(root.error());
  auto left = load_camera(*root / "cam0");
  if (!left) return tl::unexpected(left.error());
  auto right = load_camera(*root / "cam1");
  if (!right) return tl::unexpected(right.error());
  auto paired = pair_by_timestamp(left->entries, left->csv_file.string(), right->entries,
                                  right->csv_file.string(), pairing);
  if (!paired) return tl::unexpected(paired.error());
  auto ground_truth = load_asl_ground_truth(*root / "state_groundtruth_estimate0");
  if (!ground_truth) return tl::unexpected(ground_truth.error());

  StereoDataset dataset;
  dataset.description = "ASL/EuRoC " + root->string();
  dataset.calibration = stereo_calibration_from_asl(left->sensor, right->sensor);
  dataset.ground_truth = std::move(*ground_truth);
  dataset.ground_truth_frame = GroundTruthFrame::kBody;
  dataset.unpaired = std::move(paired->unpaired);
  dataset.pairs.reserve(paired->pairs.size());
  const fs::path left_images = *root / "cam0" / "data";
  const fs::path right_images = *root / "cam1" / "data";
  for (const auto& [l, r] : paired->pairs) {
    PlaybackPair pair;
    pair.left_file = left_images / left->entries[l].file_name;
    pair.right_file = right_images / right->entries[r].file_name;
    pair.left_stamps = dataset_stamps(left->entries[l].t_ns);
    pair.right_stamps = dataset_stamps(right->entries[r].t_ns);
    pair.sequence = dataset.pairs.size();
    pair.left_frame_id = l;
    pair.right_frame_id = r;
    dataset.pairs.push_back(std::move(pair));
  }
  return dataset;
}

}  // namespace ravon::mocks::dataset
