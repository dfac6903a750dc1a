#pragma once
// A fake camera pair for a test: ravon-fake-stereo started as child processes on addresses of the test's
// own (so tests may run in parallel), and the matching driver configuration for loopback.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "drivers/aravis/rig_config.hpp"
#include "fake_stereo/frame_library.hpp"
#include "fake_stereo/loopback_address.hpp"
#include "fake_stereo/source.hpp"
#include "test_support/shared_data.hpp"

namespace ravon::aravis::testing {

struct FakeRigAddresses {
  std::string left_address;
  std::string right_address;
  std::string left_serial;
  std::string right_serial;
};

// The KITTI excerpt when ../shared/data is there, synthetic frames otherwise.
inline fake_stereo::SourceOptions test_source() {
  fake_stereo::SourceOptions source;
  source.max_frames = 20;
  const std::filesystem::path kitti = test_support::shared_data() / "kitti" / "sequences" / "06";
  if (std::filesystem::is_directory(kitti)) {
    source.kind = "dataset";
    source.path = kitti.string();
    return source;
  }
  source.synthetic.width = 640;
  source.synthetic.height = 360;
  source.synthetic.frames = 20;
  source.synthetic.rate_hz = 20;
  return source;
}

inline std::vector<std::string> source_arguments(const fake_stereo::SourceOptions& source) {
  std::vector<std::string> args{"--source", source.kind, "--max-frames", std::to_string(source.max_frames)};
  if (source.kind == "synthetic") {
    for (const auto& extra :
         {std::vector<std::string>{"--synthetic-width", std::to_string(source.synthetic.width)},
          {"--synthetic-height", std::to_string(source.synthetic.height)},
          {"--synthetic-frames", std::to_string(source.synthetic.frames)},
          {"--fps", std::to_string(source.synthetic.rate_hz)}}) {
      args.insert(args.end(), extra.begin(), extra.end());
    }
  } else if (!source.path.empty()) {
    args.insert(args.end(), {"--path", source.path});
  }
  return args;
}

// Starts ravon-fake-stereo serving `cameras` ("both", "left" or "right").
inline ChildProcess serve(const FakeRigAddresses& rig, const fake_stereo::SourceOptions& source,
                          const std::string& cameras, const std::vector<std::string>& extra = {},
                          std::chrono::seconds ready_within = std::chrono::seconds(30)) {
  std::vector<std::string> argv{RAVON_FAKE_STEREO, "--cameras",       cameras,           "--left-address",
                                rig.left_address,  "--right-address", rig.right_address, "--left-serial",
                                rig.left_serial,   "--right-serial",  rig.right_serial};
  const std::vector<std::string> from_source = source_arguments(source);
  argv.insert(argv.end(), from_source.begin(), from_source.end());
  argv.insert(argv.end(), extra.begin(), extra.end());
  return ChildProcess::start(argv, "ready", ready_within);
}

// Why loopback cameras cannot run here, or nothing when they can.
inline std::optional<std::string> loopback_unavailable(const FakeRigAddresses& rig) {
  for (const std::string& address : {rig.left_address, rig.right_address}) {
    if (auto status = fake_stereo::ensure_local_address(address); !status) return status.error().message;
  }
  return std::nullopt;
}

inline StereoRigConfig loopback_config(const FakeRigAddresses& rig) {
  StereoRigConfig config;
  config.left.id = rig.left_serial;
  config.right.id = rig.right_serial;
  config.transport = TransportConfig::loopback();
  config.transport.frame_timeout = std::chrono::milliseconds(1500);  // a busy CI host stalls for a while
  return config;
}

}  // namespace ravon::aravis::testing
