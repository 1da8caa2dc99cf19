// The foot MCU as the GDB server sees it: the Cortex-M4F's registers in the layout of the
// target description (org.gnu.gdb.arm.m-profile, .m-system, .vfp), memory (flash, SRAM, and
// peripheral registers read and written through their models), breakpoints and watchpoints
// on the core, and the monitor commands (reset, virtual time, counters, fault injection).
#pragma once

#include <functional>
#include <string>

#include "board.hpp"
#include "core.hpp"
#include "gdb_server.hpp"

namespace sf::emu {

class GdbTarget : public gdb::Target {
 public:
  // reset: a system reset of the MCU (the core stays halted at the reset vector);
  // flash_written: the debugger changed flash bytes (cached code, image file).
  GdbTarget(FootMcu &mcu, Core &core, Board &board, std::vector<uint8_t> &flash, std::function<void()> reset,
            std::function<void(uint32_t, uint32_t)> flash_written);

  const std::string &target_xml() const override { return xml_; }
  unsigned register_count() const override;
  bool read_register(unsigned n, std::vector<uint8_t> &bytes) override;
  bool write_register(unsigned n, const std::vector<uint8_t> &bytes) override;
  void read_memory(uint32_t address, uint32_t length, std::vector<uint8_t> &bytes) override;
  bool write_memory(uint32_t address, const std::vector<uint8_t> &bytes) override;
  bool insert_point(int type, uint32_t address, uint32_t length) override;
  bool remove_point(int type, uint32_t address, uint32_t length) override;
  void clear_points() override { core_.clear_debug_points(); }
  void step() override { core_.single_step(); }
  void kill() override;
  bool monitor(const std::string &command, std::string &output) override;

  static gdb::StopReason stop_reason(const Core::DebugStop &stop);

 private:
  uint8_t *memory_at(uint32_t address, uint32_t length);  // flash, its alias or SRAM; else null
  bool fault(const std::string &spec, std::string &output);

  FootMcu &mcu_;
  Core &core_;
  Board &board_;
  std::vector<uint8_t> &flash_;
  std::function<void()> reset_;
  std::function<void(uint32_t, uint32_t)> flash_written_;
  std::string xml_;
};

}  // namespace sf::emu
