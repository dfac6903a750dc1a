#include "vo/correspondence.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace ravon::vo {

double reprojection_error2(const StereoGeometry& geometry, const Correspondence& c,
                           const Eigen::Isometry3d& motion, double disparity_offset, double cap) {
  const Eigen::Vector3d q = motion * c.previous_point;
  if (q.z() <= 1e-6) return cap;
  const StereoObservation p = geometry.project(q, disparity_offset);
  const double du = p.u_left - c.current.u_left, dv = p.v - c.current.v, dr = p.u_right - c.current.u_right;
  return std::min(cap, du * du + dv * dv + dr * dr);
}

}  // namespace ravon::vo
