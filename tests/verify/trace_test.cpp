// Trace readers: CSV, JSON Lines, Spot words; diagnostics at file:line:column.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <random>

#include "verify/excerpt.h"
#include "verify/trace.h"

namespace ltlc::verify {
namespace {

struct Read {
  std::vector<Sample> samples;
  Diagnostics diags;
  bool opened = false;
  bool bound = false;
};

Read read_all(const std::string& text, TraceFormat fmt, const std::vector<Field>& fields,
              ReaderOptions opt = {}) {
  Read r;
  auto reader = open_trace_text("trace", text, fmt, r.diags, opt);
  if (!reader) return r;
  r.opened = true;
  r.bound = reader->bind(fields, r.diags);
  if (!r.bound) return r;
  Sample s;
  while (reader->next(s, r.diags)) r.samples.push_back(s);
  return r;
}

std::string first_error(const Diagnostics& d) {
  for (const Diagnostic& x : d) {
    if (x.severity == Severity::Error) return x.code;
  }
  return "";
}

TEST(Csv, ReadsPredicatesNumbersTextAndTime) {
  std::string text =
      "# ltlc trace\n"
      "t,a,b,x_r1,state,phi\n"
      "0,1,false,0.5,A,1\n"
      "0.5,0,TRUE,-1e-3,B,0.5\n"
      "\n"
      "1,true,0,2,\"C,D\",0.25\n";
  auto r = read_all(text, TraceFormat::Csv,
                    {{"a", FieldKind::Boolean},
                     {"b", FieldKind::Boolean},
                     {"x_r1", FieldKind::Number},
                     {"state", FieldKind::Text}});
  ASSERT_TRUE(r.bound) << render_text(r.diags);
  ASSERT_FALSE(r.diags.has_errors()) << render_text(r.diags);
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_EQ(r.samples[0].bools, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(r.samples[1].bools, (std::vector<std::uint8_t>{0, 1}));
  EXPECT_EQ(r.samples[2].bools, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_DOUBLE_EQ(r.samples[1].numbers[0], -1e-3);
  EXPECT_EQ(r.samples[2].texts[0], "C,D");
  EXPECT_DOUBLE_EQ(r.samples[1].time, 0.5);
  EXPECT_EQ(r.samples[2].step, 2u);
  EXPECT_EQ(r.samples[2].line, 6u);
}

TEST(Csv, NoTimeColumnUsesTheStep) {
  auto r = read_all("a\n1\n0\n", TraceFormat::Csv, {{"a", FieldKind::Boolean}});
  ASSERT_EQ(r.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(r.samples[1].time, 1.0);
}

TEST(Csv, MissingColumnIsAnErrorAtTheHeader) {
  auto r = read_all("t,a\n0,1\n", TraceFormat::Csv, {{"b", FieldKind::Boolean}});
  EXPECT_FALSE(r.bound);
  EXPECT_EQ(first_error(r.diags), "missing-column");
  EXPECT_NE(render_text(r.diags).find("trace:1:1:"), std::string::npos);
}

TEST(Csv, OptionalColumnMayBeAbsent) {
  Read r;
  auto reader = open_trace_text("trace", "a\n1\n", TraceFormat::Csv, r.diags);
  std::vector<Field> f{{"a", FieldKind::Boolean}, {"phi", FieldKind::Number, false}};
  ASSERT_TRUE(reader->bind(f, r.diags));
  EXPECT_TRUE(reader->present(0));
  EXPECT_FALSE(reader->present(1));
}

TEST(Csv, BadValueHasLineAndColumn) {
  auto r = read_all("t,a,b\n0,1,0\n1,0,2\n", TraceFormat::Csv,
                    {{"a", FieldKind::Boolean}, {"b", FieldKind::Boolean}});
  ASSERT_EQ(first_error(r.diags), "csv-value");
  std::string text = render_text(r.diags);
  EXPECT_NE(text.find("trace:3:5: error: column 'b' must be 0, 1, true or false, found '2'"),
            std::string::npos)
      << text;
  EXPECT_EQ(r.samples.size(), 1u);
  std::string json = render_json(r.diags);
  EXPECT_NE(json.find("\"line\": 3"), std::string::npos) << json;
}

TEST(Csv, LineNumbersOfLateErrorsAreExact) {
  std::string text = "a\n";
  for (int i = 0; i < 100000; ++i) text += "1\n";
  text += "x\n";
  auto r = read_all(text, TraceFormat::Csv, {{"a", FieldKind::Boolean}});
  EXPECT_EQ(r.samples.size(), 100000u);
  EXPECT_NE(render_text(r.diags).find("trace:100002:1:"), std::string::npos);
}

TEST(Csv, FieldCountMismatch) {
  auto r = read_all("a,b\n1,0,1\n", TraceFormat::Csv, {{"a", FieldKind::Boolean}});
  EXPECT_EQ(first_error(r.diags), "csv-field-count");
  auto r2 = read_all("a,b\n1\n", TraceFormat::Csv, {{"a", FieldKind::Boolean}});
  EXPECT_EQ(first_error(r2.diags), "csv-field-count");
  EXPECT_NE(render_text(r2.diags).find("expected 2 fields, found 1"), std::string::npos);
}

TEST(Csv, TimeMustNotGoBackwards) {
  auto r = read_all("t,a\n0,1\n1,1\n0.5,1\n", TraceFormat::Csv, {{"a", FieldKind::Boolean}});
  EXPECT_EQ(first_error(r.diags), "time-not-monotonic");
  EXPECT_NE(render_text(r.diags).find("trace:4:1:"), std::string::npos);
}

TEST(Csv, HeaderErrors) {
  EXPECT_EQ(first_error(read_all("a,a\n1,1\n", TraceFormat::Csv, {}).diags), "csv-header");
  EXPECT_EQ(first_error(read_all("a,,b\n", TraceFormat::Csv, {}).diags), "csv-header");
  EXPECT_EQ(first_error(read_all("", TraceFormat::Csv, {}).diags), "csv-header");
  EXPECT_EQ(first_error(read_all("\"a,b\n", TraceFormat::Csv, {}).diags), "csv-syntax");
}

TEST(Csv, LineTooLong) {
  ReaderOptions opt;
  opt.max_line_bytes = 64;
  opt.block_bytes = 16;
  std::string text = "a\n1\n" + std::string(100, '1') + "\n";
  auto r = read_all(text, TraceFormat::Csv, {{"a", FieldKind::Boolean}}, opt);
  EXPECT_EQ(first_error(r.diags), "line-too-long");
  EXPECT_NE(render_text(r.diags).find("trace:3:1:"), std::string::npos);
}

TEST(Csv, StreamsAFileInSmallBlocks) {
  // Lines straddle block boundaries; CRLF endings; no final newline.
  std::string path = ::testing::TempDir() + "/verify_stream.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "t,a,x_r\r\n";
    for (int i = 0; i < 5000; ++i) out << i << "," << (i % 3 == 0) << "," << i * 0.5 << "\r\n";
    out << "5000,1,1";
  }
  ReaderOptions opt;
  opt.block_bytes = 7;
  opt.max_line_bytes = 32;
  Diagnostics d;
  auto reader = open_trace(path, TraceFormat::Csv, d, opt);
  ASSERT_TRUE(reader);
  std::vector<Field> f{{"a", FieldKind::Boolean}, {"x_r", FieldKind::Number}};
  ASSERT_TRUE(reader->bind(f, d));
  Sample s;
  std::uint64_t n = 0;
  while (reader->next(s, d)) {
    if (n < 5000) {
      ASSERT_EQ(s.bools[0], n % 3 == 0) << n;
      ASSERT_DOUBLE_EQ(s.numbers[0], static_cast<double>(n) * 0.5);
    }
    ++n;
  }
  EXPECT_FALSE(d.has_errors()) << render_text(d);
  EXPECT_EQ(n, 5001u);
  std::remove(path.c_str());
}

TEST(Jsonl, FlatNestedAndSparseRecordsHoldTheLastValue) {
  std::string text =
      "{\"ltlc\": {\"version\": \"0.1.0\"}}\n"
      "{\"t\": 0, \"ap\": {\"a\": 1, \"b\": false}, \"x_r1\": 0.5}\n"
      "{\"t\": 0.1, \"b\": true}\n"
      "\n"
      "{\"t\": 0.2, \"ap\": {\"a\": 0}, \"x_r1\": 1.5}\n";
  auto r =
      read_all(text, TraceFormat::Jsonl,
               {{"a", FieldKind::Boolean}, {"b", FieldKind::Boolean}, {"x_r1", FieldKind::Number}});
  ASSERT_FALSE(r.diags.has_errors()) << render_text(r.diags);
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_EQ(r.samples[1].bools, (std::vector<std::uint8_t>{1, 1}));  // a held
  EXPECT_DOUBLE_EQ(r.samples[1].numbers[0], 0.5);                    // x held
  EXPECT_EQ(r.samples[2].bools, (std::vector<std::uint8_t>{0, 1}));
  EXPECT_DOUBLE_EQ(r.samples[2].time, 0.2);
  EXPECT_EQ(r.samples[2].line, 5u);
}

TEST(Jsonl, Errors) {
  auto missing =
      read_all("{\"a\": 1}\n{\"b\": 1}\n", TraceFormat::Jsonl, {{"b", FieldKind::Boolean}});
  EXPECT_EQ(first_error(missing.diags), "missing-column");
  auto syntax =
      read_all("{\"a\": 1}\n{\"a\": 1,}\n", TraceFormat::Jsonl, {{"a", FieldKind::Boolean}});
  EXPECT_EQ(first_error(syntax.diags), "jsonl-syntax");
  EXPECT_NE(render_text(syntax.diags).find("trace:2:"), std::string::npos);
  auto type =
      read_all("{\"a\": 1}\n{\"a\": \"yes\"}\n", TraceFormat::Jsonl, {{"a", FieldKind::Boolean}});
  EXPECT_EQ(first_error(type.diags), "jsonl-value");
  EXPECT_NE(render_text(type.diags).find("trace:2:2:"), std::string::npos)
      << render_text(type.diags);
  auto notobj = read_all("[1]\n", TraceFormat::Jsonl, {});
  EXPECT_EQ(first_error(notobj.diags), "jsonl-syntax");
  auto time = read_all("{\"t\": 0, \"a\": 1}\n{\"a\": 0}\n", TraceFormat::Jsonl,
                       {{"a", FieldKind::Boolean}});
  EXPECT_EQ(first_error(time.diags), "jsonl-time");
}

// The CSV fast path (rows scanned in place, Note [csv fast path]) against
// the general path on random traces mixing what the fast path takes (0/1,
// plain decimals, unbound columns, CRLF) with what it hands over (quotes,
// blanks, true/false, exponents, long mantissas, comments, blank lines, bad
// values, wrong field counts, time going backwards): the same samples, the
// same diagnostics, with blocks small enough to split rows across refills.
TEST(Csv, FastPathAndGeneralPathAgree) {
  std::mt19937_64 rng(41);
  auto pick = [&](std::initializer_list<const char*> xs) {
    return std::string(xs.begin()[rng() % xs.size()]);
  };
  int errors = 0;
  for (int iter = 0; iter < 300; ++iter) {
    std::string text = "t,a,x,b,c,d,e,s,y\n";
    const int rows = 1 + static_cast<int>(rng() % 40);
    double t = 0;
    for (int k = 0; k < rows; ++k) {
      const unsigned kind = rng() % 40;
      if (kind == 0) {
        text += "# comment\n";
        continue;
      }
      if (kind == 1) {
        text += "\n";
        continue;
      }
      t += (rng() % 3) * 0.25;
      std::string time = kind == 2 ? "1e0" : kind == 3 ? std::to_string(t - 5) : std::to_string(t);
      auto b = [&] {
        unsigned r = rng() % 60;
        return r == 0 ? pick({"true", " 1", "0 ", "\"1\"", "2", ""})
                      : std::string(r % 2 ? "1" : "0");
      };
      auto num = [&] {
        unsigned r = rng() % 30;
        if (r == 0)
          return pick({"1e-3", "12345678901234567890", " 2.5", "-0", "+.5", "5.", "x", "nan"});
        return std::to_string(static_cast<int>(rng() % 20000) - 10000) + "." +
               std::to_string(rng() % 1000);
      };
      std::string row = time + "," + b() + "," + num() + "," + b() + "," + b() + "," + b() + "," +
                        b() + "," + pick({"A", "B2", "\"C,D\"", " E "}) + "," + num();
      if (kind == 4) row += ",9";
      if (kind == 5) row = row.substr(0, row.rfind(','));
      text += row + (rng() % 5 == 0 ? "\r\n" : "\n");
    }
    if (rng() % 2) text.pop_back();  // no final newline
    std::vector<Field> fields = {{"e", FieldKind::Boolean}, {"a", FieldKind::Boolean},
                                 {"x", FieldKind::Number},  {"b", FieldKind::Boolean},
                                 {"c", FieldKind::Boolean}, {"d", FieldKind::Boolean},
                                 {"s", FieldKind::Text}};
    ReaderOptions fast, general;
    fast.block_bytes = general.block_bytes = 64 + rng() % 200;
    fast.max_line_bytes = general.max_line_bytes = 512;
    general.csv_fast_path = false;
    Read f = read_all(text, TraceFormat::Csv, fields, fast);
    Read g = read_all(text, TraceFormat::Csv, fields, general);
    ASSERT_EQ(render_text(f.diags), render_text(g.diags)) << text;
    ASSERT_EQ(f.samples.size(), g.samples.size()) << text;
    for (std::size_t i = 0; i < f.samples.size(); ++i) {
      const Sample &x = f.samples[i], &y = g.samples[i];
      ASSERT_EQ(x.step, y.step);
      ASSERT_EQ(x.line, y.line) << text;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(x.time), std::bit_cast<std::uint64_t>(y.time)) << text;
      ASSERT_EQ(x.bools, y.bools) << text;
      ASSERT_EQ(x.texts, y.texts) << text;
      ASSERT_EQ(x.numbers.size(), y.numbers.size());
      for (std::size_t j = 0; j < x.numbers.size(); ++j)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(x.numbers[j]),
                  std::bit_cast<std::uint64_t>(y.numbers[j]))
            << text;
    }
    errors += f.diags.has_errors();
  }
  EXPECT_GT(errors, 50);
}

// The same agreement on fixed-width predicate rows, which take the row-layout
// path (Note [csv row layout]), with single bytes mutated into delimiters,
// quotes, comment marks, blanks, CR, exponents or wrong digits.
TEST(Csv, RowLayoutPathAndGeneralPathAgree) {
  std::mt19937_64 rng(47);
  int mutated = 0;
  for (int iter = 0; iter < 400; ++iter) {
    std::string text = rng() % 2 ? "t,a,u,b,c,d,e\n" : "a,u,b,c,d,e,t\n";
    const bool time_last = text[0] == 'a';
    const bool decimal = rng() % 2;
    const int rows = 1 + static_cast<int>(rng() % 60);
    for (int k = 0; k < rows; ++k) {
      char tbuf[32];
      std::snprintf(tbuf, sizeof tbuf, decimal ? "%03d.%02d" : "%05d", 100 + k, k % 100);
      std::string t = tbuf, row;
      auto b = [&] { return std::string(rng() % 2 ? "1" : "0"); };
      std::string u = std::string(1 + rng() % 3, 'x');
      row = time_last ? b() + "," + u + "," + b() + "," + b() + "," + b() + "," + b() + "," + t
                      : t + "," + b() + "," + u + "," + b() + "," + b() + "," + b() + "," + b();
      if (rng() % 8 == 0) {
        static const std::string kMutations("\",#\r 2.e-x9\0", 12);
        row[rng() % row.size()] = kMutations[rng() % kMutations.size()];
        ++mutated;
      }
      text += row + "\n";
    }
    std::vector<Field> fields = {{"e", FieldKind::Boolean},
                                 {"a", FieldKind::Boolean},
                                 {"b", FieldKind::Boolean},
                                 {"c", FieldKind::Boolean},
                                 {"d", FieldKind::Boolean}};
    if (rng() % 3 == 0) fields.push_back({"t", FieldKind::Number});
    ReaderOptions fast, general;
    fast.block_bytes = general.block_bytes = 64 + rng() % 300;
    general.csv_fast_path = false;
    Read f = read_all(text, TraceFormat::Csv, fields, fast);
    Read g = read_all(text, TraceFormat::Csv, fields, general);
    ASSERT_EQ(render_text(f.diags), render_text(g.diags)) << text;
    ASSERT_EQ(f.samples.size(), g.samples.size()) << text;
    for (std::size_t i = 0; i < f.samples.size(); ++i) {
      const Sample &x = f.samples[i], &y = g.samples[i];
      ASSERT_EQ(x.step, y.step);
      ASSERT_EQ(x.line, y.line) << text;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(x.time), std::bit_cast<std::uint64_t>(y.time)) << text;
      ASSERT_EQ(x.bools, y.bools) << text;
      ASSERT_EQ(x.numbers.size(), y.numbers.size());
      for (std::size_t j = 0; j < x.numbers.size(); ++j)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(x.numbers[j]),
                  std::bit_cast<std::uint64_t>(y.numbers[j]));
    }
  }
  EXPECT_GT(mutated, 500);
}

// The fast path's decimal conversion is exact: the same double as
// std::from_chars for plain decimals up to 18 digits (mantissa <= 2^53).
TEST(Csv, FastDecimalsEqualFromChars) {
  std::mt19937_64 rng(43);
  std::string text = "t,v\n";
  std::vector<double> expected;
  for (int k = 0; k < 20000; ++k) {
    std::string v = (rng() % 2 ? "-" : "") + std::to_string(rng() % 100000000);
    if (rng() % 3) {
      std::string frac = std::to_string(rng() % 10000000000ull);
      v += "." + frac.substr(0, 1 + rng() % frac.size());
    }
    double d = 0;
    std::from_chars(v.data(), v.data() + v.size(), d);
    expected.push_back(d);
    text += std::to_string(k) + "," + v + "\n";
  }
  Read r = read_all(text, TraceFormat::Csv, {{"v", FieldKind::Number}});
  ASSERT_FALSE(r.diags.has_errors()) << render_text(r.diags);
  ASSERT_EQ(r.samples.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(r.samples[i].numbers[0]),
              std::bit_cast<std::uint64_t>(expected[i]))
        << i;
}

TEST(Word, LassoAndFiniteWords) {
  Diagnostics d;
  auto file = std::make_shared<const SourceFile>("w", "a & !b; b; cycle{a; !a & !b}");
  auto w = parse_word(file, d);
  ASSERT_TRUE(w) << render_text(d);
  EXPECT_TRUE(w->has_cycle);
  EXPECT_EQ(w->lasso.aps, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(w->lasso.prefix.size(), 2u);
  ASSERT_EQ(w->lasso.cycle.size(), 2u);
  EXPECT_EQ(w->lasso.prefix[1], (ltl::Valuation{false, true}));  // a unmentioned: false
  auto finite = parse_word(std::make_shared<const SourceFile>("w", "a;b;1"), d);
  ASSERT_TRUE(finite);
  EXPECT_FALSE(finite->has_cycle);
  EXPECT_EQ(finite->lasso.prefix.size(), 3u);
  EXPECT_FALSE(d.has_errors());
}

TEST(Word, NonConcreteLettersAreErrors) {
  Diagnostics d;
  EXPECT_FALSE(parse_word(std::make_shared<const SourceFile>("w", "a | b;cycle{a}"), d));
  EXPECT_EQ(first_error(d), "word-letter-not-concrete");
  Diagnostics d2;
  EXPECT_FALSE(parse_word(std::make_shared<const SourceFile>("w", "a;cycle{}"), d2));
  EXPECT_FALSE(first_error(d2).empty());
  Diagnostics d3;
  EXPECT_FALSE(parse_word(std::make_shared<const SourceFile>("w", "a & !a;b"), d3));
  EXPECT_EQ(first_error(d3), "word-contradiction");
}

TEST(Word, FiniteWordsShareTheLassoSyntaxCommentsAndLocations) {
  // One scanner (frontend/word.h) for both kinds of word: a finite word may
  // end with ';', '#' comments are skipped, errors keep their line and column.
  Diagnostics d;
  auto w = parse_word(std::make_shared<const SourceFile>(
                          "w", "# a finite trace\na & !b;   # first\n\"x;y\";\n!a;\n"),
                      d);
  ASSERT_TRUE(w) << render_text(d);
  EXPECT_FALSE(w->has_cycle);
  ASSERT_EQ(w->lasso.prefix.size(), 3u);
  EXPECT_EQ(w->lasso.aps.size(), 3u);
  Diagnostics empty;
  EXPECT_FALSE(parse_word(std::make_shared<const SourceFile>("w", "  # nothing\n"), empty));
  EXPECT_EQ(first_error(empty), "word-syntax");
  Diagnostics bad;
  EXPECT_FALSE(parse_word(std::make_shared<const SourceFile>("w", "a;\nb | c;d"), bad));
  EXPECT_EQ(first_error(bad), "word-letter-not-concrete");
  EXPECT_NE(render_text(bad).find("w:2:1:"), std::string::npos) << render_text(bad);
  Diagnostics temporal;
  EXPECT_FALSE(parse_word(std::make_shared<const SourceFile>("w", "a;X b"), temporal));
  EXPECT_EQ(first_error(temporal), "word-temporal-letter");
  Diagnostics brace;
  EXPECT_FALSE(parse_word(std::make_shared<const SourceFile>("w", "a;b}"), brace));
  EXPECT_EQ(first_error(brace), "word-syntax");
}

TEST(Word, ReaderYieldsPrefixThenOneCycleAndLoopStart) {
  auto r = read_all("a;cycle{b;a&b}", TraceFormat::Word,
                    {{"a", FieldKind::Boolean}, {"b", FieldKind::Boolean}});
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_EQ(r.samples[2].bools, (std::vector<std::uint8_t>{1, 1}));
  Diagnostics d;
  auto reader = open_trace_text("w", "a;cycle{b}", TraceFormat::Word, d);
  ASSERT_TRUE(reader);
  EXPECT_EQ(reader->loop_start(), 1u);
  std::vector<Field> f{{"c", FieldKind::Boolean}};
  EXPECT_FALSE(reader->bind(f, d));
  EXPECT_EQ(first_error(d), "missing-column");
}

TEST(Excerpt, RendersTheRealLineNumber) {
  Diagnostics d;
  d.add(excerpt_error("x", "big.csv", 123456, "1,0,zz", 4, 6, "bad"));
  std::string text = render_text(d);
  EXPECT_EQ(text.rfind("big.csv:123456:5: error: bad [x]\n  1,0,zz\n      ^~\n", 0), 0u) << text;
  EXPECT_EQ(d.items()[0].range.file->first_line(), 123456u);
  SourceFile plain("p", "abc");
  EXPECT_EQ(plain.first_line(), 1u);
  // JSON carries the same real line.
  EXPECT_NE(render_json(d).find("\"line\": 123456"), std::string::npos) << render_json(d);
}

TEST(Numbers, ParseBoolAndNumber) {
  EXPECT_EQ(parse_bool("1"), true);
  EXPECT_EQ(parse_bool("False"), false);
  EXPECT_FALSE(parse_bool("2"));
  EXPECT_FALSE(parse_bool(""));
  EXPECT_EQ(parse_number("+1.5e2"), 150.0);
  EXPECT_FALSE(parse_number("nan"));
  EXPECT_FALSE(parse_number("inf"));
  EXPECT_FALSE(parse_number("1.5x"));
  EXPECT_FALSE(parse_number(""));
}

}  // namespace
}  // namespace ltlc::verify
