#include "disturbers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mocks/sim/random.hpp"
#include "primitives.hpp"

namespace ravon::mocks::sim {
namespace {

constexpr double kMinForwardM = 1.2;
constexpr double kMaxForwardM = 150.0;

Mesh walker_mesh(const Material& clothing, const Material& skin) {
  Mesh mesh = make_box({-0.12, -0.25, 0.0}, {0.12, -0.03, 0.85}, clothing);  // legs
  mesh.append(make_box({-0.12, 0.03, 0.0}, {0.12, 0.25, 0.85}, clothing));
  mesh.append(make_box({-0.15, -0.27, 0.85}, {0.15, 0.27, 1.5}, clothing));  // torso
  mesh.append(make_box({-0.11, -0.1, 1.5}, {0.11, 0.1, 1.8}, skin));         // head
  return mesh;
}

Mesh vehicle_mesh(const Material& paint) {
  Mesh mesh = make_box({-0.9, -2.1, 0.35}, {0.9, 2.1, 1.0}, paint);   // body, long axis along y
  mesh.append(make_box({-0.8, -1.0, 1.0}, {0.8, 1.1, 1.55}, paint));  // cabin
  return mesh;
}

Mesh branch_mesh(const Material& leaves, Rng& rng) {
  // Hangs below its pivot: a leafy lump under a thin bough.
  Mesh mesh = make_box({-0.05, -0.9, -0.08}, {0.05, 0.9, 0.0}, leaves);
  Eigen::Isometry3d lump = Eigen::Isometry3d::Identity();
  lump.translation() = Eigen::Vector3d(0, 0, -0.6);
  mesh.append(placed(make_blob({0.25, 0.9, 0.55}, 0.3, leaves, rng), lump));
  return mesh;
}

Mesh grass_mesh(const Material& grass, Rng& rng) {
  Mesh mesh;
  for (int i = 0; i < 7; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(rng.uniform(-0.25, 0.25), -0.7 + 0.23 * i, 0);
    mesh.append(placed(make_tuft(0.45, 0.65, grass, rng), pose));
  }
  return mesh;
}

}  // namespace

const char* to_string(DisturberKind kind) {
  switch (kind) {
    case DisturberKind::kWalker:
      return "walker";
    case DisturberKind::kVehicle:
      return "vehicle";
    case DisturberKind::kBranch:
      return "branch";
    case DisturberKind::kGrass:
      return "grass";
  }
  return "unknown";
}

Disturbers::Disturbers(std::uint64_t seed, const DisturberConfig& config, const RigConfig& rig,
                       int atlas_size)
    : target_(config.coverage) {
  if (target_ <= 0) return;
  const double tan_half_fov = (rig.width / 2.0) / rig.fx;
  // Spread over the view at different distances; bearings are fractions of the half field of view.
  specs_ = {
      {DisturberKind::kWalker, 9.0, -0.55, 0.15, 0.13, 0.0, 0.9},
      {DisturberKind::kWalker, 12.0, 0.1, 0.12, 0.11, 2.0, 0.9},
      {DisturberKind::kWalker, 7.0, 0.6, 0.15, 0.15, 4.0, 0.9},
      {DisturberKind::kVehicle, 16.0, 0.0, 0.45, 0.06, 1.0, 6.3},
      {DisturberKind::kBranch, 5.0, -0.45, 0.3, 0.45, 0.5, 1.8},
      {DisturberKind::kBranch, 6.0, 0.5, 0.25, 0.37, 2.5, 1.8},
      {DisturberKind::kGrass, 4.5, -0.2, 0.25, 0.8, 1.5, 0.7},
      {DisturberKind::kGrass, 5.5, 0.3, 0.2, 0.9, 3.5, 0.7},
  };
  Rng rng(seed, Stream::kDisturbers);
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    Spec& spec = specs_[i];
    spec.bearing *= tan_half_fov;
    spec.phase += rng.uniform(0, 2 * std::numbers::pi);
    const auto tile_material = [&](AtlasTile tile) {
      return Material{tile_rect(tile, atlas_size), static_cast<float>(rng.uniform(0.85, 1.1))};
    };
    Mesh mesh;
    switch (spec.kind) {
      case DisturberKind::kWalker: {
        const Material clothing = tile_material(i % 2 == 0 ? AtlasTile::kClothing0 : AtlasTile::kClothing1);
        const Material skin = tile_material(AtlasTile::kRock1);
        mesh = walker_mesh(clothing, skin);
        break;
      }
      case DisturberKind::kVehicle:
        mesh = vehicle_mesh(tile_material(AtlasTile::kVehicle));
        break;
      case DisturberKind::kBranch:
        mesh = branch_mesh(tile_material(AtlasTile::kBranch), rng);
        break;
      case DisturberKind::kGrass:
        mesh = grass_mesh(tile_material(AtlasTile::kGrass), rng);
        break;
    }
    meshes_.push_back({std::move(mesh), static_cast<std::uint8_t>(i + 1)});
  }
  // Open-loop first guess: the share scales with 1 / distance^2.
  double share_at_unit_scale = 0;
  for (const Spec& spec : specs_)
    share_at_unit_scale += spec.frontal_area_m2 * rig.fx * rig.fy / (spec.forward_m * spec.forward_m);
  share_at_unit_scale /= static_cast<double>(rig.width) * rig.height;
  initial_scale_ = std::sqrt(share_at_unit_scale / target_);
  scale_ = initial_scale_;
}

void Disturbers::poses(std::int64_t t_ns, const Eigen::Isometry3d& world_from_vehicle, const Terrain& terrain,
                       std::vector<DisturberState>& out) const {
  out.clear();
  const double t = static_cast<double>(t_ns) * 1e-9;
  const Eigen::Vector3d forward_3d = world_from_vehicle.linear().col(0);
  const double yaw = std::atan2(forward_3d.y(), forward_3d.x());
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d left(-heading.y(), heading.x());
  const Eigen::Vector2d origin = world_from_vehicle.translation().head<2>();
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const Spec& spec = specs_[i];
    const double forward = std::clamp(spec.forward_m * scale_, kMinForwardM, kMaxForwardM);
    const double wave = std::sin(2 * std::numbers::pi * spec.frequency_hz * t + spec.phase);
    double lateral = spec.bearing * forward;
    Eigen::Matrix3d sway = Eigen::Matrix3d::Identity();
    double lift = 0;
    switch (spec.kind) {
      case DisturberKind::kWalker:
      case DisturberKind::kVehicle:
        lateral += spec.sway_amplitude * forward * wave;
        if (spec.kind == DisturberKind::kWalker)
          lift = 0.03 * std::abs(std::sin(4 * std::numbers::pi * spec.frequency_hz * t));
        break;
      case DisturberKind::kBranch:
        // Hangs in the upper part of the view, swinging about its pivot.
        lift = 1.5 + 0.28 * forward;
        sway = (Eigen::AngleAxisd(spec.sway_amplitude * wave, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(
                    0.5 * spec.sway_amplitude * std::cos(1.3 * 2 * std::numbers::pi * spec.frequency_hz * t),
                    Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
        break;
      case DisturberKind::kGrass:
        sway = (Eigen::AngleAxisd(spec.sway_amplitude * wave, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(
                    0.6 * spec.sway_amplitude * std::sin(1.7 * 2 * std::numbers::pi * spec.frequency_hz * t),
                    Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
        break;
    }
    const Eigen::Vector2d ground = origin + forward * heading + lateral * left;
    DisturberState state;
    state.id = meshes_[i].id;
    state.kind = spec.kind;
    state.world_from_object.linear() =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * sway;
    state.world_from_object.translation() =
        Eigen::Vector3d(ground.x(), ground.y(), terrain.height(ground.x(), ground.y()) + lift);
    out.push_back(state);
  }
}

void Disturbers::observe_share(double share) {
  if (specs_.empty()) return;
  // The share goes with 1 / scale^2; a damped step towards the target, limited per frame to keep motion
  // smooth.
  const double step = share > 0 ? std::pow(share / target_, 0.4) : 0.85;
  scale_ = std::clamp(scale_ * std::clamp(step, 0.85, 1.18), kMinForwardM / 20.0, kMaxForwardM / 4.0);
}

}  // namespace ravon::mocks::sim
