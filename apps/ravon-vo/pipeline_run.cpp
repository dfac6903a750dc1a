#include "pipeline_run.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <limits>
#include <opencv2/core.hpp>
#include <optional>
#include <thread>

#include "odometry_input/clock_health.hpp"
#include "pipeline/stage.hpp"
#include "pipeline/stop_signal.hpp"
#include "real_time_pacer.hpp"
#include "timesync/system_clock.hpp"
#include "timesync/system_clock_step_detector.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::apps {
std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

namespace {

using pipeline::BoundedQueue;
using pipeline::Overflow;

// Stamps written closer than this would print alike in frames.csv (microseconds).
constexpr std::int64_t kStampResolutionNs = 1'000;
// Finite sources wait this long for the odometry that covers a frame.
constexpr std::chrono::milliseconds kFiniteOdometryWait{5000};

// One frame (or camera-gap placeholder) on its way through the stages.
struct Item {
  std::uint64_t index = 0;
  std::optional<SourceFrame> frame;       // empty: nothing came in the receive timeout, or unreadable images
  std::optional<std::int64_t> lost_t_ns;  // a frame lost with its stamp (an unreadable dataset image)
  std::int64_t ingest_ns = 0;             // steady clock at the driver
  std::int64_t t_ns = 0;                  // after the time stage: the exposure on system time
  bool clock_step = false;                // the camera clock's mapping epoch began with a system clock step
  std::uint32_t epoch = 0;
  // The frame waited in the time stage for the camera clock's mapping to be ready (the run's start); its
  // stamp before that mapping stamped it again.
  bool waited_for_clock = false;
  std::optional<std::int64_t> first_t_ns;
  // The camera clock's mapping after this frame (live and recorded sources), for /time_health.
  std::optional<drivers::dds::TimeHealth> camera_clock;
};

// The frames that waited at the start for the camera clock's mapping come on in a burst, which every queue
// must take whole, whatever its policy: neither they nor a frame after them may push one of them out.
void forward(BoundedQueue<Item>& queue, Item item) {
  queue.push(std::move(item), [](const Item& held) { return held.waited_for_clock; });
}

// The report's numbers without the per-track list (which stays with the vo, reused frame to frame).
void copy_scalars(const vo::FrameReport& from, vo::FrameReport& to) {
  to.sequence = from.sequence;
  to.ok = from.ok;
  to.failure = from.failure;
  to.new_keyframe = from.new_keyframe;
  to.prior_distrusted = from.prior_distrusted;
  to.filter_overruled = from.filter_overruled;
  to.features = from.features;
  to.tracked = from.tracked;
  to.stereo_matched = from.stereo_matched;
  to.inliers = from.inliers;
  to.hypotheses_scored = from.hypotheses_scored;
  to.reprojection_rms_px = from.reprojection_rms_px;
  to.disparity_offset_px = from.disparity_offset_px;
  to.gain_correction = from.gain_correction;
  to.times = from.times;
  to.window = from.window;
}

int wrong_flow_tracks(const vo::FrameReport& report) {
  return static_cast<int>(
      std::count_if(report.tracks.begin(), report.tracks.end(),
                    [](const vo::TrackReport& t) { return t.classification == vo::TrackClass::kWrongFlow; }));
}

class Run {
 public:
  Run(FrameSource& source, const odometry_input::PriorBuilder* priors,
      const odometry_input::OdometryFeed* feed, const RunOptions& options, PoseSink& sink)
      : source_(source),
        priors_(priors),
        feed_(feed),
        options_(options),
        sink_(sink),
        live_(source.live()),
        raw_("driver->time", options.queue_capacity, live_ ? Overflow::kDropOldest : Overflow::kBlock),
        mapped_("time->pairing", options.queue_capacity, live_ ? Overflow::kDropOldest : Overflow::kBlock),
        paired_("pairing->vo", options.queue_capacity, live_ ? Overflow::kDropOldest : Overflow::kBlock),
        poses_("vo->output", options.queue_capacity, Overflow::kBlock) {}

  hal::Result<RunSummary> run() {
    auto mapper = timesync::ClockMapper::create(
        options_.camera_clock, options_.step_signal != nullptr ? options_.step_signal : &own_step_signal_);
    if (!mapper) return tl::unexpected(mapper.error());
    auto odometry = vo::StereoOdometry::create(calibration(), options_.vo);
    if (!odometry) return tl::unexpected(odometry.error());
    if (auto started = source_.start(); !started) return tl::unexpected(started.error());
    {
      pipeline::Stage driver("driver", [&](const std::stop_token&) { drive(); });
      pipeline::Stage time("time", [&](const std::stop_token&) { map_time(*mapper); });
      pipeline::Stage pairing("pairing", [&](const std::stop_token&) { pair(); });
      pipeline::Stage vo("vo", [&](const std::stop_token&) { run_vo(std::move(*odometry)); });
      output();
    }
    summary_.out_of_order = out_of_order_;
    for (const auto* q : {&raw_, &mapped_, &paired_}) {
      summary_.queues.push_back({q->name(), q->policy(), q->statistics()});
    }
    summary_.queues.push_back({poses_.name(), poses_.policy(), poses_.statistics()});
    summary_.exposure_to_pose = exposure_to_pose_.summary();
    summary_.ingest_to_pose = ingest_to_pose_.summary();
    summary_.stopped = pipeline::stop_requested();
    return summary_;
  }

 private:
  const hal::StereoCalibration& calibration() const {
    return options_.calibration ? *options_.calibration : source_.calibration();
  }

  void drive() {
    std::uint64_t index = 0;
    bool streaming = false;
    std::int64_t last_ns = steady_ns();
    const std::int64_t gap_ns = std::chrono::nanoseconds(options_.receive_timeout).count();
    std::optional<RealTimePacer> pacer;
    if (options_.real_time && !live_) {
      pacer.emplace();
      // Any sample at all: the odometry has begun.
      if (feed_ != nullptr &&
          !feed_->wait_for(hal::SystemTime{std::numeric_limits<std::int64_t>::min()}, kFiniteOdometryWait)) {
        spdlog::warn("no odometry within {} s; playing the frames in real time from now",
                     kFiniteOdometryWait.count() / 1000);
      }
    }
    while (!pipeline::stop_requested() && (options_.max_frames == 0 || index < options_.max_frames)) {
      auto frame = source_.next();
      if (pacer && frame) pacer->wait(frame->t_ns);
      const std::int64_t now = steady_ns();
      Item item;
      item.ingest_ns = now;
      if (!frame) {
        const hal::ErrorCode code = frame.error().code;
        if (code == hal::ErrorCode::kEndOfStream) break;
        if (!live_) {
          source_error_ = frame.error();
          break;
        }
        if (code == hal::ErrorCode::kTimeout) {
          ++summary_.camera_timeouts;
        } else {
          ++summary_.source_errors;
        }
        // A camera gap (once the stream has begun): one placeholder per receive timeout, however fast the
        // driver reports it.
        if (!streaming || now - last_ns < gap_ns) {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
          continue;
        }
      } else if (frame->unreadable) {
        ++summary_.unreadable_images;
        spdlog::warn("{}: a lost frame", *frame->unreadable);
        item.lost_t_ns = frame->t_ns;
      } else {
        item.frame = std::move(*frame);
        streaming = true;
      }
      last_ns = now;
      item.index = index++;
      raw_.push(std::move(item));
    }
    source_.stop();
    raw_.close();
  }

  // Until the camera clock's mapping is ready, a stamp rests on a few arrivals, the first frame's on its own
  // alone: 3.7 ms late in the simulator, up to 100 ms on the bench, where the first pairs come in a burst.
  // On a moving head that is a rotation: the gate then refuses the flow, and the first frame's extrinsics
  // orient the whole run. So the frames of that stretch wait here and go on stamped again once the mapping
  // is ready (or after twice its sample count, if it never becomes so). After a device reset in that
  // stretch, they go on at once, the older ones on their old stamps: the new mapping does not reach back.
  void map_time(timesync::ClockMapper& mapper) {
    timesync::SystemClockStepDetector detector(
        options_.clock_step_threshold_ns,
        options_.step_signal != nullptr ? options_.step_signal : &own_step_signal_);
    std::optional<std::uint32_t> step_epoch;
    StampOrder order;
    const std::size_t wait_limit = 2 * options_.camera_clock.ready_min_samples;
    std::optional<std::vector<Item>> waiting;
    if (source_.clock() != SourceClock::kDataset) {
      waiting.emplace();
      waiting->reserve(wait_limit);
    }
    while (auto item = raw_.pop()) {
      if (live_) detector.check();
      std::optional<timesync::MappedTime> mapped;
      if (item->frame) {
        mapped = map_frame_time(mapper, *item, step_epoch);
      } else {
        // A lost frame's own stamp (datasets), or when a frame would have been exposed had it come now
        // (live). A pair that comes late after all may be older than that, and is then dropped below.
        item->t_ns = item->lost_t_ns ? *item->lost_t_ns
                                     : timesync::system_now().ns - options_.camera_clock.transport_latency_ns;
      }
      if (!waiting) {
        pass_on(std::move(*item), order);
        continue;
      }
      const bool reset =
          mapped && !waiting->empty() && waiting->front().frame && waiting->front().epoch != mapped->epoch;
      item->waited_for_clock = true;
      // A live driver lends its images from a pool of a few buffers: the waiting frames give them back.
      if (live_ && item->frame) {
        for (hal::CameraFrame* camera : {&item->frame->stereo.left, &item->frame->stereo.right})
          camera->image = hal::Image::copy_of(camera->image);
      }
      waiting->push_back(std::move(*item));
      if (!reset && !(mapped && mapped->ready) && waiting->size() < wait_limit) continue;
      release_waiting(mapper, *waiting, order);
      waiting.reset();
    }
    if (waiting) release_waiting(mapper, *waiting, order);  // the stream ended first: on the stamps they have
    mapped_.close();
  }

  std::optional<timesync::MappedTime> map_frame_time(timesync::ClockMapper& mapper, Item& item,
                                                     std::optional<std::uint32_t>& step_epoch) {
    item.t_ns = item.frame->t_ns;
    if (source_.clock() == SourceClock::kDataset) return std::nullopt;
    hal::Stamps& stamps = item.frame->stereo.left.stamps;
    auto mapped = mapper.stamp(stamps);
    if (mapped) last_camera_mapped_ = *mapped;
    item.camera_clock = odometry_input::clock_health("camera", mapper, last_camera_mapped_, {});
    if (!mapped) return std::nullopt;
    item.t_ns = mapped->system.ns;
    if (mapped->has(timesync::MapFlag::kClockStep)) step_epoch = mapped->epoch;
    item.clock_step = step_epoch == mapped->epoch;
    item.epoch = mapped->epoch;
    item.frame->stereo.right.stamps.system = mapped->system;
    return *mapped;
  }

  // The time stage's order: every stamp after the one before.
  struct StampOrder {
    std::optional<std::int64_t> last_t_ns;
    std::uint32_t last_epoch = 0;
  };

  // On to the pairing, unless the frame is stamped no later than the one before (counted, the first logged).
  void pass_on(Item item, StampOrder& order) {
    if (!item.frame) {
      if (order.last_t_ns) item.t_ns = std::max(item.t_ns, *order.last_t_ns + kStampResolutionNs);
    } else {
      // The system clock itself went back: the frames follow it, flagged clock_step, from their new epoch on.
      const bool clock_stepped = item.clock_step && item.epoch != order.last_epoch;
      order.last_epoch = item.epoch;
      if (order.last_t_ns && !clock_stepped && item.t_ns < *order.last_t_ns + kStampResolutionNs) {
        if (out_of_order_++ == 0) {
          spdlog::warn(
              "frame {} stamped {:.6f} s, not after the pose before it ({:.6f} s): dropped (further "
              "ones only counted)",
              item.frame->stereo.sequence, static_cast<double>(item.t_ns) * 1e-9,
              static_cast<double>(*order.last_t_ns) * 1e-9);
        }
        return;
      }
    }
    order.last_t_ns = item.t_ns;
    forward(mapped_, std::move(item));
  }

  // The frames that waited, stamped again by the mapping as it now stands where they share its epoch.
  void release_waiting(const timesync::ClockMapper& mapper, std::vector<Item>& waiting, StampOrder& order) {
    std::optional<std::int64_t> first_shift_ns;
    for (Item& item : waiting) {
      if (!item.frame) continue;
      hal::StereoFrame& stereo = item.frame->stereo;
      const auto again = mapper.map(stereo.left.stamps.device);
      if (!again || again->epoch != item.epoch) continue;
      if (!first_shift_ns) first_shift_ns = again->system.ns - item.t_ns;
      item.first_t_ns = item.t_ns;
      item.t_ns = again->system.ns;
      stereo.left.stamps.system = again->system;
      stereo.right.stamps.system = again->system;
    }
    if (first_shift_ns) {
      spdlog::info(
          "the first {} frames waited for the camera clock's mapping to be ready (frame {} stamped again by "
          "{:+.2f} ms)",
          waiting.size(), waiting.front().index, static_cast<double>(*first_shift_ns) * 1e-6);
    }
    for (Item& item : waiting) pass_on(std::move(item), order);
    waiting.clear();
  }

  // Holds each frame until the odometry has reached its time (or the wait ran out). The prior itself is
  // built by the vo stage from the frame it processed last, since the queue in between may drop frames.
  void pair() {
    while (auto item = mapped_.pop()) {
      // One bound for both waits: the DSP's and the unit's samples come side by side.
      const auto wait = live_ ? options_.odometry_wait : kFiniteOdometryWait;
      const auto deadline = std::chrono::steady_clock::now() + wait;
      if (priors_ != nullptr && feed_ != nullptr) feed_->wait_for(hal::SystemTime{item->t_ns}, wait);
      if (options_.head_feed != nullptr) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        options_.head_feed->wait_for(hal::SystemTime{item->t_ns + options_.mid_exposure_offset_ns},
                                     std::max(left, std::chrono::milliseconds(0)));
      }
      forward(paired_, std::move(*item));
    }
    paired_.close();
  }

  // `before`, `after`: a moving head's rectified extrinsics at `previous` and `now`; null where the head pose
  // is unknown there. Fixed cameras: both null, and `moving` false.
  odometry_input::FramePrior prior_for(std::optional<hal::SystemTime> previous, hal::SystemTime now,
                                       bool reanchored, bool moving, const Eigen::Isometry3d* before,
                                       const Eigen::Isometry3d* after) const {
    if (priors_ == nullptr) return {};
    const bool both = before != nullptr && after != nullptr;
    odometry_input::FramePrior prior =
        moving && both ? priors_->build(previous, now, *before, *after) : priors_->build(previous, now);
    // The frames on both sides of a re-anchoring are on different mappings: no delta across it.
    if (reanchored && !prior.vision_only()) {
      prior = {};
      prior.reason = odometry_input::NoPrior::kGap;
      prior.gap_cause = "camera clock re-anchored";
    }
    // The wheels' delta holds (the wheel trajectory goes on), but without both extrinsics no camera prior.
    if (moving && !both && !prior.vision_only()) {
      prior.prior.reset();
      prior.reason = odometry_input::NoPrior::kNoHeadPose;
    }
    return prior;
  }

  void run_vo(vo::StereoOdometry first) {
    std::optional<vo::StereoOdometry> odometry(std::move(first));
    std::optional<vo::OdometryGate> gate;
    gate.emplace(options_.gate, options_.vo, odometry->geometry());
    odometry->set_track_filter(&*gate);
    const odometry_input::HeadExtrinsics* head = options_.head;
    const bool moving = head != nullptr;
    const Eigen::Isometry3d fixed_extrinsics = odometry->vehicle_from_camera();
    const Eigen::Isometry3d fixed_inverse = fixed_extrinsics.inverse();
    // The rectified left camera's extrinsics at the first frame (the vehicle there is the world), and, on a
    // moving head, at the previous frame and at the last frame with images, where the head was known.
    std::optional<Eigen::Isometry3d> world_extrinsics;
    std::optional<Eigen::Isometry3d> previous_extrinsics, last_frame_extrinsics;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    bool first_frame = true, after_gap = false;
    std::optional<hal::SystemTime> previous, previous_first_stamp;
    std::uint32_t previous_epoch = 0;
    // On a moving head, the frames before the first one with the head's pose (which came before the unit's
    // first report) wait here for the origin (place_origin).
    std::vector<PoseRecord> before_head;
    // The last frame with images: a short gap is tracked across from it.
    Eigen::Isometry3d last_frame_pose = pose;
    hal::SystemTime last_frame_t{0};
    while (auto item = paired_.pop()) {
      PoseRecord record;
      record.index = item->index;
      record.t_ns = item->t_ns;
      const hal::SystemTime now{item->t_ns};
      Eigen::Isometry3d extrinsics = fixed_extrinsics;
      const Eigen::Isometry3d* raw_head = nullptr;
      if (moving) {
        record.head = head_at(now);
        raw_head = &record.head->vehicle_from_camera;
        extrinsics = odometry->rectified_extrinsics(*raw_head);
      }
      const bool head_known = !moving || record.head->known();
      const Eigen::Isometry3d* known_extrinsics = moving && head_known ? &extrinsics : nullptr;
      // The frame that began a new mapping epoch may have been dropped on the way: the epoch tells it.
      // Placeholders carry no epoch of their own.
      const bool reanchored = previous && item->frame && item->epoch != previous_epoch;
      record.clock_step = reanchored && item->clock_step;
      record.clock_epoch = item->epoch;
      record.camera_clock = std::move(item->camera_clock);
      const Eigen::Isometry3d* before = previous_extrinsics ? &*previous_extrinsics : nullptr;
      record.odometry = prior_for(previous, now, reanchored, moving, before, known_extrinsics);
      // The wheels' history may begin after the first frame's new stamp (the simulated DSP starts with the
      // cameras): its first stamp, which the history covers, then serves.
      if (record.odometry.reason == odometry_input::NoPrior::kTooOld && previous_first_stamp) {
        record.odometry = prior_for(previous_first_stamp, now, reanchored, moving, before, known_extrinsics);
      }
      previous = now;
      previous_first_stamp.reset();
      if (item->first_t_ns) previous_first_stamp = hal::SystemTime{*item->first_t_ns};
      previous_extrinsics = known_extrinsics != nullptr ? std::optional(extrinsics) : std::nullopt;
      if (item->frame) previous_epoch = item->epoch;
      const vo::MotionPrior* prior = record.odometry.prior ? &*record.odometry.prior : nullptr;
      Eigen::Isometry3d delta = prior != nullptr ? prior->camera_delta : Eigen::Isometry3d::Identity();
      if (!item->frame) {
        record.camera_lost = true;
        after_gap = !first_frame;
      } else {
        if (after_gap) {
          after_gap = false;
          const bool short_gap =
              item->t_ns - last_frame_t.ns <= std::chrono::nanoseconds(options_.track_across_gap).count();
          std::optional<vo::StepResult> across;
          if (short_gap) {
            // The odometry over the whole gap, from the last frame the VO saw.
            const odometry_input::FramePrior bridge =
                prior_for(last_frame_t, now, reanchored, moving,
                          last_frame_extrinsics ? &*last_frame_extrinsics : nullptr, known_extrinsics);
            across = odometry->step(item->frame->stereo, bridge.prior ? &*bridge.prior : nullptr, raw_head);
          }
          if (across && across->ok) {
            record.vo_ok = true;
            record.tracked_across_gap = true;
            pose = last_frame_pose;
            delta = across->camera_delta;
          } else {
            // The last images are too old: the VO starts again from this frame, the odometry bridged the gap.
            auto fresh = vo::StereoOdometry::create(calibration(), options_.vo);
            if (fresh) {
              odometry.emplace(std::move(*fresh));
              gate.emplace(options_.gate, options_.vo, odometry->geometry());
              odometry->set_track_filter(&*gate);
            }
            record.vo_restarted = true;
            odometry->step(item->frame->stereo, nullptr, raw_head);
          }
        } else {
          const vo::StepResult step = odometry->step(item->frame->stereo, prior, raw_head);
          record.vo_ok = step.ok;
          if (step.ok) {
            delta = step.camera_delta;
            record.camera_covariance = step.camera_covariance;
            record.vehicle_covariance = step.vehicle_covariance;
          } else if (!first_frame) {
            ++summary_.vo_failures;
          }
        }
        const vo::FrameReport& report = odometry->report();
        copy_scalars(report, record.report);
        record.wrong_flow = wrong_flow_tracks(report);
        if (options_.overlay) {
          const hal::Image& image = item->frame->stereo.left.image;
          const cv::Mat left(image.height(), image.width(), CV_8UC1, const_cast<std::uint8_t*>(image.data()),
                             image.stride());
          left.copyTo(record.left_image);
          record.report.tracks = report.tracks;
        }
        record.truth = item->frame->truth;
        record.device_ticks = item->frame->stereo.left.stamps.device.ticks;
        first_frame = false;
      }
      pose = pose * delta.inverse();
      if (item->frame) {
        last_frame_pose = pose;
        last_frame_t = now;
        last_frame_extrinsics = previous_extrinsics;
      }
      record.camera_pose = pose;
      record.ingest_ns = item->ingest_ns;
      record.ingest_to_pose_ns = steady_ns() - item->ingest_ns;
      record.waited_for_clock = item->waited_for_clock;
      if (live_) record.exposure_to_pose_ns = timesync::system_now().ns - item->t_ns;
      record.dropped =
          raw_.statistics().dropped + mapped_.statistics().dropped + paired_.statistics().dropped;
      if (!world_extrinsics) {
        if (!head_known) {
          before_head.push_back(std::move(record));
          continue;
        }
        world_extrinsics = place_origin(extrinsics, pose, record, before_head);
      }
      // As StepResult::vehicle_pose, along the pipeline's own chain (which the odometry carries across
      // failures and restarts): the first frame's extrinsics, then this frame's.
      record.vehicle_pose = *world_extrinsics * pose * (moving ? extrinsics.inverse() : fixed_inverse);
      if (options_.tap != nullptr && record.vo_ok) options_.tap->on_step(*odometry, record);
      poses_.push(std::move(record));
    }
    // The head never had a pose: those frames go out placed on its guesses.
    if (!before_head.empty()) {
      const Eigen::Isometry3d world = guessed_extrinsics(*odometry, before_head.front());
      for (PoseRecord& record : before_head) {
        record.vehicle_pose = world * record.camera_pose * guessed_extrinsics(*odometry, record).inverse();
        poses_.push(std::move(record));
      }
    }
    poses_.close();
  }

  // The run's origin, the rectified extrinsics of the first frame (the vehicle there is the world), from the
  // first frame k whose head is known (`k`, with its extrinsics and camera pose). The frames before it came
  // before the unit's first report. The vehicle's motion from the first frame to k gives vehicle_k =
  // motion, so world = motion * extrinsics_k * camera_pose_k^-1: the wheels' motion, which places those
  // frames too, or where the wheels do not reach back either (one CAN adapter starting late), the camera's
  // displacement in the vehicle's axes at k, with no turn, which places those frames as well.
  Eigen::Isometry3d place_origin(const Eigen::Isometry3d& extrinsics, const Eigen::Isometry3d& camera_pose,
                                 const PoseRecord& k, std::vector<PoseRecord>& before_head) {
    const Eigen::Isometry3d to_k = extrinsics * camera_pose.inverse();
    if (before_head.empty()) return to_k;
    const std::int64_t first_ns = before_head.front().t_ns;
    const std::optional<Eigen::Isometry3d> motion = wheel_motion(first_ns, k.t_ns);
    const auto displaced = [&](const Eigen::Isometry3d& camera) {
      Eigen::Isometry3d vehicle = Eigen::Isometry3d::Identity();
      vehicle.translation() = to_k.linear() * camera.translation();
      return vehicle;
    };
    const Eigen::Isometry3d world = motion.value_or(displaced(camera_pose)) * to_k;
    spdlog::warn(
        "frames {}..{} came before the pan/tilt unit's first report: the run's origin is placed through the "
        "head at frame {}{}",
        before_head.front().index, before_head.back().index, k.index,
        motion ? " and the wheels' motion since the first"
               : " and the camera's displacement since the first");
    for (PoseRecord& record : before_head) {
      const auto wheels = motion ? wheel_motion(first_ns, record.t_ns) : std::nullopt;
      record.vehicle_pose = wheels.value_or(displaced(record.camera_pose));
      poses_.push(std::move(record));
    }
    before_head.clear();
    return world;
  }

  // The vehicle at `to` seen from the vehicle at `from`, by the wheels; absent where they do not cover both.
  std::optional<Eigen::Isometry3d> wheel_motion(std::int64_t from_ns, std::int64_t to_ns) const {
    if (feed_ == nullptr) return std::nullopt;
    const timesync::Lookup from = feed_->history().lookup(hal::SystemTime{from_ns});
    const timesync::Lookup to = feed_->history().lookup(hal::SystemTime{to_ns});
    if (from.status != timesync::LookupStatus::kPose || to.status != timesync::LookupStatus::kPose)
      return std::nullopt;
    return vo::vehicle_motion(odometry_input::odometry_delta(from, to, to_ns - from_ns));
  }

  // A moving head's rectified extrinsics as a frame was placed with (its head's best guess).
  static Eigen::Isometry3d guessed_extrinsics(const vo::StereoOdometry& odometry, const PoseRecord& record) {
    return odometry.rectified_extrinsics(record.head->vehicle_from_camera);
  }

  // The head at the exposure's mid-time of a frame stamped `t`.
  odometry_input::FrameHead head_at(hal::SystemTime t) const {
    return options_.head->best_guess(hal::SystemTime{t.ns + options_.mid_exposure_offset_ns});
  }

  void output() {
    bool first = true;
    while (auto record = poses_.pop()) {
      ++summary_.poses;
      if (record->camera_lost) ++summary_.camera_lost;
      if (!first && record->odometry.vision_only()) ++summary_.vision_only;
      if (record->report.prior_distrusted) ++summary_.distrusted;
      if (record->report.filter_overruled) ++summary_.overruled;
      if (record->clock_step) ++summary_.clock_steps;
      // The start's wait for the camera clock is no latency of the pipeline's: counted, not timed.
      if (record->waited_for_clock) {
        ++summary_.waited_for_clock;
      } else {
        ingest_to_pose_.add(record->ingest_to_pose_ns);
        if (record->exposure_to_pose_ns) exposure_to_pose_.add(*record->exposure_to_pose_ns);
      }
      sink_.on_pose(*record);
      first = false;
    }
    if (source_error_) summary_.error = source_error_;
  }

  FrameSource& source_;
  const odometry_input::PriorBuilder* priors_;
  const odometry_input::OdometryFeed* feed_;
  const RunOptions& options_;
  PoseSink& sink_;
  const bool live_;
  timesync::ClockStepSignal own_step_signal_;
  timesync::MappedTime last_camera_mapped_;  // time stage only
  BoundedQueue<Item> raw_, mapped_, paired_;
  BoundedQueue<PoseRecord> poses_;
  RunSummary
      summary_;  // counters: the driver's two before it closes its queue, the rest on the output thread
  std::optional<hal::Error> source_error_;  // driver thread, read after the driver's queue closed
  std::size_t out_of_order_ = 0;            // time thread, read after it ended
  pipeline::LatencyStats exposure_to_pose_, ingest_to_pose_;
};

}  // namespace

hal::Result<RunSummary> run_pipeline(FrameSource& source, const odometry_input::PriorBuilder* priors,
                                     const odometry_input::OdometryFeed* feed, const RunOptions& options,
                                     PoseSink& sink) {
  Run run(source, priors, feed, options, sink);
  return run.run();
}

}  // namespace ravon::apps
