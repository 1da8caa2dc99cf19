// The emulated foot MCU: an STM32G474-class Cortex-M4F running the unmodified firmware ELF
// (as flashed into a target image by tools/flash) on Unicorn, with register-level models of
// the peripherals the firmware's stm32g4 port uses and of the two MPU-9250 IMUs and the
// ADS131M06 strain-gauge ADC wired to it as in firmware/BOARD.md.
//
// Time is virtual: core cycles at 170 MHz, each instruction charged its Cortex-M4 cycle
// count (src/cycle_model.hpp: zero flash wait states, fixed costs where the silicon's depend
// on run-time state, e.g. conditional branches 2, SDIV 7). `wfi` skips to the next wake
// event. Nothing reads the wall clock, so equal inputs give equal outputs.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>
#include "sf/can_frame.hpp"

namespace sf::emu {

// True physical quantities at one IMU, in the frame of the body it sits on.
struct ImuTruth {
  std::array<double, 3> specific_force_mps2{0.0, 0.0, 9.80665};  // a - g, what an ideal accel reads
  std::array<double, 3> angular_rate_radps{0.0, 0.0, 0.0};
  double temperature_c = 25.0;
};

// Everything the foot's sensors measure. wrench at the ankle centre in the foot frame:
// Fx, Fy, Fz [N], Mx, My, Mz [Nm]; the ADC model turns it into bridge codes through the
// inverse of the calibration in the target's config page.
struct SensorTruth {
  ImuTruth sole, shank;
  std::array<double, 6> wrench{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
};

// One CAN FD frame as it leaves or enters FDCAN1 (the foot bus is a CAN FD bus: every frame
// pushed in is taken as an FD frame). flags as in Linux struct canfd_frame: bit 0 BRS,
// bit 1 ESI; on transmitted frames bit 2 (FDF) is set for FD frames and clear if the
// firmware sent a classic frame (FDOE off or FDF = 0 in the TX element; len <= 8). t_ns:
// virtual time the frame's last bit left the MCU (TX) or is delivered to it (RX).
using CanFdFrame = sf::can::Frame;  // the one frame type (sf/can_frame.hpp)
constexpr uint8_t kCanFdFlagBrs = sf::can::kFlagBrs;
constexpr uint8_t kCanFdFlagEsi = sf::can::kFlagEsi;
constexpr uint8_t kCanFdFlagFdf = sf::can::kFlagFdf;

enum class Imu { sole = 0, shank = 1 };

// "PORT" or "NODE=PORT" (NODE LF, RF, LH, RH; port 0..65535, 0 = any free port) as the
// --gdb options of sf_emu_run and hil_sim take it; node 0 when none is named. Throws
// std::invalid_argument naming what is wrong.
struct GdbEndpoint {
  int node = 0;  // 1 LF, 2 RF, 3 LH, 4 RH
  uint16_t port = 0;
};
GdbEndpoint parse_gdb_endpoint(const std::string &text);
// Node of a foot's name (sf::proto::kFeetNames: LF is node 1, ...); 0 for anything else.
int node_from_name(const std::string &name);
// The feet's names for an error message: "LF, RF, LH or RH".
std::string foot_names_text();
enum class SpiBus { spi1_imus = 0, spi2_adc = 1 };

// Bad image file, bad ELF content, or a Unicorn failure.
class EmuError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An access to a register (or address) no model implements: reported, counted, read as 0.
struct UnmodelledAccess {
  uint32_t address = 0;
  uint32_t pc = 0;
  uint32_t value = 0;  // written value (writes only)
  uint8_t size = 0;    // bytes
  bool write = false;
  const char *peripheral = "";  // the model whose window holds the address, or "no peripheral"
};

struct Counters {
  uint64_t cycles = 0;           // virtual core cycles since power-on
  uint64_t wfi_sleeps = 0;       // wfi executed
  uint64_t resets = 0;           // every reset: power-on, watchdog, software, injected
  uint64_t watchdog_resets = 0;  // IWDG expiries
  uint64_t software_resets = 0;  // SCB AIRCR.SYSRESETREQ
  uint64_t power_losses = 0;     // set_power(false) while powered
  uint64_t lockups = 0;          // bus faults / invalid instructions that stopped the core
  uint64_t unmodelled_accesses = 0;
  uint64_t can_tx_frames = 0;
  uint64_t can_rx_frames = 0;    // delivered into RX FIFO 0
  uint64_t can_rx_lost = 0;      // arrived with FIFO 0 full (message lost, RF0L)
  uint64_t can_rx_filtered = 0;  // rejected by the ID filters
  uint64_t spi_bytes[2] = {0, 0};
  uint64_t spi_bit_errors = 0;  // injected MISO bit flips
  // Bus use outside the parts' specifications: wrong SPI mode for a sensor, MPU-9250
  // register access above its 1 MHz SCK limit, both IMU chip selects low at once.
  uint64_t spi_protocol_errors = 0;
  uint64_t adc_crc_errors = 0;  // injected output CRC corruptions
  uint64_t flash_erases = 0;    // pages erased by the firmware through the FLASH controller
  uint64_t flash_programs = 0;  // double words programmed
  // Awake time from a wake-up to the next wfi (one loop pass), in cycles, since power-on or
  // clear_awake_stats(); the start-up until the first wfi after a reset is not counted.
  uint64_t awake_periods = 0;
  double awake_cycles_mean = 0.0;
  uint64_t awake_cycles_max = 0;
};

// What the core did when it stopped for good (lockup); empty while running.
struct LockupInfo {
  bool locked = false;
  uint32_t pc = 0;
  std::string reason;
};

// One translated basic block in a profile (Options::profile): where it starts, its code
// bytes, what one execution costs (decoded from the code) and how often it ran.
struct BlockProfile {
  uint32_t pc = 0, size = 0, instructions = 0, stores = 0, cycles = 0;
  uint64_t executions = 0;
};

class FootMcu {
 public:
  struct Options {
    uint64_t seed = 1;                // sensor noise PRNG; equal seeds give equal runs
    bool persist_flash = true;        // write flash changes the firmware makes back to the image
    bool report_unmodelled = true;    // print each distinct unmodelled access to stderr once
    double sensor_noise_scale = 1.0;  // scales every noise and bias-walk term (1 = datasheet)
    // false: every instruction costs one cycle (the simpler model, for comparisons).
    bool m4_cycle_model = true;
    // With m4_cycle_model: also charge flash wait states through the ART accelerator per
    // FLASH_ACR, conditional branches by direction and APB wait states (src/flash_timing.hpp,
    // src/core_silicon.cpp): the cycles of the real G474. Off by default (the zero-wait model).
    bool silicon_timing = false;
    // Count executions per translated block (one hash-map update per block: slower).
    bool profile = false;
  };

  // Loads the target image (512 KiB flash image incl. config page, as tools/flash writes it)
  // and powers on: the core boots from the vector table at 0x0800_0000.
  explicit FootMcu(const std::string &image_path);
  FootMcu(const std::string &image_path, const Options &options);
  ~FootMcu();
  FootMcu(const FootMcu &) = delete;
  FootMcu &operator=(const FootMcu &) = delete;

  // Sensor inputs from now on (held constant until the next call).
  void set_truth(const SensorTruth &truth);

  // Runs the firmware until virtual time t_ns (no-op if already there). Advancing several
  // MCUs in lockstep: call each with the same t_ns in steps of at most kMaxQuantumNs.
  void run_until(uint64_t t_ns);
  uint64_t now_ns() const;

  // Frames the firmware transmitted, oldest first; false when none is left.
  bool pop_tx(CanFdFrame &frame);
  // A frame on the bus for this MCU; it reaches FDCAN1 (filters, RX FIFO 0) at
  // max(frame.t_ns, now_ns()).
  void push_rx(const CanFdFrame &frame);

  // Fault injection (all off at power-on; they survive MCU resets).
  void inject_imu_wrong_id(Imu imu, uint8_t who_am_i);  // WHO_AM_I reads this value
  void clear_imu_wrong_id(Imu imu);
  void inject_imu_stuck(Imu imu, bool stuck);                          // data registers freeze
  void inject_imu_saturation(Imu imu, bool saturated);                 // accel and gyro at + full scale
  void inject_adc_stuck(bool stuck);                                   // conversions repeat the last codes
  void inject_adc_saturation(bool saturated);                          // all channels at + full scale
  void inject_spi_bit_errors(SpiBus bus, double per_bit_probability);  // MISO bit flips
  void inject_adc_crc_errors(double per_frame_probability);            // corrupts the output CRC word
  void inject_reset();  // pulls nRST: the MCU reboots from flash at the current time
  // Foot power: off, the MCU and its sensors are dead (no instruction runs, frames to it are
  // lost, frames it had queued are lost, SRAM is lost); back on, it powers up from flash.
  void set_power(bool on);
  bool powered() const;
  // Cuts the power while the nth flash operation (page erase or double-word program) from now
  // runs (0: disarms): that page or double word is left undefined (seeded by Options::seed),
  // the rest of the flash intact; a cut by set_power(false) during an operation does the same.
  // The power stays off until set_power(true).
  void cut_power_at_flash_operation(uint64_t n);
  uint64_t flash_operations() const;  // erases + double-word programs since the image was loaded

  const Counters &counters() const;
  // Starts a new window for the awake-cycle statistics (e.g. once the firmware has booted).
  void clear_awake_stats();
  // From the config page in the image (what tools/flash wrote): node 1..4, or 1 if invalid.
  uint8_t node_id() const;
  bool config_valid() const;
  // The clock tree the firmware set up matches firmware/BOARD.md (170 MHz from the PLL),
  // with the regulator in range 1 boost mode (PWR_CR5.R1MODE = 0) set before the switch.
  bool clock_tree_ok(std::string *why = nullptr) const;
  const std::vector<UnmodelledAccess> &unmodelled_accesses() const;  // first 256 distinct
  const LockupInfo &lockup() const;
  // Blocks executed since power-on, sorted by pc (empty unless Options::profile).
  std::vector<BlockProfile> profile() const;
  // Bytes of the emulated flash (what a reboot would boot), 512 KiB from 0x0800_0000.
  const std::vector<uint8_t> &flash() const;

  // GDB remote serial protocol server for this MCU on 127.0.0.1:port (0: any free port);
  // "Debugging with GDB" in hil_sim/emu/README.md. wait_for_client: the core halts before
  // its next instruction until a client connects and lets it run; otherwise a client may
  // connect at any time between quanta (the core halts then). While the core is halted,
  // run_until() does not return: virtual time stands still, and whatever waits for this MCU
  // (the other feet, the bench) waits with it. name: how the messages on stderr call it.
  // Throws EmuError if the port cannot be bound. Without it, nothing of this costs time.
  void serve_gdb(uint16_t port, const std::string &name, bool wait_for_client = true);
  uint16_t gdb_port() const;  // the port bound by serve_gdb (0: not serving)

  static constexpr uint64_t kCoreClockHz = 170'000'000;
  static constexpr uint64_t kMaxQuantumNs = 100'000;  // lockstep quantum upper bound

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sf::emu
