#include "vo/rectifier.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace ravon::vo {
namespace {

hal::Status check_intrinsics(const hal::CameraIntrinsics& cam, const char* name) {
  auto fail = [name](const std::string& what) {
    return hal::make_error(hal::ErrorCode::kConfig, std::string("stereo calibration: ") + name + "." + what);
  };
  if (cam.width <= 0 || cam.height <= 0) return fail("width/height must be positive");
  for (double v : {cam.fx, cam.fy, cam.cx, cam.cy}) {
    if (!std::isfinite(v)) return fail("fx/fy/cx/cy is not a finite number");
  }
  if (cam.fx <= 0 || cam.fy <= 0) return fail("fx/fy must be positive");
  for (double v : cam.distortion) {
    if (!std::isfinite(v)) return fail("distortion holds a value that is not finite");
  }
  return {};
}

bool all_finite(const hal::RigidTransform& t) {
  for (double v : t.rotation) {
    if (!std::isfinite(v)) return false;
  }
  for (double v : t.translation) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

cv::Matx33d camera_matrix(const hal::CameraIntrinsics& c) {
  return {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1};
}

cv::Mat distortion(const hal::CameraIntrinsics& c) {
  if (c.model == hal::DistortionModel::kNone) return cv::Mat::zeros(1, 5, CV_64F);
  return cv::Mat(1, 5, CV_64F, const_cast<double*>(c.distortion.data())).clone();
}

}  // namespace

hal::Result<Rectifier> Rectifier::create(const hal::StereoCalibration& calibration) {
  if (auto ok = check_intrinsics(calibration.left, "left"); !ok) return tl::unexpected(ok.error());
  if (auto ok = check_intrinsics(calibration.right, "right"); !ok) return tl::unexpected(ok.error());
  if (!all_finite(calibration.right_from_left) || !all_finite(calibration.body_from_left)) {
    return hal::make_error(
        hal::ErrorCode::kConfig,
        "stereo calibration: right_from_left/body_from_left holds a value that is not finite");
  }
  if (calibration.left.width != calibration.right.width ||
      calibration.left.height != calibration.right.height) {
    return hal::make_error(hal::ErrorCode::kConfig, "stereo calibration: left and right image sizes differ");
  }
  const auto& t = calibration.right_from_left.translation;
  const double baseline = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  if (!(baseline > 1e-6)) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "stereo calibration: right_from_left.translation (baseline) is zero");
  }

  Rectifier r;
  const auto& left = calibration.left;
  r.geometry_.width = left.width;
  r.geometry_.height = left.height;
  if (calibration.rectified) {
    if (t[0] >= 0 || std::abs(t[1]) > 1e-3 * baseline || std::abs(t[2]) > 1e-3 * baseline) {
      return hal::make_error(hal::ErrorCode::kConfig,
                             "stereo calibration: marked rectified, but right_from_left.translation is not "
                             "(-baseline, 0, 0)");
    }
    if (std::abs(left.fx - calibration.right.fx) > 1e-6 * left.fx ||
        std::abs(left.cy - calibration.right.cy) > 1e-3) {
      return hal::make_error(hal::ErrorCode::kConfig,
                             "stereo calibration: marked rectified, but left and right fx/cy differ");
    }
    r.geometry_.fx = left.fx;
    r.geometry_.fy = left.fy;
    r.geometry_.cx = left.cx;
    r.geometry_.cy = left.cy;
    r.geometry_.baseline = baseline;
    r.geometry_.disparity_shift = calibration.right.cx - left.cx;
    return r;
  }

  const cv::Size size(left.width, left.height);
  const auto& rot = calibration.right_from_left.rotation;
  const cv::Matx33d rotation(rot[0], rot[1], rot[2], rot[3], rot[4], rot[5], rot[6], rot[7], rot[8]);
  const cv::Vec3d translation(t[0], t[1], t[2]);
  cv::Mat r1, r2, p1, p2, q;
  const cv::Mat k1(camera_matrix(left)), k2(camera_matrix(calibration.right));
  const cv::Mat d1 = distortion(left), d2 = distortion(calibration.right);
  cv::stereoRectify(k1, d1, k2, d2, size, rotation, translation, r1, r2, p1, p2, q, cv::CALIB_ZERO_DISPARITY,
                    0, size);
  r.geometry_.fx = p1.at<double>(0, 0);
  r.geometry_.fy = p1.at<double>(1, 1);
  r.geometry_.cx = p1.at<double>(0, 2);
  r.geometry_.cy = p1.at<double>(1, 2);
  r.geometry_.baseline = -p2.at<double>(0, 3) / p2.at<double>(0, 0);
  if (!(r.geometry_.baseline > 0) || !std::isfinite(r.geometry_.fx)) {
    return hal::make_error(
        hal::ErrorCode::kConfig,
        "stereo calibration: rectification failed (the right camera must lie to the left's right)");
  }
  cv::initUndistortRectifyMap(k1, d1, r1, p1, size, CV_16SC2, r.map_left_x_, r.map_left_y_);
  cv::initUndistortRectifyMap(k2, d2, r2, p2, size, CV_16SC2, r.map_right_x_, r.map_right_y_);
  Eigen::Matrix3d rect_from_raw;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rect_from_raw(i, j) = r1.at<double>(i, j);
  }
  r.left_raw_from_rectified_.linear() = rect_from_raw.transpose();
  return r;
}

void Rectifier::rectify(const cv::Mat& left_raw, const cv::Mat& right_raw, cv::Mat& left,
                        cv::Mat& right) const {
  if (passes_through()) {
    left = left_raw;
    right = right_raw;
    return;
  }
  cv::remap(left_raw, left, map_left_x_, map_left_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::remap(right_raw, right, map_right_x_, map_right_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

}  // namespace ravon::vo
