// The two-link plan's torque laws: feedforward, and eq. (15) joint by joint.
#include "flexarm/simulation/two_link_laws.hpp"

#include <cmath>
#include <string>

#include "flexarm/error.hpp"

namespace flexarm::simulation {

TwoLinkTorqueLaw two_link_feedforward_law(const two_link::TwoLinkPlan<double>& plan) {
  return [plan](double t, const two_link::TwoLinkState<double>&) -> Eigen::Vector2d { return plan.evaluate(t).torque; };
}

TwoLinkTorqueLaw two_link_pd_feedforward_law(const two_link::TwoLinkPlan<double>& plan,
                                             const two_link::TwoLinkModel<double>& plant, const Eigen::Vector2d& kp,
                                             const Eigen::Vector2d& kd) {
  for (int j = 0; j < 2; ++j) {
    const std::string index = "[" + std::to_string(j + 1) + "]";
    detail::require(std::isfinite(kp(j)) && kp(j) > 0, "kp" + index, kp(j), "a finite value > 0");
    detail::require(std::isfinite(kd(j)) && kd(j) > 0, "kd" + index, kd(j), "a finite value > 0");
  }
  return [plan, gains = Eigen::VectorXd(plant.input_gains()), kp, kd](
             double t, const two_link::TwoLinkState<double>& state) -> Eigen::Vector2d {
    const auto reference = plan.evaluate(t);
    const Eigen::Vector2d desired(reference.angles(0), reference.elbow_clamped_angle);
    const Eigen::Vector2d desired_rate(reference.angle_rates(0), reference.elbow_clamped_angle_rate);
    const Eigen::Vector2d measured(state.angles(0), state.angles(1) + gains.dot(state.deflection));
    const Eigen::Vector2d measured_rate(state.angle_rates(0), state.angle_rates(1) + gains.dot(state.deflection_rate));
    return reference.torque + kp.cwiseProduct(desired - measured) + kd.cwiseProduct(desired_rate - measured_rate);
  };
}

}  // namespace flexarm::simulation
