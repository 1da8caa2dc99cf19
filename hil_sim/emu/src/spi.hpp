// SPI1/SPI2 in master mode (RM0440 39): 8-bit frames through the 32-bit TX and RX FIFOs,
// with the flags a polling driver waits on (TXE, RXNE with FRXTH, BSY, FRLVL/FTLVL, OVR,
// MODF). A byte takes 8 SCK periods of virtual time (SCK = PCLK / 2^(BR+1)); it reaches the
// slave whose chip select is low when the byte completes. Evaluated lazily at each register
// access and before every chip-select change.
//
// Poll loops: when SR is read twice in a row with the same value while a byte is shifting,
// the firmware is spinning on it; the read then stalls the core until the byte completes
// (the virtual clock jumps there), which is what the spin would have cost, without
// emulating each iteration.
//
// DMA (CR2 RXDMAEN/TXDMAEN): while RXNE the RX request hands the oldest received byte to the
// DMA channel routed to it (at the byte's completion cycle); while TXE (at most 2 of 4 bytes
// in the TX FIFO) the TX request takes the next byte from the DMA. Without those bits the
// polled behaviour is unchanged.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>

#include "mmio.hpp"
#include "prng.hpp"
#include "spi_slave.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

constexpr uint32_t kSpi1Base = 0x40013000;
constexpr uint32_t kSpi2Base = 0x40003800;

// The DMA controller as an SPI's requests see it (one 8-bit item per request).
class SpiDmaTarget {
 public:
  virtual ~SpiDmaTarget() = default;
  // RX request: true if an enabled channel routed to `request` took `byte` from the DR at
  // `dr_address` (it leaves the RX FIFO), false if none is ready (the byte stays).
  virtual bool peripheral_to_memory(unsigned request, uint32_t dr_address, uint8_t byte) = 0;
  // TX request: true with the byte a channel wrote to the DR, false if none is ready.
  virtual bool memory_to_peripheral(unsigned request, uint32_t dr_address, uint8_t &byte) = 0;
};

class Spi : public Peripheral {
 public:
  // selected: the slave whose chip select is low now (nullptr if none); wired: SCK, MISO and
  // MOSI are routed to this SPI (GPIO alternate function), otherwise MISO reads 0xFF.
  Spi(const char *name, uint32_t base, VirtualClock &clock, std::function<SpiSlave *()> selected,
      std::function<bool()> wired, UnmodelledLog &log, const uint32_t &pc)
      : name_(name),
        base_(base),
        clock_(clock),
        selected_(std::move(selected)),
        wired_(std::move(wired)),
        log_(log),
        pc_(pc) {}
  const char *name() const override { return name_; }
  bool read(uint32_t offset, unsigned size, uint32_t &value) override;
  bool write(uint32_t offset, unsigned size, uint32_t value) override;
  void reset() override;

  void advance();  // complete the bytes whose time has come
  void set_bit_error_rate(double per_bit) { bit_error_rate_ = per_bit; }
  void set_noise(Prng *prng) { prng_ = prng; }
  uint64_t bytes() const { return bytes_; }
  uint64_t bit_errors() const { return bit_errors_; }
  // DMA requests of this SPI (DMAMUX request IDs) go to `dma`.
  void set_dma(SpiDmaTarget *dma, unsigned rx_request, unsigned tx_request) {
    dma_ = dma;
    rx_request_ = rx_request;
    tx_request_ = tx_request;
  }
  bool dma_requests_enabled() const { return dma_ && (cr2_ & 3u); }
  // Serve the requests raised now (a DMA channel was enabled or re-routed).
  void serve_dma() { serve_dma(clock_.cycles); }
  // Completion cycle of the byte shifting while DMA requests are enabled (UINT64_MAX if none).
  uint64_t next_dma_event() const { return dma_requests_enabled() && busy_ ? done_at_ : UINT64_MAX; }

 private:
  bool enabled() const { return (cr1_ & (1u << 6)) != 0; }
  uint64_t byte_cycles() const { return 8ull << (((cr1_ >> 3) & 7u) + 1); }
  void start_next(uint64_t at);
  void serve_dma(uint64_t at);
  uint32_t status();
  void write_cr1(uint32_t value);
  void report(uint32_t offset, unsigned size, uint32_t value, bool write);

  const char *name_;
  uint32_t base_;
  VirtualClock &clock_;
  std::function<SpiSlave *()> selected_;
  std::function<bool()> wired_;
  UnmodelledLog &log_;
  const uint32_t &pc_;
  uint32_t cr1_ = 0, cr2_ = 0x0700, crcpr_ = 7;
  std::deque<uint8_t> tx_, rx_;
  bool busy_ = false;
  uint8_t shifting_ = 0;
  uint64_t done_at_ = 0;
  bool ovr_ = false, modf_ = false, ovr_seen_in_sr_ = false;
  uint32_t last_sr_ = 0xFFFFFFFFu;
  double bit_error_rate_ = 0.0;
  Prng *prng_ = nullptr;
  uint64_t bytes_ = 0, bit_errors_ = 0;
  SpiDmaTarget *dma_ = nullptr;
  unsigned rx_request_ = 0, tx_request_ = 0;
};

}  // namespace sf::emu
