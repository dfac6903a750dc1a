#pragma once
// The simulated world: terrain, scenery, a scripted drive, disturbers, a stereo rig with a sensor model and
// camera clock, and the encoder DSP, all generated from one seed. Frames are rendered in sequence (the
// disturbers' placement for a frame depends on the share they covered in the previous one); the same config
// gives bit-identical frames and samples.
//
// Ground truth per frame refers to the left camera's undistorted pinhole view (intrinsics
// calibration().left with the distortion dropped): depth_m is metric Z in the left camera frame (x right,
// y down, z forward; +infinity for sky), object_id is 0 for the static world and k for disturber k. Poses are
// world_from_X (p_world = T * p_X), see config.hpp for the frames. True time is ns since the scenario start;
// hal stamps carry the simulated camera and host clocks.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "hal/calibration.hpp"
#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "hal/stereo_frame.hpp"
#include "mocks/sim/clocks.hpp"
#include "mocks/sim/config.hpp"
#include "mocks/sim/disturber.hpp"
#include "mocks/sim/head.hpp"
#include "mocks/sim/terrain.hpp"
#include "mocks/sim/trajectory.hpp"
#include "mocks/sim/wheels.hpp"

namespace ravon::mocks::sim {

struct Mesh;        // mocks/sim/mesh.hpp, private to the library
struct MovingMesh;  // mocks/sim/renderer.hpp, private to the library

struct GroundTruthFrame {
  std::uint64_t index = 0;   // frame number, also StereoFrame::sequence and the cameras' frame_id
  std::int64_t true_ns = 0;  // the exposure's middle
  Eigen::Isometry3d world_from_vehicle = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_left = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_right = Eigen::Isometry3d::Identity();
  // The left camera on the vehicle at the exposure's middle: the head's pose (fixed: vehicle_from_left()).
  Eigen::Isometry3d vehicle_from_left = Eigen::Isometry3d::Identity();
  JointAngles head;                        // the head's true joint angles then
  std::vector<DisturberState> disturbers;  // disturbers[k - 1] has id k
  cv::Mat depth_m;                         // CV_32F, height x width
  cv::Mat object_id;                       // CV_8U, height x width
  double disturber_share = 0;              // share of object_id pixels that are not 0
  double gain = 1;                         // the sensor gain applied to this frame
};

struct SimFrame {
  hal::StereoFrame stereo;  // Mono8 images, stamped by the simulated camera clock
  GroundTruthFrame truth;
};

// Eigen pose to the plain hal value (row-major rotation).
hal::RigidTransform to_rigid_transform(const Eigen::Isometry3d& pose);

class SimWorld {
 public:
  static hal::Result<std::unique_ptr<SimWorld>> create(const SimConfig& config);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  const SimConfig& config() const { return config_; }
  // What is rendered: rectified pinhole (rectified = true) or, with distortion, both cameras with the
  // distortion model and rectified = false (rectifying with R = I, P = K gives the pinhole view back).
  // right_from_left = (R = I, t = (-baseline, 0, 0)); body_from_left = vehicle_from_left.
  const hal::StereoCalibration& calibration() const { return calibration_; }
  // The fixed camera; with a moving head (config().head.profile != kFixed), its pose at pan = tilt = 0.
  const Eigen::Isometry3d& vehicle_from_left() const { return vehicle_from_left_; }
  // The pan/tilt unit: its chain (sim_head_chain) and its true motion and reports over the drive.
  const hal::PanTiltChain& head_chain() const { return head_chain_; }
  const HeadSimulator& head() const { return head_; }
  // The left camera on the vehicle at true time t (the head's true pose then).
  Eigen::Isometry3d vehicle_from_left_at(std::int64_t true_ns) const;
  const Terrain& terrain() const { return terrain_; }
  const Trajectory& trajectory() const { return trajectory_; }
  const WheelSimulator& wheels() const { return wheels_; }
  const DeviceClock& camera_clock() const { return camera_clock_; }
  // What the ground truth of obstacle_truth.hpp is built from, inside the library: the static scenery in the
  // world frame and the disturbers' meshes in their object frames (MovingMesh::id is DisturberState::id).
  const Mesh& scenery() const;
  const std::vector<MovingMesh>& disturber_meshes() const;

  std::size_t frame_count() const { return frame_true_ns_.size(); }
  std::int64_t frame_true_ns(std::size_t index) const { return frame_true_ns_[index]; }
  const hal::Stamps& frame_stamps(std::size_t index) const { return frame_stamps_[index]; }
  // The left camera's true pose at any true time.
  Eigen::Isometry3d world_from_left_at(std::int64_t true_ns) const;
  // Ground-truth trajectories, one pose per camera frame, stamped by true time (StampedPose::t_ns).
  std::vector<hal::StampedPose> left_camera_trajectory() const;
  std::vector<hal::StampedPose> vehicle_trajectory() const;

  // Renders the next frame; kEndOfStream after the last one.
  hal::Result<SimFrame> next_frame();
  std::size_t next_index() const { return next_index_; }
  // Back to frame 0, as freshly created.
  void rewind();

 private:
  struct Internals;
  explicit SimWorld(const SimConfig& config);
  hal::Status render_images(std::int64_t true_ns, const GroundTruthFrame& truth);

  SimConfig config_;
  Terrain terrain_;
  Trajectory trajectory_;
  WheelSimulator wheels_;
  hal::PanTiltChain head_chain_;
  HeadSimulator head_;
  DeviceClock camera_clock_;
  hal::StereoCalibration calibration_;
  Eigen::Isometry3d vehicle_from_left_ = Eigen::Isometry3d::Identity();
  std::vector<std::int64_t> frame_true_ns_;
  std::vector<hal::Stamps> frame_stamps_;
  std::size_t next_index_ = 0;
  std::unique_ptr<Internals> internals_;
};

}  // namespace ravon::mocks::sim
