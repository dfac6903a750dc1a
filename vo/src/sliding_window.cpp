#include "vo/sliding_window.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/core/utility.hpp>

namespace ravon::vo {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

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

SlidingWindow::SlidingWindow(const WindowParams& params, const StereoGeometry& geometry,
                             const Eigen::Isometry3d& vehicle_from_camera)
    : params_(params),
      geometry_(geometry),
      vehicle_from_camera_(vehicle_from_camera),
      huber_(params.huber_px / params.pixel_sigma_px),
      frames_(static_cast<std::size_t>(std::max(1, params.keyframes) + 1)) {
  for (Frame& f : frames_) f.observations.reserve(1024);
  landmarks_.reserve(4096);
}

void SlidingWindow::reset(const Eigen::Isometry3d& pose, const Matrix6d& covariance) {
  landmarks_.clear();
  count_ = 1;
  Frame& f = frames_[0];
  f.id = next_frame_id_++;
  f.pose = to_window_pose(pose);
  f.covariance = covariance;
  f.wheels.reset();
  f.observations.clear();
  carrying_ = false;
  carried_.reset();
}

SlidingWindow::Frame* SlidingWindow::frame_by_id(std::uint64_t id) {
  for (int k = 0; k < count_; ++k) {
    if (frames_[static_cast<std::size_t>(k)].id == id) return &frames_[static_cast<std::size_t>(k)];
  }
  return nullptr;
}

SlidingWindow::Wheels SlidingWindow::wheels_of(const MotionPrior& prior) const {
  Wheels w;
  w.delta = prior.vehicle_delta;
  w.covariance = prior.vehicle_covariance;
  if (prior.age_s > params_.full_weight_age_s)
    w.weight = std::pow(params_.full_weight_age_s / prior.age_s, 2);
  return w;
}

void SlidingWindow::begin_frame(const Eigen::Isometry3d& pose, const MotionPrior* wheels) {
  Frame& f = frames_[static_cast<std::size_t>(count_++)];
  f.id = next_frame_id_++;
  f.pose = to_window_pose(pose);
  f.observations.clear();
  f.wheels.reset();
  f.covariance = frames_[static_cast<std::size_t>(count_ - 2)].covariance;
  const bool usable = params_.wheel_factor && wheels != nullptr && wheels->has_wheels;
  if (usable) f.wheels = wheels_of(*wheels);
  if (carrying_) {
    // The odometry from the last kept frame to the one that left, then on to this one: both or neither.
    if (carried_ && f.wheels) {
      Wheels composed;
      composed.delta = carried_->delta * f.wheels->delta;
      const Matrix6d a = adjoint(f.wheels->delta.inverse());
      composed.covariance = a * carried_->covariance * a.transpose() + f.wheels->covariance;
      composed.weight = std::min(carried_->weight, f.wheels->weight);
      f.wheels = composed;
    } else {
      f.wheels.reset();
    }
    carrying_ = false;
    carried_.reset();
  }
}

void SlidingWindow::observe(std::uint32_t landmark, const StereoObservation& at_keyframe,
                            const StereoObservation& now) {
  auto it = landmarks_.find(landmark);
  if (it == landmarks_.end()) {
    const double disparity = at_keyframe.u_left - at_keyframe.u_right + geometry_.disparity_shift;
    if (!(disparity > 0) || count_ < 2) return;
    Landmark l;
    const Frame& keyframe = frames_[static_cast<std::size_t>(count_ - 2)];
    l.anchor = keyframe.id;
    l.bearing = {(at_keyframe.u_left - geometry_.cx) / geometry_.fx,
                 (at_keyframe.v - geometry_.cy) / geometry_.fy};
    l.anchor_seen = at_keyframe;
    l.inverse_depth = disparity / geometry_.focal_baseline();
    it = landmarks_.emplace(landmark, l).first;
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
      factor.set(camera, l.bearing, o.seen);
      double residuals[3];
      const double* parameters[3] = {anchor->pose.data(), f.pose.data(), &l.inverse_depth};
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
      Block b;
      b.id = problem.AddResidualBlock(&factor, &huber_, anchor->pose.data(), f.pose.data(), &l.inverse_depth);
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
    Block b;
    b.id = problem.AddResidualBlock(&anchor_[i], &huber_, &l.inverse_depth);
    b.kind = BlockKind::kAnchor;
    b.landmark = l.index;
    blocks_.push_back(b);
  }
}

void SlidingWindow::add_wheel_factors(ceres::Problem& problem, WindowReport& report) {
  while (wheel_.size() < frames_.size()) wheel_.emplace_back();
  for (int k = 1; k < count_; ++k) {
    Frame& f = frames_[static_cast<std::size_t>(k)];
    if (!f.wheels) continue;
    WheelOdometryFactor& factor = wheel_[static_cast<std::size_t>(k)];
    factor.set(vehicle_from_camera_, f.wheels->delta, f.wheels->covariance, f.wheels->weight);
    Block b;
    b.id = problem.AddResidualBlock(&factor, nullptr, frames_[static_cast<std::size_t>(k - 1)].pose.data(),
                                    f.pose.data());
    b.kind = BlockKind::kWheel;
    b.first = k - 1;
    b.second = k;
    blocks_.push_back(b);
    ++report.wheel_factors;
  }
  const Frame& now = frames_[static_cast<std::size_t>(count_ - 1)];
  report.wheel_factor = now.wheels.has_value();
  report.wheel_weight = now.wheels ? now.wheels->weight : 0.0;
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
    for (Landmark* l : in_problem_) ordering->AddElementToGroup(&l->inverse_depth, 0);
    for (int k = 0; k < count_; ++k)
      ordering->AddElementToGroup(frames_[static_cast<std::size_t>(k)].pose.data(), 1);
    solver.linear_solver_ordering = ordering;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    report.active = summary.IsSolutionUsable();
    report.iterations = static_cast<int>(summary.iterations.size()) - 1;
    update_covariances(problem);
  }
  solution.current = to_isometry(frames_[static_cast<std::size_t>(count_ - 1)].pose);
  solution.keyframe = to_isometry(frames_[static_cast<std::size_t>(std::max(0, count_ - 2))].pose);
  solution.covariance = frames_[static_cast<std::size_t>(count_ - 1)].covariance;
  report.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

void SlidingWindow::update_covariances(ceres::Problem& problem) {
  const int poses = count_ - 1;  // the fixed oldest is not a variable
  const int n = 6 * poses;
  schur_.setZero(n, n);
  landmark_information_.assign(in_problem_.size(), 0.0);
  landmark_poses_.setZero(static_cast<Eigen::Index>(in_problem_.size()), n);
  touched_.assign(in_problem_.size(), 0);

  double residuals[6];
  double jacobian_first[6 * 7], jacobian_second[6 * 7], jacobian_depth[3];
  for (const Block& b : blocks_) {
    // Ceres refuses a Jacobian for the fixed pose, which is no variable here either.
    double* jacobians[3] = {b.first > 0 ? jacobian_first : nullptr, b.second > 0 ? jacobian_second : nullptr,
                            jacobian_depth};
    double cost = 0;
    if (b.kind == BlockKind::kAnchor) {
      double* depth_only[1] = {jacobian_depth};
      problem.EvaluateResidualBlock(b.id, true, &cost, residuals, depth_only);
      landmark_information_[static_cast<std::size_t>(b.landmark)] += jacobian_depth[0] * jacobian_depth[0];
      continue;
    }
    problem.EvaluateResidualBlock(b.id, true, &cost, residuals, jacobians);
    const int rows = b.kind == BlockKind::kWheel ? 6 : 3;
    using Tangent = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>;
    const auto tangent = [&](const double* j) -> Tangent {
      return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>>(j, rows, 7)
          .leftCols<6>();
    };
    const int a = b.first - 1, c = b.second - 1;  // -1: the fixed pose
    const Tangent first = a >= 0 ? tangent(jacobian_first) : Tangent::Zero(rows, 6);
    const Tangent second = c >= 0 ? tangent(jacobian_second) : Tangent::Zero(rows, 6);
    if (a >= 0) schur_.block<6, 6>(6 * a, 6 * a) += first.transpose() * first;
    if (c >= 0) schur_.block<6, 6>(6 * c, 6 * c) += second.transpose() * second;
    if (a >= 0 && c >= 0) {
      schur_.block<6, 6>(6 * a, 6 * c) += first.transpose() * second;
      schur_.block<6, 6>(6 * c, 6 * a) += second.transpose() * first;
    }
    if (b.kind == BlockKind::kWheel) continue;
    const auto l = static_cast<std::size_t>(b.landmark);
    const Eigen::Map<const Eigen::Vector3d> depth(jacobian_depth);
    landmark_information_[l] += depth.squaredNorm();
    if (a >= 0) {
      landmark_poses_.block<1, 6>(b.landmark, 6 * a) += depth.transpose() * first;
      touched_[l] |= 1u << a;
    }
    if (c >= 0) {
      landmark_poses_.block<1, 6>(b.landmark, 6 * c) += depth.transpose() * second;
      touched_[l] |= 1u << c;
    }
  }
  for (std::size_t l = 0; l < in_problem_.size(); ++l) {
    if (landmark_information_[l] <= 0) continue;
    const double inverse = 1.0 / landmark_information_[l];
    for (int a = 0; a < poses; ++a) {
      if (!(touched_[l] >> a & 1u)) continue;
      for (int c = 0; c < poses; ++c) {
        if (!(touched_[l] >> c & 1u)) continue;
        schur_.block<6, 6>(6 * a, 6 * c) -=
            landmark_poses_.block<1, 6>(static_cast<Eigen::Index>(l), 6 * a).transpose() *
            landmark_poses_.block<1, 6>(static_cast<Eigen::Index>(l), 6 * c) * inverse;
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
      const Eigen::Vector3d in_anchor = Eigen::Vector3d(l.bearing.x(), l.bearing.y(), 1.0) / l.inverse_depth;
      const Eigen::Vector3d p = frame_from_world * (world_from_leaving * in_anchor);
      if (!(p.z() > 0)) {
        landmarks_.erase(it);
        continue;
      }
      l.anchor = f.id;
      l.bearing = p.head<2>() / p.z();
      l.inverse_depth = 1.0 / p.z();
      l.anchor_seen = o.seen;
    }
  }
  std::erase_if(landmarks_, [&](const auto& entry) { return entry.second.anchor == leaving; });
  std::rotate(frames_.begin(), frames_.begin() + 1, frames_.begin() + count_);
  --count_;
  frames_[0].wheels.reset();
}

}  // namespace ravon::vo
