// A GDB remote serial protocol server for one emulated MCU, on 127.0.0.1 only. It runs on
// the thread that runs the MCU and never on its own: between quanta the run loop asks
// poll_running() (a new client or Ctrl-C halts the core), and while the core is halted the
// run loop sits in serve_halted(), which answers packets until the client resumes, steps,
// detaches, kills or goes away. So while halted the MCU's virtual time stands still, and a
// bench that waits for this MCU waits with it.
//
// Supported: qSupported (PacketSize, qXfer:features:read, QStartNoAckMode), ?, g/G, p/P,
// m/M/X, Z0-Z4/z0-z4, c/s/C/S (optional address), D, k, vKill, qRcmd (monitor), qAttached,
// qSymbol, H. Everything else gets the empty reply (unsupported), malformed arguments an
// Exx error reply, a bad checksum a '-' (GDB resends).
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "gdb_packet.hpp"

namespace sf::emu::gdb {

// Why the target stopped, as the stop reply tells it.
struct StopReason {
  int signal = 5;      // SIGTRAP 5 (breakpoint, step, watchpoint, reset), SIGINT 2, SIGSEGV 11 (lockup)
  int watch_type = 0;  // 0 none, else the Z type: 2 write, 3 read, 4 access
  uint32_t watch_address = 0;
};

// What the server debugs (the foot MCU, gdb_target.cpp).
class Target {
 public:
  virtual ~Target() = default;
  virtual const std::string &target_xml() const = 0;
  virtual unsigned register_count() const = 0;
  // Register n in target byte order (little-endian), its size from the target description.
  virtual bool read_register(unsigned n, std::vector<uint8_t> &bytes) = 0;
  virtual bool write_register(unsigned n, const std::vector<uint8_t> &bytes) = 0;
  // Reads as many bytes from address on as are readable (fewer than length at a hole);
  // writes all or nothing.
  virtual void read_memory(uint32_t address, uint32_t length, std::vector<uint8_t> &bytes) = 0;
  virtual bool write_memory(uint32_t address, const std::vector<uint8_t> &bytes) = 0;
  // type as in Z packets: 0 software, 1 hardware breakpoint, 2 write, 3 read, 4 access watch.
  virtual bool insert_point(int type, uint32_t address, uint32_t length) = 0;
  virtual bool remove_point(int type, uint32_t address, uint32_t length) = 0;
  virtual void clear_points() = 0;
  virtual void step() = 0;  // the next run executes one instruction, then stops
  virtual void kill() = 0;  // reset, the client is gone
  // A monitor command: false if unknown; output is shown by GDB.
  virtual bool monitor(const std::string &command, std::string &output) = 0;
};

class Server {
 public:
  // Listens on 127.0.0.1:port (0: any free port, see port()); throws std::runtime_error.
  Server(Target &target, uint16_t port, std::string name);
  ~Server();
  Server(const Server &) = delete;
  Server &operator=(const Server &) = delete;

  uint16_t port() const { return port_; }
  bool client_connected() const { return client_ >= 0; }
  // While the target runs: true if it must halt now (a client connected or sent Ctrl-C);
  // then call serve_halted() with `why`.
  bool poll_running(StopReason &why);
  // The target is halted: waits for a client if there is none, tells it why the target
  // stopped if it is waiting for that, and serves packets until the target is to run again.
  void serve_halted(const StopReason &why);

 private:
  enum class Next { stay, run };
  bool accept_client(bool block);
  void drop_client();
  bool receive(bool block);  // reads what the client sent into packets_; false: it is gone
  void send_raw(const std::string &bytes);
  void reply(const std::string &payload);
  Next handle(const std::string &packet);
  std::string stop_reply(const StopReason &why) const;
  std::string query(const std::string &packet);
  std::string read_registers();
  std::string write_registers(const std::string &hex);
  std::string read_memory(const std::string &args);
  std::string write_memory(const std::string &args, bool binary);
  std::string point(const std::string &packet, bool insert);
  std::string monitor(const std::string &hex_command);
  bool resume_address(const std::string &args);  // "c ADDR" / "s ADDR": sets pc

  Target &target_;
  std::string name_;
  int listen_ = -1, client_ = -1;
  uint16_t port_ = 0;
  PacketReader reader_;
  std::deque<std::string> packets_;  // received, not handled yet
  bool interrupt_ = false;           // Ctrl-C received
  bool ack_mode_ = true;
  bool awaiting_stop_ = false;  // the client resumed the target and waits for a stop reply
  std::string last_reply_;      // resent on '-'
  StopReason last_stop_;
};

}  // namespace sf::emu::gdb
