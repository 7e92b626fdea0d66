// SPDX-License-Identifier: LGPL-3.0-or-later
// An allocator for the large arrays of graph searches: blocks of 2 MiB and
// more are aligned to 2 MiB and offered to the kernel for transparent huge
// pages (Linux madvise; elsewhere, and below that size, plain operator new).
// Searches that touch such arrays out of order spend far less on TLB misses
// and page faults.
#ifndef PONYX_CORE_BIG_ALLOCATOR_HPP
#define PONYX_CORE_BIG_ALLOCATOR_HPP

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ponyx::internal {

template <class T>
struct Big_allocator {
  using value_type = T;
  static constexpr std::size_t huge = std::size_t(1) << 21;

  Big_allocator() = default;
  template <class U>
  Big_allocator(const Big_allocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + huge - 1) / huge * huge;
    void* p = std::aligned_alloc(huge, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure changes nothing
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < huge)
      ::operator delete(p);
    else
      std::free(p);
  }

  template <class U>
  bool operator==(const Big_allocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const Big_allocator<U>&) const noexcept {
    return false;
  }
};

template <class T>
using Big_vector = std::vector<T, Big_allocator<T>>;

/// A sequence that grows in chunks of 2^17 elements: no element is ever
/// moved, no large block reallocated; read back in order, a chunk at a time
/// released (`drain`).
template <class T>
class Chunked {
 public:
  static constexpr std::size_t bits = 17, chunk = std::size_t(1) << bits;
  std::size_t size() const { return size_; }
  void push_back(const T& x) {
    if (size_ == chunks_.size() * chunk) chunks_.emplace_back().reserve(chunk);
    chunks_.back().push_back(x);
    ++size_;
  }
  T& operator[](std::size_t i) { return chunks_[i >> bits][i & (chunk - 1)]; }
  const T& operator[](std::size_t i) const { return chunks_[i >> bits][i & (chunk - 1)]; }
  /// f(x) for every element in order, each chunk freed once read; empty after.
  template <class F>
  void drain(F&& f) {
    for (auto& c : chunks_) {
      for (const T& x : c) f(x);
      Big_vector<T>().swap(c);
    }
    chunks_.clear();
    size_ = 0;
  }

 private:
  std::vector<Big_vector<T>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace ponyx::internal

#endif
