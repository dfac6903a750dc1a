#pragma once
// The per-frame CSV that ravon-vo writes: one line per pose with the report's counts and stage times, and
// what the odometry and the filter did (camera lost, odometry state, distrusted prior, wrong-flow tracks),
// and, for cameras on a pan/tilt unit, the head: its lookup's status ("pose", "not yet", "too old", "gap";
// "fixed" for fixed cameras) and the joint angles the frame was placed with (empty for fixed cameras).
#include <filesystem>
#include <fstream>

#include "hal/result.hpp"
#include "pipeline_run.hpp"

namespace ravon::apps {

class FrameLog {
 public:
  static hal::Result<FrameLog> open(const std::filesystem::path& file);
  void write(const PoseRecord& record);
  // Flushes and closes; false when anything failed to be written.
  bool close();
  bool good() const { return static_cast<bool>(out_); }

 private:
  std::ofstream out_;
};

}  // namespace ravon::apps
