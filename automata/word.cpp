#include "automata/word.h"

#include <map>
#include <string>

#include "automata/emptiness.h"

namespace ltlc::automata {

namespace {

using UnknownValues = std::map<std::string, bool>;

bdd to_bdd(const ltl::Formula& f, const PropDict& dict, const UnknownValues& unknown) {
  using ltl::Op;
  switch (f.op()) {
    case Op::True:
      return bddtrue;
    case Op::False:
      return bddfalse;
    case Op::Ap: {
      if (auto i = dict.find(f.ap_name())) return dict.literal(*i);
      return unknown.at(f.ap_name()) ? bddtrue : bddfalse;
    }
    case Op::Not:
      return bdd_not(to_bdd(f[0], dict, unknown));
    case Op::And: {
      bdd r = bddtrue;
      for (const ltl::Formula& c : f.children()) r &= to_bdd(c, dict, unknown);
      return r;
    }
    case Op::Or: {
      bdd r = bddfalse;
      for (const ltl::Formula& c : f.children()) r |= to_bdd(c, dict, unknown);
      return r;
    }
    case Op::Xor:
      return to_bdd(f[0], dict, unknown) ^ to_bdd(f[1], dict, unknown);
    case Op::Implies:
      return bdd_imp(to_bdd(f[0], dict, unknown), to_bdd(f[1], dict, unknown));
    case Op::Equiv:
      return bdd_biimp(to_bdd(f[0], dict, unknown), to_bdd(f[1], dict, unknown));
    default:
      break;
  }
  throw InvalidArgument("letter_bdd: letter is not a Boolean formula: " + std::to_string(f.id()));
}

}  // namespace

bdd letter_bdd(const ltl::Formula& letter, const PropDict& dict) {
  if (!letter.is_boolean()) throw InvalidArgument("letter_bdd: letter is not a Boolean formula");
  std::vector<std::string> unknown;
  for (const std::string& ap : letter.atomic_propositions())
    if (!dict.find(ap)) unknown.push_back(ap);
  if (unknown.size() > 20)
    throw InvalidArgument("letter_bdd: more than 20 propositions unknown to the automaton");
  // ∃unknown. letter, by enumerating the unknown propositions' values.
  bdd result = bddfalse;
  UnknownValues values;
  for (std::size_t bits = 0; bits < (std::size_t{1} << unknown.size()); ++bits) {
    for (std::size_t j = 0; j < unknown.size(); ++j) values[unknown[j]] = (bits >> j) & 1;
    result |= to_bdd(letter, dict, values);
    if (result == bddtrue) break;
  }
  return result;
}

Automaton word_automaton(const ltl::Word& w, const std::shared_ptr<PropDict>& dict) {
  if (w.cycle.empty()) throw InvalidArgument("word_automaton: the cycle is empty");
  Automaton a(dict);
  std::size_t n = w.prefix.size() + w.cycle.size();
  a.new_states(n);
  a.set_initial(0);
  for (std::size_t i = 0; i < n; ++i) {
    const ltl::Formula& letter = i < w.prefix.size() ? w.prefix[i] : w.cycle[i - w.prefix.size()];
    for (const std::string& ap : letter.atomic_propositions())
      if (auto idx = dict->find(ap)) a.add_ap(*idx);
    StateId next = static_cast<StateId>(i + 1 < n ? i + 1 : w.prefix.size());
    a.new_edge(static_cast<StateId>(i), next, letter_bdd(letter, *dict));
  }
  return a;
}

bool accepts_word(const Automaton& aut, const ltl::Word& w) {
  return !is_empty(product(aut, word_automaton(w, aut.dict())));
}

}  // namespace ltlc::automata
