// The prime search that the ltlc executable links instead of BuDDy's
// (cli/bdd_prime.cpp): the same answers as a sieve of Eratosthenes up to 2^18, and
// as BuDDy's own bdd_prime_gte/bdd_prime_lte (from the shared libbdd, loaded here
// beside the replacement) on every argument up to 20 000 and around the table
// sizes BuDDy reaches (64 on either side of each power of two up to 2^30; BuDDy's
// node numbers are ints, and its own witnesses divide by zero on some candidates
// above 2^31).
#include <gtest/gtest.h>
#include <dlfcn.h>

#include <vector>

extern "C" {
unsigned int bdd_prime_gte(unsigned int src);
unsigned int bdd_prime_lte(unsigned int src);
}

namespace {

using PrimeFn = unsigned int (*)(unsigned int);

TEST(BddPrime, MatchesASieve) {
  const unsigned int n = 1u << 18;
  std::vector<bool> composite(n + 200, false);
  composite[0] = composite[1] = true;
  for (unsigned int i = 2; i * i < composite.size(); ++i)
    if (!composite[i])
      for (unsigned int j = i * i; j < composite.size(); j += i) composite[j] = true;
  unsigned int next = 0;  // the least prime >= k, filled downwards
  std::vector<unsigned int> gte(n + 1);
  for (unsigned int k = static_cast<unsigned int>(composite.size()) - 1; k >= 3; --k) {
    if (!composite[k]) next = k;
    if (k <= n) gte[k] = next;
  }
  unsigned int prev = 2;  // the greatest prime <= k
  for (unsigned int k = 3; k <= n; ++k) {
    if (!composite[k]) prev = k;
    ASSERT_EQ(bdd_prime_gte(k), gte[k]) << k;
    ASSERT_EQ(bdd_prime_lte(k), prev) << k;
  }
}

TEST(BddPrime, LargeArguments) {
  EXPECT_EQ(bdd_prime_gte(2147483647u), 2147483647u);  // 2^31 - 1 is prime
  EXPECT_EQ(bdd_prime_lte(4294967295u), 4294967291u);  // the largest prime below 2^32
  EXPECT_EQ(bdd_prime_gte(4294967291u), 4294967291u);
}

TEST(BddPrime, MatchesBuddysOwn) {
  void* lib = dlopen(LTLC_BUDDY_SHARED_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(lib, nullptr) << dlerror();
  auto buddy_gte = reinterpret_cast<PrimeFn>(dlsym(lib, "bdd_prime_gte"));
  auto buddy_lte = reinterpret_cast<PrimeFn>(dlsym(lib, "bdd_prime_lte"));
  ASSERT_NE(buddy_gte, nullptr);
  ASSERT_NE(buddy_lte, nullptr);
  ASSERT_NE(buddy_gte, &bdd_prime_gte);  // BuDDy's, not the replacement
  std::vector<unsigned int> args;
  for (unsigned int k = 3; k <= 20000; ++k) args.push_back(k);  // BuDDy needs k >= 3
  for (unsigned int p = 1u << 12; p <= (1u << 30); p <<= 1)
    for (unsigned int d = 0; d < 64; ++d) {
      args.push_back(p - d);
      args.push_back(p + d);
    }
  for (unsigned int k : args) {
    ASSERT_EQ(bdd_prime_gte(k), buddy_gte(k)) << k;
    ASSERT_EQ(bdd_prime_lte(k), buddy_lte(k)) << k;
  }
  dlclose(lib);
}

}  // namespace
