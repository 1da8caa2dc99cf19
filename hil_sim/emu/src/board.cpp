#include "board.hpp"

namespace sf::emu {

namespace {
constexpr unsigned kPinShankCs = 3, kPinSoleCs = 4;                     // port A
constexpr unsigned kPinAdcSync = 10, kPinAdcDrdy = 11, kPinAdcCs = 12;  // port B
constexpr unsigned kIrqFdcan1It0 = 21, kIrqFdcan1It1 = 22;
}  // namespace

Board::Board(VirtualClock &clk, std::vector<uint8_t> &flash, uint64_t seed, double noise_scale, bool report_unmodelled,
             const uint32_t &block_pc, std::function<void(uint32_t, uint32_t)> flash_changed,
             std::function<void()> reset_request)
    : clock(clk),
      log(report_unmodelled),
      bus(log, block_pc),
      rcc(clk),
      pwr(clk, [this] { return rcc.sysclk_is_pll(); }),
      gpio([this](Port p, uint16_t c, uint16_t l) { pins_changed(p, c, l); },
           [this](Port p, unsigned pin) -> int {
             if (p == Port::b && pin == kPinAdcDrdy) return adc.drdy_low(clock.cycles) ? 0 : 1;
             return -1;
           }),
      spi1(
          "SPI1", kSpi1Base, clk, [this] { return spi1_selected(); },
          [this] { return gpio.is_af(Port::a, 5, 5) && gpio.is_af(Port::a, 6, 5) && gpio.is_af(Port::a, 7, 5); }, log,
          block_pc),
      spi2(
          "SPI2", kSpi2Base, clk, [this]() -> SpiSlave * { return cs_adc_low_ ? &adc : nullptr; },
          [this] { return gpio.is_af(Port::b, 13, 5) && gpio.is_af(Port::b, 14, 5) && gpio.is_af(Port::b, 15, 5); },
          log, block_pc),
      dmamux(log, block_pc, [this] { serve_dma(); }),
      dma(clk, dmamux, log, block_pc,
          Dma::Hooks{[this] { sync_dma(); }, [this] { serve_dma(); },
                     [this](unsigned irq) { scs.set_irq_pending(irq); }, [this] { return dma_event_cycle(); },
                     [this] { return rcc.enabled(kGateDma1) && rcc.enabled(kGateDmamux); }}),
      crc(clk),
      can(clk, can_ram),
      iwdg(clk),
      flash_ctrl(clk, flash, std::move(flash_changed)),
      scs(clk, std::move(reset_request)),
      dwt(clk, scs),
      imu_sole(clk, seed * 4 + 1,
               [noise_scale] {
                 Mpu9250Params p;
                 p.noise_scale = noise_scale;
                 return p;
               }()),
      imu_shank(clk, seed * 4 + 2,
                [noise_scale] {
                  Mpu9250Params p;
                  p.noise_scale = noise_scale;
                  return p;
                }()),
      adc(clk, seed * 4 + 3,
          [noise_scale] {
            Ads131m06Params p;
            p.noise_scale = noise_scale;
            return p;
          }()),
      spi_noise(seed * 4 + 4) {
  scs.on_trace_enable_change([this] { dwt.freeze_count(); });
  spi1.set_noise(&spi_noise);
  spi2.set_noise(&spi_noise);
  spi1.set_dma(&dma, kReqSpi1Rx, kReqSpi1Tx);
  spi2.set_dma(&dma, kReqSpi2Rx, kReqSpi2Tx);
  scs.set_irq_lines([this](unsigned word) {
    sync_dma();
    return dma.lines(word);
  });
  bus.attach(kRccBase, 0x400, &rcc);
  attach_gated(kPwrBase, 0x400, pwr, kGatePwr, "PWR (clock disabled in RCC_APB1ENR1)");
  attach_gated(kGpioBase, 3 * kGpioPortStride, gpio, kGateGpioA, "GPIO (clock disabled in RCC_AHB2ENR)");
  attach_gated(kSpi1Base, 0x400, spi1, kGateSpi1, "SPI1 (clock disabled in RCC_APB2ENR)");
  attach_gated(kSpi2Base, 0x400, spi2, kGateSpi2, "SPI2 (clock disabled in RCC_APB1ENR1)");
  attach_gated(kDma1Base, 0x400, dma, kGateDma1, "DMA1 (clock disabled in RCC_AHB1ENR)");
  attach_gated(kDmamuxBase, 0x400, dmamux, kGateDmamux, "DMAMUX1 (clock disabled in RCC_AHB1ENR)");
  attach_gated(kCrcBase, 0x400, crc, kGateCrc, "CRC (clock disabled in RCC_AHB1ENR)");
  attach_gated(kFdcanBase, kFdcanWindow, can, kGateFdcan, "FDCAN1 (clock disabled in RCC_APB1ENR1)");
  attach_gated(kFdcanRamBase, kFdcanRamBytes, can_ram, kGateFdcan, "FDCAN1 RAM (clock disabled in RCC_APB1ENR1)");
  bus.attach(kIwdgBase, 0x400, &iwdg);
  bus.attach(kFlashCtrlBase, 0x400, &flash_ctrl);
  bus.attach(kScsBase, 0x1000, &scs);
  bus.attach(kDwtBase, 0x1000, &dwt);
}

void Board::attach_gated(uint32_t base, uint32_t size, Peripheral &p, ClockGate gate, const char *name) {
  std::function<bool(uint32_t)> on;
  if (base == kGpioBase) {  // one window for three ports, one enable bit each
    on = [this](uint32_t offset) {
      const unsigned port = offset / kGpioPortStride;
      return rcc.enabled(ClockGate{0x4C, port});
    };
  } else {
    on = [this, gate](uint32_t) { return rcc.enabled(gate); };
  }
  gates_.push_back(std::make_unique<GatedPeripheral>(p, std::move(on), name));
  bus.attach(base, size, gates_.back().get());
}

void Board::power_on_sensors(const FootConfig &physical) {
  imu_sole.power_on();
  imu_shank.power_on();
  adc.set_calibration(physical.calibration, physical.bridge_offset);
  adc.power_on();
}

void Board::system_reset() {
  spi1.advance();
  spi2.advance();
  bus.reset_all();
  // Every pin is an input after reset: chip selects float high (board pull-ups), which ends
  // any transaction in flight; the ADC's SYNC/RESET line is pulled up too.
  pins_changed(Port::a, 0xFFFF, gpio.levels(Port::a));
  pins_changed(Port::b, 0xFFFF, gpio.levels(Port::b));
}

SpiSlave *Board::spi1_selected() {
  if (cs_sole_low_ && cs_shank_low_) {
    ++cs_conflicts_;  // both drive MISO: what the master reads is garbage
    return nullptr;
  }
  if (cs_sole_low_) return &imu_sole;
  if (cs_shank_low_) return &imu_shank;
  return nullptr;
}

void Board::pins_changed(Port port, uint16_t changed, uint16_t levels) {
  // Bytes still shifting finish with the chip-select state they started with.
  spi1.advance();
  spi2.advance();
  const uint64_t now = clock.cycles;
  auto edge = [&](unsigned pin, bool &low_state, SpiSlave &slave) {
    if (!((changed >> pin) & 1u)) return;
    const bool low = !((levels >> pin) & 1u);
    if (low == low_state) return;
    low_state = low;
    if (low) {
      slave.select(now);
    } else {
      slave.deselect(now);
    }
  };
  if (port == Port::a) {
    edge(kPinSoleCs, cs_sole_low_, imu_sole);
    edge(kPinShankCs, cs_shank_low_, imu_shank);
  } else if (port == Port::b) {
    edge(kPinAdcCs, cs_adc_low_, adc);
    if ((changed >> kPinAdcSync) & 1u) adc.sync_reset_pin((levels >> kPinAdcSync) & 1u, now);
  }
}

uint64_t Board::spi_protocol_errors() const {
  return imu_sole.mode_errors() + imu_sole.sck_violations() + imu_shank.mode_errors() + imu_shank.sck_violations() +
         adc.mode_errors() + cs_conflicts_;
}

uint64_t Board::next_wake_cycle() const {
  uint64_t wake = scs.systick_const().next_interrupt_cycle();
  if (scs.irq_enabled(kIrqFdcan1It0)) wake = std::min(wake, can.next_line_event(0));
  if (scs.irq_enabled(kIrqFdcan1It1)) wake = std::min(wake, can.next_line_event(1));
  return std::max(wake, clock.cycles);
}

}  // namespace sf::emu

namespace sf::emu {

void Board::sync_dma() {
  if (spi1.dma_requests_enabled()) spi1.advance();
  if (spi2.dma_requests_enabled()) spi2.advance();
}

void Board::serve_dma() {
  sync_dma();
  spi1.serve_dma();
  spi2.serve_dma();
}

uint64_t Board::dma_event_cycle() {
  sync_dma();
  return std::min(spi1.next_dma_event(), spi2.next_dma_event());
}

bool Board::dma_irq_enabled() const {
  for (unsigned i = 0; i < kDmaChannels; ++i) {
    if (scs.irq_enabled(Dma::irq(i))) return true;
  }
  return false;
}

uint64_t Board::next_event_cycle() { return dma_irq_enabled() ? dma_event_cycle() : UINT64_MAX; }

bool Board::wake_pending() {
  // With no DMA IRQ enabled no line can matter: do not advance the DMA buses here, so that
  // the sleep loop's stops (which follow the lockstep quantum) never reorder SPI bytes.
  return dma_irq_enabled() ? scs.enabled_irq_pending() : scs.enabled_irq_latched();
}

}  // namespace sf::emu
