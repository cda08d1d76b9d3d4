#include "frontend/formula_print.h"

#include <cstring>

namespace ltlc::ltl {

namespace {

// Binding strength used to decide parentheses (higher binds tighter).
int level(Op op) {
  switch (op) {
    case Op::Implies:
    case Op::Equiv:
      return 1;
    case Op::Or:
      return 2;
    case Op::Xor:
      return 3;
    case Op::And:
      return 4;
    case Op::Until:
    case Op::WeakUntil:
    case Op::Release:
    case Op::StrongRelease:
      return 5;
    case Op::Not:
    case Op::Next:
    case Op::Eventually:
    case Op::Always:
      return 6;
    default:
      return 7;  // atoms and constants
  }
}

struct Symbols {
  const char* t;
  const char* f;
  const char* not_;
  const char* x;
  const char* ev;
  const char* al;
  const char* and_;
  const char* or_;
  const char* xor_;
  const char* imp;
  const char* eqv;
  const char* u;
  const char* w;
  const char* r;
  const char* m;
};

constexpr Symbols kSpot{"true", "false", "!",   "X", "F", "G", "&", "|",
                        "xor",  "->",    "<->", "U", "W", "R", "M"};
constexpr Symbols kUnicode{"⊤", "⊥", "¬", "○", "◇", "□", "∧", "∨",
                           "⊕", "→", "↔", "U", "W", "R", "M"};
constexpr Symbols kSpin{"true", "false", "!",   "X", "<>", "[]", "&&", "||",
                        "xor",  "->",    "<->", "U", "W",  "V",  "M"};

const char* sym(const Symbols& s, Op op) {
  switch (op) {
    case Op::True:
      return s.t;
    case Op::False:
      return s.f;
    case Op::Not:
      return s.not_;
    case Op::Next:
      return s.x;
    case Op::Eventually:
      return s.ev;
    case Op::Always:
      return s.al;
    case Op::And:
      return s.and_;
    case Op::Or:
      return s.or_;
    case Op::Xor:
      return s.xor_;
    case Op::Implies:
      return s.imp;
    case Op::Equiv:
      return s.eqv;
    case Op::Until:
      return s.u;
    case Op::WeakUntil:
      return s.w;
    case Op::Release:
      return s.r;
    case Op::StrongRelease:
      return s.m;
    case Op::Ap:
      return "";
  }
  return "";
}

std::string quote_ap(const std::string& name) {
  if (is_plain_ap_name(name)) return name;
  std::string out = "\"";
  for (char c : name) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void print(std::string& out, const Formula& f, const Symbols& s, bool spin);

// Operands of binary and n-ary operators are parenthesised unless they are
// atoms, constants or prefix operators: "(a & b) | c", "(p1 & p2) W q".  The
// output never relies on the relative precedence of binary operators, which
// differs between tools.
void print_operand(std::string& out, const Formula& child, const Symbols& s, bool spin) {
  bool paren = level(child.op()) < 6;
  if (paren) out += '(';
  print(out, child, s, spin);
  if (paren) out += ')';
}

void print(std::string& out, const Formula& f, const Symbols& s, bool spin) {
  Op op = f.op();
  switch (op) {
    case Op::True:
    case Op::False:
      out += sym(s, op);
      return;
    case Op::Ap:
      out += quote_ap(f.ap_name());
      return;
    case Op::Not:
    case Op::Next:
    case Op::Eventually:
    case Op::Always: {
      out += sym(s, op);
      const Formula& c = f[0];
      bool paren = level(c.op()) < 6;
      if (paren) {
        out += '(';
        print(out, c, s, spin);
        out += ')';
      } else {
        if (op != Op::Not) out += ' ';
        print(out, c, s, spin);
      }
      return;
    }
    case Op::And:
    case Op::Or: {
      for (std::size_t i = 0; i < f.arity(); ++i) {
        if (i) {
          out += ' ';
          out += sym(s, op);
          out += ' ';
        }
        print_operand(out, f[i], s, spin);
      }
      return;
    }
    default: {
      if (spin && (op == Op::WeakUntil || op == Op::StrongRelease || op == Op::Xor)) {
        // Spin has no W, M or xor: print an equivalent formula.
        Formula eq = op == Op::WeakUntil ? Formula::Or({Formula::U(f[0], f[1]), Formula::G(f[0])})
                     : op == Op::StrongRelease
                         ? Formula::U(f[1], Formula::And({f[0], f[1]}))
                         : Formula::Or({Formula::And({f[0], Formula::Not(f[1])}),
                                        Formula::And({Formula::Not(f[0]), f[1]})});
        print(out, eq, s, spin);
        return;
      }
      print_operand(out, f[0], s, spin);
      out += ' ';
      out += sym(s, op);
      out += ' ';
      print_operand(out, f[1], s, spin);
      return;
    }
  }
}

void print_lbt(std::string& out, const Formula& f) {
  switch (f.op()) {
    case Op::True:
      out += "t";
      return;
    case Op::False:
      out += "f";
      return;
    case Op::Ap:
      out += quote_ap(f.ap_name());
      return;
    case Op::Not:
      out += "! ";
      break;
    case Op::Next:
      out += "X ";
      break;
    case Op::Eventually:
      out += "F ";
      break;
    case Op::Always:
      out += "G ";
      break;
    case Op::And:
    case Op::Or:
      for (std::size_t i = 0; i + 1 < f.arity(); ++i) out += f.is(Op::And) ? "& " : "| ";
      for (std::size_t i = 0; i < f.arity(); ++i) {
        if (i) out += ' ';
        print_lbt(out, f[i]);
      }
      return;
    case Op::Xor:
      out += "^ ";
      break;
    case Op::Implies:
      out += "i ";
      break;
    case Op::Equiv:
      out += "e ";
      break;
    case Op::Until:
      out += "U ";
      break;
    case Op::Release:
      out += "V ";
      break;
    case Op::WeakUntil:  // a W b = (a U b) | G a
      print_lbt(out, Formula::Or({Formula::U(f[0], f[1]), Formula::G(f[0])}));
      return;
    case Op::StrongRelease:  // a M b = b U (a & b)
      print_lbt(out, Formula::U(f[1], Formula::And({f[0], f[1]})));
      return;
  }
  for (std::size_t i = 0; i < f.arity(); ++i) {
    if (i) out += ' ';
    print_lbt(out, f[i]);
  }
}

}  // namespace

// Note [bare words]: a name prints without quotes if the lexer reads it back
// as that one proposition where the printer puts propositions (at the start
// of an operand: after an operator, `(` or at the start): a word of
// [A-Za-z0-9_.] not starting with a digit, not a constant in any case, not
// `xor` or a one-letter operator, and not starting with F, G or X unless a
// digit follows (`Fa` reads as F a, `F1` is a name).  The letters U W R V M
// only start an operator right after an operand, where no name is printed.
bool is_plain_ap_name(const std::string& name) {
  if (name.empty()) return false;
  auto word_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.';
  };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (digit(name[0])) return false;
  for (char c : name)
    if (!word_char(c)) return false;
  if ((name[0] == 'F' || name[0] == 'G' || name[0] == 'X') && !(name.size() > 1 && digit(name[1])))
    return false;
  if (name.size() == 1 && std::strchr("UWRVM", name[0]) != nullptr) return false;
  std::string l = name;
  for (char& c : l)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return l != "true" && l != "false" && name != "xor";
}

std::string to_string(const Formula& f, Syntax syntax) {
  std::string out;
  switch (syntax) {
    case Syntax::Spot:
      print(out, f, kSpot, false);
      break;
    case Syntax::Unicode:
      print(out, f, kUnicode, false);
      break;
    case Syntax::Spin:
      print(out, f, kSpin, true);
      break;
    case Syntax::Lbt:
      print_lbt(out, f);
      break;
  }
  return out;
}

}  // namespace ltlc::ltl
