#include "verify/physical.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "verify/format.h"

namespace ltlc::verify {

std::size_t PropertyChecker::add_field(std::vector<Field>& fields, const std::string& name,
                                       FieldKind kind, bool required) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].name == name && fields[i].kind == kind) {
      fields[i].required = fields[i].required || required;
      return i;
    }
  }
  fields.push_back({name, kind, required});
  return fields.size() - 1;
}

std::size_t PropertyChecker::slot(const std::vector<Field>& fields, std::size_t field_index) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < field_index; ++i) {
    if (fields[i].kind == fields[field_index].kind) ++k;
  }
  return k;
}

std::pair<double, double> segment_min_distance(Point2 d0, Point2 d1) {
  // |d0 + s·e|² with e = d1 − d0 is a convex quadratic in s; clamp its
  // minimiser to [0, 1].
  double ex = d1.x - d0.x, ey = d1.y - d0.y;
  double ee = ex * ex + ey * ey;
  double s = 0;
  if (ee > 0) s = std::clamp(-(d0.x * ex + d0.y * ey) / ee, 0.0, 1.0);
  double px = d0.x + s * ex, py = d0.y + s * ey;
  return {std::hypot(px, py), s};
}

std::vector<std::string> robots_in_columns(const std::vector<std::string>& columns) {
  std::vector<std::string> out;
  for (const std::string& c : columns) {
    if (c.size() > 2 && c.compare(0, 2, "x_") == 0) {
      std::string name = c.substr(2);
      if (std::find(columns.begin(), columns.end(), "y_" + name) != columns.end())
        out.push_back(name);
    }
  }
  return out;
}

namespace {

// The verdict part of a violated property's result.
void set_violated(PropertyResult& r, const Witness& w, const std::string& summary) {
  r.verdict = Verdict::Violated;
  r.witness = w;
  r.summary = summary;
  r.decided_at = w.step;
}

// The verdict of a property that is violated at its first witness, inconclusive on an
// empty trace, and satisfied otherwise, with `satisfied` as that case's summary.
void set_verdict(PropertyResult& r, bool violated, const Witness& w, const std::string& summary,
                 std::uint64_t samples, std::string satisfied) {
  if (violated) {
    set_violated(r, w, summary);
  } else if (samples == 0) {
    r.verdict = Verdict::Inconclusive;
    r.summary = "no samples";
    r.pending.push_back("no samples were read");
  } else {
    r.verdict = Verdict::Satisfied;
    r.summary = std::move(satisfied);
  }
}

// Shared plumbing: coordinates of every robot, read as required numbers.
class CoordinateChecker : public PropertyChecker {
 public:
  explicit CoordinateChecker(const PhysicalConfig& cfg) : cfg_(cfg) {}
  void request(std::vector<Field>& fields) override {
    xi_.clear();
    yi_.clear();
    for (const RobotGeometry& r : cfg_.robots) {
      xi_.push_back(add_field(fields, "x_" + r.name, FieldKind::Number, true));
      yi_.push_back(add_field(fields, "y_" + r.name, FieldKind::Number, true));
    }
  }
  void bound(const std::vector<Field>& fields, const TraceReader&) override {
    for (auto& i : xi_) i = slot(fields, i);
    for (auto& i : yi_) i = slot(fields, i);
    pos_.resize(cfg_.robots.size());
    prev_.resize(cfg_.robots.size());
  }

 protected:
  void read(const Sample& s) {
    prev_.swap(pos_);
    for (std::size_t r = 0; r < pos_.size(); ++r) pos_[r] = {s.numbers[xi_[r]], s.numbers[yi_[r]]};
  }
  Witness at(const Sample& s) const {
    Witness w;
    w.step = s.step;
    w.time = s.time;
    w.line = s.line;
    return w;
  }
  std::string where(const Point2& p) const { return "(" + fmt(p.x) + ", " + fmt(p.y) + ")"; }

  // The distance |d1| of a relative position now and, when the checker sweeps, its
  // minimum over the segment from the previous sample's d0 (linear interpolation).
  struct Approach {
    double dist;
    double s;      ///< where on the segment, in [0, 1] (1: at this sample)
    bool between;  ///< strictly before this sample
  };
  Approach approach(Point2 d0, Point2 d1) const {
    const double dist = std::hypot(d1.x, d1.y);
    if (have_prev_ && cfg_.swept) {
      auto [dm, sm] = segment_min_distance(d0, d1);
      if (dm < dist) return {dm, sm, sm < 1};
    }
    return {dist, 1, false};
  }
  static std::string between_detail(const Sample& s, const Approach& a) {
    return "closest approach between step " + std::to_string(s.step - 1) + " and step " +
           std::to_string(s.step) + " at fraction s = " + fmt(a.s) +
           " of the segment (linear interpolation)";
  }

  PhysicalConfig cfg_;
  std::vector<std::size_t> xi_, yi_;
  std::vector<Point2> pos_, prev_;
  bool have_prev_ = false;
};

// A property kept as a margin over the whole trace (collisions, obstacles, the
// workspace): the minimum margin, the first violation's witness, and the verdict.
class MarginChecker : public CoordinateChecker {
 public:
  using CoordinateChecker::CoordinateChecker;
  bool decided() const override { return false; }  // keep the margin exact over the whole trace
  bool violated() const override { return violated_; }

 protected:
  // Takes one margin into the minimum; true for the first violating one, whose witness
  // and summary the caller then sets.
  bool first_violation(double margin, bool violates) {
    if (margin < min_margin_) min_margin_ = margin;
    if (violated_ || !violates) return false;
    violated_ = true;
    return true;
  }
  // `has_margin`: whether the trace had anything to measure; `satisfied` is the summary
  // of a trace without violation.
  PropertyResult finish_margin(std::string meaning, bool has_margin, std::string satisfied) {
    PropertyResult r;
    r.property = name();
    r.margin_meaning = std::move(meaning);
    if (samples_ > 0 && has_margin) r.margin = min_margin_;
    set_verdict(r, violated_, witness_, summary_, samples_, std::move(satisfied));
    return r;
  }

  Witness witness_;
  std::string summary_;
  double min_margin_ = std::numeric_limits<double>::infinity();
  std::uint64_t samples_ = 0;

 private:
  bool violated_ = false;
};

class CollisionChecker final : public MarginChecker {
 public:
  using MarginChecker::MarginChecker;
  std::string name() const override { return "no_collision"; }
  void observe(const Sample& s) override {
    read(s);
    const std::size_t m = pos_.size();
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = i + 1; j < m; ++j) {
        const double need = cfg_.robots[i].radius + cfg_.robots[j].radius;
        const Approach ap = approach({prev_[i].x - prev_[j].x, prev_[i].y - prev_[j].y},
                                     {pos_[i].x - pos_[j].x, pos_[i].y - pos_[j].y});
        const double dist = ap.dist, margin = dist - need;
        if (first_violation(margin, margin < -cfg_.collision_tolerance)) {
          Witness w = at(s);
          const std::string& a = cfg_.robots[i].name;
          const std::string& b = cfg_.robots[j].name;
          w.details.push_back("robots " + a + " and " + b + " are " + fmt(dist) +
                              " apart (centres), need r_" + a + " + r_" + b + " = " + fmt(need));
          if (ap.between) w.details.push_back(between_detail(s, ap));
          w.details.push_back(a + " at " + where(pos_[i]) + ", " + b + " at " + where(pos_[j]));
          witness_ = std::move(w);
          summary_ = "robots " + a + " and " + b + " collide at step " + std::to_string(s.step) +
                     " (t=" + fmt(s.time) + "): distance " + fmt(dist) + " < " + fmt(need);
        }
      }
    }
    have_prev_ = true;
    ++samples_;
  }
  PropertyResult finish() override {
    return finish_margin(
        "min over pairs and time of distance - (r_i + r_j)", pos_.size() >= 2,
        pos_.size() < 2 ? "fewer than two robots" : "minimum clearance " + fmt(min_margin_));
  }
};

// Robots against static obstacles: the distance from an obstacle's centre to the robot's
// path between samples (linear interpolation) is segment_min_distance of the two relative
// positions, as for a pair of robots with one of them standing still.
class ObstacleChecker final : public MarginChecker {
 public:
  using MarginChecker::MarginChecker;
  std::string name() const override { return "no_obstacle_collision"; }
  void observe(const Sample& s) override {
    read(s);
    for (std::size_t i = 0; i < pos_.size(); ++i) {
      for (const DiskObstacle& o : cfg_.obstacles) {
        const double need = cfg_.robots[i].radius + o.radius;
        const Approach ap = approach({prev_[i].x - o.center.x, prev_[i].y - o.center.y},
                                     {pos_[i].x - o.center.x, pos_[i].y - o.center.y});
        const double dist = ap.dist, margin = dist - need;
        if (first_violation(margin, margin < -cfg_.collision_tolerance)) {
          Witness w = at(s);
          const std::string& a = cfg_.robots[i].name;
          w.details.push_back("robot " + a + " is " + fmt(dist) + " from the centre of obstacle " +
                              o.name + ", need r_" + a + " + rho_" + o.name + " = " + fmt(need));
          if (ap.between) w.details.push_back(between_detail(s, ap));
          w.details.push_back(a + " at " + where(pos_[i]) + ", " + o.name + " at " +
                              where(o.center));
          witness_ = std::move(w);
          summary_ = "robot " + a + " hits obstacle " + o.name + " at step " +
                     std::to_string(s.step) + " (t=" + fmt(s.time) + "): distance " + fmt(dist) +
                     " < " + fmt(need);
        }
      }
    }
    have_prev_ = true;
    ++samples_;
  }
  PropertyResult finish() override {
    return finish_margin("min over robots, obstacles and time of distance - (r_i + rho_o)",
                         !pos_.empty(), "minimum obstacle clearance " + fmt(min_margin_));
  }
};

class WorkspaceChecker final : public MarginChecker {
 public:
  using MarginChecker::MarginChecker;
  std::string name() const override { return "workspace"; }
  void observe(const Sample& s) override {
    read(s);
    if (cfg_.rectangle) {
      observe_rectangle(s, *cfg_.rectangle);
      return;
    }
    const DiskWorkspace& w = *cfg_.workspace;
    for (std::size_t i = 0; i < pos_.size(); ++i) {
      double d = std::hypot(pos_[i].x - w.center.x, pos_[i].y - w.center.y);
      double margin = w.radius - (d + cfg_.robots[i].radius);
      if (first_violation(margin, margin < 0)) {
        Witness wit = at(s);
        wit.details.push_back("robot " + cfg_.robots[i].name + " at " + where(pos_[i]) +
                              ": its disk reaches " + fmt(d + cfg_.robots[i].radius) +
                              " from the workspace centre, radius " + fmt(w.radius));
        witness_ = std::move(wit);
        summary_ = "robot " + cfg_.robots[i].name + " leaves the workspace at step " +
                   std::to_string(s.step) + " (t=" + fmt(s.time) + ")";
      }
    }
    ++samples_;
  }
  PropertyResult finish() override {
    return finish_margin(cfg_.rectangle
                             ? "min over robots, sides and time of the side distance - r_i"
                             : "min over robots and time of R_W - (|x_i - c| + r_i)",
                         !pos_.empty(), "minimum wall clearance " + fmt(min_margin_));
  }

 private:
  // A rectangle is convex: the samples decide the segments too.
  void observe_rectangle(const Sample& s, const RectWorkspace& w) {
    for (std::size_t i = 0; i < pos_.size(); ++i) {
      const Point2 p = pos_[i];
      const double side = std::min(std::min(p.x - w.lower.x, w.upper.x - p.x),
                                   std::min(p.y - w.lower.y, w.upper.y - p.y));
      const double margin = side - cfg_.robots[i].radius;
      if (first_violation(margin, margin < 0)) {
        Witness wit = at(s);
        wit.details.push_back("robot " + cfg_.robots[i].name + " at " + where(p) +
                              ": its disk of radius " + fmt(cfg_.robots[i].radius) + " is " +
                              fmt(side) + " from the nearest side of the workspace rectangle");
        witness_ = std::move(wit);
        summary_ = "robot " + cfg_.robots[i].name + " leaves the workspace at step " +
                   std::to_string(s.step) + " (t=" + fmt(s.time) + ")";
      }
    }
    ++samples_;
  }
};

class PhiChecker final : public PropertyChecker {
 public:
  explicit PhiChecker(double tol) : tol_(tol) {}
  std::string name() const override { return "phi_nonincreasing"; }
  void request(std::vector<Field>& fields) override {
    phi_ = add_field(fields, "phi", FieldKind::Number, false);
  }
  void bound(const std::vector<Field>& fields, const TraceReader& reader) override {
    present_ = reader.present(phi_);
    phi_ = slot(fields, phi_);
  }
  void observe(const Sample& s) override {
    if (!present_) return;
    double phi = s.numbers[phi_];
    if (samples_ > 0) {
      double slack = prev_ + tol_ - phi;
      min_slack_ = std::min(min_slack_, slack);
      if (!violated_ && slack < 0) {
        violated_ = true;
        Witness w;
        w.step = s.step;
        w.time = s.time;
        w.line = s.line;
        w.details.push_back("phi rises from " + fmt(prev_) + " at step " +
                            std::to_string(s.step - 1) + " to " + fmt(phi) + " (by " +
                            fmt(phi - prev_) + ", tolerance " + fmt(tol_) + ")");
        witness_ = std::move(w);
        summary_ = "phi increases at step " + std::to_string(s.step) + " (t=" + fmt(s.time) +
                   ") by " + fmt(phi - prev_);
      }
    }
    prev_ = phi;
    ++samples_;
  }
  bool decided() const override { return false; }
  bool violated() const override { return violated_; }
  PropertyResult finish() override {
    PropertyResult r;
    r.property = name();
    r.margin_meaning = "min over steps of phi_{k-1} + tolerance - phi_k";
    if (samples_ > 1) r.margin = min_slack_;
    if (!present_) {
      r.verdict = Verdict::Inconclusive;
      r.summary = "the trace has no phi column";
      r.pending.push_back("record the navigation function in a column named phi to check Prop. 3");
    } else if (violated_) {
      set_violated(r, witness_, summary_);
    } else if (samples_ < 2) {
      r.verdict = Verdict::Inconclusive;
      r.summary = "fewer than two samples";
      r.pending.push_back("phi needs two samples to compare");
    } else {
      r.verdict = Verdict::Satisfied;
      r.summary = "phi never rises by more than " + fmt(tol_);
    }
    return r;
  }

 private:
  double tol_;
  std::size_t phi_ = 0;
  bool present_ = false;
  double prev_ = 0;
  double min_slack_ = std::numeric_limits<double>::infinity();
  bool violated_ = false;
  Witness witness_;
  std::string summary_;
  std::uint64_t samples_ = 0;
};

// Note [convergence]: the property is "from some sample with t ≤ T on,
// every robot stays within ε of its goal" on the finite trace.  Violated at
// the first sample after T that is out of the ε-ball (the run did not
// converge in time, or left the goal again); inconclusive if the trace ends
// before T and is not (or not yet stably) converged; satisfied otherwise.
// Without a deadline, the trace must end converged (a trace that ends far
// from the goal is inconclusive, not violated: it may converge later).
class ConvergenceChecker final : public CoordinateChecker {
 public:
  using CoordinateChecker::CoordinateChecker;
  std::string name() const override { return "convergence"; }
  void request(std::vector<Field>& fields) override {
    CoordinateChecker::request(fields);
    theta_.assign(cfg_.robots.size(), kNoHeading);
    for (std::size_t i = 0; i < cfg_.robots.size(); ++i) {
      if (cfg_.robots[i].goal_offset > 0)
        theta_[i] = add_field(fields, "theta_" + cfg_.robots[i].name, FieldKind::Number, true);
    }
  }
  void bound(const std::vector<Field>& fields, const TraceReader& reader) override {
    CoordinateChecker::bound(fields, reader);
    for (auto& i : theta_)
      if (i != kNoHeading) i = slot(fields, i);
  }
  void observe(const Sample& s) override {
    read(s);
    double worst = 0;
    std::size_t who = 0;
    for (std::size_t i = 0; i < pos_.size(); ++i) {
      const Point2& g = *cfg_.robots[i].goal;
      Point2 p = pos_[i];
      if (theta_[i] != kNoHeading) {
        const double th = s.numbers[theta_[i]], l = cfg_.robots[i].goal_offset;
        p = {p.x + l * std::cos(th), p.y + l * std::sin(th)};
      }
      double d = std::hypot(p.x - g.x, p.y - g.y);
      if (d > worst) {
        worst = d;
        who = i;
      }
    }
    last_worst_ = worst;
    last_time_ = s.time;
    ++samples_;
    double eps = *cfg_.goal_epsilon;
    bool inside = worst <= eps;
    if (inside && !reached_) {
      reached_ = true;
      reached_step_ = s.step;
      reached_time_ = s.time;
    }
    if (violated_) return;
    bool past_deadline = cfg_.deadline && s.time > *cfg_.deadline;
    if (!inside && (reached_ || past_deadline)) {
      violated_ = true;
      Witness w = at(s);
      w.details.push_back("robot " + cfg_.robots[who].name + " at " + where(pos_[who]) + " is " +
                          fmt(worst) + " from its goal " + where(*cfg_.robots[who].goal) +
                          ", epsilon " + fmt(eps));
      if (reached_) {
        w.details.push_back("the team was within epsilon at step " + std::to_string(reached_step_) +
                            " (t=" + fmt(reached_time_) + ") and left it again");
        summary_ = "robot " + cfg_.robots[who].name + " leaves the goal ball at step " +
                   std::to_string(s.step) + " (t=" + fmt(s.time) + ")";
      } else {
        summary_ = "not converged by the deadline T=" + fmt(*cfg_.deadline) + ": at step " +
                   std::to_string(s.step) + " (t=" + fmt(s.time) + ") robot " +
                   cfg_.robots[who].name + " is " + fmt(worst) + " from its goal";
      }
      witness_ = std::move(w);
    }
  }
  bool decided() const override { return violated_; }
  bool violated() const override { return violated_; }
  PropertyResult finish() override {
    PropertyResult r;
    r.property = name();
    double eps = *cfg_.goal_epsilon;
    r.margin_meaning = "epsilon - max over robots of the final distance to the goal";
    if (samples_ > 0) r.margin = eps - last_worst_;
    if (violated_) {
      set_violated(r, witness_, summary_);
    } else if (reached_) {
      r.verdict = Verdict::Satisfied;
      r.summary = "within " + fmt(eps) + " of the goals from step " +
                  std::to_string(reached_step_) + " (t=" + fmt(reached_time_) + ") on";
      r.decided_at = reached_step_;
    } else {
      // Convergence is an eventuality (F G near the goals): a trace that
      // ends away from the goals has it pending (RV-LTL's presumably violated).
      r.verdict = samples_ == 0 ? Verdict::Inconclusive : Verdict::PresumablyViolated;
      r.summary =
          samples_ == 0 ? "no samples" : "not converged yet: final distance " + fmt(last_worst_);
      r.pending.push_back("reach within " + fmt(eps) + " of the goals" +
                          (cfg_.deadline ? " by t=" + fmt(*cfg_.deadline) : std::string()) +
                          " (trace ends at t=" + fmt(last_time_) + ")");
    }
    return r;
  }

 private:
  static constexpr std::size_t kNoHeading = static_cast<std::size_t>(-1);
  std::vector<std::size_t> theta_;  ///< heading field per robot (kNoHeading: holonomic)
  bool reached_ = false, violated_ = false;
  std::uint64_t reached_step_ = 0;
  double reached_time_ = 0, last_worst_ = 0, last_time_ = 0;
  Witness witness_;
  std::string summary_;
  std::uint64_t samples_ = 0;
};

class DeltaChecker final : public PropertyChecker {
 public:
  explicit DeltaChecker(DeltaOracle& o) : oracle_(o) {}
  std::string name() const override { return "delta_conformance"; }
  void request(std::vector<Field>& fields) override {
    obs_names_ = oracle_.observations();
    ctl_names_ = oracle_.controllers();
    global_ = oracle_.global();
    obs_.clear();
    ctl_.clear();
    for (const auto& n : obs_names_) obs_.push_back(add_field(fields, n, FieldKind::Boolean, true));
    for (const auto& n : ctl_names_) ctl_.push_back(add_field(fields, n, FieldKind::Boolean, true));
    if (!global_.empty()) g_ = add_field(fields, global_, FieldKind::Boolean, true);
    state_ = add_field(fields, "state", FieldKind::Text, false);
  }
  void bound(const std::vector<Field>& fields, const TraceReader& reader) override {
    has_state_ = reader.present(state_);
    for (auto& i : obs_) i = slot(fields, i);
    for (auto& i : ctl_) i = slot(fields, i);
    if (!global_.empty()) g_ = slot(fields, g_);
    state_ = slot(fields, state_);
  }
  void observe(const Sample& s) override {
    if (violated_ || stuck_) return;
    ++samples_;
    std::vector<bool> o(obs_.size()), c(ctl_.size());
    for (std::size_t i = 0; i < obs_.size(); ++i) o[i] = s.bools[obs_[i]];
    for (std::size_t i = 0; i < ctl_.size(); ++i) c[i] = s.bools[ctl_[i]];
    bool_buf_o_.assign(o.begin(), o.end());
    bool_buf_c_.assign(c.begin(), c.end());
    std::span<const bool> obs(bool_buf_o_.get(), o.size());
    std::span<const bool> ctl(bool_buf_c_.get(), c.size());
    if (!global_.empty() && !s.bools[g_]) {
      fail(s, "the global predicate " + global_ + " is 0 (it must hold at every sample)", {});
      return;
    }
    if (s.step == 0) {
      auto s0 = oracle_.initial_state(obs);
      if (!s0) {
        fail(s, "no initial state can be activated under these observations", {});
        return;
      }
      current_ = *s0;
    }
    if (has_state_ && s.texts[state_] != current_) {
      fail(s, "recorded state '" + s.texts[state_] + "', expected '" + current_ + "'", {});
      return;
    }
    auto expected =
        oracle_.delta(current_, obs, std::span<const bool>(bool_buf_p_.get(), prev_size_));
    if (!expected) {
      fail(s, "no label can be activated in state '" + current_ + "' under these observations", {});
      return;
    }
    std::vector<Difference> diffs;
    for (std::size_t i = 0; i < c.size() && i < expected->size(); ++i) {
      if (c[i] != (*expected)[i])
        diffs.push_back({ctl_names_[i], (*expected)[i], c[i], "controller"});
    }
    if (!diffs.empty()) {
      fail(s, "controller vector differs from Delta('" + current_ + "', O)", diffs);
      return;
    }
    auto next = oracle_.next_state(current_, obs, ctl);
    if (!next) {
      stuck_ = true;
      fail(s, "no edge of state '" + current_ + "' matches the letter read", {});
      return;
    }
    current_ = *next;
    bool_buf_p_.assign(c.begin(), c.end());
    prev_size_ = c.size();
  }
  bool decided() const override { return violated_; }
  bool violated() const override { return violated_; }
  PropertyResult finish() override {
    PropertyResult r;
    r.property = name();
    set_verdict(r, violated_, witness_, summary_, samples_,
                "the controller vector equals Delta(state, observations) at all " +
                    std::to_string(samples_) + " samples");
    return r;
  }

 private:
  // std::vector<bool> has no contiguous storage; spans need real bools.
  struct BoolBuf {
    std::unique_ptr<bool[]> data;
    std::size_t size = 0;
    template <typename It>
    void assign(It b, It e) {
      std::size_t n = static_cast<std::size_t>(std::distance(b, e));
      if (n > size || !data) data = std::make_unique<bool[]>(std::max<std::size_t>(n, 1));
      size = std::max(size, n);
      std::size_t i = 0;
      for (It it = b; it != e; ++it) data[i++] = *it;
    }
    const bool* get() const { return data.get(); }
  };

  void fail(const Sample& s, const std::string& why, std::vector<Difference> diffs) {
    violated_ = true;
    Witness w;
    w.step = s.step;
    w.time = s.time;
    w.line = s.line;
    w.states.push_back(current_);
    for (std::size_t i = 0; i < obs_.size(); ++i)
      w.valuation.emplace_back(obs_names_[i], s.bools[obs_[i]]);
    for (std::size_t i = 0; i < ctl_.size(); ++i)
      w.valuation.emplace_back(ctl_names_[i], s.bools[ctl_[i]]);
    w.details.push_back(why);
    w.differences = std::move(diffs);
    witness_ = std::move(w);
    summary_ = "violated at step " + std::to_string(s.step) + " (t=" + fmt(s.time) + "): " + why;
  }

  DeltaOracle& oracle_;
  std::vector<std::string> obs_names_, ctl_names_;
  std::string global_;
  std::vector<std::size_t> obs_, ctl_;
  std::size_t g_ = 0, state_ = 0;
  bool has_state_ = false;
  std::string current_;
  BoolBuf bool_buf_o_, bool_buf_c_, bool_buf_p_;
  std::size_t prev_size_ = 0;
  bool violated_ = false, stuck_ = false;
  Witness witness_;
  std::string summary_;
  std::uint64_t samples_ = 0;
};

class ObserverChecker final : public PropertyChecker {
 public:
  explicit ObserverChecker(const ObserverOracle& o) : oracle_(o) {}
  std::string name() const override { return "observer_conformance"; }
  void request(std::vector<Field>& fields) override {
    names_ = oracle_.observations();
    obs_.clear();
    coords_.clear();
    for (const auto& n : names_) obs_.push_back(add_field(fields, n, FieldKind::Boolean, true));
    for (const auto& r : oracle_.robots()) {
      coords_.push_back(add_field(fields, "x_" + r, FieldKind::Number, true));
      coords_.push_back(add_field(fields, "y_" + r, FieldKind::Number, true));
    }
    timer_fields_.clear();
    for (const auto& c : oracle_.timer_columns()) {
      timer_fields_.push_back(c.empty() ? kNone : add_field(fields, c, FieldKind::Number, false));
    }
  }
  void bound(const std::vector<Field>& fields, const TraceReader& reader) override {
    for (auto& i : obs_) i = slot(fields, i);
    for (auto& i : coords_) i = slot(fields, i);
    for (auto& i : timer_fields_) i = i == kNone || !reader.present(i) ? kNone : slot(fields, i);
    xy_.resize(coords_.size());
    timers_.assign(timer_fields_.size(), std::numeric_limits<double>::quiet_NaN());
    undecided_.assign(names_.size(), 0);
  }
  void observe(const Sample& s) override {
    if (violated_) return;
    ++samples_;
    for (std::size_t c = 0; c < coords_.size(); ++c) xy_[c] = s.numbers[coords_[c]];
    for (std::size_t k = 0; k < timer_fields_.size(); ++k)
      if (timer_fields_[k] != kNone) timers_[k] = s.numbers[timer_fields_[k]];
    std::vector<Difference> diffs;
    for (std::size_t i = 0; i < obs_.size(); ++i) {
      std::optional<bool> expected = oracle_.holds(i, xy_, timers_);
      if (!expected) {
        ++undecided_[i];
        continue;
      }
      const bool got = s.bools[obs_[i]] != 0;
      if (*expected != got) diffs.push_back({names_[i], *expected, got, "observation"});
    }
    if (diffs.empty()) return;
    violated_ = true;
    witness_.step = s.step;
    witness_.time = s.time;
    witness_.line = s.line;
    for (std::size_t i = 0; i < obs_.size(); ++i)
      witness_.valuation.emplace_back(names_[i], s.bools[obs_[i]] != 0);
    std::string why =
        "the recorded observation differs from its observer at the recorded positions";
    for (const Difference& d : diffs) {
      std::size_t i = static_cast<std::size_t>(
          std::find(names_.begin(), names_.end(), d.predicate) - names_.begin());
      witness_.details.push_back(d.predicate + ": " + oracle_.describe(i));
    }
    witness_.details.insert(witness_.details.begin(), why);
    witness_.differences = std::move(diffs);
    summary_ = "violated at step " + std::to_string(s.step) + " (t=" + fmt(s.time) + "): " + why;
  }
  bool decided() const override { return violated_; }
  bool violated() const override { return violated_; }
  PropertyResult finish() override {
    PropertyResult r;
    r.property = name();
    if (violated_) {
      set_violated(r, witness_, summary_);
      return r;
    }
    std::uint64_t undecided = 0;
    for (std::uint64_t u : undecided_) undecided += u;
    if (samples_ == 0 || (names_.empty())) {
      r.verdict = Verdict::Inconclusive;
      r.summary = samples_ == 0 ? "no samples" : "the spec has no observation predicates";
      r.pending.push_back(r.summary);
      return r;
    }
    r.verdict = Verdict::Satisfied;
    r.summary = "every observation column equals its observer at the recorded positions (" +
                std::to_string(samples_) + " samples";
    if (undecided > 0) {
      r.summary += "; " + std::to_string(undecided) +
                   " sample values not decidable from the trace: within the rounding margin of "
                   "a threshold, or reading a timer the trace lacks";
    }
    r.summary += ")";
    return r;
  }

 private:
  static constexpr std::size_t kNone = ~std::size_t{0};
  const ObserverOracle& oracle_;
  std::vector<std::string> names_;
  std::vector<std::size_t> obs_, coords_, timer_fields_;
  std::vector<double> xy_, timers_;
  std::vector<std::uint64_t> undecided_;
  bool violated_ = false;
  Witness witness_;
  std::string summary_;
  std::uint64_t samples_ = 0;
};

}  // namespace

std::vector<std::unique_ptr<PropertyChecker>> physical_checkers(const PhysicalConfig& config) {
  std::vector<std::unique_ptr<PropertyChecker>> out;
  if (config.collision && !config.robots.empty())
    out.push_back(std::make_unique<CollisionChecker>(config));
  if (config.collision && !config.obstacles.empty() && !config.robots.empty())
    out.push_back(std::make_unique<ObstacleChecker>(config));
  if ((config.workspace || config.rectangle) && !config.robots.empty())
    out.push_back(std::make_unique<WorkspaceChecker>(config));
  if (config.phi_tolerance) out.push_back(std::make_unique<PhiChecker>(*config.phi_tolerance));
  bool goals = !config.robots.empty() &&
               std::all_of(config.robots.begin(), config.robots.end(),
                           [](const RobotGeometry& r) { return r.goal.has_value(); });
  if (config.goal_epsilon && goals) out.push_back(std::make_unique<ConvergenceChecker>(config));
  return out;
}

std::unique_ptr<PropertyChecker> delta_checker(DeltaOracle& oracle) {
  return std::make_unique<DeltaChecker>(oracle);
}

std::unique_ptr<PropertyChecker> observer_checker(const ObserverOracle& oracle) {
  return std::make_unique<ObserverChecker>(oracle);
}

}  // namespace ltlc::verify
