#pragma once
// What a top view of a trajectory shows: the two axes of the ground plane, and poses re-anchored at the
// start.
#include <string>

#include "trajectory_metrics.hpp"

namespace ravon::eval {

struct TopViewAxes {
  int horizontal = 0;  // 0, 1, 2: x, y, z
  int vertical = 1;
  std::string name(int axis) const;  // "x", "y" or "z"
};

// x-z when `reference` moves mostly along z (a camera frame: z forward, y down), else x-y (a vehicle or
// world frame: z up).
TopViewAxes top_view_axes(const Trajectory& reference);

// A square around every position of `a` and `b` on `axes`, with a margin: at equal scale a long thin path
// still spans the plot across, with readable tics on both axes.
struct TopViewWindow {
  double horizontal_lo = 0, horizontal_hi = 0, vertical_lo = 0, vertical_hi = 0;
};
TopViewWindow top_view_window(const Trajectory& a, const Trajectory& b, const TopViewAxes& axes);

// The gnuplot lines that set up a top view: both axes in metres at equal scale over `window`, a grid, and
// the key above the plot.
std::string top_view_axes_script(const TopViewAxes& axes, const TopViewWindow& window);

// `trajectory` moved so that its first pose is the identity.
Trajectory anchored_at_start(const Trajectory& trajectory);

}  // namespace ravon::eval
