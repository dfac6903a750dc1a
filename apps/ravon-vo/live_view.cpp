#include "live_view.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/stop_signal.hpp"

namespace ravon::apps {
namespace {

int top_view_size(const LiveViewOptions& options) {
  return std::max(options.image_height, 360);
}

}  // namespace

LiveView::LiveView(LiveViewOptions options)
    : options_(std::move(options)), top_view_(options_.axes, top_view_size(options_)) {}

LiveView::~LiveView() {
  if (open_) cv::destroyWindow(kWindow);
}

void LiveView::keep_overlay(const cv::Mat& overlay) {
  if (!overlay.empty()) {
    overlay.copyTo(last_overlay_);
  } else if (!last_overlay_.empty()) {
    last_overlay_ *= 0.5;  // no images on this frame: the last ones, dimmed
  } else {
    last_overlay_ = cv::Mat::zeros(options_.image_height, options_.image_width, CV_8UC3);
  }
}

void LiveView::render(const PoseRecord& record, const StatusContext& context) {
  top_view_.draw(panel_);
  const int height = std::max(last_overlay_.rows, panel_.rows);
  canvas_.create(height + kStatusHeightPx, last_overlay_.cols + panel_.cols, CV_8UC3);
  canvas_.setTo(cv::Scalar(32, 32, 32));
  last_overlay_.copyTo(canvas_(cv::Rect(0, 0, last_overlay_.cols, last_overlay_.rows)));
  panel_.copyTo(canvas_(cv::Rect(last_overlay_.cols, 0, panel_.cols, panel_.rows)));
  const std::array<std::string, 2> lines = status_text(record, context);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    cv::putText(canvas_, lines[i], {8, height + 18 + 20 * static_cast<int>(i)}, cv::FONT_HERSHEY_SIMPLEX,
                0.45, cv::Scalar(240, 240, 240), 1, cv::LINE_AA);
  }
  if (!open_) {
    // Without highgui's Qt toolbar and status bar: repainting them took a third of the window's time per
    // frame (snapshots are the s key).
    cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
    open_ = true;
  }
  cv::imshow(kWindow, canvas_);
}

void LiveView::handle_keys(int key, const PoseRecord& record) {
  controls_.on_key(key);
  if (!controls_.take_snapshot()) return;
  char name[40];
  std::snprintf(name, sizeof name, "snapshot_%06llu.png", static_cast<unsigned long long>(record.index));
  const std::filesystem::path file = options_.snapshot_folder / name;
  if (cv::imwrite(file.string(), canvas_)) {
    spdlog::info("live view saved to {}", file.string());
  } else {
    spdlog::error("{}: cannot write the snapshot", file.string());
  }
}

void LiveView::show(const PoseRecord& record, const Eigen::Isometry3d& estimate, const cv::Mat& overlay,
                    const std::optional<Eigen::Isometry3d>& wheels,
                    const std::optional<Eigen::Isometry3d>& truth, std::string_view time_health) {
  top_view_.add(estimate, wheels, truth);
  const std::int64_t now = steady_ns();
  const double fps = rate_.add(now);
  if (!repaint_.due(now) && !controls_.paused()) return;
  keep_overlay(overlay);
  StatusContext context{fps, options_.estimator, time_health, controls_.paused()};
  render(record, context);
  handle_keys(cv::waitKey(1), record);
  while (controls_.hold() && !pipeline::stop_requested()) {
    if (!context.paused) {
      context.paused = true;
      render(record, context);
    }
    handle_keys(cv::waitKey(50), record);
  }
}

}  // namespace ravon::apps
