#include "mocks/recording/recording_reader.hpp"

#include <algorithm>
#include <system_error>

#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/text.hpp"
#include "mocks/dataset/trajectory_files.hpp"
#include "mocks/recording/recording_csv.hpp"

namespace ravon::mocks::recording {
namespace {

namespace fs = std::filesystem;

template <typename Parser>
auto read_and_parse(const fs::path& file, Parser parse)
    -> decltype(parse(std::string_view{}, std::string_view{})) {
  auto text = dataset::read_text_file(file);
  if (!text) return tl::unexpected(text.error());
  return parse(*text, file.string());
}

// Replaces the dataset stamps of one side of every pair by the rows of that camera's stamps.csv.
hal::Status apply_stamps(const fs::path& stamps_file, dataset::StereoDataset& dataset, bool left) {
  auto rows = read_and_parse(stamps_file, parse_camera_stamps_csv);
  if (!rows) return tl::unexpected(rows.error());
  for (dataset::PlaybackPair& pair : dataset.pairs) {
    hal::Stamps& stamps = left ? pair.left_stamps : pair.right_stamps;
    const std::int64_t t_ns = stamps.host_arrival.ns;  // still the data.csv time stamp
    const auto row = std::lower_bound(rows->begin(), rows->end(), t_ns,
                                      [](const CameraStampsRow& r, std::int64_t t) { return r.t_ns < t; });
    if (row == rows->end() || row->t_ns != t_ns) {
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             stamps_file.string() + ": no row for the image at " + std::to_string(t_ns) +
                                 " ns listed in data.csv");
    }
    stamps = row->stamps;
    (left ? pair.left_frame_id : pair.right_frame_id) = row->frame_id;
    if (left) pair.sequence = row->sequence;
  }
  return {};
}

}  // namespace

hal::Result<RecordingReader> RecordingReader::open(const fs::path& root) {
  std::error_code error;
  if (!fs::is_directory(root, error)) {
    return hal::make_error(hal::ErrorCode::kIo, "recording folder " + root.string() + " does not exist");
  }
  if (fs::is_directory(root / "mav0", error)) return RecordingReader(root / "mav0");
  return RecordingReader(root);
}

bool RecordingReader::has_stream(std::string_view name) const {
  std::error_code error;
  return fs::is_directory(root_ / name, error);
}

hal::Result<dataset::StereoDataset> RecordingReader::stereo(dataset::PairingPolicy pairing) const {
  auto stereo = dataset::load_euroc_sequence(root_, pairing);
  if (!stereo) return tl::unexpected(stereo.error());
  std::error_code error;
  const fs::path left_stamps = root_ / "cam0" / "stamps.csv";
  const fs::path right_stamps = root_ / "cam1" / "stamps.csv";
  const bool has_left = fs::exists(left_stamps, error);
  if (has_left != fs::exists(right_stamps, error)) {
    return hal::make_error(hal::ErrorCode::kInvalidData, (has_left ? right_stamps : left_stamps).string() +
                                                             " is missing while the other camera has one");
  }
  if (has_left) {
    if (auto status = apply_stamps(left_stamps, *stereo, true); !status)
      return tl::unexpected(status.error());
    if (auto status = apply_stamps(right_stamps, *stereo, false); !status)
      return tl::unexpected(status.error());
    stereo->description = "ravon recording " + root_.string();
  }
  return stereo;
}

hal::Result<std::vector<hal::WheelSample>> RecordingReader::wheel_samples() const {
  return read_and_parse(root_ / "wheels0" / "data.csv", parse_wheels_csv);
}

hal::Result<std::vector<hal::CanFrame>> RecordingReader::can_frames() const {
  return read_and_parse(root_ / "can0" / "data.csv", parse_can_csv);
}

hal::Result<std::vector<hal::StampedPose>> RecordingReader::ground_truth() const {
  const fs::path folder = root_ / "state_groundtruth_estimate0";
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    return hal::make_error(hal::ErrorCode::kIo, folder.string() + ": the recording has no ground truth");
  }
  return dataset::load_asl_ground_truth(folder);
}

hal::Result<std::vector<dataset::ImageStreamEntry>> RecordingReader::mask_entries() const {
  return read_and_parse(root_ / "mask0" / "data.csv", dataset::parse_image_stream_csv);
}

fs::path RecordingReader::mask_file(const dataset::ImageStreamEntry& entry) const {
  return root_ / "mask0" / "data" / entry.file_name;
}

hal::Result<dataset::StereoDataset> load_stereo_source(const fs::path& folder,
                                                       dataset::PairingPolicy pairing) {
  const auto root = dataset::find_asl_root(folder);
  std::error_code error;
  if (root && fs::exists(*root / "cam0" / "stamps.csv", error)) {
    auto reader = RecordingReader::open(*root);
    if (!reader) return tl::unexpected(reader.error());
    return reader->stereo(pairing);
  }
  return dataset::load_stereo_dataset(folder, pairing);
}

hal::Result<std::unique_ptr<RecordingStereoCamera>> open_recording_camera(const fs::path& root,
                                                                          dataset::PlaybackOptions options,
                                                                          dataset::PairingPolicy pairing) {
  auto reader = RecordingReader::open(root);
  if (!reader) return tl::unexpected(reader.error());
  auto stereo = reader->stereo(pairing);
  if (!stereo) return tl::unexpected(stereo.error());
  return std::make_unique<RecordingStereoCamera>(std::move(*stereo), options);
}

}  // namespace ravon::mocks::recording
