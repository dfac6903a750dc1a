#include "drivers/aravis/discovery.hpp"

#include <arv.h>

namespace ravon::aravis {
namespace {

std::string text(const char* value) {
  return value != nullptr ? std::string(value) : std::string();
}

}  // namespace

std::vector<VisibleCamera> list_visible_cameras() {
  arv_update_device_list();
  std::vector<VisibleCamera> cameras;
  const unsigned count = arv_get_n_devices();
  for (unsigned i = 0; i < count; ++i) {
    cameras.push_back(VisibleCamera{text(arv_get_device_id(i)), text(arv_get_device_vendor(i)),
                                    text(arv_get_device_model(i)), text(arv_get_device_serial_nbr(i)),
                                    text(arv_get_device_address(i)), text(arv_get_device_protocol(i))});
  }
  return cameras;
}

std::string describe(const std::vector<VisibleCamera>& cameras) {
  if (cameras.empty()) return "none";
  std::string out;
  for (const VisibleCamera& camera : cameras) {
    if (!out.empty()) out += "; ";
    out += camera.vendor + " " + camera.model + " serial " + camera.serial + " at " + camera.address + " (" +
           camera.protocol + ", id " + camera.device_id + ")";
  }
  return out;
}

hal::Result<VisibleCamera> resolve_camera(const std::string& id) {
  if (id.empty()) return hal::make_error(hal::ErrorCode::kConfig, "camera id is empty");
  const std::vector<VisibleCamera> cameras = list_visible_cameras();
  std::vector<const VisibleCamera*> matches;
  for (const VisibleCamera& camera : cameras) {
    if (camera.serial == id || camera.device_id == id || camera.address == id) matches.push_back(&camera);
  }
  if (matches.size() == 1) return *matches.front();
  if (matches.empty()) {
    return hal::make_error(hal::ErrorCode::kDisconnected,
                           "camera '" + id + "' not found; visible cameras: " + describe(cameras));
  }
  return hal::make_error(hal::ErrorCode::kConfig, "camera id '" + id + "' is ambiguous; it matches " +
                                                      std::to_string(matches.size()) +
                                                      " cameras: " + describe(cameras));
}

}  // namespace ravon::aravis
