#include "rig_setup.hpp"

#include <spdlog/spdlog.h>

#include "drivers/aravis/stereo_camera.hpp"
#include "mocks/dataset/opencv_stereo_calibration.hpp"
#include "mocks/sim/world.hpp"
#include "odometry_input/rig_head_source.hpp"
#include "odometry_input/rig_source.hpp"
#include "timesync/head_kinematics.hpp"
#include "vo/hal_transform.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::apps {
namespace {

hal::Result<std::unique_ptr<FrameSource>> open_cameras(const rig::RigConfig& rig,
                                                       std::chrono::milliseconds receive_timeout) {
  if (!rig.calibration || rig.calibration->format != rig::CalibrationFormat::kOpenCv) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "rig '" + rig.name + "': source gige needs calibration.format opencv");
  }
  auto calibration = mocks::dataset::load_opencv_stereo_calibration(rig.calibration->path);
  if (!calibration) return tl::unexpected(calibration.error());
  auto camera = aravis::AravisStereoCamera::open(*rig.cameras);
  if (!camera) return tl::unexpected(camera.error());
  return open_camera(std::move(*camera), *calibration,
                     "GigE Vision pair " + rig.cameras->left.id + " + " + rig.cameras->right.id,
                     receive_timeout);
}

hal::Result<std::unique_ptr<FrameSource>> open_frames(const rig::RigConfig& rig,
                                                      std::chrono::milliseconds receive_timeout) {
  switch (rig.source.kind) {
    case rig::SourceKind::kSim:
      return open_simulation(rig.source.sim);
    case rig::SourceKind::kGige:
      return open_cameras(rig, receive_timeout);
    case rig::SourceKind::kKitti:
    case rig::SourceKind::kAsl:
    case rig::SourceKind::kRecording:
      return open_dataset(rig.source.folder);
  }
  return hal::make_error(hal::ErrorCode::kConfig, "rig '" + rig.name + "': unknown source kind");
}

// The chain of the cameras' pan/tilt unit: the rig's head:, else the simulated world's when its head moves;
// none for fixed cameras.
std::optional<hal::PanTiltChain> head_chain(const rig::RigConfig& rig, const FrameSource& frames) {
  if (rig.head) return rig.head;
  const bool moving_sim = rig.source.kind == rig::SourceKind::kSim &&
                          rig.source.sim.head.profile != mocks::sim::HeadProfile::kFixed;
  if (moving_sim && frames.simulated_head_chain() != nullptr) return *frames.simulated_head_chain();
  return std::nullopt;
}

// From a frame's system time to its exposure's mid-time. GigE Vision cameras stamp the exposure's start: half
// a fixed exposure_us; the simulator and the datasets stamp the middle.
std::int64_t mid_exposure_offset_ns(const rig::RigConfig& rig) {
  if (!rig.cameras) return 0;
  const auto& exposure = rig.cameras->left.exposure_us;
  if (rig.cameras->left.auto_exposure || !exposure) {
    spdlog::warn(
        "rig '{}': no fixed exposure_us; each frame's head pose is taken at its stamp, not at the "
        "exposure's mid-time",
        rig.name);
    return 0;
  }
  return std::llround(*exposure * 500.0);
}

hal::Status open_head(const rig::RigConfig& rig, const hal::PanTiltChain& chain,
                      odometry_input::RigHeadSource source, odometry_input::HeadTiming timing, Setup& setup) {
  auto feed =
      odometry_input::HeadFeed::start(std::move(source.source), odometry_input::head_feed_config_of(source));
  if (!feed) return tl::unexpected(feed.error());
  setup.head_feed = std::move(*feed);
  setup.head = std::make_unique<odometry_input::HeadExtrinsics>(&setup.head_feed->history(), chain, timing);
  setup.options.head = setup.head.get();
  setup.options.head_feed = setup.head_feed.get();
  setup.options.mid_exposure_offset_ns = mid_exposure_offset_ns(rig);
  return {};
}

}  // namespace

rig::RigConfig dataset_rig(rig::SourceKind kind, const std::filesystem::path& folder) {
  rig::RigConfig rig;
  rig.name = folder.filename().string();
  rig.source.kind = kind;
  rig.source.folder = folder;
  return rig;
}

std::chrono::milliseconds camera_gap_timeout(double frame_rate_hz) {
  const double rate = frame_rate_hz > 0 ? frame_rate_hz : 10.0;
  return std::chrono::milliseconds(static_cast<int>(2500.0 / rate));
}

hal::Result<rig::RigConfig> asl_rig(const std::filesystem::path& folder) {
  const std::filesystem::path rig_file = folder / "rig.yaml";
  if (!std::filesystem::exists(rig_file)) return dataset_rig(rig::SourceKind::kAsl, folder);
  auto rig = rig::load_rig(rig_file);
  if (!rig) return tl::unexpected(rig.error());
  // A recorded simulation's rig names the head's motion, not its chain: the replay takes the world's chain,
  // and the unit's reports from the recording's can0.
  const mocks::sim::SimConfig& sim = rig->source.sim;
  if (!rig->head && rig->source.kind == rig::SourceKind::kSim &&
      sim.head.profile != mocks::sim::HeadProfile::kFixed)
    rig->head = mocks::sim::sim_head_chain(sim.rig, sim.head);
  rig->source = {rig::SourceKind::kRecording, {}, folder};
  rig->cameras.reset();
  rig->calibration.reset();  // the recording's sensor.yaml is the calibration the run used
  if (rig->can.backend != rig::CanBackend::kNone) {
    rig->can.backend = rig::CanBackend::kMock;
    rig->can.replay.reset();  // the recording's own can0
  }
  return rig;
}

hal::Status join_dds(Setup& setup) {
  if (setup.participant) return {};
  auto participant = drivers::dds::keystore::create_participant(setup.security);
  if (!participant) return tl::unexpected(participant.error());
  setup.participant.emplace(std::move(*participant));
  drivers::dds::keystore::announce(setup.security);
  return {};
}

hal::Result<Setup> open_rig(const rig::RigConfig& rig, const std::optional<std::string>& dds_odometry_topic,
                            odometry_input::HeadTiming head_timing) {
  Setup setup;
  setup.security =
      drivers::dds::keystore::with_ros_environment({rig.dds.security.keystore, rig.dds.security.enclave});
  RunOptions& options = setup.options;
  options.camera_clock = rig.time.camera_clock;
  options.odometry_wait = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::nanoseconds(rig.time.pairing.max_wait_ns));
  options.vo = rig.vo;
  options.gate = rig.filter.gate;
  if (rig.cameras) {
    options.receive_timeout = camera_gap_timeout(rig.cameras->left.frame_rate_hz.value_or(10.0));
  }
  auto frames = open_frames(rig, options.receive_timeout);
  if (!frames) return tl::unexpected(frames.error());
  setup.frames = std::move(*frames);

  const std::optional<hal::PanTiltChain> chain = head_chain(rig, *setup.frames);
  hal::StereoCalibration calibration = setup.frames->calibration();
  if (rig.vehicle_from_camera) calibration.body_from_left = *rig.vehicle_from_camera;
  if (chain) {
    calibration.body_from_left = mocks::sim::to_rigid_transform(timesync::vehicle_from_camera(*chain, 0, 0));
  }
  auto probe = vo::StereoOdometry::create(calibration, rig.vo);
  if (!probe) return tl::unexpected(probe.error());
  setup.vehicle_from_camera = probe->vehicle_from_camera();
  setup.geometry = probe->geometry();
  options.calibration = calibration;
  const mocks::sim::HeadSimulator* world_head = chain ? setup.frames->simulated_head() : nullptr;

  if (dds_odometry_topic) {
    if (chain) {
      if (world_head == nullptr) {
        return hal::make_error(
            hal::ErrorCode::kConfig,
            "rig '" + rig.name +
                "': odometry over DDS with a pan/tilt unit on CAN: the unit's angles do not "
                "come over DDS; run with the rig's own CAN backend");
      }
      const auto& samples = world_head->samples();
      auto unit = odometry_input::sim_ptu_source(samples, rig.time.ptu_clock, rig.can.mock_bitrate);
      if (!unit) return tl::unexpected(unit.error());
      if (auto opened = open_head(rig, *chain, {std::move(*unit), samples.size()}, head_timing, setup);
          !opened)
        return tl::unexpected(opened.error());
    }
    if (auto joined = join_dds(setup); !joined) return tl::unexpected(joined.error());
    drivers::dds::OdometrySubscriberConfig subscription;
    subscription.topic = *dds_odometry_topic;
    // Best-effort keep-last can lose samples unseen when this host stalls; the history bridges holes as
    // long as the gap detector's stamp-jump limit, so that both call the same holes gaps.
    odometry_input::FeedConfig feed_config;
    feed_config.history.max_gap_ns = subscription.gaps.stamp_jump_limit_ns;
    auto feed = odometry_input::OdometryFeed::subscribe(*setup.participant, subscription, feed_config);
    if (!feed) return tl::unexpected(feed.error());
    setup.feed = std::move(*feed);
    setup.priors.emplace(setup.feed.get(), setup.vehicle_from_camera, odometry_input::prior_config_of(rig));
    options.real_time = !setup.frames->live();
    return setup;
  }
  if (rig.can.backend == rig::CanBackend::kNone && !chain) return setup;
  auto sources = odometry_input::make_rig_sources(rig, setup.frames->simulated_wheels(), world_head);
  if (!sources) return tl::unexpected(sources.error());
  if (chain) {
    if (auto opened = open_head(rig, *chain, std::move(sources->head), head_timing, setup); !opened)
      return tl::unexpected(opened.error());
  }
  if (!sources->odometry.source) return setup;
  const odometry_input::FeedConfig feed_config = odometry_input::feed_config_of(sources->odometry);
  auto feed = odometry_input::OdometryFeed::start(std::move(sources->odometry.source), feed_config);
  if (!feed) return tl::unexpected(feed.error());
  setup.feed = std::move(*feed);
  setup.priors.emplace(setup.feed.get(), setup.vehicle_from_camera, odometry_input::prior_config_of(rig));
  return setup;
}

hal::Result<drivers::dds::VoPublisher> open_vo_publisher(Setup& setup, const rig::DdsConfig& dds) {
  if (auto joined = join_dds(setup); !joined) return tl::unexpected(joined.error());
  return drivers::dds::VoPublisher::create(
      *setup.participant, {dds.vo_topic, dds.status_topic, dds.tf_topic, {dds.odom_frame, dds.base_frame}});
}

hal::Result<drivers::dds::TimeHealthPublisher> open_time_health_publisher(Setup& setup,
                                                                          const rig::DdsConfig& dds) {
  if (auto joined = join_dds(setup); !joined) return tl::unexpected(joined.error());
  return drivers::dds::TimeHealthPublisher::create(*setup.participant, dds.time_health_topic);
}

hal::Result<drivers::dds::OccupancyGridPublisher> open_map_publisher(Setup& setup,
                                                                     const rig::DdsConfig& dds) {
  if (auto joined = join_dds(setup); !joined) return tl::unexpected(joined.error());
  return drivers::dds::OccupancyGridPublisher::create(*setup.participant, {dds.map_topic});
}

}  // namespace ravon::apps
