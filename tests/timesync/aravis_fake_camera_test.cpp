// Real camera stamps: Aravis's in-process fake GigE Vision camera on loopback streams frames; each buffer's
// device timestamp and Aravis's system (arrival) timestamp go into a ClockMapper. The fake camera stamps
// frames with the host's own realtime clock, so here the device clock is the system clock: the mapped time
// must land between the device stamp and the arrival, and scatter far less than the arrivals do.
#include <arv.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "timesync/clock_mapper.hpp"

namespace ravon::timesync {
namespace {

struct GObjectUnref {
  void operator()(void* object) const {
    if (object != nullptr) g_object_unref(object);
  }
};
template <typename T>
using GPtr = std::unique_ptr<T, GObjectUnref>;

struct Stamped {
  std::int64_t device_ns;
  std::int64_t arrival_ns;
  std::int64_t mapped_ns;
};

std::int64_t spread(const std::vector<std::int64_t>& values) {
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  return *high - *low;
}

TEST(AravisFakeCameraStamps, MapOntoSystemTime) {
  GPtr<ArvGvFakeCamera> fake(arv_gv_fake_camera_new("127.0.0.1", "RAVONTSYNC"));
  ASSERT_TRUE(fake && arv_gv_fake_camera_is_running(fake.get()))
      << "the fake GigE camera did not start on 127.0.0.1";
  GError* error = nullptr;
  GPtr<ArvCamera> camera(arv_camera_new("127.0.0.1", &error));
  ASSERT_TRUE(camera) << (error ? error->message : "no camera at 127.0.0.1");
  // On loopback: no packet socket, socket buffer sized to the payload (DESIGN.md, "Real components").
  arv_camera_gv_set_stream_options(camera.get(), ARV_GV_STREAM_OPTION_PACKET_SOCKET_DISABLED);
  constexpr std::size_t kFramesPerSecond = 30;
  arv_camera_set_frame_rate(camera.get(), static_cast<double>(kFramesPerSecond), &error);
  ASSERT_EQ(error, nullptr) << error->message;
  GPtr<ArvStream> stream(arv_camera_create_stream(camera.get(), nullptr, nullptr, &error));
  ASSERT_TRUE(stream) << (error ? error->message : "no stream");
  g_object_set(stream.get(), "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_AUTO, nullptr);
  const guint payload = arv_camera_get_payload(camera.get(), &error);
  ASSERT_EQ(error, nullptr) << error->message;
  for (int i = 0; i < 8; ++i) arv_stream_push_buffer(stream.get(), arv_buffer_new(payload, nullptr));
  arv_camera_start_acquisition(camera.get(), &error);
  ASSERT_EQ(error, nullptr) << error->message;

  const ClockMapperConfig config{};
  auto mapper = ClockMapper::create(config);
  ASSERT_TRUE(mapper) << mapper.error().message;
  // The scatter is judged once the mapper's window spans min_hull_span_ns (10 s), from where it trusts the
  // skew of its hull. Over 3 s, that skew alone swung the mapped time by 0.4-0.7 ms and failed 2 runs in 10.
  const std::size_t judged_from =
      kFramesPerSecond * static_cast<std::size_t>(config.envelope.min_hull_span_ns / 1'000'000'000 + 1);
  const std::size_t wanted = judged_from + 3 * kFramesPerSecond;
  std::vector<Stamped> frames;
  int timeouts = 0;
  while (frames.size() < wanted && timeouts < 10) {
    ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream.get(), 1'000'000);
    if (buffer == nullptr) {
      ++timeouts;
      continue;
    }
    if (arv_buffer_get_status(buffer) == ARV_BUFFER_STATUS_SUCCESS) {
      const hal::DeviceTime device{arv_buffer_get_timestamp(buffer), 1'000'000'000, 64};
      const hal::HostTime arrival{static_cast<std::int64_t>(arv_buffer_get_system_timestamp(buffer))};
      auto mapped = mapper->update(device, arrival);
      ASSERT_TRUE(mapped) << mapped.error().message;
      EXPECT_FALSE(mapped->has(MapFlag::kReset)) << "frame " << frames.size();
      frames.push_back({static_cast<std::int64_t>(device.ticks), arrival.ns, mapped->system.ns});
    }
    arv_stream_push_buffer(stream.get(), buffer);
  }
  arv_camera_stop_acquisition(camera.get(), nullptr);
  ASSERT_GE(frames.size(), wanted - kFramesPerSecond)
      << "too few frames arrived (" << timeouts << " timeouts)";
  EXPECT_TRUE(mapper->ready());

  std::vector<std::int64_t> mapped_offsets;
  std::vector<std::int64_t> arrival_offsets;
  for (std::size_t i = 30; i < frames.size(); ++i) {
    const Stamped& f = frames[i];
    EXPECT_GT(f.mapped_ns, frames[i - 1].mapped_ns) << "frame " << i;
    EXPECT_GE(f.mapped_ns, f.device_ns - 1'000'000) << "frame " << i;
    EXPECT_LE(f.mapped_ns, f.arrival_ns + 100'000) << "frame " << i;
    if (i < judged_from) continue;
    mapped_offsets.push_back(f.mapped_ns - f.device_ns);
    arrival_offsets.push_back(f.arrival_ns - f.device_ns);
  }
  // Relative to the arrivals' scatter, which a loaded or sanitised run widens: a fixed bound flaked in CI
  // (0.60 ms mapped against 1.72 ms of arrival scatter). Below 0.25 ms there is too little to halve.
  const std::int64_t arrival_scatter = spread(arrival_offsets);
  EXPECT_LT(spread(mapped_offsets), std::max<std::int64_t>(arrival_scatter / 2, 250'000))
      << "arrival scatter " << arrival_scatter << " ns";
}

}  // namespace
}  // namespace ravon::timesync
