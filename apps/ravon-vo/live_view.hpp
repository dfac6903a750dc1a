#pragma once
// The live window (OpenCV highgui): the flow overlay, the top view beside it and the status line under
// both, drawn on the output thread, never on the VO's: every pose goes into the top view, and the window
// repaints with the newest at most at a display's rate (RepaintLimit). Keys: LiveControls.
#include <filesystem>
#include <optional>
#include <string_view>

#include "live_controls.hpp"
#include "live_top_view.hpp"
#include "repaint_limit.hpp"
#include "status_text.hpp"

namespace ravon::apps {

struct LiveViewOptions {
  std::filesystem::path snapshot_folder;  // snapshot_<frame>.png
  LiveTopViewAxes axes;
  vo::Estimator estimator = vo::Estimator::kTwoFrame;
  int image_width = 640, image_height = 480;  // the overlay's size until the first image comes
};

class LiveView {
 public:
  static constexpr const char* kWindow = "ravon-vo";
  static constexpr int kStatusHeightPx = 46;

  explicit LiveView(LiveViewOptions options);
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  // The frame's fused pose, wheel and true poses in the top view's frame (LiveTopViewAxes), and its flow
  // overlay (empty on a frame without images: the last one stays, dimmed). Returns once the keys are handled:
  // while paused, only when resumed, stepped or stopped by a signal.
  void show(const PoseRecord& record, const Eigen::Isometry3d& estimate, const cv::Mat& overlay,
            const std::optional<Eigen::Isometry3d>& wheels, const std::optional<Eigen::Isometry3d>& truth,
            std::string_view time_health);

  // The window's picture as last shown.
  const cv::Mat& canvas() const { return canvas_; }

 private:
  void keep_overlay(const cv::Mat& overlay);
  void render(const PoseRecord& record, const StatusContext& context);
  void handle_keys(int key, const PoseRecord& record);

  LiveViewOptions options_;
  LiveControls controls_;
  LiveTopView top_view_;
  FrameRate rate_;
  RepaintLimit repaint_;
  cv::Mat last_overlay_, panel_, canvas_;
  bool open_ = false;
};

}  // namespace ravon::apps
