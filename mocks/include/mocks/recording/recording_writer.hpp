#pragma once
// Writes a ravon recording in the ASL layout (root = the mav0 level):
//   cam0/sensor.yaml, cam0/data.csv, cam0/data/<ns>.png, cam0/stamps.csv (the same for cam1)
//   mask0/data.csv, mask0/data/<ns>.png                      (optional masks, Mono8)
//   wheels0/data.csv, can0/data.csv                          (hal::WheelSample, hal::CanFrame)
//   state_groundtruth_estimate0/data.csv and groundtruth_tum.txt
// Row formats: mocks/recording/recording_csv.hpp. Each stream's files are created on its first write.
//
// Every row is handed to the kernel as it is written (no user-space buffer), so a process that dies
// leaves a readable recording; images are written under a temporary name and renamed, and a pair's
// data.csv rows are written only after both images, so data.csv never lists a missing image. The
// first I/O error (for example "No space left on device") is returned naming the file, and every later
// write returns it again: the recording stops there and what was written stays readable.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hal/calibration.hpp"
#include "hal/can.hpp"
#include "hal/geometry.hpp"
#include "hal/image.hpp"
#include "hal/result.hpp"
#include "hal/stereo_frame.hpp"
#include "hal/wheels.hpp"
#include "mocks/recording/output_files.hpp"

namespace ravon::mocks::recording {

// One camera image already encoded as PNG, with the size and stamps its rows need.
struct EncodedImage {
  std::vector<std::uint8_t> png;
  int width = 0;
  int height = 0;
  hal::Stamps stamps;
  std::uint64_t frame_id = 0;
};

struct EncodedStereoFrame {
  EncodedImage left;
  EncodedImage right;
  std::uint64_t sequence = 0;
};

// The PNG encoding of write_stereo_frame, on its own so that a recorder can encode pairs on several
// threads at once and write them in order on one. `out` keeps its buffers' capacity between calls.
hal::Status encode_stereo_frame(const hal::StereoFrame& frame, EncodedStereoFrame& out);

class RecordingWriter {
 public:
  // `root` must be absent or empty (kConfig otherwise: recordings are never mixed).
  static hal::Result<RecordingWriter> create(const std::filesystem::path& root);

  // Writes cam0/sensor.yaml and cam1/sensor.yaml; required before the first stereo frame, refused after it.
  hal::Status write_calibration(const hal::StereoCalibration& calibration);
  // Both images are named by recording_time_ns(left stamps), which must increase from pair to pair;
  // the images must be Mono8 or Mono16 with the calibration's size.
  hal::Status write_stereo_frame(const hal::StereoFrame& frame);
  // The same for a pair encode_stereo_frame has encoded.
  hal::Status write_encoded_stereo_frame(const EncodedStereoFrame& frame);
  hal::Status write_mask(std::int64_t t_ns, const hal::Image& mask);
  hal::Status write_wheel_sample(const hal::WheelSample& sample);
  hal::Status write_can_frame(const hal::CanFrame& frame);
  hal::Status write_ground_truth(const hal::StampedPose& pose);
  // fsync of every open file, for a recording that must survive a power cut at this point.
  hal::Status sync();

  const std::filesystem::path& root() const { return root_; }

 private:
  struct ImageStream {
    std::filesystem::path folder;
    std::optional<AppendFile> data_csv;
    std::optional<AppendFile> stamps_csv;
    std::int64_t last_t_ns = 0;
    bool any = false;
  };

  explicit RecordingWriter(std::filesystem::path root);

  hal::Status check_usable() const;
  hal::Status fail(hal::Error error);
  hal::Status open_csv(std::optional<AppendFile>& file, const std::filesystem::path& path,
                       std::string_view header);
  hal::Status check_next_time(const ImageStream& stream, std::int64_t t_ns) const;

  std::filesystem::path root_;
  std::optional<hal::StereoCalibration> calibration_;
  ImageStream cameras_[2];
  ImageStream mask_;
  std::optional<AppendFile> wheels_;
  std::optional<AppendFile> can_;
  std::optional<AppendFile> groundtruth_csv_;
  std::optional<AppendFile> groundtruth_tum_;
  std::optional<hal::Error> failure_;
  std::string row_;
  std::vector<std::uint8_t> png_;
  EncodedStereoFrame encoded_;
};

}  // namespace ravon::mocks::recording
