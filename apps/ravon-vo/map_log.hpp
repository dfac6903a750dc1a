#pragma once
// map.csv: one line per local-map update, written on the map's thread: the frame, the update's stage times,
// the points inserted, the grid's cell counts and the 3D map's memory.
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "hal/result.hpp"
#include "local_map/local_mapper.hpp"

namespace ravon::apps {

struct GridCounts {
  std::size_t occupied = 0, free = 0, unknown = 0;
};
GridCounts count_cells(const local_map::ObstacleGrid& grid);

class MapLog {
 public:
  static hal::Result<MapLog> open(const std::filesystem::path& file);
  void write(std::uint64_t index, std::int64_t t_ns, const local_map::LocalMapper& mapper);
  // Flushes and closes; false when anything failed to be written.
  bool close();

 private:
  std::ofstream out_;
};

}  // namespace ravon::apps
