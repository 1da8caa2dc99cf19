// The core's debug hooks (for the GDB server): a code hook per breakpoint address, memory
// hooks per watchpoint, and one every-instruction code hook only while single-stepping or
// while watchpoints are set (a watch hit stops before the instruction after the access, as
// a Cortex-M4's DWT does: data watchpoints there are imprecise, GDB steps over them).
// Unicorn builds hooks into its translations: every change drops the affected code.
#include <algorithm>

#include "core.hpp"

namespace sf::emu {

namespace {
constexpr uint32_t kThumbInstructionMax = 4;
constexpr uint32_t kLongestAccess = 8;  // ldrd / strd / vldr.64: an access starting this far before
}  // namespace

bool Core::add_breakpoint(uint32_t pc) {
  pc &= ~1u;
  if (breakpoints_.count(pc)) return true;
  uc_hook hook = 0;
  if (uc_hook_add(uc_, &hook, UC_HOOK_CODE, reinterpret_cast<void *>(on_breakpoint), this, pc, pc) != UC_ERR_OK)
    return false;
  breakpoints_[pc] = hook;
  uc_ctl_remove_cache(uc_, pc, pc + kThumbInstructionMax);
  return true;
}

bool Core::remove_breakpoint(uint32_t pc) {
  pc &= ~1u;
  const auto it = breakpoints_.find(pc);
  if (it == breakpoints_.end()) return false;
  uc_hook_del(uc_, it->second);
  breakpoints_.erase(it);
  uc_ctl_remove_cache(uc_, pc, pc + kThumbInstructionMax);
  return true;
}

bool Core::add_watchpoint(Watch kind, uint32_t address, uint32_t length) {
  if (length == 0) return false;
  for (const WatchPoint &w : watchpoints_) {
    if (w.kind == kind && w.address == address && w.length == length) return true;
  }
  const int types = kind == Watch::write  ? UC_HOOK_MEM_WRITE
                    : kind == Watch::read ? UC_HOOK_MEM_READ
                                          : UC_HOOK_MEM_READ | UC_HOOK_MEM_WRITE;
  const uint64_t begin = address >= kLongestAccess ? address - (kLongestAccess - 1) : 0;
  uc_hook hook = 0;
  if (uc_hook_add(uc_, &hook, types, reinterpret_cast<void *>(on_watch), this, begin,
                  static_cast<uint64_t>(address) + length - 1) != UC_ERR_OK)
    return false;
  watchpoints_.push_back({kind, address, length, hook});
  update_code_hook();
  uc_ctl_flush_tb(uc_);  // memory hooks are built into the translated loads and stores
  return true;
}

bool Core::remove_watchpoint(Watch kind, uint32_t address, uint32_t length) {
  const auto it = std::find_if(watchpoints_.begin(), watchpoints_.end(), [&](const WatchPoint &w) {
    return w.kind == kind && w.address == address && w.length == length;
  });
  if (it == watchpoints_.end()) return false;
  uc_hook_del(uc_, it->hook);
  watchpoints_.erase(it);
  update_code_hook();
  uc_ctl_flush_tb(uc_);
  return true;
}

void Core::clear_debug_points() {
  while (!breakpoints_.empty()) remove_breakpoint(breakpoints_.begin()->first);
  for (const WatchPoint &w : watchpoints_) uc_hook_del(uc_, w.hook);
  const bool had_watchpoints = !watchpoints_.empty();
  watchpoints_.clear();
  stepping_ = false;
  watch_pending_ = false;
  update_code_hook();
  if (had_watchpoints) uc_ctl_flush_tb(uc_);
}

void Core::single_step() {
  stepping_ = true;
  step_started_ = false;
  update_code_hook();
}

void Core::update_code_hook() {
  const bool wanted = stepping_ || !watchpoints_.empty();
  if (wanted == code_hooked_) return;
  if (wanted) {
    check(uc_hook_add(uc_, &code_hook_, UC_HOOK_CODE, reinterpret_cast<void *>(on_debug_code), this, 1, 0),
          "debug code hook");
  } else {
    uc_hook_del(uc_, code_hook_);
  }
  code_hooked_ = wanted;
  uc_ctl_flush_tb(uc_);  // translations get (or lose) the per-instruction call
}

void Core::debug_halt(uint32_t pc) {
  if (debug_hit_) return;  // a breakpoint and the step hook at the same instruction
  debug_hit_ = true;
  // The block's cycles were charged at its start; from pc on it has not run. The next run
  // from pc runs that rest as a block of its own: it is charged only what it costs beyond
  // the prepaid part, and not stopped by the budget (the whole block would have run).
  const uint32_t end = block_pc_ + block_size_;
  const uint8_t *code = pc >= block_pc_ && pc < end ? code_at(pc, end - pc) : nullptr;
  resume_pc_ = code ? pc : kNoResume;
  prepaid_cycles_ = code ? code_cycles(code, end - pc) : 0;
  uc_emu_stop(uc_);
}

void Core::resume_block(Core *self, uint32_t pc, uint32_t size) {
  self->resume_block_ = false;
  self->flash_pending_ = !self->fixups_.empty() || !self->stale_code_.empty();
  self->block_pc_ = pc;
  self->block_size_ = size;
  const uint32_t cycles = self->block_cycles(pc, size);
  if (cycles > self->prepaid_cycles_) self->clock_.cycles += cycles - self->prepaid_cycles_;
}

void Core::on_breakpoint(uc_engine *, uint64_t address, uint32_t, void *user) {
  auto *self = static_cast<Core *>(user);
  self->debug_stop_ = DebugStop{};
  self->debug_halt(static_cast<uint32_t>(address));
}

void Core::on_debug_code(uc_engine *, uint64_t address, uint32_t, void *user) {
  auto *self = static_cast<Core *>(user);
  if (self->watch_pending_) {  // the accessing instruction has completed
    self->watch_pending_ = false;
    self->debug_stop_ = self->pending_watch_;
    self->debug_halt(static_cast<uint32_t>(address));
    return;
  }
  if (!self->stepping_) return;
  if (!self->step_started_) {  // the instruction the step executes
    self->step_started_ = true;
    return;
  }
  self->stepping_ = false;
  self->debug_stop_ = DebugStop{};
  self->debug_halt(static_cast<uint32_t>(address));
}

void Core::on_watch(uc_engine *, uc_mem_type type, uint64_t address, int size, int64_t, void *user) {
  auto *self = static_cast<Core *>(user);
  const auto a = static_cast<uint32_t>(address);
  const bool write = type == UC_MEM_WRITE;
  for (const WatchPoint &w : self->watchpoints_) {
    const bool kind_ok = w.kind == Watch::access || (w.kind == Watch::write) == write;
    const bool overlaps = a < w.address + w.length && w.address < a + static_cast<uint32_t>(size);
    if (!kind_ok || !overlaps || self->watch_pending_) continue;
    self->watch_pending_ = true;
    self->pending_watch_ = DebugStop{true, w.kind, std::max(a, w.address)};
  }
}

void Core::finish_debug_run() {
  // A run that ended at a block boundary (budget, wfi) right after a watched access: the
  // instruction after it has not started, report the hit here.
  if (watch_pending_ && !debug_hit_) {
    watch_pending_ = false;
    debug_stop_ = pending_watch_;
    debug_hit_ = true;
  }
  if (debug_hit_) update_code_hook();  // a finished step no longer needs the hook
}

}  // namespace sf::emu
