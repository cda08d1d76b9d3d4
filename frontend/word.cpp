#include "frontend/word.h"

#include "frontend/formula_parse.h"
#include "frontend/formula_print.h"

namespace ltlc::ltl {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Note [word scanning]: the word is split at the top-level `;`, `{` and `}`
// (outside double-quoted proposition names) and each letter is handed to
// the formula parser as a sub-range of the same SourceFile, so that its
// diagnostics carry the right line and column.  `cycle` is the keyword only
// when the next non-blank character is `{`; otherwise it is an ordinary
// proposition name.
class WordParser {
 public:
  WordParser(const std::shared_ptr<const SourceFile>& file, std::size_t begin, std::size_t end,
             Diagnostics& diags, WordSyntax syntax)
      : file_(file), text_(file->text()), pos_(begin), end_(end), diags_(diags), syntax_(syntax) {}

  ParsedWord run() {
    ParsedWord out;
    std::size_t errors = diags_.error_count();
    bool in_cycle = false;
    bool closed = false;
    while (true) {
      skip_space();
      if (!in_cycle && at_cycle_keyword()) {
        pos_ = cycle_brace_ + 1;
        in_cycle = true;
        skip_space();
        if (pos_ < end_ && text_[pos_] == '}') {
          diags_.error("word-empty-cycle", {file_, cycle_begin_, pos_ + 1},
                       "cycle{} must contain at least one letter");
          return out;
        }
        continue;
      }
      std::size_t lb = pos_;
      std::size_t le = letter_end();
      std::size_t te = le;
      while (te > lb && is_space(text_[te - 1])) --te;
      if (te == lb) {
        // A finite word ends at the end of the input (after an optional `;`).
        if (le >= end_ && !in_cycle && syntax_.allow_finite) {
          if (out.word.prefix.empty()) {
            diags_.error("word-syntax", {file_, lb, lb},
                         "empty word: give letters separated by ';', optionally ending with "
                         "cycle{...}");
            return out;
          }
          break;
        }
        if (le >= end_ && !in_cycle) {
          diags_.error("word-missing-cycle", {file_, end_, end_},
                       "a word needs a cycle{...} part, e.g. `a;cycle{b}`");
        } else if (le >= end_) {
          diags_.error("word-syntax", {file_, cycle_begin_, cycle_brace_ + 1},
                       "unterminated cycle{: missing '}'");
        } else {
          diags_.error("word-empty-letter", {file_, le, le + 1},
                       "empty letter before this (use `1` for a letter that allows everything)");
        }
        return out;
      }
      ParsedFormula f = parse_formula(file_, lb, te, diags_);
      if (f.ok() && !f.formula.is_boolean()) {
        diags_.error("word-temporal-letter", {file_, lb, te},
                     "a letter must be a Boolean formula (no X, F, G, U, W, R, M)");
      }
      (in_cycle ? out.word.cycle : out.word.prefix).push_back(f.formula);
      out.letter_ranges.push_back({file_, lb, te});
      if (le >= end_) {
        if (!in_cycle && syntax_.allow_finite) break;
        if (in_cycle) {
          diags_.error("word-syntax", {file_, cycle_begin_, cycle_brace_ + 1},
                       "unterminated cycle{: missing '}'");
        } else {
          diags_.error("word-missing-cycle", {file_, lb, te},
                       "a word needs a cycle{...} part, e.g. `a;cycle{b}`");
        }
        return out;
      }
      char c = text_[le];
      pos_ = le + 1;
      if (c == ';') continue;
      if (c == '}' && in_cycle) {
        closed = true;
        break;
      }
      diags_.error("word-syntax", {file_, le, le + 1},
                   std::string("unexpected '") + c + "'" +
                       (in_cycle ? " in cycle{...}" : " (only cycle{...} uses braces)"));
      return out;
    }
    skip_space();
    if (closed && pos_ < end_) {
      diags_.error("word-syntax", {file_, pos_, end_}, "unexpected text after cycle{...}");
      return out;
    }
    out.ok = diags_.error_count() == errors;
    return out;
  }

 private:
  void skip_space() {
    while (pos_ < end_ && is_space(text_[pos_])) ++pos_;
  }
  bool at_cycle_keyword() {
    static constexpr std::string_view kw = "cycle";
    if (end_ - pos_ < kw.size() || text_.compare(pos_, kw.size(), kw) != 0) return false;
    std::size_t p = pos_ + kw.size();
    while (p < end_ && is_space(text_[p])) ++p;
    if (p >= end_ || text_[p] != '{') return false;
    cycle_begin_ = pos_;
    cycle_brace_ = p;
    return true;
  }
  // End of the letter starting at pos_: the next top-level ; { } or end_.
  std::size_t letter_end() const {
    std::size_t p = pos_;
    bool quoted = false;
    while (p < end_) {
      char c = text_[p];
      if (quoted) {
        if (c == '\\' && p + 1 < end_)
          ++p;
        else if (c == '"')
          quoted = false;
      } else if (c == '"') {
        quoted = true;
      } else if (c == ';' || c == '{' || c == '}') {
        return p;
      }
      ++p;
    }
    return end_;
  }

  std::shared_ptr<const SourceFile> file_;
  const std::string& text_;
  std::size_t pos_, end_;
  Diagnostics& diags_;
  WordSyntax syntax_;
  std::size_t cycle_begin_ = 0, cycle_brace_ = 0;
};

}  // namespace

ParsedWord parse_word(const std::shared_ptr<const SourceFile>& file, std::size_t begin,
                      std::size_t end, Diagnostics& diags, WordSyntax syntax) {
  if (!file) throw InvalidArgument("parse_word: null file");
  end = std::min(end, file->text().size());
  if (begin > end) throw InvalidArgument("parse_word: begin > end");
  return WordParser(file, begin, end, diags, syntax).run();
}

ParsedWord parse_word(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                      WordSyntax syntax) {
  return parse_word(file, 0, file ? file->text().size() : 0, diags, syntax);
}

Word parse_word_or_throw(const std::string& text) {
  auto file = std::make_shared<const SourceFile>("<word>", text);
  Diagnostics diags;
  ParsedWord p = parse_word(file, diags);
  if (!p.ok) throw InvalidArgument(render_text(diags));
  return p.word;
}

std::string to_string(const Word& w) {
  std::string out;
  for (const Formula& f : w.prefix) out += to_string(f) + ";";
  out += "cycle{";
  for (std::size_t i = 0; i < w.cycle.size(); ++i) {
    if (i) out += ";";
    out += to_string(w.cycle[i]);
  }
  return out + "}";
}

}  // namespace ltlc::ltl
