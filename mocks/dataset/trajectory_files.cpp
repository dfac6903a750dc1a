#include "mocks/dataset/trajectory_files.hpp"

#include <array>
#include <cmath>
#include <string>
#include <system_error>

#include "mocks/dataset/text.hpp"
#include "mocks/dataset/transform_math.hpp"

namespace ravon::mocks::dataset {
namespace {

constexpr double kUnitQuaternionTolerance = 1e-2;

// values: x y z then the quaternion in the order the file writes it.
hal::Result<hal::StampedPose> make_pose(std::int64_t t_ns, const std::array<double, 3>& position,
                                        const Quaternion& q, const TextLocation& where) {
  const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (std::fabs(norm - 1) > kUnitQuaternionTolerance) {
    return tl::unexpected(text_error(where, "quaternion has length " + std::to_string(norm) + ", not 1"));
  }
  hal::StampedPose pose;
  pose.t_ns = t_ns;
  pose.pose.rotation = rotation_from_quaternion(q);
  pose.pose.translation = position;
  return pose;
}

hal::Result<std::vector<double>> parse_numbers(const std::vector<std::string_view>& fields, std::size_t first,
                                               const TextLocation& where,
                                               const std::vector<std::string_view>& names) {
  std::vector<double> values;
  for (std::size_t i = first; i < fields.size(); ++i) {
    auto value = parse_finite_double(fields[i], where, i < names.size() ? names[i] : "value");
    if (!value) return tl::unexpected(value.error());
    values.push_back(*value);
  }
  return values;
}

hal::Status check_increasing(const std::vector<hal::StampedPose>& poses, std::int64_t t_ns,
                             const TextLocation& where) {
  if (!poses.empty() && t_ns <= poses.back().t_ns) {
    return tl::unexpected(text_error(where, "time stamp " + std::to_string(t_ns) +
                                                " ns is not after the previous one (" +
                                                std::to_string(poses.back().t_ns) + " ns)"));
  }
  return {};
}

}  // namespace

hal::Result<std::vector<hal::StampedPose>> parse_euroc_groundtruth_csv(std::string_view text,
                                                                       std::string_view file_name) {
  static const std::vector<std::string_view> kNames = {"timestamp", "p_x", "p_y", "p_z",
                                                       "q_w",       "q_x", "q_y", "q_z"};
  std::vector<hal::StampedPose> poses;
  for (const NumberedLine& line : content_lines(text, CommentLines::kSkipHash)) {
    const TextLocation where{file_name, line.number};
    const auto fields = split_csv(line.text);
    if (fields.size() != 8 && fields.size() != 17) {
      return tl::unexpected(text_error(
          where, "expected 8 or 17 comma-separated columns, found " + std::to_string(fields.size())));
    }
    auto t_ns = parse_int64(fields[0], where, "timestamp");
    if (!t_ns) return tl::unexpected(t_ns.error());
    if (auto status = check_increasing(poses, *t_ns, where); !status) return tl::unexpected(status.error());
    auto v = parse_numbers(fields, 1, where, kNames);
    if (!v) return tl::unexpected(v.error());
    auto pose =
        make_pose(*t_ns, {(*v)[0], (*v)[1], (*v)[2]}, Quaternion{(*v)[3], (*v)[4], (*v)[5], (*v)[6]}, where);
    if (!pose) return tl::unexpected(pose.error());
    poses.push_back(*pose);
  }
  return poses;
}

hal::Result<std::vector<hal::StampedPose>> parse_tum_trajectory(std::string_view text,
                                                                std::string_view file_name) {
  static const std::vector<std::string_view> kNames = {"t", "x", "y", "z", "qx", "qy", "qz", "qw"};
  std::vector<hal::StampedPose> poses;
  for (const NumberedLine& line : content_lines(text, CommentLines::kSkipHash)) {
    const TextLocation where{file_name, line.number};
    const auto fields = split_whitespace(line.text);
    if (fields.size() != 8) {
      return tl::unexpected(text_error(
          where, "expected 8 values 't x y z qx qy qz qw', found " + std::to_string(fields.size())));
    }
    auto t_ns = parse_seconds_as_ns(fields[0], where, "t");
    if (!t_ns) return tl::unexpected(t_ns.error());
    if (auto status = check_increasing(poses, *t_ns, where); !status) return tl::unexpected(status.error());
    auto v = parse_numbers(fields, 1, where, kNames);
    if (!v) return tl::unexpected(v.error());
    auto pose =
        make_pose(*t_ns, {(*v)[0], (*v)[1], (*v)[2]}, Quaternion{(*v)[6], (*v)[3], (*v)[4], (*v)[5]}, where);
    if (!pose) return tl::unexpected(pose.error());
    poses.push_back(*pose);
  }
  return poses;
}

hal::Result<std::vector<hal::StampedPose>> load_asl_ground_truth(
    const std::filesystem::path& groundtruth_folder) {
  std::error_code error;
  const auto csv = groundtruth_folder / "data.csv";
  const auto tum = groundtruth_folder / "groundtruth_tum.txt";
  const bool use_csv = std::filesystem::exists(csv, error);
  if (!use_csv && !std::filesystem::exists(tum, error)) return std::vector<hal::StampedPose>{};
  const auto& file = use_csv ? csv : tum;
  auto text = read_text_file(file);
  if (!text) return tl::unexpected(text.error());
  return use_csv ? parse_euroc_groundtruth_csv(*text, file.string())
                 : parse_tum_trajectory(*text, file.string());
}

}  // namespace ravon::mocks::dataset
