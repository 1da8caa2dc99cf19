#include "core.hpp"

#include "cycle_model.hpp"

#include <algorithm>
#include <utility>
#include <cstring>

namespace sf::emu {

namespace {
constexpr uint16_t kWfi = 0xBF30;
constexpr uint32_t kAliasBase = 0x00000000;  // main flash aliased at 0 (BOOT0 = 0)
constexpr uint32_t kTcgBufferBytes = 16u << 20;
// Everything but flash, its alias and SRAM: where an unmapped access can happen.
constexpr std::pair<uint64_t, uint64_t> kUnmappedRanges[] = {
    {kAliasBase + kFlashSize, kFlashBase - 1},
    {kFlashBase + kFlashSize, kSramBase - 1},
    {kSramBase + kSramSize, 0xFFFFFFFFull},
};

uint32_t load32(const std::vector<uint8_t> &mem, size_t offset) {
  uint32_t v;
  std::memcpy(&v, mem.data() + offset, 4);
  return v;
}
}  // namespace

Core::Core(VirtualClock &clock, MmioBus &bus, std::vector<uint8_t> &flash, uint32_t &block_pc, FlashStore flash_store,
           bool m4_cycles, const uint32_t *silicon_acr)
    : clock_(clock),
      bus_(bus),
      flash_store_(std::move(flash_store)),
      flash_(flash),
      block_pc_(block_pc),
      sram_(kSramSize, 0),
      flash_counts_(kFlashSize / 2, 0),
      sram_counts_(kSramSize / 2, 0) {
  m4_cycles_ = m4_cycles;
  silicon_acr_ = silicon_acr;
  clear_silicon_blocks();
  if (flash_.size() != kFlashSize) throw EmuError("flash array must be 512 KiB");
  check(uc_open(UC_ARCH_ARM, static_cast<uc_mode>(UC_MODE_THUMB | UC_MODE_MCLASS), &uc_), "uc_open");
  check(uc_ctl_set_cpu_model(uc_, UC_CPU_ARM_CORTEX_M4), "set CPU model Cortex-M4");
  // Unicorn's default code buffer is 1 GiB per engine, which spreads the JIT code of several
  // feet over gigabytes of address space (measured: four feet ~14 % faster with 32 MiB, no
  // change between 4 and 32 MiB). The firmware's translations fit easily; a full buffer
  // would only mean a flush and retranslation, not a wrong result.
  check(uc_ctl_set_tcg_buffer_size(uc_, kTcgBufferBytes), "TCG buffer size");

  check(uc_mem_map_ptr(uc_, kFlashBase, kFlashSize, UC_PROT_READ | UC_PROT_EXEC, flash_.data()), "map flash");
  check(uc_mem_map_ptr(uc_, kAliasBase, kFlashSize, UC_PROT_READ | UC_PROT_EXEC, flash_.data()), "map flash alias");
  check(uc_mem_map_ptr(uc_, kSramBase, kSramSize, UC_PROT_ALL, sram_.data()), "map SRAM");
  bus_.map(uc_);
  uc_hook h;
  // Unicorn's own TLB takes page permissions from the ARMv7-M default memory map, which
  // makes SRAM executable: every SRAM page's TLB entry then carries its code address, and
  // Unicorn 2.1.4 keeps such pages on the slow store path for good (TLB_NOTDIRTY is never
  // cleared: ~1/4 of the emulator's time). Filling the TLB ourselves, a data access gets a
  // data-only entry (stores take the fast path after the first one), a fetch gets an
  // executable entry (code in SRAM still invalidates its translations when written). What
  // memory is mapped, and with which protection, is unchanged: that stays Unicorn's check.
  check(uc_ctl_tlb_mode(uc_, UC_TLB_VIRTUAL), "virtual TLB mode");
  // Runs end by a hook's stop, wfi or a fault, never at an address: with exits enabled and
  // none registered, Unicorn no longer invalidates the translation at `until` after every
  // run (which cost a TLB fill of the unmapped page at 0xFFFFFC00 per wake-up).
  check(uc_ctl_exits_enable(uc_), "exits mode");
  check(uc_hook_add(uc_, &h, UC_HOOK_TLB_FILL, reinterpret_cast<void *>(on_tlb_fill), this, 1, 0), "TLB fill hook");
  check(uc_hook_add(uc_, &h, UC_HOOK_BLOCK, reinterpret_cast<void *>(on_block), this, 1, 0), "block hook");
  // Memory hooks only over the ranges where they fire: a memory hook whose range covers SRAM
  // makes Unicorn check it on accesses there (measured ~20 % slower with a whole-space hook).
  for (const auto &[begin, end] : kUnmappedRanges) {
    check(uc_hook_add(uc_, &h, UC_HOOK_MEM_UNMAPPED, reinterpret_cast<void *>(on_unmapped), this, begin, end),
          "unmapped hook");
  }
  check(uc_hook_add(uc_, &h, UC_HOOK_MEM_WRITE_PROT, reinterpret_cast<void *>(on_flash_store), this, kFlashBase,
                    kFlashBase + kFlashSize - 1),
        "flash store hook");
  check(uc_hook_add(uc_, &h, UC_HOOK_MEM_WRITE_PROT, reinterpret_cast<void *>(on_flash_store), this, kAliasBase,
                    kAliasBase + kFlashSize - 1),
        "flash alias store hook");
  check(uc_hook_add(uc_, &h, UC_HOOK_INTR, reinterpret_cast<void *>(on_interrupt), this, 1, 0), "interrupt hook");
}

Core::~Core() {
  if (uc_) uc_close(uc_);
}

void Core::check(uc_err err, const char *what) {
  if (err != UC_ERR_OK) throw EmuError(std::string("unicorn: ") + what + ": " + uc_strerror(err));
}

uint32_t Core::reg(int uc_reg) const {
  uint32_t v = 0;
  uc_reg_read(uc_, uc_reg, &v);
  return v;
}

void Core::lock_up(uint32_t pc, std::string reason) {
  if (locked_) return;
  locked_ = true;
  lockup_pc_ = pc;
  lockup_reason_ = std::move(reason);
}

void Core::reset() {
  locked_ = false;
  resume_pc_ = kNoResume;
  lockup_reason_.clear();
  const uint32_t sp = load32(flash_, 0);
  const uint32_t entry = load32(flash_, 4);
  uc_ctl_remove_cache(uc_, kFlashBase, kFlashBase + kFlashSize);
  uc_ctl_remove_cache(uc_, kAliasBase, kAliasBase + kFlashSize);
  uc_ctl_remove_cache(uc_, kSramBase, kSramBase + kSramSize);
  std::fill(flash_counts_.begin(), flash_counts_.end(), 0);
  std::fill(sram_counts_.begin(), sram_counts_.end(), 0);
  clear_silicon_blocks();
  flash_timing_.invalidate();
  acr_seen_ = ~0u;
  const bool sp_ok = sp > kSramBase && sp <= kSramBase + kSramSize && (sp & 3u) == 0;
  const uint32_t code = entry & ~1u;
  const bool pc_ok = (entry & 1u) && code >= kFlashBase && code < kFlashBase + kFlashSize;
  if (!sp_ok || !pc_ok) {
    lock_up(entry,
            sp == 0xFFFFFFFFu ? "flash erased: no vector table" : "vector table: initial SP or reset vector invalid");
    return;
  }
  const uint32_t zero = 0;
  for (int r = UC_ARM_REG_R0; r <= UC_ARM_REG_R12; ++r) uc_reg_write(uc_, r, &zero);
  const uint32_t lr = 0xFFFFFFFFu, xpsr = 0x01000000u;
  uc_reg_write(uc_, UC_ARM_REG_CONTROL, &zero);
  uc_reg_write(uc_, UC_ARM_REG_MSP, &sp);
  uc_reg_write(uc_, UC_ARM_REG_SP, &sp);
  uc_reg_write(uc_, UC_ARM_REG_PSP, &zero);
  uc_reg_write(uc_, UC_ARM_REG_LR, &lr);
  uc_reg_write(uc_, UC_ARM_REG_PRIMASK, &zero);
  uc_reg_write(uc_, UC_ARM_REG_BASEPRI, &zero);
  uc_reg_write(uc_, UC_ARM_REG_FAULTMASK, &zero);
  uc_reg_write(uc_, UC_ARM_REG_FPSCR, &zero);
  uc_reg_write(uc_, UC_ARM_REG_XPSR, &xpsr);
  uc_reg_write(uc_, UC_ARM_REG_PC, &code);
}

uint32_t Core::block_cycles(uint32_t address, uint32_t size) {
  if (const uint32_t off = address - kFlashBase; off < kFlashSize - size) {  // the usual case
    const uint32_t cached = flash_counts_[off / 2];
    if ((cached >> 16) == size) return cached & 0xFFFFu;
  }
  uint32_t *slot = nullptr;
  const uint8_t *code = nullptr;
  if (address >= kFlashBase && address - kFlashBase + size <= kFlashSize) {
    slot = &flash_counts_[(address - kFlashBase) / 2];
    code = flash_.data() + (address - kFlashBase);
  } else if (address - kAliasBase + size <= kFlashSize) {
    slot = &flash_counts_[address / 2];
    code = flash_.data() + address;
  } else if (address >= kSramBase && address - kSramBase + size <= kSramSize) {
    slot = &sram_counts_[(address - kSramBase) / 2];
    code = sram_.data() + (address - kSramBase);
  } else {
    return (size + 1) / 2;  // code outside flash/SRAM cannot run (fetch faults first)
  }
  if ((*slot >> 16) == size) return *slot & 0xFFFFu;
  const uint32_t count = code_cycles(code, size);
  *slot = (size << 16) | count;
  return count;
}

uint32_t Core::code_cycles(const uint8_t *code, uint32_t size) const {
  uint32_t count = 0;
  for (uint32_t at = 0; at + 1 < size;) {
    const uint16_t hw1 = static_cast<uint16_t>(code[at] | (code[at + 1] << 8));
    const uint16_t hw2 = at + 3 < size ? static_cast<uint16_t>(code[at + 2] | (code[at + 3] << 8)) : 0;
    unsigned halfwords = 1;
    const unsigned cycles = thumb_cycles(hw1, hw2, halfwords);
    count += m4_cycles_ ? cycles : 1;
    at += 2 * halfwords;
  }
  return count;
}

void Core::apply_flash_fixups() {
  for (const FlashFixup &f : fixups_) std::memcpy(flash_.data() + f.offset, f.bytes, f.size);
  fixups_.clear();
  flash_pending_ = !stale_code_.empty();
}

void Core::on_block(uc_engine *uc, uint64_t address, uint32_t size, void *user) {
  auto *self = static_cast<Core *>(user);
  if (__builtin_expect(self->flash_pending_, 0)) {  // one test per block for the rare cases
    if (!self->fixups_.empty()) self->apply_flash_fixups();
    if (!self->stale_code_.empty()) {
      uc_emu_stop(uc);  // return to drop the changed code before anything else runs
      return;
    }
    if (self->resume_block_) {  // the rest of a block a debug stop interrupted
      resume_block(self, static_cast<uint32_t>(address), size);
      return;
    }
  }
  if (self->clock_.cycles >= self->stop_at_) {
    // Unicorn does not execute a block whose hook stopped the run; it runs on the next call.
    self->budget_hit_ = true;
    uc_emu_stop(uc);
    return;
  }
  const auto pc = static_cast<uint32_t>(address);
  self->block_pc_ = pc;
  self->block_size_ = size;
  // The block's cycles are charged when it starts, so a run may end up to one block past
  // its budget; peripherals read the clock as "end of the current block".
  self->clock_.cycles += self->silicon_acr_ ? self->silicon_cycles(pc, size) : self->block_cycles(pc, size);
  if (self->profiling_) ++self->block_runs_[(static_cast<uint64_t>(size) << 32) | pc];
}

const uint8_t *Core::code_at(uint32_t address, uint32_t size) const {
  if (address >= kFlashBase && address - kFlashBase + size <= kFlashSize) return flash_.data() + (address - kFlashBase);
  if (address - kAliasBase + size <= kFlashSize) return flash_.data() + address;
  if (address >= kSramBase && address - kSramBase + size <= kSramSize) return sram_.data() + (address - kSramBase);
  return nullptr;
}

std::vector<BlockProfile> Core::profile() const {
  std::vector<BlockProfile> out;
  for (const auto &[key, runs] : block_runs_) {
    BlockProfile b;
    b.pc = static_cast<uint32_t>(key);
    b.size = static_cast<uint32_t>(key >> 32);
    b.executions = runs;
    const uint8_t *code = code_at(b.pc, b.size);
    for (uint32_t at = 0; code && at + 1 < b.size;) {
      const uint16_t hw1 = static_cast<uint16_t>(code[at] | (code[at + 1] << 8));
      const uint16_t hw2 = at + 3 < b.size ? static_cast<uint16_t>(code[at + 2] | (code[at + 3] << 8)) : 0;
      unsigned halfwords = 1;
      const unsigned cycles = thumb_cycles(hw1, hw2, halfwords);
      b.cycles += m4_cycles_ ? cycles : 1;
      b.stores += thumb_stores(hw1, hw2);
      ++b.instructions;
      at += 2 * halfwords;
    }
    out.push_back(b);
  }
  std::sort(out.begin(), out.end(),
            [](const BlockProfile &a, const BlockProfile &b) { return a.pc != b.pc ? a.pc < b.pc : a.size < b.size; });
  return out;
}

bool Core::on_unmapped(uc_engine *uc, uc_mem_type type, uint64_t address, int size, int64_t, void *user) {
  auto *self = static_cast<Core *>(user);
  const auto a = static_cast<uint32_t>(address);
  if (type != UC_MEM_FETCH_UNMAPPED && self->bus_.map_catch_all(uc, a)) return true;
  char why[96];
  std::snprintf(why, sizeof why, "bus fault: %s of %d bytes at unmapped 0x%08X",
                type == UC_MEM_FETCH_UNMAPPED   ? "fetch"
                : type == UC_MEM_WRITE_UNMAPPED ? "write"
                                                : "read",
                size, a);
  self->lock_up(self->block_pc_, why);
  return false;
}

bool Core::on_flash_store(uc_engine *, uc_mem_type, uint64_t address, int size, int64_t value, void *user) {
  auto *self = static_cast<Core *>(user);
  auto a = static_cast<uint32_t>(address);
  if (a < kFlashBase) a += kFlashBase;  // store through the alias at 0
  self->apply_flash_fixups();           // an earlier store of the same block has landed by now
  self->flash_store_(a, static_cast<unsigned>(size), static_cast<uint32_t>(value));
  const uint32_t offset = a - kFlashBase;
  if (offset < kFlashSize && size > 0 && size <= 8 && offset + static_cast<uint32_t>(size) <= kFlashSize) {
    FlashFixup fix{offset, static_cast<uint8_t>(size), {}};
    std::memcpy(fix.bytes, self->flash_.data() + offset, static_cast<size_t>(size));
    self->fixups_.push_back(fix);
    self->flash_pending_ = true;
  }
  return true;  // what flash holds is the controller's business, not the store's
}

void Core::on_interrupt(uc_engine *uc, uint32_t intno, void *user) {
  auto *self = static_cast<Core *>(user);
  // QEMU exception numbers: 1 UDEF, 2 SWI (svc), 6 BKPT, 7 EXCEPTION_EXIT, 8 KERNEL_TRAP ...
  // There is no NVIC to vector them: report the exception and stop the core (lockup).
  char why[64];
  std::snprintf(why, sizeof why, "exception %u (undefined instruction, svc or bkpt)", intno);
  self->lock_up(self->block_pc_, why);
  uc_emu_stop(uc);
}

bool Core::on_tlb_fill(uc_engine *, uint64_t vaddr, uc_mem_type type, uc_tlb_entry *entry, void *user) {
  entry->paddr = vaddr;  // no MPU: physical = virtual
  entry->perms = static_cast<uc_prot>(UC_PROT_READ | UC_PROT_WRITE);
  if (type != UC_MEM_FETCH) return true;
  // ARMv7-M default memory map: the peripheral region and everything from 0xA000_0000 up
  // (devices, the private peripheral bus, vendor system) are execute-never.
  const auto a = static_cast<uint32_t>(vaddr);
  if ((a >= 0x40000000u && a < 0x60000000u) || a >= 0xA0000000u) {
    auto *self = static_cast<Core *>(user);
    char why[96];
    std::snprintf(why, sizeof why, "MemManage fault: instruction fetch at 0x%08X, an execute-never region", a);
    self->lock_up(self->block_pc_, why);
    return false;
  }
  entry->perms = UC_PROT_ALL;
  return true;
}

void Core::request_stop() {
  stop_requested_ = true;
  uc_emu_stop(uc_);
}

void Core::flash_changed(uint32_t address, uint32_t size) {
  stale_code_.push_back({address, size});  // the next block boundary stops the run
  flash_pending_ = true;
}

void Core::drop_stale_code() {
  for (const auto &[address, size] : stale_code_) {
    uc_ctl_remove_cache(uc_, address, address + size);
    if (address - kFlashBase >= kFlashSize) continue;
    uc_ctl_remove_cache(uc_, address - kFlashBase, address - kFlashBase + size);
    const uint32_t first = (address - kFlashBase) / 2;
    // A block that starts before the range may run into it: drop counts up to 4 KiB back.
    const uint32_t back = first > 2048 ? first - 2048 : 0;
    const uint32_t last = std::min<uint32_t>(first + size / 2 + 1, static_cast<uint32_t>(flash_counts_.size()));
    std::fill(flash_counts_.begin() + back, flash_counts_.begin() + last, 0);
  }
  if (!stale_code_.empty()) clear_silicon_blocks();
  stale_code_.clear();
  flash_pending_ = !fixups_.empty();
}

Core::Stop Core::run(uint64_t stop_at) {
  const uint32_t pc = reg(UC_ARM_REG_PC);
  const bool resume = pc == resume_pc_ && !locked_;
  resume_pc_ = kNoResume;
  if (locked_) return Stop::lockup;
  if (clock_.cycles >= stop_at && !resume) return Stop::budget;
  if (resume) {
    resume_block_ = true;
    flash_pending_ = true;  // the block hook's path for rare cases takes it
  }
  stop_at_ = stop_at;
  budget_hit_ = false;
  stop_requested_ = false;
  debug_hit_ = false;
  const uc_err err = uc_emu_start(uc_, pc | 1u, 0xFFFFFFFFu, 0, 0);
  resume_block_ = false;  // taken by the first block, or lost to a stop before it (changed code)
  apply_flash_fixups();
  const bool maintenance = !stale_code_.empty();
  drop_stale_code();
  if (locked_) return Stop::lockup;
  if (err != UC_ERR_OK) {
    lock_up(block_pc_, std::string("unicorn: ") + uc_strerror(err));
    return Stop::lockup;
  }
  if (code_hooked_) finish_debug_run();
  if (debug_hit_) return Stop::debug;
  if (budget_hit_) return Stop::budget;
  if (stop_requested_) return Stop::request;
  if (maintenance) return Stop::budget;  // stopped to drop changed code: just carry on
  const uint32_t now_pc = reg(UC_ARM_REG_PC);
  uint16_t previous = 0;
  if (uc_mem_read(uc_, now_pc - 2, &previous, 2) == UC_ERR_OK && previous == kWfi) {
    return Stop::wfi;
  }
  lock_up(now_pc, "emulation stopped for no known reason");
  return Stop::lockup;
}

}  // namespace sf::emu
