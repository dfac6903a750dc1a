#include "fake_stereo/source.hpp"

#include "mocks/dataset/playback_stereo_camera.hpp"
#include "mocks/dataset/stereo_dataset.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "mocks/sim/stereo_camera.hpp"

namespace ravon::fake_stereo {

hal::Result<std::unique_ptr<mocks::sim::SimWorld>> create_sim_world(const SourceOptions& options) {
  mocks::sim::SimConfig config;
  config.seed = options.sim_seed;
  auto scenario = mocks::sim::scenario_from_name(options.sim_scenario);
  if (!scenario) return tl::unexpected(scenario.error());
  config.scenario = *scenario;
  config.head.profile = options.head_profile;
  return mocks::sim::SimWorld::create(config);
}

hal::Result<FrameLibrary> load_library(const SourceOptions& options) {
  if (options.kind == "synthetic") {
    SyntheticStereoSource source(options.synthetic);
    return FrameLibrary::read(source, options.first_frame, options.max_frames);
  }
  if ((options.kind == "dataset" || options.kind == "recording") && options.path.empty()) {
    return hal::make_error(hal::ErrorCode::kConfig, "--source " + options.kind + " needs --path FOLDER");
  }
  if (options.kind == "dataset") {
    auto dataset = mocks::dataset::load_stereo_dataset(options.path);  // KITTI or ASL/EuRoC
    if (!dataset) return tl::unexpected(dataset.error());
    mocks::dataset::PlaybackStereoCamera source(std::move(*dataset));
    return FrameLibrary::read(source, options.first_frame, options.max_frames);
  }
  if (options.kind == "recording") {
    auto source = mocks::recording::open_recording_camera(options.path);  // original device stamps
    if (!source) return tl::unexpected(source.error());
    return FrameLibrary::read(**source, options.first_frame, options.max_frames);
  }
  if (options.kind == "sim") {
    auto world = create_sim_world(options);
    if (!world) return tl::unexpected(world.error());
    mocks::sim::SimStereoCamera source(std::shared_ptr<mocks::sim::SimWorld>(std::move(*world)),
                                       mocks::sim::Playback::kAsFastAsRead);
    return FrameLibrary::read(source, options.first_frame, options.max_frames);
  }
  return hal::make_error(hal::ErrorCode::kConfig, "unknown source '" + options.kind + "'");
}

}  // namespace ravon::fake_stereo
