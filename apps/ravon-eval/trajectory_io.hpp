#pragma once
// Trajectory files: TUM ("t x y z qx qy qz qw") and KITTI (3x4 row-major per line), read and written.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "hal/result.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::eval {

struct StampedTrajectory {
  std::vector<std::int64_t> t_ns;  // empty for KITTI files, which carry no times
  Trajectory poses;
};

// Reads either format, told apart by the number of fields on the first line (8: TUM, 12: KITTI).
hal::Result<StampedTrajectory> read_trajectory(const std::filesystem::path& file);

enum class TrajectoryFormat { kTum, kKitti };

// Writes poses to a trajectory file as they come: a long run keeps none of them in memory.
class TrajectoryWriter {
 public:
  // `header`: comment lines ("# ...\n") written first, TUM only (a KITTI pose file has no comments).
  static hal::Result<TrajectoryWriter> open(const std::filesystem::path& file, TrajectoryFormat format,
                                            std::string_view header = {});
  void append(std::int64_t t_ns, const Eigen::Isometry3d& pose);  // t_ns is not written to KITTI files
  // Flushes and closes; the error names the file.
  hal::Status close();

 private:
  std::filesystem::path file_;
  TrajectoryFormat format_ = TrajectoryFormat::kTum;
  std::ofstream out_;
};

hal::Status write_tum(const std::filesystem::path& file, const std::vector<std::int64_t>& t_ns,
                      const Trajectory& poses);
hal::Status write_kitti(const std::filesystem::path& file, const Trajectory& poses);

// Pairs each estimated pose with the truth pose nearest in time (within max_dt_ns); both sorted. The pairs'
// times are the estimate's (matched_t_ns).
void associate(const StampedTrajectory& estimate, const StampedTrajectory& truth, std::int64_t max_dt_ns,
               Trajectory& matched_estimate, Trajectory& matched_truth,
               std::vector<std::int64_t>& matched_t_ns);

// A motion error as two CSV fields, millimetres and degrees ("12.345,0.1234"); two empty fields without one.
std::string motion_error_fields(const std::optional<MotionError>& error);

}  // namespace ravon::eval
