#include "frame_source.hpp"

namespace ravon::apps {
namespace {

class CameraSource : public FrameSource {
 public:
  CameraSource(std::unique_ptr<hal::StereoCamera> camera, const hal::StereoCalibration& calibration,
               std::string description, std::chrono::milliseconds receive_timeout)
      : camera_(std::move(camera)),
        calibration_(calibration),
        description_(std::move(description)),
        timeout_(receive_timeout) {}
  ~CameraSource() override { camera_->stop(); }

  const hal::StereoCalibration& calibration() const override { return calibration_; }
  TruthFrame truth_frame() const override { return TruthFrame::kVehicle; }
  std::size_t frame_count() const override { return 0; }
  std::string description() const override { return description_; }
  SourceClock clock() const override { return SourceClock::kLive; }
  hal::Status start() override { return camera_->start(); }
  void stop() override { camera_->stop(); }
  hal::CameraStatistics statistics() const override { return camera_->statistics(); }

  hal::Result<SourceFrame> next() override {
    auto pair = camera_->receive(timeout_);
    if (!pair) return tl::unexpected(pair.error());
    SourceFrame frame;
    frame.stereo = std::move(*pair);
    frame.t_ns = frame.stereo.left.stamps.host_arrival.ns;
    return frame;
  }

 private:
  std::unique_ptr<hal::StereoCamera> camera_;
  hal::StereoCalibration calibration_;
  std::string description_;
  std::chrono::milliseconds timeout_;
};

}  // namespace

std::unique_ptr<FrameSource> open_camera(std::unique_ptr<hal::StereoCamera> camera,
                                         const hal::StereoCalibration& calibration, std::string description,
                                         std::chrono::milliseconds receive_timeout) {
  return std::make_unique<CameraSource>(std::move(camera), calibration, std::move(description),
                                        receive_timeout);
}

}  // namespace ravon::apps
