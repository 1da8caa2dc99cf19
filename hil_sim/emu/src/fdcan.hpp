// FDCAN1 (RM0440 44) with the G4's fixed message RAM layout at 0x4000_A400: 28 standard and
// 8 extended filter elements, RX FIFO 0 and 1 (3 elements of 18 words each, fill level, get
// and put index, full and message-lost flags, blocking or overwrite mode), TX event FIFO, and
// 3 TX buffers used as FIFO or priority queue. Protected configuration (CCE/INIT), interrupt
// flags and lines, timestamp counter, bit timing. A transmitted frame leaves after its wire
// time at the configured bit rates (the bus model adds arbitration and other nodes' traffic).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "mmio.hpp"
#include "sf/emu/foot_mcu.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

constexpr uint32_t kFdcanBase = 0x40006400;
constexpr uint32_t kFdcanWindow = 0x104;  // registers + FDCAN_CONFIG.CKDIV at +0x100
constexpr uint32_t kFdcanRamBase = 0x4000A400;
constexpr uint32_t kFdcanRamBytes = 0x350;

class FdCanRam : public Peripheral {
 public:
  const char *name() const override { return "FDCAN1 message RAM"; }
  bool read(uint32_t offset, unsigned size, uint32_t &value) override;
  bool write(uint32_t offset, unsigned size, uint32_t value) override;
  void reset() override {}  // SRAM content is kept over a reset (undefined on silicon)
  uint32_t word(uint32_t offset) const;
  void set_word(uint32_t offset, uint32_t value);

 private:
  std::array<uint8_t, kFdcanRamBytes> bytes_{};
};

class FdCan : public WordPeripheral {
 public:
  FdCan(const VirtualClock &clock, FdCanRam &ram) : clock_(clock), ram_(ram) { reset(); }
  const char *name() const override { return "FDCAN1"; }
  void reset() override;

  // Frames for this node, delivered into the RX FIFOs at their time (lazily, in order).
  void push_rx(const CanFdFrame &frame);
  // Completes transmissions and receptions due by now (also done at every register access);
  // transmitted frames are appended to tx_out.
  void advance();
  std::deque<CanFdFrame> tx_out;
  // Interrupt line n (0 or 1) asserted now.
  bool line_active(unsigned line) const;
  // Earliest cycle at which an event would assert an enabled interrupt line (UINT64_MAX: none).
  uint64_t next_line_event(unsigned line) const;
  double nominal_bitrate() const;
  double data_bitrate() const;

  uint64_t rx_frames = 0, rx_lost = 0, rx_rejected = 0, tx_frames = 0;

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  struct RxFifo {
    unsigned fill = 0, get = 0, put = 0;
  };
  bool configurable() const { return (cccr_ & 3u) == 3u; }               // INIT and CCE
  bool online() const { return !(cccr_ & 1u) && !(cccr_ & (1u << 5)); }  // not INIT, not MON
  void receive(const CanFdFrame &frame);
  void store(unsigned fifo, const CanFdFrame &frame, unsigned filter_index, bool matched);
  uint64_t frame_cycles(uint32_t t1, unsigned len) const;
  void start_tx(uint64_t at);
  void finish_tx();
  uint32_t rxfs(unsigned fifo) const;
  uint32_t txfqs() const;
  void ack_rx(unsigned fifo, unsigned index);
  uint32_t timestamp() const;
  unsigned group_of(unsigned ir_bit) const;

  const VirtualClock &clock_;
  FdCanRam &ram_;
  uint32_t cccr_ = 1, nbtp_ = 0, dbtp_ = 0, test_ = 0, rwd_ = 0, tdcr_ = 0, tscc_ = 0, tocc_ = 0;
  uint32_t ir_ = 0, ie_ = 0, ils_ = 0, ile_ = 0, rxgfc_ = 0, xidam_ = 0, txbc_ = 0, ckdiv_ = 0;
  uint32_t txbrp_ = 0, txbto_ = 0, txbcf_ = 0, txbtie_ = 0, txbcie_ = 0, tsc_anchor_ = 0;
  std::array<RxFifo, 2> rx_{};
  std::deque<unsigned> tx_order_;  // TXBAR requests in order (FIFO mode)
  int tx_active_ = -1;             // buffer on the wire
  uint64_t tx_done_at_ = 0;
  uint64_t tx_idle_at_ = 0;  // the controller's wire is free from here
  unsigned tx_put_ = 0;
  unsigned tef_fill_ = 0, tef_get_ = 0, tef_put_ = 0;
  bool tef_lost_ = false;
  std::deque<CanFdFrame> arrivals_;
};

}  // namespace sf::emu
