#pragma once
// The live view's top view, redrawn every frame: the fused path, the wheel odometry's path and the truth
// where the source has it, the vehicle's heading and the camera's field of view, on a metre grid fitted to
// everything driven so far. The paths are thinned as they grow (ThinnedPath), so memory and drawing time
// stay bounded however long a live run lasts.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "thinned_path.hpp"
#include "top_view_projection.hpp"

namespace ravon::apps {

// How the poses' frame lies: which two world axes span the ground, and the body's forward and optical axes.
// The vehicle's frame (z up) shows x-y; a camera's (y down, z forward) x-z.
struct LiveTopViewAxes {
  int horizontal = 0, vertical = 1;
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();  // the heading, in the body frame
  Eigen::Vector3d optical = Eigen::Vector3d::UnitX();  // the camera's viewing direction, in the body frame
  double horizontal_fov_rad = 1.0;
};

struct TopViewStyle {
  cv::Scalar background{255, 255, 255}, grid{225, 225, 225}, text{60, 60, 60};
  cv::Scalar estimate{0, 0, 230}, wheels{0, 140, 255}, truth{0, 160, 0};
  cv::Scalar heading{0, 0, 0}, field_of_view{255, 200, 170};
};

class LiveTopView {
 public:
  LiveTopView(const LiveTopViewAxes& axes, int size_px, TopViewStyle style = {});

  // The frame's fused pose, and its wheel-odometry and true poses where it has them. The truth is drawn from
  // where the estimate started: anchored at its first pose, as the estimate and the wheels start at the
  // identity.
  void add(const Eigen::Isometry3d& estimate, const std::optional<Eigen::Isometry3d>& wheels,
           const std::optional<Eigen::Isometry3d>& truth);
  // Draws into `panel` (size_px square, BGR; reallocated only when its size differs).
  void draw(cv::Mat& panel);
  // Where the projection of the last draw put a pose.
  cv::Point pixel_of(const Eigen::Isometry3d& pose) const;

  static constexpr int kMarginPx = 24;
  static constexpr double kMinSpanM = 10;
  static constexpr double kFieldOfViewRangeM = 6;

 private:
  Eigen::Vector2d ground(const Eigen::Vector3d& point) const;
  void draw_path(cv::Mat& panel, const ThinnedPath& path, const std::optional<Eigen::Isometry3d>& last,
                 const cv::Scalar& colour);

  LiveTopViewAxes axes_;
  int size_px_;
  TopViewStyle style_;
  ThinnedPath estimate_path_, wheel_path_, truth_path_;
  std::optional<Eigen::Isometry3d> estimate_, wheels_, truth_, truth_anchor_;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Constant(1e300), hi_ = -lo_;
  TopViewProjection projection_;
  std::vector<cv::Point> points_;  // reused from frame to frame
};

}  // namespace ravon::apps
