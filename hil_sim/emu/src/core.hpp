// The Cortex-M4F core on Unicorn: flash (512 KiB at 0x0800_0000, aliased at 0 as when booting
// from main flash) and SRAM (96 KiB at 0x2000_0000) as host buffers, virtual cycle counting
// per executed basic block, stop at a cycle budget, return on `wfi`, reset from the vector
// table. Flash is read-only to the core: stores into it go to the FLASH controller model.
#pragma once

#include <unicorn/unicorn.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "flash_timing.hpp"
#include "mmio.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

constexpr uint32_t kFlashBase = 0x08000000;
constexpr uint32_t kFlashSize = 512 * 1024;
constexpr uint32_t kSramBase = 0x20000000;
constexpr uint32_t kSramSize = 96 * 1024;

class Core {
 public:
  enum class Stop { wfi, budget, request, lockup, debug };
  // A store into flash: the FLASH controller decides what it does (program or error).
  using FlashStore = std::function<void(uint32_t address, unsigned size, uint32_t value)>;

  // flash: kFlashSize bytes owned by the caller (the image); block_pc: where the core keeps
  // the address of the basic block being executed (the PC the MMIO reports name).
  // m4_cycles: charge each instruction its Cortex-M4 cycles (cycle_model.hpp), else 1.
  // silicon_acr: FLASH_ACR as the firmware programs it; when given, the M4 cycles plus the
  // flash wait states through the ART accelerator (flash_timing.hpp), conditional branches
  // by the direction taken and APB wait states (silicon_cycles()).
  Core(VirtualClock &clock, MmioBus &bus, std::vector<uint8_t> &flash, uint32_t &block_pc, FlashStore flash_store,
       bool m4_cycles = true, const uint32_t *silicon_acr = nullptr);
  ~Core();
  Core(const Core &) = delete;
  Core &operator=(const Core &) = delete;

  std::vector<uint8_t> &sram() { return sram_; }

  // Core reset: SP and PC from the vector table at 0x0800_0000, special registers cleared.
  // A vector table that cannot boot locks the core up (as silicon would fault at once).
  void reset();
  // Runs until wfi, the cycle budget (clock >= stop_at), request_stop() or a lockup.
  Stop run(uint64_t stop_at);
  // From a peripheral callback: stop after the current instruction (e.g. SYSRESETREQ).
  void request_stop();
  // Flash bytes changed behind the translator's back: cached code there is dropped as soon
  // as the current run returns (never from inside a hook: the translated block being
  // executed may be one of them); the run ends at the next block boundary.
  void flash_changed(uint32_t address, uint32_t size);

  bool locked() const { return locked_; }
  uint32_t lockup_pc() const { return lockup_pc_; }
  const std::string &lockup_reason() const { return lockup_reason_; }
  uint32_t reg(int uc_reg) const;
  uc_engine *uc() { return uc_; }

  // Debugging (core_debug.cpp, for the GDB server): breakpoints, watchpoints and single
  // steps stop a run with Stop::debug before the instruction at pc runs. The block's cycles
  // were charged at its start; the next run from that pc finishes the block without charging
  // it again and without a budget check (resuming()), so cycles and quanta are as without
  // the stop. Nothing is hooked until one is set: a run without them costs what it did.
  enum class Watch { write = 2, read = 3, access = 4 };  // the GDB Z packet types
  struct DebugStop {
    bool watch = false;  // false: breakpoint or step
    Watch kind = Watch::write;
    uint32_t address = 0;  // watched address accessed
  };
  bool add_breakpoint(uint32_t pc);
  bool remove_breakpoint(uint32_t pc);
  bool add_watchpoint(Watch kind, uint32_t address, uint32_t length);
  bool remove_watchpoint(Watch kind, uint32_t address, uint32_t length);
  void clear_debug_points();  // breakpoints, watchpoints and a pending step
  void single_step();         // the next run stops after one instruction
  const DebugStop &debug_stop() const { return debug_stop_; }
  // Stopped inside a block by a debug stop: the next run finishes it even past its budget.
  bool resuming() const { return resume_pc_ != kNoResume; }

  // Profiling (off unless enabled): how often each translated block ran, with the block's
  // instructions, stores and cycles decoded from its code (cycle_model.hpp).
  void enable_profile() { profiling_ = true; }
  std::vector<BlockProfile> profile() const;

 private:
  static void on_block(uc_engine *uc, uint64_t address, uint32_t size, void *user);
  static bool on_unmapped(uc_engine *uc, uc_mem_type type, uint64_t address, int size, int64_t value, void *user);
  static bool on_flash_store(uc_engine *uc, uc_mem_type type, uint64_t address, int size, int64_t value, void *user);
  static void on_interrupt(uc_engine *uc, uint32_t intno, void *user);
  static bool on_tlb_fill(uc_engine *uc, uint64_t vaddr, uc_mem_type type, uc_tlb_entry *entry, void *user);
  uint32_t block_cycles(uint32_t address, uint32_t size);          // cycle_model.hpp, cached
  uint32_t code_cycles(const uint8_t *code, uint32_t size) const;  // decoded, not cached
  // The silicon model (when silicon_acr is given): a block's decoded fetch profile, cached.
  struct SiliconBlock {
    uint32_t size = 0;
    uint32_t cycles = 0;                      // M4 cycles, a trailing conditional branch counted as not taken
    uint32_t first_word = 0;                  // flash double word (offset / 8) of the block's first byte
    uint32_t words = 0;                       // double words spanned (0: code in SRAM, no flash fetch)
    uint32_t pool = 0;                        // index of its exec cycles per word in word_cycles_
    uint32_t literals = 0, literal_pool = 0;  // flash offsets its literal loads read
    bool conditional_end = false;
  };
  uint32_t silicon_cycles(uint32_t pc, uint32_t size);
  const SiliconBlock &silicon_block(uint32_t pc, uint32_t size);
  void clear_silicon_blocks();
  static void on_breakpoint(uc_engine *uc, uint64_t address, uint32_t size, void *user);
  static void on_debug_code(uc_engine *uc, uint64_t address, uint32_t size, void *user);
  static void on_watch(uc_engine *uc, uc_mem_type type, uint64_t address, int size, int64_t value, void *user);
  void debug_halt(uint32_t pc);  // from a hook: stop before pc (the block's rest is paid)
  static void resume_block(Core *self, uint32_t pc, uint32_t size);  // first block after it
  void update_code_hook();  // the every-instruction hook only while stepping or watching
  void finish_debug_run();  // after uc_emu_start: a watch hit at a block boundary
  void lock_up(uint32_t pc, std::string reason);
  void apply_flash_fixups();
  void check(uc_err err, const char *what);

  VirtualClock &clock_;
  MmioBus &bus_;
  FlashStore flash_store_;
  uc_engine *uc_ = nullptr;
  std::vector<uint8_t> &flash_;
  uint32_t &block_pc_;
  std::vector<uint8_t> sram_;
  // Per halfword address: (block size << 16) | cycles of the block starting there.
  std::vector<uint32_t> flash_counts_;
  std::vector<uint32_t> sram_counts_;
  // Unicorn completes a store into read-only flash after the protection hook has handled it:
  // the bytes the controller left there are put back before the next block runs.
  struct FlashFixup {
    uint32_t offset;
    uint8_t size;
    uint8_t bytes[8];
  };
  std::vector<FlashFixup> fixups_;
  bool m4_cycles_ = true;
  const uint32_t *silicon_acr_ = nullptr;
  uint32_t acr_seen_ = ~0u;
  FlashTiming flash_timing_;
  std::vector<uint32_t> silicon_slot_;                    // per flash halfword: index + 1 into silicon_blocks_
  std::unordered_map<uint64_t, uint32_t> silicon_index_;  // elsewhere: (size << 32 | pc) -> index
  std::vector<SiliconBlock> silicon_blocks_;
  std::vector<uint8_t> word_cycles_;
  std::vector<uint32_t> literal_offsets_;
  uint32_t previous_end_ = 0;          // where the previous block ended (sequential entry)
  bool previous_conditional_ = false;  // ... with a conditional branch
  uint64_t apb_seen_ = 0;              // bus_.apb_accesses already charged
  bool flash_pending_ = false;         // fixups_ or stale_code_ not empty (checked once per block)
  bool profiling_ = false;
  std::unordered_map<uint64_t, uint64_t> block_runs_;  // (size << 32 | pc) -> executions
  const uint8_t *code_at(uint32_t address, uint32_t size) const;
  std::vector<std::pair<uint32_t, uint32_t>> stale_code_;  // (address, size) to drop from the cache
  void drop_stale_code();
  struct WatchPoint {
    Watch kind;
    uint32_t address, length;
    uc_hook hook;
  };
  std::map<uint32_t, uc_hook> breakpoints_;
  std::vector<WatchPoint> watchpoints_;
  uc_hook code_hook_ = 0;
  bool code_hooked_ = false, stepping_ = false, step_started_ = false;
  bool debug_hit_ = false, watch_pending_ = false;
  DebugStop debug_stop_, pending_watch_;
  uint32_t block_size_ = 0;                 // of the block being executed (with block_pc_)
  static constexpr uint32_t kNoResume = 1;  // an odd pc: no Thumb instruction there
  uint32_t resume_pc_ = kNoResume;          // where a debug stop left a block unfinished
  uint32_t prepaid_cycles_ = 0;             // that block's cycles from resume_pc_ on, already charged
  bool resume_block_ = false;               // the run's first block is that rest
  uint64_t stop_at_ = 0;
  bool budget_hit_ = false;
  bool stop_requested_ = false;
  bool locked_ = false;
  uint32_t lockup_pc_ = 0;
  std::string lockup_reason_;
};

}  // namespace sf::emu
