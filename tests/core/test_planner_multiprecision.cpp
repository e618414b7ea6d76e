// Accuracy where it gets hard: n_e up to 20 (degree 4 n_e + 7). The double plan must match the same plan computed
// in 50 digits; the textbook monomial/Vandermonde/Q-inverse computation fails the same check.
#include <catch2/catch.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>

#include "naive_planner.hpp"

using flexarm::ModalModel;
using Wide = boost::multiprecision::cpp_bin_float_50;

namespace {
const ModalModel<double>& many_modes() {
  static const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 20);
  return model;
}

ModalModel<Wide> widen(const ModalModel<double>& model) {
  using WideVector = Eigen::Matrix<Wide, Eigen::Dynamic, 1>;
  return ModalModel<Wide>(Wide(model.total_inertia()), model.frequencies().cast<Wide>(),
                          model.input_gains().cast<Wide>(), WideVector(model.tip_gains().cast<Wide>()),
                          WideVector(model.damping().cast<Wide>()));
}

/// max over 1000 points of |tau_double - tau_reference| / max |tau_reference|.
template <class Torque>
double torque_error(const Torque& torque, const flexarm::Plan<Wide>& reference) {
  double worst = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 2.0 * k / 1000;
    worst = std::max(worst, std::abs(torque(t) - static_cast<double>(reference.torque(Wide(t)))));
  }
  return worst / static_cast<double>(reference.peak_torque());
}
}  // namespace

TEST_CASE("double plans match a 50-digit plan to 1e-9 of the peak torque for n_e up to 20", "[planner][precision]") {
  for (int n : {1, 3, 5, 10, 15, 20}) {
    const auto model = many_modes().truncated(n);
    const int degree = flexarm::default_degree(n);
    const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 2.0},
                                                 {degree, 1});
    const auto reference = flexarm::plan_rest_to_rest(
        widen(model), flexarm::RestToRest<Wide>{Wide(0), Wide(1.5707963267948966), Wide(2)}, {degree, 1});
    const double error = torque_error([&](double t) { return plan.torque(t); }, reference);
    INFO("n_e = " << n << ", degree " << degree << ": relative torque error " << error);
    CHECK(error < 1e-9);  // 1e-9 of the peak, as test_planner holds eqs. (2)-(3)
  }
}

TEST_CASE("the naive monomial / Vandermonde / Q-inverse computation fails the same check", "[planner][precision]") {
  // At n_e = 3 it still passes (it is correct in exact arithmetic) ...
  {
    const auto model = many_modes().truncated(3);
    const auto reference = flexarm::plan_rest_to_rest(
        widen(model), flexarm::RestToRest<Wide>{Wide(0), Wide(1.5707963267948966), Wide(2)}, {19, 1});
    const flexarm::naive::NaivePlan<double> naive(model, 0, 1.5707963267948966, 2.0, 19);
    // in exact arithmetic the same torque: at n_e = 3 the Vandermonde's conditioning still leaves 5 digits
    CHECK(torque_error([&](double t) { return naive.torque(t); }, reference) < 1e-5);
  }
  // ... and by n_e = 10 cancellation in the monomials and the ill-conditioned Q leave nothing of it.
  for (int n : {10, 20}) {
    const auto model = many_modes().truncated(n);
    const int degree = flexarm::default_degree(n);
    const auto reference = flexarm::plan_rest_to_rest(
        widen(model), flexarm::RestToRest<Wide>{Wide(0), Wide(1.5707963267948966), Wide(2)}, {degree, 1});
    const flexarm::naive::NaivePlan<double> naive(model, 0, 1.5707963267948966, 2.0, degree);
    const double error = torque_error([&](double t) { return naive.torque(t); }, reference);
    INFO("naive, n_e = " << n << ": relative torque error " << error);
    CHECK(!(error < 1e-9));  // NaN counts as failing too
  }
}

TEST_CASE("the planner compiles and runs for long double and cpp_bin_float_50", "[planner][precision]") {
  const auto model = ModalModel<long double>::from_arm(flexarm::paper_arm<long double>(), 3);
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<long double>{0, 1, 2});
  auto sample = plan.make_sample();
  CHECK(plan.evaluate(1.0L, sample) == flexarm::EvalStatus::ok);
  // the symmetric move is halfway at T / 2, to the pinned angle's swing
  CHECK(std::abs(static_cast<double>(sample.angle) - 0.5) < 0.05);
  const auto wide_plan = flexarm::plan_state_to_state(widen(many_modes().truncated(2)),
                                                      {flexarm::ArmState<Wide>::rest(Wide(0), 2),
                                                      flexarm::ArmState<Wide>::rest(Wide(1), 2), Wide(2)});
  CHECK(wide_plan.degree() == 15);
}

TEST_CASE("a transfer from a vibrating state to rest matches its 50-digit plan to 1e-9 of the peak torque",
          "[planner][precision][state_to_state][slow]") {
  // The free-response profile (state_to_state_profile.hpp) in double and in 50 digits, at a short and a long T
  // (1 and 4 table pieces for n_e = 3; 2 for n_e = 6). Bound: the rest-to-rest plans' 1e-9 above.
  for (const auto& [n, T] : {std::pair{3, 0.1}, std::pair{3, 10.0}, std::pair{6, 1.0}}) {
    const auto model = many_modes().truncated(n);
    auto initial = flexarm::ArmState<double>::rest(0.1, n);
    initial.angle_rate = 0.4;
    for (int i = 0; i < n; ++i) {
      initial.deflection(i) = 2e-3 / (1 + i * i);
      initial.deflection_rate(i) = 0.05 / (1 + i);
    }
    flexarm::ArmState<Wide> wide_initial = flexarm::ArmState<Wide>::rest(Wide(0.1), n);
    wide_initial.angle_rate = Wide(initial.angle_rate);
    wide_initial.deflection = initial.deflection.cast<Wide>();
    wide_initial.deflection_rate = initial.deflection_rate.cast<Wide>();
    const auto plan =
        flexarm::plan_state_to_state(model, {initial, flexarm::ArmState<double>::rest(1.2, n), T});
    const auto reference = flexarm::plan_state_to_state(
        widen(model), {wide_initial, flexarm::ArmState<Wide>::rest(Wide(1.2), n), Wide(T)});
    double worst = 0;
    for (int k = 0; k <= 1000; ++k) {
      const double t = T * k / 1000;
      worst = std::max(worst, std::abs(plan.torque(t) - static_cast<double>(reference.torque(Wide(t)))));
    }
    const double error = worst / static_cast<double>(reference.peak_torque());
    INFO("n_e = " << n << ", T = " << T << ": relative torque error " << error);
    CHECK(error < 1e-9);  // 1e-9 of the peak, as test_planner holds eqs. (2)-(3)
  }
}
