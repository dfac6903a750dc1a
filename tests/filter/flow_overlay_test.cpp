#include "vo/flow_overlay.hpp"

#include <gtest/gtest.h>

namespace {

using namespace ravon::vo;

TEST(FlowOverlay, DrawsKeptFlowBlueAndWrongFlowYellow) {
  const cv::Mat left(100, 200, CV_8UC1, cv::Scalar(128));
  FrameReport report;
  report.tracks.push_back({{20, 20}, {40, 20}, TrackStatus::kInlier, TrackClass::kConsistent});
  report.tracks.push_back({{20, 80}, {40, 80}, TrackStatus::kFiltered, TrackClass::kWrongFlow});
  report.tracks.push_back({{150, 50}, {170, 50}, TrackStatus::kLost, TrackClass::kUnclassified});
  cv::Mat out;
  const OverlayStyle style;
  draw_flow_overlay(left, report, out, style);
  ASSERT_EQ(out.type(), CV_8UC3);
  const auto as_vec = [](const cv::Scalar& s) {
    return cv::Vec3b(static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2]));
  };
  EXPECT_EQ(out.at<cv::Vec3b>(20, 30), as_vec(style.kept));
  EXPECT_EQ(out.at<cv::Vec3b>(80, 30), as_vec(style.rejected));
  EXPECT_EQ(out.at<cv::Vec3b>(50, 160), cv::Vec3b(128, 128, 128));  // a lost track is not drawn
}

}  // namespace
