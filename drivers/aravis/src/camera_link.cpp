#include "camera_link.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "drivers/aravis/discovery.hpp"

namespace ravon::aravis {
namespace {

constexpr guint64 kPopTimeoutUs = 100'000;

struct LostFlagHandle {
  std::shared_ptr<void> keep;
  std::atomic<bool>* lost;
};

// Runs on Aravis's heartbeat thread: only raise the flag that the streaming thread polls.
void on_control_lost(ArvDevice*, gpointer user_data) {
  static_cast<LostFlagHandle*>(user_data)->lost->store(true);
}

void free_lost_flag(gpointer user_data, GClosure*) {
  delete static_cast<LostFlagHandle*>(user_data);
}

std::uint64_t info(ArvStream* stream, const char* name) {
  return arv_stream_get_info_uint64_by_name(stream, name);
}

}  // namespace

CameraLink::CameraLink(Side side, CameraConfig camera, TransportConfig transport, FrameSink& sink)
    : side_(side),
      camera_config_(std::move(camera)),
      transport_(transport),
      sink_(sink),
      label_(std::string(to_string(side)) + " camera '" + camera_config_.id + "'") {}

CameraLink::~CameraLink() {
  stop();
}

hal::Status CameraLink::open() {
  return connect();
}

hal::Status CameraLink::connect() {
  auto session = std::make_unique<Session>();
  ErrorSlot error;
  // A GigE camera seen before is opened by its address first: that skips a discovery broadcast, which
  // matters for reconnecting quickly. Its serial must still match, or the full discovery runs.
  if (!known_address_.empty()) {
    session->camera.reset(arv_camera_new(known_address_.c_str(), error.out()));
    const char* serial =
        session->camera ? arv_camera_get_device_serial_number(session->camera.get(), nullptr) : nullptr;
    if (serial == nullptr || known_serial_ != serial) session->camera.reset();
  }
  if (!session->camera) {
    auto visible = resolve_camera(camera_config_.id);
    if (!visible) return hal::make_error(visible.error().code, label_ + ": " + visible.error().message);
    session->camera.reset(arv_camera_new(visible->device_id.c_str(), error.out()));
    if (error || !session->camera) {
      return hal::make_error(hal::ErrorCode::kIo,
                             label_ + ": cannot open " + visible->device_id + ": " + error.message());
    }
    if (visible->protocol == "GigEVision") {
      known_address_ = visible->address;
      known_serial_ = visible->serial;
    }
  }
  ArvCamera* camera = session->camera.get();
  auto format = configure_camera(camera, camera_config_, label_);
  if (!format) return tl::unexpected(format.error());
  session->format = *format;
  if (arv_camera_is_gv_device(camera)) {
    arv_camera_gv_set_stream_options(camera, transport_.packet_socket_disabled
                                                 ? ARV_GV_STREAM_OPTION_PACKET_SOCKET_DISABLED
                                                 : ARV_GV_STREAM_OPTION_NONE);
  }
  session->payload = arv_camera_get_payload(camera, error.out());
  if (error || session->payload == 0) {
    return hal::make_error(hal::ErrorCode::kIo,
                           label_ + ": cannot read the payload size: " + error.message());
  }
  auto* handle = new LostFlagHandle{session->lost, &session->lost->lost};
  session->control_lost_handler =
      g_signal_connect_data(arv_camera_get_device(camera), "control-lost", G_CALLBACK(on_control_lost),
                            handle, free_lost_flag, GConnectFlags{});
  session_ = std::move(session);
  return {};
}

hal::Status CameraLink::start_stream() {
  ErrorSlot error;
  ArvCamera* camera = session_->camera.get();
  session_->stream.reset(arv_camera_create_stream(camera, nullptr, nullptr, error.out()));
  if (error || !session_->stream) {
    return hal::make_error(hal::ErrorCode::kIo, label_ + ": cannot create a stream: " + error.message());
  }
  if (ARV_IS_GV_STREAM(session_->stream.get())) {
    g_object_set(
        session_->stream.get(), "socket-buffer",
        transport_.socket_buffer_auto ? ARV_GV_STREAM_SOCKET_BUFFER_AUTO : ARV_GV_STREAM_SOCKET_BUFFER_FIXED,
        nullptr);
  }
  session_->pool =
      BufferPool::create(session_->stream.get(), session_->payload, transport_.buffers_per_camera);
  arv_camera_set_acquisition_mode(camera, ARV_ACQUISITION_MODE_CONTINUOUS, error.out());
  if (error)
    return hal::make_error(hal::ErrorCode::kIo, label_ + ": acquisition mode refused: " + error.message());
  arv_camera_start_acquisition(camera, error.out());
  if (error)
    return hal::make_error(hal::ErrorCode::kIo, label_ + ": cannot start acquisition: " + error.message());
  session_->last_frame = std::chrono::steady_clock::now();
  return {};
}

void CameraLink::close_session(bool camera_gone) {
  if (!session_) return;
  if (session_->stream) {
    read_stream_counters();
    std::lock_guard lock(statistics_mutex_);
    earlier_streams_.completed = statistics_.completed;
    earlier_streams_.failed = statistics_.failed;
    earlier_streams_.underruns = statistics_.underruns;
    earlier_streams_.resent_packets = statistics_.resent_packets;
    earlier_streams_.missing_packets = statistics_.missing_packets;
  }
  if (!camera_gone && session_->stream) arv_camera_stop_acquisition(session_->camera.get(), nullptr);
  if (session_->control_lost_handler != 0) {
    g_signal_handler_disconnect(arv_camera_get_device(session_->camera.get()),
                                session_->control_lost_handler);
  }
  // Images still lent keep their stream (and its buffers) alive until they are let go.
  session_.reset();
}

void CameraLink::start() {
  {
    std::lock_guard lock(stop_mutex_);
    if (thread_.joinable()) return;
    stopping_ = false;
  }
  thread_ = std::thread([this] { run(); });
}

void CameraLink::stop() {
  {
    std::lock_guard lock(stop_mutex_);
    stopping_ = true;
  }
  stop_signal_.notify_all();
  if (thread_.joinable()) thread_.join();
  close_session(false);
  state_ = ConnectionState::kDisconnected;
}

bool CameraLink::wait_for(std::chrono::milliseconds delay) {
  std::unique_lock lock(stop_mutex_);
  return !stop_signal_.wait_for(lock, delay, [this] { return stopping_; });
}

void CameraLink::read_stream_counters() {
  ArvStream* stream = session_->stream.get();
  guint64 completed = 0, failures = 0, underruns = 0;
  arv_stream_get_statistics(stream, &completed, &failures, &underruns);
  const bool gv = ARV_IS_GV_STREAM(stream);
  const std::uint64_t resent = gv ? info(stream, "n_resent_packets") : 0;
  const std::uint64_t missing = gv ? info(stream, "n_missing_packets") : 0;
  std::lock_guard lock(statistics_mutex_);
  statistics_.completed = earlier_streams_.completed + completed;
  statistics_.failed = earlier_streams_.failed + failures;
  statistics_.underruns = earlier_streams_.underruns + underruns;
  statistics_.resent_packets = earlier_streams_.resent_packets + resent;
  statistics_.missing_packets = earlier_streams_.missing_packets + missing;
}

void CameraLink::handle(ArvBuffer* buffer) {
  const ArvBufferStatus status = arv_buffer_get_status(buffer);
  const AcceptedFormat& format = session_->format;
  if (status == ARV_BUFFER_STATUS_SUCCESS &&
      arv_buffer_get_payload_type(buffer) == ARV_BUFFER_PAYLOAD_TYPE_IMAGE &&
      arv_buffer_get_image_width(buffer) == format.width &&
      arv_buffer_get_image_height(buffer) == format.height) {
    hal::CameraFrame frame;
    frame.image = session_->pool->lend(buffer, format.width, format.height, format.pixel_format);
    frame.stamps.device = hal::DeviceTime{arv_buffer_get_timestamp(buffer), 1'000'000'000, 64};
    frame.stamps.host_arrival =
        hal::HostTime{static_cast<std::int64_t>(arv_buffer_get_system_timestamp(buffer))};
    frame.frame_id = arv_buffer_get_frame_id(buffer);
    session_->last_frame = std::chrono::steady_clock::now();
    {
      std::lock_guard lock(statistics_mutex_);
      ++statistics_.frames;
    }
    sink_.deliver(side_, std::move(frame));
    return;
  }
  session_->pool->give_back(buffer);
  std::lock_guard lock(statistics_mutex_);
  switch (status) {
    case ARV_BUFFER_STATUS_MISSING_PACKETS:
    case ARV_BUFFER_STATUS_WRONG_PACKET_ID:
    case ARV_BUFFER_STATUS_SIZE_MISMATCH:
      ++statistics_.incomplete;
      break;
    case ARV_BUFFER_STATUS_TIMEOUT:
      ++statistics_.timed_out;
      break;
    default:
      ++statistics_.other_failures;
      break;
  }
}

void CameraLink::run() {
  std::chrono::milliseconds backoff = transport_.reconnect_backoff_min;
  bool first_attempt = true;
  if (session_) {
    if (auto status = start_stream(); status) {
      state_ = ConnectionState::kStreaming;
    } else {
      spdlog::warn("{}", status.error().message);
      close_session(true);
    }
  }
  while (true) {
    {
      std::lock_guard lock(stop_mutex_);
      if (stopping_) break;
    }
    if (!session_) {
      if (!first_attempt && !wait_for(backoff)) break;
      hal::Status status = connect();
      if (status) status = start_stream();
      if (!status) {
        spdlog::debug("{} (retrying in {} ms)", status.error().message, backoff.count());
        close_session(true);
        if (!first_attempt) backoff = std::min(backoff * 2, transport_.reconnect_backoff_max);
        first_attempt = false;
        continue;
      }
      backoff = transport_.reconnect_backoff_min;
      sink_.restarted(side_);
      if (state_ == ConnectionState::kLost) {
        std::lock_guard lock(statistics_mutex_);
        ++statistics_.reconnects;
        spdlog::info("{}: reconnected, streaming again", label_);
      }
      state_ = ConnectionState::kStreaming;
      first_attempt = false;
      continue;
    }
    if (ArvBuffer* buffer = arv_stream_timeout_pop_buffer(session_->stream.get(), kPopTimeoutUs))
      handle(buffer);
    read_stream_counters();
    const bool control_lost = session_->lost->lost.load();
    const bool silent = transport_.frame_timeout.count() > 0 &&
                        std::chrono::steady_clock::now() - session_->last_frame > transport_.frame_timeout;
    if (control_lost || silent) {
      spdlog::warn("{}: lost ({}); reconnecting", label_,
                   control_lost
                       ? "control channel lost"
                       : "no frames for " + std::to_string(transport_.frame_timeout.count()) + " ms");
      {
        std::lock_guard lock(statistics_mutex_);
        ++statistics_.losses;
      }
      // Reported before the teardown: releasing a vanished GigE device waits for its control channel
      // to time out.
      state_ = ConnectionState::kLost;
      close_session(true);
      first_attempt = true;  // the first retry comes at once; the backoff grows from the second
    }
  }
}

CameraStreamStatistics CameraLink::statistics() const {
  std::lock_guard lock(statistics_mutex_);
  return statistics_;
}

}  // namespace ravon::aravis
