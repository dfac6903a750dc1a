#include "local_map/local_mapper.hpp"

#include <chrono>

#include "local_map/flow_mask.hpp"

namespace ravon::local_map {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point& since) {
  const Clock::time_point now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - since).count();
  since = now;
  return ms;
}

}  // namespace

LocalMapper::LocalMapper(const LocalMapParams& params, const RectifiedStereo& camera)
    : params_(params), stereo_(params.stereo, camera), map_(params.occupancy), projector_(params.grid) {}

bool LocalMapper::due(std::int64_t t_ns) const {
  return updates_ == 0 || static_cast<double>(t_ns - last_t_ns_) >= 1e9 / params_.rate_hz;
}

void LocalMapper::update(const MapFrame& frame) {
  const Clock::time_point start = Clock::now();
  Clock::time_point lap = start;
  wrong_flow_mask(frame.left.size(), frame.wrong_flow, params_.mask, exclude_);
  stereo_.compute(frame.left, frame.right, exclude_, points_);
  times_.stereo_ms = ms_since(lap);
  map_.insert(points_, frame.odom_from_camera, params_.stereo.max_range_m);
  map_.keep_around(frame.odom_from_vehicle.translation());
  times_.insert_ms = ms_since(lap);
  projector_.project(map_, frame.odom_from_vehicle.translation(), grid_);
  times_.project_ms = ms_since(lap);
  times_.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  last_t_ns_ = frame.t_ns;
  ++updates_;
}

}  // namespace ravon::local_map
