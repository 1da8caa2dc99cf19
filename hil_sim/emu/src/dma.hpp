// DMA1 (RM0440 13): eight channels, each served by the peripheral request its DMAMUX1
// channel routes to it (dmamux.hpp). Modelled transfers: SPI1/SPI2 data register <-> memory,
// 8-bit items, one item per request, done at the cycle the request is raised (no arbitration
// latency): a received byte is stored when it completes, the TX FIFO is refilled while TXE.
// Memory side: flash (read) and SRAM (read/write) of the core; any other memory address is a
// bus error (TEIF, EN cleared by hardware, as on silicon). Configurations the model does not
// implement (CPAR not the DR of the requesting SPI, wrong DIR, PINC, MEM2MEM, 16/32-bit
// items, other request IDs) are reported as unmodelled and end the channel with TEIF:
// never a silent no-op.
//
// Interrupt line of channel x = TCIFx & TCIE | HTIFx & HTIE | TEIFx & TEIE (NVIC IRQ 11..17
// for channels 1..7, 96 for channel 8); a rising line pends the IRQ in the NVIC.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "dmamux.hpp"
#include "mmio.hpp"
#include "spi.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

constexpr uint32_t kDma1Base = 0x40020000;
constexpr unsigned kDmaChannels = 8;

class Dma : public WordPeripheral, public SpiDmaTarget {
 public:
  struct Hooks {
    std::function<void()> sync;               // bring the requesting peripherals up to now
    std::function<void()> requests_may_flow;  // a channel was enabled: re-raise requests
    std::function<void(unsigned irq)> line_rose;
    std::function<uint64_t()> next_event;  // next cycle a request can arrive (poll stall)
    std::function<bool()> clocked;         // DMA1EN and DMAMUX1EN set in RCC_AHB1ENR
  };
  Dma(VirtualClock &clock, const DmaMux &mux, UnmodelledLog &log, const uint32_t &pc, Hooks hooks)
      : clock_(clock), mux_(mux), log_(log), pc_(pc), hooks_(std::move(hooks)) {}
  const char *name() const override { return "DMA1"; }
  void reset() override;

  // The core's memories (flash read-only); until set, every memory access is a bus error.
  void set_memory(const std::vector<uint8_t> *flash, std::vector<uint8_t> *sram) {
    flash_ = flash;
    sram_ = sram;
  }
  // Channel interrupt lines asserted now, as NVIC ISPR word `word` (IRQs 32 word .. +31).
  uint32_t lines(unsigned word) const;
  static unsigned irq(unsigned channel_index) { return channel_index < 7 ? 11 + channel_index : 96; }

  bool peripheral_to_memory(unsigned request, uint32_t dr_address, uint8_t byte) override;
  bool memory_to_peripheral(unsigned request, uint32_t dr_address, uint8_t &byte) override;

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  struct Channel {
    uint32_t ccr = 0, cndtr = 0, cpar = 0, cmar = 0;
    uint32_t reload = 0;  // CNDTR at enable: CIRC reload value, HTIF at half of it
    uint32_t moved = 0;   // items since enable (or the last circular reload)
  };
  Channel *routed(unsigned request, unsigned &index);
  bool peripheral_ok(unsigned index, uint32_t dr_address, bool to_memory);
  void item_done(unsigned index);
  void raise(unsigned index, uint32_t flags);  // flags: bit 0 GIF .. bit 3 TEIF
  void transfer_error(unsigned index);
  bool line(unsigned index) const;
  uint32_t memory_address(const Channel &c) const;
  bool memory_read(uint32_t address, uint8_t &byte) const;
  bool memory_write(uint32_t address, uint8_t byte);
  void write_ccr(unsigned index, uint32_t value);
  void report(uint32_t address, uint32_t value, bool write, const char *what);

  VirtualClock &clock_;
  const DmaMux &mux_;
  UnmodelledLog &log_;
  const uint32_t &pc_;
  Hooks hooks_;
  const std::vector<uint8_t> *flash_ = nullptr;
  std::vector<uint8_t> *sram_ = nullptr;
  std::array<Channel, kDmaChannels> ch_{};
  uint32_t isr_ = 0;  // GIF/TCIF/HTIF/TEIF per channel
  uint32_t last_isr_ = 0xFFFFFFFFu;
};

}  // namespace sf::emu
