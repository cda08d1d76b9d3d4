// The executable's global operator new and delete (Note [small objects]).
//
// Note [small objects]: a translation allocates and frees many small objects (the
// automata's edge vectors, the simulations' per-state lists, formula vectors, hash
// nodes): callgrind on `ltlc translate -F` of the first 100 formulas of
// bench/formulas/random.ltl counted 1.2 M calls of malloc and as many of free, and
// glibc's allocator (malloc, free, _int_malloc, _int_free, malloc_consolidate) a fifth
// of all instructions: its per-thread cache holds 7 blocks per size, and the frees in
// bulk (an automaton destroyed, a round's vectors) go past it into the arenas.  Here
// blocks of up to kSmallMax bytes (1 KiB) come from per-thread free lists, one per
// multiple of 16 bytes, refilled from kChunk-byte chunks by a bump pointer (so untouched
// memory stays untouched) and never given back; a 16-byte header before each block holds its
// size class, so that unsized delete finds the list, and keeps the payload at the
// default new alignment (16).  Larger blocks are malloc's, tagged as such.  Memory
// freed by one thread goes to that thread's lists.  The order in which blocks are
// handed out changes no result: nothing in ltlc orders by address
// (bench/same_automata.sh compares the automata of two builds).
// Only the fully static `ltlc` links this (cli/CMakeLists.txt): `ltlc-shared`, which
// valgrind's memcheck runs in the tests, keeps the C++ library's operator new, which
// memcheck replaces, and so do the sanitizer builds, which check what this would hide.
// Never giving memory back is bounded because `ltlc` runs one command per process: the
// lists hold at most the process's peak of small blocks (fam_kr-n n = 8: 209 MiB peak
// against 187 MiB with glibc's allocator), and the threads of a sweep free each other's
// blocks only when the sweep ends, not in a stream.  A library allocator would serve
// too, but Debian 12's do not fit this static link as they are: mimalloc ships no static
// archive, and with jemalloc's archive the link fails with a multiple definition of
// realloc, because glibc's malloc.o is still pulled in (heap_prefault.h's mallinfo2 is
// one reference to it; the link was not pursued further).  The library and the
// Python module, which other programs load and run for long, keep the C++ library's
// operator new.
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define LTLC_SMALL_OBJECTS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define LTLC_SMALL_OBJECTS 0
#endif
#endif
#ifndef LTLC_SMALL_OBJECTS
#define LTLC_SMALL_OBJECTS 1
#endif

#if LTLC_SMALL_OBJECTS
namespace ltlc::cli::small_objects {
namespace {

constexpr std::size_t kHeader = 16;
constexpr std::size_t kGranule = 16;
constexpr std::size_t kClasses = 64;
constexpr std::size_t kSmallMax = kGranule * kClasses;
constexpr std::size_t kLargeTag = kClasses;  // the header of a block from malloc
constexpr std::size_t kChunk = std::size_t{32} << 10;

struct FreeBlock {
  FreeBlock* next;
};

struct Lists {
  FreeBlock* free[kClasses];
  char* bump;
  char* end;
};

// Zero-initialised and trivially destructible: no initialiser or destructor to run.
thread_local Lists lists;

// malloc with operator new's contract: the new-handler until it succeeds or there is
// none, then std::bad_alloc.
void* malloc_or_throw(std::size_t n) {
  for (;;) {
    if (void* p = std::malloc(n)) return p;
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void* allocate(std::size_t n) {
  if (n <= kSmallMax) {
    const std::size_t c = n == 0 ? 0 : (n - 1) / kGranule;
    Lists& l = lists;
    if (FreeBlock* b = l.free[c]) {
      l.free[c] = b->next;
      return b;
    }
    const std::size_t total = kHeader + (c + 1) * kGranule;
    if (static_cast<std::size_t>(l.end - l.bump) < total) {
      // (The rest of the old chunk, less than one block of this size, is left.)
      char* chunk = static_cast<char*>(malloc_or_throw(kChunk));
      void* previous = l.end != nullptr ? l.end - kChunk : nullptr;
      *reinterpret_cast<void**>(chunk) = previous;
      l.bump = chunk + kHeader;
      l.end = chunk + kChunk;
    }
    char* p = l.bump;
    l.bump += total;
    *reinterpret_cast<std::size_t*>(p) = c;
    return p + kHeader;
  }
  if (n > static_cast<std::size_t>(-1) - kHeader) throw std::bad_alloc();
  char* p = static_cast<char*>(malloc_or_throw(n + kHeader));
  *reinterpret_cast<std::size_t*>(p) = kLargeTag;
  return p + kHeader;
}

void deallocate(void* p) noexcept {
  if (p == nullptr) return;
  char* h = static_cast<char*>(p) - kHeader;
  const std::size_t c = *reinterpret_cast<const std::size_t*>(h);
  if (c == kLargeTag) {
    std::free(h);
    return;
  }
  Lists& l = lists;
  FreeBlock* b = static_cast<FreeBlock*>(p);
  b->next = l.free[c];
  l.free[c] = b;
}

}  // namespace
}  // namespace ltlc::cli::small_objects

using ltlc::cli::small_objects::allocate;
using ltlc::cli::small_objects::deallocate;

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { deallocate(p); }
void operator delete[](void* p) noexcept { deallocate(p); }
void operator delete(void* p, std::size_t) noexcept { deallocate(p); }
void operator delete[](void* p, std::size_t) noexcept { deallocate(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { deallocate(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { deallocate(p); }
#endif
