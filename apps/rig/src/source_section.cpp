#include "read_helpers.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {
namespace {

constexpr EnumNames<SourceKind, 5> kSourceKinds{{{"sim", SourceKind::kSim},
                                                 {"gige", SourceKind::kGige},
                                                 {"kitti", SourceKind::kKitti},
                                                 {"asl", SourceKind::kAsl},
                                                 {"recording", SourceKind::kRecording}}};

constexpr EnumNames<mocks::sim::Scenario, 4> kScenarios{{{"track20", mocks::sim::Scenario::kTrack20},
                                                         {"loop", mocks::sim::Scenario::kLoop},
                                                         {"stop", mocks::sim::Scenario::kStop},
                                                         {"slip", mocks::sim::Scenario::kSlip}}};

// The simulated world; the principal point follows the image size, as in ravon-sim.
void read_sim(YamlSection& section, mocks::sim::SimConfig& sim) {
  read_enum(section, "scenario", sim.scenario, kScenarios, true);
  section.optional("seed", sim.seed);
  read_fraction(section, "coverage", sim.disturbers.coverage);
  read_positive(section, "width", sim.rig.width);
  read_positive(section, "height", sim.rig.height);
  read_positive(section, "frame_rate_hz", sim.rig.frame_rate_hz);
  sim.rig.cx = (sim.rig.width - 1) / 2.0;
  sim.rig.cy = (sim.rig.height - 1) / 2.0;
  if (section.has("head")) read_sim_head(section.section("head"), sim.head);
  if (auto valid = mocks::sim::validate(sim); !valid) section.error(valid.error().message);
}

}  // namespace

void read_source(YamlSection section, const std::filesystem::path& base_dir, SourceConfig& source) {
  if (read_enum(section, "kind", source.kind, kSourceKinds, true)) {
    switch (source.kind) {
      case SourceKind::kSim:
        read_sim(section, source.sim);
        break;
      case SourceKind::kGige:
        break;  // the cameras section says which
      case SourceKind::kKitti:
      case SourceKind::kAsl:
      case SourceKind::kRecording:
        read_path(section, "folder", base_dir, source.folder, true);
        break;
    }
  }
  section.finish();
}

}  // namespace ravon::rig::detail
