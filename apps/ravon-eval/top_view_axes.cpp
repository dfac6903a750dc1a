#include "top_view_axes.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace ravon::eval {

std::string TopViewAxes::name(int axis) const {
  return std::string(1, "xyz"[axis]);
}

TopViewAxes top_view_axes(const Trajectory& reference) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& pose : reference) {
    lo = lo.cwiseMin(pose.translation());
    hi = hi.cwiseMax(pose.translation());
  }
  const Eigen::Vector3d extent = hi - lo;
  std::array<int, 3> axes{0, 1, 2};
  std::sort(axes.begin(), axes.end(), [&](int a, int b) { return extent[a] > extent[b]; });
  return {.horizontal = 0, .vertical = axes[0] == 2 ? 2 : 1};
}

std::string top_view_axes_script(const TopViewAxes& axes, const TopViewWindow& window) {
  char ranges[160];
  std::snprintf(ranges, sizeof ranges, "set xrange [%.3f:%.3f]\nset yrange [%.3f:%.3f]\n",
                window.horizontal_lo, window.horizontal_hi, window.vertical_lo, window.vertical_hi);
  return "set xlabel '" + axes.name(axes.horizontal) + " [m]'\nset ylabel '" + axes.name(axes.vertical) +
         " [m]'\nset size ratio -1  # equal scale\n" + ranges +
         "set grid\nset key outside top center horizontal\n";
}

TopViewWindow top_view_window(const Trajectory& a, const Trajectory& b, const TopViewAxes& axes) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Trajectory* t : {&a, &b}) {
    for (const auto& pose : *t) {
      lo = lo.cwiseMin(pose.translation());
      hi = hi.cwiseMax(pose.translation());
    }
  }
  const int h = axes.horizontal, v = axes.vertical;
  const double half = 0.55 * std::max({hi[h] - lo[h], hi[v] - lo[v], 0.1});
  const double mid_h = 0.5 * (lo[h] + hi[h]), mid_v = 0.5 * (lo[v] + hi[v]);
  return {mid_h - half, mid_h + half, mid_v - half, mid_v + half};
}

Trajectory anchored_at_start(const Trajectory& trajectory) {
  Trajectory out = trajectory;
  if (out.empty()) return out;
  const Eigen::Isometry3d first_inverse = out.front().inverse();
  for (auto& pose : out) pose = first_inverse * pose;
  return out;
}

}  // namespace ravon::eval
