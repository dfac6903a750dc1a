#pragma once
// Placement and motion of the disturbers. Each keeps a place in the view: it is anchored in the vehicle's
// heading frame at a forward distance and a bearing, and moves on its own from there (walkers walk to and
// fro, the vehicle crosses, branches and grass sway). One distance scale, shared by all, is steered after
// every frame from the share of the image the disturbers covered, so that the share follows the configured
// coverage.
#include <vector>

#include "mocks/sim/config.hpp"
#include "mocks/sim/disturber.hpp"
#include "mocks/sim/terrain.hpp"
#include "renderer.hpp"

namespace ravon::mocks::sim {

class Disturbers {
 public:
  Disturbers(std::uint64_t seed, const DisturberConfig& config, const RigConfig& rig, int atlas_size);

  const std::vector<MovingMesh>& meshes() const { return meshes_; }
  // Poses at true time t for the vehicle at `world_from_vehicle`, with the current distance scale.
  void poses(std::int64_t t_ns, const Eigen::Isometry3d& world_from_vehicle, const Terrain& terrain,
             std::vector<DisturberState>& out) const;
  // Feeds back the share of the left image that disturbers covered in the frame just rendered.
  void observe_share(double share);
  void reset() { scale_ = initial_scale_; }

 private:
  struct Spec {
    DisturberKind kind;
    double forward_m;       // at scale 1
    double bearing;         // lateral offset per metre of forward distance
    double sway_amplitude;  // lateral (per metre forward) or angular amplitude
    double frequency_hz;
    double phase;
    double frontal_area_m2;
  };
  double target_;
  std::vector<Spec> specs_;
  std::vector<MovingMesh> meshes_;
  double initial_scale_ = 1;
  double scale_ = 1;
};

}  // namespace ravon::mocks::sim
