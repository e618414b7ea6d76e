/// @file
/// A plan given by its states instead of a design output, for torques whose states are not polynomial: the torque
/// steps of a digital controller (torque_steps.hpp). The Plan tabulates these states as it tabulates a profile, so
/// its evaluator, its end check and its plan table work unchanged.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "flexarm/arm_state.hpp"
#include "flexarm/design_output.hpp"
#include "flexarm/error.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/profile.hpp"

namespace flexarm {

/// `states(piece, t, out)` sets out.torque, torque_rate, angle, angle_rate, deflection and deflection_rate exactly at
/// t in [t_piece, t_piece+1] [s]; the Plan derives the rest and tabulates each piece at `degree` + 1 Lobatto nodes.
template <class Scalar = double, int Modes = Eigen::Dynamic>
struct StateHistory {
  std::vector<Scalar> breakpoints;  ///< 0 = t_0 < t_1 < ... < t_pieces = T [s]
  int degree = 1;
  std::function<void(int piece, const Scalar& t, PlanSample<Scalar, Modes>& out)> states;
};

namespace detail {

/// @throws InvalidInput for a degree beyond the evaluator's storage or breakpoints that do not start at 0 and rise.
template <class Scalar, int Modes>
void validate_state_history(const StateHistory<Scalar, Modes>& history) {
  require(history.degree >= 1 && history.degree < kMaxCoefficients, "degree", history.degree,
          "1 to " + std::to_string(kMaxCoefficients - 1));
  require(history.breakpoints.size() >= 2 && history.breakpoints.front() == 0, "breakpoints",
          history.breakpoints.empty() ? Scalar(0) : history.breakpoints.front(), "from 0, two or more");
  for (std::size_t k = 1; k < history.breakpoints.size(); ++k)
    require(history.breakpoints[k] > history.breakpoints[k - 1], "breakpoints[" + std::to_string(k + 1) + "]",
            history.breakpoints[k], "strictly increasing");
}

/// The accelerations (eqs. (2)-(3)) and the design output with its rate (eq. (6) / (14)) of a sample whose torque
/// and states are set.
template <class Scalar, int Modes>
void complete_state_sample(const ModalModel<Scalar, Modes>& model, const DesignOutput<Scalar, Modes>& design,
                           PlanSample<Scalar, Modes>& s) {
  const auto& omega = model.frequencies();
  s.angle_acceleration = s.torque / model.total_inertia();  // eq. (2)
  s.deflection_acceleration = model.input_gains() * s.torque -
                              (2 * model.damping().cwiseProduct(omega)).cwiseProduct(s.deflection_rate) -
                              omega.cwiseProduct(omega).cwiseProduct(s.deflection);  // eq. (3)
  s.output = design.output(s.angle, s.deflection, s.angle_rate, s.deflection_rate);
  s.output_rate = design.output(s.angle_rate, s.deflection_rate, s.angle_acceleration, s.deflection_acceleration);
}

}  // namespace detail
}  // namespace flexarm
