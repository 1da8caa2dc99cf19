#include "mmio.hpp"

#include <cstdio>

namespace sf::emu {

namespace {
constexpr uint32_t kPage = 0x1000;
uint32_t lane_mask(unsigned size) { return size >= 4 ? 0xFFFFFFFFu : (1u << (8 * size)) - 1u; }
bool in_catch_all_region(uint32_t address) {
  // Peripherals, the core's private bus, and system memory + OTP + unique ID + option bytes.
  return (address >= 0x40000000u && address < 0x60000000u) || address >= 0xE0000000u ||
         (address >= 0x1FFF0000u && address < 0x20000000u);
}
}  // namespace

bool WordPeripheral::read(uint32_t offset, unsigned size, uint32_t &value) {
  uint32_t word = 0;
  if (!read_word(offset & ~3u, word)) return false;
  value = (word >> (8 * (offset & 3u))) & lane_mask(size);
  return true;
}

bool WordPeripheral::write(uint32_t offset, unsigned size, uint32_t value) {
  if (size >= 4 && (offset & 3u) == 0) return write_word(offset, value);
  uint32_t word = 0;
  if (!read_word(offset & ~3u, word)) return false;
  const unsigned shift = 8 * (offset & 3u);
  const uint32_t mask = lane_mask(size) << shift;
  return write_word(offset & ~3u, (word & ~mask) | ((value << shift) & mask));
}

void UnmodelledLog::report(UnmodelledAccess access, const char *where) {
  ++count_;
  access.peripheral = where;
  if (!seen_.insert({access.address, access.write}).second) return;
  if (distinct_.size() < 256) distinct_.push_back(access);
  if (print_ && access.write) {
    std::fprintf(stderr, "emu: unmodelled write of %u bytes, value 0x%08X, at 0x%08X (%s), block pc 0x%08X\n",
                 access.size, access.value, access.address, where, access.pc);
  } else if (print_) {
    std::fprintf(stderr, "emu: unmodelled read of %u bytes at 0x%08X (%s), block pc 0x%08X\n", access.size,
                 access.address, where, access.pc);
  }
}

void MmioBus::attach(uint32_t base, uint32_t size, Peripheral *peripheral) {
  for (uint32_t page = base & ~(kPage - 1); page < base + size; page += kPage) {
    auto &slot = pages_[page];
    if (!slot) slot = std::make_unique<Page>(Page{this, page, {}});
    slot->windows.push_back({base, size, peripheral});
  }
  peripherals_.push_back(peripheral);
}

void MmioBus::map_page(uc_engine *uc, Page &page) {
  const uc_err err = uc_mmio_map(uc, page.base, kPage, on_read, &page, on_write, &page);
  if (err != UC_ERR_OK) {
    throw EmuError("uc_mmio_map at 0x" + std::to_string(page.base) + ": " + uc_strerror(err));
  }
}

void MmioBus::map(uc_engine *uc) {
  for (auto &[base, page] : pages_) map_page(uc, *page);
}

bool MmioBus::map_catch_all(uc_engine *uc, uint32_t address) {
  if (!in_catch_all_region(address)) return false;
  const uint32_t base = address & ~(kPage - 1);
  auto &slot = pages_[base];
  if (slot) return false;  // mapped already: not an unmapped access we can explain
  slot = std::make_unique<Page>(Page{this, base, {}});
  map_page(uc, *slot);
  return true;
}

void MmioBus::reset_all() {
  for (Peripheral *p : peripherals_) p->reset();
}

bool MmioBus::debug_read(uint32_t address, unsigned size, uint32_t &value) {
  const auto page = pages_.find(address & ~(kPage - 1));
  const Window *w = page == pages_.end() ? nullptr : find(*page->second, address);
  return w && w->peripheral->read(address - w->base, size, value);
}

bool MmioBus::debug_write(uint32_t address, unsigned size, uint32_t value) {
  const auto page = pages_.find(address & ~(kPage - 1));
  const Window *w = page == pages_.end() ? nullptr : find(*page->second, address);
  return w && w->peripheral->write(address - w->base, size, value);
}

const MmioBus::Window *MmioBus::find(const Page &page, uint32_t address) const {
  for (const Window &w : page.windows) {
    if (address >= w.base && address - w.base < w.size) return &w;
  }
  return nullptr;
}

uint64_t MmioBus::on_read(uc_engine *, uint64_t offset, unsigned size, void *user) {
  auto &page = *static_cast<Page *>(user);
  const uint32_t address = page.base + static_cast<uint32_t>(offset);
  uint32_t value = 0;
  if (address - 0x40000000u < 0x20000u) ++page.bus->apb_accesses;
  const Window *w = page.bus->find(page, address);
  if (!w || !w->peripheral->read(address - w->base, size, value)) {
    page.bus->log_.report({address, page.bus->pc_, 0, static_cast<uint8_t>(size), false},
                          w ? w->peripheral->name() : "no peripheral");
    value = 0;
  }
  return value;
}

void MmioBus::on_write(uc_engine *, uint64_t offset, unsigned size, uint64_t value, void *user) {
  auto &page = *static_cast<Page *>(user);
  const uint32_t address = page.base + static_cast<uint32_t>(offset);
  const auto v = static_cast<uint32_t>(value);
  if (address - 0x40000000u < 0x20000u) ++page.bus->apb_accesses;
  const Window *w = page.bus->find(page, address);
  if (!w || !w->peripheral->write(address - w->base, size, v)) {
    page.bus->log_.report({address, page.bus->pc_, v, static_cast<uint8_t>(size), true},
                          w ? w->peripheral->name() : "no peripheral");
  }
}

}  // namespace sf::emu
