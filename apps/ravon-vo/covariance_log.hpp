#pragma once
// trajectory.cov: the window estimator's covariance of every pose that trajectory.tum holds and that it
// estimated, one line per pose: the stamp (s) as in trajectory.tum, then the 21 entries of the upper
// triangle, row by row, of the 6x6 covariance of (x, y, z, rx, ry, rz): a translation and a rotation
// vector perturbing the pose on the left, in the trajectory's own world frame (m^2, m rad, rad^2).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "hal/result.hpp"

namespace ravon::apps {

class CovarianceLog {
 public:
  static hal::Result<CovarianceLog> open(const std::filesystem::path& file);
  void write(std::int64_t t_ns, const Eigen::Matrix<double, 6, 6>& covariance);
  // Flushes and closes; false when anything failed to be written.
  bool close();

 private:
  std::ofstream out_;
};

}  // namespace ravon::apps
