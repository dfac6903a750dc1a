#include "mocks/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "distortion.hpp"
#include "disturbers.hpp"
#include "mocks/sim/random.hpp"
#include "renderer.hpp"
#include "scene.hpp"
#include "sensor.hpp"
#include "textures.hpp"
#include "timesync/head_kinematics.hpp"

namespace ravon::mocks::sim {
namespace {

Eigen::Isometry3d make_vehicle_from_left(const RigConfig& rig) {
  Eigen::Matrix3d axes;  // columns: the camera's x (right), y (down), z (forward) in the vehicle frame
  axes << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      axes * Eigen::AngleAxisd(-rig.camera_pitch_down_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(rig.camera_forward_m, rig.baseline_m / 2, rig.camera_height_m);
  return pose;
}

hal::CameraIntrinsics intrinsics_of(const RigConfig& rig, bool distorted) {
  hal::CameraIntrinsics intrinsics;
  intrinsics.width = rig.width;
  intrinsics.height = rig.height;
  intrinsics.fx = rig.fx;
  intrinsics.fy = rig.fy;
  intrinsics.cx = rig.cx;
  intrinsics.cy = rig.cy;
  intrinsics.model = distorted ? hal::DistortionModel::kRadialTangential : hal::DistortionModel::kNone;
  intrinsics.distortion = distorted ? rig.distortion : std::array<double, 5>{};
  return intrinsics;
}

}  // namespace

hal::RigidTransform to_rigid_transform(const Eigen::Isometry3d& pose) {
  hal::RigidTransform transform;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) transform.rotation[static_cast<std::size_t>(r * 3 + c)] = pose.linear()(r, c);
    transform.translation[static_cast<std::size_t>(r)] = pose.translation()[r];
  }
  return transform;
}

struct SimWorld::Internals {
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<Disturbers> disturbers;
  Mesh scenery;  // kept after the upload, for obstacle_truth.cpp
  std::unique_ptr<SensorModel> sensor;
  Distortion distortion;
  // Per-frame work buffers, canvas size; allocated once.
  std::array<std::vector<std::uint8_t>, 2> grey;
  std::vector<std::uint8_t> object_id;
  std::vector<float> depth;
  std::array<std::vector<float>, 2> blur_sum;
  cv::Mat distorted;
  std::vector<DisturberState> blur_poses;
  std::vector<Eigen::Isometry3d> world_from_moving;

  explicit Internals(const RigConfig& rig) : distortion(rig) {}
};

SimWorld::SimWorld(const SimConfig& config)
    : config_(config),
      terrain_(config.seed),
      trajectory_(config.scenario, config.wheels, terrain_),
      wheels_(config.seed, config.wheels, trajectory_, config.camera_clock.host_epoch_ns),
      head_chain_(sim_head_chain(config.rig, config.head)),
      head_(config.seed, config.head, trajectory_.duration_ns(), config.camera_clock.host_epoch_ns),
      camera_clock_{static_cast<std::uint64_t>(config.camera_clock.offset_ns), config.camera_clock.skew_ppm,
                    1'000'000'000, 64},
      vehicle_from_left_(make_vehicle_from_left(config.rig)),
      internals_(std::make_unique<Internals>(config.rig)) {}

SimWorld::~SimWorld() = default;

hal::Result<std::unique_ptr<SimWorld>> SimWorld::create(const SimConfig& config) {
  if (auto valid = validate(config); !valid) return tl::unexpected(valid.error());
  std::unique_ptr<SimWorld> world(new SimWorld(config));
  Internals& in = *world->internals_;
  const RigConfig& rig = config.rig;

  const bool distorted = in.distortion.active();
  world->calibration_.left = intrinsics_of(rig, distorted);
  world->calibration_.right = intrinsics_of(rig, distorted);
  Eigen::Isometry3d right_from_left = Eigen::Isometry3d::Identity();
  right_from_left.translation() = Eigen::Vector3d(-rig.baseline_m, 0, 0);
  world->calibration_.right_from_left = to_rigid_transform(right_from_left);
  world->calibration_.body_from_left = to_rigid_transform(world->vehicle_from_left_);
  world->calibration_.rectified = !distorted;

  // The camera free-runs on its own clock: frame i is exposed when the device counter reads
  // offset + i * period; the host sees it after a constant latency plus exponential jitter.
  const double period_ticks = 1e9 / rig.frame_rate_hz;
  // Every frame lies inside the wheel and head samples (one period of the slower one, and its skew, before
  // they end), so that its odometry and head pose can be interpolated.
  const auto sensors_margin_ns = static_cast<std::int64_t>(
      std::ceil(1e9 / std::min(config.wheels.rate_hz, config.head.rate_hz) * 1.001));
  Rng jitter(config.seed, Stream::kCameraJitter);
  std::int64_t previous_arrival = 0;
  for (std::uint64_t i = 0;; ++i) {
    const std::uint64_t ticks =
        world->camera_clock_.offset_ticks +
        static_cast<std::uint64_t>(std::llround(static_cast<double>(i) * period_ticks));
    const auto t_ns = static_cast<std::int64_t>(std::llround(world->camera_clock_.true_ns_at(ticks)));
    if (t_ns > world->trajectory_.duration_ns() - sensors_margin_ns) break;
    hal::Stamps stamps;
    stamps.device = world->camera_clock_.wrap(ticks);
    const std::int64_t arrival =
        std::max(config.camera_clock.host_epoch_ns + t_ns + config.camera_clock.latency_ns +
                     static_cast<std::int64_t>(jitter.exponential(config.camera_clock.jitter_mean_ns)),
                 previous_arrival + 1);
    stamps.host_arrival = hal::HostTime{arrival};
    previous_arrival = arrival;
    world->frame_true_ns_.push_back(t_ns);
    world->frame_stamps_.push_back(stamps);
  }

  in.disturbers = std::make_unique<Disturbers>(config.seed, config.disturbers, rig, config.scene.atlas_size);
  in.sensor = std::make_unique<SensorModel>(config.seed, config.sensor,
                                            static_cast<double>(world->trajectory_.duration_ns()) * 1e-9);
  StaticScene scene = build_static_scene(config.seed, config.scene, world->terrain_, world->trajectory_);
  SceneMeshes meshes;
  meshes.terrain = std::move(scene.terrain);
  meshes.scenery = std::move(scene.scenery);
  meshes.moving = in.disturbers->meshes();
  meshes.terrain_texture = make_terrain_texture(config.seed, config.scene.terrain_texture_size);
  meshes.atlas = make_atlas(config.seed, config.scene.atlas_size);
  auto renderer = Renderer::create(meshes, in.distortion.canvas_width(), in.distortion.canvas_height());
  if (!renderer) return tl::unexpected(renderer.error());
  in.renderer = std::move(*renderer);
  in.scenery = std::move(meshes.scenery);

  const std::size_t canvas = static_cast<std::size_t>(in.distortion.canvas_width()) *
                             static_cast<std::size_t>(in.distortion.canvas_height());
  for (auto& grey : in.grey) grey.resize(canvas);
  in.object_id.resize(canvas);
  in.depth.resize(canvas);
  if (config.sensor.motion_blur_samples > 1)
    for (auto& sum : in.blur_sum) sum.resize(canvas);
  return world;
}

const Mesh& SimWorld::scenery() const {
  return internals_->scenery;
}

const std::vector<MovingMesh>& SimWorld::disturber_meshes() const {
  return internals_->disturbers->meshes();
}

Eigen::Isometry3d SimWorld::vehicle_from_left_at(std::int64_t true_ns) const {
  if (config_.head.profile == HeadProfile::kFixed) return vehicle_from_left_;
  const JointAngles angles = head_.at(true_ns);
  return timesync::vehicle_from_camera(head_chain_, angles.pan_rad, angles.tilt_rad);
}

Eigen::Isometry3d SimWorld::world_from_left_at(std::int64_t true_ns) const {
  return trajectory_.at(true_ns).world_from_vehicle * vehicle_from_left_at(true_ns);
}

std::vector<hal::StampedPose> SimWorld::left_camera_trajectory() const {
  std::vector<hal::StampedPose> poses;
  for (std::int64_t t : frame_true_ns_) poses.push_back({t, to_rigid_transform(world_from_left_at(t))});
  return poses;
}

std::vector<hal::StampedPose> SimWorld::vehicle_trajectory() const {
  std::vector<hal::StampedPose> poses;
  for (std::int64_t t : frame_true_ns_)
    poses.push_back({t, to_rigid_transform(trajectory_.at(t).world_from_vehicle)});
  return poses;
}

void SimWorld::rewind() {
  next_index_ = 0;
  internals_->disturbers->reset();
}

hal::Status SimWorld::render_images(std::int64_t true_ns, const GroundTruthFrame& truth) {
  Internals& in = *internals_;
  const RigConfig& rig = config_.rig;
  PinholeView view{in.distortion.canvas_width(),    in.distortion.canvas_height(),   rig.fx, rig.fy,
                   rig.cx + in.distortion.crop_x(), rig.cy + in.distortion.crop_y(), {}};
  const auto poses_of = [&](const std::vector<DisturberState>& states) {
    in.world_from_moving.clear();
    for (const DisturberState& state : states) in.world_from_moving.push_back(state.world_from_object);
  };
  const std::array<Eigen::Isometry3d, 2> world_from_camera{truth.world_from_left, truth.world_from_right};

  // The ground truth (and, without blur, the images) at the exposure's middle.
  poses_of(truth.disturbers);
  const bool blur = config_.sensor.motion_blur_samples > 1;
  for (int camera = 0; camera < 2; ++camera) {
    RenderTargets targets;
    targets.grey = blur ? nullptr : in.grey[static_cast<std::size_t>(camera)].data();
    if (camera == 0) {
      targets.object_id = in.object_id.data();
      targets.depth_m = in.depth.data();
    }
    if (targets.grey == nullptr && targets.object_id == nullptr) continue;
    view.camera_from_world = world_from_camera[static_cast<std::size_t>(camera)].inverse();
    if (auto rendered = in.renderer->render(view, in.world_from_moving, targets); !rendered) return rendered;
  }
  if (!blur) return {};

  // Motion blur: the mean of renders spread over the exposure time.
  const int samples = config_.sensor.motion_blur_samples;
  for (auto& sum : in.blur_sum) std::fill(sum.begin(), sum.end(), 0.0f);
  for (int sample = 0; sample < samples; ++sample) {
    const double offset_s =
        (static_cast<double>(sample) / (samples - 1) - 0.5) * config_.sensor.exposure_time_s;
    const std::int64_t t = true_ns + static_cast<std::int64_t>(std::llround(offset_s * 1e9));
    const Eigen::Isometry3d world_from_vehicle = trajectory_.at(t).world_from_vehicle;
    in.disturbers->poses(t, world_from_vehicle, terrain_, in.blur_poses);
    poses_of(in.blur_poses);
    for (std::size_t camera = 0; camera < 2; ++camera) {
      const Eigen::Isometry3d world_from_left = world_from_vehicle * vehicle_from_left_at(t);
      const Eigen::Isometry3d camera_pose =
          camera == 0 ? world_from_left
                      : world_from_left * truth.world_from_left.inverse() * truth.world_from_right;
      view.camera_from_world = camera_pose.inverse();
      RenderTargets targets;
      targets.grey = in.grey[camera].data();
      if (auto rendered = in.renderer->render(view, in.world_from_moving, targets); !rendered)
        return rendered;
      for (std::size_t i = 0; i < in.grey[camera].size(); ++i) in.blur_sum[camera][i] += in.grey[camera][i];
    }
  }
  for (std::size_t camera = 0; camera < 2; ++camera)
    for (std::size_t i = 0; i < in.grey[camera].size(); ++i)
      in.grey[camera][i] =
          static_cast<std::uint8_t>(std::lround(in.blur_sum[camera][i] / static_cast<float>(samples)));
  return {};
}

hal::Result<SimFrame> SimWorld::next_frame() {
  if (next_index_ >= frame_count())
    return hal::make_error(hal::ErrorCode::kEndOfStream, std::string("sim: scenario '") +
                                                             to_string(config_.scenario) + "' ends after " +
                                                             std::to_string(frame_count()) + " frames");
  Internals& in = *internals_;
  const RigConfig& rig = config_.rig;
  const std::size_t index = next_index_;
  const std::int64_t t = frame_true_ns_[index];

  SimFrame frame;
  GroundTruthFrame& truth = frame.truth;
  truth.index = index;
  truth.true_ns = t;
  truth.world_from_vehicle = trajectory_.at(t).world_from_vehicle;
  truth.vehicle_from_left = vehicle_from_left_at(t);
  truth.head = head_.at(t);
  truth.world_from_left = truth.world_from_vehicle * truth.vehicle_from_left;
  Eigen::Isometry3d left_from_right = Eigen::Isometry3d::Identity();
  left_from_right.translation() = Eigen::Vector3d(rig.baseline_m, 0, 0);
  truth.world_from_right = truth.world_from_left * left_from_right;
  in.disturbers->poses(t, truth.world_from_vehicle, terrain_, truth.disturbers);
  if (auto rendered = render_images(t, truth); !rendered) return tl::unexpected(rendered.error());

  const int canvas_width = in.distortion.canvas_width();
  const cv::Rect crop(in.distortion.crop_x(), in.distortion.crop_y(), rig.width, rig.height);
  truth.depth_m = cv::Mat(in.distortion.canvas_height(), canvas_width, CV_32F, in.depth.data())(crop).clone();
  truth.object_id =
      cv::Mat(in.distortion.canvas_height(), canvas_width, CV_8U, in.object_id.data())(crop).clone();
  truth.disturber_share = static_cast<double>(cv::countNonZero(truth.object_id)) / (rig.width * rig.height);
  in.disturbers->observe_share(truth.disturber_share);
  truth.gain = in.sensor->gain(static_cast<double>(t) * 1e-9);

  std::array<hal::CameraFrame*, 2> outputs{&frame.stereo.left, &frame.stereo.right};
  for (std::size_t camera = 0; camera < 2; ++camera) {
    cv::Mat canvas(in.distortion.canvas_height(), canvas_width, CV_8U, in.grey[camera].data());
    cv::Mat pinhole_or_distorted;
    if (in.distortion.active()) {
      in.distortion.apply(canvas, in.distorted);
      pinhole_or_distorted = in.distorted;
    } else {
      pinhole_or_distorted = canvas;
    }
    hal::Image image = hal::Image::allocate(rig.width, rig.height, hal::PixelFormat::kMono8);
    const auto bytes = static_cast<std::size_t>(rig.width) * static_cast<std::size_t>(rig.height);
    in.sensor->expose({pinhole_or_distorted.ptr<std::uint8_t>(), bytes}, {image.mutable_data(), bytes},
                      truth.gain, index, static_cast<int>(camera));
    outputs[camera]->image = std::move(image);
    outputs[camera]->stamps = frame_stamps_[index];
    outputs[camera]->frame_id = index;
  }
  frame.stereo.sequence = index;
  ++next_index_;
  return frame;
}

}  // namespace ravon::mocks::sim
