#include "fake_stereo/fake_camera.hpp"

#include <arv.h>

#include <algorithm>
#include <cstring>

namespace ravon::fake_stereo {

struct FakeCamera::Handle {
  ArvGvFakeCamera* camera = nullptr;
  const FrameLibrary* library = nullptr;
  bool right = false;
  ~Handle() {
    if (camera != nullptr) g_object_unref(camera);
  }
};

namespace {

// Runs on the fake camera's own thread, once per frame. The buffer is sized for the camera's current
// region and format (its reported size may read 0), and its stamp is replaced by the source's own.
void fill(ArvBuffer* buffer, void* user_data, guint32, guint32, ArvPixelFormat pixel_format) {
  const auto& handle = *static_cast<const FakeCamera::Handle*>(user_data);
  const FrameLibrary& library = *handle.library;
  ArvFakeCamera* camera = arv_gv_fake_camera_get_fake_camera(handle.camera);
  guint32 period_us = 0;
  arv_fake_camera_read_register(camera, ARV_FAKE_CAMERA_REGISTER_ACQUISITION_FRAME_PERIOD_US, &period_us);
  const auto wall_ns = static_cast<std::int64_t>(arv_buffer_get_timestamp(buffer));
  const ServedFrame served = library.select(wall_ns, std::max<std::int64_t>(period_us, 1) * 1000);
  const LibraryFrame& frame = library.frames()[served.index];
  const std::vector<std::uint8_t>& source = handle.right ? frame.right : frame.left;

  const int width = arv_buffer_get_image_width(buffer);
  const int height = arv_buffer_get_image_height(buffer);
  const int x0 = arv_buffer_get_image_x(buffer);
  const int y0 = arv_buffer_get_image_y(buffer);
  const bool wide = pixel_format == ARV_PIXEL_FORMAT_MONO_16;
  const std::size_t bytes = wide ? 2 : 1;
  size_t ignored = 0;
  auto* out = static_cast<std::uint8_t*>(const_cast<void*>(arv_buffer_get_data(buffer, &ignored)));
  std::memset(out, 0, static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * bytes);
  for (int y = 0; y < height; ++y) {
    const int sy = y + y0;
    if (sy >= library.height()) break;
    for (int x = 0; x < width; ++x) {
      const int sx = x + x0;
      if (sx >= library.width()) break;
      const std::uint8_t value =
          source[static_cast<std::size_t>(sy) * static_cast<std::size_t>(library.width()) +
                 static_cast<std::size_t>(sx)];
      std::uint8_t* pixel = out + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                   static_cast<std::size_t>(x)) *
                                      bytes;
      if (wide) {
        pixel[0] = 0;  // little-endian Mono16: the 8-bit value in the high byte
        pixel[1] = value;
      } else {
        pixel[0] = value;
      }
    }
  }
  arv_buffer_set_timestamp(buffer, served.device_ns);
}

}  // namespace

std::int64_t initial_frame_period_ns(const FrameLibrary& library, double rate_hz) {
  const double rate = rate_hz > 0 ? rate_hz : 1e9 / static_cast<double>(library.source_period_ns());
  return static_cast<std::int64_t>(1e6 / rate + 0.5) * 1000;
}

FakeCamera::FakeCamera(const FrameLibrary& library, FakeCameraOptions options)
    : library_(library), options_(std::move(options)), handle_(std::make_unique<Handle>()) {}

FakeCamera::~FakeCamera() = default;

hal::Result<std::unique_ptr<FakeCamera>> FakeCamera::start(const FrameLibrary& library,
                                                           FakeCameraOptions options) {
  if (options.serial.empty() || options.serial.size() >= 16) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "fake camera serial '" + options.serial + "' must have 1 to 15 characters");
  }
  std::unique_ptr<FakeCamera> fake(new FakeCamera(library, std::move(options)));
  const FakeCameraOptions& opts = fake->options_;
  Handle& handle = *fake->handle_;
  handle.library = &fake->library_;
  handle.right = opts.right;
  handle.camera = arv_gv_fake_camera_new(opts.address.c_str(), opts.serial.c_str());
  if (handle.camera == nullptr || !arv_gv_fake_camera_is_running(handle.camera)) {
    return hal::make_error(hal::ErrorCode::kIo,
                           "fake camera " + opts.serial + " cannot listen on " + opts.address +
                               " (is the address on an interface, and its GVCP port 3956 free?)");
  }
  g_object_set(handle.camera, "gvsp-lost-ratio", opts.lost_per_thousand / 1000.0, nullptr);
  ArvFakeCamera* camera = arv_gv_fake_camera_get_fake_camera(handle.camera);
  arv_fake_camera_write_register(camera, ARV_FAKE_CAMERA_REGISTER_WIDTH,
                                 static_cast<guint32>(library.width()));
  arv_fake_camera_write_register(camera, ARV_FAKE_CAMERA_REGISTER_HEIGHT,
                                 static_cast<guint32>(library.height()));
  arv_fake_camera_write_register(camera, ARV_FAKE_CAMERA_REGISTER_ACQUISITION_FRAME_PERIOD_US,
                                 static_cast<guint32>(initial_frame_period_ns(library, opts.rate_hz) / 1000));
  arv_fake_camera_set_fill_pattern(camera, fill, &handle);
  return fake;
}

}  // namespace ravon::fake_stereo
