// FootMcu: the run loop on virtual time (wfi sleeps to the next wake event, the watchdog
// and resets), the image file's write-back, and the public API over Board and Core.
#include "sf/emu/foot_mcu.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "board.hpp"
#include "core.hpp"
#include "gdb_target.hpp"
#include "image_file.hpp"
#include "sf/protocol.hpp"

namespace sf::emu {

class FootMcu::Impl {
 public:
  Impl(const std::string &path, const Options &options)
      : path_(path),
        options_(options),
        flash_(read_image_file(path)),
        board_(
            clock_, flash_, options.seed, options.sensor_noise_scale, options.report_unmodelled, block_pc_,
            [this](uint32_t a, uint32_t n) { on_flash_changed(a, n); },
            [this] {
              reset_requested_ = true;
              core_->request_stop();
            }) {
    core_ = std::make_unique<Core>(
        clock_, board_.bus, flash_, block_pc_,
        [this](uint32_t a, unsigned s, uint32_t v) { board_.flash_ctrl.store(a, s, v); }, options.m4_cycle_model,
        options.silicon_timing ? &board_.flash_ctrl.acr() : nullptr);
    board_.dma.set_memory(&flash_, &core_->sram());
    if (options.profile) core_->enable_profile();
    config_ = parse_config_page(flash_);
    board_.power_on_sensors(config_);
    board_.rcc.power_on();
    reset(ResetCause::power_on);
  }

  void on_flash_changed(uint32_t address, uint32_t size) {
    core_->flash_changed(address, size);
    flash_dirty_ = true;
  }

  void reset(ResetCause cause) {
    board_.system_reset();
    board_.rcc.set_reset_cause(cause);
    core_->reset();
    sleeping_ = false;
    reset_requested_ = false;
    awake_since_ = clock_.cycles;
    booting_ = true;
    ++counters_.resets;
    if (cause == ResetCause::watchdog) ++counters_.watchdog_resets;
    if (cause == ResetCause::software) ++counters_.software_resets;
    lockup_reported_ = false;
  }

  void note_lockup() {
    if (lockup_reported_) return;
    lockup_reported_ = true;
    ++counters_.lockups;
    std::fprintf(stderr, "emu: core locked up at pc 0x%08X: %s\n", core_->lockup_pc(), core_->lockup_reason().c_str());
    if (gdb_ && gdb_->client_connected()) gdb_->serve_halted(gdb::StopReason{11, 0, 0});  // SIGSEGV
  }

  void serve_gdb(FootMcu &mcu, uint16_t port, const std::string &name, bool wait) {
    gdb_target_ = std::make_unique<GdbTarget>(
        mcu, *core_, board_, flash_, [this] { reset(ResetCause::software); },
        [this](uint32_t a, uint32_t n) { on_flash_changed(a, n); });
    try {
      gdb_ = std::make_unique<gdb::Server>(*gdb_target_, port, name);
    } catch (const std::runtime_error &e) {
      throw EmuError(e.what());
    }
    gdb_halt_pending_ = wait;
  }

  // Between quanta: a client that connects or sends Ctrl-C halts the core here.
  void poll_gdb() {
    gdb::StopReason why;
    if (gdb_halt_pending_) {
      gdb_halt_pending_ = false;
      gdb_->serve_halted(why);
    } else if (gdb_->poll_running(why)) {
      gdb_->serve_halted(why);
    }
  }

  void record_awake() {
    const uint64_t awake = clock_.cycles - awake_since_;
    if (booting_) {  // start-up to the first sleep is not a loop pass
      booting_ = false;
      return;
    }
    ++awake_periods_;
    awake_sum_ += awake;
    awake_max_ = std::max(awake_max_, awake);
  }

  void set_power(bool on) {
    if (on == powered_) return;
    powered_ = on;
    if (!on) {
      ++counters_.power_losses;
      board_.flash_ctrl.power_cut(options_.seed + counters_.power_losses);
      board_.can.tx_out.clear();  // queued in the controller, never sent
      return;
    }
    std::fill(core_->sram().begin(), core_->sram().end(), uint8_t{0});
    board_.power_on_sensors(config_);
    board_.rcc.power_on();
    reset(ResetCause::power_on);
  }

  void run_until(uint64_t t_ns) {
    const uint64_t target = ns_to_cycles(t_ns);
    if (!powered_) {  // time passes, nothing runs
      clock_.cycles = std::max(clock_.cycles, target);
      return;
    }
    if (gdb_) poll_gdb();
    // A debug stop inside a block: its rest runs in this quantum, as it would have.
    while (powered_ && (clock_.cycles < target || (core_->resuming() && !sleeping_))) {
      const uint64_t dog = board_.iwdg.expiry_cycle();
      if (core_->locked() || sleeping_) {
        if (!core_->locked() && board_.wake_pending()) {  // wfi with an enabled IRQ pending
          sleeping_ = false;
          awake_since_ = clock_.cycles;
          continue;
        }
        const uint64_t wake = core_->locked() ? UINT64_MAX : board_.next_wake_cycle();
        // A DMA request may assert an interrupt line there: stop, let it happen, look again.
        const uint64_t event = core_->locked() ? UINT64_MAX : board_.next_event_cycle();
        const uint64_t until = std::min({wake, dog, target, event});
        clock_.cycles = std::max(clock_.cycles, until);
        if (until == dog && dog <= target) {
          reset(ResetCause::watchdog);
          continue;
        }
        if (until == wake && wake <= target) {
          sleeping_ = false;
          awake_since_ = clock_.cycles;
        }
        continue;
      }
      switch (core_->run(std::min(target, dog))) {
        case Core::Stop::wfi:
          ++counters_.wfi_sleeps;
          record_awake();
          sleeping_ = true;
          break;
        case Core::Stop::budget:
          if (clock_.cycles >= dog) reset(ResetCause::watchdog);
          break;
        case Core::Stop::request:
          if (cut_requested_) {  // the armed power cut, while its flash operation runs
            cut_requested_ = false;
            set_power(false);
            clock_.cycles = std::max(clock_.cycles, target);
          } else if (reset_requested_) {
            reset(ResetCause::software);
          }
          break;
        case Core::Stop::lockup: note_lockup(); break;
        case Core::Stop::debug:  // only with a GDB client: its breakpoint, watchpoint or step
          gdb_->serve_halted(GdbTarget::stop_reason(core_->debug_stop()));
          break;
      }
    }
    board_.can.advance();
    if (flash_dirty_ && options_.persist_flash) {
      write_image_file(path_, flash_);
      flash_dirty_ = false;
    }
  }

  const Counters &counters() {
    Counters &c = counters_;
    c.cycles = clock_.cycles;
    c.unmodelled_accesses = board_.log.count();
    c.can_tx_frames = board_.can.tx_frames;
    c.can_rx_frames = board_.can.rx_frames;
    c.can_rx_lost = board_.can.rx_lost;
    c.can_rx_filtered = board_.can.rx_rejected;
    c.spi_bytes[0] = board_.spi1.bytes();
    c.spi_bytes[1] = board_.spi2.bytes();
    c.spi_bit_errors = board_.spi1.bit_errors() + board_.spi2.bit_errors();
    c.adc_crc_errors = board_.adc.crc_errors_injected();
    c.spi_protocol_errors = board_.spi_protocol_errors();
    c.flash_erases = board_.flash_ctrl.erases();
    c.flash_programs = board_.flash_ctrl.programs();
    c.awake_periods = awake_periods_;
    c.awake_cycles_mean = awake_periods_ ? static_cast<double>(awake_sum_) / awake_periods_ : 0.0;
    c.awake_cycles_max = awake_max_;
    return c;
  }

  void clear_awake_stats() { awake_periods_ = awake_sum_ = awake_max_ = 0; }
  Mpu9250 &imu(Imu which);

  const LockupInfo &lockup() {
    lockup_.locked = core_->locked();
    lockup_.pc = core_->lockup_pc();
    lockup_.reason = core_->lockup_reason();
    return lockup_;
  }

  std::string path_;
  Options options_;
  VirtualClock clock_;
  std::vector<uint8_t> flash_;  // the target's flash = the image file's content
  uint32_t block_pc_ = 0;
  Board board_;
  std::unique_ptr<Core> core_;
  FootConfig config_;
  Counters counters_;
  LockupInfo lockup_;
  bool sleeping_ = false, reset_requested_ = false, booting_ = true, flash_dirty_ = false;
  bool lockup_reported_ = false;
  bool powered_ = true, cut_requested_ = false;
  std::unique_ptr<GdbTarget> gdb_target_;
  std::unique_ptr<gdb::Server> gdb_;
  bool gdb_halt_pending_ = false;
  uint64_t awake_since_ = 0, awake_periods_ = 0, awake_sum_ = 0, awake_max_ = 0;
};

}  // namespace sf::emu

namespace sf::emu {

FootMcu::FootMcu(const std::string &image_path) : FootMcu(image_path, Options{}) {}
FootMcu::FootMcu(const std::string &image_path, const Options &options)
    : impl_(std::make_unique<Impl>(image_path, options)) {}
FootMcu::~FootMcu() = default;

void FootMcu::set_truth(const SensorTruth &truth) {
  impl_->board_.imu_sole.set_truth(truth.sole);
  impl_->board_.imu_shank.set_truth(truth.shank);
  impl_->board_.adc.set_wrench(truth.wrench);
}

void FootMcu::run_until(uint64_t t_ns) { impl_->run_until(t_ns); }
uint64_t FootMcu::now_ns() const { return impl_->clock_.ns(); }

bool FootMcu::pop_tx(CanFdFrame &frame) {
  auto &q = impl_->board_.can.tx_out;
  if (q.empty()) return false;
  frame = q.front();
  q.pop_front();
  return true;
}

void FootMcu::serve_gdb(uint16_t port, const std::string &name, bool wait_for_client) {
  impl_->serve_gdb(*this, port, name, wait_for_client);
}
uint16_t FootMcu::gdb_port() const { return impl_->gdb_ ? impl_->gdb_->port() : 0; }

int node_from_name(const std::string &name) {
  for (int leg = 0; leg < sf::proto::kNumFeet; ++leg) {
    if (name == sf::proto::kFeetNames[static_cast<size_t>(leg)]) return static_cast<int>(sf::proto::foot_node(leg));
  }
  return 0;
}

std::string foot_names_text() {
  const auto &names = sf::proto::kFeetNames;
  std::string text = names[0];
  for (size_t leg = 1; leg < names.size(); ++leg)
    text += (leg + 1 == names.size() ? " or " : ", ") + std::string(names[leg]);
  return text;
}

GdbEndpoint parse_gdb_endpoint(const std::string &text) {
  GdbEndpoint e;
  std::string port = text;
  const size_t eq = text.find('=');
  if (eq != std::string::npos) {
    e.node = node_from_name(text.substr(0, eq));
    if (e.node == 0) throw std::invalid_argument("--gdb '" + text + "': foot must be " + foot_names_text());
    port = text.substr(eq + 1);
  }
  char *end = nullptr;
  const long value = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || value < 0 || value > 65535)
    throw std::invalid_argument("--gdb '" + text + "': port must be a number 0..65535");
  e.port = static_cast<uint16_t>(value);
  return e;
}

void FootMcu::push_rx(const CanFdFrame &frame) {
  if (impl_->powered_) impl_->board_.can.push_rx(frame);
}

Mpu9250 &FootMcu::Impl::imu(Imu which) { return which == Imu::sole ? board_.imu_sole : board_.imu_shank; }

void FootMcu::inject_imu_wrong_id(Imu imu, uint8_t who_am_i) { impl_->imu(imu).set_wrong_id(who_am_i); }
void FootMcu::clear_imu_wrong_id(Imu imu) { impl_->imu(imu).set_wrong_id(-1); }
void FootMcu::inject_imu_stuck(Imu imu, bool stuck) { impl_->imu(imu).set_stuck(stuck); }
void FootMcu::inject_imu_saturation(Imu imu, bool saturated) { impl_->imu(imu).set_saturated(saturated); }
void FootMcu::inject_adc_stuck(bool stuck) { impl_->board_.adc.set_stuck(stuck); }
void FootMcu::inject_adc_saturation(bool saturated) { impl_->board_.adc.set_saturated(saturated); }
void FootMcu::inject_spi_bit_errors(SpiBus bus, double p) {
  (bus == SpiBus::spi1_imus ? impl_->board_.spi1 : impl_->board_.spi2).set_bit_error_rate(p);
}
void FootMcu::inject_adc_crc_errors(double p) { impl_->board_.adc.set_crc_error_rate(p); }
void FootMcu::inject_reset() { impl_->reset(ResetCause::pin); }
void FootMcu::set_power(bool on) { impl_->set_power(on); }
void FootMcu::cut_power_at_flash_operation(uint64_t n) {
  Impl *impl = impl_.get();
  impl->board_.flash_ctrl.cut_at_operation(n, [impl] {
    impl->cut_requested_ = true;
    impl->core_->request_stop();
  });
}
uint64_t FootMcu::flash_operations() const { return impl_->board_.flash_ctrl.operations(); }
bool FootMcu::powered() const { return impl_->powered_; }

const Counters &FootMcu::counters() const { return impl_->counters(); }
void FootMcu::clear_awake_stats() { impl_->clear_awake_stats(); }
const std::vector<UnmodelledAccess> &FootMcu::unmodelled_accesses() const { return impl_->board_.log.distinct(); }
const LockupInfo &FootMcu::lockup() const { return impl_->lockup(); }
std::vector<BlockProfile> FootMcu::profile() const { return impl_->core_->profile(); }
const std::vector<uint8_t> &FootMcu::flash() const { return impl_->flash_; }
uint8_t FootMcu::node_id() const { return impl_->config_.valid ? impl_->config_.node_id : 1; }
bool FootMcu::config_valid() const { return impl_->config_.valid; }
bool FootMcu::clock_tree_ok(std::string *why) const {
  return impl_->board_.rcc.clock_tree_ok(why) && impl_->board_.pwr.boost_ok(why);
}

}  // namespace sf::emu
