// Spot lasso words as traces, and words without a cycle as finite traces
// (docs/check.md, "Trace formats").  The syntax is frontend/word.h's; here
// each letter must be a concrete valuation.
#include <algorithm>
#include <map>

#include "frontend/word.h"
#include "verify/trace_source.h"

namespace ltlc::verify {

namespace {

// Collects the literals of a cube; false if `f` is not a conjunction of literals.
bool cube_literals(const ltl::Formula& f, std::vector<std::pair<std::string, bool>>& lits) {
  switch (f.op()) {
    case ltl::Op::True:
      return true;
    case ltl::Op::Ap:
      lits.emplace_back(f.ap_name(), true);
      return true;
    case ltl::Op::Not:
      if (!f[0].is(ltl::Op::Ap)) return false;
      lits.emplace_back(f[0].ap_name(), false);
      return true;
    case ltl::Op::And:
      for (const ltl::Formula& c : f.children()) {
        if (!cube_literals(c, lits)) return false;
      }
      return true;
    default:
      return false;
  }
}

// Turns parsed letters into concrete valuations (each must be a cube).
std::optional<Word> concrete_word(const std::shared_ptr<const SourceFile>& file,
                                  const std::vector<ltl::Formula>& prefix,
                                  const std::vector<ltl::Formula>& cycle,
                                  const std::vector<SourceRange>& ranges, Diagnostics& diags) {
  Word w;
  w.has_cycle = !cycle.empty();
  std::size_t errors_before = diags.error_count();
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<std::pair<std::string, bool>>> letters;
  std::vector<ltl::Formula> all(prefix);
  all.insert(all.end(), cycle.begin(), cycle.end());
  for (std::size_t k = 0; k < all.size(); ++k) {
    SourceRange r = k < ranges.size() ? ranges[k] : SourceRange{file, 0, 0};
    std::vector<std::pair<std::string, bool>> lits;
    if (!cube_literals(all[k], lits)) {
      bool f = all[k].is_false();
      diags.error(f ? "word-contradiction" : "word-letter-not-concrete", r,
                  f ? "this letter is unsatisfiable (false, or a proposition both set and negated)"
                    : "a trace letter must be a conjunction of literals (a concrete valuation)");
      letters.emplace_back();
      continue;
    }
    std::sort(lits.begin(), lits.end());
    bool contradiction = false;
    for (std::size_t i = 1; i < lits.size(); ++i) {
      if (lits[i].first == lits[i - 1].first && lits[i].second != lits[i - 1].second)
        contradiction = true;
    }
    if (contradiction) {
      diags.error("word-contradiction", r, "a proposition is both set and negated in this letter");
    }
    for (const std::string& name : all[k].atomic_propositions()) {
      if (!index.count(name)) {
        index[name] = w.lasso.aps.size();
        w.lasso.aps.push_back(name);
      }
    }
    letters.push_back(std::move(lits));
  }
  if (diags.error_count() > errors_before) return std::nullopt;
  for (std::size_t k = 0; k < all.size(); ++k) {
    ltl::Valuation v(w.lasso.aps.size(), false);
    for (const auto& [name, value] : letters[k]) v[index[name]] = value;
    (k < prefix.size() ? w.lasso.prefix : w.lasso.cycle).push_back(std::move(v));
  }
  w.letter_ranges = ranges;
  return w;
}

// '#' starts a comment that runs to the end of the line (outside double
// quotes); comments are blanked out in place so that every letter keeps its
// line and column.
std::string blank_comments(std::string text) {
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (quoted) {
      if (c == '\\' && i + 1 < text.size())
        ++i;
      else if (c == '"')
        quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == '#') {
      for (; i < text.size() && text[i] != '\n'; ++i) text[i] = ' ';
    }
  }
  return text;
}

}  // namespace

std::optional<Word> parse_word(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags) {
  std::shared_ptr<const SourceFile> text = file;
  if (file->text().find('#') != std::string::npos)
    text = std::make_shared<const SourceFile>(file->name(), blank_comments(file->text()));
  ltl::ParsedWord pw = ltl::parse_word(text, diags, {.allow_finite = true});
  if (!pw.ok) return std::nullopt;
  // Letter ranges point into the caller's file, whose text differs from the
  // blanked one only inside comments.
  for (SourceRange& r : pw.letter_ranges) r.file = file;
  return concrete_word(file, pw.word.prefix, pw.word.cycle, pw.letter_ranges, diags);
}

namespace detail {

namespace {

using verify::Word;

class WordReader final : public TraceReader {
 public:
  WordReader(std::string name, Word w) : TraceReader(std::move(name)), word_(std::move(w)) {}
  TraceFormat format() const override { return TraceFormat::Word; }
  std::vector<std::string> columns() const override { return word_.lasso.aps; }
  std::string time_column() const override { return {}; }
  std::optional<std::uint64_t> loop_start() const override {
    if (!word_.has_cycle) return std::nullopt;
    return word_.lasso.prefix.size();
  }
  bool bind(std::span<const Field> fields, Diagnostics& diags) override {
    slots_ = slots_of(fields, counts_);
    index_.assign(fields.size(), kNoSlot);
    bool ok = true;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      std::size_t k = word_.lasso.index_of(fields[i].name);
      if (k < word_.lasso.aps.size() && fields[i].kind != FieldKind::Number) {
        index_[i] = k;
        continue;
      }
      if (fields[i].required) {
        diags.error(
            "missing-column", {},
            "'" + name_ + "': the word never mentions '" + fields[i].name + "'" +
                (fields[i].kind == FieldKind::Number ? " (words carry predicates only)" : "") +
                " (propositions: " + list_names(word_.lasso.aps) + ")");
        ok = false;
      }
    }
    return ok;
  }
  bool present(std::size_t field) const override {
    return field < index_.size() && index_[field] != kNoSlot;
  }
  bool next(Sample& s, Diagnostics&) override {
    if (pos_ >= word_.lasso.size()) return false;
    size_sample(s, counts_);
    const ltl::Valuation& v = word_.lasso.at(pos_);
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      if (index_[i] == kNoSlot) continue;
      if (slots_[i].kind == FieldKind::Boolean)
        s.bools[slots_[i].index] = v[index_[i]];
      else if (slots_[i].kind == FieldKind::Text)
        s.texts[slots_[i].index] = v[index_[i]] ? "1" : "0";
    }
    s.step = pos_;
    s.line = 0;
    s.time = static_cast<double>(pos_);
    ++pos_;
    return true;
  }

 private:
  Word word_;
  std::vector<Slot> slots_;
  std::vector<std::size_t> index_;
  std::size_t counts_[3] = {0, 0, 0};
  std::size_t pos_ = 0;
};

}  // namespace

std::unique_ptr<TraceReader> make_word_reader(std::string name, std::string text,
                                              Diagnostics& diags) {
  auto file = std::make_shared<const SourceFile>(name, std::move(text));
  std::optional<Word> w = parse_word(file, diags);
  if (!w) return nullptr;
  return std::make_unique<WordReader>(std::move(name), std::move(*w));
}

}  // namespace detail
}  // namespace ltlc::verify
