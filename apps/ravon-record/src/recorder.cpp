#include "record/recorder.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <iterator>

#include "mocks/recording/recording_csv.hpp"

namespace ravon::record {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kOdometryHeader =
    "#timestamp [ns],sequence,x [m],y [m],yaw [rad],distance [m],status,cov_xx,cov_xy,cov_xyaw,cov_yx,"
    "cov_yy,cov_yyaw,cov_yawx,cov_yawy,cov_yawyaw\n";

void append_number(double value, std::string& out) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
  out.append(text.data(), end);
}

}  // namespace

hal::Result<std::unique_ptr<Recorder>> Recorder::create(const fs::path& root,
                                                        const hal::StereoCalibration& calibration,
                                                        RecorderOptions options) {
  if (options.pair_slots == 0 || options.can_queue == 0 || options.encoder_threads < 1) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "recorder: pair_slots, can_queue and encoder_threads must be at least 1");
  }
  std::optional<drivers::can::WheelOdometry> odometry;
  if (options.wheels) {
    auto created = drivers::can::WheelOdometry::create(*options.wheels);
    if (!created) return tl::unexpected(created.error());
    odometry = std::move(*created);
  }
  auto writer = mocks::recording::RecordingWriter::create(root);
  if (!writer) return tl::unexpected(writer.error());
  if (auto status = writer->write_calibration(calibration); !status) return tl::unexpected(status.error());
  return std::unique_ptr<Recorder>(new Recorder(std::move(*writer), std::move(options), std::move(odometry)));
}

Recorder::Recorder(mocks::recording::RecordingWriter writer, RecorderOptions options,
                   std::optional<drivers::can::WheelOdometry> odometry)
    : options_(std::move(options)),
      writer_(std::move(writer)),
      decoder_(options_.decoder),
      odometry_(std::move(odometry)),
      started_(std::chrono::steady_clock::now()),
      in_order_(options_.pair_slots, nullptr) {
  for (std::size_t i = 0; i < options_.pair_slots; ++i) {
    slots_.push_back(std::make_unique<Slot>());
    free_slots_.push_back(slots_.back().get());
  }
  for (int i = 0; i < options_.encoder_threads; ++i) encoders_.emplace_back([this] { encode_loop(); });
  writer_thread_ = std::thread([this] { write_loop(); });
}

Recorder::~Recorder() {
  finish();
}

hal::Status Recorder::copy_file(const fs::path& file, const std::string& name) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return hal::make_error(hal::ErrorCode::kIo, "cannot read " + file.string());
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  return mocks::recording::write_file_atomically(writer_.root() / name, bytes);
}

hal::Status Recorder::write_file(const std::string& name, const std::string& text) {
  return mocks::recording::write_file_atomically(writer_.root() / name,
                                                 std::vector<std::uint8_t>(text.begin(), text.end()));
}

bool Recorder::offer_pair(hal::StereoFrame frame) {
  std::unique_lock lock(mutex_);
  ++report_.pairs.offered;
  if (closing_ || report_.failure || free_slots_.empty()) {
    ++report_.pairs.dropped;
    return false;
  }
  Slot* slot = free_slots_.back();
  free_slots_.pop_back();
  slot->frame = std::move(frame);
  slot->index = next_index_++;
  slot->done = false;
  in_order_[slot->index % in_order_.size()] = slot;
  to_encode_.push_back(slot);
  lock.unlock();
  encode_wake_.notify_one();
  return true;
}

bool Recorder::offer_can(const hal::CanFrame& frame) {
  std::unique_lock lock(mutex_);
  ++report_.can_frames.offered;
  if (closing_ || report_.failure || can_.size() >= options_.can_queue) {
    ++report_.can_frames.dropped;
    return false;
  }
  can_.push_back(frame);
  lock.unlock();
  write_wake_.notify_one();
  return true;
}

std::optional<hal::Error> Recorder::failure() const {
  std::scoped_lock lock(mutex_);
  return report_.failure;
}

void Recorder::encode_loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    encode_wake_.wait(lock, [this] { return closing_ || !to_encode_.empty(); });
    if (to_encode_.empty()) return;  // closing, and nothing left to encode
    Slot* slot = to_encode_.front();
    to_encode_.pop_front();
    lock.unlock();
    const auto started = std::chrono::steady_clock::now();
    slot->encoded_status = mocks::recording::encode_stereo_frame(slot->frame, slot->encoded);
    slot->frame = {};  // the images go back to their owner (a driver's buffer) now
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    lock.lock();
    report_.encode_seconds += seconds;
    slot->done = true;
    write_wake_.notify_one();
  }
}

void Recorder::record_failure(const hal::Error& error) {
  std::scoped_lock lock(mutex_);
  if (!report_.failure) report_.failure = error;
}

void Recorder::write_can(const hal::CanFrame& frame) {
  if (auto status = writer_.write_can_frame(frame); !status) {
    record_failure(status.error());
    return;
  }
  const drivers::can::DspDecodeResult decoded = decoder_.push(frame);
  if (decoded.rejection) ++report_.dsp_rejected;
  {
    std::scoped_lock lock(mutex_);
    ++report_.can_frames.written;
  }
  if (!decoded.sample) return;
  if (auto status = writer_.write_wheel_sample(*decoded.sample); !status) {
    record_failure(status.error());
    return;
  }
  ++report_.wheel_samples;
  if (odometry_) write_odometry(odometry_->update(*decoded.sample));
}

void Recorder::write_odometry(const hal::OdometrySample& sample) {
  if (!odometry_csv_) {
    const fs::path folder = writer_.root() / "odometry0";
    if (auto status = mocks::recording::create_folders(folder); !status)
      return record_failure(status.error());
    auto opened = mocks::recording::AppendFile::open(folder / "data.csv");
    if (!opened) return record_failure(opened.error());
    if (auto status = opened->append(kOdometryHeader); !status) return record_failure(status.error());
    odometry_csv_ = std::move(*opened);
  }
  row_.clear();
  row_ += std::to_string(mocks::recording::recording_time_ns(sample.stamps));
  row_ += ',';
  row_ += std::to_string(sample.sequence);
  for (double value : {sample.pose.x, sample.pose.y, sample.pose.yaw, sample.distance_m}) {
    row_ += ',';
    append_number(value, row_);
  }
  row_ += ',';
  row_ += std::to_string(sample.status);
  for (double value : sample.covariance) {
    row_ += ',';
    append_number(value, row_);
  }
  row_ += '\n';
  if (auto status = odometry_csv_->append(row_); !status) return record_failure(status.error());
  ++report_.odometry_rows;
}

void Recorder::write_loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    const auto next_ready = [this] {
      Slot* slot = in_order_[next_write_ % in_order_.size()];
      return next_write_ < next_index_ && slot != nullptr && slot->done;
    };
    write_wake_.wait(
        lock, [&] { return next_ready() || !can_.empty() || (closing_ && next_write_ == next_index_); });
    if (!can_.empty()) {
      const hal::CanFrame frame = can_.front();
      can_.pop_front();
      const bool stopped = report_.failure.has_value();
      lock.unlock();
      if (!stopped) write_can(frame);
      lock.lock();
      continue;
    }
    if (next_ready()) {
      Slot* slot = in_order_[next_write_ % in_order_.size()];
      const bool stopped = report_.failure.has_value();
      lock.unlock();
      const auto started = std::chrono::steady_clock::now();
      hal::Status status = slot->encoded_status;
      if (status && !stopped) status = writer_.write_encoded_stereo_frame(slot->encoded);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      lock.lock();
      report_.write_seconds += seconds;
      if (!status && status.error().code != hal::ErrorCode::kIo) {
        ++report_.pairs_refused;
        report_.last_refusal = status.error();
      } else if (!status) {
        if (!report_.failure) report_.failure = status.error();
      } else if (!stopped) {
        ++report_.pairs.written;
      }
      in_order_[next_write_ % in_order_.size()] = nullptr;
      ++next_write_;
      free_slots_.push_back(slot);
      continue;
    }
    return;  // closing, every pair written and no CAN frame left
  }
}

RecorderReport Recorder::finish() {
  {
    std::scoped_lock lock(mutex_);
    if (finished_) return report_;
    closing_ = true;
  }
  encode_wake_.notify_all();
  write_wake_.notify_all();
  for (std::thread& encoder : encoders_) encoder.join();
  // The encoders are gone; the writer still waits for the pairs they finished.
  write_wake_.notify_all();
  writer_thread_.join();
  std::scoped_lock lock(mutex_);
  if (!report_.failure) {
    if (auto status = writer_.sync(); !status) report_.failure = status.error();
    if (odometry_csv_ && !report_.failure) {
      if (auto status = odometry_csv_->sync(); !status) report_.failure = status.error();
    }
  }
  report_.pairs.dropped = report_.pairs.offered - report_.pairs.written;
  report_.can_frames.dropped = report_.can_frames.offered - report_.can_frames.written;
  report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  finished_ = true;
  return report_;
}

}  // namespace ravon::record
