#include <yaml-cpp/yaml.h>

#include <exception>
#include <string>

#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/text.hpp"
#include "mocks/dataset/transform_math.hpp"

namespace ravon::mocks::dataset {
namespace {

std::size_t line_of(const YAML::Node& node) {
  return static_cast<std::size_t>(node.Mark().line) + 1;
}

hal::Result<YAML::Node> required(const YAML::Node& map, const char* key, std::string_view file_name) {
  const YAML::Node node = map[key];
  if (!node) return tl::unexpected(text_error({file_name, 0}, std::string("missing key '") + key + "'"));
  return node;
}

hal::Result<std::vector<double>> numbers(const YAML::Node& node, std::string_view key, std::size_t min_count,
                                         std::size_t max_count, std::string_view file_name) {
  const TextLocation where{file_name, line_of(node)};
  if (!node.IsSequence() || node.size() < min_count || node.size() > max_count) {
    const std::string expected = min_count == max_count
                                     ? std::to_string(min_count)
                                     : std::to_string(min_count) + " to " + std::to_string(max_count);
    return tl::unexpected(
        text_error(where, std::string(key) + ": expected a list of " + expected + " numbers"));
  }
  std::vector<double> values;
  for (const YAML::Node& item : node) {
    if (!item.IsScalar()) return tl::unexpected(text_error(where, std::string(key) + ": expected numbers"));
    auto value = parse_finite_double(item.Scalar(), {file_name, line_of(item)}, key);
    if (!value) return tl::unexpected(value.error());
    values.push_back(*value);
  }
  return values;
}

hal::Result<std::string> scalar(const YAML::Node& node, std::string_view key, std::string_view file_name) {
  if (!node.IsScalar()) {
    return tl::unexpected(
        text_error({file_name, line_of(node)}, std::string(key) + ": expected a single value"));
  }
  return node.Scalar();
}

hal::Result<hal::RigidTransform> parse_t_bs(const YAML::Node& t_bs, std::string_view file_name) {
  const TextLocation where{file_name, line_of(t_bs)};
  if (!t_bs.IsMap()) return tl::unexpected(text_error(where, "T_BS: expected {rows, cols, data}"));
  for (const char* dimension : {"rows", "cols"}) {
    const YAML::Node value = t_bs[dimension];
    if (value && (!value.IsScalar() || value.Scalar() != "4")) {
      return tl::unexpected(text_error(where, std::string("T_BS: ") + dimension + " must be 4"));
    }
  }
  auto data_node = required(t_bs, "data", file_name);
  if (!data_node) return tl::unexpected(data_node.error());
  auto data = numbers(*data_node, "T_BS data", 16, 16, file_name);
  if (!data) return tl::unexpected(data.error());
  const auto& m = *data;
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1) {
    return tl::unexpected(text_error(where, "T_BS: the last row must be [0, 0, 0, 1]"));
  }
  hal::RigidTransform transform = transform_from_rows(m.data());
  if (auto problem = rotation_problem(transform.rotation)) {
    return tl::unexpected(text_error(where, "T_BS: " + *problem));
  }
  return transform;
}

hal::Result<AslCameraSensor> parse_yaml_document(const YAML::Node& root, std::string_view file_name) {
  if (!root.IsMap()) return tl::unexpected(text_error({file_name, 0}, "not a YAML map of sensor keys"));
  AslCameraSensor sensor;
  hal::CameraIntrinsics& intrinsics = sensor.intrinsics;

  if (const YAML::Node model = root["camera_model"]) {
    auto name = scalar(model, "camera_model", file_name);
    if (!name) return tl::unexpected(name.error());
    if (*name != "pinhole") {
      return tl::unexpected(text_error({file_name, line_of(model)},
                                       "camera_model " + quote_field(*name) + " is not supported (pinhole)"));
    }
  }
  auto resolution_node = required(root, "resolution", file_name);
  if (!resolution_node) return tl::unexpected(resolution_node.error());
  auto resolution = numbers(*resolution_node, "resolution", 2, 2, file_name);
  if (!resolution) return tl::unexpected(resolution.error());
  const auto& size = *resolution;
  if (!(size[0] >= 1 && size[1] >= 1 && size[0] <= 1e6 && size[1] <= 1e6) || size[0] != std::floor(size[0]) ||
      size[1] != std::floor(size[1])) {
    return tl::unexpected(text_error({file_name, line_of(*resolution_node)},
                                     "resolution: expected two positive whole numbers"));
  }
  intrinsics.width = static_cast<int>(size[0]);
  intrinsics.height = static_cast<int>(size[1]);

  auto intrinsics_node = required(root, "intrinsics", file_name);
  if (!intrinsics_node) return tl::unexpected(intrinsics_node.error());
  auto values = numbers(*intrinsics_node, "intrinsics", 4, 4, file_name);
  if (!values) return tl::unexpected(values.error());
  intrinsics.fx = (*values)[0];
  intrinsics.fy = (*values)[1];
  intrinsics.cx = (*values)[2];
  intrinsics.cy = (*values)[3];
  if (!(intrinsics.fx > 0 && intrinsics.fy > 0)) {
    return tl::unexpected(text_error({file_name, line_of(*intrinsics_node)},
                                     "intrinsics: focal lengths fu, fv must be positive"));
  }

  intrinsics.model = hal::DistortionModel::kNone;
  if (const YAML::Node model = root["distortion_model"]) {
    auto name = scalar(model, "distortion_model", file_name);
    if (!name) return tl::unexpected(name.error());
    if (*name == "radial-tangential" || *name == "radtan") {
      intrinsics.model = hal::DistortionModel::kRadialTangential;
    } else if (*name != "none") {
      return tl::unexpected(text_error(
          {file_name, line_of(model)},
          "distortion_model " + quote_field(*name) + " is not supported (radial-tangential, none)"));
    }
  }
  const YAML::Node coefficients_node = root["distortion_coefficients"];
  if (intrinsics.model == hal::DistortionModel::kRadialTangential && !coefficients_node) {
    return tl::unexpected(text_error({file_name, 0}, "missing key 'distortion_coefficients'"));
  }
  if (coefficients_node) {
    auto coefficients = numbers(coefficients_node, "distortion_coefficients", 4, 5, file_name);
    if (!coefficients) return tl::unexpected(coefficients.error());
    for (std::size_t i = 0; i < coefficients->size(); ++i) intrinsics.distortion[i] = (*coefficients)[i];
  }

  auto t_bs_node = required(root, "T_BS", file_name);
  if (!t_bs_node) return tl::unexpected(t_bs_node.error());
  auto t_bs = parse_t_bs(*t_bs_node, file_name);
  if (!t_bs) return tl::unexpected(t_bs.error());
  sensor.body_from_camera = *t_bs;

  if (const YAML::Node rectified = root["rectified"]) {
    auto flag = scalar(rectified, "rectified", file_name);
    if (!flag) return tl::unexpected(flag.error());
    if (*flag != "true" && *flag != "false") {
      return tl::unexpected(text_error({file_name, line_of(rectified)}, "rectified: expected true or false"));
    }
    sensor.rectified = *flag == "true";
  }
  return sensor;
}

bool plain_file_name(std::string_view name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string_view::npos &&
         name.find('\\') == std::string_view::npos && name.find('\0') == std::string_view::npos;
}

}  // namespace

hal::Result<std::vector<ImageStreamEntry>> parse_image_stream_csv(std::string_view text,
                                                                  std::string_view file_name) {
  std::vector<ImageStreamEntry> entries;
  for (const NumberedLine& line : content_lines(text, CommentLines::kSkipHash)) {
    const TextLocation where{file_name, line.number};
    const auto fields = split_csv(line.text);
    if (fields.size() != 2) {
      return tl::unexpected(text_error(
          where, "expected 'timestamp_ns,filename', found " + std::to_string(fields.size()) + " columns"));
    }
    auto t_ns = parse_int64(fields[0], where, "timestamp");
    if (!t_ns) return tl::unexpected(t_ns.error());
    if (*t_ns < 0)
      return tl::unexpected(text_error(where, "timestamp " + quote_field(fields[0]) + " is negative"));
    if (!entries.empty() && *t_ns <= entries.back().t_ns) {
      return tl::unexpected(
          text_error(where, "timestamp " + quote_field(fields[0]) + " is not after the previous one"));
    }
    if (!plain_file_name(fields[1])) {
      return tl::unexpected(
          text_error(where, "file name " + quote_field(fields[1]) + " is not a plain file name"));
    }
    entries.push_back({*t_ns, std::string(fields[1]), line.number});
  }
  return entries;
}

hal::Result<AslCameraSensor> parse_asl_camera_yaml(std::string_view text, std::string_view file_name) {
  if (auto shape = check_yaml_shape(text, file_name); !shape) return tl::unexpected(shape.error());
  try {
    return parse_yaml_document(YAML::Load(std::string(text)), file_name);
  } catch (const YAML::Exception& error) {
    return tl::unexpected(
        text_error({file_name, static_cast<std::size_t>(error.mark.line) + 1}, "YAML: " + error.msg));
  } catch (const std::exception& error) {
    return tl::unexpected(text_error({file_name, 0}, std::string("YAML: ") + error.what()));
  }
}

hal::StereoCalibration stereo_calibration_from_asl(const AslCameraSensor& left,
                                                   const AslCameraSensor& right) {
  hal::StereoCalibration calibration;
  calibration.left = left.intrinsics;
  calibration.right = right.intrinsics;
  calibration.body_from_left = left.body_from_camera;
  calibration.right_from_left = compose(inverse(right.body_from_camera), left.body_from_camera);
  calibration.rectified = left.rectified && right.rectified;
  return calibration;
}

}  // namespace ravon::mocks::dataset
