#pragma once
// What the image sensor adds to the rendered irradiance: a gain that drifts slowly and jumps a few times
// (auto-exposure), and per-pixel Gaussian noise, all from the seed and the frame number.
#include <cstdint>
#include <span>
#include <vector>

#include "mocks/sim/config.hpp"

namespace ravon::mocks::sim {

class SensorModel {
 public:
  SensorModel(std::uint64_t seed, const SensorConfig& config, double duration_s);

  double gain(double t_s) const;
  // out = clamp(gain * in + noise); `view` (0 left, 1 right) and `frame` select the noise.
  void expose(std::span<const std::uint8_t> in, std::span<std::uint8_t> out, double gain, std::uint64_t frame,
              int view) const;

 private:
  struct Jump {
    double t_s, factor;
  };
  SensorConfig config_;
  std::uint64_t seed_;
  double drift_phase_;
  std::vector<Jump> jumps_;
  std::vector<float> gaussian_;  // a table of N(0, sigma) samples indexed by a fast hash per pixel
};

}  // namespace ravon::mocks::sim
