// The local obstacle map's parameters: every key optional, an absent one keeps local_map's default. The
// ranges are local_map::validate's, so that the rig file and the library refuse the same values; its error
// is reported at the key it names.
#include <array>

#include "local_map/params.hpp"
#include "read_helpers.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {
namespace {

void read_stereo(YamlSection& section, local_map::DenseStereoParams& p) {
  section.optional("max_width_px", p.max_width_px);
  section.optional("disparities", p.disparities);
  section.optional("block_size", p.block_size);
  section.optional("uniqueness", p.uniqueness);
  section.optional("speckle_window", p.speckle_window);
  section.optional("speckle_range", p.speckle_range);
  section.optional("stride", p.stride);
  section.optional("max_range_m", p.max_range_m);
}

void read_mask(YamlSection& section, local_map::FlowMaskParams& p) {
  section.optional("enabled", p.enabled);
  section.optional("margin_px", p.margin_px);
}

void read_occupancy(YamlSection& section, local_map::OccupancyParams& p) {
  section.optional("resolution_m", p.resolution_m);
  section.optional("hit_probability", p.hit_probability);
  section.optional("miss_probability", p.miss_probability);
  section.optional("clamp_min", p.clamp_min);
  section.optional("clamp_max", p.clamp_max);
  section.optional("occupied_probability", p.occupied_probability);
  section.optional("extent_m", p.extent_m);
  section.optional("height_window_m", p.height_window_m);
  section.optional("prune_every_m", p.prune_every_m);
}

void read_grid(YamlSection& section, local_map::GridParams& p) {
  section.optional("cell_m", p.cell_m);
  section.optional("extent_m", p.extent_m);
  section.optional("min_height_m", p.min_height_m);
  section.optional("max_height_m", p.max_height_m);
  section.optional("ground_cell_m", p.ground_cell_m);
  section.optional("ground_radius_cells", p.ground_radius_cells);
  section.optional("ground_outlier_m", p.ground_outlier_m);
}

}  // namespace

void read_map(YamlSection section, MapConfig& map) {
  local_map::LocalMapParams& params = map.params;
  section.optional("enabled", map.enabled);
  section.optional("rate_hz", params.rate_hz);
  std::array<std::pair<const char*, YamlSection>, 4> subsections{{{"stereo", section.section("stereo")},
                                                                  {"mask", section.section("mask")},
                                                                  {"occupancy", section.section("occupancy")},
                                                                  {"grid", section.section("grid")}}};
  read_stereo(subsections[0].second, params.stereo);
  read_mask(subsections[1].second, params.mask);
  read_occupancy(subsections[2].second, params.occupancy);
  read_grid(subsections[3].second, params.grid);
  if (const hal::Status valid = local_map::validate(params); !valid) {
    // "map.stereo.disparities: why": reported at stereo's key disparities, with its line.
    const std::string& message = valid.error().message;
    const std::size_t colon = message.find(": ");
    const std::string key = message.substr(0, colon).substr(std::string("map.").size());
    const std::string why = colon == std::string::npos ? message : message.substr(colon + 2);
    const std::size_t dot = key.find('.');
    bool reported = false;
    for (auto& [name, subsection] : subsections) {
      if (dot != std::string::npos && key.compare(0, dot, name) == 0) {
        subsection.error(key.substr(dot + 1), why);
        reported = true;
      }
    }
    if (!reported) section.error(key, why);
  }
  for (auto& [name, subsection] : subsections) subsection.finish();
  section.finish();
}

}  // namespace ravon::rig::detail
