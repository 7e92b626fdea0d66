// SPDX-License-Identifier: LGPL-3.0-or-later
// The command-line tool's global operator new: blocks of 2 MiB and more
// (the arrays of large graphs, files read whole) are aligned to 2 MiB and
// offered to the kernel for transparent huge pages (Linux madvise), which
// spares the page faults and TLB misses of first touching them; smaller
// blocks are plain malloc. Failure throws std::bad_alloc, as the standard
// operator new does. The library itself does not replace operator new.
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace {

constexpr std::size_t huge = std::size_t(1) << 21;

void* allocate(std::size_t bytes) {
  if (bytes == 0) bytes = 1;
  if (bytes < huge) return std::malloc(bytes);
  const std::size_t rounded = (bytes + huge - 1) / huge * huge;
  if (rounded < bytes) return nullptr;
  void* p = std::aligned_alloc(huge, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (p) madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure changes nothing
#endif
  return p;
}

}  // namespace

void* operator new(std::size_t bytes) {
  if (void* p = allocate(bytes)) return p;
  throw std::bad_alloc();
}

void* operator new[](std::size_t bytes) {
  if (void* p = allocate(bytes)) return p;
  throw std::bad_alloc();
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
