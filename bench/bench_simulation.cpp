// The simulator on the paper's example (90 deg in T = 2 s, planned with n_e = 3, degree 19) over [0, 4 s]
// with 1 kHz output, on plants of 3 and 10 modes: CVODE BDF and Adams at rtol 1e-10 (the defaults), beside a
// fixed-step RK4 written here (the baseline a user might write), each reporting its steps and the residual it
// finds (tail vibration energy over its peak during the move; the plan makes it ~1e-18 in exact arithmetic); and
// CVODE BDF on the 10-mode plant with joint friction, its stick and slip events included (docs/friction.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <flexarm/arm_parameters.hpp>
#include <flexarm/beam_modes.hpp>
#include <flexarm/modal_model.hpp>
#include <flexarm/planner.hpp>
#include <flexarm/simulation/laws.hpp>
#include <flexarm/simulation/residual.hpp>
#include <flexarm/simulation/simulator.hpp>

using namespace flexarm;
using namespace flexarm::simulation;

namespace {

constexpr double kFinal = M_PI / 2, kT = 2.0, kHorizon = 4.0;
constexpr int kSamples = 4000;  // 1 kHz

const Plan<double>& paper_plan() {
  static const Plan<double> plan =
      plan_rest_to_rest(ModalModel<double>::from_arm(paper_arm<double>(), 3), RestToRest<double>{0, kFinal, kT});
  return plan;
}

const ModalModel<double>& plant(int modes) {
  static const ModalModel<double> three = ModalModel<double>::from_arm(paper_arm<double>(), 3);
  static const ModalModel<double> ten = ModalModel<double>::from_arm(paper_arm<double>(), 10);
  return modes == 3 ? three : ten;
}

double energy_ratio(const SimulationResult& result, const ModalModel<double>& p) {
  const auto summary = summarize_residual(result, p, kT, kFinal);
  return summary.max_vibration_energy / summary.peak_vibration_energy_during_move;
}

void cvode(benchmark::State& state, Method method) {
  const auto& p = plant(static_cast<int>(state.range(0)));
  const TorqueLaw law = feedforward_law(paper_plan());
  const auto times = uniform_times(0, kHorizon, kSamples);
  SimulationOptions options;
  options.method = method;
  options.breakpoints = {kT};
  SimulationResult result;
  for (auto _ : state) {
    result = simulate(p, law, {}, times, options);
    benchmark::DoNotOptimize(result.samples.back().angle);
  }
  state.counters["cvode_steps"] = static_cast<double>(result.statistics.steps);
  state.counters["rhs_evals"] = static_cast<double>(result.statistics.rhs_evaluations);
  state.counters["jac_evals"] = static_cast<double>(result.statistics.jacobian_evaluations);
  state.counters["tail_energy_ratio"] = energy_ratio(result, p);
}

/// The same move on the 10-mode plant with the joint friction of docs/friction.md (b = 0.02, F_c = 0.1, F_s = 0.15,
/// v_s = 0.05): CVODE BDF with the stick and slip events, beside the frictionless BM_CvodeBdf/10. The plan does not
/// compensate the friction here: the joint stops short and sticks, which exercises both kinds of event.
void BM_CvodeBdfFriction(benchmark::State& state) {
  FrictionData<double> data;
  data.viscous = 0.02;
  data.coulomb = 0.1;
  data.static_friction = 0.15;
  data.stribeck_velocity = 0.05;
  static const ModalModel<double> p = plant(10).with_friction(JointFriction<double>(data));
  const TorqueLaw law = feedforward_law(paper_plan());
  const auto times = uniform_times(0, kHorizon, kSamples);
  SimulationOptions options;
  options.breakpoints = {kT};
  SimulationResult result;
  for (auto _ : state) {
    result = simulate(p, law, {}, times, options);
    benchmark::DoNotOptimize(result.samples.back().angle);
  }
  double stuck = 0;
  for (const auto& s : result.samples) stuck += s.stuck ? 1 : 0;
  state.counters["cvode_steps"] = static_cast<double>(result.statistics.steps);
  state.counters["rhs_evals"] = static_cast<double>(result.statistics.rhs_evaluations);
  state.counters["stuck_samples"] = stuck;
  state.counters["final_angle_short"] = kFinal - result.samples.back().clamped_angle;
}

void BM_CvodeBdf(benchmark::State& state) { cvode(state, Method::bdf); }
void BM_CvodeAdams(benchmark::State& state) { cvode(state, Method::adams); }

// The baseline: classical RK4 with a fixed step of 1 ms / range(1) (output on the 1 kHz grid), same equations.
void BM_FixedStepRk4(benchmark::State& state) {
  const auto& p = plant(static_cast<int>(state.range(0)));
  const int substeps = static_cast<int>(state.range(1));
  const Plan<double>& plan = paper_plan();
  const int n = p.modes();
  const double inverse_inertia = 1 / p.total_inertia();
  const Eigen::ArrayXd w2 = p.frequencies().array().square();
  const Eigen::ArrayXd c = 2 * p.damping().array() * p.frequencies().array();
  const Eigen::ArrayXd g = p.input_gains().array();
  auto f = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    const double tau = plan.torque(t);
    dx.head(n + 1) = x.tail(n + 1);
    dx(n + 1) = inverse_inertia * tau;
    dx.tail(n) = (g * tau - c * x.tail(n).array() - w2 * x.segment(1, n).array()).matrix();
  };
  const double h = (kHorizon / kSamples) / substeps;
  SimulationResult result;
  for (auto _ : state) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * (n + 1)), k1(x.size()), k2(x.size()), k3(x.size()), k4(x.size());
    result.samples.clear();
    result.samples.reserve(kSamples + 1);
    auto record = [&](double t) {
      SimulationSample s;
      s.time = t;
      s.torque = plan.torque(t);
      s.angle = x(0);
      s.deflection = x.segment(1, n);
      s.deflection_rate = x.tail(n);
      s.clamped_angle = clamped_angle(p, s.angle, s.deflection);
      s.tip_angle = tip_angle(p, s.angle, s.deflection);
      result.samples.push_back(std::move(s));
    };
    record(0);
    for (int k = 0; k < kSamples; ++k) {
      for (int j = 0; j < substeps; ++j) {
        const double t = (k * substeps + j) * h;
        f(t, x, k1);
        f(t + h / 2, x + h / 2 * k1, k2);
        f(t + h / 2, x + h / 2 * k2, k3);
        f(t + h, x + h * k3, k4);
        x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      record((k + 1) * kHorizon / kSamples);
    }
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["steps"] = static_cast<double>(kSamples) * substeps;
  state.counters["rhs_evals"] = 4.0 * kSamples * substeps;
  state.counters["tail_energy_ratio"] = energy_ratio(result, p);
}

}  // namespace

BENCHMARK(BM_CvodeBdf)->Arg(3)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CvodeAdams)->Arg(3)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CvodeBdfFriction)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FixedStepRk4)->Args({3, 1})->Args({3, 4})->Args({10, 4})->Args({10, 16})->Unit(benchmark::kMillisecond);
