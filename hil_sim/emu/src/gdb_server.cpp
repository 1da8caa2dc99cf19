#include "gdb_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sf::emu::gdb {

namespace {
constexpr char kErrorArgs[] = "E16";    // EINVAL: malformed arguments
constexpr char kErrorMemory[] = "E0e";  // EFAULT: no memory (or register) there
constexpr char kErrorFailed[] = "E01";  // the target could not do it
constexpr int kSendTimeoutS = 10;

bool starts_with(const std::string &s, const char *prefix) { return s.rfind(prefix, 0) == 0; }

// "ADDR,LEN" (LEN up to `end`, which is ':' or the end of the string).
bool parse_range(const std::string &args, uint64_t &address, uint64_t &length, size_t &end) {
  const size_t comma = args.find(',');
  if (comma == std::string::npos) return false;
  end = args.find(':', comma);
  if (end == std::string::npos) end = args.size();
  return parse_hex(std::string_view(args).substr(0, comma), address) && address <= 0xFFFFFFFFu &&
         parse_hex(std::string_view(args).substr(comma + 1, end - comma - 1), length);
}
}  // namespace

Server::Server(Target &target, uint16_t port, std::string name) : target_(target), name_(std::move(name)) {
  listen_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_ < 0) throw std::runtime_error("gdb server: socket: " + std::string(std::strerror(errno)));
  const int one = 1;
  ::setsockopt(listen_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // never reachable from another machine
  if (::bind(listen_, reinterpret_cast<sockaddr *>(&addr), sizeof addr) != 0 || ::listen(listen_, 1) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_);
    throw std::runtime_error("gdb server for " + name_ + ": cannot listen on 127.0.0.1:" + std::to_string(port) + ": " +
                             why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(listen_, reinterpret_cast<sockaddr *>(&addr), &len);
  port_ = ntohs(addr.sin_port);
}

Server::~Server() {
  drop_client();
  if (listen_ >= 0) ::close(listen_);
}

bool Server::accept_client(bool block) {
  pollfd p{listen_, POLLIN, 0};
  if (!block && ::poll(&p, 1, 0) <= 0) return false;
  const int fd = ::accept4(listen_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return false;
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  // A client that stops reading must not block the run for ever: a reply that cannot be
  // sent within this time ends the connection.
  const timeval send_timeout{kSendTimeoutS, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &send_timeout, sizeof send_timeout);
  client_ = fd;
  reader_ = PacketReader{};
  packets_.clear();
  interrupt_ = false;
  ack_mode_ = true;
  awaiting_stop_ = false;
  last_reply_.clear();
  std::fprintf(stderr, "emu: %s: GDB connected on 127.0.0.1:%u (core halted)\n", name_.c_str(), port_);
  return true;
}

void Server::drop_client() {
  if (client_ < 0) return;
  ::close(client_);
  client_ = -1;
  packets_.clear();
}

bool Server::receive(bool block) {
  pollfd p{client_, POLLIN, 0};
  const int ready = ::poll(&p, 1, block ? -1 : 0);
  if (ready == 0) return true;
  if (ready < 0) return errno == EINTR;
  uint8_t buffer[4096];
  const ssize_t n = ::recv(client_, buffer, sizeof buffer, 0);
  if (n <= 0) return n < 0 && (errno == EINTR || errno == EAGAIN);
  for (ssize_t i = 0; i < n; ++i) {
    switch (reader_.feed(buffer[i])) {
      case PacketReader::Event::packet:
        if (ack_mode_) send_raw("+");
        packets_.push_back(reader_.payload());
        break;
      case PacketReader::Event::bad_checksum:
      case PacketReader::Event::overflow: send_raw("-"); break;
      case PacketReader::Event::nack:
        if (!last_reply_.empty()) send_raw(last_reply_);
        break;
      case PacketReader::Event::interrupt: interrupt_ = true; break;
      case PacketReader::Event::ack:
      case PacketReader::Event::none: break;
    }
  }
  return true;
}

void Server::send_raw(const std::string &bytes) {
  if (client_ < 0) return;
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(client_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {  // gone or not reading: the next receive sees the connection end
      ::shutdown(client_, SHUT_RDWR);
      return;
    }
    sent += static_cast<size_t>(n);
  }
}

void Server::reply(const std::string &payload) {
  last_reply_ = frame(payload);
  send_raw(last_reply_);
}

bool Server::poll_running(StopReason &why) {
  if (client_ < 0) {
    if (!accept_client(false)) return false;
    why = StopReason{5, 0, 0};
    return true;
  }
  if (!receive(false)) {  // gone while running: as if it had detached
    std::fprintf(stderr, "emu: %s: GDB disconnected\n", name_.c_str());
    target_.clear_points();
    drop_client();
    return false;
  }
  if (!interrupt_) return false;
  interrupt_ = false;
  why = StopReason{2, 0, 0};
  return true;
}

void Server::serve_halted(const StopReason &why) {
  last_stop_ = why;
  if (client_ < 0) {
    std::fprintf(stderr, "emu: %s: waiting for GDB on 127.0.0.1:%u\n", name_.c_str(), port_);
    while (!accept_client(true)) {
    }
  }
  if (awaiting_stop_) {
    awaiting_stop_ = false;
    reply(stop_reply(why));
  }
  interrupt_ = false;
  while (true) {
    while (!packets_.empty()) {
      const std::string packet = packets_.front();
      packets_.pop_front();
      if (handle(packet) == Next::run) return;
      if (client_ < 0) return;  // detached or killed
    }
    if (!receive(true)) {
      std::fprintf(stderr, "emu: %s: GDB disconnected; the core runs on\n", name_.c_str());
      target_.clear_points();
      drop_client();
      return;
    }
    interrupt_ = false;  // Ctrl-C while halted: nothing to stop
  }
}

std::string Server::stop_reply(const StopReason &why) const {
  char text[48];
  static const char *const kWatch[] = {"", "", "watch", "rwatch", "awatch"};
  if (why.watch_type >= 2 && why.watch_type <= 4) {
    std::snprintf(text, sizeof text, "T%02x%s:%x;", why.signal, kWatch[why.watch_type], why.watch_address);
  } else {
    std::snprintf(text, sizeof text, "S%02x", why.signal);
  }
  return text;
}

Server::Next Server::handle(const std::string &packet) {
  if (packet.empty()) {
    reply("");
    return Next::stay;
  }
  const std::string args = packet.substr(1);
  switch (packet[0]) {
    case '?': reply(stop_reply(last_stop_)); return Next::stay;
    case 'g': reply(read_registers()); return Next::stay;
    case 'G': reply(write_registers(args)); return Next::stay;
    case 'p': {
      uint64_t n = 0;
      std::vector<uint8_t> bytes;
      if (!parse_hex(args, n))
        reply(kErrorArgs);
      else if (n >= target_.register_count() || !target_.read_register(static_cast<unsigned>(n), bytes))
        reply(kErrorMemory);
      else
        reply(to_hex(bytes.data(), bytes.size()));
      return Next::stay;
    }
    case 'P': {
      const size_t eq = args.find('=');
      uint64_t n = 0;
      std::vector<uint8_t> bytes;
      if (eq == std::string::npos || !parse_hex(std::string_view(args).substr(0, eq), n) ||
          !from_hex(std::string_view(args).substr(eq + 1), bytes))
        reply(kErrorArgs);
      else if (n >= target_.register_count() || !target_.write_register(static_cast<unsigned>(n), bytes))
        reply(kErrorMemory);
      else
        reply("OK");
      return Next::stay;
    }
    case 'm': reply(read_memory(args)); return Next::stay;
    case 'M': reply(write_memory(args, false)); return Next::stay;
    case 'X': reply(write_memory(args, true)); return Next::stay;
    case 'Z':
    case 'z': reply(point(packet, packet[0] == 'Z')); return Next::stay;
    case 'c':
    case 's':
    case 'C':
    case 'S': {
      // C/S: "SIG[;ADDR]": the signal is not delivered (a Cortex-M has none to deliver).
      std::string where = args;
      if (packet[0] == 'C' || packet[0] == 'S') {
        const size_t semi = args.find(';');
        where = semi == std::string::npos ? "" : args.substr(semi + 1);
      }
      if (!where.empty() && !resume_address(where)) {
        reply(kErrorArgs);
        return Next::stay;
      }
      if (packet[0] == 's' || packet[0] == 'S') target_.step();
      awaiting_stop_ = true;
      return Next::run;
    }
    case 'D':
      target_.clear_points();
      reply("OK");
      std::fprintf(stderr, "emu: %s: GDB detached; the core runs on\n", name_.c_str());
      drop_client();
      return Next::run;
    case 'k':
      target_.kill();
      std::fprintf(stderr, "emu: %s: GDB killed the program: MCU reset, the core runs on\n", name_.c_str());
      drop_client();
      return Next::run;
    case 'H':
      reply("OK");  // one thread: every thread selection is that one
      return Next::stay;
    case 'T':
      reply("OK");  // the one thread is alive
      return Next::stay;
    case 'q':
    case 'Q':
      if (packet == "QStartNoAckMode") {
        reply("OK");  // still acknowledged: the mode starts after this reply
        ack_mode_ = false;
        return Next::stay;
      }
      reply(query(packet));
      return Next::stay;
    case 'v':
      if (starts_with(packet, "vKill")) {
        target_.kill();
        reply("OK");
        std::fprintf(stderr, "emu: %s: GDB killed the program: MCU reset, the core runs on\n", name_.c_str());
        drop_client();
        return Next::run;
      }
      reply("");  // vCont, vFile, vRun ...: not supported, GDB falls back or says so
      return Next::stay;
    default: reply(""); return Next::stay;
  }
}

std::string Server::query(const std::string &packet) {
  if (starts_with(packet, "qSupported")) {
    char text[96];
    std::snprintf(text, sizeof text, "PacketSize=%zx;qXfer:features:read+;QStartNoAckMode+", kMaxPacket);
    return text;
  }
  if (packet == "qAttached") return "1";  // quitting GDB detaches rather than kills
  if (packet == "qC") return "QC1";
  if (packet == "qfThreadInfo") return "m1";
  if (packet == "qsThreadInfo") return "l";
  if (starts_with(packet, "qSymbol")) return "OK";
  if (starts_with(packet, "qRcmd,")) return monitor(packet.substr(6));
  if (starts_with(packet, "qXfer:features:read:")) {
    const std::string rest = packet.substr(20);
    const size_t colon = rest.find(':');
    if (colon == std::string::npos) return kErrorArgs;
    if (rest.substr(0, colon) != "target.xml") return kErrorMemory;
    uint64_t offset = 0, length = 0;
    size_t end = 0;
    if (!parse_range(rest.substr(colon + 1), offset, length, end)) return kErrorArgs;
    const std::string &xml = target_.target_xml();
    if (offset > xml.size()) return kErrorArgs;
    const std::string chunk = xml.substr(offset, std::min<uint64_t>(length, kMaxPacket / 2));
    return (offset + chunk.size() >= xml.size() ? "l" : "m") + chunk;
  }
  return "";
}

std::string Server::read_registers() {
  std::string out;
  std::vector<uint8_t> bytes;
  for (unsigned n = 0; n < target_.register_count(); ++n) {
    if (!target_.read_register(n, bytes)) return kErrorMemory;
    out += to_hex(bytes.data(), bytes.size());
  }
  return out;
}

std::string Server::write_registers(const std::string &hex) {
  std::vector<uint8_t> all, current;
  if (!from_hex(hex, all)) return kErrorArgs;
  size_t at = 0;
  for (unsigned n = 0; n < target_.register_count() && at < all.size(); ++n) {
    if (!target_.read_register(n, current)) return kErrorMemory;
    if (at + current.size() > all.size()) return kErrorArgs;
    const std::vector<uint8_t> value(all.begin() + static_cast<long>(at),
                                     all.begin() + static_cast<long>(at + current.size()));
    if (!target_.write_register(n, value)) return kErrorMemory;
    at += current.size();
  }
  return "OK";
}

std::string Server::read_memory(const std::string &args) {
  uint64_t address = 0, length = 0;
  size_t end = 0;
  if (!parse_range(args, address, length, end) || end != args.size()) return kErrorArgs;
  length = std::min<uint64_t>({length, static_cast<uint64_t>(kMaxPacket / 2), 0x100000000ull - address});
  std::vector<uint8_t> bytes;
  target_.read_memory(static_cast<uint32_t>(address), static_cast<uint32_t>(length), bytes);
  if (bytes.empty() && length > 0) return kErrorMemory;
  return to_hex(bytes.data(), bytes.size());
}

std::string Server::write_memory(const std::string &args, bool binary) {
  uint64_t address = 0, length = 0;
  size_t colon = 0;
  if (!parse_range(args, address, length, colon) || colon == args.size()) return kErrorArgs;
  std::vector<uint8_t> bytes;
  const std::string_view data = std::string_view(args).substr(colon + 1);
  if (binary) {
    std::string raw;
    if (!unescape_binary(data, raw)) return kErrorArgs;
    bytes.assign(raw.begin(), raw.end());
  } else if (!from_hex(data, bytes)) {
    return kErrorArgs;
  }
  if (bytes.size() != length || address + length > 0x100000000ull) return kErrorArgs;
  if (length == 0) return "OK";  // GDB probes X support with an empty write
  return target_.write_memory(static_cast<uint32_t>(address), bytes) ? "OK" : kErrorMemory;
}

std::string Server::point(const std::string &packet, bool insert) {
  // Z TYPE,ADDR,KIND[;cond...]: conditions and commands are not supported (GDB evaluates them).
  const size_t comma = packet.find(',');
  uint64_t type = 0, address = 0, kind = 0;
  size_t end = 0;
  if (comma == std::string::npos || !parse_hex(std::string_view(packet).substr(1, comma - 1), type)) return kErrorArgs;
  std::string range = packet.substr(comma + 1);
  const size_t semi = range.find(';');
  if (semi != std::string::npos) range = range.substr(0, semi);
  if (!parse_range(range, address, kind, end) || end != range.size()) return kErrorArgs;
  if (type > 4) return "";  // unknown kind of point: unsupported
  if (kind == 0 || kind > 0x10000) return kErrorArgs;
  const bool ok =
      insert
          ? target_.insert_point(static_cast<int>(type), static_cast<uint32_t>(address), static_cast<uint32_t>(kind))
          : target_.remove_point(static_cast<int>(type), static_cast<uint32_t>(address), static_cast<uint32_t>(kind));
  return ok ? "OK" : kErrorFailed;
}

std::string Server::monitor(const std::string &hex_command) {
  std::vector<uint8_t> bytes;
  if (!from_hex(hex_command, bytes)) return kErrorArgs;
  const std::string command(bytes.begin(), bytes.end());
  std::string output;
  const bool known = target_.monitor(command, output);
  if (!output.empty() && output.back() != '\n') output.push_back('\n');
  // Console output as O packets (hex), then the command's result.
  for (size_t at = 0; at < output.size(); at += kMaxPacket / 4) {
    const std::string part = output.substr(at, kMaxPacket / 4);
    last_reply_ = frame("O" + to_hex(part));
    send_raw(last_reply_);
  }
  return known ? "OK" : kErrorFailed;
}

bool Server::resume_address(const std::string &args) {
  uint64_t address = 0;
  if (!parse_hex(args, address) || address > 0xFFFFFFFFu) return false;
  std::vector<uint8_t> pc(4);
  for (int i = 0; i < 4; ++i) pc[static_cast<size_t>(i)] = static_cast<uint8_t>(address >> (8 * i));
  return target_.write_register(15, pc);
}

}  // namespace sf::emu::gdb
