// Two-link rest-to-rest planning (docs/two_link.md): the laboratory arm's 90/90 deg move in 2 s on the nonlinear model,
// beside its baseline, the plan of the arm linearised at the mid elbow angle (one linear solve, no Newton).
#include <benchmark/benchmark.h>

#include <flexarm/two_link/two_link.hpp>

namespace {

using flexarm::two_link::TwoLinkModel;

flexarm::two_link::TwoLinkMove<double> quarter_turns() {
  flexarm::two_link::TwoLinkMove<double> move;
  move.final_angles << 1.5707963267948966, 1.5707963267948966;
  move.duration = 2;
  return move;
}

void run(benchmark::State& state, bool linearized) {
  const auto model =
      TwoLinkModel<double>::from_arm(flexarm::two_link::laboratory_two_link_arm<double>(), int(state.range(0)));
  flexarm::two_link::TwoLinkPlanOptions<double> options;
  options.linearized = linearized;
  for (auto _ : state) {
    auto plan = flexarm::two_link::plan_two_link_rest_to_rest(model, quarter_turns(), options);
    benchmark::DoNotOptimize(plan.end_residual());
  }
}

void two_link_plan_nonlinear(benchmark::State& state) { run(state, false); }
void two_link_plan_linearized(benchmark::State& state) { run(state, true); }
BENCHMARK(two_link_plan_nonlinear)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(two_link_plan_linearized)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace
