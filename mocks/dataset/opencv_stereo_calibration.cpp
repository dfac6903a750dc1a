#include "mocks/dataset/opencv_stereo_calibration.hpp"

#include <cmath>
#include <exception>
#include <opencv2/core.hpp>
#include <string>

#include "mocks/dataset/text.hpp"
#include "mocks/dataset/transform_math.hpp"

namespace ravon::mocks::dataset {
namespace {

hal::Error key_error(std::string_view file_name, std::string_view key, std::string_view what) {
  return text_error({file_name, 0}, std::string(key) + ": " + std::string(what));
}

// The !!opencv-matrix under `key`, as doubles and all finite. Its rows, cols and data are checked before
// OpenCV reads it, so that a corrupt size cannot make it allocate gigabytes.
hal::Result<cv::Mat> decode_matrix(const cv::FileStorage& storage, const char* key,
                                   std::string_view file_name) {
  constexpr int kMaxSide = 16;
  const cv::FileNode node = storage[key];
  if (node.empty()) return tl::unexpected(key_error(file_name, key, "missing"));
  const cv::FileNode rows = node["rows"];
  const cv::FileNode cols = node["cols"];
  const cv::FileNode data = node["data"];
  if (!node.isMap() || !rows.isInt() || !cols.isInt() || !data.isSeq()) {
    return tl::unexpected(key_error(file_name, key, "not a !!opencv-matrix with rows, cols and data"));
  }
  const int row_count = static_cast<int>(rows);
  const int col_count = static_cast<int>(cols);
  if (row_count < 1 || col_count < 1 || row_count > kMaxSide || col_count > kMaxSide ||
      data.size() != static_cast<std::size_t>(row_count * col_count)) {
    return tl::unexpected(key_error(file_name, key,
                                    "rows " + std::to_string(row_count) + " x cols " +
                                        std::to_string(col_count) + " does not fit its " +
                                        std::to_string(data.size()) + " values"));
  }
  cv::Mat matrix;
  try {
    node >> matrix;
  } catch (const cv::Exception& error) {
    return tl::unexpected(key_error(file_name, key, std::string("not a matrix: ") + error.err));
  }
  if (matrix.empty() || matrix.channels() != 1) {
    return tl::unexpected(key_error(file_name, key, "not a single-channel !!opencv-matrix"));
  }
  matrix.convertTo(matrix, CV_64F);
  if (!cv::checkRange(matrix)) return tl::unexpected(key_error(file_name, key, "holds NaN or infinity"));
  return matrix;
}

// The matrix under `key`, which must be `rows` x `cols`.
hal::Result<cv::Mat> read_matrix(const cv::FileStorage& storage, const char* key, int rows, int cols,
                                 std::string_view file_name) {
  auto matrix = decode_matrix(storage, key, file_name);
  if (!matrix) return matrix;
  if (matrix->rows != rows || matrix->cols != cols) {
    return tl::unexpected(key_error(file_name, key,
                                    "expected " + std::to_string(rows) + "x" + std::to_string(cols) +
                                        ", found " + std::to_string(matrix->rows) + "x" +
                                        std::to_string(matrix->cols)));
  }
  return matrix;
}

hal::Result<int> read_size(const cv::FileStorage& storage, const char* key, std::string_view file_name) {
  const cv::FileNode node = storage[key];
  if (node.empty()) return tl::unexpected(key_error(file_name, key, "missing"));
  if (!node.isInt()) return tl::unexpected(key_error(file_name, key, "expected an integer"));
  const int value = static_cast<int>(node);
  if (value <= 0) return tl::unexpected(key_error(file_name, key, "must be positive"));
  return value;
}

hal::Result<hal::CameraIntrinsics> read_camera(const cv::FileStorage& storage, const char* k_key,
                                               const char* d_key, int width, int height,
                                               std::string_view file_name) {
  auto k = read_matrix(storage, k_key, 3, 3, file_name);
  if (!k) return tl::unexpected(k.error());
  auto d_matrix = decode_matrix(storage, d_key, file_name);
  if (!d_matrix) return tl::unexpected(d_matrix.error());
  const cv::Mat& d = *d_matrix;
  if ((d.rows != 1 && d.cols != 1) || (d.total() != 4 && d.total() != 5)) {
    return tl::unexpected(key_error(file_name, d_key, "expected 4 or 5 coefficients k1 k2 p1 p2 [k3]"));
  }

  const cv::Mat& m = *k;
  if (!(m.at<double>(0, 0) > 0 && m.at<double>(1, 1) > 0)) {
    return tl::unexpected(key_error(file_name, k_key, "focal lengths must be positive"));
  }
  if (m.at<double>(1, 0) != 0 || m.at<double>(2, 0) != 0 || m.at<double>(2, 1) != 0 ||
      m.at<double>(2, 2) != 1) {
    return tl::unexpected(key_error(file_name, k_key, "not a camera matrix [fx s cx; 0 fy cy; 0 0 1]"));
  }
  hal::CameraIntrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fx = m.at<double>(0, 0);
  intrinsics.fy = m.at<double>(1, 1);
  intrinsics.cx = m.at<double>(0, 2);
  intrinsics.cy = m.at<double>(1, 2);
  bool any_distortion = false;
  for (std::size_t i = 0; i < d.total(); ++i) {
    intrinsics.distortion[i] = d.at<double>(static_cast<int>(i));
    any_distortion = any_distortion || intrinsics.distortion[i] != 0;
  }
  intrinsics.model = any_distortion ? hal::DistortionModel::kRadialTangential : hal::DistortionModel::kNone;
  return intrinsics;
}

hal::Result<hal::StereoCalibration> parse_storage(const cv::FileStorage& storage,
                                                  std::string_view file_name) {
  auto width = read_size(storage, "image_width", file_name);
  if (!width) return tl::unexpected(width.error());
  auto height = read_size(storage, "image_height", file_name);
  if (!height) return tl::unexpected(height.error());
  hal::StereoCalibration calibration;
  auto left = read_camera(storage, "K1", "D1", *width, *height, file_name);
  if (!left) return tl::unexpected(left.error());
  auto right = read_camera(storage, "K2", "D2", *width, *height, file_name);
  if (!right) return tl::unexpected(right.error());
  calibration.left = *left;
  calibration.right = *right;

  auto r = read_matrix(storage, "R", 3, 3, file_name);
  if (!r) return tl::unexpected(r.error());
  auto t = read_matrix(storage, "T", 3, 1, file_name);
  if (!t) {
    auto row = read_matrix(storage, "T", 1, 3, file_name);
    if (!row) return tl::unexpected(t.error());
    t = row->t();
  }
  for (int i = 0; i < 9; ++i) calibration.right_from_left.rotation[i] = r->at<double>(i / 3, i % 3);
  for (int i = 0; i < 3; ++i) calibration.right_from_left.translation[i] = t->at<double>(i);
  if (auto problem = rotation_problem(calibration.right_from_left.rotation)) {
    return tl::unexpected(key_error(file_name, "R", *problem));
  }
  if (!storage["T_body_left"].empty()) {
    auto body = read_matrix(storage, "T_body_left", 4, 4, file_name);
    if (!body) return tl::unexpected(body.error());
    if (body->at<double>(3, 0) != 0 || body->at<double>(3, 1) != 0 || body->at<double>(3, 2) != 0 ||
        body->at<double>(3, 3) != 1) {
      return tl::unexpected(key_error(file_name, "T_body_left", "the last row must be [0, 0, 0, 1]"));
    }
    calibration.body_from_left = transform_from_rows(body->ptr<double>());
    if (auto problem = rotation_problem(calibration.body_from_left.rotation)) {
      return tl::unexpected(key_error(file_name, "T_body_left", *problem));
    }
  }
  calibration.rectified = false;
  return calibration;
}

}  // namespace

hal::Result<hal::StereoCalibration> parse_opencv_stereo_calibration(std::string_view text,
                                                                    std::string_view file_name) {
  if (text.empty()) return tl::unexpected(text_error({file_name, 0}, "empty file"));
  if (auto shape = check_yaml_shape(text, file_name); !shape) return tl::unexpected(shape.error());
  try {
    const cv::FileStorage storage(std::string(text), cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!storage.isOpened())
      return tl::unexpected(text_error({file_name, 0}, "not a cv::FileStorage document"));
    return parse_storage(storage, file_name);
  } catch (const cv::Exception& error) {
    return tl::unexpected(text_error({file_name, 0}, "cannot parse: " + error.err));
  } catch (const std::exception& error) {  // cv::FileStorage also lets std::length_error and the like out
    return tl::unexpected(text_error({file_name, 0}, std::string("cannot parse: ") + error.what()));
  }
}

hal::Result<hal::StereoCalibration> load_opencv_stereo_calibration(const std::filesystem::path& file) {
  auto text = read_text_file(file);
  if (!text) return tl::unexpected(text.error());
  return parse_opencv_stereo_calibration(*text, file.string());
}

}  // namespace ravon::mocks::dataset
