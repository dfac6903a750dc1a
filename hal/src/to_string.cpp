#include "hal/can.hpp"
#include "hal/image.hpp"
#include "hal/result.hpp"

namespace ravon::hal {

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::kTimeout: return "timeout";
    case ErrorCode::kStopped: return "stopped";
    case ErrorCode::kEndOfStream: return "end of stream";
    case ErrorCode::kDisconnected: return "disconnected";
    case ErrorCode::kInvalidData: return "invalid data";
    case ErrorCode::kConfig: return "configuration";
    case ErrorCode::kIo: return "i/o";
  }
  return "unknown";
}

const char* to_string(PixelFormat format) {
  switch (format) {
    case PixelFormat::kMono8: return "Mono8";
    case PixelFormat::kMono16: return "Mono16";
    case PixelFormat::kBayerRG8: return "BayerRG8";
    case PixelFormat::kBayerGR8: return "BayerGR8";
    case PixelFormat::kBayerGB8: return "BayerGB8";
    case PixelFormat::kBayerBG8: return "BayerBG8";
  }
  return "unknown";
}

const char* to_string(StampSource source) {
  switch (source) {
    case StampSource::kHardware: return "hardware";
    case StampSource::kKernel: return "kernel";
    case StampSource::kUserSpace: return "user";
  }
  return "unknown";
}

const char* to_string(BusState state) {
  switch (state) {
    case BusState::kErrorActive: return "error-active";
    case BusState::kErrorPassive: return "error-passive";
    case BusState::kBusOff: return "bus-off";
    case BusState::kDown: return "down";
  }
  return "unknown";
}

}  // namespace ravon::hal
