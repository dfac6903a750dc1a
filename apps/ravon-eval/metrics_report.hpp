#pragma once
// The metrics as the programs print them.
#include <string>

#include "trajectory_metrics.hpp"

namespace ravon::eval {

std::string format_metrics(const TrajectoryMetrics& m);

}  // namespace ravon::eval
