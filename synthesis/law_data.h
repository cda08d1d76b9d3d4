#pragma once
/// \file
/// The continuous side of a spec as the runtime's tables (runtime/ltlc_runtime.h): the
/// linear secondary controllers in Δ's controller-bit order, the virtual timers the
/// observers read, and the observers as postfix programs.  `ltlc codegen` prints these
/// tables into the generated header; the pipeline library evaluates the same tables in
/// the closed loop, the compile stage and the checker, so one lowering serves all.

#include <cstdint>
#include <string>
#include <vector>

#include "frontend/spec.h"
#include "runtime/ltlc_runtime.h"

namespace ltlc::synthesis {

struct LawData {
  // ---- linear secondary controllers u = −k(Ax + s_B·B), one per controller bit ----
  std::vector<std::string> controller_names;  ///< bit order
  std::vector<runtime::LinearRange> linear_ranges;
  std::vector<runtime::LinearTerm> linear_terms;      ///< row-major per controller
  std::vector<runtime::LinearOffset> linear_offsets;  ///< s_B·B, non-zero entries
  std::vector<double> linear_gains;                   ///< k (0 for a bit without a law)

  // ---- virtual timers (paper Sec. IV: ẋ_virt = 1 while the controller is active) ----
  /// The controllers whose timer(c) an observer reads, in spec order; timer k of the
  /// state vector and of the observers' `timers` argument.
  std::vector<std::string> timer_names;
  std::vector<runtime::Bits> timer_controller_bits;  ///< per timer: its controller's bit (0: none)

  // ---- observers ----
  /// One program per spec observer, in spec order (Spec::observers).
  std::vector<std::string> observer_names;
  std::vector<std::string> observer_text;  ///< each observer as the spec prints it
  std::vector<runtime::ObserverTerm> observer_terms;
  std::vector<runtime::ObserverConstraint> observer_constraints;
  std::vector<std::string> constraint_text;  ///< each constraint as the spec prints it
  std::vector<runtime::ObserverNode> observer_nodes;
  std::vector<runtime::ObserverRange> observers;  ///< spec order
  /// The spec's regions in spec order (RegionDistance terms index them) and the polygons'
  /// vertices.
  std::vector<std::string> region_names;
  std::vector<runtime::ObserverRegion> observer_regions;
  std::vector<runtime::ObserverVertex> observer_vertices;
  std::size_t observer_stack_size = 1;            ///< enough for every observer
  /// Per observation bit: its observer's nodes ({0, 0}, always false, if the spec has none).
  std::vector<std::string> observation_names;
  std::vector<runtime::ObserverRange> observation_ranges;
  std::vector<std::int32_t> observation_observer;  ///< index into `observers`, or −1

  /// The observers of the observation bits, and of the spec's observers in spec order.
  runtime::ObserverProgram observation_program() const;
  runtime::ObserverProgram spec_observer_program() const;
  runtime::SecondaryLaws secondary_laws() const;
};

/// Lowers the spec's laws and observers for a task whose Δ reads `observation_names` and
/// drives `controller_names` (bit order).  Throws InvalidArgument on a spec the checker
/// would have rejected (a timer of a controller that does not exist).
LawData law_data(const spec::Spec& spec, const std::vector<std::string>& observation_names,
                 const std::vector<std::string>& controller_names);

}  // namespace ltlc::synthesis
