#include "eval_plots.hpp"

#include "error_timeline_plot.hpp"
#include "segment_plot.hpp"
#include "top_view_plot.hpp"
#include "trajectory_error_plot.hpp"

namespace ravon::eval {

hal::Status write_eval_plots(const std::filesystem::path& dir, const Trajectory& estimate,
                             const Trajectory& truth, const std::vector<std::int64_t>& t_ns,
                             const TrajectoryMetrics& metrics, const std::string& title) {
  std::error_code made;
  std::filesystem::create_directories(dir, made);
  if (made)
    return hal::make_error(hal::ErrorCode::kIo, "cannot create " + dir.string() + ": " + made.message());
  for (const hal::Status& status :
       {write_top_view(dir / "top_view.png", estimate, truth, title),
        write_trajectory_error(dir / "trajectory_error.png", estimate, truth, title),
        write_error_timeline(dir / "errors.png", estimate, truth, t_ns, title),
        write_segment_errors(dir / "rpe_segments.png", estimate, truth, metrics.path_length_m, title)}) {
    if (!status) return status;
  }
  return {};
}

}  // namespace ravon::eval
