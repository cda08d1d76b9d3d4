#pragma once
/// \file
/// Secondary controllers u2 (paper Sec. IV): linear u = −k(Ax + B) (signals of active
/// controllers add, eq. after (8)), stall/hold controllers, formation builders, and
/// virtual timer states (ẋ_virt = 1 while their controller is active).
///
/// State layout of the hybrid system (Note [state layout] in secondary.cpp):
///   X = [x_1, y_1, …, x_m, y_m, τ_1, …, τ_T] — the 2m robot coordinates the navigation
///   function sees, followed by T virtual timers. Controllers act on the first 2m entries.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/params.h"
#include "runtime/ltlc_runtime.h"

namespace ltlc::control {

/// Bit c set ⇔ secondary controller c active (at most runtime::kMaxBits controllers).
using ControllerBits = runtime::Bits;
/// Bit o set ⇔ observation o holds.
using ObservationBits = runtime::Bits;

/// One secondary controller.
struct SecondaryController {
  enum class Kind : std::uint8_t {
    Linear,  ///< u = −gain·(A x + B)
    Hold,    ///< u_r = −gain·(x_r − x_r(t_on)): keep robot r where it was when switched on
    Timer,   ///< no robot signal; only drives its timer
  };
  std::string name;
  Kind kind = Kind::Linear;
  LinearController linear;             ///< Kind::Linear
  std::uint32_t robot = 0;             ///< Kind::Hold
  double gain = 1.0;                   ///< Kind::Hold
  std::optional<std::uint32_t> timer;  ///< virtual timer driven while active
};

/// Cyclic formation controller for `robots` with target offsets (relative positions;
/// any common translation is free): rows of robot a are x_a − x_{a+1} − (o_a − o_{a+1}),
/// indices cyclic, so the zero set is exactly {x_a = c + o_a}. Throws InvalidArgument.
LinearController formation_controller(std::string name, std::size_t m,
                                      const std::vector<std::uint32_t>& robots,
                                      const std::vector<Eigen::Vector2d>& offsets, double gain);
/// Regulation of one robot to a point: rows x_r − p (paper's p_St4, errata E15).
LinearController stall_controller(std::string name, std::size_t m, std::uint32_t robot,
                                  const Eigen::Vector2d& point, double gain);

/// The secondary controllers of one task, indexed by bit, plus the number of timers.
class SecondaryBank {
 public:
  explicit SecondaryBank(std::size_t robots) : robots_(robots) {}
  std::size_t robots() const { return robots_; }
  std::size_t timers() const { return timers_; }
  std::size_t size() const { return controllers_.size(); }
  const SecondaryController& operator[](std::size_t c) const { return controllers_[c]; }

  /// Adds a controller; returns its bit index. Throws InvalidArgument on size mismatch
  /// or more than 64 controllers. A controller with `timer` set must name an existing
  /// timer (add_timer).
  std::uint32_t add(SecondaryController controller);
  std::uint32_t add_linear(LinearController linear);
  /// Adds a virtual timer state, returns its index (position 2m + index in the state).
  std::uint32_t add_timer();

  /// Records hold points for controllers switched on at state x (call at each switch).
  void on_switch(ControllerBits before, ControllerBits after, const Eigen::VectorXd& x);
  /// u2 for the robot coordinates: Σ over active controllers (size 2m).
  Eigen::VectorXd signal(const Eigen::VectorXd& x, ControllerBits active) const;
  /// The same into `u` (2m entries) without allocating, from the first 2m entries of `x`;
  /// `ax` is scratch of 2m entries.  Bit for bit the same as signal().
  void signal(const double* x, ControllerBits active, double* u, double* ax) const;
  /// ẋ of the timers: 1 for a timer whose controller is active, else 0 (size T).
  Eigen::VectorXd timer_rates(ControllerBits active) const;
  /// The same into `rates` (T entries) without allocating.
  void timer_rates(ControllerBits active, double* rates) const;

 private:
  std::size_t robots_;
  std::size_t timers_ = 0;
  std::vector<SecondaryController> controllers_;
  std::vector<Eigen::Vector2d> hold_point_;
  /// Per timer, the controllers that drive it (timer k runs while any of them is active).
  std::vector<ControllerBits> timer_drivers_;
};

}  // namespace ltlc::control
