#include "vo/feature_detector.hpp"

#include <algorithm>

#include "vo/parallel_chunks.hpp"

namespace ravon::vo {

FeatureDetector::FeatureDetector(const DetectorParams& params, cv::Size image_size)
    : params_(params), size_(image_size) {
  params_.min_distance_px = std::max(1, params_.min_distance_px);
  cell_cols_ = size_.width / params_.min_distance_px + 1;
  cell_rows_ = size_.height / params_.min_distance_px + 1;
  bucket_fill_.resize(static_cast<std::size_t>(bucket_count()));
  cell_count_.resize(static_cast<std::size_t>(cell_cols_ * cell_rows_));
  cell_points_.resize(cell_count_.size() * kPerCell);
  bucket_max_.resize(bucket_fill_.size());
  bucket_candidates_.resize(bucket_fill_.size());
  for (int b = 0; b < bucket_count(); ++b) {
    bucket_candidates_[static_cast<std::size_t>(b)].reserve(
        static_cast<std::size_t>(bucket_rect(b).area() / 4 + 1));
  }
  response_ = cv::Mat::zeros(size_, CV_32F);
  scratch_.resize(static_cast<std::size_t>(params_.bucket_rows));
  for (Scratch& scratch : scratch_) {
    scratch.row_sums.resize(static_cast<std::size_t>(9 * size_.width));
    scratch.products.resize(static_cast<std::size_t>(3 * size_.width));
  }
}

void FeatureDetector::compute_response(const ImagePyramid& pyramid) {
  response_.setTo(0);
  const cv::Rect all(0, 0, size_.width, size_.height);
  compute_response(pyramid, all, all, scratch_.front());
}

float FeatureDetector::compute_response(const ImagePyramid& pyramid, cv::Rect area, cv::Rect max_area,
                                        Scratch& scratch) {
  // The pyramid stores image and derivative levels interleaved; [1] holds level 0's (Ix, Iy) as CV_16SC2.
  const cv::Mat& derivatives = pyramid.levels()[1];
  // Rows and columns one beyond `area` feed its 3x3 sums; the outermost image pixels stay 0.
  const int x0 = std::max(0, area.x - 1), x1 = std::min(size_.width, area.x + area.width + 1);
  const int y0 = std::max(0, area.y - 1), y1 = std::min(size_.height, area.y + area.height + 1);
  if (y1 - y0 < 3 || x1 - x0 < 3) return 0;
  const int n = x1 - x0;
  const float k = static_cast<float>(params_.harris_k);
  // Per row: the tensor products, then their horizontal 3-sums (plain loops, so they vectorise: see
  // cmake/RavonTargetDefaults.cmake for GCC).
  auto sum_row = [&](int y, float* out) {
    const short* d = derivatives.ptr<short>(y) + 2 * x0;
    float* xx = scratch.products.data();
    float* xy = xx + n;
    float* yy = xy + n;
    for (int i = 0; i < n; ++i) {
      const float ix = d[2 * i], iy = d[2 * i + 1];
      xx[i] = ix * ix;
      xy[i] = ix * iy;
      yy[i] = iy * iy;
    }
    for (int c = 0; c < 3; ++c) {
      const float* in = scratch.products.data() + c * n;
      float* o = out + c * n;
      for (int i = 1; i < n - 1; ++i) o[i] = in[i - 1] + in[i] + in[i + 1];
    }
  };
  float strongest = 0;
  const std::size_t stride = static_cast<std::size_t>(3 * n);
  auto row = [&](int y) { return scratch.row_sums.data() + static_cast<std::size_t>(y % 3) * stride; };
  sum_row(y0, row(y0));
  sum_row(y0 + 1, row(y0 + 1));
  for (int y = y0 + 1; y < y1 - 1; ++y) {
    sum_row(y + 1, row(y + 1));
    const float* r0 = row(y - 1);
    const float* r1 = row(y);
    const float* r2 = row(y + 1);
    float* out = response_.ptr<float>(y) + x0;
    for (int i = 1; i < n - 1; ++i) {
      const float sa = r0[i] + r1[i] + r2[i];
      const float sb = r0[i + n] + r1[i + n] + r2[i + n];
      const float sc = r0[i + 2 * n] + r1[i + 2 * n] + r2[i + 2 * n];
      const float trace = sa + sc;
      out[i] = sa * sc - sb * sb - k * trace * trace;
    }
    // The strongest response inside `area`, in a separate pass so that the loop above stays vectorised.
    if (y >= max_area.y && y < max_area.y + max_area.height) {
      const int first = std::max(1, max_area.x - x0),
                last = std::min(n - 1, max_area.x + max_area.width - x0);
      for (int i = first; i < last; ++i) strongest = std::max(strongest, out[i]);
    }
  }
  return strongest;
}

int FeatureDetector::bucket_of(cv::Point2f p) const {
  const int col = std::clamp(
      static_cast<int>(p.x * static_cast<float>(params_.bucket_cols) / static_cast<float>(size_.width)), 0,
      params_.bucket_cols - 1);
  const int row = std::clamp(
      static_cast<int>(p.y * static_cast<float>(params_.bucket_rows) / static_cast<float>(size_.height)), 0,
      params_.bucket_rows - 1);
  return row * params_.bucket_cols + col;
}

cv::Rect FeatureDetector::bucket_rect(int bucket) const {
  const int col = bucket % params_.bucket_cols, row = bucket / params_.bucket_cols;
  const int border = std::max(params_.border_px, 1);
  const int x0 = std::max(border, col * size_.width / params_.bucket_cols);
  const int x1 = std::min(size_.width - border, (col + 1) * size_.width / params_.bucket_cols);
  const int y0 = std::max(border, row * size_.height / params_.bucket_rows);
  const int y1 = std::min(size_.height - border, (row + 1) * size_.height / params_.bucket_rows);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

bool FeatureDetector::far_from_taken(cv::Point2f p) const {
  const int cx = static_cast<int>(p.x) / params_.min_distance_px;
  const int cy = static_cast<int>(p.y) / params_.min_distance_px;
  const float min_d2 = static_cast<float>(params_.min_distance_px * params_.min_distance_px);
  for (int y = std::max(0, cy - 1); y <= std::min(cell_rows_ - 1, cy + 1); ++y) {
    for (int x = std::max(0, cx - 1); x <= std::min(cell_cols_ - 1, cx + 1); ++x) {
      const int cell = y * cell_cols_ + x;
      for (int k = 0; k < cell_count_[cell]; ++k) {
        const cv::Point2f d = cell_points_[static_cast<std::size_t>(cell * kPerCell + k)] - p;
        if (d.dot(d) < min_d2) return false;
      }
    }
  }
  return true;
}

void FeatureDetector::take(cv::Point2f p) {
  const int cx = std::clamp(static_cast<int>(p.x) / params_.min_distance_px, 0, cell_cols_ - 1);
  const int cy = std::clamp(static_cast<int>(p.y) / params_.min_distance_px, 0, cell_rows_ - 1);
  const int cell = cy * cell_cols_ + cx;
  if (cell_count_[cell] < kPerCell)
    cell_points_[static_cast<std::size_t>(cell * kPerCell + cell_count_[cell]++)] = p;
}

void FeatureDetector::shortlist(int bucket, int wanted, float threshold) {
  const cv::Rect area = bucket_rect(bucket);
  const int x0 = area.x, x1 = area.x + area.width, y0 = area.y, y1 = area.y + area.height;
  std::vector<Candidate>& candidates = bucket_candidates_[static_cast<std::size_t>(bucket)];
  candidates.clear();
  for (int y = y0; y < y1; ++y) {
    const float* above = response_.ptr<float>(y - 1);
    const float* here = response_.ptr<float>(y);
    const float* below = response_.ptr<float>(y + 1);
    for (int x = x0; x < x1; ++x) {
      const float r = here[x];
      if (r <= threshold || r < here[x - 1] || r <= here[x + 1] || r < above[x - 1] || r < above[x] ||
          r < above[x + 1] || r <= below[x - 1] || r <= below[x] || r <= below[x + 1]) {
        continue;
      }
      candidates.push_back({r, cv::Point2f(static_cast<float>(x), static_cast<float>(y))});
    }
  }
  // Only the strongest few can be taken; a few spares cover those too close to existing features.
  const auto stronger = [](const Candidate& a, const Candidate& b) { return a.response > b.response; };
  const std::size_t kept = std::min(candidates.size(), static_cast<std::size_t>(8 * wanted + 16));
  std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(kept),
                    candidates.end(), stronger);
  candidates.resize(kept);
}

void FeatureDetector::take_from_shortlist(int bucket, int wanted, std::vector<cv::Point2f>& points) {
  for (const Candidate& c : bucket_candidates_[static_cast<std::size_t>(bucket)]) {
    if (wanted == 0) break;
    if (!far_from_taken(c.position)) continue;
    take(c.position);
    points.push_back(c.position);
    --wanted;
  }
}

template <typename Body>
void FeatureDetector::for_wanting_buckets(const Body& body) {
  for (int parity = 0; parity < 2; ++parity) {
    parallel_chunks((params_.bucket_rows + 1 - parity) / 2, [&](int k) {
      const int row = 2 * k + parity;
      for (int b = row * params_.bucket_cols; b < (row + 1) * params_.bucket_cols; ++b) {
        if (bucket_fill_[static_cast<std::size_t>(b)] < params_.features_per_bucket) body(row, b);
      }
    });
  }
}

int FeatureDetector::refill(const ImagePyramid& pyramid, std::vector<cv::Point2f>& points) {
  std::fill(bucket_fill_.begin(), bucket_fill_.end(), 0);
  std::fill(cell_count_.begin(), cell_count_.end(), 0);
  for (const cv::Point2f& p : points) {
    ++bucket_fill_[static_cast<std::size_t>(bucket_of(p))];
    take(p);
  }
  bool any_wanted = false;
  for (int fill : bucket_fill_) any_wanted = any_wanted || fill < params_.features_per_bucket;
  if (!any_wanted) return 0;

  // The response only where buckets want corners; the threshold is relative to the strongest there.
  std::fill(bucket_max_.begin(), bucket_max_.end(), 0.0f);
  for_wanting_buckets([&](int row, int b) {
    const cv::Rect area = bucket_rect(b);
    // One pixel more on each side, for the local-maximum test at the bucket's edge.
    bucket_max_[static_cast<std::size_t>(b)] =
        compute_response(pyramid, cv::Rect(area.x - 1, area.y - 1, area.width + 2, area.height + 2), area,
                         scratch_[static_cast<std::size_t>(row)]);
  });
  const float max_response = *std::max_element(bucket_max_.begin(), bucket_max_.end());
  if (!(max_response > 0)) return 0;
  const float threshold = static_cast<float>(static_cast<double>(max_response) * params_.quality_level);
  for_wanting_buckets([&](int, int b) {
    shortlist(b, params_.features_per_bucket - bucket_fill_[static_cast<std::size_t>(b)], threshold);
  });
  const std::size_t before = points.size();
  for (int b = 0; b < bucket_count(); ++b) {
    const int wanted = params_.features_per_bucket - bucket_fill_[static_cast<std::size_t>(b)];
    if (wanted > 0) take_from_shortlist(b, wanted, points);
  }
  return static_cast<int>(points.size() - before);
}

}  // namespace ravon::vo
