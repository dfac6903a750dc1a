#include "vo/pose_refiner.hpp"

#include <Eigen/Cholesky>
#include <array>
#include <cmath>

#include "vo/parallel_chunks.hpp"
#include "vo/rigid_solver.hpp"
#include "vo/skew.hpp"

namespace ravon::vo {
namespace {

using Matrix3x7 = Eigen::Matrix<double, 3, 7>;
using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;

// d(u_left, v, u_right)/d(point) at a point in the camera frame.
Eigen::Matrix3d projection_jacobian(const StereoGeometry& g, const Eigen::Vector3d& p) {
  const double iz = 1.0 / p.z(), iz2 = iz * iz;
  Eigen::Matrix3d j;
  j << g.fx * iz, 0, -g.fx * p.x() * iz2, 0, g.fy * iz, -g.fy * p.y() * iz2, g.fx * iz, 0,
      -g.fx * (p.x() - g.baseline) * iz2;
  return j;
}

Eigen::Vector3d residual(const StereoObservation& predicted, const StereoObservation& observed) {
  return {predicted.u_left - observed.u_left, predicted.v - observed.v, predicted.u_right - observed.u_right};
}

struct Accumulator {
  Matrix7d h = Matrix7d::Zero();
  Vector7d b = Vector7d::Zero();
  double forward_sq = 0;
  int forward_count = 0;
};

constexpr int kChunks = 4;

}  // namespace

PoseRefiner::PoseRefiner(const RefineParams& params, const StereoGeometry& geometry)
    : params_(params), geometry_(geometry) {}

RefineResult PoseRefiner::refine(std::span<const Correspondence> c, std::span<const std::uint8_t> inlier,
                                 const Eigen::Isometry3d& initial, double disparity_offset,
                                 bool estimate_offset) {
  RefineResult result;
  from_.clear();
  to_.clear();
  weights_.clear();
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!inlier[i]) continue;
    from_.push_back(c[i].previous_point);
    to_.push_back(c[i].current_point);
    weights_.push_back(c[i].weight);
  }
  if (from_.size() < 3) return result;
  Eigen::Isometry3d motion = initial;
  Eigen::Isometry3d aligned;
  if (solve_rigid(from_, to_, weights_, aligned)) motion = aligned;
  double offset = disparity_offset;

  const double huber = params_.huber_px;
  const double info = 1.0 / (params_.pixel_sigma_px * params_.pixel_sigma_px);
  const double fb = geometry_.focal_baseline();
  // The sums are split into a fixed number of chunks, added in order: the result is the same on any
  // number of threads.
  std::array<Accumulator, kChunks> chunks;
  Accumulator acc;
  for (int iteration = 0; iteration <= params_.iterations; ++iteration) {
    const Eigen::Matrix3d r = motion.linear();
    const Eigen::Vector3d t = motion.translation();
    const auto accumulate = [&](std::size_t begin, std::size_t end, Accumulator& sum) {
      sum = Accumulator{};
      auto add = [&](const Eigen::Vector3d& e, const Matrix3x7& j, bool forward) {
        const double norm = e.norm();
        const double w = norm <= huber ? 1.0 : huber / norm;
        sum.h.noalias() += w * info * j.transpose() * j;
        sum.b.noalias() += w * info * j.transpose() * e;
        if (forward) {
          sum.forward_sq += norm * norm;
          ++sum.forward_count;
        }
      };
      for (std::size_t i = begin; i < end; ++i) {
        if (!inlier[i]) continue;
        // Reference point into the current images.
        const Eigen::Vector3d p = geometry_.triangulate(c[i].previous, offset);
        const Eigen::Vector3d q = r * p + t;
        if (p.z() > 0 && q.z() > 0) {
          const Eigen::Matrix3d jp = projection_jacobian(geometry_, q);
          Matrix3x7 j;
          j.block<3, 3>(0, 0) = jp;
          j.block<3, 3>(0, 3) = -jp * skew(q);
          const double disparity = fb / p.z();
          j.col(6) = jp * (r * (-p / disparity)) + Eigen::Vector3d(0, 0, 1);
          add(residual(geometry_.project(q, offset), c[i].current), j, true);
        }
        // Current point into the reference images.
        const Eigen::Vector3d pc = geometry_.triangulate(c[i].current, offset);
        const Eigen::Vector3d s = r.transpose() * (pc - t);
        if (pc.z() > 0 && s.z() > 0) {
          const Eigen::Matrix3d jp = projection_jacobian(geometry_, s);
          Matrix3x7 j;
          j.block<3, 3>(0, 0) = -jp * r.transpose();
          j.block<3, 3>(0, 3) = jp * r.transpose() * skew(pc);
          const double disparity = fb / pc.z();
          j.col(6) = jp * (r.transpose() * (-pc / disparity)) + Eigen::Vector3d(0, 0, 1);
          add(residual(geometry_.project(s, offset), c[i].previous), j, false);
        }
      }
    };
    parallel_chunks(kChunks, [&](int k) {
      accumulate(c.size() * k / kChunks, c.size() * (k + 1) / kChunks, chunks[static_cast<std::size_t>(k)]);
    });
    acc = Accumulator{};
    for (const Accumulator& chunk : chunks) {
      acc.h += chunk.h;
      acc.b += chunk.b;
      acc.forward_sq += chunk.forward_sq;
      acc.forward_count += chunk.forward_count;
    }
    if (iteration == params_.iterations) break;
    Vector7d step = Vector7d::Zero();
    if (estimate_offset) {
      Matrix7d h = acc.h;
      h(6, 6) += 1e-9;
      step = -h.ldlt().solve(acc.b);
    } else {
      step.head<6>() = -acc.h.topLeftCorner<6, 6>().ldlt().solve(acc.b.head<6>());
    }
    if (!step.allFinite()) return result;
    const Eigen::Vector3d phi = step.segment<3>(3);
    Eigen::Isometry3d update = Eigen::Isometry3d::Identity();
    if (phi.norm() > 0) update.linear() = Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix();
    update.translation() = step.head<3>();
    motion = update * motion;
    offset += step(6);
    if (step.head<6>().norm() < params_.converged_step && std::abs(step(6)) < params_.converged_offset_px) {
      iteration = params_.iterations - 1;  // converged: one more pass computes the final statistics
    }
  }
  if (!motion.matrix().allFinite() || acc.forward_count == 0) return result;
  result.ok = true;
  result.motion = motion;
  result.disparity_offset = offset;
  result.rms_px = std::sqrt(acc.forward_sq / (3.0 * acc.forward_count));
  const Eigen::Matrix<double, 6, 6> hxx = acc.h.topLeftCorner<6, 6>();
  const Eigen::Matrix<double, 6, 1> hxd = acc.h.block<6, 1>(0, 6);
  result.offset_information = std::max(0.0, acc.h(6, 6) - hxd.dot(hxx.ldlt().solve(hxd)));
  return result;
}

}  // namespace ravon::vo
