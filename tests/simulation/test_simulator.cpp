// The simulator against closed-form solutions of eqs. (2)-(3): independent of the planner and of the beam modes.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/simulation/simulator.hpp>

using flexarm::ArmState;
using flexarm::ModalModel;
using namespace flexarm::simulation;

namespace {

// Identified data of the kind the paper's second remark allows (three modes, the paper's frequencies).
ModalModel<double> identified_plant(bool damped = false, bool tips = true) {
  Eigen::VectorXd omega(3), gains(3), tip(3), zeta(3);
  const double two_pi = 2 * M_PI;
  omega << two_pi * 4.0524, two_pi * 12.3440, two_pi * 22.8727;
  gains << 2.1, -1.7, 1.4;
  tip << -0.9, 0.6, -0.4;
  zeta << 0.02, 0.05, 0.1;
  return ModalModel<double>(0.4, omega, gains, tips ? std::optional<Eigen::VectorXd>(tip) : std::nullopt,
                            damped ? std::optional<Eigen::VectorXd>(zeta) : std::nullopt);
}

}  // namespace

TEST_CASE("constant torque: theta = tau t^2 / 2J, delta_i = phi_i'(0) tau (1 - cos w_i t) / w_i^2") {
  const auto plant = identified_plant();
  const double tau = 0.7, J = plant.total_inertia();
  const auto times = uniform_times(0, 2, 2000);
  const Method method = GENERATE(Method::bdf, Method::adams);
  SimulationOptions options;
  options.method = method;
  const auto result = simulate(plant, [tau](double, const ArmState<double>&) { return tau; }, {}, times, options);
  REQUIRE(result.samples.size() == times.size());

  double angle_error = 0, angle_peak = 0, deflection_error = 0, deflection_peak = 0, rate_error = 0, rate_peak = 0;
  double clamped_error = 0, tip_error = 0;
  for (const auto& s : result.samples) {
    const double t = s.time;
    angle_error = std::max(angle_error, std::abs(s.angle - tau * t * t / (2 * J)));
    angle_error = std::max(angle_error, std::abs(s.angle_rate - tau * t / J) * 1.0);  // [rad/s] over 1 s
    angle_peak = std::max(angle_peak, std::abs(s.angle));
    Eigen::VectorXd exact(3), exact_rate(3);
    for (int i = 0; i < 3; ++i) {
      const double w = plant.frequencies()(i), g = plant.input_gains()(i);
      exact(i) = g * tau * (1 - std::cos(w * t)) / (w * w);
      exact_rate(i) = g * tau * std::sin(w * t) / w;
    }
    deflection_error = std::max(deflection_error, (s.deflection - exact).cwiseAbs().maxCoeff());
    deflection_peak = std::max(deflection_peak, exact.cwiseAbs().maxCoeff());
    rate_error = std::max(rate_error, (s.deflection_rate - exact_rate).cwiseAbs().maxCoeff());
    rate_peak = std::max(rate_peak, exact_rate.cwiseAbs().maxCoeff());
    // eqs. (4), (5) from the sampled state
    clamped_error = std::max(clamped_error, std::abs(s.clamped_angle - (s.angle + plant.input_gains().dot(s.deflection))));
    tip_error = std::max(tip_error, std::abs(s.tip_angle_rate - (s.angle_rate + plant.tip_gains().dot(s.deflection_rate))));
    CHECK(s.torque == tau);
  }
  INFO("method " << (method == Method::bdf ? "BDF" : "Adams") << ", steps " << result.statistics.steps);
  INFO("relative errors: angle " << angle_error / angle_peak << ", deflection " << deflection_error / deflection_peak
                                 << ", deflection rate " << rate_error / rate_peak);
  // rtol 1e-10 bounds the local error per step; on an undamped oscillator the global error of a multistep
  // method grows with the number of periods (here ~46 of the fastest mode). Measured at rtol 1e-10:
  // BDF 9e-8 (deflection) and 1.0e-6 (rate) of the peak, Adams 3.4e-9 and 3.8e-8 (BDF's phase error is larger).
  // The bounds are 10x the measured values; a wrong equation or a wrong sign would be off by O(1).
  const double bound = method == Method::bdf ? 1e-5 : 4e-7;
  CHECK(angle_error / angle_peak < 1e-11);  // theta'' = tau / J is integrated exactly by any order >= 2
  CHECK(deflection_error / deflection_peak < bound);
  CHECK(rate_error / rate_peak < bound);
  CHECK(clamped_error < 1e-15);
  CHECK(tip_error < 1e-13);
  CHECK(result.statistics.steps > 0);
  CHECK(result.statistics.rhs_evaluations > result.statistics.steps);
  CHECK(result.statistics.jacobian_evaluations > 0);  // the Jacobian is given to CVODE and used
}

TEST_CASE("free damped oscillation of every mode, theta at rest") {
  const auto plant = identified_plant(true);
  ArmState<double> initial;
  initial.angle = 0.3;
  initial.deflection = Eigen::Vector3d(1e-2, -5e-3, 2e-3);
  initial.deflection_rate = Eigen::Vector3d(0.1, 0.0, -0.2);
  const auto times = uniform_times(0, 3, 3000);
  const auto result = simulate(plant, [](double, const ArmState<double>&) { return 0.0; }, initial, times);

  double error = 0, peak = 0;
  for (const auto& s : result.samples) {
    // no torque: theta'' = 0 is integrated exactly, up to the rounding of 0.3 rad over the steps
    CHECK(s.angle == Approx(0.3).margin(1e-14));
    CHECK(std::abs(s.angle_rate) < 1e-14);
    for (int i = 0; i < 3; ++i) {
      const double w = plant.frequencies()(i), z = plant.damping()(i), wd = w * std::sqrt(1 - z * z);
      const double d0 = initial.deflection(i), v0 = initial.deflection_rate(i);
      // delta = e^{-z w t} (d0 cos wd t + (v0 + z w d0) / wd sin wd t)
      const double decay = std::exp(-z * w * s.time);
      const double exact = decay * (d0 * std::cos(wd * s.time) + (v0 + z * w * d0) / wd * std::sin(wd * s.time));
      error = std::max(error, std::abs(s.deflection(i) - exact));
      peak = std::max(peak, std::abs(exact));
    }
  }
  INFO("relative error " << error / peak << ", steps " << result.statistics.steps);
  CHECK(error / peak < 1e-7);  // same reasoning as for the constant torque
  // Damping only removes energy.
  for (std::size_t k = 1; k < result.samples.size(); ++k) {
    const auto& a = result.samples[k - 1];
    const auto& b = result.samples[k];
    CHECK(vibration_energy(plant, b.deflection, b.deflection_rate) <=
          // (CVODE's per-step relative error, rtol 1e-10, with 10x room)
          vibration_energy(plant, a.deflection, a.deflection_rate) * (1 + 1e-9));
  }
}

TEST_CASE("state feedback on theta: J theta'' = -k theta - c theta' is a damped oscillator") {
  // theta does not feel delta in eqs. (2)-(3), so a law of theta alone gives a closed form; it exercises the
  // state-dependent path of the right-hand side and the differenced part of the Jacobian.
  const auto plant = identified_plant();
  const double J = plant.total_inertia(), k = 16 * J, c = 2 * 0.3 * 4 * J;  // w_n = 4 rad/s, zeta = 0.3
  ArmState<double> initial;
  initial.angle = 1.0;
  const auto times = uniform_times(0, 5, 500);
  const auto law = [k, c](double, const ArmState<double>& x) { return -k * x.angle - c * x.angle_rate; };
  const auto result = simulate(plant, law, initial, times);
  const double wn = 4, z = 0.3, wd = wn * std::sqrt(1 - z * z);
  double error = 0;
  for (const auto& s : result.samples) {
    const double exact = std::exp(-z * wn * s.time) * (std::cos(wd * s.time) + z * wn / wd * std::sin(wd * s.time));
    error = std::max(error, std::abs(s.angle - exact));
    // the law's own arithmetic on the sampled state: an ulp or two
    CHECK(s.torque == Approx(-k * s.angle - c * s.angle_rate).epsilon(1e-14).margin(1e-15));
  }
  INFO("error " << error);
  CHECK(error < 1e-8);  // rad, of a unit start: rtol 1e-10 over ~3 periods, with room
}

TEST_CASE("torque saturation clips |tau| to the limit") {
  const auto plant = identified_plant();
  SimulationOptions options;
  options.torque_limit = 0.25;
  const auto times = uniform_times(0, 1, 100);
  const auto result = simulate(plant, [](double t, const ArmState<double>&) { return t < 0.5 ? 3.0 : -0.1; }, {}, times,
                               [&] { auto o = options; o.breakpoints = {0.5}; return o; }());
  const double J = plant.total_inertia();
  for (const auto& s : result.samples) {
    if (s.time < 0.5) {
      CHECK(s.torque == 0.25);
      CHECK(s.torque_saturated);
      // theta'' = tau / J integrated exactly by any order >= 2: CVODE's rtol 1e-10, with room
      CHECK(s.angle == Approx(0.25 * s.time * s.time / (2 * J)).epsilon(1e-8).margin(1e-14));
    } else {
      CHECK(s.torque == -0.1);
      CHECK_FALSE(s.torque_saturated);
    }
  }
  CHECK(result.saturated_samples == 50);
}

TEST_CASE("a breakpoint at a torque step keeps the piecewise closed form") {
  const auto plant = identified_plant();
  const double J = plant.total_inertia(), t_step = 0.6180339887;
  const auto law = [t_step](double t, const ArmState<double>&) { return t < t_step ? 1.0 : 0.0; };
  const auto times = uniform_times(0, 1.5, 150);
  auto check_run = [&](const SimulationOptions& options) {
    const auto result = simulate(plant, law, {}, times, options);
    double error = 0;
    for (const auto& s : result.samples) {
      const double t = s.time;
      const double exact = t < t_step ? t * t / (2 * J) : t_step * t_step / (2 * J) + t_step / J * (t - t_step);
      error = std::max(error, std::abs(s.angle - exact));
    }
    return std::make_pair(error, result.statistics.steps);
  };
  SimulationOptions with_break;
  with_break.breakpoints = {t_step, -1.0, 7.0};  // outside the span: ignored
  const auto [error, steps] = check_run(with_break);
  const auto [error_across, steps_across] = check_run({});
  INFO("with the breakpoint: error " << error << " in " << steps << " steps; stepping across: " << error_across
                                     << " in " << steps_across << " steps");
  CHECK(error < 1e-10);  // rad: with a stop at the step each part is integrated exactly but for rtol 1e-10
  CHECK(steps < steps_across);  // CVODE does not have to find the kink by rejecting steps
}

TEST_CASE("breakpoints a rounding error from a sample time, an end or each other") {
  const auto plant = identified_plant();
  const double J = plant.total_inertia(), t_step = 0.6;
  const auto law = [t_step](double t, const ArmState<double>&) { return t < t_step ? 1.0 : 0.0; };
  const auto times = uniform_times(0, 1.5, 150);  // times[60] == 0.6 exactly
  const double below = std::nextafter(t_step, 0.0), above = std::nextafter(t_step, 1.0);
  const double last = std::nextafter(1.5, 0.0);
  for (const auto& breakpoints : std::vector<std::vector<double>>{
           {below}, {above}, {below, t_step, above}, {times[1], std::nextafter(times[1], 1.0)}, {last}}) {
    SimulationOptions options;
    options.breakpoints = breakpoints;
    options.breakpoints.push_back(t_step);
    const auto result = simulate(plant, law, {}, times, options);
    REQUIRE(result.samples.size() == times.size());
    double error = 0;
    for (const auto& s : result.samples) {
      const double t = s.time;
      const double exact = t < t_step ? t * t / (2 * J) : t_step * t_step / (2 * J) + t_step / J * (t - t_step);
      error = std::max(error, std::abs(s.angle - exact));
    }
    INFO("breakpoints " << breakpoints.front() << " ...: error " << error);
    CHECK(error < 1e-10);  // as with the breakpoint alone: a stop moved by 16 rounding errors changes nothing
  }
}

TEST_CASE("outputs: one sample gives the initial state, and no tip gains give a NaN tip angle") {
  const auto plant = identified_plant(false, false);
  ArmState<double> initial;
  initial.angle = 0.1;
  initial.deflection = Eigen::Vector3d(1e-3, 0, 0);
  const auto result = simulate(plant, [](double, const ArmState<double>&) { return 0.5; }, initial, {2.0});
  REQUIRE(result.samples.size() == 1);
  const auto& s = result.samples.front();
  CHECK(s.time == 2.0);
  CHECK(s.angle == 0.1);
  CHECK(s.torque == 0.5);
  // eq. (4): one product and a sum
  CHECK(s.clamped_angle == Approx(0.1 + plant.input_gains()(0) * 1e-3).epsilon(1e-15));
  CHECK(std::isnan(s.tip_angle));
  CHECK(result.statistics.steps == 0);
}

TEST_CASE("vibration energy is 1/2 sum (delta_i'^2 + w_i^2 delta_i^2)") {
  const auto plant = identified_plant();
  const Eigen::Vector3d d(1e-3, 2e-3, -1e-3), v(0.1, -0.2, 0.05);
  double expected = 0;
  for (int i = 0; i < 3; ++i)
    expected += 0.5 * (v(i) * v(i) + std::pow(plant.frequencies()(i) * d(i), 2));
  CHECK(vibration_energy(plant, d, v) == Approx(expected).epsilon(1e-14));  // the same sum in another order: a few ulps
}
