#include "mocks/recording/recording_csv.hpp"

#include <charconv>
#include <optional>

#include "mocks/dataset/text.hpp"
#include "mocks/dataset/transform_math.hpp"

namespace ravon::mocks::recording {
namespace {

using dataset::NumberedLine;
using dataset::text_error;
using dataset::TextLocation;

template <typename Number>
void append_number(std::string& out, Number value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

void append_hex(std::string& out, std::uint64_t value, int min_digits) {
  char buffer[24];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value, 16);
  for (auto digits = end - buffer; digits < min_digits; ++digits) out += '0';
  for (const char* c = buffer; c < end; ++c) out += static_cast<char>(*c >= 'a' ? *c - 'a' + 'A' : *c);
}

void append_stamps(std::string& out, const hal::Stamps& stamps) {
  append_number(out, stamps.device.ticks);
  out += ',';
  append_number(out, stamps.device.ticks_per_second);
  out += ',';
  append_number(out, static_cast<unsigned>(stamps.device.counter_bits));
  out += ',';
  append_number(out, stamps.host_arrival.ns);
  out += ',';
  if (stamps.system) append_number(out, stamps.system->ns);
}

hal::Result<std::vector<std::string_view>> row_fields(std::string_view line, std::size_t count,
                                                      const TextLocation& where) {
  auto fields = dataset::split_csv(line);
  if (fields.size() != count) {
    return tl::unexpected(text_error(
        where, "expected " + std::to_string(count) + " columns, found " + std::to_string(fields.size())));
  }
  return fields;
}

template <typename Unsigned>
hal::Result<Unsigned> parse_bounded(std::string_view field, const TextLocation& where, std::string_view what,
                                    std::uint64_t max) {
  auto value = dataset::parse_uint64(field, where, what);
  if (!value) return tl::unexpected(value.error());
  if (*value > max) {
    return tl::unexpected(text_error(where, std::string(what) + ": " + dataset::quote_field(field) +
                                                " is larger than " + std::to_string(max)));
  }
  return static_cast<Unsigned>(*value);
}

hal::Result<bool> parse_flag(std::string_view field, const TextLocation& where, std::string_view what) {
  if (field == "0" || field == "1") return field == "1";
  return tl::unexpected(
      text_error(where, std::string(what) + ": " + dataset::quote_field(field) + " is not 0 or 1"));
}

// device_ticks, ticks_per_second, counter_bits, host_arrival_ns, system_ns from fields[first...].
hal::Result<hal::Stamps> parse_stamps(const std::vector<std::string_view>& fields, std::size_t first,
                                      const TextLocation& where) {
  hal::Stamps stamps;
  auto ticks = dataset::parse_uint64(fields[first], where, "device_ticks");
  if (!ticks) return tl::unexpected(ticks.error());
  auto rate = dataset::parse_uint64(fields[first + 1], where, "ticks_per_second");
  if (!rate) return tl::unexpected(rate.error());
  if (*rate == 0) return tl::unexpected(text_error(where, "ticks_per_second: must not be 0"));
  auto bits = parse_bounded<std::uint8_t>(fields[first + 2], where, "counter_bits", 64);
  if (!bits) return tl::unexpected(bits.error());
  if (*bits == 0) return tl::unexpected(text_error(where, "counter_bits: must not be 0"));
  auto host = dataset::parse_int64(fields[first + 3], where, "host_arrival_ns");
  if (!host) return tl::unexpected(host.error());
  stamps.device = {*ticks, *rate, *bits};
  stamps.host_arrival.ns = *host;
  if (!fields[first + 4].empty()) {
    auto system = dataset::parse_int64(fields[first + 4], where, "system_ns");
    if (!system) return tl::unexpected(system.error());
    stamps.system = hal::SystemTime{*system};
  }
  return stamps;
}

// A row's first column repeats recording_time_ns of its own stamps; a mismatch means a corrupt row.
hal::Status check_row_time(std::int64_t t_ns, const hal::Stamps& stamps, const TextLocation& where) {
  if (recording_time_ns(stamps) != t_ns) {
    return tl::unexpected(
        text_error(where, "timestamp " + std::to_string(t_ns) +
                              " is neither system_ns nor (without system_ns) host_arrival_ns of "
                              "the same row"));
  }
  return {};
}

hal::Result<std::int64_t> parse_timestamp(std::string_view field, const TextLocation& where) {
  return dataset::parse_int64(field, where, "timestamp");
}

std::optional<hal::StampSource> stamp_source_named(std::string_view name) {
  for (auto source : {hal::StampSource::kHardware, hal::StampSource::kKernel, hal::StampSource::kUserSpace}) {
    if (name == hal::to_string(source)) return source;
  }
  return std::nullopt;
}

bool valid_fd_length(std::uint64_t length) {
  return length <= 8 || length == 12 || length == 16 || length == 20 || length == 24 || length == 32 ||
         length == 48 || length == 64;
}

void append_pose_fields(std::string& out, const hal::StampedPose& pose, char separator, bool w_first) {
  const dataset::Quaternion q = dataset::quaternion_from_rotation(pose.pose.rotation);
  for (double value : pose.pose.translation) {
    out += separator;
    append_number(out, value);
  }
  const double ordered[4] = {w_first ? q.w : q.x, w_first ? q.x : q.y, w_first ? q.y : q.z,
                             w_first ? q.z : q.w};
  for (double value : ordered) {
    out += separator;
    append_number(out, value);
  }
}

}  // namespace

const std::string_view kImageStreamHeader = "#timestamp [ns],filename\n";
const std::string_view kCameraStampsHeader =
    "#timestamp "
    "[ns],frame_id,device_ticks,ticks_per_second,counter_bits,host_arrival_ns,system_ns,sequence\n";
const std::string_view kWheelsHeader =
    "#timestamp [ns],device_ticks,ticks_per_second,counter_bits,host_arrival_ns,system_ns,sequence,ticks_fl,"
    "ticks_fr,ticks_rl,ticks_rr,steering_fl_rad,steering_fr_rad,steering_rl_rad,steering_rr_rad,status\n";
const std::string_view kCanHeader =
    "#timestamp [ns],stamp_source,id,extended,fd,remote,length,data,adapter_ticks,adapter_ticks_per_second,"
    "adapter_counter_bits\n";
const std::string_view kGroundTruthHeader =
    "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n";
const std::string_view kTumHeader = "# timestamp[s] tx ty tz qx qy qz qw\n";

std::int64_t recording_time_ns(const hal::Stamps& stamps) {
  return stamps.system ? stamps.system->ns : stamps.host_arrival.ns;
}

void format_image_stream_row(std::int64_t t_ns, std::string_view file_name, std::string& out) {
  append_number(out, t_ns);
  out += ',';
  out += file_name;
  out += '\n';
}

void format_camera_stamps_row(const CameraStampsRow& row, std::string& out) {
  append_number(out, row.t_ns);
  out += ',';
  append_number(out, row.frame_id);
  out += ',';
  append_stamps(out, row.stamps);
  out += ',';
  append_number(out, row.sequence);
  out += '\n';
}

hal::Result<std::vector<CameraStampsRow>> parse_camera_stamps_csv(std::string_view text,
                                                                  std::string_view file_name) {
  std::vector<CameraStampsRow> rows;
  for (const NumberedLine& line : dataset::content_lines(text, dataset::CommentLines::kSkipHash)) {
    const TextLocation where{file_name, line.number};
    auto fields = row_fields(line.text, 8, where);
    if (!fields) return tl::unexpected(fields.error());
    CameraStampsRow row;
    auto t_ns = dataset::parse_int64((*fields)[0], where, "timestamp");
    if (!t_ns) return tl::unexpected(t_ns.error());
    row.t_ns = *t_ns;
    if (!rows.empty() && row.t_ns <= rows.back().t_ns) {
      return tl::unexpected(
          text_error(where, "timestamp " + std::to_string(row.t_ns) + " is not after the previous one"));
    }
    auto frame_id = dataset::parse_uint64((*fields)[1], where, "frame_id");
    if (!frame_id) return tl::unexpected(frame_id.error());
    row.frame_id = *frame_id;
    auto stamps = parse_stamps(*fields, 2, where);
    if (!stamps) return tl::unexpected(stamps.error());
    row.stamps = *stamps;
    auto sequence = dataset::parse_uint64((*fields)[7], where, "sequence");
    if (!sequence) return tl::unexpected(sequence.error());
    row.sequence = *sequence;
    rows.push_back(row);
  }
  return rows;
}

void format_wheel_row(const hal::WheelSample& sample, std::string& out) {
  append_number(out, recording_time_ns(sample.stamps));
  out += ',';
  append_stamps(out, sample.stamps);
  out += ',';
  append_number(out, sample.sequence);
  for (std::int64_t ticks : sample.ticks) {
    out += ',';
    append_number(out, ticks);
  }
  for (double steering : sample.steering_rad) {
    out += ',';
    append_number(out, steering);
  }
  out += ',';
  append_number(out, static_cast<unsigned>(sample.status));
  out += '\n';
}

hal::Result<std::vector<hal::WheelSample>> parse_wheels_csv(std::string_view text,
                                                            std::string_view file_name) {
  constexpr std::size_t kWheels = hal::WheelSample::kMaxWheels;
  std::vector<hal::WheelSample> samples;
  for (const NumberedLine& line : dataset::content_lines(text, dataset::CommentLines::kSkipHash)) {
    const TextLocation where{file_name, line.number};
    auto fields = row_fields(line.text, 8 + 2 * kWheels, where);
    if (!fields) return tl::unexpected(fields.error());
    const auto& f = *fields;
    hal::WheelSample sample;
    auto t_ns = parse_timestamp(f[0], where);
    if (!t_ns) return tl::unexpected(t_ns.error());
    auto stamps = parse_stamps(f, 1, where);
    if (!stamps) return tl::unexpected(stamps.error());
    if (auto status = check_row_time(*t_ns, *stamps, where); !status) return tl::unexpected(status.error());
    sample.stamps = *stamps;
    auto sequence = parse_bounded<std::uint32_t>(f[6], where, "sequence", UINT32_MAX);
    if (!sequence) return tl::unexpected(sequence.error());
    sample.sequence = *sequence;
    for (std::size_t i = 0; i < kWheels; ++i) {
      auto ticks = dataset::parse_int64(f[7 + i], where, "ticks of wheel " + std::to_string(i));
      if (!ticks) return tl::unexpected(ticks.error());
      sample.ticks[i] = *ticks;
      auto steering =
          dataset::parse_finite_double(f[7 + kWheels + i], where, "steering of wheel " + std::to_string(i));
      if (!steering) return tl::unexpected(steering.error());
      sample.steering_rad[i] = *steering;
    }
    auto status = parse_bounded<std::uint16_t>(f[7 + 2 * kWheels], where, "status", UINT16_MAX);
    if (!status) return tl::unexpected(status.error());
    sample.status = *status;
    samples.push_back(sample);
  }
  return samples;
}

void format_can_row(const hal::CanFrame& frame, std::string& out) {
  append_number(out, frame.received.ns);
  out += ',';
  out += hal::to_string(frame.stamp_source);
  out += ',';
  append_hex(out, frame.id, frame.extended ? 8 : 3);
  out += frame.extended ? ",1," : ",0,";
  out += frame.fd ? "1," : "0,";
  out += frame.remote ? "1," : "0,";
  append_number(out, static_cast<unsigned>(frame.length));
  out += ',';
  const std::size_t length = std::min<std::size_t>(frame.length, frame.data.size());
  for (std::size_t i = 0; i < (frame.remote ? 0 : length); ++i) append_hex(out, frame.data[i], 2);
  out += ',';
  if (frame.adapter_time) {
    append_number(out, frame.adapter_time->ticks);
    out += ',';
    append_number(out, frame.adapter_time->ticks_per_second);
    out += ',';
    append_number(out, static_cast<unsigned>(frame.adapter_time->counter_bits));
  } else {
    out += ",,";
  }
  out += '\n';
}

hal::Result<std::vector<hal::CanFrame>> parse_can_csv(std::string_view text, std::string_view file_name) {
  std::vector<hal::CanFrame> frames;
  for (const NumberedLine& line : dataset::content_lines(text, dataset::CommentLines::kSkipHash)) {
    const TextLocation where{file_name, line.number};
    auto fields = row_fields(line.text, 11, where);
    if (!fields) return tl::unexpected(fields.error());
    const auto& f = *fields;
    hal::CanFrame frame;
    auto t_ns = parse_timestamp(f[0], where);
    if (!t_ns) return tl::unexpected(t_ns.error());
    frame.received.ns = *t_ns;
    const auto source = stamp_source_named(f[1]);
    if (!source) {
      return tl::unexpected(text_error(
          where, "stamp_source: " + dataset::quote_field(f[1]) + " is not hardware, kernel or user"));
    }
    frame.stamp_source = *source;
    auto extended = parse_flag(f[3], where, "extended");
    if (!extended) return tl::unexpected(extended.error());
    auto fd = parse_flag(f[4], where, "fd");
    if (!fd) return tl::unexpected(fd.error());
    auto remote = parse_flag(f[5], where, "remote");
    if (!remote) return tl::unexpected(remote.error());
    frame.extended = *extended;
    frame.fd = *fd;
    frame.remote = *remote;
    if (frame.fd && frame.remote)
      return tl::unexpected(text_error(where, "a CAN FD frame cannot be a remote frame"));
    auto id = dataset::parse_hex_uint64(f[2], where, "id");
    if (!id) return tl::unexpected(id.error());
    const std::uint64_t max_id = frame.extended ? 0x1FFFFFFF : 0x7FF;
    if (*id > max_id) {
      return tl::unexpected(text_error(where, "id: " + dataset::quote_field(f[2]) + " does not fit " +
                                                  (frame.extended ? "29" : "11") + " bits"));
    }
    frame.id = static_cast<std::uint32_t>(*id);
    auto length = parse_bounded<std::uint8_t>(
        f[6], where, "length", frame.fd ? hal::CanFrame::kMaxFdData : hal::CanFrame::kMaxClassicData);
    if (!length) return tl::unexpected(length.error());
    if (frame.fd && !valid_fd_length(*length)) {
      return tl::unexpected(
          text_error(where, "length: " + std::to_string(*length) + " is not a CAN FD length"));
    }
    frame.length = *length;
    const std::string_view data = f[7];
    const std::size_t data_bytes = frame.remote ? 0 : frame.length;
    if (data.size() != 2 * data_bytes) {
      return tl::unexpected(text_error(where, "data: expected " + std::to_string(2 * data_bytes) +
                                                  " hex digits for length " + std::to_string(frame.length) +
                                                  ", found " + std::to_string(data.size())));
    }
    for (std::size_t i = 0; i < data_bytes; ++i) {
      auto byte = dataset::parse_hex_uint64(data.substr(2 * i, 2), where, "data byte " + std::to_string(i));
      if (!byte) return tl::unexpected(byte.error());
      frame.data[i] = static_cast<std::uint8_t>(*byte);
    }
    const bool has_adapter_time = !f[8].empty() || !f[9].empty() || !f[10].empty();
    if (has_adapter_time) {
      auto ticks = dataset::parse_uint64(f[8], where, "adapter_ticks");
      if (!ticks) return tl::unexpected(ticks.error());
      auto rate = dataset::parse_uint64(f[9], where, "adapter_ticks_per_second");
      if (!rate) return tl::unexpected(rate.error());
      auto bits = parse_bounded<std::uint8_t>(f[10], where, "adapter_counter_bits", 64);
      if (!bits) return tl::unexpected(bits.error());
      if (*rate == 0 || *bits == 0) {
        return tl::unexpected(
            text_error(where, "adapter_ticks_per_second and adapter_counter_bits must not be 0"));
      }
      frame.adapter_time = hal::DeviceTime{*ticks, *rate, *bits};
    }
    frames.push_back(frame);
  }
  return frames;
}

void format_groundtruth_row(const hal::StampedPose& pose, std::string& out) {
  append_number(out, pose.t_ns);
  append_pose_fields(out, pose, ',', true);
  out += '\n';
}

void format_tum_row(const hal::StampedPose& pose, std::string& out) {
  // Exact decimal seconds; unsigned so that the most negative time stamp has a magnitude too.
  const std::uint64_t magnitude =
      pose.t_ns < 0 ? 0 - static_cast<std::uint64_t>(pose.t_ns) : static_cast<std::uint64_t>(pose.t_ns);
  if (pose.t_ns < 0) out += '-';
  append_number(out, magnitude / 1'000'000'000);
  out += '.';
  const std::string digits = std::to_string(magnitude % 1'000'000'000);
  out.append(9 - digits.size(), '0');
  out += digits;
  append_pose_fields(out, pose, ' ', false);
  out += '\n';
}

std::string format_asl_camera_yaml(const hal::CameraIntrinsics& intrinsics,
                                   const hal::RigidTransform& body_from_camera, bool rectified,
                                   std::string_view comment) {
  std::string yaml = "%YAML:1.0\nsensor_type: camera\ncomment: ";
  for (char c : comment) yaml += (c == '\n' || c == '\r') ? ' ' : c;
  yaml += "\n\n# Sensor extrinsics wrt. the body-frame.\nT_BS:\n  cols: 4\n  rows: 4\n  data: [";
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      append_number(yaml, body_from_camera.rotation[row * 3 + col]);
      yaml += ", ";
    }
    append_number(yaml, body_from_camera.translation[row]);
    yaml += ",\n         ";
  }
  yaml += "0.0, 0.0, 0.0, 1.0]\n\n# Camera specific definitions.\nresolution: [";
  append_number(yaml, intrinsics.width);
  yaml += ", ";
  append_number(yaml, intrinsics.height);
  yaml += "]\ncamera_model: pinhole\nintrinsics: [";
  const double values[4] = {intrinsics.fx, intrinsics.fy, intrinsics.cx, intrinsics.cy};
  for (int i = 0; i < 4; ++i) {
    if (i > 0) yaml += ", ";
    append_number(yaml, values[i]);
  }
  yaml += "] #fu, fv, cu, cv\ndistortion_model: ";
  yaml += intrinsics.model == hal::DistortionModel::kRadialTangential ? "radial-tangential" : "none";
  yaml += "\ndistortion_coefficients: [";
  const std::size_t count = intrinsics.distortion[4] != 0 ? 5 : 4;
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) yaml += ", ";
    append_number(yaml, intrinsics.distortion[i]);
  }
  yaml +=
      "]\n\n# ravon: true when the images are already rectified (EuRoC readers ignore this "
      "key).\nrectified: ";
  yaml += rectified ? "true\n" : "false\n";
  return yaml;
}

}  // namespace ravon::mocks::recording
