// The silicon cycle model of the core (Core constructed with silicon_acr): per executed
// block, the Cortex-M4 cycles of its instructions (cycle_model.hpp) with a trailing
// conditional branch charged by the direction it went (TRM: 1 not taken, 1 + P taken), the
// flash wait states of fetching it and of its literal loads through the ART accelerator
// (flash_timing.hpp), and the wait states of the peripheral accesses since the last block.
#include "core.hpp"

#include "cycle_model.hpp"

namespace sf::emu {

namespace {
// The G4's APB1/APB2 peripherals (0x4000_0000..0x4001_FFFF) sit behind AHB-to-APB bridges.
// An AMBA APB transfer takes at least two PCLK cycles (setup and access phase: AMBA APB
// protocol specification, ARM IHI 0024); the firmware runs PCLK1 = PCLK2 = HCLK (PPRE1/2 at
// reset, /1), so an APB access costs at least one HCLK cycle more than a zero-wait AHB slave,
// which the instruction's own data phase (a load or store: 2 cycles) already counts. ST does
// not publish the bridge's latency; one wait state is the protocol's minimum, not a measurement.
constexpr uint32_t kApbWaitStates = 1;
constexpr uint32_t kPipelineRefill = 2;  // P: as in cycle_model.hpp
}  // namespace

void Core::clear_silicon_blocks() {
  silicon_slot_.assign(silicon_acr_ ? kFlashSize / 2 : 0, 0);
  silicon_index_.clear();
  silicon_blocks_.clear();
  word_cycles_.clear();
  literal_offsets_.clear();
}

const Core::SiliconBlock &Core::silicon_block(uint32_t pc, uint32_t size) {
  uint32_t *slot = nullptr;
  if (const uint32_t off = pc - kFlashBase; off < kFlashSize) slot = &silicon_slot_[off / 2];
  if (slot && *slot != 0 && silicon_blocks_[*slot - 1].size == size) return silicon_blocks_[*slot - 1];
  const uint64_t key = (static_cast<uint64_t>(size) << 32) | pc;
  if (!slot) {
    if (const auto it = silicon_index_.find(key); it != silicon_index_.end()) return silicon_blocks_[it->second];
  }
  SiliconBlock b;
  b.size = size;
  const uint8_t *code = code_at(pc, size);
  uint32_t flash_offset = ~0u;
  if (pc >= kFlashBase && pc - kFlashBase < kFlashSize)
    flash_offset = pc - kFlashBase;
  else if (pc < kFlashSize)
    flash_offset = pc;  // the boot alias at 0
  if (flash_offset != ~0u && size > 0) {
    b.first_word = flash_offset / FlashTiming::kWordBytes;
    b.words = (flash_offset + size - 1) / FlashTiming::kWordBytes - b.first_word + 1;
    b.pool = static_cast<uint32_t>(word_cycles_.size());
    word_cycles_.resize(word_cycles_.size() + b.words, 0);
  }
  b.literal_pool = static_cast<uint32_t>(literal_offsets_.size());
  for (uint32_t at = 0; code && at + 1 < size;) {
    const uint16_t hw1 = static_cast<uint16_t>(code[at] | (code[at + 1] << 8));
    const uint16_t hw2 = at + 3 < size ? static_cast<uint16_t>(code[at + 2] | (code[at + 3] << 8)) : 0;
    unsigned halfwords = 1;
    uint32_t cycles = thumb_cycles(hw1, hw2, halfwords);
    const bool last = at + 2 * halfwords >= size;
    if (last && thumb_conditional_branch(hw1, hw2)) {  // charged 2 (the mean) by the table
      cycles = 1;
      b.conditional_end = true;
    }
    b.cycles += cycles;
    uint32_t literal = 0;
    if (thumb_literal_load(hw1, hw2, pc + at, literal)) {
      const uint32_t offset = literal >= kFlashBase ? literal - kFlashBase : literal;
      if (offset < kFlashSize) {
        literal_offsets_.push_back(offset);
        ++b.literals;
      }
    }
    if (b.words) {  // the cycles go to the double word holding the instruction's first halfword
      uint8_t &word = word_cycles_[b.pool + (flash_offset + at) / FlashTiming::kWordBytes - b.first_word];
      word = static_cast<uint8_t>(word + cycles > 255 ? 255 : word + cycles);
    }
    at += 2 * halfwords;
  }
  if (slot)
    *slot = static_cast<uint32_t>(silicon_blocks_.size()) + 1;
  else
    silicon_index_[key] = static_cast<uint32_t>(silicon_blocks_.size());
  silicon_blocks_.push_back(b);
  return silicon_blocks_.back();
}

uint32_t Core::silicon_cycles(uint32_t pc, uint32_t size) {
  if (*silicon_acr_ != acr_seen_) {
    acr_seen_ = *silicon_acr_;
    flash_timing_.configure(acr_seen_);
  }
  const SiliconBlock &b = silicon_block(pc, size);
  const bool sequential = pc == previous_end_;
  uint32_t cycles = b.cycles;
  if (previous_conditional_ && !sequential) cycles += kPipelineRefill;  // it was taken: 1 + P
  if (b.words) cycles += flash_timing_.fetch(b.first_word, b.words, &word_cycles_[b.pool], sequential);
  for (uint32_t i = 0; i < b.literals; ++i) cycles += flash_timing_.data_read(literal_offsets_[b.literal_pool + i]);
  cycles += static_cast<uint32_t>(bus_.apb_accesses - apb_seen_) * kApbWaitStates;
  apb_seen_ = bus_.apb_accesses;
  previous_end_ = pc + size;
  previous_conditional_ = b.conditional_end;
  return cycles;
}

}  // namespace sf::emu
