// Many translations in one process (Note [proposition block] in automata/automaton.cpp):
// more propositions than the block holds over the process's life, each formula over
// propositions of its own.  Every automaton must be the one the same formula gives over
// p0..p3 (the HOA text, AP names aside), and the variables of dead dictionaries must be
// reused, so that the propositions stay in their block.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "automata/automaton.h"
#include "automata/bdd_partition.h"
#include "automata/hoa.h"
#include "automata/translate.h"
#include "frontend/formula.h"
#include "frontend/formula_print.h"
#include "random_ltl.h"

namespace ltlc::automata {
namespace {

constexpr int kAps = 4;

// `f` with p_i renamed to q<base + i>.
ltl::Formula rename(const ltl::Formula& f, int base) {
  return ltl::map(f, [&](const ltl::Formula& g) {
    if (g.is(ltl::Op::Ap))
      return ltl::Formula::ap("q" + std::to_string(base + std::stoi(g.ap_name().substr(1))));
    return g;
  });
}

// The HOA text without its AP line (guards refer to AP indices), with q<base + i> written
// back as p<i> in the names of the automaton and of its states.
std::string body(const Automaton& a, int base = -1) {
  std::string h = std::regex_replace(to_hoa(a), std::regex("AP:[^\n]*\n"), ""), out;
  if (base >= 0) {
    const std::regex q("q([0-9]+)");
    std::string renamed;
    auto from = h.cbegin();
    for (std::sregex_iterator it(h.begin(), h.end(), q), end; it != end; ++it) {
      renamed.append(from, h.cbegin() + it->position());
      renamed += "p" + std::to_string(std::stoi((*it)[1]) - base);
      from = h.cbegin() + it->position() + it->length();
    }
    renamed.append(from, h.cend());
    h = renamed;
  }
  std::size_t pos = 0;
  while (pos < h.size()) {
    std::size_t end = h.find('\n', pos);
    if (end == std::string::npos) end = h.size();
    if (h.compare(pos, 3, "AP:") != 0) out += h.substr(pos, end - pos + 1);
    pos = end + 1;
  }
  return out;
}

std::shared_ptr<Automaton> translated(const ltl::Formula& f) {
  auto dict = std::make_shared<PropDict>();
  // The dictionary holds the formula's propositions in index order, as the reference's.
  std::vector<std::string> aps = f.atomic_propositions();
  std::sort(aps.begin(), aps.end(), [](const std::string& a, const std::string& b) {
    return std::stoi(a.substr(1)) < std::stoi(b.substr(1));
  });
  for (const std::string& a : aps) dict->intern(a);
  TranslateResult r = translate(f, dict, {});
  EXPECT_TRUE(r.ok()) << ltl::to_string(f);
  if (!r.ok()) return nullptr;
  return std::make_shared<Automaton>(std::move(*r.automaton));
}

void translate_many(bool keep_alive) {
  std::mt19937_64 rng(testing::base_seed(1700));
  const int formulas = 300;  // 1200 propositions: more than the block ever holds
  std::vector<std::shared_ptr<Automaton>> alive;
  std::size_t compared = 0;
  for (int k = 0; k < formulas; ++k) {
    const ltl::Formula f = testing::random_formula(rng, 10, kAps);
    const std::shared_ptr<Automaton> ref = translated(f);
    const std::shared_ptr<Automaton> got = translated(rename(f, kAps * k));
    ASSERT_TRUE(ref && got) << ltl::to_string(f);
    ASSERT_EQ(body(*got, kAps * k), body(*ref)) << ltl::to_string(f);
    const PropDict& d = got->props();
    for (std::size_t i = 0; i < d.size(); ++i) {
      // Above the scratch region and the pool's variables, also once the propositions
      // alive outnumber a block (Note [proposition block] in automata/automaton.cpp).
      ASSERT_LT(d.var(i), detail::scratch_var_base()) << "formula " << k;
      ASSERT_LT(d.var(i), detail::scratch_var(0)) << "formula " << k;
      if (i > 0) {
        ASSERT_LT(d.var(i - 1), d.var(i)) << "formula " << k;
      }
    }
    if (keep_alive) alive.push_back(got);
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<std::size_t>(formulas));
}

TEST(PropositionBlock, DeadDictionariesVariablesAreReused) {
  translate_many(false);
  // The dictionaries above are dead: their variables are free again.
  EXPECT_GT(detail::free_proposition_vars(), 0u);
  const int before = bdd_varnum();
  translate_many(false);
  EXPECT_EQ(bdd_varnum(), before) << "a second round needed new variables";
}

TEST(PropositionBlock, MoreLivePropositionsThanTheBlockStillTranslateTheSame) {
  translate_many(true);
}

TEST(PropositionBlock, CopiesShareTheirVariablesUntilTheLastIsDestroyed) {
  std::size_t free_before;
  int var;
  {
    auto d = std::make_unique<PropDict>();
    d->intern("shared_a");
    var = d->var(0);
    PropDict copy = *d;
    free_before = detail::free_proposition_vars();
    d.reset();
    EXPECT_EQ(detail::free_proposition_vars(), free_before) << "freed while a copy holds it";
    EXPECT_EQ(copy.var(0), var);
    PropDict other;
    other.intern("other");
    EXPECT_NE(other.var(0), var);
  }
  EXPECT_GE(detail::free_proposition_vars(), free_before + 1);
}

}  // namespace
}  // namespace ltlc::automata
