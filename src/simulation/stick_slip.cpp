// Stick and slip of the joint's friction on the CVODE plant: each mode is smooth, and its end is a root CVODE finds.
#include "stick_slip.hpp"

#include <cmath>
#include <limits>

namespace flexarm::simulation::internal {
namespace {

/// The rate [rad/s] below which a joint outside a slide is at rest: the simulator's default absolute tolerance
/// (SimulationOptions, 1e-12), below which CVODE does not resolve a rate anyway.
constexpr double kRestRate = 1e-12;

}  // namespace

StickSlip::StickSlip(const ModalModel<double>& model)
    : friction_(model.friction()),
      n_(model.modes()),
      gains_(model.input_gains()),
      stiffness_(model.frequencies().array().square()),
      damping_(2.0 * model.damping().array() * model.frequencies().array()),
      mobility_(1.0 / model.total_inertia() + model.input_gains().squaredNorm()) {}

double StickSlip::rate(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return x(n_ + 1) + gains_.dot(x.tail(n_));
}

double StickSlip::holding_torque(const Eigen::Ref<const Eigen::VectorXd>& x, double applied) const {
  const double pull = gains_.dot((damping_ * x.tail(n_).array() + stiffness_ * x.segment(1, n_).array()).matrix());
  return applied - pull / mobility_;
}

double StickSlip::torque(const Eigen::Ref<const Eigen::VectorXd>& x, double applied) const {
  const double v = rate(x);
  if (mode_ == Mode::stuck) return holding_torque(x, applied);
  if (mode_ == Mode::smooth) return friction_.viscous() * v;
  // The law of JointFriction::sliding_torque in the mode's own direction, also where v is 0 or has just crossed
  // it (the crossing is the event that ends the mode, not yet located): there at the smallest rate of that sign,
  // the dry part F_s, with the viscous part b v as it is.
  const double direction = mode_ == Mode::forward ? 1.0 : -1.0;
  const double along = v * direction > 0 ? v : direction * std::numeric_limits<double>::min();
  return friction_.sliding_torque(along) + friction_.viscous() * (v - along);
}

double StickSlip::margin(const Eigen::Ref<const Eigen::VectorXd>& x, double applied) const {
  switch (mode_) {
    case Mode::forward: return rate(x);
    case Mode::backward: return -rate(x);
    case Mode::stuck: return friction_.static_friction() - std::abs(holding_torque(x, applied));
    case Mode::smooth: break;
  }
  return 1;
}

bool StickSlip::settle(Eigen::Ref<Eigen::VectorXd> x, bool at_root) const {
  if (!has_events()) return false;
  const double v = rate(x);
  // Stuck, the rate drifts by the integrator's rounding only; a root ends a slide at v = 0 or a stick. A rate
  // within kRestRate is rest: a plan's start evaluates to a rate of a few rounding errors (1e-16 rad/s), which
  // must not set the joint sliding.
  const bool resting = at_root || mode_ == Mode::stuck || std::abs(v) <= kRestRate;
  if (resting) x(n_ + 1) -= v;
  return resting;
}

void StickSlip::choose(const Eigen::Ref<const Eigen::VectorXd>& x, double applied, bool resting, bool at_root) {
  if (!has_events()) {
    mode_ = Mode::smooth;
    return;
  }
  if (!resting) {
    mode_ = rate(x) > 0 ? Mode::forward : Mode::backward;
    return;
  }
  const double holding = holding_torque(x, applied);
  // Breakaway at |holding| = F_s (a stick's root), or more than stiction holds at rest: the joint slides the way
  // the net torque pushes it.
  const bool breaks_away = (at_root && mode_ == Mode::stuck) || std::abs(holding) > friction_.static_friction();
  if (!breaks_away)
    mode_ = Mode::stuck;
  else
    mode_ = holding > 0 ? Mode::forward : Mode::backward;
}

}  // namespace flexarm::simulation::internal
