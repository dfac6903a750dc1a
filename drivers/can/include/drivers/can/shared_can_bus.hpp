#pragma once
// One physical CAN bus shared by the consumers of one process: the encoder DSP's decoder and the pan/tilt
// unit's on the one SLCAN adapter (a tty only one reader can own), say. Each consumer takes an endpoint, a
// hal::CanBus of its own that receives the frames of its identifiers. One reader thread, running while at
// least one endpoint is started, takes the frames off the bus and queues each for every started endpoint
// whose filter takes it.
//  - Each endpoint's queue is bounded: a frame that finds it full is dropped and counted in that
//    endpoint's statistics().drops, as a full socket would; the other endpoints still get it.
//  - The bus's errors reach every started endpoint in order with its frames (a repeat of the same error
//    with none of the endpoint's frames between is passed on once). kEndOfStream ends the reader: every
//    endpoint, one started later too, reports it once its queue is empty, until all endpoints stop.
//  - send() passes through to the bus, one endpoint at a time; state() is the bus's.
//  - statistics(): frames, those the endpoint's filter took; drops, the bus's own plus those its full
//    queue dropped; errors, the bus's.
//  - The bus is started with the first endpoint and stopped with the last.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <vector>

#include "hal/can_bus.hpp"

namespace ravon::drivers::can {

struct SharedCanBusConfig {
  std::size_t queue_capacity = 1024;   // frames waiting per endpoint
  std::chrono::milliseconds poll{50};  // the reader's receive timeout: how long a stop may wait for it
};

class SharedCanBus : public std::enable_shared_from_this<SharedCanBus> {
 public:
  // kConfig for no bus or a zero queue capacity.
  static hal::Result<std::shared_ptr<SharedCanBus>> create(std::unique_ptr<hal::CanBus> bus,
                                                           SharedCanBusConfig config = {});
  ~SharedCanBus();
  SharedCanBus(const SharedCanBus&) = delete;
  SharedCanBus& operator=(const SharedCanBus&) = delete;

  // An endpoint that receives the frames whose identifier is in `identifiers`, standard and extended
  // alike. An empty list takes every frame, those other endpoints take too (a tap, e.g. for a recorder).
  // The endpoint keeps this shared bus alive; it is not started.
  std::unique_ptr<hal::CanBus> endpoint(std::vector<std::uint32_t> identifiers);

 private:
  class Mailbox;
  class Endpoint;

  SharedCanBus(std::unique_ptr<hal::CanBus> bus, SharedCanBusConfig config);
  hal::Status attach(Mailbox& mailbox);
  void detach(Mailbox& mailbox);
  hal::Status send(const hal::CanFrame& frame);
  void read(const std::stop_token& stop);
  void deliver(const hal::CanFrame& frame);
  void post(const hal::Error& error);

  std::unique_ptr<hal::CanBus> bus_;
  SharedCanBusConfig config_;
  std::mutex lifecycle_mutex_;       // attach and detach: starting and stopping the bus and the reader
  std::size_t started_ = 0;          // under lifecycle_mutex_
  std::mutex mailboxes_mutex_;       // before any mailbox's own mutex
  std::vector<Mailbox*> mailboxes_;  // the started endpoints' queues, owned by their endpoints
  std::optional<hal::Error> ended_;  // the bus's end of stream, under mailboxes_mutex_
  std::mutex send_mutex_;
  std::jthread reader_;
};

}  // namespace ravon::drivers::can
