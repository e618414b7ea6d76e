// Planning in float: the design output's accuracy limit follows the scalar type's epsilon, so the paper's arm plans
// in float (as accurately as float allows); where float cannot serve but double would, the refusal says so and
// points to planning in double and converting to a float table.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <flexarm/flexarm.hpp>
#include <optional>

namespace {

using Catch::Matchers::Contains;

/// The paper's arm as identified data in Scalar: its modes computed in double, then rounded (the float plan's
/// error is then the planner's own, not the beam-mode solver's).
template <class Scalar>
flexarm::ModalModel<Scalar> paper_model(int modes) {
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), modes);
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  return flexarm::ModalModel<Scalar>(Scalar(model.total_inertia()), Vector(model.frequencies().cast<Scalar>()),
                                     Vector(model.input_gains().cast<Scalar>()),
                                     Vector(model.tip_gains().cast<Scalar>()));
}

template <class Scalar>
flexarm::Plan<Scalar> paper_plan(int modes) {
  return flexarm::plan_rest_to_rest(paper_model<Scalar>(modes),
                                    flexarm::RestToRest<Scalar>{0, Scalar(1.5707963267948966), Scalar(2)});
}

template <class Scalar>
flexarm::ModalModel<Scalar> close_pair(double separation) {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Vector omega(3), gains(3);
  omega << Scalar(25), Scalar(25 * (1 + separation)), Scalar(140);
  gains << Scalar(5), Scalar(7), Scalar(9);
  return flexarm::ModalModel<Scalar>(Scalar(0.4), omega, gains);
}

}  // namespace

TEST_CASE("the design output's limit is sqrt(eps) scaled: 1e-8 in double, 2.3e-4 in float", "[float]") {
  CHECK(flexarm::max_output_condition_error<double>() == flexarm::kMaxOutputConditionError);
  // 1e-8 sqrt(eps_float / eps_double) = 1e-8 sqrt(2^29)
  CHECK(flexarm::max_output_condition_error<float>() == Approx(1e-8 * std::sqrt(536870912.0)).epsilon(1e-6));
  // The paper's frequencies (25.5, 77.6, 144 rad/s) cost c_i about 2.6e-7 in float: accepted.
  CHECK_NOTHROW(flexarm::design_output(paper_model<float>(3)));
}

TEST_CASE("a float plan of the paper's arm is within 1e-5 of the double plan", "[float]") {
  for (const int modes : {3, 10}) {
    INFO("n_e = " << modes);
    const auto single = paper_plan<float>(modes);
    const auto reference = paper_plan<double>(modes);
    auto s = single.make_sample();
    auto d = reference.make_sample();
    double torque = 0, angle = 0;
    for (int k = 0; k <= 2000; ++k) {
      const float t = float(k) / 1000.f;
      single.evaluate(t, s);
      reference.evaluate(double(t), d);
      torque = std::max(torque, std::abs(double(s.torque) - d.torque));
      angle = std::max(angle, std::abs(double(s.clamped_angle) - d.clamped_angle));
    }
    // Float eps 1.2e-7: the rounded model, the operator sums and ~degree Chebyshev terms each lose a few ulps;
    // measured about 1.6e-6 of the peak and 7e-7 of the move at n_e = 10. 1e-5, as for a float table.
    CHECK(torque <= 1e-5 * reference.peak_torque());
    CHECK(angle <= 1e-5 * 1.5707963267948966);
    CHECK(double(single.peak_torque()) == Approx(reference.peak_torque()).epsilon(1e-5));
  }
}

TEST_CASE("frequencies that double separates but float cannot: float is blamed, not the data", "[float]") {
  // 1e-4 apart: kappa ~ 5e3, so c_i costs 6e-4 in float (refused) and 1e-12 in double (accepted).
  CHECK_NOTHROW(flexarm::design_output(close_pair<double>(1e-4)));
  CHECK_THROWS_AS(flexarm::design_output(close_pair<float>(1e-4)), flexarm::NumericalLimit);
  CHECK_THROWS_WITH(flexarm::design_output(close_pair<float>(1e-4)),
                    Contains("this scalar type is too imprecise") && Contains("plan in double") &&
                        Contains("float table") && !Contains("too close"));
  // Down to float's resolution (1e-6 apart, 13 ulps) double would still do.
  CHECK_THROWS_WITH(flexarm::design_output(close_pair<float>(1e-6)), Contains("too imprecise"));
  // 1e-9 apart (which float cannot even represent) is too close for double as well: then the data is the problem.
  CHECK_THROWS_WITH(flexarm::design_output(close_pair<double>(1e-9)), Contains("are too close"));
}
