#include "textures.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mocks/sim/random.hpp"

namespace ravon::mocks::sim {
namespace {

// A square float canvas that wraps at its edges.
struct Canvas {
  int size;
  std::vector<float> values;
  explicit Canvas(int canvas_size)
      : size(canvas_size),
        values(static_cast<std::size_t>(canvas_size) * static_cast<std::size_t>(canvas_size)) {}
  float& at(int x, int y) {
    const int wx = ((x % size) + size) % size;
    const int wy = ((y % size) + size) % size;
    return values[static_cast<std::size_t>(wy) * static_cast<std::size_t>(size) +
                  static_cast<std::size_t>(wx)];
  }
};

float smooth(float t) {
  return t * t * (3.0f - 2.0f * t);
}

// Value noise with `cells` lattice cells across the canvas, periodic over the canvas.
void add_octave(Canvas& canvas, int cells, float amplitude, Rng& rng) {
  std::vector<float> lattice(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells));
  for (float& value : lattice) value = static_cast<float>(rng.uniform(-1.0, 1.0));
  const float scale = static_cast<float>(cells) / static_cast<float>(canvas.size);
  const auto node = [&](int x, int y) {
    return lattice[static_cast<std::size_t>(y % cells) * static_cast<std::size_t>(cells) +
                   static_cast<std::size_t>(x % cells)];
  };
  for (int y = 0; y < canvas.size; ++y) {
    const float fy = static_cast<float>(y) * scale;
    const int y0 = static_cast<int>(fy);
    const float ty = smooth(fy - static_cast<float>(y0));
    for (int x = 0; x < canvas.size; ++x) {
      const float fx = static_cast<float>(x) * scale;
      const int x0 = static_cast<int>(fx);
      const float tx = smooth(fx - static_cast<float>(x0));
      const float top = node(x0, y0) + (node(x0 + 1, y0) - node(x0, y0)) * tx;
      const float bottom = node(x0, y0 + 1) + (node(x0 + 1, y0 + 1) - node(x0, y0 + 1)) * tx;
      canvas.at(x, y) += amplitude * (top + (bottom - top) * ty);
    }
  }
}

struct NoiseStyle {
  int base_cells;  // lattice cells of the coarsest octave
  int octaves;
  float persistence;  // amplitude ratio between octaves
  int blobs;          // discs per megatexel
  float blob_min_radius, blob_max_radius;
  float blob_strength;  // how far a blob moves the value
  float stretch;        // > 1 elongates blobs horizontally (bark, grass)
};

void add_blobs(Canvas& canvas, const NoiseStyle& style, Rng& rng) {
  const double megatexels = static_cast<double>(canvas.size) * canvas.size / 1e6;
  const int count = static_cast<int>(style.blobs * megatexels);
  for (int i = 0; i < count; ++i) {
    const float cx = static_cast<float>(rng.uniform(0, canvas.size));
    const float cy = static_cast<float>(rng.uniform(0, canvas.size));
    const float radius = static_cast<float>(
        rng.uniform(static_cast<double>(style.blob_min_radius), static_cast<double>(style.blob_max_radius)));
    const float delta = static_cast<float>(
        rng.uniform(-static_cast<double>(style.blob_strength), static_cast<double>(style.blob_strength)));
    const float rx = radius * style.stretch;
    const int x0 = static_cast<int>(std::floor(cx - rx));
    const int x1 = static_cast<int>(std::ceil(cx + rx));
    const int y0 = static_cast<int>(std::floor(cy - radius));
    const int y1 = static_cast<int>(std::ceil(cy + radius));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const float dx = (static_cast<float>(x) - cx) / rx;
        const float dy = (static_cast<float>(y) - cy) / radius;
        if (dx * dx + dy * dy <= 1.0f) canvas.at(x, y) += delta;
      }
    }
  }
}

Canvas make_noise(int size, const NoiseStyle& style, Rng& rng) {
  Canvas canvas(size);
  float amplitude = 1.0f;
  int cells = style.base_cells;
  for (int octave = 0; octave < style.octaves && cells <= size; ++octave) {
    add_octave(canvas, cells, amplitude, rng);
    amplitude *= style.persistence;
    cells *= 2;
  }
  add_blobs(canvas, style, rng);
  return canvas;
}

// Stretches the canvas to [low, high] grey levels, clipping the outer half percent on each side.
void write_normalised(const Canvas& canvas, std::uint8_t low, std::uint8_t high, Texture& texture, int x0,
                      int y0) {
  std::vector<float> sorted = canvas.values;
  const std::size_t cut = sorted.size() / 200;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(cut), sorted.end());
  const float minimum = sorted[cut];
  std::nth_element(sorted.begin(), sorted.end() - 1 - static_cast<std::ptrdiff_t>(cut), sorted.end());
  const float maximum = sorted[sorted.size() - 1 - cut];
  const float range = std::max(maximum - minimum, 1e-6f);
  for (int y = 0; y < canvas.size; ++y) {
    for (int x = 0; x < canvas.size; ++x) {
      const float t = std::clamp(
          (canvas.values[static_cast<std::size_t>(y * canvas.size + x)] - minimum) / range, 0.0f, 1.0f);
      texture.texels[static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(texture.size) +
                     static_cast<std::size_t>(x0 + x)] =
          static_cast<std::uint8_t>(static_cast<float>(low) + t * static_cast<float>(high - low));
    }
  }
}

NoiseStyle style_of(AtlasTile tile) {
  switch (tile) {
    case AtlasTile::kRock0:
    case AtlasTile::kRock1:
    case AtlasTile::kRock2:
      return {4, 7, 0.6f, 900, 1.5f, 6.0f, 0.8f, 1.0f};
    case AtlasTile::kBark0:
    case AtlasTile::kBark1:
      return {3, 6, 0.55f, 1500, 1.0f, 4.0f, 0.9f, 0.25f};
    case AtlasTile::kFoliage0:
    case AtlasTile::kFoliage1:
    case AtlasTile::kFoliage2:
      return {6, 6, 0.65f, 6000, 1.0f, 4.0f, 1.1f, 1.0f};
    case AtlasTile::kWall0:
    case AtlasTile::kWall1:
      return {4, 6, 0.5f, 500, 4.0f, 14.0f, 0.9f, 1.6f};
    case AtlasTile::kClothing0:
    case AtlasTile::kClothing1:
      return {2, 5, 0.5f, 700, 2.0f, 8.0f, 1.2f, 1.0f};
    case AtlasTile::kVehicle:
      return {2, 5, 0.45f, 400, 3.0f, 12.0f, 1.3f, 2.0f};
    case AtlasTile::kGrass:
      return {8, 5, 0.6f, 5000, 0.8f, 3.0f, 1.0f, 0.2f};
    case AtlasTile::kBranch:
      return {6, 6, 0.65f, 5000, 1.5f, 5.0f, 1.2f, 1.0f};
    case AtlasTile::kMarker:
      break;
  }
  return {1, 0, 0.0f, 0, 1.0f, 1.0f, 0.0f, 1.0f};
}

}  // namespace

TileRect tile_rect(AtlasTile tile, int atlas_size) {
  const int index = static_cast<int>(tile);
  const float tile_uv = 1.0f / kAtlasTilesPerRow;
  const float inset = 4.0f / static_cast<float>(atlas_size);
  const float u0 = static_cast<float>(index % kAtlasTilesPerRow) * tile_uv;
  const float v0 = static_cast<float>(index / kAtlasTilesPerRow) * tile_uv;
  return {u0 + inset, v0 + inset, u0 + tile_uv - inset, v0 + tile_uv - inset};
}

Texture make_terrain_texture(std::uint64_t seed, int size) {
  Rng rng(seed, Stream::kTerrainTexture);
  // Gravel and soil: broad patches, fine grain and many pebbles.
  const NoiseStyle style{8, 8, 0.62f, 2500, 1.0f, 5.0f, 0.9f, 1.0f};
  const Canvas canvas = make_noise(size, style, rng);
  Texture texture{size,
                  std::vector<std::uint8_t>(static_cast<std::size_t>(size) * static_cast<std::size_t>(size))};
  write_normalised(canvas, 25, 215, texture, 0, 0);
  return texture;
}

Texture make_atlas(std::uint64_t seed, int size) {
  Texture atlas{size,
                std::vector<std::uint8_t>(static_cast<std::size_t>(size) * static_cast<std::size_t>(size))};
  const int tile_size = size / kAtlasTilesPerRow;
  for (int index = 0; index < kAtlasTilesPerRow * kAtlasTilesPerRow; ++index) {
    const auto tile = static_cast<AtlasTile>(index);
    const int x0 = (index % kAtlasTilesPerRow) * tile_size;
    const int y0 = (index / kAtlasTilesPerRow) * tile_size;
    if (tile == AtlasTile::kMarker) {
      for (int y = 0; y < tile_size; ++y)
        std::fill_n(atlas.texels.begin() + static_cast<std::ptrdiff_t>((y0 + y) * size + x0), tile_size, 255);
      continue;
    }
    Rng rng(seed, Stream::kAtlas, static_cast<std::uint64_t>(index));
    const Canvas canvas = make_noise(tile_size, style_of(tile), rng);
    // Each material has its own brightness band, so that objects stand out from what is behind them.
    const auto low = static_cast<std::uint8_t>(15 + 10 * (index % 5));
    const auto high = static_cast<std::uint8_t>(170 + 15 * (index % 6));
    write_normalised(canvas, low, high, atlas, x0, y0);
  }
  return atlas;
}

}  // namespace ravon::mocks::sim
