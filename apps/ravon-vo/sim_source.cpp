#include "frame_source.hpp"
#include "mocks/sim/world.hpp"

namespace ravon::apps {
namespace {

class SimSource : public FrameSource {
 public:
  explicit SimSource(std::unique_ptr<mocks::sim::SimWorld> world) : world_(std::move(world)) {}
  const hal::StereoCalibration& calibration() const override { return world_->calibration(); }
  TruthFrame truth_frame() const override { return TruthFrame::kVehicle; }
  SourceClock clock() const override { return SourceClock::kSimulated; }
  const mocks::sim::WheelSimulator* simulated_wheels() const override { return &world_->wheels(); }
  const mocks::sim::HeadSimulator* simulated_head() const override { return &world_->head(); }
  const hal::PanTiltChain* simulated_head_chain() const override { return &world_->head_chain(); }
  std::size_t frame_count() const override { return world_->frame_count(); }
  std::string description() const override {
    return std::string("simulated world, scenario ") + mocks::sim::to_string(world_->config().scenario);
  }
  hal::Result<SourceFrame> next() override {
    auto frame = world_->next_frame();
    if (!frame) return tl::unexpected(frame.error());
    SourceFrame out;
    out.stereo = frame->stereo;
    out.t_ns = frame->truth.true_ns;
    out.truth = frame->truth.world_from_vehicle;
    return out;
  }

 private:
  std::unique_ptr<mocks::sim::SimWorld> world_;
};

}  // namespace

hal::Result<std::unique_ptr<FrameSource>> open_simulation(const std::string& scenario,
                                                          double disturber_share) {
  mocks::sim::SimConfig config;
  auto parsed = mocks::sim::scenario_from_name(scenario);
  if (!parsed) return tl::unexpected(parsed.error());
  config.scenario = *parsed;
  config.disturbers.coverage = disturber_share;
  return open_simulation(config);
}

hal::Result<std::unique_ptr<FrameSource>> open_simulation(const mocks::sim::SimConfig& config) {
  auto world = mocks::sim::SimWorld::create(config);
  if (!world) return tl::unexpected(world.error());
  return std::make_unique<SimSource>(std::move(*world));
}

}  // namespace ravon::apps
