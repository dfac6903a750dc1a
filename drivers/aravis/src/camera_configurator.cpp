#include "camera_configurator.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "glib_ptr.hpp"

namespace ravon::aravis {
namespace {

struct FormatName {
  std::string_view genicam;
  hal::PixelFormat format;
};
constexpr std::array<FormatName, 6> kDeliverableFormats{{
    {"Mono8", hal::PixelFormat::kMono8},
    {"Mono16", hal::PixelFormat::kMono16},
    {"BayerRG8", hal::PixelFormat::kBayerRG8},
    {"BayerGR8", hal::PixelFormat::kBayerGR8},
    {"BayerGB8", hal::PixelFormat::kBayerGB8},
    {"BayerBG8", hal::PixelFormat::kBayerBG8},
}};

std::optional<hal::PixelFormat> deliverable(std::string_view name) {
  for (const FormatName& entry : kDeliverableFormats) {
    if (entry.genicam == name) return entry.format;
  }
  return std::nullopt;
}

std::string number(double value) {
  std::string text = std::to_string(value);
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text;
}

bool close_enough(double wanted, double got) {
  return std::abs(wanted - got) <= std::max(1e-6, 0.01 * std::abs(wanted));
}

class Configurator {
 public:
  Configurator(ArvCamera* camera, std::string label) : camera_(camera), label_(std::move(label)) {}

  hal::Result<AcceptedFormat> run(const CameraConfig& config) {
    arv_camera_set_range_check_policy(camera_, ARV_RANGE_CHECK_POLICY_ENABLE);
    AcceptedFormat accepted;
    if (auto format = pixel_format(config.pixel_format); format) {
      accepted.pixel_format = *format;
    } else {
      return tl::unexpected(format.error());
    }
    if (config.roi) {
      if (auto status = region(*config.roi); !status) return tl::unexpected(status.error());
    }
    if (auto status = exposure(config); !status) return tl::unexpected(status.error());
    if (auto status = gain(config); !status) return tl::unexpected(status.error());
    if (auto status = timing(config); !status) return tl::unexpected(status.error());
    if (auto status = transport(config); !status) return tl::unexpected(status.error());
    ErrorSlot error;
    gint x = 0, y = 0;
    arv_camera_get_region(camera_, &x, &y, &accepted.width, &accepted.height, error.out());
    if (error) return failed("region", "(read back)", error);
    return accepted;
  }

 private:
  tl::unexpected<hal::Error> refused(const std::string& setting, const std::string& value,
                                     const std::string& why) const {
    return hal::make_error(hal::ErrorCode::kConfig,
                           label_ + ": " + setting + " " + value + " refused: " + why);
  }
  // An Aravis error while setting a value: a refusal, or (kIo) a camera that did not answer.
  tl::unexpected<hal::Error> failed(const std::string& setting, const std::string& value,
                                    ErrorSlot& error) const {
    if (error.transport_failure()) {
      return hal::make_error(hal::ErrorCode::kIo,
                             label_ + ": " + setting + " " + value + " not applied: " + error.message());
    }
    return refused(setting, value, error.message());
  }

  hal::Result<hal::PixelFormat> pixel_format(const std::string& name) {
    const std::optional<hal::PixelFormat> format = deliverable(name);
    std::string deliverable_names;
    for (const FormatName& entry : kDeliverableFormats) {
      deliverable_names += (deliverable_names.empty() ? "" : ", ") + std::string(entry.genicam);
    }
    if (!format) {
      return refused("pixel format", "'" + name + "'", "the driver delivers only " + deliverable_names);
    }
    ErrorSlot error;
    guint count = 0;
    const char** available = arv_camera_dup_available_pixel_formats_as_strings(camera_, &count, error.out());
    std::string offered;
    bool found = false;
    for (guint i = 0; available != nullptr && i < count; ++i) {
      offered += (offered.empty() ? "" : ", ") + std::string(available[i]);
      found = found || name == available[i];
    }
    g_free(static_cast<gpointer>(available));
    if (!found) return refused("pixel format", "'" + name + "'", "the camera offers " + offered);
    arv_camera_set_pixel_format_from_string(camera_, name.c_str(), error.out());
    if (error) return failed("pixel format", "'" + name + "'", error);
    const char* now = arv_camera_get_pixel_format_as_string(camera_, error.out());
    if (error || now == nullptr || name != now) {
      return refused("pixel format", "'" + name + "'",
                     "the camera reads back '" + std::string(now != nullptr ? now : "?") + "'");
    }
    return *format;
  }

  hal::Status region(const Roi& roi) {
    const std::string value = std::to_string(roi.width) + "x" + std::to_string(roi.height) + "+" +
                              std::to_string(roi.x) + "+" + std::to_string(roi.y);
    ErrorSlot error;
    gint sensor_width = 0, sensor_height = 0, min_width = 0, max_width = 0, min_height = 0, max_height = 0;
    arv_camera_get_sensor_size(camera_, &sensor_width, &sensor_height, error.out());
    if (error) return refused("ROI", value, "sensor size unreadable: " + error.message());
    arv_camera_get_width_bounds(camera_, &min_width, &max_width, error.out());
    if (error) return failed("ROI", value, error);
    arv_camera_get_height_bounds(camera_, &min_height, &max_height, error.out());
    if (error) return failed("ROI", value, error);
    const std::string limits = "the sensor is " + std::to_string(sensor_width) + "x" +
                               std::to_string(sensor_height) + ", width " + std::to_string(min_width) + ".." +
                               std::to_string(max_width) + ", height " + std::to_string(min_height) + ".." +
                               std::to_string(max_height);
    if (roi.x < 0 || roi.y < 0 || roi.width < min_width || roi.height < min_height || roi.width > max_width ||
        roi.height > max_height || roi.x + roi.width > sensor_width || roi.y + roi.height > sensor_height) {
      return refused("ROI", value, "out of range: " + limits);
    }
    arv_camera_set_region(camera_, roi.x, roi.y, roi.width, roi.height, error.out());
    if (error) return failed("ROI", value, error);
    gint x = 0, y = 0, width = 0, height = 0;
    arv_camera_get_region(camera_, &x, &y, &width, &height, error.out());
    if (error) return failed("ROI", value, error);
    if (x != roi.x || y != roi.y || width != roi.width || height != roi.height) {
      return refused("ROI", value,
                     "the camera reads back " + std::to_string(width) + "x" + std::to_string(height) + "+" +
                         std::to_string(x) + "+" + std::to_string(y) + " (" + limits + ")");
    }
    return {};
  }

  hal::Status exposure(const CameraConfig& config) {
    ErrorSlot error;
    if (config.auto_exposure) {
      if (!arv_camera_is_exposure_auto_available(camera_, error.out()) || error) {
        return refused("exposure", "auto", "the camera has no automatic exposure");
      }
      arv_camera_set_exposure_time_auto(camera_, ARV_AUTO_CONTINUOUS, error.out());
      if (error) return failed("exposure", "auto", error);
      return {};
    }
    if (!config.exposure_us) return {};
    const std::string value = number(*config.exposure_us) + " us";
    if (arv_camera_is_exposure_auto_available(camera_, nullptr)) {
      arv_camera_set_exposure_time_auto(camera_, ARV_AUTO_OFF, error.out());
      if (error)
        return refused("exposure", value, "cannot switch automatic exposure off: " + error.message());
    }
    double min = 0, max = 0;
    arv_camera_get_exposure_time_bounds(camera_, &min, &max, error.out());
    if (error) return failed("exposure", value, error);
    if (*config.exposure_us < min || *config.exposure_us > max) {
      return refused("exposure", value, "out of range " + number(min) + ".." + number(max) + " us");
    }
    arv_camera_set_exposure_time(camera_, *config.exposure_us, error.out());
    if (error) return failed("exposure", value, error);
    const double got = arv_camera_get_exposure_time(camera_, error.out());
    if (error || !close_enough(*config.exposure_us, got)) {
      return refused("exposure", value, "the camera reads back " + number(got) + " us");
    }
    return {};
  }

  hal::Status gain(const CameraConfig& config) {
    ErrorSlot error;
    if (config.auto_gain) {
      if (!arv_camera_is_gain_auto_available(camera_, error.out()) || error) {
        return refused("gain", "auto", "the camera has no automatic gain");
      }
      arv_camera_set_gain_auto(camera_, ARV_AUTO_CONTINUOUS, error.out());
      if (error) return failed("gain", "auto", error);
      return {};
    }
    if (!config.gain) return {};
    const std::string value = number(*config.gain);
    if (arv_camera_is_gain_auto_available(camera_, nullptr)) {
      arv_camera_set_gain_auto(camera_, ARV_AUTO_OFF, error.out());
      if (error) return refused("gain", value, "cannot switch automatic gain off: " + error.message());
    }
    double min = 0, max = 0;
    arv_camera_get_gain_bounds(camera_, &min, &max, error.out());
    if (error) return failed("gain", value, error);
    if (*config.gain < min || *config.gain > max) {
      return refused("gain", value, "out of range " + number(min) + ".." + number(max));
    }
    arv_camera_set_gain(camera_, *config.gain, error.out());
    if (error) return failed("gain", value, error);
    const double got = arv_camera_get_gain(camera_, error.out());
    if (error || !close_enough(*config.gain, got)) {
      return refused("gain", value, "the camera reads back " + number(got));
    }
    return {};
  }

  hal::Status timing(const CameraConfig& config) {
    ErrorSlot error;
    if (config.trigger_source) {
      const std::string value = "'" + *config.trigger_source + "'";
      arv_camera_set_trigger(camera_, config.trigger_source->c_str(), error.out());
      if (error) return failed("trigger source", value, error);
      const char* got = arv_camera_get_trigger_source(camera_, error.out());
      if (error || got == nullptr || *config.trigger_source != got) {
        return refused("trigger source", value,
                       "the camera reads back '" + std::string(got != nullptr ? got : "?") + "'");
      }
      return {};
    }
    arv_camera_clear_triggers(camera_, error.out());
    if (error) return failed("trigger", "off", error);
    if (!config.frame_rate_hz) return {};
    const std::string value = number(*config.frame_rate_hz) + " Hz";
    double min = 0, max = 0;
    arv_camera_get_frame_rate_bounds(camera_, &min, &max, error.out());
    if (error) return failed("frame rate", value, error);
    if (*config.frame_rate_hz < min || *config.frame_rate_hz > max) {
      return refused("frame rate", value, "out of range " + number(min) + ".." + number(max) + " Hz");
    }
    arv_camera_set_frame_rate(camera_, *config.frame_rate_hz, error.out());
    if (error) return failed("frame rate", value, error);
    const double got = arv_camera_get_frame_rate(camera_, error.out());
    if (error || !close_enough(*config.frame_rate_hz, got)) {
      return refused("frame rate", value, "the camera reads back " + number(got) + " Hz");
    }
    return {};
  }

  hal::Status transport(const CameraConfig& config) {
    ErrorSlot error;
    if (!arv_camera_is_gv_device(camera_)) {
      if (config.packet_size || config.inter_packet_delay_ns) {
        return refused("packet settings", "", "they apply to GigE Vision cameras only");
      }
      return {};
    }
    if (config.packet_size) {
      const std::string value = std::to_string(*config.packet_size) + " bytes";
      arv_camera_gv_set_packet_size(camera_, static_cast<gint>(*config.packet_size), error.out());
      if (error) return failed("packet size", value, error);
      const guint got = arv_camera_gv_get_packet_size(camera_, error.out());
      if (error || got != *config.packet_size) {
        return refused("packet size", value, "the camera reads back " + std::to_string(got));
      }
    } else {
      arv_camera_gv_auto_packet_size(camera_, error.out());
      if (error) return failed("packet size", "auto", error);
    }
    if (config.inter_packet_delay_ns) {
      const std::string value = std::to_string(*config.inter_packet_delay_ns) + " ns";
      arv_camera_gv_set_packet_delay(camera_, *config.inter_packet_delay_ns, error.out());
      if (error) return failed("inter-packet delay", value, error);
      const gint64 got = arv_camera_gv_get_packet_delay(camera_, error.out());
      if (error ||
          !close_enough(static_cast<double>(*config.inter_packet_delay_ns), static_cast<double>(got))) {
        return refused("inter-packet delay", value, "the camera reads back " + std::to_string(got) + " ns");
      }
    }
    return {};
  }

  ArvCamera* camera_;
  std::string label_;
};

}  // namespace

hal::Result<AcceptedFormat> configure_camera(ArvCamera* camera, const CameraConfig& config,
                                             const std::string& label) {
  return Configurator(camera, label).run(config);
}

}  // namespace ravon::aravis
