#include "sf/host/command_endpoint.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace sf::host {
namespace {

// Splits `text` at spaces into at most `max` tokens (NUL-terminated in place).
int tokens(char *text, char **tok, int max) {
  int n = 0;
  char *p = text;
  while (*p) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') *p++ = '\0';
    if (!*p) break;
    if (n == max) return max + 1;  // too many
    tok[n++] = p;
    while (*p && *p != ' ' && *p != '\t' && *p != '\n' && *p != '\r') ++p;
  }
  return n;
}

bool number(const char *s, double &out) {
  char *end = nullptr;
  errno = 0;
  out = std::strtod(s, &end);
  return end != s && *end == '\0' && errno == 0 && std::isfinite(out);
}

}  // namespace

bool parse_command_message(const char *data, size_t size, CommandMessage &out, const char **why) {
  if (size == 0) return *why = "empty message", false;
  if (size > kCommandMessageMax) return *why = "message longer than 128 bytes", false;
  char text[kCommandMessageMax + 1];
  for (size_t i = 0; i < size; ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if (c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c > 0x7e) {
      return *why = "not printable ASCII", false;
    }
    text[i] = static_cast<char>(c);
  }
  text[size] = '\0';
  char *tok[5];
  const int n = tokens(text, tok, 4);
  if (n == 0) return *why = "empty message", false;
  if (n > 4) return *why = "too many fields", false;
  const auto is = [&](const char *verb) { return std::strcmp(tok[0], verb) == 0; };
  if (is("vel")) {
    if (n != 4) return *why = "'vel' needs three numbers: vx_mps vy_mps wz_radps", false;
    CommandMessage m;
    m.verb = CommandVerb::kVelocity;
    if (!number(tok[1], m.vx_mps) || !number(tok[2], m.vy_mps) || !number(tok[3], m.wz_radps)) {
      return *why = "'vel' field is not a finite number", false;
    }
    out = m;
    return true;
  }
  if (is("walk") || is("stand") || is("status")) {
    if (n != 1) return *why = "'walk', 'stand' and 'status' take no fields", false;
    CommandMessage m;
    m.verb = is("walk") ? CommandVerb::kWalk : is("stand") ? CommandVerb::kStand : CommandVerb::kStatus;
    out = m;
    return true;
  }
  if (is("mode")) {
    if (n != 2) return *why = "'mode' needs one of: standard, terrain_aware", false;
    CommandMessage m;
    if (std::strcmp(tok[1], "standard") == 0) {
      m.verb = CommandVerb::kModeStandard;
    } else if (std::strcmp(tok[1], "terrain_aware") == 0) {
      m.verb = CommandVerb::kModeTerrainAware;
    } else {
      return *why = "'mode' must be standard or terrain_aware", false;
    }
    out = m;
    return true;
  }
  return *why = "unknown verb (vel, walk, stand, mode, status)", false;
}

CommandEndpoint::CommandEndpoint(int port) : port_(port) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("command endpoint: socket failed: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<sockaddr *>(&a), sizeof a) != 0) {
    const int e = errno;
    ::close(fd_);
    throw std::runtime_error("command endpoint: cannot bind 127.0.0.1:" + std::to_string(port) + ": " +
                             std::strerror(e));
  }
  static_assert(sizeof(sockaddr_in) <= sizeof(peer_), "peer buffer");
}

CommandEndpoint::~CommandEndpoint() {
  if (fd_ >= 0) ::close(fd_);
}

int CommandEndpoint::poll(CommandMessage &out, const char **why) {
  char buf[kCommandMessageMax + 2];
  sockaddr_in from{};
  socklen_t len = sizeof from;
  const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr *>(&from), &len);
  if (n < 0) return 0;  // EAGAIN: nothing pending (other errors: try again next tick)
  std::memcpy(peer_, &from, sizeof from);
  have_peer_ = true;
  return parse_command_message(buf, static_cast<size_t>(n), out, why) ? 1 : -1;
}

void CommandEndpoint::reply(const char *text, size_t size) {
  if (!have_peer_) return;
  ::sendto(fd_, text, size, MSG_DONTWAIT, reinterpret_cast<const sockaddr *>(peer_), sizeof(sockaddr_in));
}

void LiveCommand::apply(const CommandMessage &m, double t_s) {
  active_ = true;
  switch (m.verb) {
    case CommandVerb::kVelocity:
      cmd_.vx_mps = m.vx_mps;
      cmd_.vy_mps = m.vy_mps;
      cmd_.wz_radps = m.wz_radps;
      last_vel_s_ = t_s;
      break;
    case CommandVerb::kWalk: cmd_.walk = true; break;
    case CommandVerb::kStand: cmd_.walk = false; break;
    default: break;
  }
}

VelocityCommand LiveCommand::at(double t_s) const {
  VelocityCommand c = cmd_;
  if (t_s - last_vel_s_ > kWatchdog_s) c.vx_mps = c.vy_mps = c.wz_radps = 0.0;
  return c;
}

}  // namespace sf::host
