#include "local_map/params.hpp"

#include <string>

namespace ravon::local_map {
namespace {

hal::Status refuse(const std::string& key, const std::string& why) {
  return hal::make_error(hal::ErrorCode::kConfig, "map." + key + ": " + why);
}

}  // namespace

hal::Status validate(const LocalMapParams& params) {
  const DenseStereoParams& stereo = params.stereo;
  const OccupancyParams& occupancy = params.occupancy;
  const GridParams& grid = params.grid;
  if (!(params.rate_hz > 0)) return refuse("rate_hz", "must be > 0");
  if (stereo.max_width_px < 64) return refuse("stereo.max_width_px", "must be >= 64");
  if (stereo.disparities < 16 || stereo.disparities % 16 != 0)
    return refuse("stereo.disparities", "must be a positive multiple of 16");
  if (stereo.block_size < 1 || stereo.block_size % 2 == 0)
    return refuse("stereo.block_size", "must be odd and >= 1");
  if (stereo.uniqueness < 0 || stereo.uniqueness > 100) return refuse("stereo.uniqueness", "must be 0-100");
  if (stereo.speckle_window < 0 || stereo.speckle_range < 0)
    return refuse("stereo.speckle_window", "speckle window and range must be >= 0");
  if (stereo.stride < 1) return refuse("stereo.stride", "must be >= 1");
  if (!(stereo.max_range_m > 0)) return refuse("stereo.max_range_m", "must be > 0");
  if (params.mask.margin_px < 0) return refuse("mask.margin_px", "must be >= 0");
  if (!(occupancy.resolution_m > 0)) return refuse("occupancy.resolution_m", "must be > 0");
  if (!(occupancy.hit_probability > 0.5 && occupancy.hit_probability < 1))
    return refuse("occupancy.hit_probability", "must be in (0.5, 1)");
  if (!(occupancy.miss_probability > 0 && occupancy.miss_probability < 0.5))
    return refuse("occupancy.miss_probability", "must be in (0, 0.5)");
  if (!(occupancy.clamp_min > 0 && occupancy.clamp_min < 0.5 && occupancy.clamp_max > 0.5 &&
        occupancy.clamp_max < 1))
    return refuse("occupancy.clamp_min", "clamping needs 0 < clamp_min < 0.5 < clamp_max < 1");
  if (!(occupancy.occupied_probability > 0.5 && occupancy.occupied_probability <= occupancy.clamp_max))
    return refuse("occupancy.occupied_probability", "must be in (0.5, clamp_max]");
  if (!(occupancy.extent_m > 2 * stereo.max_range_m))
    return refuse("occupancy.extent_m",
                  "must exceed twice stereo.max_range_m, or the map cuts off what the "
                  "cameras see");
  if (!(occupancy.height_window_m > 0)) return refuse("occupancy.height_window_m", "must be > 0");
  if (!(occupancy.prune_every_m > 0)) return refuse("occupancy.prune_every_m", "must be > 0");
  if (!(grid.cell_m >= occupancy.resolution_m))
    return refuse("grid.cell_m", "must be at least occupancy.resolution_m");
  if (!(grid.extent_m > 0 && grid.extent_m <= occupancy.extent_m))
    return refuse("grid.extent_m", "must be > 0 and at most occupancy.extent_m");
  if (!(grid.min_height_m >= 0 && grid.max_height_m > grid.min_height_m))
    return refuse("grid.min_height_m", "needs 0 <= min_height_m < max_height_m");
  if (!(grid.ground_cell_m >= grid.cell_m))
    return refuse("grid.ground_cell_m", "must be at least grid.cell_m");
  if (grid.ground_radius_cells < 1) return refuse("grid.ground_radius_cells", "must be >= 1");
  if (!(grid.ground_outlier_m > 0)) return refuse("grid.ground_outlier_m", "must be > 0");
  return {};
}

}  // namespace ravon::local_map
