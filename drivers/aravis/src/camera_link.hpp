#pragma once
// One camera of the pair: opens and configures it, streams on a thread of its own (the only thread that
// pops its buffers), and when the camera vanishes reconnects with backoff and the same configuration.
#include <arv.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "buffer_pool.hpp"
#include "camera_configurator.hpp"
#include "drivers/aravis/rig_config.hpp"
#include "drivers/aravis/statistics.hpp"
#include "glib_ptr.hpp"
#include "hal/result.hpp"
#include "hal/stereo_frame.hpp"

namespace ravon::aravis {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void deliver(Side side, hal::CameraFrame frame) = 0;
  // The camera starts a new stream (after a reconnection): frames still waiting from it are stale.
  virtual void restarted(Side side) = 0;
};

class CameraLink {
 public:
  CameraLink(Side side, CameraConfig camera, TransportConfig transport, FrameSink& sink);
  ~CameraLink();
  CameraLink(const CameraLink&) = delete;
  CameraLink& operator=(const CameraLink&) = delete;

  // Finds, opens and configures the camera, on the caller's thread, so that bad configuration is
  // reported here.
  hal::Status open();
  void start();
  void stop();

  CameraStreamStatistics statistics() const;
  ConnectionState state() const { return state_.load(); }
  const std::string& label() const { return label_; }

 private:
  struct LostFlag {
    std::atomic<bool> lost{false};
  };
  struct Session {
    GObjectPtr<ArvCamera> camera;
    std::shared_ptr<LostFlag> lost = std::make_shared<LostFlag>();
    gulong control_lost_handler = 0;
    AcceptedFormat format;
    std::size_t payload = 0;
    GObjectPtr<ArvStream> stream;
    std::shared_ptr<BufferPool> pool;
    std::chrono::steady_clock::time_point last_frame;
  };

  hal::Status connect();
  hal::Status start_stream();
  void close_session(bool camera_gone);
  void run();
  void handle(ArvBuffer* buffer);
  void read_stream_counters();
  bool wait_for(std::chrono::milliseconds delay);

  Side side_;
  CameraConfig camera_config_;
  TransportConfig transport_;
  FrameSink& sink_;
  std::string label_;
  std::string known_address_;  // of a GigE camera found before
  std::string known_serial_;
  std::unique_ptr<Session> session_;  // touched only by the streaming thread once started

  std::atomic<ConnectionState> state_{ConnectionState::kDisconnected};
  mutable std::mutex statistics_mutex_;
  CameraStreamStatistics statistics_;       // guarded by statistics_mutex_
  CameraStreamStatistics earlier_streams_;  // Aravis counters of closed sessions, summed

  std::mutex stop_mutex_;
  std::condition_variable stop_signal_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace ravon::aravis
