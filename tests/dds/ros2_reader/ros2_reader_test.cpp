// A ROS 2 user's subscriber, written from the public message definitions only (idl/ beside this file, as
// rosidl_generator_dds_idl gives them: nav_msgs::msg::dds_::Odometry_ on rt/...): it includes none of
// ravon's headers and links none of its types. With the QoS of a ROS 2 default subscription it reads, from
// real runs in child processes, ravon-odom-node's /odom and ravon-vo's /vo/odom and /tf (ravon-vo taking
// its odometry from that /odom), and checks the values against ravon-vo's own trajectory.tum.
#include <dds/dds.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "nav_msgs/msg/Odometry.h"
#include "tf2_msgs/msg/TFMessage.h"

namespace {

namespace fs = std::filesystem;
using Covariance = std::array<double, 36>;

// --- child processes -------------------------------------------------------------------------------------

pid_t spawn(const std::vector<std::string>& arguments, const fs::path& log) {
  const pid_t child = fork();
  if (child == 0) {
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return child;
}

// The exit code once `child` has ended, or nothing while it runs.
std::optional<int> exited(pid_t child) {
  int status = 0;
  if (waitpid(child, &status, WNOHANG) != child) return std::nullopt;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// --- a ROS 2 default subscription (reliable, volatile, keep-last 10) --------------------------------------

class Subscription {
 public:
  Subscription(dds_entity_t participant, const dds_topic_descriptor_t* type, const std::string& dds_topic) {
    topic_ = dds_create_topic(participant, type, dds_topic.c_str(), nullptr, nullptr);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
    reader_ = dds_create_reader(participant, topic_, qos, nullptr);
    dds_delete_qos(qos);
  }
  bool ok() const { return topic_ > 0 && reader_ > 0; }
  dds_entity_t reader() const { return reader_; }

  // Calls on_sample(const void* sample, const dds_sample_info_t&) for each sample held, oldest first.
  void take(const std::function<void(const void*, const dds_sample_info_t&)>& on_sample) const {
    for (;;) {
      std::array<void*, 16> samples{};
      std::array<dds_sample_info_t, 16> infos{};
      const dds_return_t n = dds_take(reader_, samples.data(), infos.data(), 16, 16);
      if (n <= 0) return;
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[static_cast<std::size_t>(i)].valid_data)
          on_sample(samples[static_cast<std::size_t>(i)], infos[static_cast<std::size_t>(i)]);
      }
      dds_return_loan(reader_, samples.data(), n);
    }
  }

 private:
  dds_entity_t topic_ = 0;
  dds_entity_t reader_ = 0;
};

// --- what was received, copied out of the loaned samples ---------------------------------------------------

std::int64_t nanoseconds(const builtin_interfaces_msg_dds__Time_& t) {
  return std::int64_t{t.sec} * 1'000'000'000 + t.nanosec;
}

struct Pose {
  std::array<double, 3> position{};
  std::array<double, 4> orientation{};  // x, y, z, w
};

struct OdometryReceived {
  std::int64_t stamp_ns = 0;
  std::string frame, child;
  Pose pose;
  Covariance pose_covariance{}, twist_covariance{};
  std::array<double, 3> linear{}, angular{};
};

OdometryReceived copy(const nav_msgs_msg_dds__Odometry_& m) {
  OdometryReceived r;
  r.stamp_ns = nanoseconds(m.header.stamp);
  r.frame = m.header.frame_id;
  r.child = m.child_frame_id;
  const auto& p = m.pose.pose;
  r.pose = {{p.position.x, p.position.y, p.position.z},
            {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w}};
  std::copy(std::begin(m.pose.covariance), std::end(m.pose.covariance), r.pose_covariance.begin());
  std::copy(std::begin(m.twist.covariance), std::end(m.twist.covariance), r.twist_covariance.begin());
  r.linear = {m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.linear.z};
  r.angular = {m.twist.twist.angular.x, m.twist.twist.angular.y, m.twist.twist.angular.z};
  return r;
}

struct TransformReceived {
  std::size_t count = 0;  // transforms in the message
  std::int64_t stamp_ns = 0;
  std::string frame, child;
  Pose pose;
};

TransformReceived copy(const tf2_msgs_msg_dds__TFMessage_& m) {
  TransformReceived r;
  r.count = m.transforms._length;
  if (r.count == 0) return r;
  const geometry_msgs_msg_dds__TransformStamped_& t = m.transforms._buffer[0];
  r.stamp_ns = nanoseconds(t.header.stamp);
  r.frame = t.header.frame_id;
  r.child = t.child_frame_id;
  r.pose = {{t.transform.translation.x, t.transform.translation.y, t.transform.translation.z},
            {t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w}};
  return r;
}

// --- checks ---------------------------------------------------------------------------------------------

// Symmetric and positive definite (a Cholesky factorisation exists); no entry "unknown" or not finite.
::testing::AssertionResult symmetric_positive(const Covariance& c) {
  for (std::size_t i = 0; i < 36; ++i) {
    if (!std::isfinite(c[i])) return ::testing::AssertionFailure() << "entry " << i << " is not finite";
  }
  if (c[0] == -1) return ::testing::AssertionFailure() << "covariance[0] is -1 (unknown)";
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (c[i * 6 + j] != c[j * 6 + i])
        return ::testing::AssertionFailure() << "not symmetric at " << i << "," << j;
    }
  }
  std::array<double, 36> l{};
  for (std::size_t j = 0; j < 6; ++j) {
    double d = c[j * 6 + j];
    for (std::size_t k = 0; k < j; ++k) d -= l[j * 6 + k] * l[j * 6 + k];
    if (!(d > 0)) return ::testing::AssertionFailure() << "not positive definite (pivot " << j << ")";
    l[j * 6 + j] = std::sqrt(d);
    for (std::size_t i = j + 1; i < 6; ++i) {
      double s = c[i * 6 + j];
      for (std::size_t k = 0; k < j; ++k) s -= l[i * 6 + k] * l[j * 6 + k];
      l[i * 6 + j] = s / l[j * 6 + j];
    }
  }
  return ::testing::AssertionSuccess();
}

// trajectory.tum by stamp: "sec.nanosec x y z qx qy qz qw". ravon-vo writes the stamp from a double, which
// holds an epoch time of 2026 to about 0.2 us, so the file's nine decimals are exact only to that.
std::map<std::int64_t, Pose> read_tum(const fs::path& file) {
  std::map<std::int64_t, Pose> poses;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string t;
    Pose p;
    row >> t >> p.position[0] >> p.position[1] >> p.position[2] >> p.orientation[0] >> p.orientation[1] >>
        p.orientation[2] >> p.orientation[3];
    const std::size_t dot = t.find('.');
    std::string fraction = dot == std::string::npos ? "" : t.substr(dot + 1);
    fraction.resize(9, '0');
    poses[std::stoll(t.substr(0, dot)) * 1'000'000'000 + std::stoll(fraction)] = p;
  }
  return poses;
}

constexpr std::int64_t kTumStampRoundingNs = 1000;

// The row of trajectory.tum at `stamp_ns`, within the file's rounding; end() when there is none.
std::map<std::int64_t, Pose>::const_iterator row_at(const std::map<std::int64_t, Pose>& tum,
                                                    std::int64_t stamp_ns) {
  auto row = tum.lower_bound(stamp_ns - kTumStampRoundingNs);
  return row != tum.end() && row->first <= stamp_ns + kTumStampRoundingNs ? row : tum.end();
}

double apart(const Pose& a, const Pose& b) {
  double position = 0, same = 0, opposite = 0;  // q and -q are one rotation
  for (std::size_t i = 0; i < 3; ++i) position = std::max(position, std::abs(a.position[i] - b.position[i]));
  for (std::size_t i = 0; i < 4; ++i) {
    same = std::max(same, std::abs(a.orientation[i] - b.orientation[i]));
    opposite = std::max(opposite, std::abs(a.orientation[i] + b.orientation[i]));
  }
  return std::max(position, std::min(same, opposite));
}

// The rotation of unit quaternion q applied to v, and its inverse.
std::array<double, 3> rotate(const std::array<double, 4>& q, const std::array<double, 3>& v, bool inverse) {
  const double s = inverse ? -1 : 1;
  const std::array<double, 3> u{s * q[0], s * q[1], s * q[2]};
  const double w = q[3];
  const std::array<double, 3> c1{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                 u[0] * v[1] - u[1] * v[0]};
  const std::array<double, 3> c2{u[1] * c1[2] - u[2] * c1[1], u[2] * c1[0] - u[0] * c1[2],
                                 u[0] * c1[1] - u[1] * c1[0]};
  return {v[0] + 2 * (w * c1[0] + c2[0]), v[1] + 2 * (w * c1[1] + c2[1]), v[2] + 2 * (w * c1[2] + c2[2])};
}

double percentile_ms(std::vector<std::int64_t> ns, double p) {
  if (ns.empty()) return 0;
  std::sort(ns.begin(), ns.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100 * static_cast<double>(ns.size())));
  return static_cast<double>(ns[std::max<std::size_t>(rank, 1) - 1]) * 1e-6;
}

// The estimator of the ravon-vo run: the two-frame one's covariance is the accumulated drift model's, the
// window's its own.
class Ros2Reader : public ::testing::TestWithParam<std::string> {};

TEST_P(Ros2Reader, ReadsVoOdomTfAndOdomFromRealRuns) {
  // As tests/dds/loopback.hpp does for every DDS test: the repository's loopback configuration.
  setenv("CYCLONEDDS_URI", "file://" RAVON_SOURCE_DIR "/drivers/dds/config/loopback.xml", 1);
  const fs::path out = fs::temp_directory_path() / ("ravon_ros2_reader_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  // Topics of this test alone, so that test binaries running at once do not hear each other.
  const std::string ns = "/ros2_reader_" + std::to_string(getpid());
  {
    std::ofstream rig(out / "rig.yaml");
    rig << text_of(RAVON_SOURCE_DIR "/apps/rig/examples/sim.yaml") << "\ndds:\n  vo_topic: " << ns
        << "/vo/odom\n  status_topic: " << ns << "/vo/status\n  tf_topic: " << ns << "/tf\n";
  }

  const dds_entity_t participant = dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr);
  ASSERT_GT(participant, 0) << dds_strretcode(participant);
  const Subscription vo_odom(participant, &nav_msgs_msg_dds__Odometry__desc, "rt" + ns + "/vo/odom");
  const Subscription tf(participant, &tf2_msgs_msg_dds__TFMessage__desc, "rt" + ns + "/tf");
  const Subscription odom(participant, &nav_msgs_msg_dds__Odometry__desc, "rt" + ns + "/odom");
  ASSERT_TRUE(vo_odom.ok() && tf.ok() && odom.ok());
  const dds_entity_t waitset = dds_create_waitset(participant);
  for (const Subscription* s : {&vo_odom, &tf, &odom}) {
    dds_set_status_mask(s->reader(), DDS_DATA_AVAILABLE_STATUS);
    dds_waitset_attach(waitset, s->reader(), s->reader());
  }

  const pid_t node = spawn({RAVON_ODOM_NODE_BINARY, "--source", "sim", "--scenario", "track20", "--topic",
                            ns + "/odom", "--time-health-topic", ns + "/time_health"},
                           out / "node.log");
  const pid_t vo =
      spawn({RAVON_VO_BINARY, "--config", (out / "rig.yaml").string(), "--odometry-dds", ns + "/odom",
             "--max-frames", "40", "--no-display", "--output", (out / "vo").string()},
            out / "vo.log");

  std::vector<OdometryReceived> poses, wheels;
  std::vector<TransformReceived> transforms;
  std::vector<std::int64_t> write_to_take_ns;  // DDS source timestamp to this reader's take, /vo/odom
  const auto take_all = [&] {
    vo_odom.take([&](const void* sample, const dds_sample_info_t& info) {
      poses.push_back(copy(*static_cast<const nav_msgs_msg_dds__Odometry_*>(sample)));
      write_to_take_ns.push_back(dds_time() - info.source_timestamp);
    });
    tf.take([&](const void* sample, const dds_sample_info_t&) {
      transforms.push_back(copy(*static_cast<const tf2_msgs_msg_dds__TFMessage_*>(sample)));
    });
    odom.take([&](const void* sample, const dds_sample_info_t&) {
      wheels.push_back(copy(*static_cast<const nav_msgs_msg_dds__Odometry_*>(sample)));
    });
  };
  std::optional<int> vo_exit;
  const auto deadline = dds_time() + DDS_SECS(120);
  while (!(vo_exit = exited(vo)) && dds_time() < deadline) {
    dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(20));
    take_all();
  }
  dds_sleepfor(DDS_MSECS(200));  // the last samples in flight
  take_all();
  kill(node, SIGTERM);
  waitpid(node, nullptr, 0);
  if (!vo_exit) {
    kill(vo, SIGKILL);
    waitpid(vo, nullptr, 0);
  }
  dds_delete(participant);
  ASSERT_EQ(vo_exit, 0) << "ravon-vo failed or ran past two minutes; see " << out / "vo.log";

  const std::string log = text_of(out / "vo.log");
  const std::size_t summary = log.find("DDS: published");
  ASSERT_NE(summary, std::string::npos) << "no publication summary in " << out / "vo.log";
  std::cout << log.substr(summary, log.find('\n', summary) - summary) << "\n";
  std::cout << "/vo/odom write -> ROS 2 reader take: p50 " << percentile_ms(write_to_take_ns, 50)
            << " ms, p99 " << percentile_ms(write_to_take_ns, 99) << " ms (" << write_to_take_ns.size()
            << " samples)\n";

  // /vo/odom: every pose of trajectory.tum, in the rig's frames, with a filled covariance.
  const std::map<std::int64_t, Pose> trajectory = read_tum(out / "vo" / "trajectory.tum");
  ASSERT_EQ(trajectory.size(), 40u);
  EXPECT_GE(poses.size(), 38u) << "a reliable reader matched before the first pose loses none (two spared)";
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const OdometryReceived& p = poses[k];
    SCOPED_TRACE("/vo/odom sample " + std::to_string(k));
    EXPECT_EQ(p.frame, "odom");
    EXPECT_EQ(p.child, "base_link");
    if (k > 0) {
      EXPECT_GT(p.stamp_ns, poses[k - 1].stamp_ns) << "stamps strictly increase";
    }
    const auto row = row_at(trajectory, p.stamp_ns);
    ASSERT_NE(row, trajectory.end()) << "stamp " << p.stamp_ns << " is not in trajectory.tum";
    EXPECT_LT(apart(p.pose, row->second), 1e-8) << "the pose differs from trajectory.tum's";
    EXPECT_TRUE(symmetric_positive(p.pose_covariance)) << "pose covariance";
    EXPECT_TRUE(symmetric_positive(p.twist_covariance)) << "twist covariance";
    if (k == 0) continue;
    // The twist is the motion from the pose before, in the vehicle frame, over the interval.
    const OdometryReceived& before = poses[k - 1];
    if (row_at(trajectory, before.stamp_ns) != std::prev(row)) continue;  // a pose between was lost
    const double dt = static_cast<double>(p.stamp_ns - before.stamp_ns) * 1e-9;
    const std::array<double, 3> moved{p.pose.position[0] - before.pose.position[0],
                                      p.pose.position[1] - before.pose.position[1],
                                      p.pose.position[2] - before.pose.position[2]};
    const std::array<double, 3> body = rotate(before.pose.orientation, moved, true);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(p.linear[i], body[i] / dt, 1e-6) << "linear " << i;
  }
  ASSERT_FALSE(poses.empty());
  EXPECT_GT(poses.back().linear[0], 0.1) << "the simulated vehicle drives forward";
  EXPECT_GT(poses.back().pose_covariance[0], poses.front().pose_covariance[0])
      << "the position's uncertainty grows with the distance driven";

  // /tf: odom -> base_link, one transform a message, the same pose and stamp as /vo/odom's.
  EXPECT_GE(transforms.size(), 38u);
  std::map<std::int64_t, Pose> published;
  for (const OdometryReceived& p : poses) published[p.stamp_ns] = p.pose;
  for (std::size_t k = 0; k < transforms.size(); ++k) {
    const TransformReceived& t = transforms[k];
    SCOPED_TRACE("/tf sample " + std::to_string(k));
    ASSERT_EQ(t.count, 1u);
    EXPECT_EQ(t.frame, "odom");
    EXPECT_EQ(t.child, "base_link");
    if (k > 0) {
      EXPECT_GT(t.stamp_ns, transforms[k - 1].stamp_ns);
    }
    const auto row = row_at(trajectory, t.stamp_ns);
    ASSERT_NE(row, trajectory.end()) << "stamp " << t.stamp_ns << " is not in trajectory.tum";
    EXPECT_LT(apart(t.pose, row->second), 1e-8);
    if (const auto odometry = published.find(t.stamp_ns); odometry != published.end()) {
      EXPECT_EQ(apart(t.pose, odometry->second), 0) << "/tf and /vo/odom carry the same pose";
    }
  }

  // /odom from ravon-odom-node: REP 105 frames, increasing stamps, both covariances filled.
  EXPECT_GE(wheels.size(), 10u);
  for (std::size_t k = 0; k < wheels.size(); ++k) {
    const OdometryReceived& w = wheels[k];
    SCOPED_TRACE("/odom sample " + std::to_string(k));
    EXPECT_EQ(w.frame, "odom");
    EXPECT_EQ(w.child, "base_link");
    if (k > 0) {
      EXPECT_GT(w.stamp_ns, wheels[k - 1].stamp_ns);
    }
    EXPECT_TRUE(symmetric_positive(w.pose_covariance)) << "pose covariance";
    EXPECT_TRUE(symmetric_positive(w.twist_covariance)) << "twist covariance";
  }
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Estimators, Ros2Reader, ::testing::Values("two-frame", "window"),
                         [](const ::testing::TestParamInfo<std::string>& estimator) {
                           return estimator.param == "window" ? std::string("Window")
                                                              : std::string("TwoFrame");
                         });

}  // namespace
