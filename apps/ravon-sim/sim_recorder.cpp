#include "sim_recorder.hpp"

#include <algorithm>
#include <chrono>

#include "mocks/can/dsp_emitter.hpp"
#include "mocks/can/scripted_can_bus.hpp"
#include "mocks/recording/recording_writer.hpp"

namespace ravon::apps {
namespace {

using mocks::recording::RecordingWriter;

// The host clock reads host_epoch + true time exactly, so the truth is stamped on the host time base.
hal::StampedPose vehicle_truth(const mocks::sim::SimWorld& world, const mocks::sim::GroundTruthFrame& truth) {
  return {world.config().camera_clock.host_epoch_ns + truth.true_ns,
          mocks::sim::to_rigid_transform(truth.world_from_vehicle)};
}

hal::Image mask_image(const cv::Mat& object_id) {
  auto owner = std::make_shared<cv::Mat>(object_id);
  return hal::Image::wrap(owner->data, owner->cols, owner->rows, owner->step[0], hal::PixelFormat::kMono8,
                          owner);
}

// The DSP frames of one wheel sample, as they arrive on the bus.
hal::Status write_wheel_sample(RecordingWriter& writer, mocks::can::ScriptedCanBus& bus,
                               mocks::can::DspEmitter& emitter, const hal::WheelSample& sample,
                               SimRecordingSummary& summary) {
  if (auto written = writer.write_wheel_sample(sample); !written) return written;
  ++summary.wheel_samples;
  emitter.emit(sample);
  for (;;) {
    auto frame = bus.receive(std::chrono::milliseconds(0));
    if (!frame) break;
    if (auto written = writer.write_can_frame(*frame); !written) return written;
    ++summary.can_frames;
  }
  return {};
}

}  // namespace

hal::Result<SimRecordingSummary> record_simulation(mocks::sim::SimWorld& world,
                                                   const std::filesystem::path& root, std::size_t max_frames,
                                                   const Progress& progress) {
  const auto started = std::chrono::steady_clock::now();
  auto writer = RecordingWriter::create(root);
  if (!writer) return tl::unexpected(writer.error());
  if (auto written = writer->write_calibration(world.calibration()); !written)
    return tl::unexpected(written.error());

  mocks::can::ScriptedCanBus bus;
  mocks::can::DspEmitter emitter(bus);
  if (auto started_bus = bus.start(); !started_bus) return tl::unexpected(started_bus.error());

  const auto& wheel_samples = world.wheels().samples();
  const auto& wheel_true_ns = world.wheels().true_ns();
  std::size_t next_wheel = 0;
  const std::size_t frames = std::min(max_frames, world.frame_count());
  SimRecordingSummary summary;
  double share_sum = 0;

  world.rewind();
  for (std::size_t i = 0; i < frames; ++i) {
    auto frame = world.next_frame();
    if (!frame) return tl::unexpected(frame.error());
    for (; next_wheel < wheel_samples.size() && wheel_true_ns[next_wheel] <= frame->truth.true_ns;
         ++next_wheel) {
      auto written = write_wheel_sample(*writer, bus, emitter, wheel_samples[next_wheel], summary);
      if (!written) return tl::unexpected(written.error());
    }
    const auto left_t_ns = frame->stereo.left.stamps.host_arrival.ns;
    for (auto written : {writer->write_stereo_frame(frame->stereo),
                         writer->write_mask(left_t_ns, mask_image(frame->truth.object_id)),
                         writer->write_ground_truth(vehicle_truth(world, frame->truth))}) {
      if (!written) return tl::unexpected(written.error());
    }
    share_sum += frame->truth.disturber_share;
    ++summary.frames;
    if (progress) progress(summary.frames, frames);
  }
  if (auto synced = writer->sync(); !synced) return tl::unexpected(synced.error());
  summary.mean_disturber_share = summary.frames > 0 ? share_sum / static_cast<double>(summary.frames) : 0;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace ravon::apps
