// Unix-socket access to a simulated bus for other processes (the host daemon, python-can,
// loggers): one listening SOCK_SEQPACKET socket per bus, each packet one Linux
// `struct canfd_frame` (72 bytes). Every client is a node of its own on the bus: what it
// sends is arbitrated with the rest, what the bus carries reaches every client but the sender.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sf/bus/sim_bus.hpp"

namespace sf::bus {

class SocketPort {
 public:
  SocketPort(SimBus &bus, const std::string &path);
  ~SocketPort();
  SocketPort(const SocketPort &) = delete;
  SocketPort &operator=(const SocketPort &) = delete;

  // Accepts pending connections, reads every frame the clients sent and puts it on the bus
  // with t_ns as its earliest start. Never blocks. Returns the number of frames read.
  size_t poll(uint64_t t_ns, const std::function<void(const Frame &)> &on_frame = {});
  // Like poll, but waits (wall clock, up to timeout_ms) until `until` returns true for a
  // frame read. Returns false on timeout. The timeout never paces the simulation: it only
  // ends a run whose peer hangs.
  bool wait_for(uint64_t t_ns, int timeout_ms, const std::function<bool(const Frame &)> &until);
  // Waits (wall clock) until at least one client is connected; false on timeout.
  bool wait_for_client(int timeout_ms);
  // Sends the frames the bus delivered to each client since the last call.
  void forward();

  // From now on only the first client that sends a frame (the host) puts frames on the bus;
  // what the others send is dropped and counted (foreign_frames): a second controller or a
  // stray tool can neither command the robot nor end the bench's lockstep wait.
  void accept_one_sender() { one_sender_ = true; }

  size_t clients() const;
  uint64_t rejected_frames() const { return rejected_; }  // not a canfd_frame (size, ID, length)
  uint64_t overflow_frames() const { return overflow_; }  // a client did not read them in time
  uint64_t foreign_frames() const { return foreign_; }
  const std::string &path() const { return path_; }

 private:
  struct Client {
    int fd;
    int port;
    bool open;
  };
  void accept_new();
  bool read_client(Client &c, uint64_t t_ns, const std::function<bool(const Frame &)> &until, size_t &count);

  SimBus &bus_;
  std::string path_;
  int listen_fd_ = -1;
  std::vector<Client> clients_;
  uint64_t rejected_ = 0, overflow_ = 0, foreign_ = 0;
  bool one_sender_ = false;
  int sender_fd_ = -1;
};

}  // namespace sf::bus
