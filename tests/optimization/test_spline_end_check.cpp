// Optimised plans are checked plans too: the Plan constructor refuses a profile that does not bring the arm from
// rest to rest as asked. The minimum-peak plan ends where asked; a spline of the optimiser's family (its first and
// last 2 n_e + 2 control points at theta_i and theta_f) does; moving one of those end control points is refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/optimization/minimum_peak.hpp>
#include <flexarm/spline_profile.hpp>

#include "paper_model.hpp"

using namespace flexarm;
using namespace flexarm::optimization;

namespace {
using flexarm::testing::paper_model;
const double kFinal = flexarm::testing::kQuarterTurn;
const RestToRest<double> kMove{0, kFinal, 2.0};

/// The plan of kMove on the paper's arm for the spline with these control points: the Plan constructor checks it.
Plan<double> spline_plan(const BSplineBasis<double>& basis, const Eigen::VectorXd& points) {
  return Plan<double>(paper_model(), kMove.duration, spline_profile(basis, points), 1,
                      ArmState<double>::rest(kMove.initial_angle, 3), ArmState<double>::rest(kMove.final_angle, 3));
}

/// The largest distance from rest at theta_f of the plan's tabulated end state and of the state its torque alone
/// reaches from rest at theta_i [rad; deflections through phi_i'(0), rates times T, as the end check measures].
double end_distance(const Plan<double>& plan) {
  const auto& model = plan.model();
  const ArmState<double> asked = ArmState<double>::rest(kMove.final_angle, model.modes());
  const ArmState<double> reached = plan.response_to_torque(ArmState<double>::rest(kMove.initial_angle, model.modes()));
  double distance = 0;
  for (const ArmState<double>& state : {plan.final_state(), reached}) {
    distance = std::max({distance, std::abs(state.angle - asked.angle), std::abs(state.angle_rate) * kMove.duration,
                         model.input_gains().cwiseProduct(state.deflection).cwiseAbs().maxCoeff(),
                         model.input_gains().cwiseProduct(state.deflection_rate).cwiseAbs().maxCoeff() *
                             kMove.duration});
  }
  return distance;
}
}  // namespace

TEST_CASE("optimised plans end where asked, and a spline whose end control points moved is refused",
          "[optimization][end-check]") {
  MinimumPeakOptions options;
  options.search.family.intervals = 24;  // coarser than the default, for the test's time
  const MinimumPeakResult best = minimum_peak_plan(paper_model(), kMove, options);
  // The check lets 1e-6 of the move (1.6e-6 rad) through; the optimum ends far closer, by its states and its torque:
  // within 1e-8 rad (measured 2e-10, the deflection rates' rounding at degree 10 on 24 intervals).
  CHECK(end_distance(best.plan) < 1e-8);

  // A candidate of the same family: the free control points on a ramp between the fixed ends.
  const int fixed = 2 * paper_model().modes() + 2;
  const BSplineBasis<double> basis(2 * paper_model().modes() + 4, family_breakpoints(options.search.family));
  const int size = basis.size();
  Eigen::VectorXd points(size);
  for (int j = 0; j < size; ++j)
    points(j) = kFinal * std::clamp(double(j - fixed + 1) / (size - 2 * fixed + 1), 0.0, 1.0);
  REQUIRE(points.head(fixed).isZero(0));
  REQUIRE((points.tail(fixed).array() == kFinal).all());
  CHECK(end_distance(spline_plan(basis, points)) < 1e-8);
  // A free control point moved changes the path, not the ends: still accepted.
  Eigen::VectorXd moved_free = points;
  moved_free(size / 2) += 1e-3;
  CHECK_NOTHROW(spline_plan(basis, moved_free));

  // Each end block's outermost and innermost control point, moved by 1e-3 rad (600 times the check's tolerance,
  // and far more in the derivatives the innermost one sets): the plan would start or end elsewhere.
  for (const int index : {0, fixed - 1, size - fixed, size - 1}) {
    INFO("control point " << index << " of " << size << " moved");
    Eigen::VectorXd moved = points;
    moved(index) += 1e-3;
    CHECK_THROWS_AS(spline_plan(basis, moved), NumericalLimit);
    CHECK_THROWS_WITH(spline_plan(basis, moved),
                      Catch::Matchers::Contains(index < fixed ? "it would start" : "it would end"));
  }
}
