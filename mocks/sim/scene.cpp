#include "scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "mocks/sim/random.hpp"
#include "primitives.hpp"

namespace ravon::mocks::sim {
namespace {

constexpr double kTerrainTextureMetres = 16.0;  // one repeat of the terrain texture (before modulation)
constexpr double kPathClearanceM = 2.8;         // free corridor half-width around the vehicle path
constexpr double kFineTerrainMarginM = 25.0;    // the fine terrain grid reaches this far beyond the drive
constexpr double kCoarseTerrainDropM = 0.08;    // the coarse grid sits this much lower, under the fine one

struct Area {
  double x0, y0, x1, y1;
};

std::vector<Eigen::Vector2d> path_points(const Trajectory& trajectory) {
  std::vector<Eigen::Vector2d> points;
  constexpr std::int64_t kStep = 100'000'000;
  for (std::int64_t t = 0; t <= trajectory.duration_ns(); t += kStep)
    points.push_back(trajectory.at(t).world_from_vehicle.translation().head<2>());
  return points;
}

double distance_to_path(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& q : path) best = std::min(best, (q - p).squaredNorm());
  return std::sqrt(best);
}

// Slow brightness variation of the ground (patches of soil, gravel, shade) on 4..30 m scales, baked into the
// vertices; with it the repeating terrain texture never repeats exactly.
class GroundTone {
 public:
  explicit GroundTone(Rng& rng) {
    for (Wave& wave : waves_) {
      const double direction = rng.uniform(0, 2 * std::numbers::pi);
      const double k = 2 * std::numbers::pi / rng.uniform(4.0, 30.0);
      wave = {k * std::cos(direction), k * std::sin(direction), rng.uniform(0, 2 * std::numbers::pi)};
    }
  }
  float at(double x, double y) const {
    double sum = 0;
    for (const Wave& wave : waves_) sum += std::sin(wave.kx * x + wave.ky * y + wave.phase);
    return static_cast<float>(1.0 + 0.35 * sum / static_cast<double>(waves_.size()) * 2.0);
  }

 private:
  struct Wave {
    double kx, ky, phase;
  };
  std::array<Wave, 5> waves_{};
};

// A grid of the height field over `area`, leaving out the cells that lie wholly inside `hole`; `lowered`
// sinks it (so that a finer grid over the hole wins the depth test where the two overlap).
Mesh make_terrain(const Terrain& terrain, const GroundTone& tone, const Area& area, double cell,
                  const Area& hole, double lowered) {
  Mesh mesh;
  const int nx = static_cast<int>(std::ceil((area.x1 - area.x0) / cell)) + 1;
  const int ny = static_cast<int>(std::ceil((area.y1 - area.y0) / cell)) + 1;
  mesh.vertices.reserve(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x = area.x0 + i * cell;
      const double y = area.y0 + j * cell;
      mesh.vertices.push_back(
          {static_cast<float>(x), static_cast<float>(y), static_cast<float>(terrain.height(x, y) - lowered),
           static_cast<float>(x / kTerrainTextureMetres), static_cast<float>(y / kTerrainTextureMetres),
           sun_shade(terrain.normal(x, y)) * tone.at(x, y)});
    }
  }
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const double x = area.x0 + i * cell;
      const double y = area.y0 + j * cell;
      if (x >= hole.x0 && x + cell <= hole.x1 && y >= hole.y0 && y + cell <= hole.y1) continue;
      const auto a = static_cast<std::uint32_t>(j * nx + i);
      const auto b = a + 1;
      const auto c = a + static_cast<std::uint32_t>(nx);
      const auto d = c + 1;
      for (std::uint32_t index : {a, b, d, a, d, c}) mesh.indices.push_back(index);
    }
  }
  return mesh;
}

Area grown(const Area& area, double margin) {
  return {area.x0 - margin, area.y0 - margin, area.x1 + margin, area.y1 + margin};
}

Material material(AtlasTile tile, int atlas_size, Rng& rng) {
  return {tile_rect(tile, atlas_size), static_cast<float>(rng.uniform(0.8, 1.15))};
}

Eigen::Isometry3d ground_pose(const Terrain& terrain, const Eigen::Vector2d& p, double sink, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(p.x(), p.y(), terrain.height(p.x(), p.y()) - sink);
  return pose;
}

// One piece of scenery standing on the ground at `p`: 0 rock, 1 tree, 2 bush, 3 wall.
Mesh make_object(int kind, const Terrain& terrain, const Eigen::Vector2d& p, int atlas_size, Rng& rng) {
  const double yaw = rng.uniform(0, 2 * std::numbers::pi);
  switch (kind) {
    case 0: {  // rock
      const double r = rng.uniform(0.25, 1.4);
      // One draw per statement: the order of evaluation inside an argument list is unspecified.
      Eigen::Vector3d radii;
      radii.x() = r * rng.uniform(0.7, 1.3);
      radii.y() = r * rng.uniform(0.7, 1.3);
      radii.z() = r * rng.uniform(0.4, 0.9);
      const auto tile = static_cast<AtlasTile>(static_cast<int>(AtlasTile::kRock0) + rng.integer(0, 2));
      const Material surface = material(tile, atlas_size, rng);
      return placed(make_blob(radii, 0.35, surface, rng), ground_pose(terrain, p, 0.3 * radii.z(), yaw));
    }
    case 1: {  // tree: trunk and crown
      const double height = rng.uniform(2.5, 6.0);
      const double crown = rng.uniform(1.2, 2.8);
      const auto bark = static_cast<AtlasTile>(static_cast<int>(AtlasTile::kBark0) + rng.integer(0, 1));
      const auto leaves = static_cast<AtlasTile>(static_cast<int>(AtlasTile::kFoliage0) + rng.integer(0, 2));
      const double trunk_radius = rng.uniform(0.12, 0.3);
      const Material bark_surface = material(bark, atlas_size, rng);
      Mesh tree = make_cylinder(trunk_radius, height, bark_surface);
      const double crown_height = crown * rng.uniform(0.8, 1.3);
      const Material leaf_surface = material(leaves, atlas_size, rng);
      Eigen::Isometry3d crown_pose = Eigen::Isometry3d::Identity();
      crown_pose.translation() = Eigen::Vector3d(0, 0, height + 0.5 * crown);
      tree.append(
          placed(make_blob(Eigen::Vector3d(crown, crown, crown_height), 0.3, leaf_surface, rng), crown_pose));
      return placed(std::move(tree), ground_pose(terrain, p, 0.1, yaw));
    }
    case 2: {  // bush
      const double r = rng.uniform(0.4, 1.3);
      const auto leaves = static_cast<AtlasTile>(static_cast<int>(AtlasTile::kFoliage0) + rng.integer(0, 2));
      const double width = r * rng.uniform(0.7, 1.2);
      const double height = r * rng.uniform(0.5, 0.9);
      const Material surface = material(leaves, atlas_size, rng);
      return placed(make_blob(Eigen::Vector3d(r, width, height), 0.4, surface, rng),
                    ground_pose(terrain, p, 0.2 * r, yaw));
    }
    default: {  // wall
      const double length = rng.uniform(3.0, 9.0);
      const double height = rng.uniform(0.8, 2.2);
      const auto tile = static_cast<AtlasTile>(static_cast<int>(AtlasTile::kWall0) + rng.integer(0, 1));
      return placed(make_box(Eigen::Vector3d(-length / 2, -0.2, -0.4),
                             Eigen::Vector3d(length / 2, 0.2, height), material(tile, atlas_size, rng)),
                    ground_pose(terrain, p, 0.0, yaw));
    }
  }
}

}  // namespace

StaticScene build_static_scene(std::uint64_t seed, const SceneConfig& config, const Terrain& terrain,
                               const Trajectory& trajectory) {
  const std::vector<Eigen::Vector2d> path = path_points(trajectory);
  Area drive{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Eigen::Vector2d& p : path) {
    drive.x0 = std::min(drive.x0, p.x());
    drive.y0 = std::min(drive.y0, p.y());
    drive.x1 = std::max(drive.x1, p.x());
    drive.y1 = std::max(drive.y1, p.y());
  }
  const Area area = grown(drive, config.margin_m);
  StaticScene scene;
  // Fine cells near the drive, four times coarser beyond (where a cell is a few pixels at most).
  const Area near = grown(drive, std::min(config.margin_m, kFineTerrainMarginM));
  const Area nothing{0, 0, 0, 0};
  Rng tone_rng(seed, Stream::kTerrain, 1);
  const GroundTone tone(tone_rng);
  scene.terrain = make_terrain(terrain, tone, near, config.terrain_cell_m, nothing, 0.0);
  scene.terrain.append(
      make_terrain(terrain, tone, area, 4 * config.terrain_cell_m, near, kCoarseTerrainDropM));

  Rng rng(seed, Stream::kScenery);
  // Dense near the path (close, large in the image), sparse far out (depth variety and the horizon).
  struct Density {
    double min_distance, max_distance, per_100_m2;
  };
  constexpr Density kNear{kPathClearanceM, 15.0, 4.0};
  constexpr Density kFar{15.0, 1e9, 0.35};
  const double area_m2 = (area.x1 - area.x0) * (area.y1 - area.y0);
  for (const Density& density : {kNear, kFar}) {
    const int tries = static_cast<int>(area_m2 * density.per_100_m2 / 100.0 * 4.0);
    for (int i = 0; i < tries; ++i) {
      Eigen::Vector2d p;
      p.x() = rng.uniform(area.x0, area.x1);
      p.y() = rng.uniform(area.y0, area.y1);
      const int kind = rng.integer(0, 19);  // 40% rocks, 20% trees, 35% bushes, 5% walls
      const double distance = distance_to_path(path, p);
      // Thin out uniformly drawn candidates to the wanted density for this band.
      if (distance < density.min_distance || distance >= density.max_distance || rng.uniform(0, 4.0) >= 1.0)
        continue;
      const int object = kind < 8 ? 0 : kind < 12 ? 1 : kind < 19 ? 2 : 3;
      if (object == 3 && distance < 6.0) continue;  // a wall right beside the path could block the view
      scene.scenery.append(make_object(object, terrain, p, config.atlas_size, rng));
    }
  }
  return scene;
}

}  // namespace ravon::mocks::sim
