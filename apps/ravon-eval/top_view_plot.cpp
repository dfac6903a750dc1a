#include "top_view_plot.hpp"

#include <algorithm>
#include <array>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace ravon::eval {
namespace {

Trajectory anchored(const Trajectory& t) {
  Trajectory out = t;
  if (out.empty()) return out;
  const Eigen::Isometry3d first_inverse = out.front().inverse();
  for (auto& p : out) p = first_inverse * p;
  return out;
}

}  // namespace

hal::Status write_top_view(const std::filesystem::path& file, const Trajectory& estimate_in,
                           const Trajectory& truth_in, const std::string& title,
                           const std::string& reference_label) {
  const Trajectory estimate = anchored(estimate_in), truth = anchored(truth_in);
  const Trajectory& reference = truth.empty() ? estimate : truth;
  if (reference.empty()) return hal::make_error(hal::ErrorCode::kInvalidData, "top view: no poses to draw");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto* t : {&estimate, &truth}) {
    for (const auto& p : *t) {
      lo = lo.cwiseMin(p.translation());
      hi = hi.cwiseMax(p.translation());
    }
  }
  const Eigen::Vector3d ref_extent = [&] {
    Eigen::Vector3d l = Eigen::Vector3d::Constant(1e300), h = -l;
    for (const auto& p : reference) {
      l = l.cwiseMin(p.translation());
      h = h.cwiseMax(p.translation());
    }
    return Eigen::Vector3d(h - l);
  }();
  std::array<int, 3> axes{0, 1, 2};
  std::sort(axes.begin(), axes.end(), [&](int a, int b) { return ref_extent[a] > ref_extent[b]; });
  // A camera frame (z forward, y down) moves mostly along z: view x-z. A vehicle or world frame (z up): x-y.
  const int ax = 0, ay = axes[0] == 2 ? 2 : 1;
  const int size = 800, margin = 60;
  const double span = std::max({hi[ax] - lo[ax], hi[ay] - lo[ay], 0.1});
  const double scale = (size - 2 * margin) / span;
  const double mid_x = 0.5 * (lo[ax] + hi[ax]), mid_y = 0.5 * (lo[ay] + hi[ay]);
  auto pixel = [&](const Eigen::Isometry3d& p) {
    return cv::Point(static_cast<int>(size / 2.0 + (p.translation()[ax] - mid_x) * scale),
                     static_cast<int>(size / 2.0 - (p.translation()[ay] - mid_y) * scale));
  };
  cv::Mat image(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  // A 1 m / 10 m grid, whichever gives a readable spacing.
  const double grid = span > 40 ? 10.0 : (span > 4 ? 1.0 : 0.1);
  for (double g = std::floor(lo[ax] / grid) * grid; g <= hi[ax]; g += grid) {
    const int x = static_cast<int>(size / 2.0 + (g - mid_x) * scale);
    cv::line(image, {x, 0}, {x, size}, cv::Scalar(235, 235, 235));
  }
  for (double g = std::floor(lo[ay] / grid) * grid; g <= hi[ay]; g += grid) {
    const int y = static_cast<int>(size / 2.0 - (g - mid_y) * scale);
    cv::line(image, {0, y}, {size, y}, cv::Scalar(235, 235, 235));
  }
  auto draw = [&](const Trajectory& t, const cv::Scalar& colour) {
    std::vector<cv::Point> points;
    for (const auto& p : t) points.push_back(pixel(p));
    if (!points.empty()) cv::polylines(image, points, false, colour, 2, cv::LINE_AA);
  };
  draw(truth, cv::Scalar(0, 160, 0));
  draw(estimate, cv::Scalar(200, 60, 0));
  const char* names = "xyz";
  cv::putText(image, title, {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (!truth.empty()) {
    cv::putText(image, reference_label, {10, size - 35}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 160, 0),
                1, cv::LINE_AA);
  }
  cv::putText(image, "estimate", {10, size - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(200, 60, 0), 1,
              cv::LINE_AA);
  const std::string axes_text = std::string("horizontal: ") + names[ax] + ", vertical: " + names[ay] +
                                ", grid " + cv::format("%g", grid) + " m";
  cv::putText(image, axes_text, {size - 330, size - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  if (!cv::imwrite(file.string(), image)) {
    return hal::make_error(hal::ErrorCode::kIo, file.string() + ": cannot write the PNG");
  }
  return {};
}

}  // namespace ravon::eval
