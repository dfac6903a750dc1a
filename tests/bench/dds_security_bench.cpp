// What DDS Security costs the odometry's way from ravon-odom-node to ravon-vo: the node (a child process)
// publishes at 100 Hz on loopback for RAVON_BENCH_SECONDS (default 20) seconds, and this process
// subscribes. Reports the publish-to-receive latency (the DDS source timestamp to the subscriber's
// hand-over) p50 and p99, unsecured first, then both as enclaves of one keystore with governance ENCRYPT.
// Run by hand: build/<dir>/tests/bench/dds_security_bench. RAVON_ODOM_NODE overrides the node's path.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "loopback.hpp"
#include "odometry_collector.hpp"
#include "test_keystore.hpp"

namespace {

using namespace std::chrono_literals;
namespace dds = ravon::drivers::dds;
namespace testing = ravon::dds_testing;

std::string node_path() {
  if (const char* path = std::getenv("RAVON_ODOM_NODE")) return path;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  return (self.parent_path() / ".." / ".." / "apps" / "ravon-odom-node" / "ravon-odom-node").string();
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(p * static_cast<double>(values.size() - 1))];
}

void BM_OdometryLatency(benchmark::State& state) {
  const bool secured = state.range(0) != 0;
  const double seconds =
      std::getenv("RAVON_BENCH_SECONDS") ? std::atof(std::getenv("RAVON_BENCH_SECONDS")) : 20.0;
  testing::use_loopback_config();
  const std::string topic = testing::private_topic(secured ? "/secured/odom" : "/odom");
  testing::TestKeystore keys;
  std::vector<std::string> node{node_path(),
                                "--topic",
                                topic,
                                "--rate",
                                "100",
                                "--duration",
                                std::to_string(seconds),
                                "--wait-for-subscriber",
                                "30"};
  dds::keystore::SecuritySettings settings;
  if (secured) {
    if (!keys.created() || !keys.add("/ravon/odom_node", {{topic, std::string(dds::kTimeHealthTopic)}, {}}) ||
        !keys.add("/ravon/vo", {{}, {topic}})) {
      state.SkipWithError("cannot make the keystore");
      return;
    }
    settings = keys.settings("/ravon/vo");
    node.insert(node.end(), {"--keystore", keys.root().string(), "--enclave", "/ravon/odom_node"});
  }
  for (auto _ : state) {
    auto participant = dds::keystore::create_participant(settings);
    if (!participant) {
      state.SkipWithError(participant.error().message.c_str());
      return;
    }
    testing::OdometryCollector collected;
    dds::OdometrySubscriberConfig subscribing;
    subscribing.topic = topic;
    auto subscriber = dds::OdometrySubscriber::create(*participant, subscribing, collected.handlers());
    if (!subscriber) {
      state.SkipWithError(subscriber.error().message.c_str());
      return;
    }
    testing::ChildProcess publisher(node);
    publisher.wait(std::chrono::milliseconds(static_cast<int>(seconds * 1000) + 60'000));
    std::vector<double> ms;
    for (const auto& r : collected.samples())
      ms.push_back(static_cast<double>(r.reception.received.ns - r.reception.written.ns) * 1e-6);
    if (ms.empty()) {
      state.SkipWithError("nothing received");
      return;
    }
    state.counters["samples"] = static_cast<double>(ms.size());
    state.counters["p50_ms"] = percentile(ms, 0.5);
    state.counters["p99_ms"] = percentile(ms, 0.99);
  }
}

// Unsecured first: once this process has a secured participant, Cyclone refuses it an unsecured one.
BENCHMARK(BM_OdometryLatency)->ArgName("secured")->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
