// BuDDy's prime search, for the `ltlc` executable's static BuDDy.
//
// Start-up time: BuDDy sizes its node table and its operation caches to primes
// with bdd_prime_gte/bdd_prime_lte (prime.o of libbdd.a), which test each
// candidate with 20 rounds of Miller-Rabin, a bit-by-bit modular exponentiation
// with witnesses from rand().  Creating the six caches and re-sizing them by the
// cache ratio (ensure_bdd_initialized in automata/automaton.cpp) took 97 k of the
// 1.55 M instructions of `ltlc translate -f p`.  Trial division by the odd
// numbers up to the square root is exact for every unsigned int and costs at
// most ~23 000 divisions for the largest (about 100 for a 2^18-entry cache), so
// these definitions return the same primes (BuDDy's test can only err by taking
// a composite, with probability 4^-20 per candidate), and the linker then takes
// nothing from prime.o.  Table and cache sizes only change BuDDy's speed, never a
// result (tests/automata/bdd_table_test.cpp).  Nothing in the process reads
// rand(), whose sequence BuDDy's witnesses used to advance.
//
// Linked only with the static archive (cli/CMakeLists.txt): a shared libbdd
// binds its own calls inside itself.

namespace {

// Whether n is prime, by trial division: n < 2 is not, 2 and 3 are, and
// otherwise n is prime if no odd d with d * d <= n divides it (nor 2).
bool is_prime(unsigned int n) {
  if (n < 2) return false;
  if (n < 4) return true;
  if (n % 2 == 0) return false;
  for (unsigned long long d = 3; d * d <= n; d += 2)
    if (n % d == 0) return false;
  return true;
}

}  // namespace

extern "C" {

// The least prime >= src, searched like BuDDy's: odd candidates upwards.
unsigned int bdd_prime_gte(unsigned int src);
// The greatest prime <= src, searched downwards (src >= 2).
unsigned int bdd_prime_lte(unsigned int src);

unsigned int bdd_prime_gte(unsigned int src) {
  if (src <= 2) return 3;  // BuDDy's odd search from 2 gives 3
  if (src % 2 == 0) ++src;
  while (!is_prime(src)) src += 2;
  return src;
}

unsigned int bdd_prime_lte(unsigned int src) {
  if (src <= 3) return src < 2 ? 2 : src;  // BuDDy's own search needs src > 3
  if (src % 2 == 0) --src;
  while (!is_prime(src)) src -= 2;
  return src;
}

}  // extern "C"
