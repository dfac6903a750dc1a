#include "trajectory_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "mocks/dataset/kitti.hpp"
#include "mocks/dataset/text.hpp"
#include "mocks/dataset/trajectory_files.hpp"
#include "vo/hal_transform.hpp"

namespace ravon::eval {
hal::Result<StampedTrajectory> read_trajectory(const std::filesystem::path& file) {
  auto text = mocks::dataset::read_text_file(file);
  if (!text) return tl::unexpected(text.error());
  const auto lines = mocks::dataset::content_lines(*text, mocks::dataset::CommentLines::kSkipHash);
  if (lines.empty()) {
    return hal::make_error(hal::ErrorCode::kInvalidData, file.string() + ": no poses in the file");
  }
  const std::size_t fields = mocks::dataset::split_whitespace(lines.front().text).size();
  StampedTrajectory out;
  if (fields == 12) {
    auto poses = mocks::dataset::parse_kitti_poses(*text, file.string());
    if (!poses) return tl::unexpected(poses.error());
    for (const auto& p : *poses) out.poses.push_back(vo::to_isometry(p));
    return out;
  }
  if (fields == 8) {
    auto poses = mocks::dataset::parse_tum_trajectory(*text, file.string());
    if (!poses) return tl::unexpected(poses.error());
    for (const auto& p : *poses) {
      out.t_ns.push_back(p.t_ns);
      out.poses.push_back(vo::to_isometry(p.pose));
    }
    return out;
  }
  return hal::make_error(hal::ErrorCode::kInvalidData,
                         file.string() + ":" + std::to_string(lines.front().number) + ": " +
                             std::to_string(fields) + " fields; a TUM line has 8, a KITTI line 12");
}

hal::Result<TrajectoryWriter> TrajectoryWriter::open(const std::filesystem::path& file,
                                                     TrajectoryFormat format, std::string_view header) {
  TrajectoryWriter writer;
  writer.file_ = file;
  writer.format_ = format;
  writer.out_.open(file);
  if (!writer.out_) return hal::make_error(hal::ErrorCode::kIo, file.string() + ": cannot open for writing");
  if (format == TrajectoryFormat::kTum) writer.out_ << header;
  return writer;
}

void TrajectoryWriter::append(std::int64_t t_ns, const Eigen::Isometry3d& pose) {
  char line[320];
  if (format_ == TrajectoryFormat::kTum) {
    const Eigen::Quaterniond q(pose.linear());
    const Eigen::Vector3d t = pose.translation();
    std::snprintf(line, sizeof line, "%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n",
                  static_cast<double>(t_ns) * 1e-9, t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
  } else {
    std::snprintf(line, sizeof line, "%.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e %.9e\n",
                  pose(0, 0), pose(0, 1), pose(0, 2), pose(0, 3), pose(1, 0), pose(1, 1), pose(1, 2),
                  pose(1, 3), pose(2, 0), pose(2, 1), pose(2, 2), pose(2, 3));
  }
  out_ << line;
}

hal::Status TrajectoryWriter::close() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || !out_) return hal::make_error(hal::ErrorCode::kIo, file_.string() + ": write failed");
  return {};
}

hal::Status write_tum(const std::filesystem::path& file, const std::vector<std::int64_t>& t_ns,
                      const Trajectory& poses) {
  auto writer = TrajectoryWriter::open(file, TrajectoryFormat::kTum);
  if (!writer) return tl::unexpected(writer.error());
  for (std::size_t i = 0; i < poses.size() && i < t_ns.size(); ++i) writer->append(t_ns[i], poses[i]);
  return writer->close();
}

hal::Status write_kitti(const std::filesystem::path& file, const Trajectory& poses) {
  auto writer = TrajectoryWriter::open(file, TrajectoryFormat::kKitti);
  if (!writer) return tl::unexpected(writer.error());
  for (const auto& pose : poses) writer->append(0, pose);
  return writer->close();
}

void associate(const StampedTrajectory& estimate, const StampedTrajectory& truth, std::int64_t max_dt_ns,
               Trajectory& matched_estimate, Trajectory& matched_truth,
               std::vector<std::int64_t>& matched_t_ns) {
  matched_estimate.clear();
  matched_truth.clear();
  matched_t_ns.clear();
  std::size_t j = 0;
  for (std::size_t i = 0; i < estimate.poses.size() && i < estimate.t_ns.size(); ++i) {
    const std::int64_t t = estimate.t_ns[i];
    while (j + 1 < truth.t_ns.size() && std::llabs(truth.t_ns[j + 1] - t) <= std::llabs(truth.t_ns[j] - t))
      ++j;
    if (j < truth.t_ns.size() && std::llabs(truth.t_ns[j] - t) <= max_dt_ns) {
      matched_estimate.push_back(estimate.poses[i]);
      matched_truth.push_back(truth.poses[j]);
      matched_t_ns.push_back(t);
    }
  }
}

std::string motion_error_fields(const std::optional<MotionError>& error) {
  if (!error) return ",";
  char fields[64];
  std::snprintf(fields, sizeof fields, "%.3f,%.4f", 1000 * error->translation_m, error->rotation_deg);
  return fields;
}

}  // namespace ravon::eval
