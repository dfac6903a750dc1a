#pragma once
// GigE Vision and USB3 Vision cameras that Aravis can see from this host.
#include <string>
#include <vector>

#include "hal/result.hpp"

namespace ravon::aravis {

struct VisibleCamera {
  std::string device_id;  // what Aravis opens: "Aravis-Fake-GV01", "Basler-21234567", ...
  std::string vendor;
  std::string model;
  std::string serial;
  std::string address;   // IP address for GigE Vision, bus path for USB3 Vision
  std::string protocol;  // "GigEVision" or "USB3Vision"
};

// Refreshes Aravis's device list (a discovery broadcast on every interface) and returns it.
std::vector<VisibleCamera> list_visible_cameras();

// "vendor model serial at address" lines for error messages; "none" when empty.
std::string describe(const std::vector<VisibleCamera>& cameras);

// The one visible camera whose serial, device id or address equals `id`. A miss names every camera
// that is visible.
hal::Result<VisibleCamera> resolve_camera(const std::string& id);

}  // namespace ravon::aravis
