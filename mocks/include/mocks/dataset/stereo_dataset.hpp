#pragma once
// A stereo dataset in memory: calibration, ground truth and the list of image pairs to play, as the
// KITTI, EuRoC/ASL and recording loaders produce it. Images stay on disk until they are played.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hal/calibration.hpp"
#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "hal/time.hpp"

namespace ravon::mocks::dataset {

struct PlaybackPair {
  std::filesystem::path left_file;
  std::filesystem::path right_file;
  hal::Stamps left_stamps;
  hal::Stamps right_stamps;
  std::uint64_t left_frame_id = 0;
  std::uint64_t right_frame_id = 0;
  std::uint64_t sequence = 0;
};

// Which frame the ground-truth poses describe: KITTI gives the left camera, EuRoC the body (IMU).
enum class GroundTruthFrame { kLeftCamera, kBody };

struct StereoDataset {
  std::string description;  // layout and folder, for logs
  hal::StereoCalibration calibration;
  std::vector<PlaybackPair> pairs;
  std::vector<hal::StampedPose> ground_truth;  // world_from_<ground_truth_frame>; empty when absent
  GroundTruthFrame ground_truth_frame = GroundTruthFrame::kLeftCamera;
  std::vector<std::string> unpaired;  // images left out because the other camera has none at that time
};

// One row of an ASL image stream's data.csv.
struct ImageStreamEntry {
  std::int64_t t_ns = 0;
  std::string file_name;
  std::size_t line = 0;  // line in data.csv, for messages
};

// What to do with images that have no partner with the same time stamp in the other camera.
enum class PairingPolicy {
  kStrict,             // any unpaired image is an error
  kTrimUnmatchedEnds,  // images before/after the other camera's first/last are left out and reported;
                       // an unpaired image inside the common time range is an error (lost frames)
  kDropUnpaired,       // every unpaired image is left out and reported
};

struct PairedIndices {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (left index, right index)
  std::vector<std::string> unpaired;                       // "file:line: ... ns" per image left out
};

// Pairs two time-sorted streams by equal time stamps.
hal::Result<PairedIndices> pair_by_timestamp(const std::vector<ImageStreamEntry>& left,
                                             std::string_view left_file,
                                             const std::vector<ImageStreamEntry>& right,
                                             std::string_view right_file, PairingPolicy policy);

// Stamps for a dataset image: device time and host arrival both the dataset's stamp in ns.
hal::Stamps dataset_stamps(std::int64_t t_ns);

// Loads a KITTI odometry sequence or an ASL/EuRoC folder, by what the folder holds. A ravon recording
// loads as an ASL folder with dataset stamps; recording::load_stereo_source keeps its original stamps.
hal::Result<StereoDataset> load_stereo_dataset(const std::filesystem::path& folder,
                                               PairingPolicy pairing = PairingPolicy::kTrimUnmatchedEnds);

}  // namespace ravon::mocks::dataset
