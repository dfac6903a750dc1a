#pragma once
// Synthetic inputs for the vo tests: textures, rectified stereo rigs, and scenes of known geometry.
#include <Eigen/Geometry>
#include <numbers>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "hal/calibration.hpp"
#include "vo/correspondence.hpp"
#include "vo/stereo_geometry.hpp"

namespace ravon::vo::test {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// A KITTI-like rectified rig, at a smaller size so that tests stay fast.
hal::StereoCalibration rectified_calibration(int width = 640, int height = 240, double baseline = 0.5);
StereoGeometry geometry_of(const hal::StereoCalibration& calibration);

// Smoothed noise with corners everywhere; the same seed gives the same texture.
cv::Mat random_texture(cv::Size size, unsigned seed);

// Shifts an image by (dx, dy) pixels with bilinear interpolation.
cv::Mat shifted(const cv::Mat& image, double dx, double dy);

// A rectified stereo pair of fronto-parallel textured planes: the upper half at depth `far_z`, the
// lower half at `near_z`, seen by a camera at lateral position `camera_x` (metres).
struct PlaneScene {
  cv::Mat far_texture, near_texture;
  double far_z = 20, near_z = 8;
};
void render(const PlaneScene& scene, const StereoGeometry& geometry, double camera_x, cv::Mat& left,
            cv::Mat& right);

// Landmarks seen at t-1 and at t under `motion`, with pixel noise; `outlier_fraction` of them get a
// current observation from an unrelated point. `disparity_bias` is subtracted from every measured
// disparity (the true disparity is the measured one plus the bias).
std::vector<Correspondence> make_correspondences(const StereoGeometry& geometry,
                                                 const Eigen::Isometry3d& motion, int count, double noise_px,
                                                 double outlier_fraction, double disparity_bias,
                                                 unsigned seed);

Eigen::Isometry3d make_motion(double yaw_deg, double pitch_deg, const Eigen::Vector3d& translation);

}  // namespace ravon::vo::test
