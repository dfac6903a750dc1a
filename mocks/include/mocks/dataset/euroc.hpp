#pragma once
// The ASL / EuRoC MAV layout:
//   mav0/cam0/data.csv ("#timestamp [ns],filename"), mav0/cam0/data/<file>, mav0/cam0/sensor.yaml
//   (the same for cam1), mav0/state_groundtruth_estimate0/{data.csv, groundtruth_tum.txt}.
#include <filesystem>
#include <string_view>
#include <vector>

#include "hal/calibration.hpp"
#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "mocks/dataset/stereo_dataset.hpp"

namespace ravon::mocks::dataset {

// An image stream's data.csv: "timestamp_ns,filename" rows after '#' header lines; time stamps
// non-negative and strictly increasing; file names plain (no folders, no "..").
hal::Result<std::vector<ImageStreamEntry>> parse_image_stream_csv(std::string_view text,
                                                                  std::string_view file_name);

// What an ASL camera sensor.yaml says.
struct AslCameraSensor {
  hal::CameraIntrinsics intrinsics;
  hal::RigidTransform body_from_camera;  // T_BS
  bool rectified = false;                // ravon's own key "rectified: true" (absent in EuRoC: false)
};

// Keys read: resolution [w, h], intrinsics [fu, fv, cu, cv], camera_model (pinhole when present),
// distortion_model (radial-tangential, or none), distortion_coefficients [k1, k2, p1, p2(, k3)],
// T_BS {rows: 4, cols: 4, data: [16 numbers, row-major]}, and the optional rectified.
hal::Result<AslCameraSensor> parse_asl_camera_yaml(std::string_view text, std::string_view file_name);

// body_from_left = left's T_BS, right_from_left = inverse(right's T_BS) * left's T_BS.
hal::StereoCalibration stereo_calibration_from_asl(const AslCameraSensor& left, const AslCameraSensor& right);

// The folder that holds cam0/ and cam1/: `folder` itself or folder/mav0; kIo when neither does.
hal::Result<std::filesystem::path> find_asl_root(const std::filesystem::path& folder);

// An EuRoC sequence, given at the mav0 level or its parent. Pairs cam0/cam1 by equal time stamps
// (see PairingPolicy; unpaired images are listed in StereoDataset::unpaired). Stamps: device time and
// host arrival = the data.csv time in ns; frame ids = the row index in each camera's data.csv; sequence
// = the pair index. Ground truth is the body's pose (GroundTruthFrame::kBody).
hal::Result<StereoDataset> load_euroc_sequence(const std::filesystem::path& folder,
                                               PairingPolicy pairing = PairingPolicy::kTrimUnmatchedEnds);

}  // namespace ravon::mocks::dataset
