#include "live_top_view.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

namespace ravon::apps {

LiveTopView::LiveTopView(const LiveTopViewAxes& axes, int size_px, TopViewStyle style)
    : axes_(axes),
      size_px_(size_px),
      style_(style),
      projection_(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), size_px, kMarginPx, kMinSpanM) {
  points_.reserve(4096);
}

Eigen::Vector2d LiveTopView::ground(const Eigen::Vector3d& point) const {
  return {point[axes_.horizontal], point[axes_.vertical]};
}

void LiveTopView::add(const Eigen::Isometry3d& estimate, const std::optional<Eigen::Isometry3d>& wheels,
                      const std::optional<Eigen::Isometry3d>& truth) {
  const auto grow = [&](const Eigen::Isometry3d& pose) {
    lo_ = lo_.cwiseMin(ground(pose.translation()));
    hi_ = hi_.cwiseMax(ground(pose.translation()));
  };
  estimate_path_.add(estimate);
  estimate_ = estimate;
  grow(estimate);
  if (wheels) {
    wheel_path_.add(*wheels);
    wheels_ = wheels;
    grow(*wheels);
  }
  if (truth) {
    if (!truth_anchor_) truth_anchor_ = truth->inverse();
    truth_ = *truth_anchor_ * *truth;
    truth_path_.add(*truth_);
    grow(*truth_);
  }
}

cv::Point LiveTopView::pixel_of(const Eigen::Isometry3d& pose) const {
  return projection_.pixel(ground(pose.translation()));
}

void LiveTopView::draw_path(cv::Mat& panel, const ThinnedPath& path,
                            const std::optional<Eigen::Isometry3d>& last, const cv::Scalar& colour) {
  points_.clear();
  for (const Eigen::Isometry3d& pose : path.view()) points_.push_back(pixel_of(pose));
  if (last) points_.push_back(pixel_of(*last));
  if (points_.size() >= 2) cv::polylines(panel, points_, false, colour, 2, cv::LINE_AA);
}

void LiveTopView::draw(cv::Mat& panel) {
  panel.create(size_px_, size_px_, CV_8UC3);
  panel.setTo(style_.background);
  if (!estimate_) return;
  const Eigen::Isometry3d& now = *estimate_;
  const auto along = [&](const Eigen::Vector3d& body_direction) {
    const Eigen::Vector2d d = ground(now.linear() * body_direction);
    return d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(1, 0);
  };
  const auto rotated = [](const Eigen::Vector2d& d, double angle) {
    return Eigen::Vector2d(std::cos(angle) * d.x() - std::sin(angle) * d.y(),
                           std::sin(angle) * d.x() + std::cos(angle) * d.y());
  };
  const Eigen::Vector2d here = ground(now.translation());
  const Eigen::Vector2d optical = along(axes_.optical);
  const double half = 0.5 * axes_.horizontal_fov_rad;
  const Eigen::Vector2d wedge[3] = {here, here + kFieldOfViewRangeM * rotated(optical, half),
                                    here + kFieldOfViewRangeM * rotated(optical, -half)};
  // Fitted to the paths and to what the camera sees now, so the field of view is never cut off at an edge.
  Eigen::Vector2d lo = lo_, hi = hi_;
  for (const Eigen::Vector2d& corner : wedge) {
    lo = lo.cwiseMin(corner);
    hi = hi.cwiseMax(corner);
  }
  projection_ = TopViewProjection(lo, hi, size_px_, kMarginPx, kMinSpanM);
  const double metres = size_px_ / projection_.pixels_per_metre();
  const double grid = metres > 100 ? 50.0 : (metres > 20 ? 10.0 : 1.0);
  const cv::Point origin = projection_.pixel(Eigen::Vector2d::Zero());
  const int step = std::max(1, cvRound(grid * projection_.pixels_per_metre()));
  for (int x = origin.x % step; x < size_px_; x += step) cv::line(panel, {x, 0}, {x, size_px_}, style_.grid);
  for (int y = origin.y % step; y < size_px_; y += step) cv::line(panel, {0, y}, {size_px_, y}, style_.grid);
  const cv::Point wedge_px[3] = {projection_.pixel(wedge[0]), projection_.pixel(wedge[1]),
                                 projection_.pixel(wedge[2])};
  cv::fillConvexPoly(panel, wedge_px, 3, style_.field_of_view, cv::LINE_AA);

  draw_path(panel, truth_path_, truth_, style_.truth);
  draw_path(panel, wheel_path_, wheels_, style_.wheels);
  draw_path(panel, estimate_path_, estimate_, style_.estimate);
  const Eigen::Vector2d tip = here + 0.12 * metres * along(axes_.forward);
  cv::arrowedLine(panel, projection_.pixel(here), projection_.pixel(tip), style_.heading, 2, cv::LINE_AA, 0,
                  0.3);

  const auto label = [&](const std::string& text, int row, const cv::Scalar& colour) {
    cv::putText(panel, text, {8, 16 + 16 * row}, cv::FONT_HERSHEY_SIMPLEX, 0.42, colour, 1, cv::LINE_AA);
  };
  label("fused", 0, style_.estimate);
  if (wheels_) label("wheels", 1, style_.wheels);
  if (truth_) label("truth", wheels_ ? 2 : 1, style_.truth);
  cv::putText(panel, cv::format("grid %g m", grid), {8, size_px_ - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.42,
              style_.text, 1, cv::LINE_AA);
}

}  // namespace ravon::apps
