#include "pasted_disturbers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

namespace ravon::kitti_filter {
namespace {

constexpr int kCoverageGrid = 4;  // the size search counts coverage on every 4th pixel

// What the seed decides about one patch, independent of its size.
struct Draw {
  double aspect = 1, x_share = 0, y_share = 0, vx = 0, vy = 0, disparity = 0, disparity_rate = 0;
  std::uint64_t texture_seed = 0;
};

// Folds a free coordinate back into [lo, hi] as a bounce off the walls; flips the velocity on a bounce.
void bounce(double& value, double& velocity, double lo, double hi) {
  if (hi <= lo) {
    value = lo;
    return;
  }
  for (int guard = 0; guard < 4 && (value < lo || value > hi); ++guard) {
    value = value < lo ? 2 * lo - value : 2 * hi - value;
    velocity = -velocity;
  }
  value = std::clamp(value, lo, hi);
}

cv::Size patch_size(const Draw& d, double area_share, int width, int height) {
  const double area = area_share * width * height;
  const int w = std::clamp(static_cast<int>(std::lround(std::sqrt(area * d.aspect))), 8, width - 1);
  const int h = std::clamp(static_cast<int>(std::lround(area / w)), 8, height - 1);
  return {w, h};
}

// The states of every patch on every frame, and the mean union share (counted on a coarse grid when
// grid > 1).
double simulate(const std::vector<Draw>& draws, const std::vector<cv::Size>& sizes, int width, int height,
                std::size_t frames, double min_disparity, double max_disparity, int grid,
                std::vector<PatchState>* states) {
  struct Moving {
    double x, y, vx, vy, d, rate;
  };
  std::vector<Moving> moving;
  for (std::size_t k = 0; k < draws.size(); ++k) {
    const Draw& d = draws[k];
    moving.push_back({d.x_share * (width - sizes[k].width), d.y_share * (height - sizes[k].height), d.vx,
                      d.vy, d.disparity, d.disparity_rate});
  }
  cv::Mat mask((height + grid - 1) / grid, (width + grid - 1) / grid, CV_8U);
  double share_sum = 0;
  if (states) states->clear();
  for (std::size_t f = 0; f < frames; ++f) {
    mask.setTo(0);
    for (std::size_t k = 0; k < moving.size(); ++k) {
      Moving& m = moving[k];
      if (f > 0) {
        m.x += m.vx;
        m.y += m.vy;
        m.d += m.rate;
        bounce(m.x, m.vx, 0, width - sizes[k].width);
        bounce(m.y, m.vy, 0, height - sizes[k].height);
        bounce(m.d, m.rate, min_disparity, max_disparity);
      }
      const PatchState s{static_cast<int>(std::lround(m.x)), static_cast<int>(std::lround(m.y)),
                         static_cast<int>(std::lround(m.d))};
      if (states) states->push_back(s);
      const cv::Point top_left((s.x + grid - 1) / grid, (s.y + grid - 1) / grid);
      const cv::Point end((s.x + sizes[k].width + grid - 1) / grid,
                          (s.y + sizes[k].height + grid - 1) / grid);
      mask(cv::Rect(top_left, end) & cv::Rect(0, 0, mask.cols, mask.rows)).setTo(1);
    }
    share_sum += static_cast<double>(cv::countNonZero(mask)) / static_cast<double>(mask.total());
  }
  return frames > 0 ? share_sum / static_cast<double>(frames) : 0;
}

cv::Mat make_texture(cv::Size size, const PasteOptions& options, std::uint64_t seed) {
  const int cell_px = options.texture_cell_px;
  cv::RNG rng(seed);
  cv::Mat coarse((size.height + cell_px - 1) / cell_px, (size.width + cell_px - 1) / cell_px, CV_8U);
  rng.fill(coarse, cv::RNG::UNIFORM, options.texture_low, options.texture_high + 1);
  cv::Mat texture;
  cv::resize(coarse, texture, cv::Size(coarse.cols * cell_px, coarse.rows * cell_px), 0, 0,
             cv::INTER_NEAREST);
  cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
  return texture(cv::Rect(cv::Point(0, 0), size)).clone();
}

void copy_clipped(const cv::Mat& texture, cv::Point at, cv::Mat& image) {
  const cv::Rect placed(at, texture.size());
  const cv::Rect visible = placed & cv::Rect(0, 0, image.cols, image.rows);
  if (visible.empty()) return;
  texture(visible - at).copyTo(image(visible));
}

}  // namespace

hal::Result<PastedDisturbers> PastedDisturbers::create(const PasteOptions& options, int width, int height,
                                                       double fx, double baseline_m, std::size_t frames) {
  const auto refuse = [](const std::string& what) {
    return hal::make_error(hal::ErrorCode::kConfig, "pasted disturbers: " + what);
  };
  if (!(options.coverage >= 0 && options.coverage <= 0.9)) return refuse("coverage must lie in 0..0.9");
  if (width < 64 || height < 64) return refuse("images smaller than 64 x 64");
  if (options.patches < 1 || options.patches > 250) return refuse("patches must lie in 1..250");
  if (!(fx > 0 && baseline_m > 0)) return refuse("needs a positive focal length and baseline");
  if (!(options.min_depth_m > 0 && options.min_depth_m <= options.max_depth_m))
    return refuse("depth range must be positive and ordered");
  if (!(options.min_speed_px >= 0 && options.min_speed_px <= options.max_speed_px))
    return refuse("speed range must be non-negative and ordered");
  if (options.texture_cell_px < 1) return refuse("texture cell must be at least 1 px");
  if (options.texture_low < 0 || options.texture_low > options.texture_high || options.texture_high > 255)
    return refuse("texture grey levels must satisfy 0 <= low <= high <= 255");

  PastedDisturbers out;
  out.width_ = width;
  out.height_ = height;
  out.frames_ = frames;
  if (options.coverage == 0 || frames == 0) return out;

  const double min_disparity = fx * baseline_m / options.max_depth_m;
  const double max_disparity = fx * baseline_m / options.min_depth_m;
  std::mt19937_64 rng(options.seed);
  const auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  std::vector<Draw> draws(static_cast<std::size_t>(options.patches));
  for (Draw& d : draws) {
    d.aspect = uniform(0.6, 1.6);
    d.x_share = uniform(0, 1);
    d.y_share = uniform(0, 1);
    const double speed = uniform(options.min_speed_px, options.max_speed_px);
    const double heading = uniform(0, 2 * std::numbers::pi);
    d.vx = speed * std::cos(heading);
    d.vy = speed * std::sin(heading);
    d.disparity = fx * baseline_m / uniform(options.min_depth_m, options.max_depth_m);
    d.disparity_rate = uniform(-options.max_disparity_rate_px, options.max_disparity_rate_px);
    d.texture_seed = rng();
  }
  const auto sizes_for = [&](double share) {
    std::vector<cv::Size> sizes;
    for (const Draw& d : draws) sizes.push_back(patch_size(d, share, width, height));
    return sizes;
  };
  double lo = 0, hi = 1;
  for (int i = 0; i < 30; ++i) {
    const double mid = (lo + hi) / 2;
    const double share = simulate(draws, sizes_for(mid), width, height, frames, min_disparity, max_disparity,
                                  kCoverageGrid, nullptr);
    (share < options.coverage ? lo : hi) = mid;
  }
  out.sizes_ = sizes_for((lo + hi) / 2);
  out.mean_coverage_ =
      simulate(draws, out.sizes_, width, height, frames, min_disparity, max_disparity, 1, &out.states_);
  for (std::size_t k = 0; k < draws.size(); ++k) {
    out.textures_.push_back(make_texture(out.sizes_[k], options, draws[k].texture_seed));
  }
  return out;
}

void PastedDisturbers::id_mask(std::size_t frame, cv::Mat& ids) const {
  ids.create(height_, width_, CV_8U);
  ids.setTo(0);
  if (frame >= frames_) return;
  for (int k = 0; k < patch_count(); ++k) {
    const PatchState& s = state(frame, k);
    ids(cv::Rect(cv::Point(s.x, s.y), size(k)) & cv::Rect(0, 0, width_, height_)).setTo(k + 1);
  }
}

void PastedDisturbers::paste(std::size_t frame, cv::Mat& left, cv::Mat& right, cv::Mat& ids) const {
  id_mask(frame, ids);
  if (frame >= frames_) return;
  for (int k = 0; k < patch_count(); ++k) {
    const PatchState& s = state(frame, k);
    const cv::Mat& texture = textures_[static_cast<std::size_t>(k)];
    copy_clipped(texture, cv::Point(s.x, s.y), left);
    copy_clipped(texture, cv::Point(s.x - s.disparity, s.y), right);
  }
}

}  // namespace ravon::kitti_filter
