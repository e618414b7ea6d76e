// The design output of eqs. (6)-(9) and (14): closed form against the Vandermonde system, the transfer-function
// identity, the remark's recursion, and the damped coefficients against the operator-form plan.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <complex>
#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>

using flexarm::ModalModel;
using Wide = boost::multiprecision::cpp_bin_float_50;

namespace {
const ModalModel<double>& paper_model(int modes) {
  static const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 8);
  static std::vector<ModalModel<double>> truncated;
  if (truncated.empty())
    for (int n = 1; n <= 8; ++n) truncated.push_back(model.truncated(n));
  return truncated.at(static_cast<std::size_t>(modes - 1));
}
}  // namespace

TEST_CASE("eq. (8) solves the Vandermonde system (7)", "[design_output]") {
  for (int n = 1; n <= 6; ++n) {
    const auto& model = paper_model(n);
    const auto design = flexarm::design_output(model);
    // The reference solves (7) in 50 digits: V is ill-conditioned (omega^2 spans decades) but exact data stays exact.
    using WideMatrix = Eigen::Matrix<Wide, Eigen::Dynamic, Eigen::Dynamic>;
    using WideVector = Eigen::Matrix<Wide, Eigen::Dynamic, 1>;
    WideMatrix system(n, n);
    for (int row = 0; row < n; ++row)
      for (int col = 0; col < n; ++col)
        system(row, col) = boost::multiprecision::pow(Wide(model.frequencies()(col)), 2 * row) * Wide(model.input_gains()(col));
    WideVector rhs = WideVector::Zero(n);
    rhs(0) = Wide(-1) / Wide(model.total_inertia());
    const WideVector reference = system.fullPivLu().solve(rhs);
    for (int i = 0; i < n; ++i) {
      INFO("n_e = " << n << ", i = " << i + 1);
      // 1e-13 relative: eq. (8) is a product of n well-conditioned ratios.
      CHECK(design.deflection_weights(i) == Approx(static_cast<double>(reference(i))).epsilon(1e-13));
    }
  }
}

TEST_CASE("the design output has no zeros: y(s)/tau(s) = K / (s^2 prod(s^2 + omega^2)), eq. (9)", "[design_output]") {
  const auto& model = paper_model(5);
  const auto design = flexarm::design_output(model);
  using Complex = std::complex<double>;
  for (const Complex s : {Complex(0.3, 1.0), Complex(-2.0, 40.0), Complex(10.0, -3.0), Complex(0.0, 100.0)}) {
    Complex lhs = 1.0 / (model.total_inertia() * s * s), rhs = design.gain / (s * s);
    for (int i = 0; i < model.modes(); ++i) {
      const double omega = model.frequencies()(i);
      lhs += design.deflection_weights(i) * model.input_gains()(i) / (s * s + omega * omega);
      rhs /= s * s + omega * omega;
    }
    // eq. (9) as complex sums of 5 partial fractions against the product: their cancellation leaves ~1e-12 of |rhs|
    CHECK(std::abs(lhs - rhs) < 1e-11 * std::abs(rhs));
  }
  double product = 1;
  for (int i = 0; i < model.modes(); ++i) product *= model.frequencies()(i) * model.frequencies()(i);
  // a product of 10 squares over J: a few ulps
  CHECK(design.gain == Approx(product / model.total_inertia()).epsilon(1e-14));
  // The torque enters y'' with weight 1/J + sum c_i phi_i'(0) = 0, the first row of eq. (7).
  CHECK(std::abs(1 / model.total_inertia() + design.deflection_weights.dot(model.input_gains())) < 1e-13);
}

TEST_CASE("the remark's recursion c_i^(k+1) = c_i^(k) omega_(k+1)^2 / (omega_(k+1)^2 - omega_i^2)", "[design_output]") {
  for (int k = 1; k < 8; ++k) {
    const auto fewer = flexarm::design_output(paper_model(k));
    const auto more = flexarm::design_output(paper_model(k + 1));
    const auto& omega = paper_model(k + 1).frequencies();
    for (int i = 0; i < k; ++i)
      CHECK(flexarm::next_output_coefficient(fewer.deflection_weights(i), omega(i), omega(k)) ==
            // one added mode by the recurrence against eq. (8) in full: well-conditioned ratios, 1e-13 as above
            Approx(more.deflection_weights(i)).epsilon(1e-13));
  }
  // The low coefficients converge as modes are added (the remark's observation): each added mode k changes c_1 by
  // the factor 1 / (1 - (omega_1 / omega_k)^2), and the increments shrink as omega_k grows.
  double previous_change = INFINITY;
  for (int k = 2; k <= 8; ++k) {
    const double change = std::abs(flexarm::design_output(paper_model(k)).deflection_weights(0) /
                                   flexarm::design_output(paper_model(k - 1)).deflection_weights(0) - 1);
    CHECK(change < previous_change);
    previous_change = change;
  }
  CHECK(previous_change < 1e-2);  // the first weight settles as modes are added: below 1 % from 7 to 8 modes
}

TEST_CASE("damped design output (eq. (14)): closed form against the transfer function and the plan", "[design_output]") {
  const Eigen::Vector3d damping(0.02, 0.05, 0.1);
  const auto model = paper_model(3).with_damping(damping);
  const auto design = flexarm::design_output(model);
  // a closed-form sum of three ratios: a few ulps
  CHECK(design.angle_rate_weight == Approx(-2 * (damping.array() / model.frequencies().array()).sum()).epsilon(1e-14));
  using Complex = std::complex<double>;
  for (const Complex s : {Complex(0.3, 1.0), Complex(-2.0, 40.0), Complex(10.0, -3.0)}) {
    Complex lhs = (1.0 + design.angle_rate_weight * s) / (model.total_inertia() * s * s), rhs = design.gain / (s * s);
    for (int i = 0; i < 3; ++i) {
      const double omega = model.frequencies()(i);
      const Complex q = s * s + 2 * damping(i) * omega * s + omega * omega;
      lhs += (design.deflection_weights(i) + design.deflection_rate_weights(i) * s) * model.input_gains()(i) / q;
      rhs /= q;
    }
    // eq. (14)'s partial fractions against the damped product, as for eq. (9) above
    CHECK(std::abs(lhs - rhs) < 1e-11 * std::abs(rhs));
  }
  // Along the damped plan (operator form with damped factors) the output (14) reproduces y_d.
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0.0, 1.5, 2.0});
  auto sample = plan.make_sample();
  double worst_output = 0, worst_modes = 0;
  for (int k = 0; k <= 1000; ++k) {
    plan.evaluate(2.0 * k / 1000, sample);
    worst_output = std::max(worst_output, std::abs(design.output(sample.angle, sample.deflection, sample.angle_rate,
                                                                 sample.deflection_rate) - sample.output));
    for (int i = 0; i < 3; ++i) {
      const double omega = model.frequencies()(i);
      worst_modes = std::max(worst_modes, std::abs(sample.deflection_acceleration(i) +
                                                   2 * damping(i) * omega * sample.deflection_rate(i) +
                                                   omega * omega * sample.deflection(i) -
                                                   model.input_gains()(i) * sample.torque));
    }
  }
  // rad, y_d = O(1): the plan's tables to ~1e3 ulps; the mode equations from three rows fitted apart, as in
  // test_planner's 1e-9 relative
  CHECK(worst_output < 1e-12);
  CHECK(worst_modes < 1e-9 * plan.peak_torque() * model.input_gains().maxCoeff());
}
