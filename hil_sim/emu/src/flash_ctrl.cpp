#include "flash_ctrl.hpp"

#include <cstring>

#include "core.hpp"
#include "prng.hpp"

namespace sf::emu {

namespace {
constexpr uint32_t kPageBytes = 2048;
constexpr uint32_t kBankBytes = kFlashSize / 2;
constexpr uint32_t kCrPg = 1u << 0, kCrPer = 1u << 1, kCrBker = 1u << 11, kCrStrt = 1u << 16;
constexpr uint32_t kCrEopie = 1u << 24, kCrOptlock = 1u << 30, kCrLock = 1u << 31;
constexpr uint32_t kSrEop = 1u << 0, kSrProgerr = 1u << 3, kSrWrperr = 1u << 4, kSrPgaerr = 1u << 5,
                   kSrSizerr = 1u << 6, kSrPgserr = 1u << 7;
constexpr uint32_t kSrErrors = 0xC3FAu;
// Datasheet typical times: page erase 22 ms, double-word program 82 us.
constexpr uint64_t kEraseCycles = kCoreHz / 1000 * 22;
constexpr uint64_t kProgramCycles = kCoreHz / 1000000 * 82;
// Two SR reads at most this far apart are a poll loop (one iteration is a few cycles; a
// loop pass of the firmware is thousands).
constexpr uint64_t kPollSpinCycles = 200;
}  // namespace

void FlashCtrl::reset() {
  acr_ = 0x600;
  cr_ = kCrLock | kCrOptlock;
  sr_ = 0;
  key_step_ = 0;
  key_error_ = false;
  busy_until_ = 0;
  first_word_pending_ = false;
}

void FlashCtrl::finish_ok(uint64_t duration_cycles) {
  busy_until_ = clock_.cycles + duration_cycles;
  if (cr_ & kCrEopie) sr_ |= kSrEop;  // EOP is only set with the interrupt enabled (RM0440)
}

void FlashCtrl::started(uint32_t offset, uint32_t bytes) {
  op_offset_ = offset;
  op_bytes_ = bytes;
  if (cut_at_ != 0 && operations() - cut_base_ == cut_at_) {
    cut_at_ = 0;
    if (cut_hook_) cut_hook_();
  }
}

bool FlashCtrl::power_cut(uint64_t seed) {
  first_word_pending_ = false;
  if (!busy() || op_bytes_ == 0) return false;
  Prng prng(seed ^ (operations() * 0x9E3779B97F4A7C15ull));
  for (uint32_t i = 0; i < op_bytes_; ++i) flash_[op_offset_ + i] = static_cast<uint8_t>(prng.next() >> 56);
  changed_(kFlashBase + op_offset_, op_bytes_);
  busy_until_ = 0;
  ++cuts_in_operation_;
  return true;
}

void FlashCtrl::cut_at_operation(uint64_t n, std::function<void()> cut_hook) {
  cut_at_ = n;
  cut_base_ = operations();
  cut_hook_ = std::move(cut_hook);
}

void FlashCtrl::start_erase() {
  if (busy() || (sr_ & kSrErrors)) {
    sr_ |= kSrPgserr;
    return;
  }
  const uint32_t page = (cr_ >> 3) & 0x7Fu;
  const uint32_t offset = ((cr_ & kCrBker) ? kBankBytes : 0) + page * kPageBytes;
  std::memset(flash_.data() + offset, 0xFF, kPageBytes);
  ++erases_;
  changed_(kFlashBase + offset, kPageBytes);
  finish_ok(kEraseCycles);
  started(offset, kPageBytes);
}

void FlashCtrl::store(uint32_t address, unsigned size, uint32_t value) {
  last_sr_ = 0xFFFFFFFFu;
  if (!(cr_ & kCrPg) || (cr_ & kCrLock) || busy()) {
    sr_ |= (cr_ & kCrLock) ? kSrWrperr : kSrPgserr;
    return;
  }
  if (size != 4) {
    sr_ |= kSrSizerr;
    return;
  }
  if (!first_word_pending_) {
    if (address & 7u) {
      sr_ |= kSrPgaerr;
      return;
    }
    first_word_pending_ = true;
    pending_address_ = address;
    pending_word_ = value;
    return;
  }
  first_word_pending_ = false;
  if (address != pending_address_ + 4) {
    sr_ |= kSrPgaerr;
    return;
  }
  const uint32_t offset = pending_address_ - kFlashBase;
  uint32_t old[2];
  std::memcpy(old, flash_.data() + offset, 8);
  if (old[0] != 0xFFFFFFFFu || old[1] != 0xFFFFFFFFu) {
    sr_ |= kSrProgerr;  // the double word was not erased
    return;
  }
  const uint32_t words[2] = {pending_word_, value};
  std::memcpy(flash_.data() + offset, words, 8);
  ++programs_;
  changed_(pending_address_, 8);
  finish_ok(kProgramCycles);
  started(offset, 8);
}

bool FlashCtrl::read_word(uint32_t off, uint32_t &v) {
  if (off != 0x10) last_sr_ = 0xFFFFFFFFu;
  switch (off) {
    case 0x00: v = acr_; return true;
    case 0x04:
    case 0x08:
    case 0x0C: v = 0; return true;  // key registers are write-only
    case 0x10: {
      v = sr_ | (busy() ? 1u << 16 : 0u);
      // Only a spin (two reads a few cycles apart) stalls to the end: a driver that looks
      // once per loop pass (an erase running in the background) sees BSY until it is done.
      const bool spinning = clock_.cycles - last_sr_cycles_ <= kPollSpinCycles;
      if (v == last_sr_ && busy() && spinning) {
        ++stalls_;
        clock_.cycles = busy_until_;
        v = sr_;
      }
      last_sr_ = v;
      last_sr_cycles_ = clock_.cycles;
      return true;
    }
    case 0x14: v = cr_; return true;
    case 0x18: v = 0; return true;  // ECCR: no ECC errors
    case 0x20: v = optr_; return true;
    default: return false;
  }
}

bool FlashCtrl::write_word(uint32_t off, uint32_t v) {
  last_sr_ = 0xFFFFFFFFu;
  switch (off) {
    case 0x00: acr_ = v & 0x0007F70Fu; return true;
    case 0x04: return true;  // PDKEYR: power-down is not used
    case 0x08:
      if (key_error_ || !(cr_ & kCrLock)) return true;
      if (key_step_ == 0 && v == 0x45670123u) {
        key_step_ = 1;
      } else if (key_step_ == 1 && v == 0xCDEF89ABu) {
        key_step_ = 0;
        cr_ &= ~kCrLock;
      } else {
        key_error_ = true;  // silicon raises a bus error and keeps CR locked until reset
        key_step_ = 0;
      }
      return true;
    case 0x0C: return true;                                      // OPTKEYR: option bytes are not reprogrammed
    case 0x10: sr_ &= ~(v & (kSrErrors | kSrEop)); return true;  // write 1 to clear
    case 0x14:
      if (cr_ & kCrLock) return true;  // locked: CR ignores writes
      cr_ = (v & ~kCrStrt) | (cr_ & kCrOptlock);
      if ((v & kCrLock)) cr_ |= kCrLock;
      if (!(cr_ & kCrPg)) first_word_pending_ = false;
      if ((v & kCrStrt) && (v & kCrPer)) start_erase();
      return true;
    default: return false;
  }
}

}  // namespace sf::emu
