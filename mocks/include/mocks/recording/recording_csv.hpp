#pragma once
// The rows of a ravon recording's CSV files, as pure functions: format_* appends one row (with its
// line break) to a reused string; parse_* reads a whole file's text and reports the first bad row as
// kInvalidData "file:line: what". Numbers are written so that they read back to the same value.
//
// Every file's first column is "timestamp [ns]" = the mapped system time when the stamps have one,
// else the host arrival time (recording_time_ns), so that ASL tools can line the streams up.
//
//   cam0/stamps.csv   #timestamp [ns],frame_id,device_ticks,ticks_per_second,counter_bits,host_arrival_ns,
//                     system_ns,sequence            (system_ns empty when not mapped; sequence = pair number)
//   wheels0/data.csv  #timestamp [ns],device_ticks,ticks_per_second,counter_bits,host_arrival_ns,system_ns,
//                     sequence,ticks_fl,ticks_fr,ticks_rl,ticks_rr,steering_fl_rad,steering_fr_rad,
//                     steering_rl_rad,steering_rr_rad,status
//   can0/data.csv     #timestamp [ns],stamp_source,id,extended,fd,remote,length,data,adapter_ticks,
//                     adapter_ticks_per_second,adapter_counter_bits
//                     (id and data in hex without prefix; adapter_* empty when the adapter gives no stamp)
//   state_groundtruth_estimate0/data.csv   #timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],
//                     q_RS_x [],q_RS_y [],q_RS_z []   (the first 8 EuRoC columns; velocity and biases are
//                     not known, so they are not written)
//   state_groundtruth_estimate0/groundtruth_tum.txt   t[s] x y z qx qy qz qw
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hal/calibration.hpp"
#include "hal/can.hpp"
#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "hal/stereo_frame.hpp"
#include "hal/time.hpp"
#include "hal/wheels.hpp"

namespace ravon::mocks::recording {

std::int64_t recording_time_ns(const hal::Stamps& stamps);

extern const std::string_view kImageStreamHeader;  // "#timestamp [ns],filename\n"
extern const std::string_view kCameraStampsHeader;
extern const std::string_view kWheelsHeader;
extern const std::string_view kCanHeader;
extern const std::string_view kGroundTruthHeader;
extern const std::string_view kTumHeader;

void format_image_stream_row(std::int64_t t_ns, std::string_view file_name, std::string& out);

struct CameraStampsRow {
  std::int64_t t_ns = 0;  // the data.csv time stamp this row belongs to
  hal::Stamps stamps;
  std::uint64_t frame_id = 0;
  std::uint64_t sequence = 0;
};
void format_camera_stamps_row(const CameraStampsRow& row, std::string& out);
hal::Result<std::vector<CameraStampsRow>> parse_camera_stamps_csv(std::string_view text,
                                                                  std::string_view file_name);

void format_wheel_row(const hal::WheelSample& sample, std::string& out);
hal::Result<std::vector<hal::WheelSample>> parse_wheels_csv(std::string_view text,
                                                            std::string_view file_name);

void format_can_row(const hal::CanFrame& frame, std::string& out);
hal::Result<std::vector<hal::CanFrame>> parse_can_csv(std::string_view text, std::string_view file_name);

void format_groundtruth_row(const hal::StampedPose& pose, std::string& out);
void format_tum_row(const hal::StampedPose& pose, std::string& out);

// An EuRoC-style camera sensor.yaml, plus the key "rectified" that EuRoC readers ignore.
std::string format_asl_camera_yaml(const hal::CameraIntrinsics& intrinsics,
                                   const hal::RigidTransform& body_from_camera, bool rectified,
                                   std::string_view comment);

}  // namespace ravon::mocks::recording
