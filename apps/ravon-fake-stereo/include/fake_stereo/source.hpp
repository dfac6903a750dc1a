#pragma once
// Where the fake cameras' images come from: any hal::StereoCamera, read into a FrameLibrary.
#include <memory>
#include <string>

#include "fake_stereo/frame_library.hpp"
#include "fake_stereo/synthetic_stereo_source.hpp"
#include "mocks/sim/world.hpp"

namespace ravon::fake_stereo {

struct SourceOptions {
  std::string kind = "synthetic";  // synthetic, dataset, recording, sim
  std::string path;                // dataset or recording folder
  std::string sim_scenario = "track20";
  std::uint64_t sim_seed = 1;
  // The simulated head's scripted profile: the images are rendered with it (SimConfig::head.profile).
  mocks::sim::HeadProfile head_profile = mocks::sim::HeadProfile::kFixed;
  std::size_t first_frame = 0;
  std::size_t max_frames = 200;
  SyntheticOptions synthetic;
};

hal::Result<FrameLibrary> load_library(const SourceOptions& options);

// The simulated world of options.sim_scenario, options.sim_seed and options.head_profile.
hal::Result<std::unique_ptr<mocks::sim::SimWorld>> create_sim_world(const SourceOptions& options);

}  // namespace ravon::fake_stereo
