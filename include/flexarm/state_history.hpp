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
#include "flexarm/chebyshev.hpp"
#include "flexarm/design_output.hpp"
#include "flexarm/error.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/plan_rows.hpp"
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

/// Samples the history's states at each piece's Lobatto nodes, with what follows from them, into `coefficients`
/// (a Plan's table: rows as plan_layout.hpp, degree + 1 Chebyshev columns a piece; the rows combined from others
/// zero, for the Plan to form). `s` is a sized scratch sample.
template <class Scalar, int Modes, class Table>
void tabulate_history(const ModalModel<Scalar, Modes>& model, const DesignOutput<Scalar, Modes>& design,
                      const StateHistory<Scalar, Modes>& history, PlanSample<Scalar, Modes>& s, Table& coefficients) {
  const int degree = history.degree;
  const PlanLayout rows = transform_layout(model.modes()), table_rows{model.modes()};  // theta_m rows: the Plan's
  const auto& breakpoints = history.breakpoints;
  const Eigen::Index piece_count = static_cast<Eigen::Index>(breakpoints.size()) - 1;
  constexpr int kRows = Modes == Eigen::Dynamic ? Eigen::Dynamic : transform_layout(Modes).rows();
  using Values = Eigen::Matrix<Scalar, kRows, Eigen::Dynamic>;
  coefficients.resize(table_rows.rows(), piece_count * (degree + 1));
  Values values = Values::Zero(rows.rows(), degree + 1);
  for (Eigen::Index piece = 0; piece < piece_count; ++piece) {
    const Scalar left = breakpoints[static_cast<std::size_t>(piece)];
    const Scalar width = breakpoints[static_cast<std::size_t>(piece) + 1] - left;
    for (int j = 0; j <= degree; ++j) {
      history.states(static_cast<int>(piece), left + width * lobatto_node<Scalar>(j, degree), s);
      complete_state_sample(model, design, s);
      store_sample(s, values.col(j), rows);
    }
    copy_rows(rows, chebyshev_from_lobatto<Scalar, kRows>(values), table_rows,
              coefficients.middleCols(piece * (degree + 1), degree + 1));
  }
}

}  // namespace detail
}  // namespace flexarm
