// Embedded flash controller (RM0440 3.7), dual-bank mode as shipped (2 KiB pages, 128 per
// bank): KEYR unlock sequence, page erase (PER, PNB, BKER, STRT), double-word programming
// (PG, two 32-bit stores to an 8-byte aligned address), BSY for the operation's duration,
// EOP when EOPIE is set, and the error flags PROGERR, WRPERR, PGAERR, SIZERR, PGSERR.
// Stores the core makes into flash arrive here (Core maps flash read-only). Polling SR twice
// in a spin (a few cycles apart) with no change while BSY stalls the core until the
// operation ends (see spi.hpp); reads far apart (a background erase polled once per loop
// pass) see BSY for the operation's 22 ms, while the core runs on: the firmware runs from
// bank 1 and erases only bank 2 (read-while-write). Not modelled: the stall of a core read
// of the bank being erased (the firmware reads no bank-2 address until the erase is done).
// Power cuts: an erase or double-word program still running when the power goes leaves that
// page or double word undefined (bytes from a seeded PRNG), the rest of the flash intact; a
// cut can be armed at the Nth operation (it happens while that operation runs).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "mmio.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

constexpr uint32_t kFlashCtrlBase = 0x40022000;

class FlashCtrl : public WordPeripheral {
 public:
  // changed(address, size): flash bytes were erased or programmed.
  FlashCtrl(VirtualClock &clock, std::vector<uint8_t> &flash, std::function<void(uint32_t, uint32_t)> changed)
      : clock_(clock), flash_(flash), changed_(std::move(changed)) {}
  const char *name() const override { return "FLASH"; }
  void reset() override;
  void store(uint32_t address, unsigned size, uint32_t value);
  uint64_t erases() const { return erases_; }
  uint64_t programs() const { return programs_; }
  uint64_t stalls() const { return stalls_; }  // SR spins that waited an operation out
  // The power goes: a running operation leaves its bytes undefined (true if one ran).
  bool power_cut(uint64_t seed);
  // Arms a cut at the nth erase or program from now (0: disarm); cut_hook runs when it starts.
  void cut_at_operation(uint64_t n, std::function<void()> cut_hook);
  uint64_t operations() const { return erases_ + programs_; }
  uint64_t cuts_in_operation() const { return cuts_in_operation_; }
  uint32_t latency() const { return acr_ & 0xFu; }
  const uint32_t &acr() const { return acr_; }  // FLASH_ACR, read by the silicon cycle model

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  bool busy() const { return clock_.cycles < busy_until_; }
  void start_erase();
  void finish_ok(uint64_t duration_cycles);
  void started(uint32_t offset, uint32_t bytes);  // an operation on these bytes began

  VirtualClock &clock_;
  std::vector<uint8_t> &flash_;
  uint32_t last_sr_ = 0xFFFFFFFFu;
  uint64_t last_sr_cycles_ = 0;
  uint64_t stalls_ = 0;
  std::function<void(uint32_t, uint32_t)> changed_;
  uint32_t acr_ = 0x600, cr_ = 0xC0000000u, sr_ = 0, optr_ = 0xFFEFF8AAu;
  int key_step_ = 0;
  bool key_error_ = false;  // a wrong key locks CR until the next reset
  uint64_t busy_until_ = 0;
  bool first_word_pending_ = false;
  uint32_t pending_address_ = 0, pending_word_ = 0;
  uint64_t erases_ = 0, programs_ = 0;
  uint32_t op_offset_ = 0, op_bytes_ = 0;  // the last operation's bytes (running while busy())
  uint64_t cut_at_ = 0, cut_base_ = 0, cuts_in_operation_ = 0;
  std::function<void()> cut_hook_;
};

}  // namespace sf::emu
