// DMAMUX1 (RM0440 14): routes a peripheral's DMA request line to a DMA channel. Channel x
// (CxCR at 4x, x = 0..15) drives DMA1 channel x + 1 for x < 8 and DMA2 for x >= 8. Only the
// request routing (DMAREQ_ID) is modelled; synchronisation, event generation, the request
// generators and their overrun interrupts are not: a non-zero write to those bits or
// registers is reported as unmodelled, and the status registers read 0.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "mmio.hpp"

namespace sf::emu {

constexpr uint32_t kDmamuxBase = 0x40020800;
constexpr unsigned kDmamuxChannels = 16;
// Request IDs (RM0440 table 91) of the requests the board's peripherals raise.
constexpr unsigned kReqSpi1Rx = 10, kReqSpi1Tx = 11, kReqSpi2Rx = 12, kReqSpi2Tx = 13;

class DmaMux : public WordPeripheral {
 public:
  // routing_changed: called after a CxCR write (a request may now reach an enabled channel).
  DmaMux(UnmodelledLog &log, const uint32_t &pc, std::function<void()> routing_changed)
      : log_(log), pc_(pc), routing_changed_(std::move(routing_changed)) {}
  const char *name() const override { return "DMAMUX1"; }
  void reset() override;

  // DMAREQ_ID of DMAMUX channel x (0: no request).
  unsigned request(unsigned channel) const { return ccr_[channel] & 0x7Fu; }

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  void report(uint32_t offset, uint32_t value);

  UnmodelledLog &log_;
  const uint32_t &pc_;
  std::function<void()> routing_changed_;
  std::array<uint32_t, kDmamuxChannels> ccr_{};
  std::array<uint32_t, 4> rgcr_{};
};

}  // namespace sf::emu
