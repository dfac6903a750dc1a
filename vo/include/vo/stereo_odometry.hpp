#pragma once
// The visual odometry step (DESIGN.md steps 1-4, 7 and 8): rectify, build pyramids, track the reference
// frame's features into the current left image, match them into the right image, estimate the motion by
// preemptive RANSAC and refine it, then chain it into the camera and vehicle poses. The reference frame
// is kept while the motion stays small, so a standing vehicle does not drift.
//
// Nothing throws on the hot path: a bad frame gives a failed step with a reason and the pose is held.
// One-thread and two-thread modes are set by the caller with cv::setNumThreads(1 or 2); the stages run
// through OpenCV's parallel loops and vo starts no threads of its own.
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "hal/calibration.hpp"
#include "hal/result.hpp"
#include "hal/stereo_frame.hpp"
#include "vo/disparity_offset_estimator.hpp"
#include "vo/feature_detector.hpp"
#include "vo/frame_report.hpp"
#include "vo/image_pyramid.hpp"
#include "vo/matrix6.hpp"
#include "vo/motion_prior.hpp"
#include "vo/params.hpp"
#include "vo/pose_refiner.hpp"
#include "vo/preemptive_ransac.hpp"
#include "vo/rectifier.hpp"
#include "vo/stereo_matcher.hpp"
#include "vo/temporal_tracker.hpp"
#include "vo/track_filter.hpp"

namespace ravon::vo {

class SlidingWindow;

struct StepResult {
  bool ok = false;
  FailureReason failure = FailureReason::kNone;
  // world_from_camera of the rectified left camera; the world is that camera at the first frame.
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();
  // world_from_vehicle through the calibration's body_from_left; the world is the vehicle at the first frame.
  Eigen::Isometry3d vehicle_pose = Eigen::Isometry3d::Identity();
  // The camera motion since the previous step: maps points in the previous camera frame into the current.
  Eigen::Isometry3d camera_delta = Eigen::Isometry3d::Identity();
  // The window estimator's absolute covariances of camera_pose and vehicle_pose, of a (dt, dphi)
  // perturbation in the world frame (window_pose.hpp); absent with the two-frame estimator.
  std::optional<Matrix6d> camera_covariance, vehicle_covariance;
};

class StereoOdometry {
 public:
  static hal::Result<StereoOdometry> create(const hal::StereoCalibration& calibration,
                                            const OdometryParams& params = {});
  StereoOdometry(StereoOdometry&&) noexcept;
  StereoOdometry& operator=(StereoOdometry&&) noexcept;
  ~StereoOdometry();

  // Mono8 frames only; the images are viewed, not copied. `head`: the raw left camera's pose on the vehicle
  // at this frame's exposure, for cameras on a moving head; null: the calibration's fixed body_from_left.
  StepResult step(const hal::StereoFrame& frame, const MotionPrior* prior = nullptr,
                  const Eigen::Isometry3d* head = nullptr);
  StepResult step(const cv::Mat& left, const cv::Mat& right, std::uint64_t sequence,
                  const MotionPrior* prior = nullptr, const Eigen::Isometry3d* head = nullptr);

  const FrameReport& report() const { return report_; }
  const StereoGeometry& geometry() const { return rectifier_.geometry(); }
  // The last step's rectified images (brightness-matched to the keyframe), valid until the next step.
  const cv::Mat& rectified_left() const { return left_; }
  const cv::Mat& rectified_right() const { return right_; }
  const Eigen::Isometry3d& camera_pose() const { return camera_pose_; }
  // The rectified left camera in the vehicle frame: fixed, or the last step's on a moving head.
  const Eigen::Isometry3d& vehicle_from_camera() const { return frame_extrinsics_; }
  // The rectified left camera's extrinsics for a raw left camera at `head` (what camera_prior takes).
  Eigen::Isometry3d rectified_extrinsics(const Eigen::Isometry3d& head) const {
    return head * rectifier_.left_raw_from_rectified();
  }
  // The filter is not owned and must outlive the odometry; null removes it.
  void set_track_filter(TrackFilter* filter) { filter_ = filter; }

 private:
  StereoOdometry(const Rectifier& rectifier, const hal::StereoCalibration& calibration,
                 const OdometryParams& params);
  using Clock = std::chrono::steady_clock;

  StepResult fail(FailureReason reason, Clock::time_point start);
  StepResult finish(const Eigen::Isometry3d& key_to_current, Clock::time_point start);
  static cv::Mat sparse_rows(const cv::Mat& image);
  static double sparse_mean(const cv::Mat& image, double* stddev);
  void start_keyframe(std::size_t kept);
  void seed_from_prior(const MotionPrior& prior);
  void match_tracked();
  void build_correspondences(const MotionPrior* prior);
  bool estimate(Eigen::Isometry3d& key_to_current);
  void retriangulate();
  bool keep_keyframe(const Eigen::Isometry3d& key_to_current) const;
  void keep_inlier_tracks();
  void restart_window();
  // Fuses the step in the window: refines key_pose_ and `key_to_current`.
  void refine_in_window(Eigen::Isometry3d& key_to_current, const MotionPrior* prior);
  void add_covariance(StepResult& result) const;
  // world_from_vehicle of the frame whose camera pose is camera_pose_.
  Eigen::Isometry3d vehicle_pose() const;

  OdometryParams params_;
  Rectifier rectifier_;
  FeatureDetector detector_;
  TemporalTracker tracker_;
  StereoMatcher matcher_;
  PreemptiveRansac ransac_;
  PoseRefiner refiner_;
  DisparityOffsetEstimator offset_;
  TrackFilter* filter_ = nullptr;
  // The rectified left camera's extrinsics: the calibration's, this frame's, those of the first frame (the
  // vehicle there is the world), of the frame whose pose camera_pose_ holds, and of the keyframe.
  Eigen::Isometry3d fixed_extrinsics_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d frame_extrinsics_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_extrinsics_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d pose_extrinsics_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d key_extrinsics_ = Eigen::Isometry3d::Identity();
  bool has_world_ = false;

  cv::Mat left_, right_, left_gain_, right_gain_;
  cv::Mat previous_rows_;  // sparse_rows of the previous left image, to tell a repeated frame
  double key_mean_ = 0;    // the keyframe's mean brightness
  bool has_previous_ = false;
  ImagePyramid key_pyramid_, left_pyramid_, right_pyramid_;

  // The reference (key) frame's features and their stereo observations.
  std::vector<cv::Point2f> key_points_;
  std::vector<StereoObservation> key_observations_;
  std::vector<std::uint8_t> key_has_stereo_;
  std::vector<std::uint32_t> key_landmarks_;  // each key point's track id, which the window knows it by
  std::uint32_t next_landmark_ = 0;
  bool has_keyframe_ = false;

  std::vector<cv::Point2f> seeds_, current_points_, match_points_;
  std::vector<std::uint8_t> tracked_, match_ok_, inliers_;
  std::vector<float> guesses_;
  std::vector<float> prior_disparity_;  // the prior's predicted disparity per key point, -1 where none
  std::vector<std::uint32_t> match_feature_;
  std::vector<StereoObservation> match_observations_, current_observations_;
  std::vector<std::uint8_t> current_has_stereo_;
  std::vector<Correspondence> correspondences_;
  std::vector<TrackClass> verdicts_;

  Eigen::Isometry3d key_pose_ = Eigen::Isometry3d::Identity();         // world_from_key camera
  Eigen::Isometry3d key_to_previous_ = Eigen::Isometry3d::Identity();  // key points into the previous frame
  Eigen::Isometry3d camera_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_delta_ = Eigen::Isometry3d::Identity();  // the previous step's motion
  bool has_velocity_ = false;
  std::unique_ptr<SlidingWindow> window_;  // the window estimator's, else null
  Matrix6d covariance_ = Matrix6d::Zero();
  FrameReport report_;
};

}  // namespace ravon::vo
