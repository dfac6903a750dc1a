#pragma once
// Pieces the ravon-record/ravon-replay tests share: a temporary folder, a tmpfs of a given size, and the
// simulated DSP's frames on a mock bus.
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "../dataset/temp_folder.hpp"
#include "mocks/can/dsp_emitter.hpp"
#include "mocks/can/scripted_can_bus.hpp"

namespace ravon::record::testing {

using mocks::testing::TempFolder;

class TmpfsMount {
 public:
  TmpfsMount(const std::filesystem::path& folder, const std::string& size) : folder_(folder) {
    std::filesystem::create_directories(folder_);
    const std::string options = "size=" + size;
    if (::mount("tmpfs", folder_.c_str(), "tmpfs", 0, options.c_str()) != 0) error_ = std::strerror(errno);
  }
  ~TmpfsMount() {
    if (error_.empty()) ::umount2(folder_.c_str(), MNT_DETACH);
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  const std::string& error() const { return error_; }

 private:
  std::filesystem::path folder_;
  std::string error_;
};

// Every sample's three DSP frames on a mock bus that ends after them.
inline std::unique_ptr<mocks::can::ScriptedCanBus> dsp_bus(const std::vector<hal::WheelSample>& samples) {
  auto bus = std::make_unique<mocks::can::ScriptedCanBus>(3 * samples.size() + 1);
  mocks::can::DspEmitter emitter(*bus);
  for (const hal::WheelSample& sample : samples) emitter.emit(sample);
  bus->finish();
  return bus;
}

}  // namespace ravon::record::testing
