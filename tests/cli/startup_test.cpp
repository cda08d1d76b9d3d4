// What `ltlc` does when it starts (docs/benchmarks.md, "Start-up").
//
// In builds that link it fully static, `ltlc` has no program interpreter and no
// dynamic section, so no shared library is mapped at start-up (read from the ELF
// program headers), and it is not position-independent (nothing to relocate).
// `ltlc-shared`, the same program linked with the shared C library, which runs what
// needs shared libraries, maps neither NLopt nor METIS at start-up: the loader's
// own list (LD_TRACE_LOADED_OBJECTS, what ldd prints), so a DT_NEEDED entry that
// comes back through a new dependency fails here.  In builds without either (the
// sanitizer presets), ltlc itself is checked the latter way when it links the
// lazy forwarders of cli/lazy_libraries.cpp.
//
// `ltlc translate -f FORMULA` runs without CLI11 (cli/main.cpp); the output and
// exit status must be those of the same command line parsed by CLI11.
#include <elf.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "tests/support/command.h"

namespace {

#ifdef LTLC_TEST_SHARED_BINARY
constexpr const char* kDynamicBinary = LTLC_TEST_SHARED_BINARY;
#else
constexpr const char* kDynamicBinary = LTLC_BINARY;
#endif

TEST(Startup, LoadsNeitherNloptNorMetis) {
#ifndef LTLC_TEST_LAZY_LIBRARIES
  GTEST_SKIP() << "this build's ltlc links NLopt and METIS directly";
#else
  const ltlc::test::CommandResult r = ltlc::test::run_command(
      "LD_TRACE_LOADED_OBJECTS=1", std::string(kDynamicBinary), "ltlc-startup-test");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("libc.so"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("libnlopt"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("libmetis"), std::string::npos) << r.out;
#endif
}

TEST(Startup, StaticExecutableHasNoInterpreterNorRelocations) {
#ifndef LTLC_TEST_SHARED_BINARY
  GTEST_SKIP() << "this build's ltlc is not linked fully static";
#else
  std::ifstream in(LTLC_BINARY, std::ios::binary);
  ASSERT_TRUE(in) << LTLC_BINARY;
  Elf64_Ehdr eh{};
  in.read(reinterpret_cast<char*>(&eh), sizeof eh);
  ASSERT_TRUE(in);
  ASSERT_EQ(eh.e_ident[EI_CLASS], ELFCLASS64);
  EXPECT_EQ(eh.e_type, ET_EXEC) << "position-independent (ET_DYN)";
  ASSERT_EQ(eh.e_phentsize, sizeof(Elf64_Phdr));
  std::vector<Elf64_Phdr> ph(eh.e_phnum);
  in.seekg(static_cast<std::streamoff>(eh.e_phoff));
  in.read(reinterpret_cast<char*>(ph.data()),
          static_cast<std::streamsize>(ph.size() * sizeof(Elf64_Phdr)));
  ASSERT_TRUE(in);
  int loads = 0;
  for (const Elf64_Phdr& p : ph) {
    EXPECT_NE(p.p_type, PT_INTERP) << "a program interpreter (dynamic loader)";
    EXPECT_NE(p.p_type, PT_DYNAMIC) << "a dynamic section";
    loads += p.p_type == PT_LOAD;
  }
  EXPECT_GT(loads, 0);
#endif
}

// The code that small translations run is one section before .text (cli/hot_text.ld):
// the functions every `translate -f` runs lie inside it, and it is a small part of the
// text.  Read from the ELF symbol table; whether the list still covers what runs is
// the ctest startup/hot_text_check (scripts/hot_text.py --check, under valgrind).
struct ElfImage {
  std::string bytes;
  const Elf64_Ehdr& header() const { return *reinterpret_cast<const Elf64_Ehdr*>(bytes.data()); }
  const Elf64_Shdr& section(std::size_t i) const {
    return *reinterpret_cast<const Elf64_Shdr*>(bytes.data() + header().e_shoff +
                                                i * sizeof(Elf64_Shdr));
  }
  std::string_view section_name(const Elf64_Shdr& s) const {
    return std::string_view(bytes.data() + section(header().e_shstrndx).sh_offset + s.sh_name);
  }
  const Elf64_Shdr* find(std::string_view name) const {
    for (std::size_t i = 0; i < header().e_shnum; ++i)
      if (section_name(section(i)) == name) return &section(i);
    return nullptr;
  }
};

TEST(Startup, HotTextHoldsTheFunctionsEveryTranslationRuns) {
#ifndef LTLC_TEST_HOT_TEXT
  GTEST_SKIP() << "this build's ltlc is not linked with cli/hot_text.ld";
#else
  std::ifstream in(LTLC_BINARY, std::ios::binary);
  ASSERT_TRUE(in) << LTLC_BINARY;
  ElfImage elf{std::string(std::istreambuf_iterator<char>(in), {})};
  ASSERT_GT(elf.bytes.size(), sizeof(Elf64_Ehdr));
  ASSERT_EQ(elf.header().e_shentsize, sizeof(Elf64_Shdr));
  const Elf64_Shdr* hot = elf.find(".text.ltlc_hot");
  const Elf64_Shdr* text = elf.find(".text");
  const Elf64_Shdr* symtab = elf.find(".symtab");
  ASSERT_NE(hot, nullptr) << "no section .text.ltlc_hot";
  ASSERT_NE(text, nullptr);
  ASSERT_NE(symtab, nullptr) << "stripped";
  EXPECT_LT(hot->sh_size * 4, text->sh_size) << "the hot section is not a small part";
  const Elf64_Shdr& strtab = elf.section(symtab->sh_link);
  // The start, main, the fast path, the parser, the translation, the HOA output,
  // BuDDy's initialisation and operations, malloc and the stream writes (mangled names:
  // a function renamed or given another signature fails below as not found).
  const std::vector<std::string> wanted = {
      "_start",
      "__libc_start_main",
      "main",
      "_ZN4ltlc3cli21run_translate_formulaEPKc",
      "_ZN4ltlc3ltl13parse_formulaERKSt10shared_ptrIKNS_10SourceFileEEmmRNS_"
      "11DiagnosticsERKNS0_12ParseOptionsE",
      "_ZN4ltlc8automata9translateERKNS_3ltl7FormulaERKSt10shared_ptrINS0_8PropDictEERKNS0_"
      "16TranslateOptionsE",
      "_ZN4ltlc8automata6to_hoaB5cxx11ERKNS0_9AutomatonERKNS0_10HoaOptionsE",
      "bdd_init",
      "bdd_apply",
      "malloc",
      "_ZSt16__ostream_insertIcSt11char_traitsIcEERSt13basic_ostreamIT_T0_ES6_PKS3_l"};
  std::vector<int> found(wanted.size(), 0);
  const std::size_t count = symtab->sh_size / sizeof(Elf64_Sym);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& sym = *reinterpret_cast<const Elf64_Sym*>(elf.bytes.data() + symtab->sh_offset +
                                                          i * sizeof(Elf64_Sym));
    if (ELF64_ST_TYPE(sym.st_info) != STT_FUNC || sym.st_value == 0) continue;
    const std::string_view name(elf.bytes.data() + strtab.sh_offset + sym.st_name);
    for (std::size_t w = 0; w < wanted.size(); ++w) {
      if (name != wanted[w]) continue;
      const bool inside = sym.st_value >= hot->sh_addr && sym.st_value < hot->sh_addr + hot->sh_size;
      EXPECT_TRUE(inside) << name << " is outside .text.ltlc_hot";
      found[w] += 1;
    }
  }
  for (std::size_t w = 0; w < wanted.size(); ++w)
    EXPECT_GT(found[w], 0) << "no function " << wanted[w];
#endif
}

// The sweep commands that load NLopt or the MPI module run in ltlc-shared; the
// falsification itself is tested by tests/golden/sweep/falsify.run through `ltlc`.
TEST(Startup, SharedExecutableRunsTheSameProgram) {
#ifndef LTLC_TEST_SHARED_BINARY
  GTEST_SKIP() << "this build has no ltlc-shared";
#else
  for (const char* args : {"translate -f 'G(a -> F b)'", "--version", "translate --help"}) {
    const ltlc::test::CommandResult a =
        ltlc::test::run_command(LTLC_BINARY, args, "ltlc-startup-static");
    const ltlc::test::CommandResult b =
        ltlc::test::run_command(LTLC_TEST_SHARED_BINARY, args, "ltlc-startup-shared");
    EXPECT_EQ(a.status, b.status) << args;
    EXPECT_EQ(a.out, b.out) << args;
  }
#endif
}

TEST(TranslateFastPath, SameBytesAndStatusAsTheParsedCommandLine) {
  const std::vector<std::string> formulas = {
      "p",        "GFa",         "'G g & ((pf1 & pst4) W (pd14 & X G pf2))'",
      "'p U'",    "'F(a'",       "'a & !a'",
      "true",     "'  G F  a '", "translate",
      "'p -> q'", "'X X X p'",   "'G(req -> F grant) & G F !busy'"};
  for (const std::string& f : formulas) {
    // -f F and --formula F take the fast path; --formula=F, and F as the positional
    // argument with a redundant option, go through CLI11.
    const ltlc::test::CommandResult parsed =
        ltlc::test::run_command(LTLC_BINARY, "translate --formula=" + f, "ltlc-fast-parsed");
    const ltlc::test::CommandResult positional = ltlc::test::run_command(
        LTLC_BINARY, "translate --max-states 100000 " + f, "ltlc-fast-positional");
    for (const char* flag : {"-f ", "--formula "}) {
      const ltlc::test::CommandResult fast =
          ltlc::test::run_command(LTLC_BINARY, "translate " + std::string(flag) + f,
                                  "ltlc-fast-path");
      EXPECT_EQ(fast.status, parsed.status) << flag << f;
      EXPECT_EQ(fast.out, parsed.out) << flag << f;
      EXPECT_EQ(fast.out, positional.out) << flag << f;
    }
  }
}

}  // namespace
