#pragma once
// Textured mesh primitives in their own frame (metres, z up), mapped onto one atlas tile, with shading baked
// from a fixed sun direction.
#include <Eigen/Geometry>

#include "mesh.hpp"
#include "mocks/sim/random.hpp"
#include "textures.hpp"

namespace ravon::mocks::sim {

struct Material {
  TileRect tile;
  float brightness = 1.0f;
};

// Axis-aligned box from `low` to `high`.
Mesh make_box(const Eigen::Vector3d& low, const Eigen::Vector3d& high, const Material& material);
// A lumpy ellipsoid (rocks, bushes, tree crowns) centred at the origin with the given radii.
Mesh make_blob(const Eigen::Vector3d& radii, double lumpiness, const Material& material, Rng& rng);
// A vertical cylinder from z = 0 to `height` (tree trunks).
Mesh make_cylinder(double radius, double height, const Material& material);
// Vertical crossed quads standing on z = 0 (a tuft of grass), `width` across and `height` tall.
Mesh make_tuft(double width, double height, const Material& material, Rng& rng);

// The mesh moved by `pose` (its baked shading stays).
Mesh placed(Mesh mesh, const Eigen::Isometry3d& pose);
// Shading for a surface with this normal, from the fixed sun.
float sun_shade(const Eigen::Vector3d& normal);

}  // namespace ravon::mocks::sim
