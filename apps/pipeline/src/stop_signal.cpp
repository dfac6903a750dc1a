#include "pipeline/stop_signal.hpp"

#include <atomic>
#include <csignal>

namespace ravon::pipeline {
namespace {

// Lock-free atomics are async-signal-safe; the handler touches nothing else.
std::atomic<int> requested{-1};  // -1: running; 0: stopped without a signal; > 0: the signal
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int number) {
  int running = -1;
  requested.compare_exchange_strong(running, number);
}

}  // namespace

void install_stop_handlers() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: a blocking read returns EINTR and its loop sees the flag
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return true;
  }();
  (void)installed;
}

bool stop_requested() {
  return requested.load(std::memory_order_relaxed) >= 0;
}

int stop_signal_number() {
  const int value = requested.load(std::memory_order_relaxed);
  return value > 0 ? value : 0;
}

void request_stop(int signal_number) {
  on_stop_signal(signal_number);
}

void clear_stop_request() {
  requested.store(-1);
}

}  // namespace ravon::pipeline
