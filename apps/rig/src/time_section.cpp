#include "read_helpers.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {
namespace {

void read_ntp(YamlSection section, timesync::ChronyMonitorConfig& ntp) {
  double max_error_ms = ntp.max_error_s * 1e3;
  read_positive(section, "max_error_ms", max_error_ms);
  ntp.max_error_s = max_error_ms / 1e3;
  read_positive(section, "max_update_age_s", ntp.max_update_age_s);
  if (section.optional("chronyc", ntp.chronyc) && ntp.chronyc.empty())
    section.error("chronyc", "must not be empty");
  if (section.optional("host", ntp.host) && ntp.host.empty()) section.error("host", "must not be empty");
  int port = ntp.port;
  if (section.optional("port", port)) {
    if (port > 0 && port <= 65535) {
      ntp.port = port;
    } else {
      section.error("port", "expected a port in 1..65535, got " + shown(port));
    }
  }
  std::int64_t timeout_ns = ntp.command_timeout_ns;
  if (read_ms_as_ns(section, "command_timeout_ms", timeout_ns)) {
    if (timeout_ns > 0) {
      ntp.command_timeout_ns = timeout_ns;
    } else {
      section.error("command_timeout_ms", "must be positive");
    }
  }
  section.finish();
}

}  // namespace

void read_time(YamlSection section, TimeConfig& time) {
  read_ms_as_ns(section, "camera_latency_ms", time.camera_clock.transport_latency_ns);
  read_ms_as_ns(section, "dsp_latency_ms", time.dsp_clock.transport_latency_ns);
  read_ms_as_ns(section, "ptu_latency_ms", time.ptu_clock.transport_latency_ns);
  read_ms_as_ns(section, "pairing_wait_ms", time.pairing.max_wait_ns);
  std::int64_t poll_ns = time.pairing.poll_interval_ns;
  if (read_ms_as_ns(section, "pairing_poll_ms", poll_ns)) {
    if (poll_ns > 0) {
      time.pairing.poll_interval_ns = poll_ns;
    } else {
      section.error("pairing_poll_ms", "must be positive");
    }
  }
  if (auto valid = timesync::validate(time.camera_clock); !valid)
    section.error("camera_latency_ms", valid.error().message);
  if (auto valid = timesync::validate(time.dsp_clock); !valid)
    section.error("dsp_latency_ms", valid.error().message);
  if (auto valid = timesync::validate(time.ptu_clock); !valid)
    section.error("ptu_latency_ms", valid.error().message);
  if (section.has("ntp")) {
    time.ntp.emplace();
    read_ntp(section.section("ntp"), *time.ntp);
  }
  section.finish();
}

}  // namespace ravon::rig::detail
