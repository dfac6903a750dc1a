#include "mocks/sim/terrain.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "mocks/sim/random.hpp"

namespace ravon::mocks::sim {

Terrain::Terrain(std::uint64_t seed) {
  struct Band {
    double wavelength_m, amplitude_m;
  };
  constexpr std::array<Band, 7> kBands{
      {{45, 0.6}, {28, 0.35}, {16, 0.16}, {9, 0.07}, {5, 0.035}, {3, 0.015}, {2, 0.008}}};
  Rng rng(seed, Stream::kTerrain);
  for (const Band& band : kBands) {
    const double direction = rng.uniform(0, 2 * std::numbers::pi);
    const double k = 2 * std::numbers::pi / band.wavelength_m;
    waves_.push_back({k * std::cos(direction), k * std::sin(direction),
                      band.amplitude_m * rng.uniform(0.7, 1.0), rng.uniform(0, 2 * std::numbers::pi)});
  }
}

double Terrain::height(double x, double y) const {
  double z = 0;
  for (const Wave& wave : waves_) z += wave.amplitude * std::sin(wave.kx * x + wave.ky * y + wave.phase);
  return z;
}

Eigen::Vector2d Terrain::gradient(double x, double y) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  for (const Wave& wave : waves_) {
    const double c = wave.amplitude * std::cos(wave.kx * x + wave.ky * y + wave.phase);
    g += c * Eigen::Vector2d(wave.kx, wave.ky);
  }
  return g;
}

Eigen::Vector3d Terrain::normal(double x, double y) const {
  const Eigen::Vector2d g = gradient(x, y);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
}

}  // namespace ravon::mocks::sim
