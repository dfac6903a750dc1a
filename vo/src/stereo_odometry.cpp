#include "vo/stereo_odometry.hpp"

#include <algorithm>
#include <cmath>

#include "vo/hal_transform.hpp"
#include "vo/parallel_chunks.hpp"
#include "vo/skew.hpp"
#include "vo/sliding_window.hpp"

namespace ravon::vo {
namespace {

double ms_since(std::chrono::steady_clock::time_point& mark) {
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - mark).count();
  mark = now;
  return ms;
}

double rotation_deg(const Eigen::Isometry3d& m) {
  return Eigen::AngleAxisd(m.linear()).angle() * 180.0 / 3.14159265358979323846;
}

}  // namespace

hal::Result<StereoOdometry> StereoOdometry::create(const hal::StereoCalibration& calibration,
                                                   const OdometryParams& params) {
  if (params.estimator == Estimator::kWindow &&
      (params.window.keyframes < 1 || params.window.keyframes > 30)) {
    return tl::unexpected(hal::Error{hal::ErrorCode::kConfig, "vo.window.keyframes must be 1 to 30, not " +
                                                                  std::to_string(params.window.keyframes)});
  }
  if (params.estimator == Estimator::kWindow &&
      (params.window.max_iterations < 1 || !(params.window.pixel_sigma_px > 0) ||
       !(params.window.huber_px > 0))) {
    return tl::unexpected(hal::Error{
        hal::ErrorCode::kConfig, "vo.window: max_iterations, pixel_sigma_px and huber_px must be positive"});
  }
  auto rectifier = Rectifier::create(calibration);
  if (!rectifier) return tl::unexpected(rectifier.error());
  return StereoOdometry(*rectifier, calibration, params);
}

StereoOdometry::StereoOdometry(const Rectifier& rectifier, const hal::StereoCalibration& calibration,
                               const OdometryParams& params)
    : params_(params),
      rectifier_(rectifier),
      detector_(params.detector, cv::Size(rectifier.geometry().width, rectifier.geometry().height)),
      tracker_(params.tracker),
      matcher_(params.stereo, params.tracker, rectifier.geometry()),
      ransac_(params.ransac, rectifier.geometry()),
      refiner_(params.refine, rectifier.geometry()),
      offset_(params.refine.offset_window_frames, params.refine.offset_prior_sigma_px) {
  fixed_extrinsics_ = to_isometry(calibration.body_from_left) * rectifier.left_raw_from_rectified();
  frame_extrinsics_ = world_extrinsics_ = pose_extrinsics_ = key_extrinsics_ = fixed_extrinsics_;
  if (params.estimator == Estimator::kWindow) {
    window_ = std::make_unique<SlidingWindow>(params.window, rectifier.geometry());
  }
  const std::size_t capacity =
      static_cast<std::size_t>(detector_.bucket_count() * params.detector.features_per_bucket) * 2;
  for (auto* v : {&key_points_, &seeds_, &current_points_, &match_points_}) v->reserve(capacity);
  for (auto* v : {&key_has_stereo_, &tracked_, &match_ok_, &inliers_, &current_has_stereo_})
    v->reserve(capacity);
  key_observations_.reserve(capacity);
  key_landmarks_.reserve(capacity);
  match_observations_.reserve(capacity);
  current_observations_.reserve(capacity);
  guesses_.reserve(capacity);
  prior_disparity_.reserve(capacity);
  match_feature_.reserve(capacity);
  correspondences_.reserve(capacity);
  verdicts_.reserve(capacity);
  report_.tracks.reserve(capacity);
}

StereoOdometry::StereoOdometry(StereoOdometry&&) noexcept = default;
StereoOdometry& StereoOdometry::operator=(StereoOdometry&&) noexcept = default;
StereoOdometry::~StereoOdometry() = default;

StepResult StereoOdometry::step(const hal::StereoFrame& frame, const MotionPrior* prior,
                                const Eigen::Isometry3d* head) {
  auto view = [](const hal::Image& image) {
    if (image.empty() || image.format() != hal::PixelFormat::kMono8) return cv::Mat();
    return cv::Mat(image.height(), image.width(), CV_8UC1, const_cast<std::uint8_t*>(image.data()),
                   image.stride());
  };
  const bool mono = frame.left.image.format() == hal::PixelFormat::kMono8 &&
                    frame.right.image.format() == hal::PixelFormat::kMono8;
  if (!mono && !frame.left.image.empty() && !frame.right.image.empty()) {
    report_.sequence = frame.sequence;
    return fail(FailureReason::kUnsupportedFormat, Clock::now());
  }
  return step(view(frame.left.image), view(frame.right.image), frame.sequence, prior, head);
}

cv::Mat StereoOdometry::sparse_rows(const cv::Mat& image) {
  // Every fourth row is plenty to tell a black or blinded frame, a change of exposure or a repeated frame
  // (a new exposure differs by its noise on every row).
  return cv::Mat(image.rows / 4, image.cols, image.type(), image.data, image.step[0] * 4);
}

double StereoOdometry::sparse_mean(const cv::Mat& image, double* stddev) {
  cv::Scalar mean, deviation;
  cv::meanStdDev(sparse_rows(image), mean, deviation);
  if (stddev != nullptr) *stddev = deviation[0];
  return mean[0];
}

StepResult StereoOdometry::fail(FailureReason reason, Clock::time_point start) {
  report_.ok = false;
  report_.failure = reason;
  report_.times.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  StepResult result;
  result.failure = reason;
  result.camera_pose = camera_pose_;
  result.vehicle_pose = vehicle_pose();
  return result;
}

Eigen::Isometry3d StereoOdometry::vehicle_pose() const {
  return world_extrinsics_ * camera_pose_ * pose_extrinsics_.inverse();
}

StepResult StereoOdometry::step(const cv::Mat& left_raw, const cv::Mat& right_raw, std::uint64_t sequence,
                                const MotionPrior* prior, const Eigen::Isometry3d* head) {
  const auto start = Clock::now();
  frame_extrinsics_ = head != nullptr ? rectified_extrinsics(*head) : fixed_extrinsics_;
  if (!has_world_) {
    world_extrinsics_ = pose_extrinsics_ = frame_extrinsics_;
    has_world_ = true;
  }
  auto mark = start;
  report_.sequence = sequence;
  report_.times = {};
  report_.tracks.clear();
  report_.new_keyframe = false;
  report_.failure = FailureReason::kNone;
  report_.gain_correction = 1.0;
  report_.prior_distrusted = false;
  report_.filter_overruled = false;
  report_.features = report_.tracked = report_.stereo_matched = report_.inliers = report_.hypotheses_scored =
      0;
  report_.reprojection_rms_px = 0;
  report_.disparity_offset_px = offset_.value();
  report_.window = {};

  if (left_raw.empty() || right_raw.empty()) return fail(FailureReason::kEmptyImage, start);
  if (left_raw.type() != CV_8UC1 || right_raw.type() != CV_8UC1) {
    return fail(FailureReason::kUnsupportedFormat, start);
  }
  const auto& geometry = rectifier_.geometry();
  if (left_raw.size() != right_raw.size() || left_raw.cols != geometry.width ||
      left_raw.rows != geometry.height) {
    return fail(FailureReason::kSizeMismatch, start);
  }
  double left_stddev = 0, right_stddev = 0;
  const double left_mean = sparse_mean(left_raw, &left_stddev);
  sparse_mean(right_raw, &right_stddev);
  if (left_stddev < params_.failure.min_image_stddev || right_stddev < params_.failure.min_image_stddev) {
    return fail(FailureReason::kBlankImage, start);
  }
  const cv::Mat left_rows = sparse_rows(left_raw);
  if (has_previous_ && cv::norm(left_rows, previous_rows_, cv::NORM_INF) == 0) {
    return fail(FailureReason::kIdenticalFrames, start);
  }
  left_rows.copyTo(previous_rows_);
  has_previous_ = true;

  rectifier_.rectify(left_raw, right_raw, left_, right_);
  // LK assumes constant brightness: after an exposure or gain change, scale both images back to the
  // keyframe's brightness (both cameras share the exposure, so stereo matching is unaffected).
  const double gain = has_keyframe_ && left_mean > 1 ? key_mean_ / left_mean : 1.0;
  report_.gain_correction = gain;
  if (std::abs(gain - 1.0) > params_.failure.gain_tolerance) {
    left_.convertTo(left_gain_, CV_8U, gain);
    right_.convertTo(right_gain_, CV_8U, gain);
    left_ = left_gain_;
    right_ = right_gain_;
  }
  report_.times.rectify_ms = ms_since(mark);
  parallel_chunks(2, [&](int k) {
    if (k == 0) {
      left_pyramid_.build(left_, params_.tracker);
    } else {
      right_pyramid_.build(right_, params_.tracker);
    }
  });
  report_.times.pyramid_ms = ms_since(mark);

  if (!has_keyframe_) {
    key_points_.clear();
    start_keyframe(0);
    restart_window();
    report_.times.detect_ms = ms_since(mark);
    report_.features = static_cast<int>(key_points_.size());
    report_.ok = true;
    report_.new_keyframe = true;
    const StepResult first = finish(Eigen::Isometry3d::Identity(), start);
    has_velocity_ = false;  // no motion seen yet
    return first;
  }

  report_.features = static_cast<int>(key_points_.size());
  seeds_.clear();
  prior_disparity_.clear();
  // Seed the search: with the caller's prior, else with the last motion (constant velocity), which
  // lets the tracker start on a shallower pyramid. If that loses most tracks, search unseeded.
  int track_levels = -1;
  if (prior != nullptr) {
    seed_from_prior(*prior);
  } else if (has_velocity_) {
    MotionPrior velocity;
    velocity.camera_delta = last_delta_;
    seed_from_prior(velocity);
    track_levels = params_.tracker.guided_levels;
  }
  tracker_.track(key_pyramid_, left_pyramid_, key_points_, seeds_, current_points_, tracked_, track_levels);
  if (track_levels >= 0 &&
      2 * std::count(tracked_.begin(), tracked_.end(), 1) < static_cast<long>(tracked_.size())) {
    seeds_.clear();
    prior_disparity_.clear();
    tracker_.track(key_pyramid_, left_pyramid_, key_points_, seeds_, current_points_, tracked_);
  }
  report_.times.track_ms = ms_since(mark);
  match_tracked();
  report_.times.stereo_ms = ms_since(mark);
  build_correspondences(prior);

  Eigen::Isometry3d key_to_current;
  bool estimated = estimate(key_to_current);
  if (filter_ != nullptr && prior != nullptr) {
    if (const auto motion = filter_->overrule(estimated ? &key_to_current : nullptr)) {
      key_to_current = *motion;
      estimated = true;
      report_.filter_overruled = true;
    }
  }
  mark = Clock::now();
  if (!estimated) {
    has_velocity_ = false;
    const FailureReason reason =
        correspondences_.size() < static_cast<std::size_t>(params_.failure.min_inliers)
            ? FailureReason::kTooFewFeatures
            : FailureReason::kTooFewInliers;
    // Start over from this frame; the pose is held where it was.
    key_pose_ = camera_pose_;
    key_to_previous_.setIdentity();
    key_points_.clear();
    start_keyframe(0);
    restart_window();
    report_.times.detect_ms = ms_since(mark);
    return fail(reason, start);
  }
  report_.ok = true;
  if (window_) {
    refine_in_window(key_to_current, prior);
    mark = Clock::now();
  }
  if (!keep_keyframe(key_to_current)) {
    if (window_) window_->end_frame(true);
    keep_inlier_tracks();
    key_pose_ = key_pose_ * key_to_current.inverse();
    start_keyframe(key_points_.size());
    report_.times.detect_ms = ms_since(mark);
    report_.new_keyframe = true;
    // The window may have moved the keyframe under the previous pose: the delta is from the pose reported.
    const Eigen::Isometry3d delta =
        window_ ? key_pose_.inverse() * camera_pose_ : key_to_current * key_to_previous_.inverse();
    key_to_previous_.setIdentity();
    camera_pose_ = key_pose_;
    report_.times.total_ms = ms_since(mark) + std::chrono::duration<double, std::milli>(mark - start).count();
    StepResult result;
    result.ok = true;
    pose_extrinsics_ = frame_extrinsics_;
    result.camera_pose = camera_pose_;
    result.vehicle_pose = vehicle_pose();
    result.camera_delta = delta;
    add_covariance(result);
    last_delta_ = delta;
    has_velocity_ = true;
    return result;
  }
  if (window_) window_->end_frame(false);
  return finish(key_to_current, start);
}

void StereoOdometry::restart_window() {
  if (window_) window_->reset(key_pose_, covariance_, key_extrinsics_);
}

void StereoOdometry::refine_in_window(Eigen::Isometry3d& key_to_current, const MotionPrior* prior) {
  // The window takes the estimate's inliers; where the filter replaced vision's pose, the tracks consistent
  // with the motion that replaced it (held out of the window, the frame did worse: track20 at 40 %, seeds
  // 1-3, 0.39/0.79/1.40 % drift against 0.42/0.73/1.86 %).
  if (report_.filter_overruled) ransac_.classify(correspondences_, key_to_current, offset_.value(), inliers_);
  const bool wheels = prior != nullptr && !report_.prior_distrusted;
  window_->begin_frame(key_pose_ * key_to_current.inverse(), wheels ? prior : nullptr, frame_extrinsics_);
  for (std::size_t k = 0; k < correspondences_.size(); ++k) {
    if (!inliers_[k]) continue;
    const Correspondence& c = correspondences_[k];
    window_->observe(key_landmarks_[c.track], c.previous, c.current);
  }
  const WindowSolution solution = window_->solve(offset_.value(), report_.window);
  key_pose_ = solution.keyframe;
  key_to_current = solution.current.inverse() * key_pose_;
  covariance_ = solution.covariance;
}

void StereoOdometry::add_covariance(StepResult& result) const {
  if (!window_) return;
  result.camera_covariance = covariance_;
  // vehicle_pose = W * camera_pose * P^-1 (W: the first frame's extrinsics, P: this pose's): a perturbation
  // (dt, dphi) of camera_pose moves it by (R_W dt - R_W [R_c t]x dphi, R_W dphi), t the translation of P^-1.
  const Eigen::Matrix3d& r = world_extrinsics_.linear();
  const Eigen::Vector3d lever = camera_pose_.linear() * pose_extrinsics_.inverse().translation();
  Matrix6d j = Matrix6d::Zero();
  j.topLeftCorner<3, 3>() = r;
  j.topRightCorner<3, 3>() = -r * skew(lever);
  j.bottomRightCorner<3, 3>() = r;
  result.vehicle_covariance = j * covariance_ * j.transpose();
}

StepResult StereoOdometry::finish(const Eigen::Isometry3d& key_to_current, Clock::time_point start) {
  StepResult result;
  result.ok = true;
  const Eigen::Isometry3d pose = key_pose_ * key_to_current.inverse();
  result.camera_delta = window_ ? pose.inverse() * camera_pose_ : key_to_current * key_to_previous_.inverse();
  last_delta_ = result.camera_delta;
  has_velocity_ = true;
  key_to_previous_ = key_to_current;
  camera_pose_ = pose;
  pose_extrinsics_ = frame_extrinsics_;
  result.camera_pose = camera_pose_;
  result.vehicle_pose = vehicle_pose();
  add_covariance(result);
  report_.times.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return result;
}

void StereoOdometry::seed_from_prior(const MotionPrior& prior) {
  const auto& geometry = rectifier_.geometry();
  const Eigen::Isometry3d key_to_current = prior.camera_delta * key_to_previous_;
  seeds_.assign(key_points_.begin(), key_points_.end());
  prior_disparity_.assign(key_points_.size(), -1.0f);
  for (std::size_t i = 0; i < key_points_.size(); ++i) {
    if (!key_has_stereo_[i]) continue;
    const Eigen::Vector3d q = key_to_current * geometry.triangulate(key_observations_[i], offset_.value());
    if (q.z() <= 0) continue;
    const StereoObservation p = geometry.project(q, offset_.value());
    if (p.u_left >= 0 && p.v >= 0 && p.u_left < geometry.width && p.v < geometry.height) {
      seeds_[i] = cv::Point2f(static_cast<float>(p.u_left), static_cast<float>(p.v));
      prior_disparity_[i] = static_cast<float>(p.u_left - p.u_right);
    }
  }
}

void StereoOdometry::match_tracked() {
  match_points_.clear();
  guesses_.clear();
  match_feature_.clear();
  for (std::size_t i = 0; i < key_points_.size(); ++i) {
    if (!tracked_[i]) continue;
    match_points_.push_back(current_points_[i]);
    const StereoObservation& key = key_observations_[i];
    const bool predicted = !prior_disparity_.empty() && prior_disparity_[i] > 0;
    guesses_.push_back(predicted            ? prior_disparity_[i]
                       : key_has_stereo_[i] ? static_cast<float>(key.u_left - key.u_right)
                                            : -1.0f);
    match_feature_.push_back(static_cast<std::uint32_t>(i));
  }
  matcher_.match(left_pyramid_, right_pyramid_, match_points_, guesses_, offset_.value(), match_observations_,
                 match_ok_);
  current_has_stereo_.assign(key_points_.size(), 0);
  current_observations_.resize(key_points_.size());
  for (std::size_t k = 0; k < match_feature_.size(); ++k) {
    current_has_stereo_[match_feature_[k]] = match_ok_[k];
    current_observations_[match_feature_[k]] = match_observations_[k];
  }
}

void StereoOdometry::build_correspondences(const MotionPrior* prior) {
  const auto& geometry = rectifier_.geometry();
  const double offset = offset_.value();
  correspondences_.clear();
  for (std::size_t i = 0; i < key_points_.size(); ++i) {
    TrackReport track{key_points_[i], current_points_[i], TrackStatus::kLost, TrackClass::kUnclassified};
    if (tracked_[i]) {
      ++report_.tracked;
      track.status = TrackStatus::kNoStereo;
      if (key_has_stereo_[i] && current_has_stereo_[i]) {
        Correspondence c;
        c.previous = key_observations_[i];
        c.current = current_observations_[i];
        c.previous_point = geometry.triangulate(c.previous, offset);
        c.current_point = geometry.triangulate(c.current, offset);
        const double s1 = matcher_.depth_sigma(c.previous_point.z()),
                     s2 = matcher_.depth_sigma(c.current_point.z());
        c.weight = 1.0 / (s1 * s1 + s2 * s2);
        c.track = static_cast<std::uint32_t>(i);
        correspondences_.push_back(c);
        track.status = TrackStatus::kOutlier;
      }
    }
    report_.tracks.push_back(track);
  }
  report_.stereo_matched = static_cast<int>(correspondences_.size());
  if (filter_ == nullptr || prior == nullptr) return;
  verdicts_.assign(correspondences_.size(), TrackClass::kUnclassified);
  // The tracks start at the keyframe, the prior at the previous frame: gate with key -> current.
  MotionPrior key_prior = *prior;
  key_prior.camera_delta = prior->camera_delta * key_to_previous_;
  filter_->classify(correspondences_, key_prior, geometry, verdicts_);
  report_.prior_distrusted = !filter_->prior_trusted();
  std::size_t kept = 0;
  for (std::size_t k = 0; k < correspondences_.size(); ++k) {
    TrackReport& track = report_.tracks[correspondences_[k].track];
    track.classification = verdicts_[k];
    if (verdicts_[k] == TrackClass::kWrongFlow) {
      track.status = TrackStatus::kFiltered;
    } else {
      correspondences_[kept++] = correspondences_[k];
    }
  }
  correspondences_.resize(kept);
}

void StereoOdometry::retriangulate() {
  const auto& geometry = rectifier_.geometry();
  for (Correspondence& c : correspondences_) {
    c.previous_point = geometry.triangulate(c.previous, offset_.value());
    c.current_point = geometry.triangulate(c.current, offset_.value());
  }
}

bool StereoOdometry::estimate(Eigen::Isometry3d& key_to_current) {
  auto mark = Clock::now();
  if (correspondences_.size() < static_cast<std::size_t>(std::max(3, params_.failure.min_inliers)))
    return false;
  const RansacResult ransac = ransac_.estimate(correspondences_, offset_.value());
  report_.hypotheses_scored = ransac.hypotheses_scored;
  if (!ransac.found) return false;
  int inliers = ransac_.classify(correspondences_, ransac.motion, offset_.value(), inliers_);
  report_.times.ransac_ms = ms_since(mark);
  if (inliers < params_.failure.min_inliers) return false;

  Eigen::Isometry3d motion = ransac.motion;
  if (params_.refine.estimate_disparity_offset) {
    const RefineResult with_offset =
        refiner_.refine(correspondences_, inliers_, motion, offset_.value(), true);
    if (with_offset.ok) {
      offset_.add(with_offset.disparity_offset, with_offset.offset_information);
      retriangulate();
    }
  }
  RefineResult refined;
  for (int pass = 0; pass < 2; ++pass) {
    refined = refiner_.refine(correspondences_, inliers_, motion, offset_.value(), false);
    if (!refined.ok) return false;
    motion = refined.motion;
    inliers = ransac_.classify(correspondences_, motion, offset_.value(), inliers_);
    if (inliers < params_.failure.min_inliers) return false;
  }
  report_.times.refine_ms = ms_since(mark);
  if (!motion.matrix().allFinite()) return false;
  report_.inliers = inliers;
  report_.reprojection_rms_px = refined.rms_px;
  report_.disparity_offset_px = offset_.value();
  for (std::size_t k = 0; k < correspondences_.size(); ++k) {
    if (inliers_[k]) report_.tracks[correspondences_[k].track].status = TrackStatus::kInlier;
  }
  key_to_current = motion;
  return true;
}

bool StereoOdometry::keep_keyframe(const Eigen::Isometry3d& key_to_current) const {
  const auto& k = params_.keyframe;
  const bool small =
      key_to_current.translation().norm() < k.min_translation_baselines * geometry().baseline &&
      rotation_deg(key_to_current) < k.min_rotation_deg;
  const bool enough = static_cast<double>(report_.inliers) >= k.min_tracked_fraction * report_.features;
  return small && enough;
}

void StereoOdometry::keep_inlier_tracks() {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < key_points_.size(); ++i) {
    if (report_.tracks[i].status != TrackStatus::kInlier) continue;
    key_points_[kept] = current_points_[i];
    key_observations_[kept] = current_observations_[i];
    key_landmarks_[kept] = key_landmarks_[i];
    key_has_stereo_[kept] = 1;
    ++kept;
  }
  key_points_.resize(kept);
  key_observations_.resize(kept);
  key_has_stereo_.resize(kept);
  key_landmarks_.resize(kept);
}

void StereoOdometry::start_keyframe(std::size_t kept) {
  key_points_.resize(kept);
  detector_.refill(left_pyramid_, key_points_);
  // Match only the new corners; the kept ones carry their current stereo observation.
  match_points_.assign(key_points_.begin() + static_cast<std::ptrdiff_t>(kept), key_points_.end());
  guesses_.clear();
  matcher_.match(left_pyramid_, right_pyramid_, match_points_, guesses_, offset_.value(), match_observations_,
                 match_ok_);
  key_observations_.resize(key_points_.size());
  key_has_stereo_.resize(key_points_.size());
  key_landmarks_.resize(kept);
  while (key_landmarks_.size() < key_points_.size()) key_landmarks_.push_back(next_landmark_++);
  for (std::size_t k = 0; k < match_points_.size(); ++k) {
    key_observations_[kept + k] = match_observations_[k];
    key_has_stereo_[kept + k] = match_ok_[k];
  }
  key_pyramid_.swap(left_pyramid_);
  key_mean_ = sparse_mean(left_, nullptr);
  key_extrinsics_ = frame_extrinsics_;
  has_keyframe_ = true;
}

}  // namespace ravon::vo
