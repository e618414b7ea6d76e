// The joint PD with feedforward, eq. (15), on plants that differ from the planning model: it brings theta_c to
// theta_f and the vibration down exponentially, at the rate the closed-loop poles predict; without feedback
// the error persists (Sect. V).
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <flexarm/arm_parameters.hpp>
#include <flexarm/beam_modes.hpp>
#include <flexarm/modal_model.hpp>
#include <flexarm/planner.hpp>
#include <flexarm/simulation/laws.hpp>
#include <flexarm/simulation/residual.hpp>
#include <flexarm/simulation/simulator.hpp>
#include <string>

using namespace flexarm;
using namespace flexarm::simulation;

namespace {

const double kFinal = M_PI / 2, kT = 2.0, kHorizon = 12.0;
// The stated gains: k_p = 5 N m/rad, k_d = 2 N m s/rad (J = 0.40 kg m^2: a rigid-joint bandwidth of ~3.5 rad/s).
const double kKp = 5.0, kKd = 2.0;

// The slowest closed-loop decay after T: -max Re(lambda) of A - b k^T, with
// k^T x = k_p theta_c + k_d theta_c' and theta_c = theta + sum phi_i'(0) delta_i of the plant, eq. (4).
double predicted_decay_rate(const ModalModel<double>& plant, double kp, double kd) {
  const int n = plant.modes(), size = 2 * (n + 1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size, size);
  A.topRightCorner(n + 1, n + 1).setIdentity();
  for (int i = 0; i < n; ++i) {
    const double w = plant.frequencies()(i);
    A(n + 2 + i, 1 + i) = -w * w;
    A(n + 2 + i, n + 2 + i) = -2 * plant.damping()(i) * w;
  }
  Eigen::VectorXd b = Eigen::VectorXd::Zero(size), k = Eigen::VectorXd::Zero(size);
  b(n + 1) = 1 / plant.total_inertia();
  b.tail(n) = plant.input_gains();
  k(0) = kp;
  k.segment(1, n) = kp * plant.input_gains();
  k(n + 1) = kd;
  k.tail(n) = kd * plant.input_gains();
  const Eigen::MatrixXd closed = A - b * k.transpose();
  return -Eigen::EigenSolver<Eigen::MatrixXd>(closed).eigenvalues().real().maxCoeff();
}

struct Decay {
  double rate = 0;         ///< fitted sigma [1/s] of |error| ~ e^{-sigma t}
  double first_window = 0;  ///< max |error| over [T, T + 2]
  double last_window = 0;   ///< max |error| over [T + 6, T + 8]
};

// Least-squares slope of log(window maxima) of `error` over 2 s windows starting every 0.5 s in [T, T + 6].
template <class Error>
Decay measure_decay(const SimulationResult& result, Error&& error) {
  auto window_max = [&](double from, double to) {
    double m = 0;
    for (const auto& s : result.samples)
      if (s.time >= from && s.time < to) m = std::max(m, error(s));
    return m;
  };
  std::vector<double> t, y;
  for (double start = kT; start <= kT + 6 + 1e-9; start += 0.5) {
    t.push_back(start + 1);
    y.push_back(std::log(window_max(start, start + 2)));
  }
  const double n = static_cast<double>(t.size());
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sy += y[i];
    stt += t[i] * t[i];
    sty += t[i] * y[i];
  }
  Decay decay;
  decay.rate = -(n * sty - st * sy) / (n * stt - st * st);
  decay.first_window = window_max(kT, kT + 2);
  decay.last_window = window_max(kT + 6, kT + 8);
  return decay;
}

struct Case {
  std::string name;
  ModalModel<double> plant;
  ArmState<double> initial;
};

}  // namespace

TEST_CASE("PD + feedforward, eq. (15): exponential convergence on a perturbed plant, feedforward alone fails") {
  const auto arm = paper_arm<double>();
  const auto model = ModalModel<double>::from_arm(arm, 3);
  const auto plan = plan_rest_to_rest(model, RestToRest<double>{0, kFinal, kT});

  ArmState<double> deflected;
  deflected.deflection = Eigen::Vector3d(5e-3, -2e-3, 1e-3);  // ~20 % of the move's peak deflection (0.023)
  const std::vector<Case> cases = {
      {"EI 10 % low", ModalModel<double>::from_arm(arm.modified([](auto& d) { d.flexural_rigidity *= 0.9; }), 3), {}},
      {"payload 20 % heavy", ModalModel<double>::from_arm(arm.modified([](auto& d) { d.payload_mass *= 1.2; }), 3), {}},
      {"initial deflection", model, deflected},
  };
  const auto& c = cases[static_cast<std::size_t>(GENERATE(0, 1, 2))];

  SimulationOptions options;  // rtol 1e-10 and atol 1e-12: errors decay from ~1e-2 to ~1e-7, far above the floor
  options.breakpoints = {kT};
  const auto times = uniform_times(0, kHorizon, 2400);  // 200 Hz
  const auto with_pd = simulate(c.plant, pd_feedforward_law(plan, c.plant, kKp, kKd), c.initial, times, options);
  const auto open_loop = simulate(c.plant, feedforward_law(plan), c.initial, times, options);

  auto clamped_error = [](const SimulationSample& s) { return std::abs(s.clamped_angle - kFinal); };
  auto energy = [&c](const SimulationSample& s) {
    return std::sqrt(vibration_energy(c.plant, s.deflection, s.deflection_rate));  // an amplitude, like |delta|
  };
  const Decay pd_angle = measure_decay(with_pd, clamped_error);
  const Decay pd_vibration = measure_decay(with_pd, energy);
  const Decay ff_angle = measure_decay(open_loop, clamped_error);
  const Decay ff_vibration = measure_decay(open_loop, energy);
  const double predicted = predicted_decay_rate(c.plant, kKp, kKd);
  const auto summary = summarize_residual(with_pd, c.plant, kT + 8, kFinal);
  const auto open_summary = summarize_residual(open_loop, c.plant, kT + 8, kFinal);

  INFO(c.name << " (k_p = " << kKp << ", k_d = " << kKd << "): predicted decay " << predicted
              << " 1/s; measured with PD: theta_c " << pd_angle.rate << " 1/s, vibration amplitude "
              << pd_vibration.rate << " 1/s; |theta_c - theta_f| " << pd_angle.first_window << " -> "
              << pd_angle.last_window << " rad, sqrt(E) " << pd_vibration.first_window << " -> "
              << pd_vibration.last_window << "; feedforward alone: |theta_c - theta_f| " << ff_angle.first_window
              << " -> " << ff_angle.last_window << " rad, sqrt(E) " << ff_vibration.first_window << " -> "
              << ff_vibration.last_window << "; PD after T + 8 s: max |theta_c - theta_f| "
              << summary.max_clamped_error << " rad, sqrt(E) " << std::sqrt(summary.max_vibration_energy)
              << ", peak torque " << summary.peak_torque << " N m; feedforward alone after T + 8 s: "
              << open_summary.max_clamped_error << " rad, sqrt(E) " << std::sqrt(open_summary.max_vibration_energy));

  // Exponential, at the rate of the closed-loop poles (the fit over 6 s of 2 s window maxima is within 15 %).
  CHECK(pd_angle.rate == Approx(predicted).epsilon(0.15));
  CHECK(pd_vibration.rate >= 0.85 * predicted);
  CHECK(pd_angle.last_window < 1e-3 * pd_angle.first_window);
  CHECK(pd_vibration.last_window < 1e-3 * pd_vibration.first_window);
  // Without feedback nothing removes the error: the undamped plant keeps vibrating, theta_c keeps missing.
  CHECK(ff_vibration.last_window > 0.5 * ff_vibration.first_window);
  CHECK(ff_angle.last_window > 0.5 * ff_angle.first_window);
  // After T + 8 s, the feedforward alone is off by two orders of magnitude more than the PD.
  // (With EI 10 % low the open-loop theta_c error is small, 9e-6 rad, but the vibration stays: ~3e-5.)
  CHECK(open_summary.max_clamped_error > 100 * summary.max_clamped_error);
  CHECK(open_summary.max_vibration_energy > 1e4 * summary.max_vibration_energy);
}

TEST_CASE("pd_feedforward_law validates its gains and the plant size") {
  const auto model = ModalModel<double>::from_arm(paper_arm<double>(), 3);
  const auto plan = plan_rest_to_rest(model, RestToRest<double>{0, kFinal, kT});
  CHECK_THROWS_AS(pd_feedforward_law(plan, model, 0.0, 1.0), InvalidInput);
  CHECK_THROWS_WITH(pd_feedforward_law(plan, model, 1.0, -1.0), Catch::Matchers::Contains("kd"));
  CHECK_THROWS_WITH(pd_feedforward_law(plan, model, std::nan(""), 1.0), Catch::Matchers::Contains("kp"));
  // The law is made for a 3-mode plant; a 5-mode plant's state is refused, through simulate, unchanged.
  const auto bigger = ModalModel<double>::from_arm(paper_arm<double>(), 5);
  CHECK_THROWS_WITH(simulate(bigger, pd_feedforward_law(plan, model, 1.0, 1.0), {}, uniform_times(0, 1, 10)),
                    Catch::Matchers::Contains("state deflection has 5 values"));
  // Feedforward alone reads tau_d: zero outside [0, T].
  const auto law = feedforward_law(plan);
  CHECK(law(-1.0, {}) == 0.0);
  CHECK(law(kT + 1, {}) == 0.0);
  CHECK(law(1.0, {}) == plan.torque(1.0));
}
