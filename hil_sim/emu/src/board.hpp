// The foot controller board of firmware/BOARD.md around the core: the peripheral models on
// the MMIO bus (behind their RCC clock gates), the two MPU-9250s on SPI1 with chip selects
// PA4 (sole) and PA3 (shank), the ADS131M06 on SPI2 with CS PB12, DRDY PB11 and SYNC/RESET
// PB10, FDCAN1 on PA11/PA12, and DMA1 + DMAMUX1 serving the SPIs' DMA requests.
#pragma once

#include <deque>
#include <memory>

#include "ads131m06.hpp"
#include "config_page.hpp"
#include "crc_unit.hpp"
#include "dma.hpp"
#include "dmamux.hpp"
#include "fdcan.hpp"
#include "flash_ctrl.hpp"
#include "gpio.hpp"
#include "iwdg.hpp"
#include "mmio.hpp"
#include "mpu9250.hpp"
#include "pwr.hpp"
#include "rcc.hpp"
#include "scs.hpp"
#include "spi.hpp"

namespace sf::emu {

class Board {
 public:
  // flash: the core's flash array (the FLASH controller programs it); reset_request: the
  // firmware asked for a system reset (SCB AIRCR).
  Board(VirtualClock &clock, std::vector<uint8_t> &flash, uint64_t seed, double noise_scale, bool report_unmodelled,
        const uint32_t &block_pc, std::function<void(uint32_t, uint32_t)> flash_changed,
        std::function<void()> reset_request);

  void power_on_sensors(const FootConfig &physical);
  void system_reset();  // every peripheral to its reset state (sensors keep theirs)
  // Earliest cycle >= now at which `wfi` wakes (UINT64_MAX: nothing enabled can wake it).
  uint64_t next_wake_cycle() const;
  // While sleeping: the next cycle at which a DMA request can assert an interrupt line that
  // is enabled in the NVIC (an SPI byte completing with DMA requests on; UINT64_MAX: none).
  // SPI and DMA are lazy, so the sleep loop stops there and asks wake_pending().
  uint64_t next_event_cycle();
  // An interrupt enabled in the NVIC is pending now (DMA channel lines, ISPR).
  bool wake_pending();
  uint64_t spi_protocol_errors() const;

  VirtualClock &clock;
  UnmodelledLog log;
  MmioBus bus;
  Rcc rcc;
  Pwr pwr;
  Gpio gpio;
  Spi spi1, spi2;
  DmaMux dmamux;
  Dma dma;
  CrcUnit crc;
  FdCanRam can_ram;
  FdCan can;
  Iwdg iwdg;
  FlashCtrl flash_ctrl;
  Scs scs;
  Dwt dwt;
  Mpu9250 imu_sole, imu_shank;
  Ads131m06 adc;
  Prng spi_noise;

 private:
  void pins_changed(Port port, uint16_t changed, uint16_t levels);
  void attach_gated(uint32_t base, uint32_t size, Peripheral &p, ClockGate gate, const char *name);
  SpiSlave *spi1_selected();
  void sync_dma();             // SPIs with DMA requests on: complete their bytes up to now
  void serve_dma();            // a DMA channel was enabled or re-routed
  uint64_t dma_event_cycle();  // next SPI byte completion with DMA requests on
  bool dma_irq_enabled() const;

  bool cs_sole_low_ = false, cs_shank_low_ = false, cs_adc_low_ = false;
  uint64_t cs_conflicts_ = 0;
  std::vector<std::unique_ptr<GatedPeripheral>> gates_;
};

}  // namespace sf::emu
