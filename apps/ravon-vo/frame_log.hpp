#pragma once
// The per-frame CSV that ravon-vo writes: one line per step with the report's counts and stage times.
#include <filesystem>
#include <fstream>

#include "hal/result.hpp"
#include "vo/frame_report.hpp"

namespace ravon::apps {

class FrameLog {
 public:
  static hal::Result<FrameLog> open(const std::filesystem::path& file);
  void write(std::int64_t t_ns, const vo::FrameReport& report);
  bool good() const { return static_cast<bool>(out_); }

 private:
  std::ofstream out_;
};

}  // namespace ravon::apps
