#include "frontend/spec_parse.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <span>
#include <type_traits>

#include "frontend/diagnostic_codes.h"
#include "frontend/formula_parse.h"
#include "frontend/spec_lexer.h"
#include "frontend/spec_params.h"
#include "frontend/spec_suggest.h"

namespace ltlc::spec {

// The declarations are read one at a time (see Note [line structure] in
// frontend/spec_lexer.h); semantic checks run afterwards on the whole Spec
// (frontend/spec_check.h).

namespace {

using detail::describe;
using detail::is_blank;
using detail::Lexer;
using detail::Tok;
using detail::Token;

struct LineError {};

// The names of block `b`'s parameters (frontend/spec_params.h), in table order.
std::vector<std::string> parameter_names(ParamBlock b) {
  std::vector<std::string> out;
  for (const ParamInfo* p : parameters_of(b)) out.emplace_back(p->name);
  return out;
}

const std::vector<std::string>& global_keywords() {
  static const std::vector<std::string> k = parameter_names(ParamBlock::Global);
  return k;
}

// `moves` and the law (A and B, or equations) are the structure of a
// controller, not parameters with defaults.
const std::vector<std::string>& controller_keywords() {
  static const std::vector<std::string> k = [] {
    std::vector<std::string> v{"moves"};
    for (std::string& p : parameter_names(ParamBlock::Controller)) v.push_back(std::move(p));
    v.insert(v.end(), {"A", "B"});
    return v;
  }();
  return k;
}

const std::vector<std::string>& simulation_keywords() {
  static const std::vector<std::string> k = parameter_names(ParamBlock::Simulation);
  return k;
}

std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string join_quoted(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) out += i + 1 == words.size() ? " or " : ", ";
    out += quote(words[i]);
  }
  return out;
}

class SpecParser {
 public:
  SpecParser(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
             const SpecParseOptions& opt)
      : file_(file), lex_(file->text()), diags_(diags), opt_(opt) {
    spec_.source = file;
    advance();
  }

  std::optional<Spec> run() {
    while (cur_.kind != Tok::End) {
      if (cur_.kind == Tok::DeclBreak) {
        advance();
        continue;
      }
      in_block_ = false;
      try {
        if (cur_.kind == Tok::LineBreak) {
          advance();
          fail(here(), diag::unexpected_indentation,
               "expected a declaration in column 1, found an indented line");
        }
        declaration();
      } catch (const LineError&) {
        recover(/*to_line=*/false);
      }
    }
    finish_missing_sections();
    const std::vector<ltl::ApOccurrence>* aps = formula_ok_ ? &aps_ : nullptr;
    Diagnostics semantic;
    check_spec(spec_, aps, semantic, opt_);
    // Declarations with syntax errors were dropped; do not report them again
    // as missing (see suppress()).
    // A dropped robot changes the size of the stacked state: matrix sizes
    // cannot be judged, the robot's own error is the one to report.
    for (const Diagnostic& d : semantic) {
      if (suppressed(d)) continue;
      if (!robot_names_with_errors_.empty() && d.code == diag::matrix_size.name()) continue;
      diags_.add(d);
    }
    if (diags_.has_errors()) return std::nullopt;
    return std::move(spec_);
  }

 private:
  // A declaration of `name` had a syntax error and was dropped: semantic
  // diagnostics `code` located at `name` would only repeat it.
  void suppress(const DiagnosticCode& code, const std::string& name) {
    suppressed_.emplace(code.name(), name);
  }

  bool suppressed(const Diagnostic& d) const {
    if (!d.range.valid() || d.range.end > file_->text().size() || d.range.begin > d.range.end) {
      return false;
    }
    std::string_view text =
        std::string_view(file_->text()).substr(d.range.begin, d.range.end - d.range.begin);
    return suppressed_.count({d.code, std::string(text)}) > 0;
  }

  // ---- tokens ----
  void advance() {
    if (cur_.kind != Tok::LineBreak && cur_.kind != Tok::DeclBreak && cur_.kind != Tok::End) {
      prev_end_ = cur_.end;
    }
    cur_ = lex_.next();
  }

  // In one-line declarations and inside expressions, indented continuation
  // lines are white space.
  void skip_line_breaks() {
    while (cur_.kind == Tok::LineBreak) advance();
  }

  bool at_line_end() const {
    return cur_.kind == Tok::End || cur_.kind == Tok::DeclBreak ||
           (in_block_ && cur_.kind == Tok::LineBreak);
  }

  SourceRange range(const Token& t) const { return {file_, t.begin, t.end}; }
  SourceRange range(std::size_t b, std::size_t e) const { return {file_, b, e}; }
  SourceRange here() const { return range(cur_); }

  std::string found() const {
    switch (cur_.kind) {
      case Tok::Ident:
        return "identifier " + quote(cur_.text);
      case Tok::Number:
        return "number " + quote(cur_.text);
      case Tok::String:
        return "string " + std::string(cur_.text);
      case Tok::Error:
        if (!cur_.text.empty() && cur_.text[0] == '"') return "an unterminated string";
        return "invalid character " + quote(cur_.text);
      default:
        return describe(cur_.kind);
    }
  }

  [[noreturn]] void fail(SourceRange r, const DiagnosticCode& code, std::string msg) {
    diags_.error(code, std::move(r), std::move(msg));
    throw LineError{};
  }

  [[noreturn]] void expected(const std::string& what) {
    const DiagnosticCode& code =
        cur_.kind == Tok::Error ? diag::bad_character : diag::unexpected_token;
    fail(here(), code, "expected " + what + ", found " + found());
  }

  void expect(Tok k, const std::string& what) {
    if (!in_block_) skip_line_breaks();
    if (cur_.kind != k) expected(what);
    advance();
  }

  bool is_word(std::string_view w) const { return cur_.kind == Tok::Ident && cur_.text == w; }

  // Skips the rest of the current line (or declaration), balancing brackets.
  void recover(bool to_line) {
    int depth = 0;
    while (cur_.kind != Tok::End && cur_.kind != Tok::DeclBreak) {
      if (to_line && depth <= 0 && cur_.kind == Tok::LineBreak) break;
      if (cur_.kind == Tok::LBracket || cur_.kind == Tok::LParen) ++depth;
      if (cur_.kind == Tok::RBracket || cur_.kind == Tok::RParen) --depth;
      advance();
    }
  }

  // ---- numbers ----
  struct Num {
    double value = 0;
    SourceRange range;
  };

  // An optionally signed number.  `nan`/`inf` and overflowing literals are
  // `non-finite-number`.
  Num number(const std::string& what) {
    if (!in_block_) skip_line_breaks();
    std::size_t b = cur_.begin;
    bool neg = false;
    if (cur_.kind == Tok::Minus || cur_.kind == Tok::Plus) {
      neg = cur_.kind == Tok::Minus;
      advance();
    }
    if (cur_.kind == Tok::Ident) {
      std::string w(cur_.text);
      std::transform(w.begin(), w.end(), w.begin(),
                     [](unsigned char c) { return std::tolower(c); });
      if (w == "nan" || w == "inf" || w == "infinity") {
        fail(range(b, cur_.end), diag::non_finite_number,
             "expected a finite number for " + what + ", found " + quote(cur_.text));
      }
    }
    if (cur_.kind != Tok::Number) expected("a number for " + what);
    std::string text(cur_.text);
    errno = 0;
    double v = std::strtod(text.c_str(), nullptr);
    SourceRange r = range(b, cur_.end);
    if (!std::isfinite(v)) {
      fail(r, diag::non_finite_number,
           "number " + quote(text) + " is too large (not a finite double) for " + what);
    }
    advance();
    return {neg ? -v : v, r};
  }

  Point point(const std::string& what, SourceRange& r) {
    if (!in_block_) skip_line_breaks();
    std::size_t b = cur_.begin;
    if (cur_.kind != Tok::LParen) expected("a point '(x, y)' for " + what);
    advance();
    Point p;
    p.x = number("the x coordinate of " + what).value;
    expect(Tok::Comma, "',' between the coordinates of " + what);
    p.y = number("the y coordinate of " + what).value;
    if (!in_block_) skip_line_breaks();
    if (cur_.kind != Tok::RParen) expected("')' to close the point");
    r = range(b, cur_.end);
    advance();
    return p;
  }

  struct Name {
    std::string text;
    SourceRange range;
  };

  Name name(const std::string& what) {
    if (!in_block_) skip_line_breaks();
    if (cur_.kind != Tok::Ident) expected(what);
    Name n{std::string(cur_.text), here()};
    advance();
    return n;
  }

  void end_of_declaration(const std::string& what) {
    skip_line_breaks();
    if (cur_.kind != Tok::DeclBreak && cur_.kind != Tok::End) {
      expected("end of line after " + what);
    }
  }

  // ---- declarations ----
  // Note [declaration table]: each declaration is a keyword and the member
  // function that reads it (the keyword is the current token).  A new
  // declaration is one row here, its reader, and its checks in
  // frontend/spec_check.cpp.
  struct DeclarationKind {
    std::string_view keyword;
    void (SpecParser::*read)();
  };
  static std::span<const DeclarationKind> declarations() {
    static const DeclarationKind k[] = {
        {"task", &SpecParser::task_decl},
        {"workspace", &SpecParser::workspace_decl},
        {"obstacle", &SpecParser::obstacle_decl},
        {"region", &SpecParser::region_decl},
        {"robot", &SpecParser::robot_decl},
        {"global", &SpecParser::global_decl},
        {"controller", &SpecParser::controller_decl},
        {"observation", &SpecParser::observation_decl},
        {"simulation", &SpecParser::simulation_decl},
        {"assume", &SpecParser::assume_decl},
        {"formula", &SpecParser::formula_decl},
    };
    return k;
  }
  static const std::vector<std::string>& top_keywords() {
    static const std::vector<std::string> k = [] {
      std::vector<std::string> v;
      for (const DeclarationKind& d : declarations()) v.emplace_back(d.keyword);
      return v;
    }();
    return k;
  }

  void declaration() {
    if (cur_.kind != Tok::Ident) expected("a declaration (" + join_quoted(top_keywords()) + ")");
    Token kw = cur_;
    std::string_view w = cur_.text;
    for (const DeclarationKind& d : declarations()) {
      if (w == d.keyword) return (this->*d.read)();
    }
    Diagnostic& d = diags_.error(
        diag::unknown_keyword, range(kw),
        "unknown declaration " + quote(w) + "; expected " + join_quoted(top_keywords()));
    if (auto m = closest_match(w, top_keywords()))
      d.notes.push_back({{}, "did you mean " + quote(*m) + "?"});
    advance();
    throw LineError{};
  }

  bool once(SourceRange& first, const Token& kw, const char* what) {
    if (first.valid()) {
      diags_
          .error(diag::duplicate_declaration, range(kw),
                 std::string("second '") + what + "' declaration")
          .notes.push_back({first, "first declared here"});
      return false;
    }
    first = range(kw);
    return true;
  }

  void task_decl() {
    Token kw = cur_;
    bool first = once(task_seen_, kw, "task");
    advance();
    skip_line_breaks();
    std::string n;
    SourceRange r = here();
    if (cur_.kind == Tok::Ident) {
      n = std::string(cur_.text);
    } else if (cur_.kind == Tok::String) {
      n = std::string(cur_.text.substr(1, cur_.text.size() - 2));
      if (n.empty()) fail(here(), diag::unexpected_token, "the task name must not be empty");
    } else {
      expected("a task name (an identifier or a \"quoted string\")");
    }
    advance();
    end_of_declaration("the task name");
    if (first) {
      spec_.name = n;
      spec_.name_range = r;
    }
  }

  void workspace_decl() {
    Token kw = cur_;
    bool first = once(workspace_seen_, kw, "workspace");
    advance();
    skip_line_breaks();
    if (is_word("rectangle")) return workspace_rectangle(kw, first);
    if (is_word("disk")) advance();
    Workspace ws;
    ws.range = range(kw);
    const DiskAttributes d =
        disk_attributes("workspace", "the workspace centre", "the workspace radius");
    end_of_declaration("the workspace");
    if (!d.radius_at.valid()) {
      missing_attribute(kw, "workspace", "radius", "radius 1.5");
    }
    // default: centred at the origin
    ws.center = d.center_at.valid() ? d.center : Point{0, 0};
    ws.radius = d.radius;
    if (d.center_at.valid()) ws.value_ranges.set("center", d.center_range);
    if (d.radius_at.valid()) ws.value_ranges.set("radius", d.radius_range);
    if (first) spec_.workspace = ws;
  }

  // The attributes of a disk, `center (x, y) radius r` in either order, each once (the
  // workspace, obstacles and regions); `decl` names the declaration in messages.
  struct DiskAttributes {
    Point center;
    double radius = 0;
    SourceRange center_at, radius_at;        ///< the attribute words (invalid: not given)
    SourceRange center_range, radius_range;  ///< their values
  };
  DiskAttributes disk_attributes(const char* decl, const std::string& center_what,
                                 const std::string& radius_what) {
    DiskAttributes d;
    static const std::vector<std::string> attrs = {"center", "radius"};
    for (skip_line_breaks(); cur_.kind == Tok::Ident; skip_line_breaks()) {
      Token a = cur_;
      if (a.text == "center" || a.text == "centre") {
        duplicate_attribute(d.center_at, a);
        advance();
        d.center = point(center_what, d.center_range);
      } else if (a.text == "radius") {
        duplicate_attribute(d.radius_at, a);
        advance();
        Num n = number(radius_what);
        d.radius = n.value;
        d.radius_range = n.range;
      } else {
        unknown_attribute(a, decl, attrs);
      }
    }
    return d;
  }

  // Copies a disk's attributes into an obstacle or a region; false (with an error for each
  // missing attribute) when the centre or the radius was not given, since neither has a
  // meaningful default for them.
  template <typename Disk>
  bool take_disk(const Token& kw, const char* decl, const DiskAttributes& d,
                 const char* radius_example, Disk& out) {
    out.center = d.center;
    out.center_range = d.center_range;
    out.radius = d.radius;
    out.radius_range = d.radius_range;
    bool ok = true;
    if (!d.center_at.valid()) ok = false, missing_attribute(kw, decl, "center", "center (0, 0)");
    if (!d.radius_at.valid()) ok = false, missing_attribute(kw, decl, "radius", radius_example);
    return ok;
  }

  // `workspace rectangle (x0, y0) (x1, y1)`: the lower-left and the upper-right corner
  // (docs/spec-language.md, "Workspace"); their order is checked in spec_check.cpp.
  void workspace_rectangle(const Token& kw, bool first) {
    advance();
    Workspace ws;
    ws.shape = WorkspaceShape::Rectangle;
    ws.range = range(kw);
    SourceRange lr, ur;
    ws.lower = point("the lower-left corner (x0, y0) of the workspace", lr);
    ws.upper = point("the upper-right corner (x1, y1) of the workspace", ur);
    ws.value_ranges.set("lower", lr);
    ws.value_ranges.set("upper", ur);
    end_of_declaration("the workspace rectangle");
    if (first) spec_.workspace = ws;
  }

  // `obstacle NAME disk center (x, y) radius r` (docs/spec-language.md, "Obstacles").
  void obstacle_decl() {
    Token kw = cur_;
    advance();
    Name n = name("an obstacle name");
    Obstacle o;
    o.name = n.text;
    o.range = n.range;
    skip_line_breaks();
    if (!is_word("disk")) expected("the obstacle's shape 'disk'");
    advance();
    const DiskAttributes d = disk_attributes("obstacle", "the centre of obstacle " + quote(o.name),
                                             "the radius of obstacle " + quote(o.name));
    end_of_declaration("the obstacle");
    if (take_disk(kw, "obstacle", d, "radius 0.2", o)) spec_.obstacles.push_back(std::move(o));
  }

  // `region NAME disk center (x, y) radius r` or `region NAME polygon (x1, y1) (x2, y2) ...`
  // (docs/spec-language.md, "Regions"); the shape's validity is checked in spec_check.cpp.
  void region_decl() {
    Token kw = cur_;
    advance();
    Name n = name("a region name");
    Region g;
    g.name = n.text;
    g.range = n.range;
    skip_line_breaks();
    if (is_word("disk")) {
      g.shape_range = here();
      advance();
      const DiskAttributes d = disk_attributes("region", "the centre of region " + quote(g.name),
                                               "the radius of region " + quote(g.name));
      end_of_declaration("the region");
      if (take_disk(kw, "region", d, "radius 0.3", g)) spec_.regions.push_back(std::move(g));
      return;
    }
    if (!is_word("polygon")) expected("the region's shape 'disk' or 'polygon'");
    g.shape = RegionShape::Polygon;
    g.shape_range = here();
    advance();
    for (skip_line_breaks(); cur_.kind == Tok::LParen; skip_line_breaks()) {
      SourceRange r;
      g.vertices.push_back(point(
          "vertex " + std::to_string(g.vertices.size() + 1) + " of region " + quote(g.name), r));
      g.vertex_ranges.push_back(r);
    }
    end_of_declaration("the region's vertices");
    spec_.regions.push_back(std::move(g));
  }

  void duplicate_attribute(SourceRange& first, const Token& a) {
    if (first.valid()) {
      diags_.error(diag::duplicate_property, range(a), quote(a.text) + " given twice")
          .notes.push_back({first, "first given here"});
      throw LineError{};
    }
    first = range(a);
  }

  [[noreturn]] void unknown_attribute(const Token& a, const char* decl,
                                      const std::vector<std::string>& attrs) {
    Diagnostic& d = diags_.error(
        diag::unknown_keyword, range(a),
        "unknown property " + quote(a.text) + " of " + decl + "; expected " + join_quoted(attrs));
    if (auto m = closest_match(a.text, attrs))
      d.notes.push_back({{}, "did you mean " + quote(*m) + "?"});
    if (std::find(top_keywords().begin(), top_keywords().end(), a.text) != top_keywords().end()) {
      d.notes.push_back({{}, "a declaration starts in column 1; remove the indentation"});
    }
    throw LineError{};
  }

  void missing_attribute(const Token& kw, const char* decl, const char* attr, const char* example) {
    diags_
        .error(diag::missing_property, range(kw),
               std::string(decl) + " declaration has no '" + attr + "'")
        .notes.push_back({{}, std::string("add it, e.g. '") + example + "'"});
  }

  void robot_decl() {
    Token kw = cur_;
    advance();
    Name n = name("a robot name");
    try {
      robot_body(kw, n);
    } catch (const LineError&) {
      suppress(diag::undeclared_robot, n.text);
      robot_names_with_errors_.push_back(n.text);
      throw;
    }
  }

  // `heading θ0` (radians), `offset ℓ`, `max_speed v`, `max_turn_rate ω` of a unicycle
  // (docs/spec-language.md, "Robots"); the checker judges the values.
  void robot_unicycle_attribute(Robot& r, const Token& a) {
    UnicycleParams& u = r.unicycle;
    const std::string what = " of robot " + quote(r.name);
    auto take = [&](auto& value, SourceRange& at, const char* desc) {
      duplicate_attribute(at, a);
      advance();
      Num v = number(desc + what);
      value = v.value;
      at = v.range;
    };
    if (a.text == "heading") {
      take(u.heading, u.heading_range, "the heading (radians)");
    } else if (a.text == "offset") {
      take(u.offset, u.offset_range, "the off-axis offset");
    } else if (a.text == "max_speed") {
      take(u.max_speed, u.max_speed_range, "the speed limit");
    } else {
      take(u.max_turn_rate, u.max_turn_rate_range, "the turn-rate limit");
    }
  }

  void robot_body(const Token& kw, const Name& n) {
    Robot r;
    r.name = n.text;
    r.range = n.range;
    SourceRange radius_at, start_at, goal_at;
    static const std::vector<std::string> attrs = {
        "radius", "start", "goal", "dynamics", "heading", "offset", "max_speed", "max_turn_rate"};
    SourceRange dynamics_at;
    std::vector<Token> unicycle_only;  // unicycle attributes, to reject on a holonomic robot
    for (skip_line_breaks(); cur_.kind == Tok::Ident; skip_line_breaks()) {
      Token a = cur_;
      if (a.text == "dynamics") {
        duplicate_attribute(dynamics_at, a);
        advance();
        skip_line_breaks();
        if (is_word("unicycle")) {
          r.dynamics = Dynamics::Unicycle;
        } else if (!is_word("holonomic")) {
          expected("the dynamics of robot " + quote(r.name) + " ('holonomic' or 'unicycle')");
        }
        r.dynamics_range = range(cur_);
        advance();
      } else if (a.text == "heading" || a.text == "offset" || a.text == "max_speed" ||
                 a.text == "max_turn_rate") {
        robot_unicycle_attribute(r, a);
        unicycle_only.push_back(a);
      } else if (a.text == "radius") {
        duplicate_attribute(radius_at, a);
        advance();
        Num v = number("the radius of robot " + quote(r.name));
        r.radius = v.value;
        r.radius_range = v.range;
      } else if (a.text == "start") {
        duplicate_attribute(start_at, a);
        advance();
        r.start = point("the start of robot " + quote(r.name), r.start_range);
      } else if (a.text == "goal") {
        duplicate_attribute(goal_at, a);
        advance();
        r.goal = point("the goal of robot " + quote(r.name), r.goal_range);
      } else {
        unknown_attribute(a, "robot", attrs);
      }
    }
    end_of_declaration("the robot");
    bool ok = true;
    if (!r.is_unicycle() && !unicycle_only.empty()) {
      ok = false;
      diags_
          .error(diag::unicycle_attribute, range(unicycle_only.front()),
                 quote(unicycle_only.front().text) + " is a property of a unicycle robot; robot " +
                     quote(r.name) + " is holonomic")
          .notes.push_back({{}, "add 'dynamics unicycle'"});
    }
    // ℓ = r/2 unless written (docs/spec-language.md, "Robots").
    if (r.is_unicycle() && !r.unicycle.offset_range.valid()) r.unicycle.offset = 0.5 * r.radius;
    if (!radius_at.valid()) ok = false, missing_attribute(kw, "robot", "radius", "radius 0.05");
    if (!start_at.valid()) ok = false, missing_attribute(kw, "robot", "start", "start (-1.1, 0.1)");
    if (!goal_at.valid()) ok = false, missing_attribute(kw, "robot", "goal", "goal (0.9, 0.1)");
    if (spec_.robots.size() >= opt_.max_robots) {
      if (!too_many_robots_reported_) {
        diags_.error(diag::too_many_robots, n.range,
                     "more than " + std::to_string(opt_.max_robots) + " robots");
        too_many_robots_reported_ = true;
      }
      return;
    }
    if (ok) {
      spec_.robots.push_back(std::move(r));
    } else {
      suppress(diag::undeclared_robot, n.text);
      robot_names_with_errors_.push_back(n.text);
    }
  }

  void add_predicate(const Name& n, Role role) {
    spec_.predicates.push_back({n.text, role, n.range});
  }

  // Reads the block of indented property lines after a block declaration's
  // header.  `prop` handles one line whose first token is `cur_`.
  template <class Fn>
  void block(Fn prop) {
    skip_to_block_start();
    in_block_ = true;
    while (cur_.kind == Tok::LineBreak) {
      advance();
      try {
        prop();
        if (cur_.kind != Tok::LineBreak && cur_.kind != Tok::DeclBreak && cur_.kind != Tok::End) {
          expected("end of line");
        }
      } catch (const LineError&) {
        recover(/*to_line=*/true);
      }
    }
    in_block_ = false;
  }

  // After a block header: the header must end at the line end.
  void skip_to_block_start() {
    if (cur_.kind != Tok::LineBreak && cur_.kind != Tok::DeclBreak && cur_.kind != Tok::End) {
      try {
        expected("end of line (the properties follow on indented lines)");
      } catch (const LineError&) {
        // Skip the rest of the header line only; the block still follows.
        while (cur_.kind != Tok::LineBreak && cur_.kind != Tok::DeclBreak &&
               cur_.kind != Tok::End) {
          advance();
        }
      }
    }
  }

  Token property_key(const std::vector<std::string>& keys, const char* decl) {
    if (cur_.kind != Tok::Ident) expected(std::string("a property of ") + decl);
    Token k = cur_;
    if (std::find(keys.begin(), keys.end(), k.text) == keys.end()) unknown_attribute(k, decl, keys);
    advance();
    if (cur_.kind == Tok::Equals) advance();
    return k;
  }

  struct SeenProps {
    std::vector<std::pair<std::string, SourceRange>> seen;
    void mark(SpecParser& p, const Token& k) {
      for (auto& [name, r] : seen) {
        if (name == k.text) {
          p.diags_.error(diag::duplicate_property, p.range(k), quote(k.text) + " given twice")
              .notes.push_back({r, "first given here"});
          throw LineError{};
        }
      }
      seen.emplace_back(std::string(k.text), p.range(k));
    }
  };

  // The value of parameter `p` (its name was just read), stored in `owner`
  // with its source range.
  template <class Owner>
  void parameter_value(const ParamInfo& p, Owner& owner, const std::string& what) {
    if constexpr (std::is_same_v<Owner, GlobalController>) {
      if (p.domain == ParamDomain::Navigation) {
        const std::vector<std::string> kinds = parameter_choices(p);
        Name v = name("a " + std::string(p.meaning) + " (" + join_quoted(kinds) + ")");
        auto nk = navigation_kind_from_string(v.text);
        if (!nk) {
          Diagnostic& d = diags_.error(diag::unknown_keyword, v.range,
                                       "unknown " + std::string(p.meaning) + " " + quote(v.text) +
                                           "; expected " + join_quoted(kinds));
          if (auto m = closest_match(v.text, kinds)) {
            d.notes.push_back({{}, "did you mean " + quote(*m) + "?"});
          }
          throw LineError{};
        }
        owner.*p.kind = *nk;
        owner.kind_given = true;
        owner.value_ranges.set(p.name, v.range);
        return;
      }
    }
    Num v = number(what);
    owner.value_ranges.set(p.name, v.range);
    number_of(p, owner) = v.value;
  }

  void global_decl() {
    advance();
    skip_line_breaks();
    Name n = name("the global predicate's name");
    add_predicate(n, Role::Global);
    bool first = !global_seen_.valid();
    if (first) global_seen_ = n.range;
    GlobalController g;
    g.predicate = n.text;
    g.range = n.range;
    SeenProps seen;
    block([&] {
      Token k = property_key(global_keywords(), "the global controller");
      seen.mark(*this, k);
      parameter_value(*find_parameter(ParamBlock::Global, k.text), g,
                      quote(k.text) + " of the global controller");
    });
    if (first) spec_.global = g;
  }

  void simulation_decl() {
    Token kw = cur_;
    bool first = once(sim_seen_, kw, "simulation");
    advance();
    SimulationSettings s;
    s.range = range(kw);
    SeenProps seen;
    block([&] {
      Token k = property_key(simulation_keywords(), "simulation");
      seen.mark(*this, k);
      parameter_value(*find_parameter(ParamBlock::Simulation, k.text), s,
                      quote(k.text) + " of the simulation");
    });
    if (first) spec_.sim = s;
  }

  // A matrix `[ r11 r12 ...; r21 ... ]`; rows are separated by ';' or line ends.
  std::vector<std::vector<double>> matrix(const std::string& what, SourceRange& r,
                                          std::vector<SourceRange>& row_ranges) {
    if (cur_.kind != Tok::LBracket) expected("'[' to start " + what);
    std::size_t b = cur_.begin;
    Token open = cur_;
    advance();
    std::vector<std::vector<double>> rows(1);
    row_ranges.assign(1, SourceRange{});
    for (;;) {
      if (cur_.kind == Tok::RBracket) break;
      if (cur_.kind == Tok::Semicolon || cur_.kind == Tok::LineBreak) {
        if (!rows.back().empty()) {
          rows.emplace_back();
          row_ranges.emplace_back();
        }
        advance();
        continue;
      }
      if (cur_.kind == Tok::Comma) {
        advance();
        continue;
      }
      if (cur_.kind == Tok::DeclBreak || cur_.kind == Tok::End) {
        diags_
            .error(diag::unexpected_token, here(),
                   "expected ']' to close " + what + ", found " + found())
            .notes.push_back({range(open), "'[' opened here"});
        throw LineError{};
      }
      if (cur_.kind != Tok::Number && cur_.kind != Tok::Minus && cur_.kind != Tok::Plus &&
          !(cur_.kind == Tok::Ident && is_non_finite_word())) {
        diags_
            .error(cur_.kind == Tok::Error ? diag::bad_character : diag::unexpected_token, here(),
                   "expected a number or ']' in " + what + ", found " + found())
            .notes.push_back({range(open), "'[' opened here"});
        throw LineError{};
      }
      Num v = number("an entry of " + what);
      rows.back().push_back(v.value);
      SourceRange& rr = row_ranges.back();
      rr = rr.valid() ? range(rr.begin, v.range.end) : v.range;
    }
    r = range(b, cur_.end);
    advance();
    if (rows.back().empty()) {
      rows.pop_back();
      row_ranges.pop_back();
    }
    return rows;
  }

  void controller_decl() {
    advance();
    skip_line_breaks();
    Name n = name("the controller predicate's name");
    add_predicate(n, Role::Controller);
    ControllerLaw law;
    law.predicate = n.text;
    law.range = n.range;
    SeenProps seen;
    bool has_matrix = false;
    SourceRange first_equation;
    bool law_line = false, law_failed = false;
    block([&] {
      law_line = false;
      try {
        controller_line(law, seen, has_matrix, first_equation, law_line);
      } catch (const LineError&) {
        if (law_line) law_failed = true;
        throw;
      }
    });
    if (law_failed) {
      // The law itself had syntax errors: drop it, and do not report it as missing.
      suppress(diag::missing_law, law.predicate);
      return;
    }
    spec_.controllers.push_back(std::move(law));
  }

  void controller_line(ControllerLaw& law, SeenProps& seen, bool& has_matrix,
                       SourceRange& first_equation, bool& law_line) {
    {
      // An equation line starts with a coordinate, a number or a sign.
      bool equation_line = cur_.kind == Tok::Number || cur_.kind == Tok::Minus ||
                           cur_.kind == Tok::Plus ||
                           ((is_word("x") || is_word("y")) && peek_is_lparen());
      if (equation_line) {
        law_line = true;
        Equation e = equation();
        if (has_matrix) {
          fail(e.range, diag::mixed_law_forms,
               "controller " + quote(law.predicate) +
                   " mixes equations with matrices; give either A and B or equations");
        }
        if (!first_equation.valid()) first_equation = e.range;
        law.equations.push_back(std::move(e));
        law.form = LawForm::Equations;
        return;
      }
      Token k = property_key(controller_keywords(), "a controller");
      seen.mark(*this, k);
      std::string what = quote(k.text) + " of controller " + quote(law.predicate);
      if (k.text == "moves") {
        while (cur_.kind == Tok::Ident || cur_.kind == Tok::Comma) {
          if (cur_.kind == Tok::Ident) law.moves.push_back({std::string(cur_.text), 0, here()});
          advance();
        }
        if (law.moves.empty()) expected("the names of the robots the controller moves");
        law.value_ranges.set("moves", range(k.begin, prev_end_));
      } else if (const ParamInfo* p = find_parameter(ParamBlock::Controller, k.text)) {
        parameter_value(*p, law, what);
      } else if (k.text == "A" || k.text == "B") {
        if (first_equation.valid()) {
          diags_
              .error(diag::mixed_law_forms, range(k),
                     "controller " + quote(law.predicate) +
                         " mixes matrices with equations; give either A and B or equations")
              .notes.push_back({first_equation, "first equation here"});
          throw LineError{};
        }
        SourceRange mr;
        std::vector<SourceRange> row_ranges;
        law_line = true;
        auto rows = matrix("matrix " + what, mr, row_ranges);
        has_matrix = true;
        law.form = LawForm::Matrix;
        if (k.text == "A") {
          std::size_t cols = rows.empty() ? 0 : rows[0].size();
          for (std::size_t i = 0; i < rows.size(); ++i) {
            if (rows[i].size() != cols) {
              fail(row_ranges[i], diag::matrix_size,
                   "row " + std::to_string(i + 1) + " of A has " + std::to_string(rows[i].size()) +
                       " entries, row 1 has " + std::to_string(cols));
            }
          }
          law.matrix_rows = rows.size();
          law.matrix_cols = cols;
          law.a.clear();
          for (auto& row : rows) law.a.insert(law.a.end(), row.begin(), row.end());
          law.a_range = mr;
          law.a_row_ranges = row_ranges;
        } else {
          // B is a row or a column vector.
          law.b.clear();
          bool column = std::all_of(rows.begin(), rows.end(),
                                    [](const std::vector<double>& row) { return row.size() == 1; });
          if (rows.size() > 1 && !column) {
            fail(mr, diag::matrix_size, "B must be a vector (one row, or one entry per row)");
          }
          for (auto& row : rows) law.b.insert(law.b.end(), row.begin(), row.end());
          law.b_range = mr;
        }
      }
    }
  }

  bool peek_is_lparen() {
    // One token of lookahead without consuming: re-lex from the current end.
    Lexer copy = lex_;
    Token t = copy.next();
    return t.kind == Tok::LParen;
  }

  // `x(R)` / `y(R)` at cur_.
  CoordinateRef coordinate() {
    CoordinateRef c;
    c.axis = cur_.text == "x" ? Axis::X : Axis::Y;
    std::size_t b = cur_.begin;
    advance();
    expect(Tok::LParen, "'(' after the coordinate name");
    Name r = name("a robot name");
    if (!in_block_) skip_line_breaks();
    if (cur_.kind != Tok::RParen) expected("')' after the robot name");
    c.robot = {r.text, 0, r.range};
    coordinate_end_ = cur_.end;
    coordinate_begin_ = b;
    advance();
    return c;
  }

  // What a term reader of linear() found: nothing it knows, a term for `terms`, or a term
  // it stored elsewhere itself (a region centre of an equation).
  enum class Read : std::uint8_t { None, Term, Stored };

  // A linear expression over coordinates: ±[number[*]] coord | ±number ...
  template <class Term, class VarFn>
  void linear(std::vector<Term>& terms, double& constant, double sign, VarFn var,
              const std::string& what) {
    bool first = true;
    for (;;) {
      if (!in_block_) skip_line_breaks();
      double s = sign;
      if (cur_.kind == Tok::Plus || cur_.kind == Tok::Minus) {
        if (cur_.kind == Tok::Minus) s = -s;
        advance();
        if (!in_block_) skip_line_breaks();
      } else if (!first) {
        return;
      }
      first = false;
      double coeff = 1;
      bool have_number = false;
      if (cur_.kind == Tok::Number || (cur_.kind == Tok::Ident && is_non_finite_word())) {
        coeff = number("a coefficient").value;
        have_number = true;
        if (!in_block_) skip_line_breaks();
        if (cur_.kind == Tok::Star) {
          advance();
          if (!in_block_) skip_line_breaks();
          if (cur_.kind != Tok::Ident) expected("a coordinate after '*'");
        }
      }
      if (cur_.kind == Tok::Ident) {
        Term t;
        t.coefficient = s * coeff;
        const Read got = var(t);
        if (got == Read::None) expected(what);
        if (got == Read::Term) terms.push_back(std::move(t));
      } else if (have_number) {
        constant += s * coeff;
      } else {
        expected(what);
      }
    }
  }

  bool is_non_finite_word() const {
    std::string w(cur_.text);
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
    return w == "nan" || w == "inf" || w == "infinity";
  }

  Equation equation() {
    Equation e;
    std::size_t b = cur_.begin;
    auto var = [&](Equation::Term& t) {
      if ((is_word("centre_x") || is_word("centre_y") || is_word("center_x") ||
           is_word("center_y")) &&
          peek_is_lparen()) {
        Equation::Centre c;
        c.coefficient = t.coefficient;
        c.axis = cur_.text.back() == 'x' ? Axis::X : Axis::Y;
        std::size_t cb = cur_.begin;
        advance();
        advance();  // '('
        c.region = name("a region name").text;
        skip_line_breaks();
        if (cur_.kind != Tok::RParen) expected("')' to close the region centre");
        c.range = range(cb, cur_.end);
        advance();
        e.centres.push_back(std::move(c));
        return Read::Stored;
      }
      if (!(is_word("x") || is_word("y"))) return Read::None;
      t.coordinate = coordinate();
      return Read::Term;
    };
    const std::string what =
        "a coordinate 'x(R)' or 'y(R)', a region centre 'centre_x(NAME)' or 'centre_y(NAME)' or a "
        "number";
    linear(e.terms, e.constant, 1.0, var, what);
    if (e.terms.empty()) {
      fail(range(b, cur_.begin), diag::equation_without_coordinate,
           "the left-hand side of an equation must start with the coordinate it drives");
    }
    if (cur_.kind != Tok::Equals) expected("'=' in the equation");
    advance();
    linear(e.terms, e.constant, -1.0, var, what);
    e.driven = 0;
    e.range = range(b, std::max(prev_end_, b + 1));
    return e;
  }

  // ---- observers ----
  struct Depth {
    SpecParser& p;
    explicit Depth(SpecParser& parser, const Token& at) : p(parser) {
      if (++p.depth_ > p.opt_.max_depth) {
        --p.depth_;
        p.fail(p.range(at), diag::nesting_too_deep,
               "observer expression nested deeper than " + std::to_string(p.opt_.max_depth) +
                   " levels");
      }
    }
    ~Depth() { --p.depth_; }
  };

  void observation_decl() {
    advance();
    skip_line_breaks();
    Name n = name("the observation predicate's name");
    add_predicate(n, Role::Observation);
    skip_line_breaks();
    if (cur_.kind == Tok::DeclBreak || cur_.kind == Tok::End) return;  // no observer: check_spec
    expect(Tok::Colon, "':' and the observer (e.g. 'x(R1) - x(R4) >= 0.3')");
    Observer o;
    o.predicate = n.text;
    o.range = n.range;
    depth_ = 0;
    try {
      o.expr = observer_or();
      end_of_declaration("the observer");
    } catch (const LineError&) {
      suppress(diag::missing_observer, n.text);
      throw;
    }
    spec_.observers.push_back(std::move(o));
  }

  ObserverExpr observer_or() {
    Depth d(*this, cur_);
    std::size_t b = cur_.begin;
    ObserverExpr first = observer_and();
    skip_line_breaks();
    if (cur_.kind != Tok::Pipe) return first;
    ObserverExpr e;
    e.kind = ObserverExpr::Kind::Or;
    e.children.push_back(std::move(first));
    while (cur_.kind == Tok::Pipe) {
      advance();
      e.children.push_back(observer_and());
      skip_line_breaks();
    }
    e.range = range(b, e.children.back().range.end);
    return e;
  }

  ObserverExpr observer_and() {
    std::size_t b = cur_.begin;
    ObserverExpr first = observer_unary();
    skip_line_breaks();
    if (cur_.kind != Tok::Amp) return first;
    ObserverExpr e;
    e.kind = ObserverExpr::Kind::And;
    e.children.push_back(std::move(first));
    while (cur_.kind == Tok::Amp) {
      advance();
      e.children.push_back(observer_unary());
      skip_line_breaks();
    }
    e.range = range(b, e.children.back().range.end);
    return e;
  }

  ObserverExpr observer_unary() {
    skip_line_breaks();
    Token t = cur_;
    if (t.kind == Tok::Bang) {
      Depth d(*this, t);
      advance();
      ObserverExpr e;
      e.kind = ObserverExpr::Kind::Not;
      e.children.push_back(observer_unary());
      e.range = range(t.begin, e.children.back().range.end);
      return e;
    }
    if (t.kind == Tok::LParen) {
      Depth d(*this, t);
      advance();
      ObserverExpr e = observer_or();
      skip_line_breaks();
      if (cur_.kind != Tok::RParen) {
        diags_
            .error(cur_.kind == Tok::Error ? diag::bad_character : diag::unexpected_token, here(),
                   "expected ')' to close the '(', found " + found())
            .notes.push_back({range(t), "'(' opened here"});
        throw LineError{};
      }
      e.range = range(t.begin, cur_.end);
      advance();
      return e;
    }
    ObserverExpr e;
    e.kind = ObserverExpr::Kind::Constraint;
    e.constraint = is_word("in") && peek_is_lparen() ? membership() : constraint();
    e.range = e.constraint.range;
    return e;
  }

  // `in(R, NAME)`: robot R's centre is in region NAME, i.e. dist(R, NAME) <= 0 (regions
  // are closed; docs/spec-language.md, "Regions").
  Constraint membership() {
    Constraint c;
    std::size_t b = cur_.begin;
    advance();
    advance();  // '('
    Name r = name("a robot name");
    expect(Tok::Comma, "',' between the robot and the region of in(R, NAME)");
    Name g = name("a region name");
    skip_line_breaks();
    if (cur_.kind != Tok::RParen) expected("')' to close in(...)");
    Constraint::Term t;
    t.coefficient = 1;
    t.variable.kind = Variable::Kind::RegionDistance;
    t.variable.coordinate.robot = {r.text, 0, r.range};
    t.variable.other = {g.text, 0, g.range};
    t.variable.range = range(b, cur_.end);
    advance();
    c.terms.push_back(std::move(t));
    c.op = Comparison::LessEqual;
    c.membership = true;
    c.range = range(b, prev_end_);
    return c;
  }

  Constraint constraint() {
    Constraint c;
    std::size_t b = cur_.begin;
    const std::string what =
        "an observer quantity (x(R), y(R), dist(R, S), dist(R, (x, y)), timer(c)) or a number";
    auto var = [&](Constraint::Term& t) { return variable(t.variable) ? Read::Term : Read::None; };
    linear(c.terms, c.constant, 1.0, var, what);
    skip_line_breaks();
    switch (cur_.kind) {
      case Tok::Less:
        c.op = Comparison::Less;
        break;
      case Tok::LessEqual:
        c.op = Comparison::LessEqual;
        break;
      case Tok::Greater:
        c.op = Comparison::Greater;
        break;
      case Tok::GreaterEqual:
        c.op = Comparison::GreaterEqual;
        break;
      case Tok::Equals:
        fail(here(), diag::unexpected_token,
             "equality is not an observer comparison (it almost never holds for real numbers); "
             "use '<', '<=', '>' or '>='");
      default:
        expected("a comparison ('<', '<=', '>' or '>=')");
    }
    advance();
    linear(c.terms, c.constant, -1.0, var, what);
    std::size_t e = prev_end_;
    c.range = range(b, std::max(e, b + 1));
    if (c.terms.empty()) {
      fail(c.range, diag::constant_observer,
           "this comparison has no observer quantity (x(R), y(R), dist, timer); it is constant");
    }
    return c;
  }

  bool variable(Variable& v) {
    if (cur_.kind != Tok::Ident) return false;
    std::size_t b = cur_.begin;
    if ((is_word("x") || is_word("y")) && peek_is_lparen()) {
      v.kind = Variable::Kind::Coordinate;
      v.coordinate = coordinate();
      v.range = range(coordinate_begin_, coordinate_end_);
      return true;
    }
    if (is_word("dist") && peek_is_lparen()) {
      advance();
      advance();  // '('
      Name r = name("a robot name");
      v.coordinate.robot = {r.text, 0, r.range};
      expect(Tok::Comma, "',' between the arguments of dist");
      skip_line_breaks();
      if (cur_.kind == Tok::LParen) {
        v.kind = Variable::Kind::PointDistance;
        SourceRange pr;
        v.point = point("the point of dist", pr);
      } else {
        Name o = name("a robot name or a point '(x, y)'");
        v.kind = Variable::Kind::RobotDistance;
        v.other = {o.text, 0, o.range};
      }
      skip_line_breaks();
      if (cur_.kind != Tok::RParen) expected("')' to close dist(...)");
      v.range = range(b, cur_.end);
      advance();
      return true;
    }
    if (is_word("timer") && peek_is_lparen()) {
      advance();
      advance();
      Name c = name("a controller predicate's name");
      skip_line_breaks();
      if (cur_.kind != Tok::RParen) expected("')' to close timer(...)");
      v.kind = Variable::Kind::Timer;
      v.controller = c.text;
      v.range = c.range;
      advance();
      return true;
    }
    static const std::vector<std::string> fns = {"x", "y", "dist", "timer"};
    Diagnostic& d = diags_.error(diag::unknown_keyword, here(),
                                 "unknown observer quantity " + quote(cur_.text) +
                                     "; expected x(R), y(R), dist(R, S), dist(R, (x, y)), "
                                     "dist(R, region), timer(c) or in(R, region)");
    if (auto m = closest_match(cur_.text, fns))
      d.notes.push_back({{}, "did you mean " + quote(*m) + "?"});
    throw LineError{};
  }

  // ---- formula, assume ----
  // A formula is the rest of its declaration (with its indented continuation
  // lines), parsed by ltl::parse_formula over that byte range so that formula
  // diagnostics point into the spec.  Comments inside are blanked in a shadow
  // copy of the text of the same length (so offsets are unchanged).
  struct FormulaText {
    std::size_t begin = 0, end = 0;         ///< the formula's bytes, blanks trimmed
    std::shared_ptr<const SourceFile> src;  ///< the spec, or its shadow copy
  };

  // Reads the formula text after keyword `kw` and continues lexing after it.
  FormulaText formula_text(const Token& kw) {
    const std::string& s = file_->text();
    std::size_t p = kw.end;
    std::size_t content_end = p;
    std::string shadow;
    bool in_quote = false;
    while (p < s.size()) {
      char c = s[p];
      if (c == '\n') {
        in_quote = false;
        // Continue if the next non-blank, non-comment line is indented.
        std::size_t q = p + 1;
        bool cont = false;
        for (;;) {
          std::size_t r = q;
          while (r < s.size() && is_blank(s[r])) ++r;
          if (r >= s.size()) break;
          if (s[r] == '\n' || s[r] == '#') {
            while (r < s.size() && s[r] != '\n') ++r;
            if (r >= s.size()) break;
            q = r + 1;
            continue;
          }
          cont = r > q;
          break;
        }
        if (!cont) break;
        ++p;
        continue;
      }
      if (c == '"') in_quote = !in_quote;
      if (c == '#' && !in_quote) {
        if (shadow.empty()) shadow = s;
        while (p < s.size() && s[p] != '\n') shadow[p++] = ' ';
        continue;
      }
      if (!is_blank(c)) content_end = p + 1;
      ++p;
    }
    // Continue lexing at the line end that closes the formula.
    std::size_t stop = p;
    lex_.seek(stop, stop == 0);
    advance();
    FormulaText t;
    t.begin = kw.end;
    while (t.begin < content_end && is_blank(s[t.begin])) ++t.begin;
    t.end = std::max(t.begin, content_end);
    t.src = file_;
    if (!shadow.empty())
      t.src = std::make_shared<const SourceFile>(file_->name(), std::move(shadow));
    return t;
  }

  // Parses a formula text; its diagnostics and occurrences point into the spec.
  ltl::ParsedFormula parse_formula_text(const FormulaText& t) {
    Diagnostics fd;
    ltl::ParseOptions po;
    po.max_depth = opt_.max_formula_depth;
    ltl::ParsedFormula pf = ltl::parse_formula(t.src, t.begin, t.end, fd, po);
    for (Diagnostic d : fd) {
      if (d.range.valid()) d.range.file = file_;
      for (Note& n : d.notes) {
        if (n.range.valid()) n.range.file = file_;
      }
      diags_.add(std::move(d));
    }
    for (ltl::ApOccurrence& a : pf.aps) a.range.file = file_;
    return pf;
  }

  void formula_decl() {
    Token kw = cur_;
    bool first = once(formula_seen_, kw, "formula");
    FormulaText t = formula_text(kw);
    if (!first) return;
    spec_.formula_range = range(t.begin, t.end);
    if (t.begin >= t.end) {
      diags_.error(diag::empty_formula, range(kw), "expected a formula after 'formula'");
      return;
    }
    spec_.formula_text = file_->text().substr(t.begin, t.end - t.begin);
    ltl::ParsedFormula pf = parse_formula_text(t);
    if (!pf.ok()) return;
    spec_.formula = pf.formula;
    aps_ = std::move(pf.aps);
    formula_ok_ = true;
  }

  // `assume FORMULA`, repeatable: what the environment guarantees (its
  // checks are in frontend/spec_check.cpp; the game uses it).
  void assume_decl() {
    Token kw = cur_;
    FormulaText t = formula_text(kw);
    if (t.begin >= t.end) {
      diags_.error(diag::empty_formula, range(kw), "expected a formula after 'assume'");
      return;
    }
    ltl::ParsedFormula pf = parse_formula_text(t);
    if (!pf.ok()) return;  // reported; the assumption is dropped
    spec_.assumptions.push_back({pf.formula, file_->text().substr(t.begin, t.end - t.begin),
                                 range(t.begin, t.end), std::move(pf.aps), std::move(pf.spans)});
  }

  void finish_missing_sections() {
    SourceRange start{file_, 0, 0};
    auto missing = [&](const char* what, const char* example) {
      diags_
          .error(diag::missing_section, start,
                 std::string("the spec has no '") + what + "' declaration")
          .notes.push_back({{}, std::string("add one, e.g. '") + example + "'"});
    };
    if (!task_seen_.valid()) missing("task", "task my_task");
    if (!workspace_seen_.valid()) missing("workspace", "workspace center (0, 0) radius 1.5");
    if (spec_.robots.empty() && robot_names_with_errors_.empty()) {
      missing("robot", "robot R1 radius 0.05 start (-1, 0) goal (1, 0)");
    }
    if (!formula_seen_.valid()) missing("formula", "formula G g & (p1 W p2)");
  }

  std::shared_ptr<const SourceFile> file_;
  Lexer lex_;
  Diagnostics& diags_;
  const SpecParseOptions& opt_;
  Token cur_;
  bool in_block_ = false;
  std::uint32_t depth_ = 0;
  std::size_t prev_end_ = 0;
  std::size_t coordinate_begin_ = 0, coordinate_end_ = 0;
  Spec spec_;
  SourceRange task_seen_, workspace_seen_, sim_seen_, formula_seen_, global_seen_;
  std::vector<std::string> robot_names_with_errors_;
  std::set<std::pair<std::string, std::string>> suppressed_;
  bool too_many_robots_reported_ = false;
  std::vector<ltl::ApOccurrence> aps_;
  bool formula_ok_ = false;
};

}  // namespace

std::optional<Spec> parse_spec(const std::shared_ptr<const SourceFile>& file, Diagnostics& diags,
                               const SpecParseOptions& opt) {
  if (!file) throw InvalidArgument("parse_spec: null file");
  SpecParser p(file, diags, opt);
  return p.run();
}

}  // namespace ltlc::spec
