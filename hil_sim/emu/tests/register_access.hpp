// Register access for the tests, as the core's bus would do it (offset, 32-bit).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>

#include "mmio.hpp"

namespace sf::emu::test {

inline uint32_t rd(Peripheral &p, uint32_t off) {
  uint32_t v = 0;
  EXPECT_TRUE(p.read(off, 4, v)) << "register 0x" << std::hex << off;
  return v;
}
inline void wr(Peripheral &p, uint32_t off, uint32_t v) {
  EXPECT_TRUE(p.write(off, 4, v)) << "register 0x" << std::hex << off;
}

}  // namespace sf::emu::test
