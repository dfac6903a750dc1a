#pragma once
// Harris corners spread over the image by a bucket grid. Only buckets that hold fewer features than
// their share are refilled, so surviving tracks are kept and new corners go where tracks ended.
// The response is OpenCV's Harris measure, det(M) - k tr(M)^2 of the 3x3-summed structure tensor, but
// computed from the derivatives the LK pyramid already holds instead of a second Sobel pass.
#include <opencv2/core.hpp>
#include <vector>

#include "vo/image_pyramid.hpp"
#include "vo/params.hpp"

namespace ravon::vo {

class FeatureDetector {
 public:
  FeatureDetector(const DetectorParams& params, cv::Size image_size);

  // Appends new corners to `points` (the existing ones stay first and unchanged) and returns how many
  // were added. New corners keep `min_distance_px` from every point already there.
  int refill(const ImagePyramid& pyramid, std::vector<cv::Point2f>& points);

  // The Harris response of the pyramid's base level (for tests and overlays).
  const cv::Mat& response() const { return response_; }
  void compute_response(const ImagePyramid& pyramid);
  // The corner area of a bucket (inside the image margin).
  cv::Rect bucket_rect(int bucket) const;

  int bucket_of(cv::Point2f p) const;
  int bucket_count() const { return params_.bucket_cols * params_.bucket_rows; }

 private:
  struct Candidate {
    float response;
    cv::Point2f position;
  };
  // Working rows for one thread's response computation.
  struct Scratch {
    std::vector<float> row_sums;  // three rows of horizontally summed Ix^2, IxIy, Iy^2
    std::vector<float> products;  // one row of Ix^2, IxIy, Iy^2
  };
  bool far_from_taken(cv::Point2f p) const;
  void take(cv::Point2f p);
  // Fills response_ over `area` and returns the strongest response inside `max_area` (0 when none is
  // positive).
  float compute_response(const ImagePyramid& pyramid, cv::Rect area, cv::Rect max_area, Scratch& scratch);
  // The response's local maxima above `threshold` in a bucket, the strongest first: enough of them for
  // `wanted` corners and a few spares.
  void shortlist(int bucket, int wanted, float threshold);
  void take_from_shortlist(int bucket, int wanted, std::vector<cv::Point2f>& points);
  // Runs body(bucket) for every bucket that wants corners, bucket rows in parallel. Neighbouring rows'
  // work overlaps by a pixel row, so even and odd rows take turns.
  template <typename Body>
  void for_wanting_buckets(const Body& body);

  static constexpr int kPerCell = 4;
  DetectorParams params_;
  cv::Size size_;
  int cell_cols_ = 0, cell_rows_ = 0;
  cv::Mat response_;
  std::vector<int> bucket_fill_;
  std::vector<int> cell_count_;
  std::vector<cv::Point2f> cell_points_;                   // kPerCell slots per cell
  std::vector<float> bucket_max_;                          // the strongest response in each bucket
  std::vector<std::vector<Candidate>> bucket_candidates_;  // each bucket's shortlist
  std::vector<Scratch> scratch_;                           // one per bucket row
};

}  // namespace ravon::vo
