#pragma once
// The frames a fake camera pair serves, read once from any hal::StereoCamera into memory, and the rule
// that picks which frame a camera sends at a given moment. Both cameras (in one process or in two) apply
// the same rule to the same wall clock, so they send the same pair at the same frame boundary.
#include <cstdint>
#include <optional>
#include <vector>

#include "hal/result.hpp"
#include "hal/stereo_camera.hpp"

namespace ravon::fake_stereo {

struct LibraryFrame {
  std::vector<std::uint8_t> left;  // Mono8, tightly packed
  std::vector<std::uint8_t> right;
  std::int64_t stamp_ns = 0;  // the source's own time of the pair (its left device stamp)
};

struct ServedFrame {
  std::size_t index = 0;        // into frames()
  std::uint64_t device_ns = 0;  // the source's time, advanced by whole cycles when the library repeats
};

class FrameLibrary {
 public:
  // Reads up to `max_frames` pairs (from `first` on) until the source ends. Only Mono8 sources.
  static hal::Result<FrameLibrary> read(hal::StereoCamera& source, std::size_t first, std::size_t max_frames);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<LibraryFrame>& frames() const { return frames_; }
  // The median step between the source's stamps: the rate the source was recorded at.
  std::int64_t source_period_ns() const { return source_period_ns_; }

  // The frame for the last frame boundary at or before `wall_ns` on a camera with period `period_ns`.
  ServedFrame select(std::int64_t wall_ns, std::int64_t period_ns) const;
  // The inverse for a receiver: which frame carries this device stamp, if any.
  std::optional<std::size_t> frame_for_stamp(std::uint64_t device_ns) const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::int64_t source_period_ns_ = 0;
  std::vector<LibraryFrame> frames_;

  std::int64_t cycle_ns() const;
};

}  // namespace ravon::fake_stereo
