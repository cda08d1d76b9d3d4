// Unit tests of the spec parameter table (frontend/spec_params.h): the table
// against its documentation, and every consumer of the table (parser,
// checker, JSON form, --set) against values written by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "frontend/spec_json.h"
#include "frontend/spec_params.h"
#include "frontend/spec_parse.h"
#include "tests/support/files.h"

namespace ltlc::spec {
namespace {

using ltlc::test::read_file;

std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  std::getline(ss, cell, '|');  // before the first '|'
  while (std::getline(ss, cell, '|')) {
    auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!cells.empty() && cells.back().empty()) cells.pop_back();
  return cells;
}

std::string unquote(std::string s) {
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') return s.substr(1, s.size() - 2);
  return s;
}

std::string accepts_text(const ParamInfo& p) {
  switch (p.domain) {
    case ParamDomain::Positive:
      return "> 0";
    case ParamDomain::AtLeastOne:
      return "≥ 1";
    case ParamDomain::Finite:
      return "finite";
    case ParamDomain::NonNegative:
      return "≥ 0";
    case ParamDomain::PositiveOrOff:
      return "> 0 (left out: off)";
    case ParamDomain::Integer:
      return "integer in [0, 2^53]";
    case ParamDomain::Navigation: {
      std::string out;
      for (const std::string& c : parameter_choices(p))
        out += (out.empty() ? "`" : ", `") + c + "`";
      return out;
    }
  }
  return "?";
}

std::string documented_set_name(const ParamInfo& p) {
  std::string s(p.set_name);
  return p.block == ParamBlock::Controller ? s + ".<controller>" : s;
}

// The rows of the table under "### Parameters" in docs/spec-language.md.
TEST(SpecParams, DocsListEveryParameter) {
  std::istringstream doc(read_file(LTLC_SOURCE_DIR "/docs/spec-language.md"));
  std::string line;
  bool in_section = false;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(doc, line)) {
    if (line.rfind("### ", 0) == 0) in_section = line == "### Parameters";
    if (!in_section || line.rfind("| ", 0) != 0) continue;
    auto cells = split_row(line);
    if (cells.size() == 6 &&
        (cells[0] == "global" || cells[0] == "controller" || cells[0] == "simulation")) {
      rows.push_back(cells);
    }
  }
  auto params = spec_parameters();
  ASSERT_EQ(rows.size(), params.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ParamInfo& p = params[i];
    const auto& r = rows[i];
    SCOPED_TRACE(std::string(p.name));
    EXPECT_EQ(r[0], to_string(p.block));
    EXPECT_EQ(unquote(r[1]), p.name);
    EXPECT_EQ(unquote(r[2]), documented_set_name(p));
    EXPECT_EQ(r[3], accepts_text(p));
    if (p.is_number()) {
      EXPECT_EQ(std::strtod(r[4].c_str(), nullptr), default_number(p)) << r[4];
    } else {
      EXPECT_EQ(unquote(r[4]), default_text(p));
    }
  }
}

TEST(SpecParams, TableIsConsistent) {
  std::set<std::pair<int, std::string>> names;
  std::set<std::string> set_names;
  for (const ParamInfo& p : spec_parameters()) {
    SCOPED_TRACE(std::string(p.name));
    EXPECT_TRUE(names.insert({static_cast<int>(p.block), std::string(p.name)}).second);
    if (p.block != ParamBlock::Controller) {
      // --set looks global and simulation names up in one namespace.
      EXPECT_TRUE(set_names.insert(std::string(p.set_name)).second);
      if (p.set_name != p.name) {
        EXPECT_TRUE(set_names.insert(std::string(p.name)).second);
      }
    }
    EXPECT_FALSE(p.meaning.empty());
    EXPECT_FALSE(p.doc.empty());
    int members = (p.global != nullptr) + (p.kind != nullptr) + (p.controller != nullptr) +
                  (p.simulation != nullptr);
    EXPECT_EQ(members, 1);
    if (p.domain == ParamDomain::Navigation) {
      EXPECT_NE(p.kind, nullptr);
    } else {
      EXPECT_EQ(p.global != nullptr, p.block == ParamBlock::Global);
      EXPECT_EQ(p.controller != nullptr, p.block == ParamBlock::Controller);
      EXPECT_EQ(p.simulation != nullptr, p.block == ParamBlock::Simulation);
      if (p.domain == ParamDomain::PositiveOrOff) {
        // Off by default, and "off" cannot be written.
        EXPECT_EQ(default_number(p), 0);
        EXPECT_EQ(domain_problem(p, 0), DomainProblem::NotPositive);
      } else {
        EXPECT_EQ(domain_problem(p, default_number(p)), DomainProblem::None);
      }
    }
    EXPECT_EQ(find_parameter(p.block, p.name), &p);
  }
  EXPECT_EQ(find_parameter(ParamBlock::Global, "offset_scale"), nullptr);
}

TEST(SpecParams, Domains) {
  const ParamInfo& k = *find_parameter(ParamBlock::Global, "k");
  EXPECT_EQ(domain_problem(k, 1), DomainProblem::None);
  EXPECT_EQ(domain_problem(k, 0.5), DomainProblem::BelowOne);
  EXPECT_EQ(domain_problem(k, 0), DomainProblem::NotPositive);
  EXPECT_EQ(domain_problem(k, std::nan("")), DomainProblem::NotFinite);
  const ParamInfo& s = *find_parameter(ParamBlock::Controller, "offset_scale");
  EXPECT_EQ(domain_problem(s, -3), DomainProblem::None);
  EXPECT_EQ(domain_problem(s, 1.0 / 0.0), DomainProblem::NotFinite);
  const ParamInfo& h = *find_parameter(ParamBlock::Simulation, "horizon");
  EXPECT_EQ(domain_problem(h, -1), DomainProblem::NotPositive);
  EXPECT_EQ(domain_problem(h, 1e-300), DomainProblem::None);
}

// A value of `p` in its domain that differs from the default.
std::string other_value(const ParamInfo& p) {
  if (!p.is_number()) return "pairwise";
  if (p.domain == ParamDomain::PositiveOrOff) return "0.25";
  std::ostringstream s;
  s << 2 * default_number(p);
  return s.str();
}

// The default as a spec would write it: "" (leave the line out) where the
// default is "off".
std::string written_default(const ParamInfo& p) {
  return p.domain == ParamDomain::PositiveOrOff ? std::string() : default_text(p);
}

// A one-robot spec with every parameter written with `value(p)` (left out
// where that is empty).
template <class Fn>
std::string spec_with(Fn value) {
  std::string text =
      "task t\n"
      "workspace center (0, 0) radius 1.5\n"
      "robot R1 radius 0.05 start (-1, 0) goal (1, 0)\n";
  auto block = [&](ParamBlock b) {
    std::string out;
    for (const ParamInfo* p : parameters_of(b)) {
      const std::string v = value(*p);
      if (!v.empty()) out += "  " + std::string(p->name) + " " + v + "\n";
    }
    return out;
  };
  text += "global g\n" + block(ParamBlock::Global);
  text +=
      "controller c\n  moves R1\n" + block(ParamBlock::Controller) + "  x(R1) = 0.5\n  y(R1) = 0\n";
  text += "simulation\n" + block(ParamBlock::Simulation);
  text += "formula G g & F c\n";
  return text;
}

std::string value_of(const ParamInfo& p, const Spec& s) {
  if (!p.is_number()) return to_string(s.global.kind);
  double v = p.block == ParamBlock::Global       ? number_of(p, s.global)
             : p.block == ParamBlock::Controller ? number_of(p, s.controllers.at(0))
                                                 : number_of(p, s.sim);
  std::ostringstream out;
  out << v;
  return out.str();
}

std::optional<Spec> parse(const std::string& text, Diagnostics& d) {
  return parse_spec(std::make_shared<const SourceFile>("t.ltlc", text), d);
}

TEST(SpecParams, ParserAndJsonReadEveryParameter) {
  Diagnostics d;
  auto s = parse(spec_with(other_value), d);
  ASSERT_TRUE(s) << render_text(d);
  for (const ParamInfo& p : spec_parameters()) {
    EXPECT_EQ(value_of(p, *s), other_value(p)) << p.name;
  }
  // Each value's range is its number in the text.
  const GlobalController& g = s->global;
  SourceRange r = g.value_ranges.find("eps2", {});
  ASSERT_TRUE(r.valid());
  EXPECT_EQ(s->source->text().substr(r.begin, r.end - r.begin),
            other_value(*find_parameter(ParamBlock::Global, "eps2")));
  // The JSON form carries them all, and reads back to the same values.
  std::string json = spec_to_json(*s);
  Diagnostics dj;
  auto back = spec_from_json(std::make_shared<const SourceFile>("t.json", json), dj);
  ASSERT_TRUE(back) << render_text(dj);
  for (const ParamInfo& p : spec_parameters()) {
    EXPECT_EQ(value_of(p, *back), other_value(p)) << p.name;
    EXPECT_NE(json.find("\"" + std::string(p.name) + "\": "), std::string::npos) << p.name;
  }
}

TEST(SpecParams, DefaultsApplyWhenNotWritten) {
  Diagnostics d;
  auto s = parse(
      "task t\nworkspace radius 1.5\nrobot R1 radius 0.05 start (-1, 0) goal (1, 0)\n"
      "global g\ncontroller c\n  moves R1\n  x(R1) = 0.5\nformula G g & F c\n",
      d);
  ASSERT_TRUE(s) << render_text(d);
  for (const ParamInfo& p : spec_parameters()) {
    std::ostringstream expected;
    if (p.is_number()) {
      expected << default_number(p);
    } else {
      expected << default_text(p);
    }
    EXPECT_EQ(value_of(p, *s), expected.str()) << p.name;
  }
}

TEST(SpecParams, CheckerRejectsValuesOutsideTheDomain) {
  for (const ParamInfo& p : spec_parameters()) {
    if (p.domain != ParamDomain::Positive && p.domain != ParamDomain::AtLeastOne &&
        p.domain != ParamDomain::PositiveOrOff) {
      continue;
    }
    SCOPED_TRACE(std::string(p.name));
    for (const char* bad : {"0", "-2"}) {
      Diagnostics d;
      auto s = parse(spec_with([&](const ParamInfo& q) {
                       return &q == &p ? std::string(bad) : written_default(q);
                     }),
                     d);
      EXPECT_FALSE(s);
      ASSERT_EQ(d.error_count(), 1u) << render_text(d);
      const Diagnostic& e = *d.begin();
      EXPECT_EQ(e.code, "invalid-parameter");
      EXPECT_NE(e.message.find("'" + std::string(p.name) + "' of "), std::string::npos);
      EXPECT_NE(e.message.find("expected a positive number"), std::string::npos) << e.message;
      EXPECT_EQ(d.begin()->range.file->text().substr(e.range.begin, e.range.end - e.range.begin),
                bad);
    }
  }
  Diagnostics d;
  parse(spec_with([](const ParamInfo& q) {
          return q.name == "k" && q.block == ParamBlock::Global ? std::string("0.5")
                                                                : written_default(q);
        }),
        d);
  ASSERT_EQ(d.error_count(), 1u) << render_text(d);
  EXPECT_EQ(d.begin()->message,
            "'k' of the global controller is 0.5; the navigation-function exponent must be at "
            "least 1");
}

TEST(SpecParams, OverridesSetEveryParameterByEitherName) {
  Diagnostics d0;
  const auto base = parse(spec_with(written_default), d0);
  ASSERT_TRUE(base) << render_text(d0);
  for (const ParamInfo& p : spec_parameters()) {
    std::vector<std::string> keys{std::string(p.set_name), std::string(p.name)};
    for (std::string key : keys) {
      if (p.block == ParamBlock::Controller) key += ".c";
      Spec s = *base;
      Diagnostics d;
      EXPECT_TRUE(apply_override(s, key + "=" + other_value(p), d)) << key << render_text(d);
      EXPECT_TRUE(d.empty());
      EXPECT_EQ(value_of(p, s), other_value(p)) << key;
      // Nothing else changed.
      for (const ParamInfo& q : spec_parameters()) {
        if (&q != &p) {
          EXPECT_EQ(value_of(q, s), value_of(q, *base)) << key << " changed " << q.name;
        }
      }
    }
  }
}

TEST(SpecParams, BadOverridesAreErrorsAndChangeNothing) {
  Diagnostics d0;
  const auto base = parse(spec_with(written_default), d0);
  ASSERT_TRUE(base);
  const std::pair<const char*, const char*> cases[] = {
      {"k1=-3", "k1 must be positive, got -3"},
      {"saturation_distance=0", "ds must be positive, got 0"},
      {"k=0.5", "k must be at least 1, got 0.5"},
      {"k=-1", "k must be at least 1, got -1"},
      {"T_s=abc", "value of 'T_s' is not a finite number: 'abc'"},
      {"horizon=inf", "value of 'horizon' is not a finite number: 'inf'"},
      {"rtol=1e999", "value of 'rtol' is not a finite number: '1e999'"},
      {"eps1=", "value of 'eps1' is not a finite number: ''"},
      {"navigation=normalised",
       "navigation must be normalized, printed or pairwise, got "
       "'normalised'"},
      {"gain.c=0", "gain must be positive, got 0"},
      {"gain.nope=1", "no controller 'nope' in the spec (in 'gain.nope')"},
      {"=1", "--set expects key=value, got '=1'"},
      {"k1", "--set expects key=value, got 'k1'"},
      {"nosuch=1",
       "unknown parameter 'nosuch' (known: navigation, k, lambda, h, ds, k1, eps1, eps2, eps3, "
       "far_field_rate, T_s, horizon, rtol, atol, goal_tolerance, min_dwell, observation_noise, "
       "disturbance, "
       "sampling_jitter, seed, gain.<controller>, offset_scale.<controller>, start.<robot>, "
       "heading.<robot>)"},
      {"moves.c=1",
       "unknown parameter 'moves.c' (known: navigation, k, lambda, h, ds, k1, eps1, "
       "eps2, eps3, far_field_rate, T_s, horizon, rtol, atol, goal_tolerance, min_dwell, "
       "observation_noise, disturbance, "
       "sampling_jitter, seed, gain.<controller>, offset_scale.<controller>, start.<robot>, "
       "heading.<robot>)"},
      {"disturbance=-0.1", "disturbance must not be negative, got -0.1"},
      {"seed=1.5", "seed must be an integer in [0, 2^53], got 1.5"},
      {"seed=1e17", "seed must be an integer in [0, 2^53], got 1e17"},
      {"min_dwell=0",
       "min_dwell must be positive, got 0 (a spec without it has no minimum dwell time)"},
  };
  for (const auto& [item, message] : cases) {
    Spec s = *base;
    Diagnostics d;
    EXPECT_FALSE(apply_override(s, item, d)) << item;
    ASSERT_EQ(d.size(), 1u) << item;
    EXPECT_EQ(d.begin()->code, "bad-override");
    EXPECT_EQ(d.begin()->message, message);
    EXPECT_FALSE(d.begin()->range.valid());
    EXPECT_EQ(spec_to_json(s), spec_to_json(*base)) << item;
  }
  // offset_scale accepts any finite number, as in the spec language.
  Spec s = *base;
  Diagnostics d;
  EXPECT_TRUE(apply_override(s, "offset_scale.c=-0.5", d));
  EXPECT_EQ(s.controllers[0].offset_scale, -0.5);
  // apply_overrides applies every good item and reports every bad one.
  const std::vector<std::string> items{"k1=3", "nosuch=1", "eps1=0.02", "k=0"};
  EXPECT_FALSE(apply_overrides(s, items, d));
  EXPECT_EQ(d.error_count(), 2u);
  EXPECT_EQ(s.global.gain, 3);
  EXPECT_EQ(s.global.eps1, 0.02);
}

// A feature that is off when left out (ParamDomain::PositiveOrOff): the JSON
// form leaves it out too, and a written 0 is an error in both forms.
TEST(SpecParams, OffByOmissionRoundTripsAndRejectsZero) {
  Diagnostics d;
  auto s = parse(spec_with(written_default), d);
  ASSERT_TRUE(s) << render_text(d);
  EXPECT_EQ(s->sim.min_dwell, 0);
  const std::string json = spec_to_json(*s);
  EXPECT_EQ(json.find("min_dwell"), std::string::npos) << json;
  Diagnostics dj;
  auto back = spec_from_json(std::make_shared<const SourceFile>("t.json", json), dj);
  ASSERT_TRUE(back) << render_text(dj);
  EXPECT_EQ(back->sim.min_dwell, 0);

  const std::string key = "\"simulation\": {";
  const std::size_t at = json.find(key);
  ASSERT_NE(at, std::string::npos) << json;
  std::string zero = json;
  zero.insert(at + key.size(), "\"min_dwell\": 0, ");
  Diagnostics dz;
  EXPECT_FALSE(spec_from_json(std::make_shared<const SourceFile>("t.json", zero), dz));
  ASSERT_EQ(dz.error_count(), 1u) << render_text(dz);
  EXPECT_EQ(dz.begin()->code, "invalid-parameter");
  const Diagnostic& e = *dz.begin();
  EXPECT_EQ(zero.substr(e.range.begin, e.range.end - e.range.begin), "0");
}

// Values each in their domain that do not fit together: the checker and the
// overrides find the same conflicts (parameter_conflicts).
TEST(SpecParams, ConflictsBetweenParameters) {
  const std::string two_robots =
      "task t\nworkspace radius 1.5\n"
      "robot R1 radius 0.05 start (-1, 0) goal (1, 0)\n"
      "robot R2 radius 0.05 start (-1, 0.5) goal (1, 0.5)\n"
      "global g\ncontroller c\n  moves R1\n  x(R1) = 0.5\nformula G g & F c\n";
  Diagnostics d0;
  const auto base = parse(two_robots, d0);
  ASSERT_TRUE(base) << render_text(d0);
  EXPECT_TRUE(parameter_conflicts(*base).empty());

  Spec s = *base;
  Diagnostics d;
  EXPECT_FALSE(apply_overrides(s, std::vector<std::string>{"T_s=50"}, d));
  ASSERT_EQ(d.size(), 1u) << render_text(d);
  EXPECT_EQ(d.begin()->code, "bad-override");
  EXPECT_EQ(d.begin()->message,
            "with these overrides, the horizon 30 is shorter than one sampling period (50)");
  ASSERT_EQ(parameter_conflicts(s).size(), 1u);
  EXPECT_EQ(parameter_conflicts(s)[0].kind, ParameterConflict::Kind::HorizonBelowSamplingPeriod);

  s = *base;
  Diagnostics d2;
  EXPECT_FALSE(apply_overrides(s, std::vector<std::string>{"ds=0.1"}, d2));
  ASSERT_EQ(d2.size(), 1u) << render_text(d2);
  EXPECT_EQ(d2.begin()->message,
            "with these overrides, ds 0.1 must exceed the sum of the radii of robots 'R1' and "
            "'R2' (0.1)");
  // The pairwise form divides by d_s² − (r_i + r_j)² too (control/navigation_function.cpp
  // rejects it); only the printed form has no saturated proximities.
  s = *base;
  Diagnostics d3;
  EXPECT_FALSE(apply_overrides(s, std::vector<std::string>{"ds=0.1", "navigation=pairwise"}, d3));
  s = *base;
  Diagnostics d3b;
  EXPECT_TRUE(apply_overrides(s, std::vector<std::string>{"ds=0.1", "navigation=printed"}, d3b))
      << render_text(d3b);

  // The checker reports the same conflicts, located in the spec.
  Diagnostics d4;
  EXPECT_FALSE(parse(two_robots + "simulation\n  sampling_period 50\n", d4));
  ASSERT_EQ(d4.error_count(), 1u) << render_text(d4);
  EXPECT_EQ(d4.begin()->message, "the horizon 30 is shorter than one sampling period (50)");
  Diagnostics d5;
  std::string small_ds = two_robots;
  small_ds.replace(small_ds.find("global g\n"), 9, "global g\n  saturation_distance 0.1\n");
  EXPECT_FALSE(parse(small_ds, d5));
  ASSERT_EQ(d5.error_count(), 1u) << render_text(d5);
  EXPECT_EQ(d5.begin()->code, "invalid-parameter");
  EXPECT_NE(d5.begin()->message.find("robots 'R1' and 'R2' (0.1)"), std::string::npos);

  // The sampling jitter must stay below T_s (samples in order), in both readers.
  s = *base;
  Diagnostics d6;
  EXPECT_FALSE(apply_overrides(s, std::vector<std::string>{"sampling_jitter=0.01"}, d6));
  ASSERT_EQ(d6.size(), 1u) << render_text(d6);
  EXPECT_EQ(d6.begin()->message,
            "with these overrides, sampling_jitter 0.01 is not below the sampling period 0.01");
  s = *base;
  Diagnostics d7;
  EXPECT_TRUE(apply_overrides(s, std::vector<std::string>{"sampling_jitter=0.005"}, d7));
  Diagnostics d8;
  EXPECT_FALSE(parse(two_robots + "simulation\n  sampling_jitter 0.02\n", d8));
  ASSERT_EQ(d8.error_count(), 1u) << render_text(d8);
  EXPECT_EQ(d8.begin()->code, "invalid-parameter");
  EXPECT_NE(d8.begin()->message.find("sampling jitter 0.02 is not below"), std::string::npos);
}

}  // namespace
}  // namespace ltlc::spec
