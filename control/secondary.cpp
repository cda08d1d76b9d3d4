#include "control/secondary.h"

#include "frontend/diagnostic.h"

namespace ltlc::control {

// Note [state layout]: the paper augments the system with virtual states x_virt,
// ẋ_virt = u_virt with u_virt = 1 while "a controller on x_virt" is active (Sec. IV, end),
// and lets observers read them. We append them after the robot coordinates, so the
// navigation function, the blending and the linear controllers see exactly the first 2m
// entries and the timers never influence the motion; observers may read every entry.
// Timers are driven directly (not through β): they are bookkeeping, not motion.

LinearController formation_controller(std::string name, std::size_t m,
                                      const std::vector<std::uint32_t>& robots,
                                      const std::vector<Eigen::Vector2d>& offsets, double gain) {
  if (robots.size() < 2 || robots.size() != offsets.size()) {
    throw InvalidArgument("formation '" + name + "': need >= 2 robots and one offset each");
  }
  const auto n = static_cast<Eigen::Index>(2 * m);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd B = Eigen::VectorXd::Zero(n);
  for (std::size_t a = 0; a < robots.size(); ++a) {
    const std::uint32_t r = robots[a];
    const std::uint32_t s = robots[(a + 1) % robots.size()];
    if (r >= m) throw InvalidArgument("formation '" + name + "': robot index out of range");
    for (Eigen::Index c = 0; c < 2; ++c) {
      const Eigen::Index row = 2 * r + c;
      A(row, row) += 1.0;
      A(row, 2 * s + c) -= 1.0;
      B(row) -= offsets[a](c) - offsets[(a + 1) % robots.size()](c);
    }
  }
  return make_linear_controller(std::move(name), A, B, gain);
}

LinearController stall_controller(std::string name, std::size_t m, std::uint32_t robot,
                                  const Eigen::Vector2d& point, double gain) {
  if (robot >= m) throw InvalidArgument("stall '" + name + "': robot index out of range");
  const auto n = static_cast<Eigen::Index>(2 * m);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd B = Eigen::VectorXd::Zero(n);
  for (Eigen::Index c = 0; c < 2; ++c) {
    A(2 * robot + c, 2 * robot + c) = 1.0;
    B(2 * robot + c) = -point(c);
  }
  return make_linear_controller(std::move(name), A, B, gain);
}

std::uint32_t SecondaryBank::add(SecondaryController controller) {
  if (controllers_.size() >= runtime::kMaxBits)
    throw InvalidArgument("at most " + std::to_string(runtime::kMaxBits) +
                          " secondary controllers");
  const auto n = static_cast<Eigen::Index>(2 * robots_);
  if (controller.kind == SecondaryController::Kind::Linear &&
      (controller.linear.A.rows() != n || controller.linear.A.cols() != n ||
       controller.linear.B.size() != n)) {
    throw InvalidArgument("secondary controller '" + controller.name +
                          "': matrix size does not match the team");
  }
  if (controller.kind == SecondaryController::Kind::Hold && controller.robot >= robots_) {
    throw InvalidArgument("secondary controller '" + controller.name + "': no such robot");
  }
  if (controller.timer && *controller.timer >= timers_) {
    throw InvalidArgument("secondary controller '" + controller.name + "': no such timer");
  }
  if (controller.timer)
    timer_drivers_[*controller.timer] |= ControllerBits{1} << controllers_.size();
  controllers_.push_back(std::move(controller));
  hold_point_.emplace_back(Eigen::Vector2d::Zero());
  return static_cast<std::uint32_t>(controllers_.size() - 1);
}

std::uint32_t SecondaryBank::add_linear(LinearController linear) {
  SecondaryController c;
  c.name = linear.name;
  c.kind = SecondaryController::Kind::Linear;
  c.linear = std::move(linear);
  return add(std::move(c));
}

std::uint32_t SecondaryBank::add_timer() {
  timer_drivers_.push_back(ControllerBits{0});
  return static_cast<std::uint32_t>(timers_++);
}

void SecondaryBank::on_switch(ControllerBits before, ControllerBits after,
                              const Eigen::VectorXd& x) {
  const ControllerBits on = after & ~before;
  for (std::size_t c = 0; c < controllers_.size(); ++c) {
    if (((on >> c) & 1U) != 0 && controllers_[c].kind == SecondaryController::Kind::Hold) {
      hold_point_[c] = x.segment<2>(static_cast<Eigen::Index>(2 * controllers_[c].robot));
    }
  }
}

Eigen::VectorXd SecondaryBank::signal(const Eigen::VectorXd& x, ControllerBits active) const {
  const auto n = static_cast<Eigen::Index>(2 * robots_);
  Eigen::VectorXd u(n);
  Eigen::VectorXd ax(n);
  signal(x.data(), active, u.data(), ax.data());
  return u;
}

// The closed loop's right-hand side calls this form at every evaluation: the three
// vectors the other form allocates were a few per cent of a run.
void SecondaryBank::signal(const double* x, ControllerBits active, double* u_out,
                           double* ax) const {
  const auto n = static_cast<Eigen::Index>(2 * robots_);
  Eigen::Map<Eigen::VectorXd> u(u_out, n);
  const Eigen::Map<const Eigen::VectorXd> xr(x, n);
  u.setZero();
  for (std::size_t c = 0; c < controllers_.size(); ++c) {
    if (!active.test(c)) continue;
    const SecondaryController& s = controllers_[c];
    switch (s.kind) {
      case SecondaryController::Kind::Linear:
        runtime::add_linear_law(s.linear.terms.data(), s.linear.terms.size(),
                                s.linear.offsets.data(), s.linear.offsets.size(), s.linear.gain, x,
                                u_out, ax, static_cast<std::size_t>(n));
        break;
      case SecondaryController::Kind::Hold: {
        const auto r = static_cast<Eigen::Index>(2 * s.robot);
        u.segment<2>(r) -= s.gain * (xr.segment<2>(r) - hold_point_[c]);
        break;
      }
      case SecondaryController::Kind::Timer:
        break;
    }
  }
}

void SecondaryBank::timer_rates(ControllerBits active, double* rates) const {
  runtime::timer_rates(timer_drivers_.data(), timers_, active, rates);
}

Eigen::VectorXd SecondaryBank::timer_rates(ControllerBits active) const {
  Eigen::VectorXd r(static_cast<Eigen::Index>(timers_));
  timer_rates(active, r.data());
  return r;
}

}  // namespace ltlc::control
