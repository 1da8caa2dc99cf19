// Counts heap allocations made by this process while counting is on: malloc, calloc,
// realloc, the aligned allocators and every operator new are interposed (glibc resolves them
// to the executable's definitions first, for the shared libraries too).
#pragma once

#include <cstddef>

namespace sf::host::test {

void alloc_counting(bool on);
std::size_t alloc_count();

// RAII: counts allocations within its scope.
class AllocScope {
 public:
  AllocScope() { alloc_counting(true); }
  ~AllocScope() { alloc_counting(false); }
  AllocScope(const AllocScope &) = delete;
  AllocScope &operator=(const AllocScope &) = delete;
};

}  // namespace sf::host::test
