#include "mocks/recording/recording_writer.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <system_error>

#include "mocks/dataset/transform_math.hpp"
#include "mocks/recording/recording_csv.hpp"

namespace ravon::mocks::recording {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCameraNames[2] = {"cam0", "cam1"};

std::span<const std::uint8_t> as_bytes(const std::string& text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

hal::Status encode_png(const hal::Image& image, std::string_view stream, std::vector<std::uint8_t>& png) {
  if (image.empty())
    return hal::make_error(hal::ErrorCode::kInvalidData, std::string(stream) + ": empty image");
  int type = CV_8UC1;
  if (image.format() == hal::PixelFormat::kMono16) {
    type = CV_16UC1;
  } else if (image.format() != hal::PixelFormat::kMono8) {
    return hal::make_error(hal::ErrorCode::kConfig, std::string(stream) +
                                                        ": recordings store Mono8 or Mono16 images, not " +
                                                        std::string(hal::to_string(image.format())));
  }
  // cv::Mat wants a mutable pointer; imencode only reads it.
  const cv::Mat view(image.height(), image.width(), type, const_cast<std::uint8_t*>(image.data()),
                     image.stride());
  try {
    if (!cv::imencode(".png", view, png, {cv::IMWRITE_PNG_COMPRESSION, 1})) {
      return hal::make_error(hal::ErrorCode::kInvalidData, std::string(stream) + ": PNG encoding failed");
    }
  } catch (const cv::Exception& error) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           std::string(stream) + ": PNG encoding failed: " + error.err);
  }
  return {};
}

}  // namespace

hal::Status encode_stereo_frame(const hal::StereoFrame& frame, EncodedStereoFrame& out) {
  const hal::CameraFrame* sides[2] = {&frame.left, &frame.right};
  EncodedImage* encoded[2] = {&out.left, &out.right};
  for (int i = 0; i < 2; ++i) {
    if (auto status = encode_png(sides[i]->image, kCameraNames[i], encoded[i]->png); !status) return status;
    encoded[i]->width = sides[i]->image.width();
    encoded[i]->height = sides[i]->image.height();
    encoded[i]->stamps = sides[i]->stamps;
    encoded[i]->frame_id = sides[i]->frame_id;
  }
  out.sequence = frame.sequence;
  return {};
}

RecordingWriter::RecordingWriter(fs::path root) : root_(std::move(root)) {
  for (int i = 0; i < 2; ++i) cameras_[i].folder = root_ / kCameraNames[i];
  mask_.folder = root_ / "mask0";
}

hal::Result<RecordingWriter> RecordingWriter::create(const fs::path& root) {
  std::error_code error;
  if (fs::exists(root, error) && !fs::is_empty(root, error)) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "recording folder " + root.string() + " already holds files; choose a new folder");
  }
  if (auto status = create_folders(root); !status) return tl::unexpected(status.error());
  return RecordingWriter(root);
}

hal::Status RecordingWriter::check_usable() const {
  if (failure_) {
    return hal::make_error(failure_->code, "recording stopped after an earlier error: " + failure_->message);
  }
  return {};
}

hal::Status RecordingWriter::fail(hal::Error error) {
  if (error.code == hal::ErrorCode::kIo) failure_ = error;
  return tl::unexpected(std::move(error));
}

hal::Status RecordingWriter::open_csv(std::optional<AppendFile>& file, const fs::path& path,
                                      std::string_view header) {
  if (file) return {};
  if (auto status = create_folders(path.parent_path()); !status) return fail(status.error());
  auto opened = AppendFile::open(path);
  if (!opened) return fail(opened.error());
  if (auto status = opened->append(header); !status) return fail(status.error());
  file = std::move(*opened);
  return {};
}

hal::Status RecordingWriter::write_calibration(const hal::StereoCalibration& calibration) {
  if (auto status = check_usable(); !status) return status;
  if (cameras_[0].any) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           root_.string() + ": the calibration cannot change once frames are recorded");
  }
  const hal::RigidTransform body_from_right =
      dataset::compose(calibration.body_from_left, dataset::inverse(calibration.right_from_left));
  const hal::CameraIntrinsics* intrinsics[2] = {&calibration.left, &calibration.right};
  const hal::RigidTransform* extrinsics[2] = {&calibration.body_from_left, &body_from_right};
  for (int i = 0; i < 2; ++i) {
    if (auto status = create_folders(cameras_[i].folder); !status) return fail(status.error());
    const std::string yaml = format_asl_camera_yaml(*intrinsics[i], *extrinsics[i], calibration.rectified,
                                                    std::string("ravon recording, ") + kCameraNames[i]);
    if (auto status = write_file_atomically(cameras_[i].folder / "sensor.yaml", as_bytes(yaml)); !status) {
      return fail(status.error());
    }
  }
  calibration_ = calibration;
  return {};
}

hal::Status RecordingWriter::check_next_time(const ImageStream& stream, std::int64_t t_ns) const {
  if (t_ns < 0) {
    return hal::make_error(hal::ErrorCode::kInvalidData, stream.folder.string() + ": time stamp " +
                                                             std::to_string(t_ns) + " ns is negative");
  }
  if (stream.any && t_ns <= stream.last_t_ns) {
    return hal::make_error(hal::ErrorCode::kInvalidData, stream.folder.string() + ": time stamp " +
                                                             std::to_string(t_ns) +
                                                             " ns is not after the previous image's " +
                                                             std::to_string(stream.last_t_ns) + " ns");
  }
  return {};
}

hal::Status RecordingWriter::write_stereo_frame(const hal::StereoFrame& frame) {
  if (auto status = check_usable(); !status) return status;
  if (auto status = encode_stereo_frame(frame, encoded_); !status) return status;
  return write_encoded_stereo_frame(encoded_);
}

hal::Status RecordingWriter::write_encoded_stereo_frame(const EncodedStereoFrame& frame) {
  if (auto status = check_usable(); !status) return status;
  if (!calibration_) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           root_.string() + ": write_calibration before the first frame");
  }
  const std::int64_t t_ns = recording_time_ns(frame.left.stamps);
  if (auto status = check_next_time(cameras_[0], t_ns); !status) return status;
  const EncodedImage* sides[2] = {&frame.left, &frame.right};
  const hal::CameraIntrinsics* sizes[2] = {&calibration_->left, &calibration_->right};
  for (int i = 0; i < 2; ++i) {
    if (sides[i]->width != sizes[i]->width || sides[i]->height != sizes[i]->height) {
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             std::string(kCameraNames[i]) + ": image is " + std::to_string(sides[i]->width) +
                                 "x" + std::to_string(sides[i]->height) + ", the calibration says " +
                                 std::to_string(sizes[i]->width) + "x" + std::to_string(sizes[i]->height));
    }
    if (sides[i]->png.empty()) {
      return hal::make_error(hal::ErrorCode::kInvalidData, std::string(kCameraNames[i]) + ": no PNG data");
    }
  }
  const std::string file_name = std::to_string(t_ns) + ".png";
  fs::path written[2];
  const auto remove_written = [&] {
    std::error_code ignored;
    for (const fs::path& file : written) {
      if (!file.empty()) fs::remove(file, ignored);
    }
  };
  for (int i = 0; i < 2; ++i) {
    ImageStream& stream = cameras_[i];
    if (auto status = create_folders(stream.folder / "data"); !status) {
      remove_written();
      return fail(status.error());
    }
    const fs::path image_file = stream.folder / "data" / file_name;
    if (auto status = write_file_atomically(image_file, sides[i]->png); !status) {
      remove_written();
      return fail(status.error());
    }
    written[i] = image_file;
  }
  // Stamps rows before data.csv rows: a cut-off pair leaves at most an unused stamps row, never an
  // image listed without its stamps.
  for (int i = 0; i < 2; ++i) {
    ImageStream& stream = cameras_[i];
    hal::Status status = open_csv(stream.stamps_csv, stream.folder / "stamps.csv", kCameraStampsHeader);
    if (status) {
      row_.clear();
      format_camera_stamps_row({t_ns, sides[i]->stamps, sides[i]->frame_id, frame.sequence}, row_);
      status = stream.stamps_csv->append(row_);
      if (!status) status = fail(status.error());
    }
    if (!status) {
      remove_written();
      return status;
    }
  }
  for (int i = 0; i < 2; ++i) {
    ImageStream& stream = cameras_[i];
    if (auto status = open_csv(stream.data_csv, stream.folder / "data.csv", kImageStreamHeader); !status) {
      return status;
    }
    row_.clear();
    format_image_stream_row(t_ns, file_name, row_);
    if (auto status = stream.data_csv->append(row_); !status) return fail(status.error());
    stream.last_t_ns = t_ns;
    stream.any = true;
  }
  return {};
}

hal::Status RecordingWriter::write_mask(std::int64_t t_ns, const hal::Image& mask) {
  if (auto status = check_usable(); !status) return status;
  if (auto status = check_next_time(mask_, t_ns); !status) return status;
  if (auto status = encode_png(mask, "mask0", png_); !status) return status;
  if (auto status = create_folders(mask_.folder / "data"); !status) return fail(status.error());
  const std::string file_name = std::to_string(t_ns) + ".png";
  if (auto status = write_file_atomically(mask_.folder / "data" / file_name, png_); !status) {
    return fail(status.error());
  }
  if (auto status = open_csv(mask_.data_csv, mask_.folder / "data.csv", kImageStreamHeader); !status)
    return status;
  row_.clear();
  format_image_stream_row(t_ns, file_name, row_);
  if (auto status = mask_.data_csv->append(row_); !status) return fail(status.error());
  mask_.last_t_ns = t_ns;
  mask_.any = true;
  return {};
}

hal::Status RecordingWriter::write_wheel_sample(const hal::WheelSample& sample) {
  if (auto status = check_usable(); !status) return status;
  if (auto status = open_csv(wheels_, root_ / "wheels0" / "data.csv", kWheelsHeader); !status) return status;
  row_.clear();
  format_wheel_row(sample, row_);
  if (auto status = wheels_->append(row_); !status) return fail(status.error());
  return {};
}

hal::Status RecordingWriter::write_can_frame(const hal::CanFrame& frame) {
  if (auto status = check_usable(); !status) return status;
  const std::size_t max_length = frame.fd ? hal::CanFrame::kMaxFdData : hal::CanFrame::kMaxClassicData;
  if (frame.length > max_length) {
    return hal::make_error(
        hal::ErrorCode::kInvalidData,
        "can0: frame length " + std::to_string(frame.length) + " exceeds " + std::to_string(max_length));
  }
  if (auto status = open_csv(can_, root_ / "can0" / "data.csv", kCanHeader); !status) return status;
  row_.clear();
  format_can_row(frame, row_);
  if (auto status = can_->append(row_); !status) return fail(status.error());
  return {};
}

hal::Status RecordingWriter::write_ground_truth(const hal::StampedPose& pose) {
  if (auto status = check_usable(); !status) return status;
  const fs::path folder = root_ / "state_groundtruth_estimate0";
  if (auto status = open_csv(groundtruth_csv_, folder / "data.csv", kGroundTruthHeader); !status)
    return status;
  static const std::string tum_header =
      "# ground truth: world_from_body, the body frame of cam0/sensor.yaml's T_BS\n" +
      std::string(kTumHeader);
  if (auto status = open_csv(groundtruth_tum_, folder / "groundtruth_tum.txt", tum_header); !status)
    return status;
  row_.clear();
  format_groundtruth_row(pose, row_);
  if (auto status = groundtruth_csv_->append(row_); !status) return fail(status.error());
  row_.clear();
  format_tum_row(pose, row_);
  if (auto status = groundtruth_tum_->append(row_); !status) return fail(status.error());
  return {};
}

hal::Status RecordingWriter::sync() {
  if (auto status = check_usable(); !status) return status;
  std::optional<AppendFile>* files[] = {&cameras_[0].data_csv,
                                        &cameras_[0].stamps_csv,
                                        &cameras_[1].data_csv,
                                        &cameras_[1].stamps_csv,
                                        &mask_.data_csv,
                                        &wheels_,
                                        &can_,
                                        &groundtruth_csv_,
                                        &groundtruth_tum_};
  for (auto* file : files) {
    if (*file) {
      if (auto status = (*file)->sync(); !status) return fail(status.error());
    }
  }
  return {};
}

}  // namespace ravon::mocks::recording
