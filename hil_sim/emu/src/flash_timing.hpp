// Flash read timing of the STM32G474 as the core sees it (the silicon cycle model, opt-in:
// FootMcu::Options::silicon_timing, `sf_emu_run --cycle-model silicon`).
//
// RM0440 (STM32G4 reference manual), "Embedded flash memory", read access latency and the
// ART accelerator: the flash is read 64 bits (a double word) at a time; an access takes
// FLASH_ACR.LATENCY wait states (4 at 170 MHz in range 1 boost mode, the firmware's
// setting: firmware/hal/stm32g4/system.c). PRFTEN: the prefetch buffer reads the next
// sequential double word while the core executes the current one, so sequential code stalls
// only when it consumes a double word faster than the flash delivers one (LATENCY + 1 cycles).
// ICEN: an instruction cache of 32 lines of 4 x 64 bits (1 KiB); a fetch that misses it costs
// the wait states and the line is kept, the least recently used line replaced. DCEN: a data
// cache of 8 lines of 4 x 64 bits (256 B) for the D-Code bus (literal pools). ICRST / DCRST
// (with the cache disabled) empty the caches. A taken branch, exception entry or return to a
// line not in the cache pays the full LATENCY (the prefetch cannot know the target).
//
// Modelled here per translated block, not per fetch: the block's double words are checked
// against the cache lines once per execution (a tag compare per 32-byte line), with the
// cycles the core spends on each double word decoded once per block. Simplifications: the
// whole 32-byte line counts as cached after a miss in it (the words of that line the block
// did not reach are then optimistically hits); the core's own 3-word prefetch buffer is not
// modelled beyond the one double word the ART prefetches; D-Code reads other than literal
// loads (constant tables read through a register) are not seen and cost no wait states.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace sf::emu {

class FlashTiming {
 public:
  static constexpr uint32_t kWordBytes = 8;  // one flash read: 64 bits
  static constexpr uint32_t kLineWords = 4;  // a cache line: 4 x 64 bits
  static constexpr unsigned kICacheLines = 32;
  static constexpr unsigned kDCacheLines = 8;

  // From FLASH_ACR: LATENCY (bits 3:0), PRFTEN (8), ICEN (9), DCEN (10), ICRST (11), DCRST (12).
  void configure(uint32_t acr);
  void invalidate();  // reset: both caches empty, no prefetched word

  // Flash offsets: 0 .. 512 KiB (the G474's flash). Wait states of fetching the double words [first_word, first_word +
  // count) (word index = flash offset / 8), the core spending exec_cycles[i] cycles on word i. `sequential`: the block
  // follows the previous one without a branch (the prefetch may have its first word).
  uint32_t fetch(uint32_t first_word, uint32_t count, const uint8_t *exec_cycles, bool sequential);
  // Wait states of a D-Code read of flash at `offset` (a literal load).
  uint32_t data_read(uint32_t offset);

  uint32_t latency() const { return latency_; }

 private:
  static constexpr uint32_t kFlashLines = 512 * 1024 / (kWordBytes * kLineWords);
  template <unsigned N>
  struct Cache {  // fully associative, least recently used line replaced
    std::vector<uint8_t> slot_of = std::vector<uint8_t>(kFlashLines, 0);  // line -> slot + 1
    std::array<uint32_t, N> tag{};
    std::array<uint32_t, N> used{};  // 0: empty
    uint32_t now = 0;
    bool access(uint32_t line);  // true on a hit; a miss fills the line (line < kFlashLines)
    void clear();
  };
  uint32_t latency_ = 0;
  bool prefetch_ = false, icache_on_ = false, dcache_on_ = false;
  Cache<kICacheLines> icache_;
  Cache<kDCacheLines> dcache_;
  uint32_t last_word_ = ~0u;  // the double word the core was executing at the last block's end
  uint32_t last_exec_ = 0;    // cycles the core spent on it
};

}  // namespace sf::emu
