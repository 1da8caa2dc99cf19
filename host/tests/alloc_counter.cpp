#include "alloc_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

extern "C" {
void *__libc_malloc(std::size_t);
void *__libc_calloc(std::size_t, std::size_t);
void *__libc_realloc(void *, std::size_t);
void *__libc_memalign(std::size_t, std::size_t);
void __libc_free(void *);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_count{0};
inline void note() {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_count.fetch_add(1, std::memory_order_relaxed);
    // SF_ALLOC_ABORT=1 turns a counted allocation into an abort, so a debugger shows where.
    if (std::getenv("SF_ALLOC_ABORT") != nullptr) std::abort();
  }
}
}  // namespace

namespace sf::host::test {
void alloc_counting(bool on) { g_counting.store(on); }
std::size_t alloc_count() { return g_count.load(); }
}  // namespace sf::host::test

extern "C" {
void *malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void *calloc(std::size_t n, std::size_t s) {
  note();
  return __libc_calloc(n, s);
}
void *realloc(void *p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void free(void *p) { __libc_free(p); }
int posix_memalign(void **out, std::size_t align, std::size_t n) {
  note();
  *out = __libc_memalign(align, n);
  return *out ? 0 : 12;  // ENOMEM
}
void *aligned_alloc(std::size_t align, std::size_t n) {
  note();
  return __libc_memalign(align, n);
}
void *memalign(std::size_t align, std::size_t n) {
  note();
  return __libc_memalign(align, n);
}
}

// operator new goes through malloc in libstdc++, but count it explicitly so a libstdc++ that
// does not is covered as well (each allocation is then counted once here, once in malloc:
// the test only asserts zero).
void *operator new(std::size_t n) {
  note();
  void *p = __libc_malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
void *operator new[](std::size_t n) { return operator new(n); }
void *operator new(std::size_t n, std::align_val_t a) {
  note();
  void *p = __libc_memalign(static_cast<std::size_t>(a), n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
void *operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void *p) noexcept { __libc_free(p); }
void operator delete[](void *p) noexcept { __libc_free(p); }
void operator delete(void *p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void *p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void *p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void *p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void *p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void *p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
