// The executable's operator new and delete (cli/small_objects.cpp, Note [small
// objects]), linked into this test as into `ltlc`: every block must be aligned, hold
// what was written to it until it is freed, and never overlap another live block,
// whatever the order of allocations and frees; checked against a record of the live
// blocks kept outside the allocator (malloc'd).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

struct Live {
  unsigned char* p;
  std::size_t n;
  unsigned char fill;
};

// n random operations on sizes up to max_size: allocate (and fill) or free a random
// live block (checking its fill first).  Returns the number of failures.
int churn(std::uint64_t seed, int n, std::size_t max_size) {
  std::mt19937_64 rng(seed);
  Live* live = static_cast<Live*>(std::malloc(sizeof(Live) * static_cast<std::size_t>(n)));
  std::size_t count = 0;
  int failures = 0;
  auto check = [&](const Live& b) {
    for (std::size_t i = 0; i < b.n; ++i)
      if (b.p[i] != static_cast<unsigned char>(b.fill + i)) return false;
    return true;
  };
  for (int op = 0; op < n; ++op) {
    if (count == 0 || rng() % 3 != 0) {
      const std::size_t size = rng() % (max_size + 1);
      auto* p = static_cast<unsigned char*>(::operator new(size));
      if (reinterpret_cast<std::uintptr_t>(p) % __STDCPP_DEFAULT_NEW_ALIGNMENT__ != 0) ++failures;
      const auto fill = static_cast<unsigned char>(rng());
      for (std::size_t i = 0; i < size; ++i) p[i] = static_cast<unsigned char>(fill + i);
      live[count++] = {p, size, fill};
    } else {
      const std::size_t k = rng() % count;
      if (!check(live[k])) ++failures;
      if (rng() % 2 == 0)
        ::operator delete(live[k].p);
      else
        ::operator delete(live[k].p, live[k].n);
      live[k] = live[--count];
    }
  }
  // Every live block still holds its fill (no two overlapped), then all are freed.
  for (std::size_t k = 0; k < count; ++k) {
    if (!check(live[k])) ++failures;
    ::operator delete(live[k].p);
  }
  std::free(live);
  return failures;
}

TEST(SmallObjects, BlocksKeepTheirContents) {
  EXPECT_EQ(churn(1, 200000, 1100), 0);  // the small classes (to 1 KiB) and past them
  EXPECT_EQ(churn(2, 20000, 70000), 0);  // mostly malloc's blocks, past a chunk
  EXPECT_EQ(churn(3, 100000, 17), 0);    // the two smallest classes
}

TEST(SmallObjects, ThreadsFreeEachOthersBlocks) {
  // Blocks allocated by one thread and freed by another go to the freeing thread's
  // lists; both threads then reuse them.
  std::vector<std::string*> made;
  for (int i = 0; i < 10000; ++i)
    made.push_back(new std::string(std::to_string(i) + std::string(i % 200, 'x')));
  std::thread t([&] {
    for (std::string* s : made) delete s;
    EXPECT_EQ(churn(4, 50000, 1024), 0);
  });
  t.join();
  EXPECT_EQ(churn(5, 50000, 1024), 0);
}

TEST(SmallObjects, ContainersWork) {
  std::map<int, std::vector<std::string>> m;
  for (int i = 0; i < 5000; ++i) m[i % 97].push_back(std::to_string(i));
  std::size_t total = 0;
  for (const auto& [k, v] : m) {
    for (const std::string& s : v) EXPECT_EQ(std::stoi(s) % 97, k);
    total += v.size();
  }
  EXPECT_EQ(total, 5000u);
  m.clear();
}

}  // namespace
