// Every allocation of 4 kB or more starts on a cache line (64 bytes), so that the grain and
// pair arrays (std::vector) start on one. glibc's malloc returns 16-byte alignment, and a large
// block comes from mmap at 16 bytes past a page: every 64-byte AVX-512 load or store of the
// step's per-grain loops (pack, kick-drift: simd_width 8, core/simd.hpp) then spanned two
// cache lines, and those loads and stores cost nearly twice as much (what it gained is in
// reports/performance/history.md). Alignment changes no arithmetic: the same bits.
// This replaces the global operator new / delete (C++17 [new.delete]: a program may define
// them once); being in dem2d_lib, it is linked into every program that uses the library,
// since they all call operator new. Smaller blocks keep malloc's own fast path; memory from
// both is released with free().
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t line = 64;
constexpr std::size_t large = 4096;

void* allocate(std::size_t n) {
  void* p = n >= large ? std::aligned_alloc(line, (n + line - 1) / line * line) : std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
