// Memory-mapped peripheral dispatch: Unicorn maps MMIO in 4 KiB pages, several peripherals
// share a page (GPIOA/B/C, SPI2 + IWDG), so one dispatcher per page routes each access to the
// peripheral whose window contains it. Accesses no model implements are reported and counted.
#pragma once

#include <unicorn/unicorn.h>

#include <cstdint>
#include <map>
#include <memory>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sf/emu/foot_mcu.hpp"

namespace sf::emu {

class Peripheral {
 public:
  virtual ~Peripheral() = default;
  virtual const char *name() const = 0;
  // Sub-word accesses arrive with their own offset and size (1, 2 or 4 bytes). Return false
  // when no register exists there: the bus then reports an unmodelled access (reads give 0).
  virtual bool read(uint32_t offset, unsigned size, uint32_t &value) = 0;
  virtual bool write(uint32_t offset, unsigned size, uint32_t value) = 0;
  virtual void reset() = 0;  // system reset (nRST, watchdog, SYSRESETREQ)
};

// For peripherals whose registers are all 32 bits wide: a narrower access reads the word and
// extracts the lanes, or merges the lanes into the word (what the APB bridge does on the G4).
class WordPeripheral : public Peripheral {
 public:
  bool read(uint32_t offset, unsigned size, uint32_t &value) final;
  bool write(uint32_t offset, unsigned size, uint32_t value) final;

 protected:
  virtual bool read_word(uint32_t offset, uint32_t &value) = 0;
  virtual bool write_word(uint32_t offset, uint32_t value) = 0;
};

class UnmodelledLog {
 public:
  explicit UnmodelledLog(bool print) : print_(print) {}
  void report(UnmodelledAccess access, const char *where);
  uint64_t count() const { return count_; }
  const std::vector<UnmodelledAccess> &distinct() const { return distinct_; }

 private:
  bool print_;
  uint64_t count_ = 0;
  std::set<std::pair<uint32_t, bool>> seen_;
  std::vector<UnmodelledAccess> distinct_;
};

class MmioBus {
 public:
  MmioBus(UnmodelledLog &log, const uint32_t &last_block_pc) : log_(log), pc_(last_block_pc) {}
  void attach(uint32_t base, uint32_t size, Peripheral *peripheral);
  // Maps every page that holds a peripheral (and every catch-all page created so far).
  void map(uc_engine *uc);
  // Called for an unmapped access: pages in the peripheral and system regions become
  // catch-all pages (every access reported). Returns false outside those regions.
  bool map_catch_all(uc_engine *uc, uint32_t address);
  void reset_all();
  // A debugger's access (1, 2 or 4 bytes) through the model, not counted as the firmware's;
  // false where no model implements the register.
  bool debug_read(uint32_t address, unsigned size, uint32_t &value);
  bool debug_write(uint32_t address, unsigned size, uint32_t value);
  // The firmware's accesses to APB peripherals (0x4000_0000..0x4001_FFFF), for the silicon
  // cycle model's bridge wait states (core_silicon.cpp).
  uint64_t apb_accesses = 0;

 private:
  struct Window {
    uint32_t base;
    uint32_t size;
    Peripheral *peripheral;
  };
  struct Page {
    MmioBus *bus;
    uint32_t base;
    std::vector<Window> windows;
  };
  static uint64_t on_read(uc_engine *uc, uint64_t offset, unsigned size, void *user);
  static void on_write(uc_engine *uc, uint64_t offset, unsigned size, uint64_t value, void *user);
  const Window *find(const Page &page, uint32_t address) const;
  void map_page(uc_engine *uc, Page &page);

  UnmodelledLog &log_;
  const uint32_t &pc_;
  std::map<uint32_t, std::unique_ptr<Page>> pages_;
  std::vector<Peripheral *> peripherals_;
};

}  // namespace sf::emu

namespace sf::emu {

// A peripheral behind its RCC clock enable: with the clock off, silicon ignores writes and
// reads 0; here such an access is also reported (it is always a firmware bug).
class GatedPeripheral : public Peripheral {
 public:
  GatedPeripheral(Peripheral &inner, std::function<bool(uint32_t offset)> clock_on, std::string name)
      : inner_(inner), clock_on_(std::move(clock_on)), name_(std::move(name)) {}
  const char *name() const override { return gated_ ? name_.c_str() : inner_.name(); }
  bool read(uint32_t offset, unsigned size, uint32_t &value) override {
    gated_ = !clock_on_(offset);
    return !gated_ && inner_.read(offset, size, value);
  }
  bool write(uint32_t offset, unsigned size, uint32_t value) override {
    gated_ = !clock_on_(offset);
    return !gated_ && inner_.write(offset, size, value);
  }
  void reset() override { inner_.reset(); }

 private:
  Peripheral &inner_;
  std::function<bool(uint32_t)> clock_on_;
  std::string name_;
  bool gated_ = false;
};

}  // namespace sf::emu
