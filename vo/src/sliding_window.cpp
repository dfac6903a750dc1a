#include "vo/sliding_window.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/core/utility.hpp>

#include "vo/skew.hpp"

namespace ravon::vo {
namespace {

// The adjoint of a rigid transform for (translation, rotation) perturbations.
Matrix6d adjoint(const Eigen::Isometry3d& m) {
  Matrix6d a = Matrix6d::Zero();
  a.topLeftCorner<3, 3>() = m.linear();
  a.topRightCorner<3, 3>() = skew(m.translation()) * m.linear();
  a.bottomRightCorner<3, 3>() = m.linear();
  return a;
}

// How a (dt, dphi) perturbation of the fixed pose at `fixed` moves a pose at `at` rigidly attached to it.
Matrix6d carried_by_fixed(const Eigen::Vector3d& fixed, const Eigen::Vector3d& at) {
  Matrix6d j = Matrix6d::Identity();
  j.topRightCorner<3, 3>() = -skew(at - fixed);
  return j;
}

Eigen::Vector3d translation_of(const WindowPose& pose) {
  return {pose[0], pose[1], pose[2]};
}

}  // namespace

SlidingWindow::SlidingWindow(const WindowParams& params, const StereoGeometry& geometry)
    : params_(params),
      geometry_(geometry),
      huber_(params.huber_px / params.pixel_sigma_px),
      frames_(static_cast<std::size_t>(std::max(1, params.keyframes) + 1)) {
  for (Frame& f : frames_) f.observations.reserve(1024);
  landmarks_.reserve(4096);
}

void SlidingWindow::reset(const Eigen::Isometry3d& pose, const Matrix6d& covariance,
                          const Eigen::Isometry3d& vehicle_from_camera) {
  landmarks_.clear();
  count_ = 1;
  Frame& f = frames_[0];
  f.id = next_frame_id_++;
  f.pose = to_window_pose(pose);
  f.vehicle_from_camera = vehicle_from_camera;
  f.covariance = covariance;
  f.wheels = {};
  f.observations.clear();
  carrying_ = false;
  carried_ = {};
}

SlidingWindow::Frame* SlidingWindow::frame_by_id(std::uint64_t id) {
  for (int k = 0; k < count_; ++k) {
    if (frames_[static_cast<std::size_t>(k)].id == id) return &frames_[static_cast<std::size_t>(k)];
  }
  return nullptr;
}

SlidingWindow::Wheels SlidingWindow::wheels_of(const MotionPrior& prior) const {
  Wheels w;
  w.present = true;
  w.delta = prior.vehicle_delta;
  w.covariance = prior.vehicle_covariance;
  if (prior.age_s > params_.full_weight_age_s)
    w.weight = std::pow(params_.full_weight_age_s / prior.age_s, 2);
  return w;
}

void SlidingWindow::begin_frame(const Eigen::Isometry3d& pose, const MotionPrior* wheels,
                                const Eigen::Isometry3d& vehicle_from_camera) {
  Frame& f = frames_[static_cast<std::size_t>(count_++)];
  f.id = next_frame_id_++;
  f.pose = to_window_pose(pose);
  f.vehicle_from_camera = vehicle_from_camera;
  f.observations.clear();
  f.wheels = {};
  f.covariance = frames_[static_cast<std::size_t>(count_ - 2)].covariance;
  const bool usable = params_.wheel_factor && wheels != nullptr && wheels->has_wheels;
  if (usable) f.wheels = wheels_of(*wheels);
  if (carrying_) {
    // The odometry from the last kept frame to the one that left, then on to this one: both or neither.
    if (carried_.present && f.wheels.present) {
      Wheels composed;
      composed.present = true;
      composed.delta = carried_.delta * f.wheels.delta;
      const Matrix6d a = adjoint(f.wheels.delta.inverse());
      composed.covariance = a * carried_.covariance * a.transpose() + f.wheels.covariance;
      composed.weight = std::min(carried_.weight, f.wheels.weight);
      f.wheels = composed;
    } else {
      f.wheels = {};
    }
    carrying_ = false;
    carried_ = {};
  }
}

void SlidingWindow::observe(std::uint32_t landmark, const StereoObservation& at_keyframe,
                            const StereoObservation& now) {
  if (count_ < 2) return;
  if (!landmarks_.contains(landmark)) {
    const WindowCamera camera = WindowCamera::from(geometry_, 0, params_.pixel_sigma_px);
    const Eigen::Vector3d point = anchored_landmark(camera, at_keyframe);
    if (!(point.z() > 0)) return;
    Landmark l;
    l.anchor = frames_[static_cast<std::size_t>(count_ - 2)].id;
    l.point = {point.x(), point.y(), point.z()};
    l.anchor_seen = at_keyframe;
    landmarks_.emplace(landmark, l);
  }
  current().observations.push_back({landmark, now});
}

void SlidingWindow::add_stereo_factors(ceres::Problem& problem, const WindowCamera& camera) {
  std::size_t needed = 0;
  for (int k = 0; k < count_; ++k) needed += frames_[static_cast<std::size_t>(k)].observations.size();
  while (reprojection_.size() < needed) reprojection_.emplace_back();
  std::size_t used = 0;
  const double max_error2 = std::pow(params_.max_initial_error_px * camera.inverse_sigma, 2);
  for (int k = 0; k < count_; ++k) {
    Frame& f = frames_[static_cast<std::size_t>(k)];
    for (const Observation& o : f.observations) {
      auto it = landmarks_.find(o.landmark);
      if (it == landmarks_.end() || it->second.anchor == f.id) continue;
      Landmark& l = it->second;
      Frame* anchor = frame_by_id(l.anchor);
      if (anchor == nullptr) continue;
      StereoReprojectionFactor& factor = reprojection_[used];
      factor.set(camera, o.seen);
      double residuals[3];
      const double* parameters[3] = {anchor->pose.data(), f.pose.data(), l.point.data()};
      if (!factor.Evaluate(parameters, residuals, nullptr)) continue;
      if (residuals[0] * residuals[0] + residuals[1] * residuals[1] + residuals[2] * residuals[2] >
          max_error2)
        continue;
      ++used;
      if (l.solve != solves_) {
        l.solve = solves_;
        l.index = static_cast<int>(in_problem_.size());
        in_problem_.push_back(&l);
      }
      problem.AddResidualBlock(&factor, &huber_, anchor->pose.data(), f.pose.data(), l.point.data());
      Block b;
      b.cost = &factor;
      b.parameters = {anchor->pose.data(), f.pose.data(), l.point.data()};
      b.kind = BlockKind::kReprojection;
      b.landmark = l.index;
      b.first = static_cast<int>(anchor - frames_.data());
      b.second = k;
      blocks_.push_back(b);
    }
  }
  while (anchor_.size() < in_problem_.size()) anchor_.emplace_back();
  for (std::size_t i = 0; i < in_problem_.size(); ++i) {
    Landmark& l = *in_problem_[i];
    anchor_[i].set(camera, l.anchor_seen);
    problem.AddResidualBlock(&anchor_[i], &huber_, l.point.data());
    Block b;
    b.cost = &anchor_[i];
    b.parameters = {l.point.data(), nullptr, nullptr};
    b.kind = BlockKind::kAnchor;
    b.landmark = l.index;
    blocks_.push_back(b);
  }
}

void SlidingWindow::add_wheel_factors(ceres::Problem& problem, WindowReport& report) {
  while (wheel_.size() < frames_.size()) wheel_.emplace_back();
  for (int k = 1; k < count_; ++k) {
    Frame& f = frames_[static_cast<std::size_t>(k)];
    if (!f.wheels.present) continue;
    WheelOdometryFactor& factor = wheel_[static_cast<std::size_t>(k)];
    factor.set(frames_[static_cast<std::size_t>(k - 1)].vehicle_from_camera, f.vehicle_from_camera,
               f.wheels.delta, f.wheels.covariance, f.wheels.weight);
    Block b;
    problem.AddResidualBlock(&factor, nullptr, frames_[static_cast<std::size_t>(k - 1)].pose.data(),
                             f.pose.data());
    b.cost = &factor;
    b.parameters = {frames_[static_cast<std::size_t>(k - 1)].pose.data(), f.pose.data(), nullptr};
    b.kind = BlockKind::kWheel;
    b.first = k - 1;
    b.second = k;
    blocks_.push_back(b);
    ++report.wheel_factors;
  }
  const Frame& now = frames_[static_cast<std::size_t>(count_ - 1)];
  report.wheel_factor = now.wheels.present;
  report.wheel_weight = now.wheels.present ? now.wheels.weight : 0.0;
}

WindowSolution SlidingWindow::solve(double disparity_offset, WindowReport& report) {
  const auto start = std::chrono::steady_clock::now();
  report = {};
  ++solves_;
  in_problem_.clear();
  blocks_.clear();
  WindowSolution solution;
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(options);
  for (int k = 0; k < count_; ++k) {
    problem.AddParameterBlock(frames_[static_cast<std::size_t>(k)].pose.data(), 7, &manifold_);
  }
  problem.SetParameterBlockConstant(frames_[0].pose.data());
  const WindowCamera camera = WindowCamera::from(geometry_, disparity_offset, params_.pixel_sigma_px);
  add_stereo_factors(problem, camera);
  report.observations = static_cast<int>(blocks_.size() - in_problem_.size());  // less the anchors
  add_wheel_factors(problem, report);
  report.landmarks = static_cast<int>(in_problem_.size());
  report.frames = count_;

  const bool current_constrained =
      report.wheel_factor || std::any_of(blocks_.begin(), blocks_.end(), [&](const Block& b) {
        return b.kind == BlockKind::kReprojection && (b.first == count_ - 1 || b.second == count_ - 1);
      });
  if (count_ >= 2 && current_constrained) {
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_SCHUR;
    solver.max_num_iterations = params_.max_iterations;
    solver.num_threads = std::max(1, cv::getNumThreads());
    solver.logging_type = ceres::SILENT;
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    for (Landmark* l : in_problem_) ordering->AddElementToGroup(l->point.data(), 0);
    for (int k = 0; k < count_; ++k)
      ordering->AddElementToGroup(frames_[static_cast<std::size_t>(k)].pose.data(), 1);
    solver.linear_solver_ordering = ordering;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    report.active = summary.IsSolutionUsable();
    report.iterations = static_cast<int>(summary.iterations.size()) - 1;
    update_covariances();
  }
  solution.current = to_isometry(frames_[static_cast<std::size_t>(count_ - 1)].pose);
  solution.keyframe = to_isometry(frames_[static_cast<std::size_t>(std::max(0, count_ - 2))].pose);
  solution.covariance = frames_[static_cast<std::size_t>(count_ - 1)].covariance;
  report.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

void SlidingWindow::update_covariances() {
  const int poses = count_ - 1;  // the fixed oldest is not a variable
  const int n = 6 * poses;
  const std::size_t landmarks = in_problem_.size();
  schur_.setZero(n, n);
  landmark_information_.assign(landmarks, Eigen::Matrix3d::Zero());
  landmark_poses_.assign(landmarks * static_cast<std::size_t>(poses), Eigen::Matrix<double, 3, 6>::Zero());
  touched_.assign(landmarks, 0);
  const double huber2 = std::pow(params_.huber_px / params_.pixel_sigma_px, 2);

  double residuals[6];
  Eigen::Matrix<double, 6, 7, Eigen::RowMajor> first_ambient, second_ambient;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> landmark_jacobian;
  for (const Block& b : blocks_) {
    double* jacobians[3] = {nullptr, nullptr, nullptr};
    if (b.kind == BlockKind::kAnchor) {
      jacobians[0] = landmark_jacobian.data();
    } else {
      jacobians[0] = first_ambient.data();
      jacobians[1] = second_ambient.data();
      jacobians[2] = landmark_jacobian.data();
    }
    if (!b.cost->Evaluate(b.parameters.data(), residuals, jacobians)) continue;
    const int rows = b.kind == BlockKind::kWheel ? 6 : 3;
    // The Huber loss's weight at the solution, as iteratively reweighted least squares applies it.
    double weight = 1;
    if (b.kind != BlockKind::kWheel) {
      const double s =
          residuals[0] * residuals[0] + residuals[1] * residuals[1] + residuals[2] * residuals[2];
      if (s > huber2) weight = std::sqrt(huber2 / s);
    }
    const auto l = static_cast<std::size_t>(b.landmark);
    if (b.kind == BlockKind::kAnchor) {
      landmark_information_[l] += weight * landmark_jacobian.transpose() * landmark_jacobian;
      continue;
    }
    // 3 rows laid out with a stride of 7 in the 6x7 buffers: the top rows are the Jacobian.
    using Tangent = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>;
    const auto tangent = [&](const Eigen::Matrix<double, 6, 7, Eigen::RowMajor>& ambient) -> Tangent {
      return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>>(ambient.data(), rows,
                                                                                         7)
          .leftCols<6>();
    };
    const int a = b.first - 1, c = b.second - 1;  // -1: the fixed pose
    const Tangent first = tangent(first_ambient), second = tangent(second_ambient);
    if (a >= 0) schur_.block<6, 6>(6 * a, 6 * a) += weight * first.transpose() * first;
    if (c >= 0) schur_.block<6, 6>(6 * c, 6 * c) += weight * second.transpose() * second;
    if (a >= 0 && c >= 0) {
      schur_.block<6, 6>(6 * a, 6 * c) += weight * first.transpose() * second;
      schur_.block<6, 6>(6 * c, 6 * a) += weight * second.transpose() * first;
    }
    if (b.kind == BlockKind::kWheel) continue;
    landmark_information_[l] += weight * landmark_jacobian.transpose() * landmark_jacobian;
    const std::size_t row = l * static_cast<std::size_t>(poses);
    if (a >= 0) {
      landmark_poses_[row + static_cast<std::size_t>(a)] += weight * landmark_jacobian.transpose() * first;
      touched_[l] |= 1u << a;
    }
    if (c >= 0) {
      landmark_poses_[row + static_cast<std::size_t>(c)] += weight * landmark_jacobian.transpose() * second;
      touched_[l] |= 1u << c;
    }
  }
  for (std::size_t l = 0; l < landmarks; ++l) {
    const Eigen::LLT<Eigen::Matrix3d> llt(landmark_information_[l]);
    if (llt.info() != Eigen::Success) continue;
    const std::size_t row = l * static_cast<std::size_t>(poses);
    for (int a = 0; a < poses; ++a) {
      if (!(touched_[l] >> a & 1u)) continue;
      const Eigen::Matrix<double, 3, 6> solved =
          llt.solve(landmark_poses_[row + static_cast<std::size_t>(a)]);
      for (int c = 0; c < poses; ++c) {
        if (!(touched_[l] >> c & 1u)) continue;
        schur_.block<6, 6>(6 * c, 6 * a) -=
            landmark_poses_[row + static_cast<std::size_t>(c)].transpose() * solved;
      }
    }
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(schur_);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return;
  const Eigen::MatrixXd covariance = ldlt.solve(Eigen::MatrixXd::Identity(n, n));
  if (!covariance.allFinite()) return;
  const Frame& fixed = frames_[0];
  for (int k = 1; k < count_; ++k) {
    Frame& f = frames_[static_cast<std::size_t>(k)];
    const Matrix6d j = carried_by_fixed(translation_of(fixed.pose), translation_of(f.pose));
    f.covariance = j * fixed.covariance * j.transpose() + covariance.block<6, 6>(6 * (k - 1), 6 * (k - 1));
  }
}

void SlidingWindow::end_frame(bool keyframe) {
  if (!keyframe) {
    carrying_ = true;
    carried_ = current().wheels;
    --count_;
    return;
  }
  if (count_ > params_.keyframes) drop_oldest();
}

void SlidingWindow::drop_oldest() {
  const std::uint64_t leaving = frames_[0].id;
  const Eigen::Isometry3d world_from_leaving = to_isometry(frames_[0].pose);
  for (int k = 1; k < count_; ++k) {
    Frame& f = frames_[static_cast<std::size_t>(k)];
    const Eigen::Isometry3d frame_from_world = to_isometry(f.pose).inverse();
    for (const Observation& o : f.observations) {
      auto it = landmarks_.find(o.landmark);
      if (it == landmarks_.end() || it->second.anchor != leaving) continue;
      Landmark& l = it->second;
      const Eigen::Vector3d in_anchor = Eigen::Vector3d(l.point[0], l.point[1], 1.0) / l.point[2];
      const Eigen::Vector3d p = frame_from_world * (world_from_leaving * in_anchor);
      if (!(p.z() > 0)) {
        landmarks_.erase(it);
        continue;
      }
      l.anchor = f.id;
      l.point = {p.x() / p.z(), p.y() / p.z(), 1.0 / p.z()};
      l.anchor_seen = o.seen;
    }
  }
  std::erase_if(landmarks_, [&](const auto& entry) { return entry.second.anchor == leaving; });
  std::rotate(frames_.begin(), frames_.begin() + 1, frames_.begin() + count_);
  --count_;
  frames_[0].wheels = {};
}

}  // namespace ravon::vo
