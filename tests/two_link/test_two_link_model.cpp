// The two-link model (T1)-(T6) of docs/two_link.md and its CVODE simulator, against independent references: the
// energy, a finite-element model of the whole linearised structure, and the one-link model of eqs. (2)-(3).
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/simulation/simulator.hpp>
#include <flexarm/simulation/two_link_simulator.hpp>
#include <flexarm/two_link/model.hpp>

using flexarm::two_link::laboratory_two_link_arm;
using flexarm::two_link::TwoLinkModel;
using flexarm::two_link::TwoLinkState;
using namespace flexarm::simulation;

namespace {

// Hermite cubic beam elements (independent of the beam modes): the forearm's absolute transverse displacement W and
// slope W' at N + 1 nodes, the upper arm's rotation theta1 rigid, the elbow's node tied to it, W(0) = l1 cos(theta2)
// theta1, the forearm's axial translation l1 sin(theta2) theta1 rigid. Returns the structure's nonzero frequencies.
Eigen::VectorXd finite_element_frequencies(const flexarm::two_link::TwoLinkParameters<double>& arm, double theta2,
                                           int elements) {
  const auto& forearm = arm.forearm();
  const double l1 = arm.upper_arm_length(), l2 = forearm.length(), rho = forearm.linear_density();
  const double ei = forearm.flexural_rigidity(), h = l2 / elements;
  const int beam_dofs = 2 * (elements + 1);
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(beam_dofs + 1, beam_dofs + 1), stiffness = mass;
  Eigen::Matrix4d element_mass, element_stiffness;
  element_mass << 156, 22 * h, 54, -13 * h, 22 * h, 4 * h * h, 13 * h, -3 * h * h, 54, 13 * h, 156, -22 * h, -13 * h,
      -3 * h * h, -22 * h, 4 * h * h;
  element_mass *= rho * h / 420;
  element_stiffness << 12, 6 * h, -12, 6 * h, 6 * h, 4 * h * h, -6 * h, 2 * h * h, -12, -6 * h, 12, -6 * h, 6 * h,
      2 * h * h, -6 * h, 4 * h * h;
  element_stiffness *= ei / (h * h * h);
  for (int e = 0; e < elements; ++e) {
    mass.block(1 + 2 * e, 1 + 2 * e, 4, 4) += element_mass;
    stiffness.block(1 + 2 * e, 1 + 2 * e, 4, 4) += element_stiffness;
  }
  const double forearm_mass = rho * l2 + forearm.payload_mass(), axial = l1 * std::sin(theta2);
  mass(0, 0) += arm.upper_arm_inertia() + arm.elbow_mass() * l1 * l1 + forearm_mass * axial * axial;
  mass(2, 2) += forearm.hub_inertia() + forearm.rotor_inertia();  // the hub turns with the beam's base
  mass(beam_dofs - 1, beam_dofs - 1) += forearm.payload_mass();
  mass(beam_dofs, beam_dofs) += forearm.payload_inertia();
  // Reduce by the elbow's tie W(0) = l1 cos(theta2) theta1: columns (theta1, W'(0), W_1, ...).
  Eigen::MatrixXd tie = Eigen::MatrixXd::Zero(beam_dofs + 1, beam_dofs);
  tie(0, 0) = 1;
  tie(1, 0) = l1 * std::cos(theta2);
  tie.bottomRightCorner(beam_dofs - 1, beam_dofs - 1).setIdentity();
  const Eigen::MatrixXd reduced_mass = tie.transpose() * mass * tie,
                        reduced_stiffness = tie.transpose() * stiffness * tie;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(reduced_stiffness, reduced_mass);
  const Eigen::VectorXd squares = solver.eigenvalues();
  return squares.tail(squares.size() - 2).cwiseMax(0).cwiseSqrt();  // the two rigid rotations have omega = 0
}

// The nonzero frequencies of (T5) linearised at rest at elbow angle theta2: M(q*) q'' + K q = 0.
Eigen::VectorXd model_frequencies(const TwoLinkModel<double>& model, double theta2) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.size());
  q(1) = theta2;
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(model.size(), model.size());
  stiffness.bottomRightCorner(model.modes(), model.modes()) =
      model.frequencies().array().square().matrix().asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(stiffness, model.mass_matrix(q));
  const Eigen::VectorXd squares = solver.eigenvalues();
  return squares.tail(model.modes()).cwiseSqrt();
}

}  // namespace

TEST_CASE("two-link model: the hub-pinned modes carry no angular momentum about the elbow, M is symmetric positive") {
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 6);
  // w_i = 0 is the modes' orthogonality to the rigid rotation; its closed form cancels to rounding of its terms
  // (J2 phi'(0) ~ 0.3 x 50 at mode 6): 1e-12 of them.
  for (int i = 0; i < model.modes(); ++i)
    CHECK(std::abs(model.angular_momenta()(i)) < 1e-12 * model.forearm_inertia() * model.input_gains()(i));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.size());
  q << 0.3, 1.9, 0.01, -0.002, 0.001, 0, 0, 0;
  const Eigen::MatrixXd m = model.mass_matrix(q);
  CHECK((m - m.transpose()).norm() == 0);
  CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff() > 0);
}

TEST_CASE("two-link model: c(q, q') is M'(q) q' - dT/dq, by central differences of the kinetic energy") {
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 3);
  Eigen::VectorXd q(5), qdot(5);
  q << 0.4, 1.1, 0.004, -0.001, 0.0003;
  qdot << 1.5, -2.5, 0.1, 0.3, -0.2;
  const double h = 1e-6;
  Eigen::VectorXd expected(5);
  for (int j = 0; j < 5; ++j) {
    const Eigen::VectorXd step = h * Eigen::VectorXd::Unit(5, j);
    const double dT_dq = (model.kinetic_energy(q + step, qdot) - model.kinetic_energy(q - step, qdot)) / (2 * h);
    expected(j) = -dT_dq;
  }
  const Eigen::VectorXd qdot_step = h * qdot;  // M'(q) q' = d/dt M(q(t)) along q' = qdot
  expected += (model.mass_matrix(q + qdot_step) - model.mass_matrix(q - qdot_step)) / (2 * h) * qdot;
  // central differences: truncation ~h^2 |q'|^3 ~ 1e-11, rounding ~1e-16 |T| / h ~ 1e-9
  CHECK((model.velocity_terms(q, qdot) - expected).cwiseAbs().maxCoeff() < 1e-8);
}

TEST_CASE("two-link simulator: no torque, no damping: the energy T + V stays constant to 1e-10") {
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), 3);
  TwoLinkState<double> initial = TwoLinkState<double>::rest({0.2, 1.0}, 3);
  initial.angle_rates << 2.0, -3.0;
  initial.deflection << 0.003, -0.0005, 0.0001;
  initial.deflection_rate << 0.05, 0.2, -0.1;
  SimulationOptions options;
  options.method = Method::adams;      // non-stiff: Adams takes fewer, higher-order steps, each adding to the drift
  options.relative_tolerance = 1e-13;  // measured drift 1e-11 of the energy at 1e-13 (docs/two_link.md)
  options.absolute_tolerance = 1e-15;  // atol: ~1e-12 of the smallest state component (delta ~1e-4)
  const auto result = simulate_two_link(
      model, [](double, const TwoLinkState<double>&) { return Eigen::Vector2d(0, 0); }, initial,
      uniform_times(0, 2, 200), options);
  const double e0 = result.samples.front().energy;
  double drift = 0;
  for (const auto& s : result.samples) drift = std::max(drift, std::abs(s.energy - e0));
  INFO("energy " << e0 << " J, drift " << drift / e0 << ", steps " << result.statistics.steps);
  CHECK(drift < 1e-10 * e0);  // the measured 1e-11 drift, with 10x room
  // The energy is exchanged between the links and the modes, so the run is a test of the coupling: the elbow moves.
  CHECK(std::abs(result.samples.back().angles(1) - 1.0) > 0.5);
}

TEST_CASE("two-link simulator: with torques and damping, the energy changes by the power q'^T (B tau - D q')") {
  const int modes = 3;
  const Eigen::VectorXd zeta = (Eigen::VectorXd(modes) << 0.07, 0.03, 0.01).finished();
  const auto model = TwoLinkModel<double>::from_arm(laboratory_two_link_arm<double>(), modes, zeta);
  const TwoLinkTorqueLaw law = [](double t, const TwoLinkState<double>&) {
    return Eigen::Vector2d(0.8 * std::sin(2 * t), -0.3 * std::cos(5 * t));
  };
  SimulationOptions options;
  options.method = Method::adams;
  // rtol 1e-13: the power balance below is checked to 1e-8 of the energy change
  options.relative_tolerance = 1e-13;
  options.absolute_tolerance = 1e-15;
  const int intervals = 4000;  // Simpson's rule on the sampled power, h = 0.5 ms against the 3rd mode's 34 ms period
  const auto run = simulate_two_link(model, law, TwoLinkState<double>::rest({0.3, 0.5}, modes),
                                     uniform_times(0, 2, intervals), options);
  std::vector<double> power, dissipation;
  for (const auto& s : run.samples) {
    Eigen::VectorXd qdot(modes + 2);
    qdot << s.angle_rates, s.deflection_rate;
    const double damping = qdot.dot(model.elastic_and_damping_forces(Eigen::VectorXd::Zero(modes + 2), qdot));
    power.push_back(qdot.dot(model.input_matrix() * s.torque) - damping);
    dissipation.push_back(damping);
  }
  const auto simpson = [&](const std::vector<double>& f) {
    const double h = 2.0 / intervals;
    double sum = 0;
    for (std::size_t k = 0; k + 2 < f.size(); k += 2) sum += h / 3 * (f[k] + 4 * f[k + 1] + f[k + 2]);
    return sum;
  };
  const double change = run.samples.back().energy - run.samples.front().energy, work = simpson(power);
  INFO("energy change " << change << " J, work " << work << " J (difference " << change - work << "), dissipated "
                        << simpson(dissipation) << " J");
  // CVODE at rtol 1e-13 and Simpson's rule ((omega_3 h)^4 / 180 ~ 4e-7 of the oscillating part): measured 7e-10
  // of the change, checked to 1e-8.
  CHECK(std::abs(change - work) < 1e-8 * std::abs(change));
  // The check sees D: the dissipated energy is far above that tolerance.
  CHECK(simpson(dissipation) > 1e-4 * std::abs(change));
}

TEST_CASE("two-link model: the tip (T1) at the forearm's deflection w(l2) = sum phi_i(l2) delta_i of the beam modes") {
  const auto arm = laboratory_two_link_arm<double>();
  const auto model = TwoLinkModel<double>::from_arm(arm, 3);
  const flexarm::BeamModes<double> beam(arm.forearm(), 3);
  Eigen::VectorXd q(5), delta(3);
  delta << 0.01, -0.004, 0.002;
  q << 0.7, -1.2, delta;
  const double alpha = 0.7 - 1.2, w = beam.deflection(0.7, delta);  // the mode shapes evaluated at l2
  const Eigen::Vector2d expected(0.3 * std::cos(0.7) + 0.7 * std::cos(alpha) - w * std::sin(alpha),
                                 0.3 * std::sin(0.7) + 0.7 * std::sin(alpha) + w * std::cos(alpha));
  // tip_values() come from the boundary conditions, shape() from the bounded form: equal to rounding.
  CHECK((model.tip_position(q) - expected).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("two-link model linearised at a fixed elbow angle: frequencies of a finite-element model of the whole arm") {
  const auto arm = laboratory_two_link_arm<double>();
  const double theta2 = GENERATE(0.0, 1.0, 2.5);
  // 30 hub-pinned modes have converged to 1e-8 (10 modes give the same to 4e-9); the elements converge as h^4
  // (30 -> 60 elements: 16x) to ~2e-8 at 120, beyond which the rounding of the generalised eigenproblem (stiffness
  // ~EI/h^3 against masses ~rho h) grows back: measured agreement 2e-8, checked to 1e-7 (docs/two_link.md).
  const Eigen::VectorXd model = model_frequencies(TwoLinkModel<double>::from_arm(arm, 30), theta2);
  const Eigen::VectorXd fem = finite_element_frequencies(arm, theta2, 120);
  for (int i = 0; i < 3; ++i) {
    INFO("theta2 = " << theta2 << ", mode " << i + 1 << ": model " << model(i) << ", FEM " << fem(i) << " rad/s");
    // (the measured 2e-8 agreement, checked to 1e-7 as stated above)
    CHECK(std::abs(model(i) - fem(i)) < 1e-7 * fem(i));
  }
}

TEST_CASE("two-link simulator: with the upper arm held still, the forearm moves as the one-link model") {
  const auto arm = laboratory_two_link_arm<double>();
  const int modes = 3;
  const auto model = TwoLinkModel<double>::from_arm(arm, modes);
  const auto one_link = flexarm::ModalModel<double>::from_arm(arm.forearm(), modes);
  const auto elbow_torque = [](double t) { return 0.6 * std::sin(3 * t) * (1 - std::cos(5 * t)); };
  // tau1 holds theta1'' = 0: with theta1 = e1, (T5) gives e1^T M^-1 (e1 tau1 + r) = 0.
  const TwoLinkTorqueLaw law = [&](double t, const TwoLinkState<double>& state) {
    const Eigen::VectorXd q = state.positions(), qdot = state.velocities();
    const double tau2 = elbow_torque(t);
    const Eigen::VectorXd r =
        model.input_matrix().col(1) * tau2 - model.velocity_terms(q, qdot) - model.elastic_and_damping_forces(q, qdot);
    const auto lu = model.mass_matrix(q).partialPivLu();
    const Eigen::VectorXd e1 = Eigen::VectorXd::Unit(model.size(), 0);
    return Eigen::Vector2d(-lu.solve(r)(0) / lu.solve(e1)(0), tau2);
  };
  const auto times = uniform_times(0, 3, 300);
  const auto two = simulate_two_link(model, law, TwoLinkState<double>::rest({0.4, -0.2}, modes), times);
  const auto one = simulate(
      one_link, [&](double t, const flexarm::ArmState<double>&) { return elbow_torque(t); },
      flexarm::ArmState<double>::rest(-0.2, modes), times);
  double angle_error = 0, deflection_error = 0, deflection_peak = 0, shoulder_drift = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    angle_error = std::max(angle_error, std::abs(two.samples[k].angles(1) - one.samples[k].angle));
    deflection_error =
        std::max(deflection_error, (two.samples[k].deflection - one.samples[k].deflection).cwiseAbs().maxCoeff());
    deflection_peak = std::max(deflection_peak, one.samples[k].deflection.cwiseAbs().maxCoeff());
    shoulder_drift = std::max(shoulder_drift, std::abs(two.samples[k].angles(0) - 0.4));
  }
  INFO("angle " << angle_error << " rad, deflection " << deflection_error / deflection_peak << " of its peak");
  // Two CVODE runs at rtol 1e-10 of the same equations: their difference is at the integration floor, ~1e-9.
  CHECK(shoulder_drift < 1e-9);
  CHECK(angle_error < 1e-8);
  CHECK(deflection_error < 1e-7 * deflection_peak);
}
