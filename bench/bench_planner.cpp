// Planning and evaluation, each beside the naive baseline of tests/support/naive_planner.hpp (monomial profile,
// Vandermonde coefficients, Q inverted by Eigen LU at every sample) in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <flexarm/table_export/from_plan.hpp>
#include <flexarm/table_export/held_torque_from_plan.hpp>
#include <flexarm/embedded/plan_table.hpp>
#include <flexarm/table_export/replan_table.hpp>
#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>

#include <memory>

#include "naive_planner.hpp"
#include "vibrating_state.hpp"

namespace {

constexpr double kQuarterTurn = 1.5707963267948966;

const flexarm::ModalModel<double>& model_with(int modes) {
  static const auto all = flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 20);
  static std::vector<flexarm::ModalModel<double>> truncated;
  if (truncated.empty())
    for (int n = 1; n <= 20; ++n) truncated.push_back(all.truncated(n));
  return truncated.at(static_cast<std::size_t>(modes - 1));
}

void plan_flexarm(benchmark::State& state) {
  const auto& model = model_with(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
    benchmark::DoNotOptimize(plan.peak_torque());
  }
}
BENCHMARK(plan_flexarm)->Arg(3)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

// Replanning (replan.hpp) from a knocked state at t_now = range / 10 s of the paper's 2 s move, n_e = 3, beside a
// fresh rest-to-rest plan of the same remaining time.
flexarm::ArmState<double> knocked_state(const flexarm::Plan<double>& plan, double t) {
  auto sample = plan.make_sample();
  plan.evaluate(t, sample);
  auto state = flexarm::ArmState<double>::rest(sample.angle, 3);
  state.angle_rate = sample.angle_rate + 0.2;
  state.deflection = sample.deflection + Eigen::Vector3d(1e-3, -3e-4, 5e-5);
  state.deflection_rate = sample.deflection_rate + Eigen::Vector3d(0.04, -0.03, 0.02);
  return state;
}

void replan_flexarm(benchmark::State& state) {
  const double t_now = static_cast<double>(state.range(0)) / 10;
  const auto plan = flexarm::plan_rest_to_rest(model_with(3), flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  const auto measured = knocked_state(plan, t_now);
  for (auto _ : state) {
    auto next = flexarm::replan(plan, t_now, measured);
    benchmark::DoNotOptimize(next.peak_torque());
  }
}
BENCHMARK(replan_flexarm)->Name("replan/modes:3/t_now_tenths")->Arg(10)->Arg(18)->Unit(benchmark::kMicrosecond);

void replan_into_table(benchmark::State& state) {
  const double t_now = static_cast<double>(state.range(0)) / 10;
  const auto plan = flexarm::plan_rest_to_rest(model_with(3), flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  const auto measured = knocked_state(plan, t_now);
  static flexarm::embedded::PlanTable<float, 3, 1, 128> table{};
  for (auto _ : state) {
    flexarm::embedded::replan_into_table(plan, t_now, measured, table);
    benchmark::DoNotOptimize(table.peak_torque);
  }
}
BENCHMARK(replan_into_table)->Name("replan_into_table/float/modes:3/t_now_tenths")->Arg(10)->Arg(18)
    ->Unit(benchmark::kMicrosecond);

void fresh_plan_of_remaining_time(benchmark::State& state) {
  const double remaining = 2.0 - static_cast<double>(state.range(0)) / 10;
  for (auto _ : state) {
    auto plan = flexarm::plan_rest_to_rest(model_with(3), flexarm::RestToRest<double>{0, kQuarterTurn, remaining});
    benchmark::DoNotOptimize(plan.peak_torque());
  }
}
BENCHMARK(fresh_plan_of_remaining_time)->Name("rest_to_rest/modes:3/t_now_tenths")->Arg(10)->Arg(18)
    ->Unit(benchmark::kMicrosecond);

// The longest transfer of the state-to-state window (docs/state_to_state.md): from a vibrating, moving state to
// rest 1.1 rad away in T = 100 s, n_e = 3, 6, 10 (35, 134 and 435 pieces of degree 255), the end check included.
void state_to_state_window(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto& model = model_with(n);
  const auto initial = flexarm::testing::vibrating_state(n);
  for (auto _ : state) {
    auto plan = flexarm::plan_state_to_state(model, {initial, flexarm::ArmState<double>::rest(1.2, n), 100.0});
    benchmark::DoNotOptimize(plan.peak_torque());
  }
}
BENCHMARK(state_to_state_window)->Name("state_to_state/T:100/modes")->Arg(3)->Arg(6)->Arg(10)
    ->Unit(benchmark::kMillisecond);

void plan_naive(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto& model = model_with(n);
  for (auto _ : state) {
    flexarm::naive::NaivePlan<double> plan(model, 0, kQuarterTurn, 2.0, flexarm::default_degree(n));
    benchmark::DoNotOptimize(plan.output_coefficients().data());
  }
}
BENCHMARK(plan_naive)->Arg(3)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

// The planners' final check (plan_flexarm includes it): the exact response to the torque, each mode by the
// particular solution where it is accurate enough, against the baseline of Duhamel's integral for every mode (in
// closed form against the torque's Chebyshev moments, computed once for all modes).
void torque_response_flexarm(benchmark::State& state) {
  const auto& model = model_with(static_cast<int>(state.range(0)));
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  const auto rest = flexarm::ArmState<double>::rest(0, model.modes());
  for (auto _ : state) benchmark::DoNotOptimize(plan.response_to_torque(rest, 1e-13).deflection.sum());
}
BENCHMARK(torque_response_flexarm)->Arg(3)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

void torque_response_quadrature(benchmark::State& state) {
  const auto& model = model_with(static_cast<int>(state.range(0)));
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  const Eigen::VectorXd torque = plan.coefficients().row(plan.layout().torque()).transpose();  // one piece
  for (auto _ : state) {
    double sum = 0;
    flexarm::detail::TorqueMoments<double> moments(torque);
    for (int i = 0; i < model.modes(); ++i)
      sum += flexarm::detail::quadrature_step<double>(torque, model.frequencies()(i), 0.0, model.input_gains()(i),
                                                      {0, 0}, 2.0, &moments)
                 .deflection;
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(torque_response_quadrature)->Arg(3)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

/// A full sample every millisecond of `plan`, round and round.
template <class PlanType>
void evaluate_every_millisecond(benchmark::State& state, const PlanType& plan) {
  auto sample = plan.make_sample();
  double t = 0;
  for (auto _ : state) {
    plan.evaluate(t, sample);
    benchmark::DoNotOptimize(sample);
    t = t < 2.0 ? t + 1e-3 : 0.0;
  }
}

template <int Modes>
void evaluate_flexarm(benchmark::State& state) {
  const auto model = flexarm::ModalModel<double, Modes>::from_arm(flexarm::paper_arm<double>(), 3);
  evaluate_every_millisecond(state, flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2.0}));
}
BENCHMARK(evaluate_flexarm<Eigen::Dynamic>)->Name("evaluate_full_sample/dynamic_modes:3");
BENCHMARK(evaluate_flexarm<3>)->Name("evaluate_full_sample/fixed_modes:3");

void evaluate_torque_flexarm(benchmark::State& state) {
  const auto plan = flexarm::plan_rest_to_rest(model_with(3), flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan.torque(t));
    t = t < 2.0 ? t + 1e-3 : 0.0;
  }
}
BENCHMARK(evaluate_torque_flexarm)->Name("evaluate_torque_only/modes:3");

// The same plan and evaluation for a joint with friction (docs/friction.md: b = 0.02, F_c = 0.1, F_s = 0.15,
// v_s = 0.05), beside the frictionless ones above: planning finds the rate's zero crossings, a sample adds the law.
flexarm::ModalModel<double> model_with_friction() {
  flexarm::FrictionData<double> data;
  data.viscous = 0.02;
  data.coulomb = 0.1;
  data.static_friction = 0.15;
  data.stribeck_velocity = 0.05;
  return model_with(3).with_friction(flexarm::JointFriction<double>(data));
}

void plan_with_friction(benchmark::State& state) {
  const auto model = model_with_friction();
  for (auto _ : state) {
    auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
    benchmark::DoNotOptimize(plan.peak_torque());
  }
}
BENCHMARK(plan_with_friction)->Name("plan_flexarm/friction/3")->Unit(benchmark::kMicrosecond);

void evaluate_with_friction(benchmark::State& state) {
  evaluate_every_millisecond(
      state, flexarm::plan_rest_to_rest(model_with_friction(), flexarm::RestToRest<double>{0, kQuarterTurn, 2.0}));
}
BENCHMARK(evaluate_with_friction)->Name("evaluate_full_sample/friction/dynamic_modes:3");

void evaluate_control_reference(benchmark::State& state) {
  const auto plan = flexarm::plan_rest_to_rest(model_with(3), flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan.control_reference(t));
    t = t < 2.0 ? t + 1e-3 : 0.0;
  }
}
BENCHMARK(evaluate_control_reference)->Name("evaluate_control_reference/modes:3");

void evaluate_torque_naive(benchmark::State& state) {
  const flexarm::naive::NaivePlan<double> plan(model_with(3), 0, kQuarterTurn, 2.0, 19);
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan.torque(t));
    t = t < 2.0 ? t + 1e-3 : 0.0;
  }
}
BENCHMARK(evaluate_torque_naive)->Name("evaluate_torque_naive/modes:3");

void whole_profile_flexarm(benchmark::State& state) {
  const auto plan = flexarm::plan_rest_to_rest(model_with(3), flexarm::RestToRest<double>{0, kQuarterTurn, 2.0});
  auto sample = plan.make_sample();
  const auto rate = static_cast<int>(state.range(0));
  for (auto _ : state) {
    for (int k = 0; k <= 2 * rate; ++k) {
      plan.evaluate(double(k) / rate, sample);
      benchmark::DoNotOptimize(sample);
    }
  }
  state.SetItemsProcessed(state.iterations() * (2 * rate + 1));
}
BENCHMARK(whole_profile_flexarm)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void whole_profile_naive(benchmark::State& state) {
  const flexarm::naive::NaivePlan<double> plan(model_with(3), 0, kQuarterTurn, 2.0, 19);
  const auto rate = static_cast<int>(state.range(0));
  for (auto _ : state) {
    for (int k = 0; k <= 2 * rate; ++k) benchmark::DoNotOptimize(plan.torque(double(k) / rate));
  }
  state.SetItemsProcessed(state.iterations() * (2 * rate + 1));
}
BENCHMARK(whole_profile_naive)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

// The plan table (flexarm/embedded/plan_table.hpp) filled from the same plan, in double and in float, beside
// evaluate_full_sample and evaluate_control_reference above.
template <class Scalar>
const flexarm::embedded::PlanTable<Scalar, 3, 1, 20>& paper_table() {
  static const auto table = [] {
    flexarm::embedded::PlanTable<Scalar, 3, 1, 20> result{};
    flexarm::embedded::fill_plan_table(
        flexarm::plan_rest_to_rest(model_with(3), flexarm::RestToRest<double>{0, kQuarterTurn, 2.0}), result);
    return result;
  }();
  return table;
}

template <class Scalar>
void table_full_sample(benchmark::State& state) {
  const auto& table = paper_table<Scalar>();
  typename flexarm::embedded::PlanTable<Scalar, 3, 1, 20>::Sample sample;
  Scalar t(0);
  for (auto _ : state) {
    table.evaluate(t, sample);
    benchmark::DoNotOptimize(sample);
    t = t < Scalar(2) ? t + Scalar(1e-3) : Scalar(0);
  }
}
BENCHMARK(table_full_sample<double>)->Name("table_full_sample/double/modes:3");
BENCHMARK(table_full_sample<float>)->Name("table_full_sample/float/modes:3");

template <class Scalar>
void table_control_reference(benchmark::State& state) {
  const auto& table = paper_table<Scalar>();
  Scalar t(0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(table.control_reference(t));
    t = t < Scalar(2) ? t + Scalar(1e-3) : Scalar(0);
  }
}
BENCHMARK(table_control_reference<double>)->Name("table_control_reference/double/modes:3");
BENCHMARK(table_control_reference<float>)->Name("table_control_reference/float/modes:3");

// A held torque of 2000 ticks (1 kHz, 2 s): the compact HeldTorqueTable (levels and tick states) against the same
// plan as a PlanTable of 2000 polynomial pieces, in the same run; the bytes of each as counters.
const flexarm::Plan<double>& held_plan() {
  static const flexarm::Plan<double> plan = [] {
    const auto& model = model_with(3);
    flexarm::TorqueSteps<double> steps{1e-3, {}};
    for (int k = 0; k < 2000; ++k) steps.levels.push_back(std::sin(0.01 * k) + 0.3 * std::cos(0.37 * k));
    const auto initial = flexarm::ArmState<double>::rest(0, 3);
    const flexarm::HeldTorque<double> held(model, steps, initial);
    auto final_state = initial;
    final_state.angle = held.tick_states()(0, 2000);
    final_state.angle_rate = held.tick_states()(1, 2000);
    final_state.deflection = held.tick_states().col(2000).segment(2, 3);
    final_state.deflection_rate = held.tick_states().col(2000).segment(5, 3);
    return flexarm::plan_torque_steps(model, steps, initial, final_state);
  }();
  return plan;
}
using HeldTable = flexarm::embedded::HeldTorqueTable<float, 3, 2000, 16>;
using PiecesTable = flexarm::embedded::PlanTable<float, 3, 2000, 16>;

template <class Table, bool ByTick>
void held_torque_sample(benchmark::State& state) {
  const auto table = std::make_unique<Table>();
  held_plan().table(*table);
  typename Table::Sample sample{};
  int k = 0;
  for (auto _ : state) {
    if constexpr (ByTick) {
      table->evaluate_tick(k, sample);
    } else {
      table->evaluate(static_cast<float>(k) * 1e-3f + 3e-4f, sample);
    }
    benchmark::DoNotOptimize(sample);
    k = k == 1999 ? 0 : k + 1;
  }
  state.counters["table_bytes"] = static_cast<double>(sizeof(Table));
}
BENCHMARK(held_torque_sample<HeldTable, true>)->Name("held_torque/held_table_by_tick/float/ticks:2000");
BENCHMARK(held_torque_sample<HeldTable, false>)->Name("held_torque/held_table_at_time/float/ticks:2000");
BENCHMARK(held_torque_sample<PiecesTable, false>)->Name("held_torque/plan_table_at_time/float/pieces:2000");

void held_plan_evaluate(benchmark::State& state) {
  auto sample = held_plan().make_sample();
  int k = 0;
  for (auto _ : state) {
    held_plan().evaluate(k * 1e-3 + 3e-4, sample);
    benchmark::DoNotOptimize(sample.torque);
    k = k == 1999 ? 0 : k + 1;
  }
}
BENCHMARK(held_plan_evaluate)->Name("held_torque/plan_evaluate/double/ticks:2000");

}  // namespace
