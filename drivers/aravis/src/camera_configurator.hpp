#pragma once
// Applies a CameraConfig to an open camera and reads every value back: a value the camera refuses or
// changes is an error that names the camera, the setting and the value.
#include <arv.h>

#include <string>

#include "drivers/aravis/rig_config.hpp"
#include "hal/image.hpp"
#include "hal/result.hpp"

namespace ravon::aravis {

struct AcceptedFormat {
  hal::PixelFormat pixel_format = hal::PixelFormat::kMono8;
  int width = 0;
  int height = 0;
};

// `label` names the camera in messages, e.g. "left camera 'LEFT01'".
hal::Result<AcceptedFormat> configure_camera(ArvCamera* camera, const CameraConfig& config,
                                             const std::string& label);

}  // namespace ravon::aravis
