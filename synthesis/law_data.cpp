#include "synthesis/law_data.h"

#include <algorithm>
#include <optional>

#include "frontend/diagnostic.h"

namespace ltlc::synthesis {

namespace {

std::optional<std::size_t> position(const std::vector<std::string>& names, const std::string& n) {
  auto it = std::find(names.begin(), names.end(), n);
  if (it == names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names.begin());
}

runtime::Comparison comparison(spec::Comparison c) {
  switch (c) {
    case spec::Comparison::Less:
      return runtime::Comparison::Less;
    case spec::Comparison::LessEqual:
      return runtime::Comparison::LessEqual;
    case spec::Comparison::Greater:
      return runtime::Comparison::Greater;
    case spec::Comparison::GreaterEqual:
      break;
  }
  return runtime::Comparison::GreaterEqual;
}

struct Lowering {
  LawData& d;
  const spec::Spec& spec;
  std::vector<std::optional<std::uint32_t>> timer_of;  ///< spec controller -> timer index

  runtime::ObserverTerm term(const spec::Constraint::Term& t) const {
    const spec::Variable& v = t.variable;
    runtime::ObserverTerm out{t.coefficient, runtime::VariableKind::Coordinate, 0, 0, 0.0, 0.0};
    switch (v.kind) {
      case spec::Variable::Kind::Coordinate:
        out.a = static_cast<std::uint32_t>(v.coordinate.stacked_index());
        break;
      case spec::Variable::Kind::RobotDistance:
        out.kind = runtime::VariableKind::RobotDistance;
        out.a = static_cast<std::uint32_t>(2 * v.coordinate.robot.index);
        out.b = static_cast<std::uint32_t>(2 * v.other.index);
        break;
      case spec::Variable::Kind::PointDistance:
        out.kind = runtime::VariableKind::PointDistance;
        out.a = static_cast<std::uint32_t>(2 * v.coordinate.robot.index);
        out.px = v.point.x;
        out.py = v.point.y;
        break;
      case spec::Variable::Kind::RegionDistance:
        out.kind = runtime::VariableKind::RegionDistance;
        if (v.other.index >= spec.regions.size()) {
          throw InvalidArgument("observer reads dist(" + v.coordinate.robot.name + ", " +
                                v.other.name + "), which is not a region");
        }
        out.a = static_cast<std::uint32_t>(2 * v.coordinate.robot.index);
        out.b = static_cast<std::uint32_t>(v.other.index);
        break;
      case spec::Variable::Kind::Timer:
        out.kind = runtime::VariableKind::Timer;
        if (v.controller_index >= timer_of.size() || !timer_of[v.controller_index]) {
          throw InvalidArgument("observer reads timer(" + v.controller + "), which is not a timer");
        }
        out.a = *timer_of[v.controller_index];
        break;
    }
    return out;
  }

  // Postfix; returns the stack depth the subtree needs.
  std::size_t lower(const spec::ObserverExpr& e) {
    switch (e.kind) {
      case spec::ObserverExpr::Kind::Constraint: {
        runtime::ObserverConstraint c{
            e.constraint.constant, static_cast<std::uint32_t>(d.observer_terms.size()),
            static_cast<std::uint32_t>(e.constraint.terms.size()), comparison(e.constraint.op)};
        for (const spec::Constraint::Term& t : e.constraint.terms)
          d.observer_terms.push_back(term(t));
        d.observer_nodes.push_back({runtime::ObserverOp::Constraint,
                                    static_cast<std::uint32_t>(d.observer_constraints.size())});
        d.observer_constraints.push_back(c);
        d.constraint_text.push_back(spec::to_string(e.constraint));
        return 1;
      }
      case spec::ObserverExpr::Kind::Not: {
        const std::size_t need = lower(e.children.at(0));
        d.observer_nodes.push_back({runtime::ObserverOp::Not, 1});
        return need;
      }
      case spec::ObserverExpr::Kind::And:
      case spec::ObserverExpr::Kind::Or: {
        std::size_t need = 0;
        for (std::size_t i = 0; i < e.children.size(); ++i)
          need = std::max(need, i + lower(e.children[i]));
        d.observer_nodes.push_back({e.kind == spec::ObserverExpr::Kind::And
                                        ? runtime::ObserverOp::And
                                        : runtime::ObserverOp::Or,
                                    static_cast<std::uint32_t>(e.children.size())});
        return need;
      }
    }
    return 0;
  }
};

}  // namespace

LawData law_data(const spec::Spec& spec, const std::vector<std::string>& observation_names,
                 const std::vector<std::string>& controller_names) {
  LawData d;
  d.controller_names = controller_names;
  d.observation_names = observation_names;
  // Linear laws in bit order.
  for (const std::string& name : controller_names) {
    runtime::LinearRange r{static_cast<std::uint32_t>(d.linear_terms.size()), 0,
                           static_cast<std::uint32_t>(d.linear_offsets.size()), 0};
    double gain = 0;
    if (spec.find_controller(name) != nullptr) {
      const spec::LinearLaw law = spec::controller_matrix(spec, name);
      gain = law.gain;
      for (std::size_t row = 0; row < law.dimension; ++row) {
        for (std::size_t col = 0; col < law.dimension; ++col) {
          const double v = law.a[row * law.dimension + col];
          if (v != 0) {
            d.linear_terms.push_back(
                {static_cast<std::uint32_t>(row), static_cast<std::uint32_t>(col), v});
          }
        }
        if (law.b[row] != 0)
          d.linear_offsets.push_back({static_cast<std::uint32_t>(row), law.b[row]});
      }
    }
    r.num_terms = static_cast<std::uint32_t>(d.linear_terms.size() - r.first_term);
    r.num_offsets = static_cast<std::uint32_t>(d.linear_offsets.size() - r.first_offset);
    d.linear_ranges.push_back(r);
    d.linear_gains.push_back(gain);
  }
  // Timers: the controllers an observer reads timer(c) of, in spec order.
  Lowering low{d, spec, std::vector<std::optional<std::uint32_t>>(spec.controllers.size())};
  for (const std::string& name : spec::timed_controllers(spec)) {
    for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
      if (spec.controllers[c].predicate != name) continue;
      low.timer_of[c] = static_cast<std::uint32_t>(d.timer_names.size());
      d.timer_names.push_back(name);
      const auto bit = position(controller_names, name);
      d.timer_controller_bits.push_back(bit ? runtime::Bits{1} << *bit : 0u);
    }
  }
  // Regions, in spec order (a RegionDistance term's b is the spec's region index).
  for (const spec::Region& g : spec.regions) {
    const spec::Point c = g.centre();
    runtime::ObserverRegion r{c.x, c.y, g.shape == spec::RegionShape::Disk ? g.radius : 0.0,
                              static_cast<std::uint32_t>(d.observer_vertices.size()), 0};
    if (g.shape == spec::RegionShape::Polygon) {
      for (const spec::Point& p : g.vertices) d.observer_vertices.push_back({p.x, p.y});
      r.num_vertices = static_cast<std::uint32_t>(g.vertices.size());
    }
    d.observer_regions.push_back(r);
    d.region_names.push_back(g.name);
  }
  // Observers.
  for (const spec::Observer& o : spec.observers) {
    const auto first = static_cast<std::uint32_t>(d.observer_nodes.size());
    d.observer_stack_size = std::max(d.observer_stack_size, low.lower(o.expr));
    d.observers.push_back({first, static_cast<std::uint32_t>(d.observer_nodes.size()) - first});
    d.observer_names.push_back(o.predicate);
    d.observer_text.push_back(spec::to_string(o.expr));
  }
  for (const std::string& name : observation_names) {
    const auto i = position(d.observer_names, name);
    d.observation_observer.push_back(i ? static_cast<std::int32_t>(*i) : -1);
    d.observation_ranges.push_back(i ? d.observers[*i] : runtime::ObserverRange{0, 0});
  }
  return d;
}

runtime::ObserverProgram LawData::observation_program() const {
  return {observer_terms.data(),     observer_constraints.data(), observer_nodes.data(),
          observation_ranges.data(), observation_ranges.size(),   observer_stack_size,
          observer_regions.data(),   observer_vertices.data()};
}

runtime::ObserverProgram LawData::spec_observer_program() const {
  return {observer_terms.data(),   observer_constraints.data(),
          observer_nodes.data(),   observers.data(),
          observers.size(),        observer_stack_size,
          observer_regions.data(), observer_vertices.data()};
}

runtime::SecondaryLaws LawData::secondary_laws() const {
  return {linear_ranges.data(), linear_terms.data(), linear_offsets.data(), linear_gains.data(),
          linear_ranges.size()};
}

}  // namespace ltlc::synthesis
