#include "ptu_monitor.hpp"

#include <cstdio>

namespace ravon::apps::ptu {
namespace {

namespace protocol = drivers::can::ptu;

}  // namespace

std::string status_words(std::uint16_t status) {
  static constexpr std::pair<std::uint16_t, const char*> kFlags[] = {{protocol::kPanFault, "pan fault"},
                                                                     {protocol::kTiltFault, "tilt fault"},
                                                                     {protocol::kMoving, "moving"},
                                                                     {protocol::kAtLimit, "at limit"},
                                                                     {protocol::kRestarted, "restarted"}};
  std::string words;
  std::uint16_t known = 0;
  for (const auto& [flag, word] : kFlags) {
    known |= flag;
    if ((status & flag) == 0) continue;
    if (!words.empty()) words += ", ";
    words += word;
  }
  if ((status & ~known) != 0) {
    char other[32];
    std::snprintf(other, sizeof other, "%sother 0x%04x", words.empty() ? "" : ", ",
                  static_cast<unsigned>(status & ~known));
    words += other;
  }
  return words.empty() ? "none" : words;
}

std::string to_words(protocol::CommandResult result) {
  switch (result) {
    case protocol::CommandResult::kAccepted:
      return "accepted";
    case protocol::CommandResult::kBeyondJointLimits:
      return "beyond joint limits";
    case protocol::CommandResult::kUnknownMode:
      return "unknown mode";
    case protocol::CommandResult::kRateTooHigh:
      return "rate too high";
    case protocol::CommandResult::kNoCommandYet:
      return "no command yet";
  }
  return "result " + std::to_string(static_cast<unsigned>(result));
}

PtuMonitor::PtuMonitor(drivers::can::PtuDecoderConfig decoder) : decoder_(decoder) {}

bool PtuMonitor::on_frame(const hal::CanFrame& frame) {
  const drivers::can::PtuDecodeResult result = decoder_.push(frame);
  if (!result.sample) return false;
  latest_ = result.sample;
  const std::int64_t arrival = result.sample->stamps.host_arrival.ns;
  if (rate_samples_++ == 0) rate_first_ns_ = arrival;
  rate_last_ns_ = arrival;
  return true;
}

double PtuMonitor::sample_rate_hz() const {
  if (rate_samples_ < 2 || rate_last_ns_ <= rate_first_ns_) return 0;
  return static_cast<double>(rate_samples_ - 1) * 1e9 / static_cast<double>(rate_last_ns_ - rate_first_ns_);
}

void PtuMonitor::restart_rate() {
  rate_samples_ = 0;
}

std::string PtuMonitor::state_line() const {
  const drivers::can::PtuDecoderStatistics& s = decoder_.statistics();
  char text[256];
  if (latest_) {
    std::snprintf(text, sizeof text, "pan %.2f deg, tilt %.2f deg, status %s, %.1f Hz",
                  latest_->pan_rad * kDegPerRad, latest_->tilt_rad * kDegPerRad,
                  status_words(latest_->status).c_str(), sample_rate_hz());
  } else {
    std::snprintf(text, sizeof text, "no sample yet");
  }
  std::string line = text;
  std::snprintf(text, sizeof text, " | samples %llu, missed %llu, restarts %llu, rejected %llu",
                static_cast<unsigned long long>(s.samples), static_cast<unsigned long long>(s.missed_samples),
                static_cast<unsigned long long>(s.restarts),
                static_cast<unsigned long long>(s.rejected_total()));
  line += text;
  for (std::size_t reason = 0; reason < protocol::kRejectionCount; ++reason) {
    if (s.rejected[reason] == 0) continue;
    std::snprintf(text, sizeof text, " %s=%llu",
                  protocol::to_string(static_cast<protocol::Rejection>(reason)),
                  static_cast<unsigned long long>(s.rejected[reason]));
    line += text;
  }
  if (s.last_command_result == protocol::CommandResult::kNoCommandYet) {
    line += " | no command yet";
  } else {
    line +=
        " | last command " + std::to_string(s.last_command_counter) + ": " + to_words(s.last_command_result);
  }
  return line;
}

}  // namespace ravon::apps::ptu
