#include "pipeline/stop_signal.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace ravon::pipeline {
namespace {

TEST(StopSignal, SigtermAndSigintSetTheFlagInsteadOfKilling) {
  install_stop_handlers();
  for (int number : {SIGTERM, SIGINT}) {
    clear_stop_request();
    EXPECT_FALSE(stop_requested());
    ASSERT_EQ(std::raise(number), 0);
    EXPECT_TRUE(stop_requested());
    EXPECT_EQ(stop_signal_number(), number);
  }
  clear_stop_request();
}

TEST(StopSignal, TheFirstRequestIsKept) {
  clear_stop_request();
  request_stop();
  request_stop(SIGTERM);
  EXPECT_TRUE(stop_requested());
  EXPECT_EQ(stop_signal_number(), 0);
  clear_stop_request();
}

}  // namespace
}  // namespace ravon::pipeline
