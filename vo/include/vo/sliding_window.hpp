#pragma once
// The sliding-window estimator (DESIGN.md step 8b): the front end (steps 1-7) initialises every frame's
// pose and decides which tracks enter; the window refines the poses of the last keyframes and of the
// current frame together with the landmarks they see (window_factors.hpp), and fuses the wheel odometry
// between consecutive frames as a measurement.
//
// What leaves the window: the oldest keyframe's pose is held fixed rather than marginalised into a prior.
// A window of stereo VO has the six degrees of freedom of the gauge, which something must fix; holding
// the oldest pose fixes them and keeps every Jacobian at its current estimate, where a marginalisation
// prior would freeze its linearisation point at a pose that the next solves go on moving (the
// inconsistency that first-estimate Jacobians exist to patch). The information lost is what the oldest
// keyframe's observations held on the newer poses beyond what their own observations hold; stereo
// observes depth in every frame, so that is small. The landmarks anchored at a keyframe that leaves are
// re-anchored at the next window frame that sees them.
//
// The covariance of each pose is the inverse of the Schur complement of the problem's Gauss-Newton
// information on the landmarks (each residual weighted as the Huber loss weights it at the solution),
// relative to the fixed pose, plus the fixed pose's own absolute covariance carried along. The Ceres problem
// is built anew for each solve from the window's reused state.
#include <ceres/loss_function.h>
#include <ceres/problem.h>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "vo/frame_report.hpp"
#include "vo/motion_prior.hpp"
#include "vo/params.hpp"
#include "vo/stereo_geometry.hpp"
#include "vo/window_factors.hpp"
#include "vo/window_pose.hpp"

namespace ravon::vo {

struct WindowSolution {
  Eigen::Isometry3d current = Eigen::Isometry3d::Identity();   // world_from_camera of the current frame
  Eigen::Isometry3d keyframe = Eigen::Isometry3d::Identity();  // of the newest keyframe
  // Of a (dt, dphi) perturbation of `current` in the world frame (window_pose.hpp), absolute.
  Matrix6d covariance = Matrix6d::Zero();
};

class SlidingWindow {
 public:
  SlidingWindow(const WindowParams& params, const StereoGeometry& geometry);

  // Starts over with one keyframe at `pose` (the front end's reference keyframe), of absolute `covariance`.
  // `vehicle_from_camera`: the camera's extrinsics at each frame (they change on a moving head).
  void reset(const Eigen::Isometry3d& pose, const Matrix6d& covariance,
             const Eigen::Isometry3d& vehicle_from_camera);
  // Opens the current frame at the front end's `pose`. `wheels`: the odometry since the previous frame,
  // null where there is none or the gate distrusts it (the factor is then absent).
  void begin_frame(const Eigen::Isometry3d& pose, const MotionPrior* wheels,
                   const Eigen::Isometry3d& vehicle_from_camera);
  // A gated track of the current frame: `landmark` is the front end's id of the track, `at_keyframe` its
  // observation in the reference keyframe, `now` in the current frame.
  void observe(std::uint32_t landmark, const StereoObservation& at_keyframe, const StereoObservation& now);
  // Refines the window; the report gets the problem's figures. Without any factor on the current frame
  // the front end's pose stands.
  WindowSolution solve(double disparity_offset, WindowReport& report);
  // Closes the current frame: a keyframe stays (the oldest leaves beyond `keyframes`), another frame leaves
  // and its odometry is carried into the next frame's factor.
  void end_frame(bool keyframe);

  int frames() const { return count_; }
  std::size_t landmarks() const { return landmarks_.size(); }

 private:
  struct Observation {
    std::uint32_t landmark = 0;
    StereoObservation seen;
  };
  // A plain flag rather than std::optional: GCC 12 under -fsanitize=thread takes a moved optional's payload
  // for uninitialised when std::rotate moves the frames.
  struct Wheels {
    bool present = false;
    Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
    Matrix6d covariance = Matrix6d::Identity();
    double weight = 1;
  };
  struct Frame {
    std::uint64_t id = 0;
    WindowPose pose{};
    Eigen::Isometry3d vehicle_from_camera = Eigen::Isometry3d::Identity();
    Matrix6d covariance = Matrix6d::Zero();  // absolute, as of the last solve
    Wheels wheels;                           // from the previous window frame
    std::vector<Observation> observations;
  };
  struct Landmark {
    std::uint64_t anchor = 0;       // the id of the frame it is anchored in
    std::array<double, 3> point{};  // x/z, y/z, 1/z in the anchor (window_factors.hpp)
    StereoObservation anchor_seen;
    std::uint64_t solve = 0;  // the solve that last put it into a problem
    int index = -1;           // its index in that problem's covariance bookkeeping
  };
  enum class BlockKind : std::uint8_t { kReprojection, kAnchor, kWheel };
  struct Block {
    const ceres::CostFunction* cost = nullptr;
    std::array<const double*, 3> parameters{};
    BlockKind kind = BlockKind::kReprojection;
    int landmark = -1;            // problem index
    int first = -1, second = -1;  // window slots of its poses (first: anchor or earlier frame)
  };

  Frame& current() { return frames_[static_cast<std::size_t>(count_ - 1)]; }
  Frame* frame_by_id(std::uint64_t id);
  Wheels wheels_of(const MotionPrior& prior) const;
  void drop_oldest();
  void add_stereo_factors(ceres::Problem& problem, const WindowCamera& camera);
  void add_wheel_factors(ceres::Problem& problem, WindowReport& report);
  void update_covariances();

  WindowParams params_;
  StereoGeometry geometry_;
  PoseManifold manifold_;
  ceres::HuberLoss huber_;
  std::vector<Frame> frames_;  // slots, oldest first; the first count_ are in the window
  int count_ = 0;
  std::uint64_t next_frame_id_ = 0;
  std::uint64_t solves_ = 0;
  bool carrying_ = false;  // a frame left since the last kept one: carried_ holds its odometry
  Wheels carried_;
  std::unordered_map<std::uint32_t, Landmark> landmarks_;
  std::vector<Landmark*> in_problem_;
  // Reused across solves; a deque, since Ceres holds pointers to them and cost functions cannot move.
  std::deque<StereoReprojectionFactor> reprojection_;
  std::deque<AnchorReprojectionFactor> anchor_;
  std::deque<WheelOdometryFactor> wheel_;
  std::vector<Block> blocks_;
  // The Gauss-Newton information, for the covariances: of the poses (less the fixed one), of each landmark,
  // and between each landmark and each pose (landmark-major, a 3x6 block per pose).
  Eigen::MatrixXd schur_;
  std::vector<Eigen::Matrix3d> landmark_information_;
  std::vector<Eigen::Matrix<double, 3, 6>> landmark_poses_;
  std::vector<std::uint32_t> touched_;  // per landmark, bit k: it meets the (k+1)th window pose
};

}  // namespace ravon::vo
