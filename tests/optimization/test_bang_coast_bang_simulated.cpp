// Bang-coast-bang (docs/optimization.md, Bang-coast-bang design outputs) on an independent integration (CVODE): on the paper's example
// the bang-coast-bang plan leaves as little residual vibration after T as the 19th-degree polynomial, with >= 70 %
// lower peak torque.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/bang_coast_bang.hpp>
#include <flexarm/flexarm.hpp>
#include <flexarm/simulation/laws.hpp>
#include <flexarm/simulation/residual.hpp>
#include <flexarm/simulation/simulator.hpp>

using namespace flexarm;

namespace {
simulation::ResidualSummary tail(const Plan<double>& plan, const ModalModel<double>& plant) {
  simulation::SimulationOptions options;
  options.breakpoints = plan.breakpoints();
  options.method = simulation::Method::adams;
  // rtol 1e-12: the integration floor ~1e-12 of the peak deflection (SimulationOptions), where both plans end
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = 1e-14;
  const double T = plan.duration();
  const auto result = simulation::simulate(plant, simulation::feedforward_law(plan), {},
                                           simulation::uniform_times(0, T + 2, 4000), options);
  return simulation::summarize_residual(result, plant, T, plan.final_state().angle);
}
}  // namespace

TEST_CASE("bang-coast-bang vs the 19th degree, simulated: same residual, >= 70 % lower peak", "[bang-coast-bang]") {
  const auto model = ModalModel<double>::from_arm(paper_arm<double>(), 3);
  const RestToRest<double> move{0, M_PI / 2, 2.0};
  const auto polynomial = plan_rest_to_rest(model, move);
  const auto bcb = plan_bang_coast_bang(model, move);
  const auto a = tail(bcb, model), b = tail(polynomial, model);
  const double ratio_bcb = a.max_deflection / a.peak_deflection_during_move;
  const double ratio_polynomial = b.max_deflection / b.peak_deflection_during_move;
  INFO("3-mode plant, tail max |delta| / peak: bang-coast-bang " << ratio_bcb << ", polynomial " << ratio_polynomial
                                                                 << "; tail energy " << a.max_vibration_energy << ", "
                                                                 << b.max_vibration_energy << "; peak torque "
                                                                 << a.peak_torque << ", " << b.peak_torque);
  CHECK(1 - a.peak_torque / b.peak_torque >= 0.70);
  // Both at the integration floor (~1e-11 of the peak at rtol 1e-12): "as small" within a factor 10.
  CHECK(ratio_bcb < 1e-9);
  CHECK(ratio_bcb < 10 * std::max(ratio_polynomial, 1e-11));
}
