#pragma once
// Seeded randomness. Every consumer derives its own stream from (seed, purpose, index), so that results do
// not depend on the order in which parts of the world are built or frames are asked for.
#include <cmath>
#include <cstdint>
#include <random>

namespace ravon::mocks::sim {

constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Stream purposes; the values only have to differ.
enum class Stream : std::uint64_t {
  kTerrain = 1,
  kTerrainTexture,
  kAtlas,
  kScenery,
  kImageNoise,
  kExposure,
  kCameraJitter,
  kWheelNoise,
  kWheelJitter,
  kDisturbers,
  kHeadNoise,
  kHeadJitter,
  kHeadSteps,
};

constexpr std::uint64_t stream_seed(std::uint64_t seed, Stream stream, std::uint64_t index = 0) {
  return splitmix64(splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(stream))) + index);
}

class Rng {
 public:
  Rng(std::uint64_t seed, Stream stream, std::uint64_t index = 0)
      : engine_(stream_seed(seed, stream, index)) {}
  double uniform(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(engine_);
  }
  double normal(double sigma) {
    return sigma > 0 ? std::normal_distribution<double>(0.0, sigma)(engine_) : 0.0;
  }
  double exponential(double mean) {
    return mean > 0 ? std::exponential_distribution<double>(1.0 / mean)(engine_) : 0.0;
  }
  int integer(int low, int high) { return std::uniform_int_distribution<int>(low, high)(engine_); }
  std::uint64_t bits() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace ravon::mocks::sim
