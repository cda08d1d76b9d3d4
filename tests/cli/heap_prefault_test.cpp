// cli/heap_prefault.h: after prefault_heap_top, every page of malloc's top chunk is
// resident (mincore), which is what saves the page faults of the first writes.
#include "cli/heap_prefault.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace {

TEST(HeapPrefault, TopChunkIsResidentAfterwards) {
#if !defined(__linux__) || !defined(__GLIBC__) || !defined(MADV_POPULATE_WRITE) || \
    defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "no glibc heap or no MADV_POPULATE_WRITE here";
#else
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  {
    // Kernels before 5.14 do not know the advice (EINVAL); prefault_heap_top then does
    // nothing, by design.
    void* probe = mmap(nullptr, page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    ASSERT_NE(probe, MAP_FAILED);
    const int known = madvise(probe, page, MADV_POPULATE_WRITE);
    munmap(probe, page);
    if (known != 0) GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE";
  }
  const auto missing_pages = [page](ltlc::cli::PageRange r) {
    std::vector<unsigned char> resident((r.last - r.first) / page);
    EXPECT_EQ(mincore(reinterpret_cast<void*>(r.first), r.last - r.first, resident.data()), 0);
    std::size_t missing = 0;
    for (unsigned char v : resident) missing += (v & 1) == 0;
    return missing;
  };
  // Make the heap grow, so that its top chunk is fresh memory, not yet written (a
  // request larger than the top, below the mmap threshold).
  const ltlc::cli::PageRange before = ltlc::cli::heap_top_pages();
  ASSERT_GT(before.last, before.first) << "no top chunk";
  void* grow = std::malloc(before.last - before.first + 16 * 1024);
  ASSERT_NE(grow, nullptr);
  const ltlc::cli::PageRange fresh = ltlc::cli::heap_top_pages();
  ASSERT_GT(fresh.last, fresh.first) << "no top chunk";
  EXPECT_GT(missing_pages(fresh), 0U) << "the new top chunk is resident already";
  ltlc::cli::prefault_heap_top();
  const ltlc::cli::PageRange r = ltlc::cli::heap_top_pages();
  EXPECT_EQ(r.first, fresh.first);
  EXPECT_EQ(missing_pages(r), 0U) << "of " << (r.last - r.first) / page << " pages";
  std::free(grow);
#endif
}

}  // namespace
