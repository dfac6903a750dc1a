#include "fake_stereo/wall_cycle.hpp"

#include <cmath>
#include <condition_variable>
#include <mutex>

namespace ravon::fake_stereo {
namespace {

using WallClock = std::chrono::system_clock;

}  // namespace

WallCycle WallCycle::of(std::int64_t source_cycle_ns, std::int64_t source_frame_period_ns,
                        std::int64_t camera_period_ns) {
  // Exactly the cameras' repetition, frames x their period: the servers find their place in it by dividing
  // the wall clock (some 10^8 cycles since 1970), so one nanosecond off here would put them 0.1 s out of
  // step.
  const std::int64_t frames =
      std::llround(static_cast<double>(source_cycle_ns) / static_cast<double>(source_frame_period_ns));
  WallCycle cycle;
  cycle.cycle_wall_ns = frames * camera_period_ns;
  cycle.scale = static_cast<double>(cycle.cycle_wall_ns) / static_cast<double>(source_cycle_ns);
  return cycle;
}

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(WallClock::now().time_since_epoch()).count();
}

bool sleep_until_wall(std::int64_t wall_ns, const std::stop_token& stop) {
  std::mutex mutex;
  std::condition_variable_any wake;
  std::unique_lock lock(mutex);
  const WallClock::time_point due{
      std::chrono::duration_cast<WallClock::duration>(std::chrono::nanoseconds(wall_ns))};
  return !wake.wait_until(lock, stop, due, [] { return false; }) && !stop.stop_requested();
}

}  // namespace ravon::fake_stereo
