#include "fdcan.hpp"

#include <algorithm>
#include <cstring>

namespace sf::emu {

namespace {
// Message RAM layout of one FDCAN instance on the G4 (RM0440 44.3.3), byte offsets.
constexpr uint32_t kStdFilters = 0x000, kRxFifo0 = 0x0B0, kRxFifo1 = 0x188;
constexpr uint32_t kTxEvents = 0x260, kTxBuffers = 0x278, kElementBytes = 72;
constexpr unsigned kFifoDepth = 3, kTxBufferCount = 3, kStdFilterMax = 28;
// IR bits (G4 numbering).
constexpr unsigned kIrRf0n = 0, kIrRf0f = 1, kIrRf0l = 2, kIrRf1n = 3, kIrRf1f = 4, kIrRf1l = 5;
constexpr unsigned kIrTc = 7, kIrTfe = 9, kIrTefn = 10, kIrTeff = 11, kIrTefl = 12;
constexpr uint8_t kDlcBytes[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};

unsigned len_to_dlc(unsigned len) {
  for (unsigned d = 0; d < 16; ++d) {
    if (kDlcBytes[d] >= len) return d;
  }
  return 15;
}
}  // namespace

bool FdCanRam::read(uint32_t offset, unsigned size, uint32_t &value) {
  if (offset + size > kFdcanRamBytes) return false;
  value = 0;
  std::memcpy(&value, bytes_.data() + offset, size);
  return true;
}

bool FdCanRam::write(uint32_t offset, unsigned size, uint32_t value) {
  if (offset + size > kFdcanRamBytes) return false;
  std::memcpy(bytes_.data() + offset, &value, size);
  return true;
}

uint32_t FdCanRam::word(uint32_t offset) const {
  uint32_t v;
  std::memcpy(&v, bytes_.data() + offset, 4);
  return v;
}

void FdCanRam::set_word(uint32_t offset, uint32_t value) { std::memcpy(bytes_.data() + offset, &value, 4); }

void FdCan::reset() {
  cccr_ = 1;  // INIT
  nbtp_ = 0x06000A03u;
  dbtp_ = 0x00000A33u;
  test_ = rwd_ = tdcr_ = tscc_ = 0;
  tocc_ = 0xFFFF0000u;
  ir_ = ie_ = ils_ = ile_ = rxgfc_ = txbc_ = ckdiv_ = 0;
  xidam_ = 0x1FFFFFFFu;
  txbrp_ = txbto_ = txbcf_ = txbtie_ = txbcie_ = 0;
  rx_ = {};
  tx_order_.clear();
  tx_active_ = -1;
  tx_put_ = 0;
  tx_idle_at_ = clock_.cycles;
  tef_fill_ = tef_get_ = tef_put_ = 0;
  tef_lost_ = false;
  tsc_anchor_ = 0;
}

double FdCan::nominal_bitrate() const {
  const double tq = static_cast<double>(((nbtp_ >> 16) & 0x1FFu) + 1) / kCoreHz;
  return 1.0 / (tq * (3 + ((nbtp_ >> 8) & 0xFFu) + (nbtp_ & 0x7Fu)));
}

double FdCan::data_bitrate() const {
  const double tq = static_cast<double>(((dbtp_ >> 16) & 0x1Fu) + 1) / kCoreHz;
  return 1.0 / (tq * (3 + ((dbtp_ >> 8) & 0x1Fu) + ((dbtp_ >> 4) & 0xFu)));
}

uint64_t FdCan::frame_cycles(uint32_t t1, unsigned len) const {
  const bool fd = ((t1 >> 21) & 1u) && (cccr_ & (1u << 8));
  const bool brs = fd && ((t1 >> 20) & 1u) && (cccr_ & (1u << 9));
  // Bits of a base-format frame; stuffing adds about one bit in ten on typical payloads.
  double nominal_bits, data_bits;
  if (!fd) {
    nominal_bits = (1 + 11 + 3 + 4 + 8.0 * len + 16 + 2 + 7 + 3) * 1.1;
    data_bits = 0;
  } else {
    nominal_bits = (1 + 11 + 5) * 1.1 + 2 + 7 + 3;  // arbitration; ACK, EOF, IFS
    data_bits = (1 + 4 + 4 + 8.0 * len + (len <= 16 ? 17 : 21) + 1) * 1.1;
  }
  const double data_rate = brs ? data_bitrate() : nominal_bitrate();
  const double seconds = nominal_bits / nominal_bitrate() + data_bits / data_rate;
  return static_cast<uint64_t>(seconds * kCoreHz + 0.5);
}

void FdCan::start_tx(uint64_t at) {
  while (!tx_order_.empty()) {
    unsigned buffer = tx_order_.front();
    if ((txbc_ >> 24) & 1u) {  // TFQM = 1: queue mode, lowest identifier first
      auto best = tx_order_.begin();
      for (auto it = tx_order_.begin(); it != tx_order_.end(); ++it) {
        const uint32_t id = (ram_.word(kTxBuffers + *it * kElementBytes) >> 18) & 0x7FFu;
        if (id < ((ram_.word(kTxBuffers + *best * kElementBytes) >> 18) & 0x7FFu)) best = it;
      }
      buffer = *best;
      tx_order_.erase(best);
    } else {
      tx_order_.pop_front();
    }
    if (!((txbrp_ >> buffer) & 1u)) continue;  // cancelled meanwhile
    const uint32_t t1 = ram_.word(kTxBuffers + buffer * kElementBytes + 4);
    tx_active_ = static_cast<int>(buffer);
    tx_done_at_ = std::max(at, tx_idle_at_) + frame_cycles(t1, kDlcBytes[(t1 >> 16) & 0xFu]);
    return;
  }
}

void FdCan::finish_tx() {
  const unsigned b = static_cast<unsigned>(tx_active_);
  const uint32_t base = kTxBuffers + b * kElementBytes;
  const uint32_t t0 = ram_.word(base), t1 = ram_.word(base + 4);
  CanFdFrame f;
  const bool fd = ((t1 >> 21) & 1u) && (cccr_ & (1u << 8));
  f.id = (t0 >> 30) & 1u ? t0 & 0x1FFFFFFFu : (t0 >> 18) & 0x7FFu;
  f.len = fd ? kDlcBytes[(t1 >> 16) & 0xFu] : std::min<uint8_t>(kDlcBytes[(t1 >> 16) & 0xFu], 8);
  f.flags = static_cast<uint8_t>((fd ? kCanFdFlagFdf : 0) |
                                 (fd && ((t1 >> 20) & 1u) && (cccr_ & (1u << 9)) ? kCanFdFlagBrs : 0) |
                                 (fd && ((t0 >> 31) & 1u) ? kCanFdFlagEsi : 0));
  for (unsigned i = 0; i < f.len; i += 4) {
    const uint32_t w = ram_.word(base + 8 + i);
    std::memcpy(f.data.data() + i, &w, std::min(4u, f.len - i));
  }
  f.t_ns = cycles_to_ns(tx_done_at_);
  tx_out.push_back(f);
  ++tx_frames;
  txbrp_ &= ~(1u << b);
  txbto_ |= 1u << b;
  if ((txbtie_ >> b) & 1u) ir_ |= 1u << kIrTc;
  if ((t1 >> 23) & 1u) {  // EFC: store a TX event
    if (tef_fill_ < kFifoDepth) {
      ram_.set_word(kTxEvents + tef_put_ * 8, t0);
      ram_.set_word(kTxEvents + tef_put_ * 8 + 4, (t1 & 0xFF3F0000u) | (1u << 22) | (timestamp() & 0xFFFFu));
      tef_put_ = (tef_put_ + 1) % kFifoDepth;
      ++tef_fill_;
      ir_ |= 1u << kIrTefn;
      if (tef_fill_ == kFifoDepth) ir_ |= 1u << kIrTeff;
    } else {
      tef_lost_ = true;
      ir_ |= 1u << kIrTefl;
    }
  }
  tx_idle_at_ = tx_done_at_;
  tx_active_ = -1;
  if (txbrp_ == 0) ir_ |= 1u << kIrTfe;
}

void FdCan::advance() {
  const uint64_t now = clock_.cycles;
  for (;;) {
    const uint64_t tx_at = tx_active_ >= 0 ? tx_done_at_ : UINT64_MAX;
    const uint64_t rx_at = arrivals_.empty() ? UINT64_MAX : ns_to_cycles(arrivals_.front().t_ns);
    if (std::min(tx_at, rx_at) > now) break;
    if (tx_at <= rx_at) {
      finish_tx();
      if (online()) start_tx(tx_idle_at_);
    } else {
      const CanFdFrame f = arrivals_.front();
      arrivals_.pop_front();
      receive(f);
    }
  }
}

void FdCan::push_rx(const CanFdFrame &frame) {
  CanFdFrame f = frame;
  f.t_ns = std::max(f.t_ns, clock_.ns());
  auto at = std::upper_bound(arrivals_.begin(), arrivals_.end(), f,
                             [](const CanFdFrame &a, const CanFdFrame &b) { return a.t_ns < b.t_ns; });
  arrivals_.insert(at, f);
}

void FdCan::receive(const CanFdFrame &f) {
  if (!online() || !(cccr_ & (1u << 8)) || f.id > 0x7FF) {
    // Offline, an FD frame without FDOE (a protocol error for this node), or an extended ID
    // (the foot bus uses 11-bit IDs only): not received.
    ++rx_rejected;
    return;
  }
  const unsigned lss = std::min<unsigned>((rxgfc_ >> 16) & 0x1Fu, kStdFilterMax);
  for (unsigned i = 0; i < lss; ++i) {
    const uint32_t e = ram_.word(kStdFilters + 4 * i);
    const unsigned sft = e >> 30, sfec = (e >> 27) & 7u;
    const uint32_t id1 = (e >> 16) & 0x7FFu, id2 = e & 0x7FFu;
    if (sfec == 0 || sft == 3) continue;
    const bool match = sft == 0   ? (f.id >= id1 && f.id <= id2)
                       : sft == 1 ? (f.id == id1 || f.id == id2)
                                  : ((f.id & id2) == (id1 & id2));
    if (!match) continue;
    if (sfec == 3 || sfec == 4 || sfec == 7) {  // reject, or priority only (no store)
      ++rx_rejected;
      return;
    }
    store(sfec == 1 || sfec == 5 ? 0 : 1, f, i, true);
    return;
  }
  const unsigned anfs = (rxgfc_ >> 4) & 3u;
  if (anfs >= 2) {
    ++rx_rejected;
    return;
  }
  store(anfs, f, 0, false);
}

void FdCan::store(unsigned fifo, const CanFdFrame &f, unsigned filter_index, bool matched) {
  RxFifo &q = rx_[fifo];
  const bool overwrite = (rxgfc_ >> (fifo == 0 ? 9 : 8)) & 1u;
  if (q.fill == kFifoDepth) {
    if (!overwrite) {
      ir_ |= 1u << (fifo == 0 ? kIrRf0l : kIrRf1l);
      ++rx_lost;
      return;
    }
    q.get = (q.get + 1) % kFifoDepth;  // overwrite mode: the oldest element goes
    --q.fill;
  }
  const uint32_t base = (fifo == 0 ? kRxFifo0 : kRxFifo1) + q.put * kElementBytes;
  const bool fd = true;  // the foot bus carries FD frames only
  const unsigned len = std::min<unsigned>(f.len, 64);
  ram_.set_word(base, (f.id << 18) | ((f.flags & kCanFdFlagEsi) ? 1u << 31 : 0u));
  ram_.set_word(base + 4, (timestamp() & 0xFFFFu) | (len_to_dlc(len) << 16) |
                              ((f.flags & kCanFdFlagBrs) ? 1u << 20 : 0u) | (fd ? 1u << 21 : 0u) |
                              (filter_index << 24) | (matched ? 0u : 1u << 31));
  for (unsigned i = 0; i < 64; i += 4) {
    uint32_t w = 0;
    if (i < len) std::memcpy(&w, f.data.data() + i, std::min(4u, len - i));
    ram_.set_word(base + 8 + i, w);
  }
  q.put = (q.put + 1) % kFifoDepth;
  ++q.fill;
  ++rx_frames;
  ir_ |= 1u << (fifo == 0 ? kIrRf0n : kIrRf1n);
  if (q.fill == kFifoDepth) ir_ |= 1u << (fifo == 0 ? kIrRf0f : kIrRf1f);
}

uint32_t FdCan::rxfs(unsigned fifo) const {
  const RxFifo &q = rx_[fifo];
  // RFnL mirrors IR.RFnL (cleared with it).
  const bool lost = (ir_ >> (fifo == 0 ? kIrRf0l : kIrRf1l)) & 1u;
  return q.fill | (q.get << 8) | (q.put << 16) | (q.fill == kFifoDepth ? 1u << 24 : 0u) | (lost ? 1u << 25 : 0u);
}

void FdCan::ack_rx(unsigned fifo, unsigned index) {
  RxFifo &q = rx_[fifo];
  if (index >= kFifoDepth || q.fill == 0) return;
  const unsigned released = (index + kFifoDepth - q.get) % kFifoDepth + 1;
  if (released > q.fill) return;
  q.fill -= released;
  q.get = (index + 1) % kFifoDepth;
}

uint32_t FdCan::txfqs() const {
  unsigned pending = 0;
  for (unsigned b = 0; b < kTxBufferCount; ++b) pending += (txbrp_ >> b) & 1u;
  const unsigned free_level = kTxBufferCount - pending;
  unsigned get = tx_put_;
  for (unsigned k = 0; k < kTxBufferCount; ++k) {
    const unsigned b = (tx_put_ + k) % kTxBufferCount;
    if ((txbrp_ >> b) & 1u) {
      get = b;
      break;
    }
  }
  return free_level | (get << 8) | (tx_put_ << 16) | (free_level == 0 ? 1u << 21 : 0u);
}

uint32_t FdCan::timestamp() const {
  if ((tscc_ & 3u) != 1u) return 0;  // TSS = 1: counter of nominal bit times / (TCP + 1)
  const double bits = static_cast<double>(clock_.cycles) / kCoreHz * nominal_bitrate();
  return (static_cast<uint32_t>(bits / (((tscc_ >> 16) & 0xFu) + 1)) + tsc_anchor_) & 0xFFFFu;
}

unsigned FdCan::group_of(unsigned bit) const {
  // ILS groups on the G4: RXFIFO0, RXFIFO1, SMSG (TC, TCF), TFERR (TFE, TEF*), MISC, BERR, PERR.
  unsigned group = bit <= 2 ? 0 : bit <= 5 ? 1 : bit <= 8 ? 2 : bit <= 12 ? 3 : bit <= 17 ? 4 : bit <= 21 ? 5 : 6;
  if (bit == 6) group = 4;  // HPM is MISC
  return (ils_ >> group) & 1u;
}

bool FdCan::line_active(unsigned line) const {
  if (!((ile_ >> line) & 1u)) return false;
  const uint32_t active = ir_ & ie_;
  for (unsigned bit = 0; bit < 24; ++bit) {
    if (((active >> bit) & 1u) && group_of(bit) == line) return true;
  }
  return false;
}

uint64_t FdCan::next_line_event(unsigned line) const {
  if (!((ile_ >> line) & 1u)) return UINT64_MAX;
  if (line_active(line)) return clock_.cycles;
  uint64_t next = UINT64_MAX;
  auto enabled = [&](unsigned bit) { return ((ie_ >> bit) & 1u) && group_of(bit) == line; };
  if (!arrivals_.empty() && (enabled(kIrRf0n) || enabled(kIrRf1n))) {
    next = ns_to_cycles(arrivals_.front().t_ns);
  }
  if (tx_active_ >= 0 && (enabled(kIrTc) || enabled(kIrTfe))) next = std::min(next, tx_done_at_);
  return next;
}

bool FdCan::read_word(uint32_t off, uint32_t &v) {
  advance();
  switch (off) {
    case 0x00: v = 0x32141218u; return true;  // CREL
    case 0x04: v = 0x87654321u; return true;  // ENDN
    case 0x0C: v = dbtp_; return true;
    case 0x10: v = test_; return true;
    case 0x14: v = rwd_; return true;
    case 0x18: v = cccr_; return true;
    case 0x1C: v = nbtp_; return true;
    case 0x20: v = tscc_; return true;
    case 0x24: v = timestamp(); return true;
    case 0x28: v = tocc_; return true;
    case 0x2C: v = 0xFFFFu; return true;                     // TOCV: timeout counter unused
    case 0x40: v = 0; return true;                           // ECR: no errors on the simulated bus
    case 0x44: v = online() ? 0x70Fu : 0x707u; return true;  // PSR: LEC/DLEC no change, ACT idle
    case 0x48: v = tdcr_; return true;
    case 0x50: v = ir_; return true;
    case 0x54: v = ie_; return true;
    case 0x58: v = ils_; return true;
    case 0x5C: v = ile_; return true;
    case 0x80: v = rxgfc_; return true;
    case 0x84: v = xidam_; return true;
    case 0x88: v = 0; return true;  // HPMS
    case 0x90: v = rxfs(0); return true;
    case 0x98: v = rxfs(1); return true;
    case 0x94:
    case 0x9C: v = 0; return true;
    case 0xC0: v = txbc_; return true;
    case 0xC4: v = txfqs(); return true;
    case 0xC8: v = txbrp_; return true;
    case 0xCC:
    case 0xD0: v = 0; return true;
    case 0xD4: v = txbto_; return true;
    case 0xD8: v = txbcf_; return true;
    case 0xDC: v = txbtie_; return true;
    case 0xE0: v = txbcie_; return true;
    case 0xE4:
      v = tef_fill_ | (tef_get_ << 8) | (tef_put_ << 16) | (tef_fill_ == kFifoDepth ? 1u << 24 : 0u) |
          (tef_lost_ ? 1u << 25 : 0u);
      return true;
    case 0xE8: v = 0; return true;
    case 0x100: v = ckdiv_; return true;
    default: return false;
  }
}

bool FdCan::write_word(uint32_t off, uint32_t v) {
  advance();
  const bool cfg = configurable();
  switch (off) {
    case 0x0C:
      if (cfg) dbtp_ = v & 0x009F1FFFu;
      return true;
    case 0x10:
      if (cfg) test_ = v & 0x70u;
      return true;
    case 0x14:
      if (cfg) rwd_ = v & 0xFFu;
      return true;
    case 0x18: {
      uint32_t next = (cccr_ & ~1u) | (v & 1u);                      // INIT: always
      if ((cccr_ & 1u) && (v & 1u)) next = (next & ~2u) | (v & 2u);  // CCE: only in INIT
      if (cfg) next = (next & ~0xF3E4u) | (v & 0xF3E4u);             // protected bits
      next = (next & ~0x10u) | (v & 0x10u);                          // CSR
      if (!(next & 1u)) next &= ~2u;                                 // leaving INIT clears CCE
      const bool joins = (cccr_ & 1u) && !(next & 1u);
      cccr_ = next;
      if (joins) {  // leaves INIT: joins the bus, pending requests go out
        tx_idle_at_ = clock_.cycles;
        if (tx_active_ < 0) start_tx(clock_.cycles);
      }
      return true;
    }
    case 0x1C:
      if (cfg) nbtp_ = v;
      return true;
    case 0x20:
      if (cfg) tscc_ = v & 0x000F0003u;
      return true;
    case 0x24: tsc_anchor_ = 0; return true;  // any write resets the counter (approximately)
    case 0x28:
      if (cfg) tocc_ = v;
      return true;
    case 0x2C: return true;
    case 0x48:
      if (cfg) tdcr_ = v & 0x7F7Fu;
      return true;
    case 0x50: ir_ &= ~v; return true;  // write 1 to clear
    case 0x54: ie_ = v & 0xFFFFFFu; return true;
    case 0x58: ils_ = v & 0x7Fu; return true;
    case 0x5C: ile_ = v & 3u; return true;
    case 0x80:
      if (cfg) rxgfc_ = v & 0x0F1F033Fu;
      return true;
    case 0x84:
      if (cfg) xidam_ = v & 0x1FFFFFFFu;
      return true;
    case 0x90:
    case 0x98: return true;
    case 0x94: ack_rx(0, v & 7u); return true;
    case 0x9C: ack_rx(1, v & 7u); return true;
    case 0xC0:
      if (cfg) txbc_ = v & 0x01000000u;
      return true;
    case 0xCC: {  // TXBAR: request transmission of buffers
      for (unsigned b = 0; b < kTxBufferCount; ++b) {
        if (((v >> b) & 1u) && !((txbrp_ >> b) & 1u)) {
          txbrp_ |= 1u << b;
          txbto_ &= ~(1u << b);
          txbcf_ &= ~(1u << b);
          tx_order_.push_back(b);
          if (b == tx_put_) tx_put_ = (tx_put_ + 1) % kTxBufferCount;
        }
      }
      ir_ &= ~(1u << kIrTfe);
      if (tx_active_ < 0 && online()) start_tx(clock_.cycles);  // the wire is free: go now
      return true;
    }
    case 0xD0:  // TXBCR: cancel requests not yet on the wire
      for (unsigned b = 0; b < kTxBufferCount; ++b) {
        if (((v >> b) & 1u) && ((txbrp_ >> b) & 1u) && tx_active_ != static_cast<int>(b)) {
          txbrp_ &= ~(1u << b);
          txbcf_ |= 1u << b;
        }
      }
      return true;
    case 0xDC: txbtie_ = v & 7u; return true;
    case 0xE0: txbcie_ = v & 7u; return true;
    case 0xE8: {  // TXEFA: acknowledge TX events up to this index
      const unsigned idx = v & 3u;
      if (tef_fill_ > 0 && idx < kFifoDepth) {
        const unsigned released = (idx + kFifoDepth - tef_get_) % kFifoDepth + 1;
        if (released <= tef_fill_) {
          tef_fill_ -= released;
          tef_get_ = (idx + 1) % kFifoDepth;
        }
      }
      return true;
    }
    case 0x100:
      if (cfg) ckdiv_ = v & 0xFu;
      return true;
    default: return false;
  }
}

}  // namespace sf::emu
