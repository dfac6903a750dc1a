#pragma once
// Procedural grey textures, generated from the seed: multi-octave periodic value noise plus random blobs
// (pebbles, leaves, stones), rich in corners for Harris/LK and without a short repeat.
#include <array>
#include <cstdint>

#include "mesh.hpp"

namespace ravon::mocks::sim {

// Tiles of the object atlas (a 4x4 grid).
enum class AtlasTile : int {
  kRock0 = 0,
  kRock1,
  kRock2,
  kBark0,
  kBark1,
  kFoliage0,
  kFoliage1,
  kFoliage2,
  kWall0,
  kWall1,
  kClothing0,
  kClothing1,
  kVehicle,
  kGrass,
  kBranch,
  kMarker,
};
constexpr int kAtlasTilesPerRow = 4;

// Texture coordinates of a tile's corners, inset by a few texels against mipmap bleeding.
struct TileRect {
  float u0, v0, u1, v1;
};
TileRect tile_rect(AtlasTile tile, int atlas_size);

// Repeats seamlessly with period 1 in texture coordinates.
Texture make_terrain_texture(std::uint64_t seed, int size);
Texture make_atlas(std::uint64_t seed, int size);

}  // namespace ravon::mocks::sim
