// footd's live command endpoint: UDP datagrams on 127.0.0.1 (loopback only), one ASCII
// message per datagram, answered with one status datagram to the sender.
//
// Messages (fields separated by spaces; numbers in SI units):
//   vel <vx_mps> <vy_mps> <wz_radps>   velocity command (yaw frame), clamped + rate-limited
//   walk | stand                       trot / stand still
//   mode standard | mode terrain_aware controller switch
//   status                             only ask for the status reply
// Anything else (unknown verb, wrong field count, a number that does not parse or is not
// finite, a datagram over 128 bytes) is refused: logged with its reason, answered
// "error <reason>", and changes nothing. A live velocity older than 0.5 s (watchdog) is
// zeroed, so a silent or dead client stops the robot.
// Status reply: "status t=<s> mode=<m> gait=<trot|stand> cmd=<vx>,<vy>,<wz> est=<vx>,<vy>,<wz>
// feet=LF:<stance|swing|late>:<ok|degraded|stale>,..." (est: base velocity the controller uses).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "sf/host/velocity_command.h"

namespace sf::host {

enum class CommandVerb { kVelocity, kWalk, kStand, kModeStandard, kModeTerrainAware, kStatus };

struct CommandMessage {
  CommandVerb verb = CommandVerb::kStatus;
  double vx_mps = 0.0, vy_mps = 0.0, wz_radps = 0.0;
};

constexpr size_t kCommandMessageMax = 128;

// Parses one datagram; false with `why` (a static string) when it is malformed.
bool parse_command_message(const char *data, size_t size, CommandMessage &out, const char **why);

class CommandEndpoint {
 public:
  // Binds 127.0.0.1:port (UDP, non-blocking); throws std::runtime_error naming the port.
  explicit CommandEndpoint(int port);
  ~CommandEndpoint();
  CommandEndpoint(const CommandEndpoint &) = delete;
  CommandEndpoint &operator=(const CommandEndpoint &) = delete;

  // Reads one pending datagram, if any. Returns 1 with a message, -1 with a refused one
  // (`why` set; the sender is answered by reply_error), 0 when none is pending.
  int poll(CommandMessage &out, const char **why);
  void reply(const char *text, size_t size);  // to the last sender
  int port() const { return port_; }

 private:
  int fd_ = -1;
  int port_ = 0;
  bool have_peer_ = false;
  alignas(8) unsigned char peer_[16] = {};  // sockaddr_in of the last sender
};

// The live source: the last velocity and walk / stand request, with the 0.5 s watchdog.
class LiveCommand {
 public:
  static constexpr double kWatchdog_s = 0.5;
  void apply(const CommandMessage &m, double t_s);
  bool active() const { return active_; }  // any message received (it overrides the profile)
  // The command now; the velocity is zero once the last one is older than the watchdog.
  VelocityCommand at(double t_s) const;
  bool expired(double t_s) const { return active_ && t_s - last_vel_s_ > kWatchdog_s; }

 private:
  bool active_ = false;
  VelocityCommand cmd_;
  double last_vel_s_ = -1e9;
};

}  // namespace sf::host
