#include "gdb_target.hpp"

#include "sf/emu/mcu_fault.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace sf::emu {

namespace {
struct Register {
  std::string name;
  int uc;          // Unicorn register
  unsigned bytes;  // 4, or 8 for the d registers
  const char *type;
};
constexpr unsigned kPc = 15, kFirstSystem = 17, kFirstVfp = 23, kRegisterCount = 40;

// GDB register numbers are the indexes (the target description's regnum attributes):
// m-profile r0-r12 sp lr pc xpsr, m-system msp psp primask basepri faultmask control, vfp
// d0-d15 (GDB shows s0-s31 as their halves) and fpscr.
std::vector<Register> make_registers() {
  std::vector<Register> r;
  for (int i = 0; i <= 12; ++i) r.push_back({"r" + std::to_string(i), UC_ARM_REG_R0 + i, 4, "uint32"});
  r.push_back({"sp", UC_ARM_REG_SP, 4, "data_ptr"});
  r.push_back({"lr", UC_ARM_REG_LR, 4, "uint32"});
  r.push_back({"pc", UC_ARM_REG_PC, 4, "code_ptr"});
  r.push_back({"xpsr", UC_ARM_REG_XPSR, 4, "uint32"});
  r.push_back({"msp", UC_ARM_REG_MSP, 4, "data_ptr"});
  r.push_back({"psp", UC_ARM_REG_PSP, 4, "data_ptr"});
  for (const auto &[name, uc] : {std::pair<const char *, int>{"primask", UC_ARM_REG_PRIMASK},
                                 {"basepri", UC_ARM_REG_BASEPRI},
                                 {"faultmask", UC_ARM_REG_FAULTMASK},
                                 {"control", UC_ARM_REG_CONTROL}})
    r.push_back({name, uc, 4, "uint32"});
  for (int i = 0; i < 16; ++i) r.push_back({"d" + std::to_string(i), UC_ARM_REG_D0 + i, 8, "ieee_double"});
  r.push_back({"fpscr", UC_ARM_REG_FPSCR, 4, "uint32"});
  return r;
}
const std::vector<Register> &registers() {
  static const std::vector<Register> table = make_registers();
  return table;
}

std::string make_target_xml() {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n<!DOCTYPE target SYSTEM \"gdb-target.dtd\">\n<target version=\"1.0\">\n"
       "<architecture>arm</architecture>\n";
  const char *features[] = {"org.gnu.gdb.arm.m-profile", "org.gnu.gdb.arm.m-system", "org.gnu.gdb.arm.vfp"};
  const unsigned starts[] = {0, kFirstSystem, kFirstVfp, kRegisterCount};
  for (int f = 0; f < 3; ++f) {
    x << "<feature name=\"" << features[f] << "\">\n";
    for (unsigned n = starts[f]; n < starts[f + 1]; ++n) {
      const Register &r = registers()[n];
      x << "<reg name=\"" << r.name << "\" bitsize=\"" << 8 * r.bytes << "\" regnum=\"" << n << "\" type=\"" << r.type
        << "\""
        << (f == 2   ? " group=\"float\""
            : f == 1 ? " group=\"system\""
                     : "")
        << "/>\n";
    }
    x << "</feature>\n";
  }
  x << "</target>\n";
  return x.str();
}

constexpr char kHelp[] =
    "monitor commands of the emulated foot MCU:\n"
    "  reset                 system reset; the core stays halted at the reset vector\n"
    "  time                  virtual time and core cycles (they stand still while halted)\n"
    "  counters              the emulator's counters (cycles, sleeps, resets, CAN, SPI, faults)\n"
    "  lockup                whether the core locked up, where and why\n"
    "  fault                 list the fault hooks\n"
    "  fault NAME[=VALUE]    inject a fault (VALUE off clears it), e.g. fault sole_stuck, fault spi1_ber=1e-4\n";
}  // namespace

GdbTarget::GdbTarget(FootMcu &mcu, Core &core, Board &board, std::vector<uint8_t> &flash, std::function<void()> reset,
                     std::function<void(uint32_t, uint32_t)> flash_written)
    : mcu_(mcu),
      core_(core),
      board_(board),
      flash_(flash),
      reset_(std::move(reset)),
      flash_written_(std::move(flash_written)),
      xml_(make_target_xml()) {}

unsigned GdbTarget::register_count() const { return kRegisterCount; }

bool GdbTarget::read_register(unsigned n, std::vector<uint8_t> &bytes) {
  if (n >= kRegisterCount) return false;
  uint64_t value = 0;
  if (uc_reg_read(core_.uc(), registers()[n].uc, &value) != UC_ERR_OK) return false;
  if (registers()[n].bytes == 4) value &= 0xFFFFFFFFu;
  // Unicorn keeps the Thumb state apart; on an M-profile core EPSR.T reads 1 to a debugger.
  if (registers()[n].uc == UC_ARM_REG_XPSR) value |= 1u << 24;
  bytes.resize(registers()[n].bytes);
  for (unsigned i = 0; i < registers()[n].bytes; ++i) bytes[i] = static_cast<uint8_t>(value >> (8 * i));
  return true;
}

bool GdbTarget::write_register(unsigned n, const std::vector<uint8_t> &bytes) {
  if (n >= kRegisterCount || bytes.size() != registers()[n].bytes) return false;
  uint64_t value = 0;
  for (unsigned i = 0; i < bytes.size(); ++i) value |= static_cast<uint64_t>(bytes[i]) << (8 * i);
  if (n == kPc) value &= ~1ull;  // the Thumb bit is not part of the address
  if (registers()[n].bytes == 4) {
    const auto word = static_cast<uint32_t>(value);
    return uc_reg_write(core_.uc(), registers()[n].uc, &word) == UC_ERR_OK;
  }
  return uc_reg_write(core_.uc(), registers()[n].uc, &value) == UC_ERR_OK;
}

uint8_t *GdbTarget::memory_at(uint32_t address, uint32_t length) {
  const uint64_t end = static_cast<uint64_t>(address) + length;
  std::vector<uint8_t> &flash = flash_;
  if (end <= kFlashSize) return flash.data() + address;  // the alias at 0
  if (address >= kFlashBase && end <= kFlashBase + static_cast<uint64_t>(kFlashSize))
    return flash.data() + (address - kFlashBase);
  if (address >= kSramBase && end <= kSramBase + static_cast<uint64_t>(kSramSize))
    return core_.sram().data() + (address - kSramBase);
  return nullptr;
}

void GdbTarget::read_memory(uint32_t address, uint32_t length, std::vector<uint8_t> &bytes) {
  bytes.clear();
  uint32_t at = address;
  const uint64_t end = static_cast<uint64_t>(address) + length;
  while (at < end) {
    if (const uint8_t *p = memory_at(at, 1)) {
      bytes.push_back(*p);
      ++at;
      continue;
    }
    // A peripheral register: one access of the widest aligned size, as a debug probe's
    // AHB-AP would make (reads with side effects happen once).
    const uint64_t left = end - at;
    const unsigned size = (at % 4 == 0 && left >= 4) ? 4 : (at % 2 == 0 && left >= 2) ? 2 : 1;
    uint32_t value = 0;
    if (!board_.bus.debug_read(at, size, value)) return;
    for (unsigned i = 0; i < size; ++i) bytes.push_back(static_cast<uint8_t>(value >> (8 * i)));
    at += size;
  }
}

bool GdbTarget::write_memory(uint32_t address, const std::vector<uint8_t> &bytes) {
  const auto length = static_cast<uint32_t>(bytes.size());
  if (uint8_t *p = memory_at(address, length)) {
    std::memcpy(p, bytes.data(), bytes.size());
    if (address < kSramBase) {
      flash_written_(address < kFlashBase ? address + kFlashBase : address, length);
    } else {
      uc_ctl_remove_cache(core_.uc(), address, address + length);  // code in SRAM, if any
    }
    return true;
  }
  for (uint32_t at = 0; at < length;) {
    const uint32_t a = address + at, left = length - at;
    const unsigned size = (a % 4 == 0 && left >= 4) ? 4 : (a % 2 == 0 && left >= 2) ? 2 : 1;
    uint32_t value = 0;
    for (unsigned i = 0; i < size; ++i) value |= static_cast<uint32_t>(bytes[at + i]) << (8 * i);
    if (!board_.bus.debug_write(a, size, value)) return false;
    at += size;
  }
  return true;
}

bool GdbTarget::insert_point(int type, uint32_t address, uint32_t length) {
  if (type == 0 || type == 1) return core_.add_breakpoint(address);
  return core_.add_watchpoint(static_cast<Core::Watch>(type), address, length);
}

bool GdbTarget::remove_point(int type, uint32_t address, uint32_t length) {
  if (type == 0 || type == 1) return core_.remove_breakpoint(address);
  return core_.remove_watchpoint(static_cast<Core::Watch>(type), address, length);
}

void GdbTarget::kill() {
  core_.clear_debug_points();
  reset_();
}

gdb::StopReason GdbTarget::stop_reason(const Core::DebugStop &stop) {
  gdb::StopReason why;
  if (stop.watch) {
    why.watch_type = static_cast<int>(stop.kind);
    why.watch_address = stop.address;
  }
  return why;
}

// Monitor "fault NAME[=VALUE|on|off]": the emulator's fault injection, with the names of
// sf/emu/mcu_fault.hpp (the bench's scenario files and sf_emu_run --fault use them too).
bool GdbTarget::fault(const std::string &spec, std::string &output) {
  if (spec.empty()) {
    output = "fault hooks (monitor fault NAME[=VALUE|off]): " + mcu_fault_names() + "\n";
    return true;
  }
  const size_t eq = spec.find('=');
  const std::string name = spec.substr(0, eq), value = eq == std::string::npos ? "on" : spec.substr(eq + 1);
  const std::optional<McuFault> kind = mcu_fault_from_name(name);
  if (!kind) {
    output = "unknown fault '" + name + "' (monitor fault lists them)";
    return false;
  }
  const bool off = value == "off" || value == "0";
  char *end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  const bool numeric = end != value.c_str() && *end == '\0';
  double lo = 0.0, hi = 0.0;
  const bool needs = mcu_fault_needs_value(*kind, &lo, &hi);
  if (!off && (needs ? !numeric || v < lo || v > hi : value != "on" && !numeric)) {
    output = "fault " + name + ": value '" + value + "' is not " +
             (needs ? "a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" : "on or off");
    return false;
  }
  apply_mcu_fault(mcu_, *kind, v, !off);
  output = "fault " + name + (off ? " cleared" : " injected (" + value + ")");
  return true;
}

bool GdbTarget::monitor(const std::string &command, std::string &output) {
  std::istringstream in(command);
  std::string word, rest;
  in >> word;
  std::getline(in >> std::ws, rest);
  char text[160];
  if (word == "help" || word.empty()) {
    output = kHelp;
    return true;
  }
  if (word == "reset") {
    reset_();
    std::snprintf(text, sizeof text, "system reset; core halted at the reset vector, pc 0x%08x",
                  core_.reg(UC_ARM_REG_PC));
    output = text;
    return true;
  }
  const Counters &c = mcu_.counters();
  if (word == "time") {
    std::snprintf(text, sizeof text, "virtual time %.9f s (%llu ns), %llu core cycles at %llu MHz",
                  static_cast<double>(mcu_.now_ns()) * 1e-9, static_cast<unsigned long long>(mcu_.now_ns()),
                  static_cast<unsigned long long>(c.cycles),
                  static_cast<unsigned long long>(FootMcu::kCoreClockHz / 1000000));
    output = text;
    return true;
  }
  if (word == "counters" || word == "cycles") {
    std::ostringstream o;
    o << "cycles " << c.cycles << "\nwfi_sleeps " << c.wfi_sleeps << "\nresets " << c.resets << "\nwatchdog_resets "
      << c.watchdog_resets << "\nsoftware_resets " << c.software_resets << "\nlockups " << c.lockups
      << "\nunmodelled_accesses " << c.unmodelled_accesses << "\ncan_tx_frames " << c.can_tx_frames
      << "\ncan_rx_frames " << c.can_rx_frames << "\ncan_rx_lost " << c.can_rx_lost << "\nspi1_bytes " << c.spi_bytes[0]
      << "\nspi2_bytes " << c.spi_bytes[1] << "\nspi_bit_errors " << c.spi_bit_errors << "\nspi_protocol_errors "
      << c.spi_protocol_errors << "\nadc_crc_errors " << c.adc_crc_errors << "\nawake_cycles_mean "
      << c.awake_cycles_mean << "\nawake_cycles_max " << c.awake_cycles_max;
    output = o.str();
    return true;
  }
  if (word == "lockup") {
    const LockupInfo &l = mcu_.lockup();
    std::snprintf(text, sizeof text, "locked up at pc 0x%08x: ", l.pc);
    output = l.locked ? text + l.reason : "not locked up";
    return true;
  }
  if (word == "fault") return fault(rest, output);
  output = "unknown monitor command '" + word + "'; monitor help lists them";
  return false;
}

}  // namespace sf::emu
