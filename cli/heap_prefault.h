// Start-up time: the pages of the heap that malloc has taken from the system but not yet
// handed out, mapped in one system call instead of one page fault each.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#if __GLIBC_PREREQ(2, 33)  // mallinfo2
#define LTLC_HEAP_TOP_KNOWN 1
#endif
#endif

namespace ltlc::cli {

// The page-aligned range [first, last) of malloc's top chunk (the end of the heap that
// no allocation uses yet), or an empty range where that is not known.
struct PageRange {
  std::uintptr_t first = 0;
  std::uintptr_t last = 0;
};

inline PageRange heap_top_pages() {
#ifdef LTLC_HEAP_TOP_KNOWN
  // glibc's main arena grows by sbrk and its top chunk ends at the break; keepcost is
  // the top chunk's size.
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::size_t top = mallinfo2().keepcost;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  if (end == static_cast<std::uintptr_t>(-1) || top == 0 || top > end || page == 0) return {};
  return {(end - top) & ~(page - 1), end};
#else
  return {};
#endif
}

// On the VMs measured an anonymous page's first write costs 7.4 µs as a page fault and
// 3.9 µs when MADV_POPULATE_WRITE (Linux 5.14) maps it (docs/benchmarks.md, "Start-up:
// code layout"); BuDDy's tables and the first allocations of a translation fill the
// 60 KB that malloc's first extension of the heap leaves unused, so mapping it at once
// takes 15 of the 85 page faults of `ltlc translate -f p`.  Only worth it where the
// pages are written soon (the one-formula translation, cli/main.cpp).  A kernel without
// MADV_POPULATE_WRITE refuses the call, which changes nothing.
inline void prefault_heap_top() {
#if defined(LTLC_HEAP_TOP_KNOWN) && defined(MADV_POPULATE_WRITE)
  const PageRange r = heap_top_pages();
  if (r.last > r.first)
    (void)madvise(reinterpret_cast<void*>(r.first), r.last - r.first, MADV_POPULATE_WRITE);
#endif
}

}  // namespace ltlc::cli
