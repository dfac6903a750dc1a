#pragma once
// The ground of the simulated world: a smooth height field z = height(x, y) in the world frame (metres,
// z up), a sum of seeded waves from 45 m down to 3 m wavelength (slopes of a few degrees, up to ~15).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace ravon::mocks::sim {

class Terrain {
 public:
  explicit Terrain(std::uint64_t seed);
  double height(double x, double y) const;
  Eigen::Vector2d gradient(double x, double y) const;  // (dz/dx, dz/dy)
  Eigen::Vector3d normal(double x, double y) const;    // unit, z up

 private:
  struct Wave {
    double kx, ky, amplitude, phase;
  };
  std::vector<Wave> waves_;
};

}  // namespace ravon::mocks::sim
