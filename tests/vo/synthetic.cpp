#include "synthetic.hpp"

#include <opencv2/imgproc.hpp>

namespace ravon::vo::test {

hal::StereoCalibration rectified_calibration(int width, int height, double baseline) {
  hal::StereoCalibration c;
  const double f = 0.9 * width;
  c.left = {width, height, f, f, width / 2.0, height / 2.0, hal::DistortionModel::kNone, {}};
  c.right = c.left;
  c.right_from_left.translation = {-baseline, 0, 0};
  c.rectified = true;
  return c;
}

StereoGeometry geometry_of(const hal::StereoCalibration& c) {
  StereoGeometry g;
  g.fx = c.left.fx;
  g.fy = c.left.fy;
  g.cx = c.left.cx;
  g.cy = c.left.cy;
  g.baseline = -c.right_from_left.translation[0];
  g.width = c.left.width;
  g.height = c.left.height;
  return g;
}

cv::Mat random_texture(cv::Size size, unsigned seed) {
  cv::Mat noise(size, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, cv::Size(0, 0), 2.0);
  cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
  cv::Mat out;
  smooth.convertTo(out, CV_8U);
  return out;
}

cv::Mat shifted(const cv::Mat& image, double dx, double dy) {
  const cv::Matx23d m(1, 0, dx, 0, 1, dy);
  cv::Mat out;
  cv::warpAffine(image, out, m, image.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
  return out;
}

void render(const PlaneScene& scene, const StereoGeometry& g, double camera_x, cv::Mat& left,
            cv::Mat& right) {
  const int half = g.height / 2;
  left.create(g.height, g.width, CV_8U);
  right.create(g.height, g.width, CV_8U);
  auto draw = [&](const cv::Mat& texture, double z, int row0, int row1) {
    const double left_shift = -g.fx * camera_x / z;
    const double right_shift = -g.fx * (camera_x + g.baseline) / z;
    shifted(texture, left_shift, 0).rowRange(row0, row1).copyTo(left.rowRange(row0, row1));
    shifted(texture, right_shift, 0).rowRange(row0, row1).copyTo(right.rowRange(row0, row1));
  };
  draw(scene.far_texture, scene.far_z, 0, half);
  draw(scene.near_texture, scene.near_z, half, g.height);
}

std::vector<Correspondence> make_correspondences(const StereoGeometry& g, const Eigen::Isometry3d& motion,
                                                 int count, double noise_px, double outlier_fraction,
                                                 double disparity_bias, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, g.width), v(0, g.height),
      depth(3 * g.baseline, 60 * g.baseline);
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> noise(0, noise_px);
  std::vector<Correspondence> out;
  while (static_cast<int>(out.size()) < count) {
    // One draw per statement: the order of evaluation of function arguments is unspecified (gcc and
    // clang differ), and the data must not depend on the compiler.
    const double z = depth(rng);
    const double pv = v(rng);
    const double pu = u(rng);
    const Eigen::Vector3d p((pu - g.cx) * z / g.fx, (pv - g.cy) * z / g.fy, z);
    Eigen::Vector3d q = motion * p;
    if (unit(rng) < outlier_fraction) {
      const double zq = depth(rng);
      const double qv = v(rng);
      const double qu = u(rng);
      q = Eigen::Vector3d((qu - g.cx) * zq / g.fx, (qv - g.cy) * zq / g.fy, zq);
    }
    if (q.z() <= 0) continue;
    Correspondence c;
    c.previous = g.project(p, disparity_bias);
    c.current = g.project(q, disparity_bias);
    const bool inside =
        c.current.u_left >= 0 && c.current.u_left < g.width && c.current.v >= 0 && c.current.v < g.height;
    if (!inside) continue;
    for (StereoObservation* o : {&c.previous, &c.current}) {
      o->u_left += noise(rng);
      o->v += noise(rng);
      o->u_right += noise(rng);
    }
    c.previous_point = g.triangulate(c.previous, 0);
    c.current_point = g.triangulate(c.current, 0);
    if (c.previous_point.z() <= 0 || c.current_point.z() <= 0) continue;
    c.weight = 1.0 / (c.previous_point.z() * c.previous_point.z());
    c.track = static_cast<std::uint32_t>(out.size());
    out.push_back(c);
  }
  return out;
}

Eigen::Isometry3d make_motion(double yaw_deg, double pitch_deg, const Eigen::Vector3d& translation) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  const double k = 1.0 / kDegPerRad;
  m.linear() = (Eigen::AngleAxisd(yaw_deg * k, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(pitch_deg * k, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  m.translation() = translation;
  return m;
}

}  // namespace ravon::vo::test
