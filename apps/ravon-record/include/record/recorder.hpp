#pragma once
// The recording stage of ravon-record: stereo pairs and CAN frames are offered from capture threads and
// written into an ASL recording (mocks::recording::RecordingWriter) without ever blocking them.
//
//   offer_pair -> [pair slots, bounded] -> encoder threads (PNG, in parallel) -> writer thread (in order)
//   offer_can  -> [CAN queue, bounded]  ----------------------------------------> writer thread
//
// The writer thread writes each pair once it and every pair before it are encoded, every CAN frame, the
// wheel samples a DspDecoder assembles from them and, with a wheel geometry, the integrated wheel odometry
// (odometry0/data.csv: timestamp [ns] = the sample's recording time, sequence, x, y, yaw, distance, status
// and the row-major 3x3 covariance of x, y, yaw; numbers read back exactly). An offer that finds its queue
// full is refused and counted as dropped; nothing waits and memory stays bounded (the slots' buffers are
// reused). The first I/O error (a full disk) stops the recording: it is kept (naming the file), later offers
// are refused, what was written stays readable.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/wheel_geometry.hpp"
#include "drivers/can/wheel_odometry.hpp"
#include "hal/calibration.hpp"
#include "hal/can.hpp"
#include "hal/result.hpp"
#include "hal/stereo_frame.hpp"
#include "mocks/recording/output_files.hpp"
#include "mocks/recording/recording_writer.hpp"

namespace ravon::record {

struct RecorderOptions {
  std::size_t pair_slots = 64;  // pairs offered but not yet written, at most
  std::size_t can_queue = 1 << 16;
  int encoder_threads = 2;
  std::optional<drivers::can::WheelGeometry> wheels;  // integrates odometry0 when given
  drivers::can::DspDecoderConfig decoder;
};

struct StreamCounts {
  std::uint64_t offered = 0;
  std::uint64_t written = 0;
  std::uint64_t dropped = 0;  // refused because the queue was full or the recording had stopped
};

struct RecorderReport {
  StreamCounts pairs;
  StreamCounts can_frames;
  std::uint64_t wheel_samples = 0;  // decoded from the CAN frames
  std::uint64_t odometry_rows = 0;
  std::uint64_t dsp_rejected = 0;  // DSP samples the decoder refused
  // Pairs the writer refused (a stamp not after the previous one, a wrong size); they count as dropped and
  // the recording goes on. The last reason is kept.
  std::uint64_t pairs_refused = 0;
  std::optional<hal::Error> last_refusal;
  double seconds = 0;         // from create() to finish()
  double encode_seconds = 0;  // PNG encoding, summed over the encoder threads
  double write_seconds = 0;   // the writer thread writing pairs (files and rows)
  std::optional<hal::Error> failure;
};

class Recorder {
 public:
  // `root` must be absent or empty; the calibration gives cam0/cam1 sensor.yaml.
  static hal::Result<std::unique_ptr<Recorder>> create(const std::filesystem::path& root,
                                                       const hal::StereoCalibration& calibration,
                                                       RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Copies a file (the rig configuration, its calibration) into the recording under `name`.
  hal::Status copy_file(const std::filesystem::path& file, const std::string& name);
  hal::Status write_file(const std::string& name, const std::string& text);

  // Both return false when the pair or frame was refused (counted as dropped). Thread-safe.
  bool offer_pair(hal::StereoFrame frame);
  bool offer_can(const hal::CanFrame& frame);

  // The first write error, once there is one.
  std::optional<hal::Error> failure() const;
  // Writes what is queued, stops the threads, syncs the files. Idempotent.
  RecorderReport finish();

 private:
  struct Slot {
    hal::StereoFrame frame;
    mocks::recording::EncodedStereoFrame encoded;
    hal::Status encoded_status;
    std::uint64_t index = 0;
    bool done = false;
  };

  Recorder(mocks::recording::RecordingWriter writer, RecorderOptions options,
           std::optional<drivers::can::WheelOdometry> odometry);
  void encode_loop();
  void write_loop();
  void write_can(const hal::CanFrame& frame);
  void write_odometry(const hal::OdometrySample& sample);
  void record_failure(const hal::Error& error);

  RecorderOptions options_;
  mocks::recording::RecordingWriter writer_;  // writer thread only (and copy_file before any offer)
  drivers::can::DspDecoder decoder_;          // writer thread only
  std::optional<drivers::can::WheelOdometry> odometry_;
  std::optional<mocks::recording::AppendFile> odometry_csv_;
  std::string row_;
  std::chrono::steady_clock::time_point started_;

  mutable std::mutex mutex_;
  std::condition_variable encode_wake_;
  std::condition_variable write_wake_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::vector<Slot*> free_slots_;
  std::deque<Slot*> to_encode_;
  std::vector<Slot*> in_order_;  // ring by index: the slot holding pair `index` at index % size
  std::deque<hal::CanFrame> can_;
  std::uint64_t next_index_ = 0;  // the next pair offered
  std::uint64_t next_write_ = 0;  // the next pair to write
  bool closing_ = false;
  bool finished_ = false;
  RecorderReport report_;
  std::vector<std::thread> encoders_;
  std::thread writer_thread_;
};

}  // namespace ravon::record
