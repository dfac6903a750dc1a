#include "map_log.hpp"

#include <cstdio>

namespace ravon::apps {

GridCounts count_cells(const local_map::ObstacleGrid& grid) {
  GridCounts counts;
  for (const std::int8_t cell : grid.cells) {
    if (cell == local_map::kOccupied) {
      ++counts.occupied;
    } else if (cell == local_map::kFree) {
      ++counts.free;
    } else {
      ++counts.unknown;
    }
  }
  return counts;
}

hal::Result<MapLog> MapLog::open(const std::filesystem::path& file) {
  MapLog log;
  log.out_.open(file);
  if (!log.out_) return hal::make_error(hal::ErrorCode::kIo, file.string() + ": cannot open for writing");
  log.out_ << "sequence,t_ns,stereo_ms,insert_ms,project_ms,total_ms,points,occupied_cells,free_cells,"
              "unknown_cells,map_memory_bytes\n";
  return log;
}

void MapLog::write(std::uint64_t index, std::int64_t t_ns, const local_map::LocalMapper& mapper) {
  const local_map::MapTimes& t = mapper.times();
  const GridCounts cells = count_cells(mapper.grid());
  char line[256];
  std::snprintf(line, sizeof line, "%llu,%lld,%.3f,%.3f,%.3f,%.3f,%zu,%zu,%zu,%zu,%zu\n",
                static_cast<unsigned long long>(index), static_cast<long long>(t_ns), t.stereo_ms,
                t.insert_ms, t.project_ms, t.total_ms, mapper.points(), cells.occupied, cells.free,
                cells.unknown, mapper.map().memory_bytes());
  out_ << line;
}

bool MapLog::close() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  return ok && static_cast<bool>(out_);
}

}  // namespace ravon::apps
