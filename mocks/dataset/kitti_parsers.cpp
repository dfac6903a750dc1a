#include <cmath>
#include <optional>
#include <string>

#include "mocks/dataset/kitti.hpp"
#include "mocks/dataset/text.hpp"
#include "mocks/dataset/transform_math.hpp"

namespace ravon::mocks::dataset {
namespace {

constexpr std::size_t kMatrixValues = 12;

bool is_twelve_value_key(std::string_view key) {
  return key == "P0" || key == "P1" || key == "P2" || key == "P3" || key == "Tr";
}

hal::Result<std::array<double, kMatrixValues>> parse_matrix_fields(
    const std::vector<std::string_view>& fields, const TextLocation& where, std::string_view what) {
  if (fields.size() != kMatrixValues) {
    return tl::unexpected(text_error(
        where, std::string(what) + ": expected 12 numbers, found " + std::to_string(fields.size())));
  }
  std::array<double, kMatrixValues> values{};
  for (std::size_t i = 0; i < kMatrixValues; ++i) {
    auto value = parse_finite_double(fields[i], where, std::string(what) + " value " + std::to_string(i + 1));
    if (!value) return tl::unexpected(value.error());
    values[i] = *value;
  }
  return values;
}

hal::Result<hal::CameraIntrinsics> rectified_intrinsics(const std::array<double, 12>& p, int width,
                                                        int height, std::string_view file_name,
                                                        std::string_view name) {
  const TextLocation where{file_name, 0};
  const std::string prefix = std::string(name) + ": ";
  if (!(p[0] > 0) || !(p[5] > 0)) {
    return tl::unexpected(text_error(where, prefix + "focal lengths P[0][0] and P[1][1] must be positive"));
  }
  if (p[1] != 0 || p[4] != 0 || p[7] != 0 || p[8] != 0 || p[9] != 0 || p[10] != 1 || p[11] != 0) {
    return tl::unexpected(text_error(
        where,
        prefix + "not a rectified projection [fx 0 cx tx; 0 fy cy 0; 0 0 1 0] (skew, ty or third row)"));
  }
  hal::CameraIntrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fx = p[0];
  intrinsics.fy = p[5];
  intrinsics.cx = p[2];
  intrinsics.cy = p[6];
  intrinsics.model = hal::DistortionModel::kNone;
  return intrinsics;
}

}  // namespace

hal::Result<KittiProjections> parse_kitti_calib(std::string_view text, std::string_view file_name) {
  std::optional<std::array<double, kMatrixValues>> left;
  std::optional<std::array<double, kMatrixValues>> right;
  for (const NumberedLine& line : content_lines(text, CommentLines::kKeep)) {
    const TextLocation where{file_name, line.number};
    const auto colon = line.text.find(':');
    if (colon == std::string_view::npos || colon == 0) {
      return tl::unexpected(text_error(where, "expected 'NAME: numbers', got " + quote_field(line.text)));
    }
    const std::string_view key = line.text.substr(0, colon);
    const auto fields = split_whitespace(line.text.substr(colon + 1));
    if (!is_twelve_value_key(key)) {
      for (std::string_view field : fields) {
        if (auto value = parse_finite_double(field, where, key); !value) return tl::unexpected(value.error());
      }
      continue;
    }
    auto values = parse_matrix_fields(fields, where, key);
    if (!values) return tl::unexpected(values.error());
    if (key != "P0" && key != "P1") continue;
    auto& slot = key == "P0" ? left : right;
    if (slot) return tl::unexpected(text_error(where, std::string(key) + " appears twice"));
    slot = *values;
  }
  if (!left || !right) {
    return tl::unexpected(text_error({file_name, 0}, std::string("missing ") + (left ? "P1:" : "P0:") +
                                                         " (the rectified " + (left ? "right" : "left") +
                                                         " camera's projection matrix)"));
  }
  return KittiProjections{*left, *right};
}

hal::Result<hal::StereoCalibration> kitti_stereo_calibration(const KittiProjections& projections, int width,
                                                             int height, std::string_view file_name) {
  if (width <= 0 || height <= 0) {
    return hal::make_error(hal::ErrorCode::kInvalidData, std::string(file_name) + ": image size " +
                                                             std::to_string(width) + "x" +
                                                             std::to_string(height) + " is not positive");
  }
  auto left = rectified_intrinsics(projections.left, width, height, file_name, "P0");
  if (!left) return tl::unexpected(left.error());
  auto right = rectified_intrinsics(projections.right, width, height, file_name, "P1");
  if (!right) return tl::unexpected(right.error());
  constexpr double kSameIntrinsics = 1e-9;
  const auto differs = [&](double a, double b) { return std::fabs(a - b) > kSameIntrinsics * std::fabs(a); };
  if (differs(left->fx, right->fx) || differs(left->fy, right->fy) || differs(left->cx, right->cx) ||
      differs(left->cy, right->cy)) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           std::string(file_name) +
                               ": P0 and P1 have different intrinsics, so the pair is not "
                               "rectified onto one image plane");
  }
  const double left_offset = projections.left[3] / projections.left[0];
  const double right_offset = projections.right[3] / projections.right[0];
  const double baseline = left_offset - right_offset;
  if (!(baseline > 0) || !std::isfinite(baseline)) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           std::string(file_name) + ": baseline -P1[0][3]/P1[0][0] = " +
                               std::to_string(baseline) + " m is not positive (is the right camera P1?)");
  }
  hal::StereoCalibration calibration;
  calibration.left = *left;
  calibration.right = *right;
  calibration.rectified = true;
  calibration.right_from_left.translation = {-baseline, 0, 0};
  return calibration;
}

hal::Result<std::vector<std::int64_t>> parse_kitti_times(std::string_view text, std::string_view file_name) {
  std::vector<std::int64_t> times;
  for (const NumberedLine& line : content_lines(text, CommentLines::kKeep)) {
    const TextLocation where{file_name, line.number};
    auto t_ns = parse_seconds_as_ns(line.text, where, "time");
    if (!t_ns) return tl::unexpected(t_ns.error());
    if (*t_ns < 0)
      return tl::unexpected(text_error(where, "time " + quote_field(line.text) + " is negative"));
    if (!times.empty() && *t_ns < times.back()) {
      return tl::unexpected(text_error(where, "time " + quote_field(line.text) + " goes backwards"));
    }
    times.push_back(*t_ns);
  }
  return times;
}

hal::Result<std::vector<hal::RigidTransform>> parse_kitti_poses(std::string_view text,
                                                                std::string_view file_name) {
  constexpr double kRotationTolerance = 1e-3;  // KITTI writes 7 significant digits
  std::vector<hal::RigidTransform> poses;
  for (const NumberedLine& line : content_lines(text, CommentLines::kKeep)) {
    const TextLocation where{file_name, line.number};
    auto values = parse_matrix_fields(split_whitespace(line.text), where, "pose");
    if (!values) return tl::unexpected(values.error());
    hal::RigidTransform pose = transform_from_rows(values->data());
    if (auto problem = rotation_problem(pose.rotation, kRotationTolerance)) {
      return tl::unexpected(text_error(where, "pose: " + *problem));
    }
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace ravon::mocks::dataset
