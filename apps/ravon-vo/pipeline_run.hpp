#pragma once
// ravon-vo's pipeline: one thread per stage, joined by bounded queues (apps/pipeline):
//   driver -> time mapping -> pairing with odometry -> vo (rectification included) -> outputs.
//  - driver: pulls the source. On a live source a receive that times out is a camera gap: the driver sends a
//    placeholder so the pose goes on with the odometry alone, flagged camera_lost. A dataset's pair whose
//    images cannot be read is such a placeholder too, with the pair's stamp.
//  - time mapping: maps the left camera's device stamp onto system time (timesync::ClockMapper following the
//    clock-step signal; SystemClockStepDetector raises it on live sources). Datasets keep their own stamps.
//    The first frames wait here until the mapping is ready, then go on stamped again by it, so that no
//    prior, gate or head pose rests on a stamp the mapping had from one or two arrivals.
//  - pairing: waits a bounded time for the odometry that covers the frame (and, for cameras on a moving head,
//    the unit's sample after its exposure's mid-time, within the same bound), and builds the motion prior
//    between the previous frame and this one (odometry_input::PriorBuilder), or says why there is none.
//  - moving head (RunOptions::head): each frame's extrinsics at its exposure's mid-time; the prior goes
//    through the extrinsics of both frames, the step gets the frame's own, the vehicle pose is the first
//    frame's extrinsics * camera pose * this frame's inverse. A frame whose head pose has no answer runs
//    vision-only, flagged kNoHeadPose, placed with the unit's newest sample before it. Frames before the
//    unit's first report wait for the first frame with a head pose, which places the origin.
//  - vo: vo::StereoOdometry with the odometry gate, and the pose chaining of DESIGN.md step 8 (the odometry
//    carries the pose where vision fails or the cameras are gone). StereoOdometry::step rectifies inside,
//    so rectification runs on this thread and is not a stage of its own.
//  - outputs: the sink (files, console) on its own thread, so writing never holds the vo.
// Live sources: the queues between the first four stages drop their oldest frame when full (counted per
// queue), except the frames that waited for the camera clock, which all get through. Finite sources: every
// queue blocks, nothing is lost, and the result equals a plain loop's.
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "drivers/dds/status_conversion.hpp"
#include "frame_source.hpp"
#include "hal/result.hpp"
#include "odometry_input/head_extrinsics.hpp"
#include "odometry_input/head_feed.hpp"
#include "odometry_input/odometry_feed.hpp"
#include "odometry_input/prior_builder.hpp"
#include "pipeline/bounded_queue.hpp"
#include "pipeline/latency_stats.hpp"
#include "timesync/clock_mapper.hpp"
#include "timesync/clock_step_signal.hpp"
#include "vo/frame_report.hpp"
#include "vo/odometry_gate.hpp"
#include "vo/params.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::apps {

struct PoseRecord;

// Sees the VO after each step that succeeded, on the VO's thread (the local map's mailbox, map_stage.hpp):
// it must return quickly and keep nothing of `odometry` beyond the call.
class StereoTap {
 public:
  virtual ~StereoTap() = default;
  virtual void on_step(const vo::StereoOdometry& odometry, const PoseRecord& record) = 0;
};

struct RunOptions {
  std::size_t queue_capacity = 4;
  // Live sources: a receive that waits this long without a pair is one camera-lost placeholder frame.
  std::chrono::milliseconds receive_timeout{200};
  // After a camera gap no longer than this, the VO first tries to track from the last frame before it
  // (a lost frame or two); after a longer one, or when that fails, it starts again from the new frame.
  std::chrono::milliseconds track_across_gap{1000};
  // Pairing: the longest wait for the odometry covering a frame (rig time.pairing_wait_ms).
  std::chrono::milliseconds odometry_wait{50};
  // Finite sources: play the frames in real time (RealTimePacer), from when the odometry has begun. For
  // odometry from another process, which comes in real time: a source running ahead of it would fill the
  // queues before the pairing and report that wait as receive-to-pose latency.
  bool real_time = false;
  timesync::ClockMapperConfig camera_clock;
  // Followed by the camera clock mapper; null: the pipeline's own. On live sources the time stage runs a
  // SystemClockStepDetector that raises it.
  timesync::ClockStepSignal* step_signal = nullptr;
  std::int64_t clock_step_threshold_ns = 50'000'000;
  std::size_t max_frames = 0;  // 0: all
  // The VO's calibration when it differs from the source's (a rig's vehicle_from_camera); absent: the
  // source's.
  std::optional<hal::StereoCalibration> calibration;
  vo::OdometryParams vo;
  vo::GateParams gate;
  // Carry each frame's left image and tracks to the output stage, which draws the flow overlay there, off the
  // VO's thread.
  bool overlay = false;
  StereoTap* tap = nullptr;  // null: none; must outlive the run
  // Cameras on a pan/tilt unit: each frame's head pose, and the feed to wait for it (both must outlive the
  // run). Null: fixed cameras.
  const odometry_input::HeadExtrinsics* head = nullptr;
  const odometry_input::HeadFeed* head_feed = nullptr;
  // From a frame's system time to its exposure's mid-time, where the head is looked up: 0 for a camera that
  // stamps the middle (the simulator), half the exposure time for one that stamps its start.
  std::int64_t mid_exposure_offset_ns = 0;
};

// One pose, as the output stage sees it.
// The pipeline's clock for ingest times and latencies: the steady clock, in ns.
std::int64_t steady_ns();

struct PoseRecord {
  std::uint64_t index = 0;          // frames and placeholders in source order
  std::int64_t t_ns = 0;            // the exposure on system time (datasets: their stamp)
  std::uint64_t device_ticks = 0;   // the left camera's own stamp (0 when camera_lost)
  bool camera_lost = false;         // no images: the pose is the odometry's
  bool vo_restarted = false;        // the first frame after a camera gap: the VO started again
  bool tracked_across_gap = false;  // the first frame after a short camera gap: tracked from the last one
  bool clock_step = false;  // the first frame processed after a system clock step re-anchored the mapper
  std::uint32_t clock_epoch = 0;
  // The frame waited for the camera clock's mapping at the start (its latencies include that wait).
  bool waited_for_clock = false;
  // The camera clock's mapping after this frame (live and recorded sources; absent on datasets and
  // placeholders), for /time_health.
  std::optional<drivers::dds::TimeHealth> camera_clock;
  odometry_input::FramePrior odometry;  // the prior built for this frame (or why there is none)
  // Cameras on a moving head: the head at the exposure's mid-time (not kPose: the guess the frame was
  // placed with, HeadExtrinsics::best_guess). Absent: fixed cameras.
  std::optional<odometry_input::FrameHead> head;
  bool vo_ok = false;
  int wrong_flow = 0;      // tracks the gate classified as wrong optical flow
  vo::FrameReport report;  // the per-track list only with RunOptions::overlay
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();   // world_from_camera (first frame)
  Eigen::Isometry3d vehicle_pose = Eigen::Isometry3d::Identity();  // world_from_vehicle (first frame)
  // The window estimator's covariances of the two poses (vo::StepResult), on frames it estimated.
  std::optional<vo::Matrix6d> camera_covariance, vehicle_covariance;
  std::optional<Eigen::Isometry3d> truth;
  std::optional<std::int64_t> exposure_to_pose_ns;  // sources stamped on this host's system clock
  std::int64_t ingest_ns = 0;                       // the driver's receive, on the steady clock
  std::int64_t ingest_to_pose_ns = 0;               // from the driver's receive to the pose
  std::uint64_t dropped = 0;                        // frames the queues dropped so far
  cv::Mat left_image;                               // RunOptions::overlay, frames with images
};

class PoseSink {
 public:
  virtual ~PoseSink() = default;
  // On the output thread, in order.
  virtual void on_pose(const PoseRecord& record) = 0;
};

struct QueueReport {
  std::string name;
  pipeline::Overflow policy = pipeline::Overflow::kBlock;
  pipeline::QueueStatistics statistics;
};

struct RunSummary {
  std::size_t poses = 0;
  std::size_t vo_failures = 0;  // frames with images whose VO step failed (the first frame not counted)
  std::size_t camera_lost = 0;
  std::size_t vision_only = 0;  // frames without an odometry prior (the first frame not counted)
  std::size_t distrusted = 0;
  std::size_t overruled = 0;  // the filter replaced the vision pose with the odometry's or a confirmed one
  std::size_t clock_steps = 0;
  std::size_t camera_timeouts = 0;
  std::size_t source_errors = 0;
  // Frames stamped no later than the pose before them (after a camera-lost placeholder, or a camera clock
  // mapping that went back): dropped, so that the poses' stamps strictly increase. Only a system clock
  // step back is followed (flagged clock_step).
  std::size_t out_of_order = 0;
  std::size_t unreadable_images = 0;  // a dataset's or recording's pairs that could not be read: lost frames
  // Frames that waited at the start for the camera clock's mapping to be ready; not in the latencies.
  std::size_t waited_for_clock = 0;
  std::vector<QueueReport> queues;
  pipeline::LatencySummary exposure_to_pose, ingest_to_pose;
  bool stopped = false;             // a stop request (SIGINT/SIGTERM) ended the run
  std::optional<hal::Error> error;  // a finite source that failed
};

// Runs until the source ends, max_frames, or pipeline::stop_requested(). `priors` and `feed` may be null
// (no odometry); they must outlive the call.
hal::Result<RunSummary> run_pipeline(FrameSource& source, const odometry_input::PriorBuilder* priors,
                                     const odometry_input::OdometryFeed* feed, const RunOptions& options,
                                     PoseSink& sink);

}  // namespace ravon::apps
