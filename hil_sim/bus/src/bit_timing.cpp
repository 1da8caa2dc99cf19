#include "sf/bus/bit_timing.hpp"

#include <cstddef>
#include <vector>

namespace sf::bus {
namespace {

constexpr unsigned kFdLengths[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};

void push_bits(std::vector<uint8_t> &bits, uint32_t value, unsigned count) {
  for (unsigned i = count; i-- > 0;) bits.push_back(static_cast<uint8_t>((value >> i) & 1u));
}

// Stuff bits the transmitter inserts into `bits` (after 5 equal bits, one opposite bit).
unsigned dynamic_stuff_bits(const std::vector<uint8_t> &bits, std::vector<unsigned> &at) {
  unsigned inserted = 0, run = 0;
  uint8_t last = 2;
  for (size_t i = 0; i < bits.size(); ++i) {
    run = (bits[i] == last) ? run + 1 : 1;
    last = bits[i];
    if (run == 5) {
      at.push_back(static_cast<unsigned>(i));
      ++inserted;
      last = static_cast<uint8_t>(!last);  // the stuff bit begins the next run
      run = 1;
    }
  }
  return inserted;
}

}  // namespace

bool valid_fd_length(unsigned len) {
  for (unsigned l : kFdLengths)
    if (l == len) return true;
  return false;
}

unsigned fd_dlc(unsigned len) {
  for (unsigned d = 0; d < 16; ++d)
    if (kFdLengths[d] == len) return d;
  return 15;
}

FrameTiming frame_timing(const Frame &f, const BitRates &rates) {
  const bool brs = (f.flags & kFlagBrs) != 0;
  // Arbitration field: SOF, ID(11), RRS, IDE, FDF, res, BRS — all at the nominal rate.
  std::vector<uint8_t> bits;
  bits.push_back(0);  // SOF (dominant)
  push_bits(bits, f.id & 0x7FFu, 11);
  push_bits(bits, 0, 1);  // RRS
  push_bits(bits, 0, 1);  // IDE (standard ID)
  push_bits(bits, 1, 1);  // FDF
  push_bits(bits, 0, 1);  // res
  push_bits(bits, brs ? 1u : 0u, 1);
  const size_t arbitration_end = bits.size();
  push_bits(bits, (f.flags & kFlagEsi) ? 1u : 0u, 1);
  push_bits(bits, fd_dlc(f.len), 4);
  for (unsigned i = 0; i < f.len; ++i) push_bits(bits, f.data[i], 8);
  std::vector<unsigned> stuffed_at;
  const unsigned dynamic = dynamic_stuff_bits(bits, stuffed_at);
  unsigned stuff_nominal = 0;
  for (unsigned pos : stuffed_at)
    if (pos < arbitration_end) ++stuff_nominal;

  // Stuff count (4 bits incl. parity) + CRC 17 (<= 16 bytes) or 21, each with a fixed stuff
  // bit per 4 bits, plus the fixed stuff bit in front of the stuff count.
  const unsigned crc_len = f.len <= 16 ? 17 : 21;
  const unsigned fixed = 1 + (crc_len + 3) / 4;
  const unsigned data_phase =
      static_cast<unsigned>(bits.size() - arbitration_end) + (dynamic - stuff_nominal) + 4 + crc_len + fixed;
  // CRC delimiter, ACK slot, ACK delimiter, EOF (7), intermission (3): nominal.
  const unsigned tail = 1 + 1 + 1 + 7 + 3;

  FrameTiming t;
  t.nominal_bits = static_cast<unsigned>(arbitration_end) + stuff_nominal + tail;
  t.data_bits = data_phase;
  t.stuff_bits = dynamic + fixed;
  const uint64_t data_bps = brs ? rates.data_bps : rates.nominal_bps;
  // exact integer ns: bits * 1e9 / rate, rounded up
  t.duration_ns = (uint64_t{t.nominal_bits} * 1'000'000'000ull + rates.nominal_bps - 1) / rates.nominal_bps +
                  (uint64_t{t.data_bits} * 1'000'000'000ull + data_bps - 1) / data_bps;
  return t;
}

}  // namespace sf::bus
