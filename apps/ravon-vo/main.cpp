// ravon-vo: the stereo visual odometry on any source: a rig file (--config: the simulated world, GigE Vision
// cameras, a dataset or a recording, with the rig's wheel odometry), or plainly --sim, --kitti DIR, --asl
// DIR. Without arguments it runs the built-in simulated world (track20) with its simulated DSP. The stages
// run on their own threads (pipeline_run.hpp); Ctrl-C and SIGTERM stop cleanly with every file complete.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <optional>
#include <string>

#include "map_stage.hpp"
#include "outputs.hpp"
#include "pipeline/stop_signal.hpp"
#include "rig/simulated_rig.hpp"
#include "rig_setup.hpp"
#include "vo_publication.hpp"

int main(int argc, char** argv) {
  using namespace ravon;
  CLI::App app{
      "Stereo visual odometry with wheel-odometry filtering: a rig file, the simulated world (the default), "
      "a "
      "KITTI sequence or an ASL recording."};
  std::string config_file, kitti_dir, asl_dir, sim_scenario, output_dir = "ravon-vo-out", overlay_dir;
  double disturbers = 0;
  int threads = 1;
  std::size_t max_frames = 0, queue_capacity = 4;
  bool no_display = false, no_publish = false, real_time = false, map = false;
  double map_png_every_s = 0;
  std::optional<vo::Estimator> estimator;
  auto* config =
      app.add_option("--config", config_file, "rig file (apps/rig/examples/{sim,bench,vehicle}.yaml)")
          ->check(CLI::ExistingFile);
  auto* kitti =
      app.add_option("--kitti", kitti_dir,
                     "KITTI sequence folder (image_0, image_1, calib.txt, times.txt; ground truth from "
                     "../../poses/NN.txt when present)")
          ->check(CLI::ExistingDirectory);
  auto* asl = app.add_option("--asl", asl_dir,
                             "ASL/EuRoC folder (mav0/cam0, mav0/cam1, ...); a ravon-record recording replays "
                             "with its rig.yaml: its CAN odometry, extrinsics and settings")
                  ->check(CLI::ExistingDirectory);
  auto* sim = app.add_option("--sim", sim_scenario, "simulated scenario: track20, loop, stop, slip")
                  ->expected(0, 1)
                  ->default_str("track20");
  config->excludes(kitti)->excludes(asl)->excludes(sim);
  kitti->excludes(asl)->excludes(sim);
  asl->excludes(sim);
  app.add_option("--disturbers", disturbers, "simulator: share of the image covered by disturbers (0..1)")
      ->capture_default_str();
  app.add_option(
         "--output", output_dir,
         "folder for trajectory.tum, trajectory_<frame>.kitti, wheels.tum, frames.csv, and top_view.png "
         "drawn by gnuplot from top_view.csv with its script top_view.gp (the TUM files say their frame in "
         "their header)")
      ->capture_default_str();
  app.add_option("--overlay", overlay_dir,
                 "write each frame's flow overlay (kept blue, rejected yellow) here");
  app.add_flag(
      "--no-display", no_display,
      "no live view even when $DISPLAY is set (the view: the flow overlay, the top view and a status "
      "line; keys: space pauses, n steps one frame, s saves snapshot_<frame>.png to --output)");
  // The old spelling, which read as if it turned the window estimator off.
  app.add_flag("--no-window", no_display)->group("");
  app.add_option("--estimator", estimator,
                 "two-frame (the paper's) or window (the sliding window); default: the rig's vo.estimator")
      ->transform(CLI::CheckedTransformer(std::map<std::string, vo::Estimator>{
          {"two-frame", vo::Estimator::kTwoFrame}, {"window", vo::Estimator::kWindow}}));
  app.add_option("--threads", threads, "OpenCV threads: 1 or 2")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  app.add_option("--queue", queue_capacity, "frames each pipeline queue holds")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--max-frames", max_frames, "stop after this many frames (0: all)");
  app.add_flag("--real-time", real_time,
               "play the simulated world or a dataset in real time, as a live source comes (always so with "
               "--odometry-dds, whose odometry comes in real time)");
  odometry_input::HeadTiming head_timing = odometry_input::HeadTiming::kInterpolate;
  app.add_option("--head-timing", head_timing,
                 "cameras on a pan/tilt unit: each frame's head pose interpolated at the exposure's mid-time "
                 "(interpolate), or the unit's last sample before it (last_before: the naive misuse, to "
                 "measure what it costs)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, odometry_input::HeadTiming>{
          {"interpolate", odometry_input::HeadTiming::kInterpolate},
          {"last_before", odometry_input::HeadTiming::kLastBefore}}))
      ->capture_default_str();
  std::optional<std::string> dds_odometry;
  app.add_option("--odometry-dds", dds_odometry,
                 "take the wheel odometry from this ROS 2 topic over DDS (e.g. /odom, as ravon-odom-node "
                 "publishes it) instead of the rig's CAN side");
  std::filesystem::path keystore;
  std::string enclave;
  app.add_option("--keystore", keystore,
                 "DDS Security: the SROS2 keystore (ravon-keystore makes one); overrides the rig's "
                 "dds.security.keystore and ROS_SECURITY_KEYSTORE")
      ->check(CLI::ExistingDirectory);
  app.add_option("--enclave", enclave,
                 "DDS Security: the enclave this run joins the DDS domain as, e.g. /ravon/vo; overrides "
                 "dds.security.enclave and ROS_SECURITY_ENCLAVE. Without one, DDS runs unsecured");
  app.add_flag(
      "--no-publish", no_publish,
      "do not publish over DDS. By default, as a ROS 2 odometry node does, every pose goes out as "
      "nav_msgs/Odometry on /vo/odom and as the transform odom -> base_link on /tf, and the state "
      "as ravon_msgs/VoStatus on /vo/status (names from the rig's dds section; drivers/dds/README.md)");
  app.add_flag("--map", map,
               "build the local obstacle map beside the VO, on a thread of its own (also the rig's "
               "map.enabled): map.csv per update and map_final.png in --output, the grid as "
               "nav_msgs/OccupancyGrid on /local_map (the rig's dds.map_topic) unless --no-publish");
  app.add_option("--map-png-every", map_png_every_s,
                 "with --map: write the map's top view map_<frame>.png to --output every this many seconds "
                 "(0: only map_final.png)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  cv::setNumThreads(threads);
  pipeline::install_stop_handlers();

  rig::RigConfig rig;
  if (!config_file.empty()) {
    auto loaded = rig::load_rig(config_file);
    if (!loaded) {
      spdlog::error("{}", loaded.error().message);
      return 1;
    }
    rig = std::move(*loaded);
  } else if (!kitti_dir.empty()) {
    rig = apps::dataset_rig(rig::SourceKind::kKitti, kitti_dir);
  } else if (!asl_dir.empty()) {
    auto recorded = apps::asl_rig(asl_dir);
    if (!recorded) {
      spdlog::error("{}", recorded.error().message);
      return 1;
    }
    rig = std::move(*recorded);
  } else {
    mocks::sim::SimConfig world;
    auto scenario = mocks::sim::scenario_from_name(sim_scenario.empty() ? "track20" : sim_scenario);
    if (!scenario) {
      spdlog::error("{}", scenario.error().message);
      return 1;
    }
    world.scenario = *scenario;
    world.disturbers.coverage = disturbers;
    rig = rig::simulated_rig(world);
  }

  if (estimator) rig.vo.estimator = *estimator;
  if (!keystore.empty()) rig.dds.security.keystore = keystore;
  if (!enclave.empty()) rig.dds.security.enclave = enclave;
  auto setup = apps::open_rig(rig, dds_odometry, head_timing);
  if (!setup) {
    spdlog::error("{}", setup.error().message);
    return 1;
  }
  if (setup->security.secured()) {
    if (auto joined = apps::join_dds(*setup); !joined) {
      spdlog::error("{}", joined.error().message);
      return 1;
    }
  }
  apps::FrameSource& frames = *setup->frames;
  spdlog::info("{}: {}, odometry {}{}", frames.description(),
               frames.live() ? std::string("live") : std::to_string(frames.frame_count()) + " frames",
               dds_odometry  ? "DDS " + *dds_odometry
               : setup->feed ? rig::to_string(rig.can.backend)
                             : "none",
               setup->head ? std::string(", cameras on a pan/tilt unit (") +
                                 odometry_input::to_string(setup->head->timing()) + ")"
                           : "");
  if (real_time) setup->options.real_time = !frames.live();
  if (setup->options.real_time) spdlog::info("playing the frames in real time");

  const bool display = std::getenv("DISPLAY") != nullptr && !no_display;
  apps::OutputOptions output;
  output.folder = output_dir;
  if (!overlay_dir.empty()) output.overlay_folder = overlay_dir;
  output.window = display;
  output.camera = frames.calibration().left;
  output.expected_frames = max_frames > 0 && frames.frame_count() > 0
                               ? std::min(max_frames, frames.frame_count())
                               : frames.frame_count();
  output.truth_frame = frames.truth_frame();
  output.description = frames.description();
  output.ntp = rig.time.ntp;
  output.odometry = setup->feed != nullptr;
  output.estimator = rig.vo.estimator;
  auto outputs = apps::Outputs::open(output, setup->vehicle_from_camera);
  if (!outputs) {
    spdlog::error("{}", outputs.error().message);
    return 1;
  }

  std::optional<apps::VoPublication> publication;
  if (rig.dds.publish && !no_publish) {
    auto publisher = apps::open_vo_publisher(*setup, rig.dds);
    if (publisher) {
      // A keystore made before ravon-vo published the clocks may not grant it: the odometry still goes out.
      std::optional<drivers::dds::TimeHealthPublisher> health;
      if (auto opened = apps::open_time_health_publisher(*setup, rig.dds)) {
        health.emplace(std::move(*opened));
      } else {
        spdlog::warn("not publishing {}: {}", rig.dds.time_health_topic, opened.error().message);
      }
      publication.emplace(std::move(*publisher), std::move(health),
                          apps::PublishedClocks{setup->feed.get(), setup->head_feed.get()}, **outputs);
      spdlog::info("publishing {}, {} ({} -> {}), {} and {}", rig.dds.vo_topic, rig.dds.tf_topic,
                   rig.dds.odom_frame, rig.dds.base_frame, rig.dds.status_topic, rig.dds.time_health_topic);
    } else {
      spdlog::warn("not publishing over DDS: {}", publisher.error().message);
    }
  }
  apps::PoseSink& sink = publication ? static_cast<apps::PoseSink&>(*publication) : **outputs;

  std::unique_ptr<apps::MapStage> map_stage;
  if (map || rig.map.enabled) {
    std::optional<drivers::dds::OccupancyGridPublisher> map_publisher;
    if (rig.dds.publish && !no_publish) {
      auto opened = apps::open_map_publisher(*setup, rig.dds);
      if (opened) {
        map_publisher.emplace(std::move(*opened));
        spdlog::info("publishing the local map on {}", rig.dds.map_topic);
      } else {
        spdlog::warn("not publishing the local map: {}", opened.error().message);
      }
    }
    // A finite source played as fast as it goes waits for the map, as its queues do: nothing is replaced.
    const bool lossless = !frames.live() && !setup->options.real_time;
    auto opened =
        apps::MapStage::open({rig.map.params, output_dir, map_png_every_s, rig.dds.odom_frame, lossless},
                             setup->geometry, std::move(map_publisher));
    if (!opened) {
      spdlog::error("{}", opened.error().message);
      return 1;
    }
    map_stage = std::move(*opened);
  }

  apps::RunOptions& options = setup->options;
  options.queue_capacity = queue_capacity;
  options.max_frames = max_frames;
  options.overlay = !overlay_dir.empty() || display;
  options.tap = map_stage.get();
  auto summary =
      apps::run_pipeline(frames, setup->priors ? &*setup->priors : nullptr, setup->feed.get(), options, sink);
  if (setup->feed) setup->feed->stop();
  if (setup->head_feed) setup->head_feed->stop();
  const std::optional<apps::MapReport> map_report =
      map_stage ? std::optional(map_stage->finish()) : std::nullopt;
  if (!summary) {
    spdlog::error("{}", summary.error().message);
    return 1;
  }
  const bool written = (*outputs)->finish(*summary);
  if (publication) std::printf("%s\n", apps::format(publication->report()).c_str());
  if (map_report) std::printf("%s\n", apps::format(*map_report).c_str());
  if (summary->error) {
    spdlog::error("{}", summary->error->message);
    return 1;
  }
  return written && !(map_report && map_report->write_failed) ? 0 : 1;
}
