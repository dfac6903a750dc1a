#include "vo/flow_overlay.hpp"

#include <opencv2/imgproc.hpp>

namespace ravon::vo {

void draw_flow_overlay(const cv::Mat& left, const FrameReport& report, cv::Mat& out,
                       const OverlayStyle& style) {
  if (left.channels() == 1) {
    cv::cvtColor(left, out, cv::COLOR_GRAY2BGR);
  } else {
    left.copyTo(out);
  }
  for (const TrackReport& track : report.tracks) {
    const bool rejected = track.classification == TrackClass::kWrongFlow;
    const bool kept = track.classification == TrackClass::kConsistent || track.status == TrackStatus::kInlier;
    if (!rejected && !kept) continue;
    const cv::Scalar& colour = rejected ? style.rejected : style.kept;
    cv::line(out, track.previous, track.current, colour, style.thickness, cv::LINE_8);
    cv::circle(out, track.current, style.dot_radius, colour, cv::FILLED, cv::LINE_8);
  }
}

}  // namespace ravon::vo
