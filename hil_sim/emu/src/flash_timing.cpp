#include "flash_timing.hpp"

namespace sf::emu {

template <unsigned N>
bool FlashTiming::Cache<N>::access(uint32_t line) {
  ++now;
  if (const uint8_t slot = slot_of[line]; slot != 0) {  // the tag check, by table
    used[slot - 1] = now;
    return true;
  }
  unsigned victim = 0;
  for (unsigned i = 1; i < N; ++i) {
    if (used[i] < used[victim]) victim = i;
  }
  if (used[victim] != 0) slot_of[tag[victim]] = 0;
  tag[victim] = line;
  used[victim] = now;
  slot_of[line] = static_cast<uint8_t>(victim + 1);
  return false;
}

template <unsigned N>
void FlashTiming::Cache<N>::clear() {
  for (unsigned i = 0; i < N; ++i) {
    if (used[i] != 0) slot_of[tag[i]] = 0;
    used[i] = 0;
  }
  now = 0;
}

void FlashTiming::configure(uint32_t acr) {
  latency_ = acr & 0xFu;
  prefetch_ = (acr >> 8) & 1u;
  icache_on_ = (acr >> 9) & 1u;
  dcache_on_ = (acr >> 10) & 1u;
  if ((acr >> 11) & 1u) icache_.clear();
  if ((acr >> 12) & 1u) dcache_.clear();
}

void FlashTiming::invalidate() {
  icache_.clear();
  dcache_.clear();
  last_word_ = ~0u;
  last_exec_ = 0;
}

uint32_t FlashTiming::fetch(uint32_t first_word, uint32_t count, const uint8_t *exec_cycles, bool sequential) {
  if (count == 0) return 0;
  uint32_t stalls = 0;
  uint32_t i = 0;
  uint32_t previous = last_exec_;                // cycles on the word before word i (prefetch overlap)
  if (sequential && first_word == last_word_) {  // still in the buffer the core was reading
    previous += exec_cycles[0];
    i = 1;
  }
  uint32_t line = ~0u;
  bool hit = false;
  const uint32_t read_cycles = latency_ + 1;  // one double word from the flash array
  for (; i < count; ++i) {
    const uint32_t word = first_word + i;
    if (word / kLineWords != line) {
      line = word / kLineWords;
      hit = icache_on_ && icache_.access(line);
    }
    if (!hit && latency_ > 0) {
      const bool prefetched = prefetch_ && (i > 0 || sequential);
      stalls += prefetched ? (previous >= read_cycles ? 0 : read_cycles - previous) : latency_;
    }
    previous = exec_cycles[i];
  }
  last_word_ = first_word + count - 1;
  last_exec_ = previous;
  return stalls;
}

uint32_t FlashTiming::data_read(uint32_t offset) {
  if (latency_ == 0 || offset >= kFlashLines * kWordBytes * kLineWords) return 0;
  const uint32_t line = offset / (kWordBytes * kLineWords);
  return dcache_on_ && dcache_.access(line) ? 0 : latency_;
}

}  // namespace sf::emu
