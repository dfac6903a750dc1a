#include "fake_stereo/source.hpp"

#include "mocks/dataset/playback_stereo_camera.hpp"
#include "mocks/dataset/stereo_dataset.hpp"

namespace ravon::fake_stereo {

hal::Result<FrameLibrary> load_library(const SourceOptions& options) {
  if (options.kind == "synthetic") {
    SyntheticStereoSource source(options.synthetic);
    return FrameLibrary::read(source, options.first_frame, options.max_frames);
  }
  if (options.kind == "dataset" || options.kind == "recording") {
    if (options.path.empty()) {
      return hal::make_error(hal::ErrorCode::kConfig, "--source " + options.kind + " needs --path FOLDER");
    }
    // load_stereo_dataset reads KITTI, ASL/EuRoC and ravon recordings (ASL layout) by what the folder holds.
    auto dataset = mocks::dataset::load_stereo_dataset(options.path);
    if (!dataset) return tl::unexpected(dataset.error());
    mocks::dataset::PlaybackStereoCamera source(std::move(*dataset));
    return FrameLibrary::read(source, options.first_frame, options.max_frames);
  }
  return hal::make_error(hal::ErrorCode::kConfig, "unknown source '" + options.kind + "'");
}

}  // namespace ravon::fake_stereo
