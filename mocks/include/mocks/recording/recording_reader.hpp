#pragma once
// Reads a ravon recording (see recording_writer.hpp), or any ASL/EuRoC folder for the parts it has.
// Every reader reports the first corrupt row as kInvalidData "file:line: what"; a stream that the
// recording does not have gives kIo naming the missing file.
#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

#include "hal/can.hpp"
#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "hal/wheels.hpp"
#include "mocks/dataset/playback_stereo_camera.hpp"
#include "mocks/dataset/stereo_dataset.hpp"

namespace ravon::mocks::recording {

class RecordingReader {
 public:
  // `root` may be the recording folder (holding cam0/ ...) or its parent holding mav0/.
  static hal::Result<RecordingReader> open(const std::filesystem::path& root);

  const std::filesystem::path& root() const { return root_; }
  bool has_stream(std::string_view name) const;  // "cam0", "wheels0", "can0", "mask0", ...

  // The stereo pairs with the original stamps and frame ids of cam0/stamps.csv and cam1/stamps.csv
  // (ASL folders without stamps.csv get dataset stamps: device = host = the data.csv time), calibration
  // from sensor.yaml and ground truth from state_groundtruth_estimate0/.
  hal::Result<dataset::StereoDataset> stereo(
      dataset::PairingPolicy pairing = dataset::PairingPolicy::kTrimUnmatchedEnds) const;
  hal::Result<std::vector<hal::WheelSample>> wheel_samples() const;
  hal::Result<std::vector<hal::CanFrame>> can_frames() const;
  hal::Result<std::vector<hal::StampedPose>> ground_truth() const;
  // mask0/data.csv; the images are mask_file(entry), read them with dataset::ImageFileReader.
  hal::Result<std::vector<dataset::ImageStreamEntry>> mask_entries() const;
  std::filesystem::path mask_file(const dataset::ImageStreamEntry& entry) const;

 private:
  explicit RecordingReader(std::filesystem::path root) : root_(std::move(root)) {}

  std::filesystem::path root_;
};

// Any stereo source folder: a ravon recording (with its original stamps), an ASL/EuRoC folder or a
// KITTI sequence. Use this rather than dataset::load_stereo_dataset where recordings may come in.
hal::Result<dataset::StereoDataset> load_stereo_source(
    const std::filesystem::path& folder,
    dataset::PairingPolicy pairing = dataset::PairingPolicy::kTrimUnmatchedEnds);

// A recording played back as a hal::StereoCamera, with the original device and host stamps.
using RecordingStereoCamera = dataset::PlaybackStereoCamera;

hal::Result<std::unique_ptr<RecordingStereoCamera>> open_recording_camera(
    const std::filesystem::path& root, dataset::PlaybackOptions options = {},
    dataset::PairingPolicy pairing = dataset::PairingPolicy::kTrimUnmatchedEnds);

}  // namespace ravon::mocks::recording
