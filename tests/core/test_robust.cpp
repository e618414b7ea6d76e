// Robust plans (beyond the paper): each mode factor raised to the power m keeps the move exactly rest-to-rest on
// the nominal plant and makes the residual vibration vanish as eps^m in a frequency error eps.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>

#include "modal_response.hpp"
#include "paper_model.hpp"

using flexarm::RestToRest;

namespace {
using flexarm::testing::paper_model;

/// Largest residual amplitude sqrt(delta^2 + (delta'/omega)^2) after T over the modes, with every plant
/// frequency scaled by (1 + error) and the input gains unchanged.
double residual_vibration(const flexarm::Plan<double>& plan, double error) {
  const auto& model = plan.model();
  double worst = 0;
  for (int i = 0; i < model.modes(); ++i) {
    const double omega = model.frequencies()(i) * (1 + error);
    const auto end = flexarm::testing::mode_response<double>([&](double t) { return plan.torque(t); }, omega, 0.0,
                                                             model.input_gains()(i), plan.duration());
    worst = std::max(worst, std::hypot(end.deflection, end.deflection_rate / omega));
  }
  return worst;
}

struct PowerFit {
  double raw_slope;     ///< least-squares slope of log(residual) against log(eps)
  double leading_power; ///< p of the fit log(residual) = log(a) + p log(eps) + b eps + c eps^2
};

/// Fits the residual vibration for eps from 0.1 % to 1 % (one sign). The last terms absorb the next orders of
/// the expansion, the first of relative size eps omega_1 T (0.5 at 1 % for the paper's arm) and bends the raw slope.
PowerFit residual_power(const flexarm::Plan<double>& plan, double sign) {
  const int points = 8;
  Eigen::MatrixXd design(points, 4);
  Eigen::VectorXd logs(points);
  for (int k = 0; k < points; ++k) {
    const double eps = 1e-3 * std::pow(10.0, k / double(points - 1));
    design.row(k) << 1.0, std::log(eps), eps, eps * eps;
    logs(k) = std::log(residual_vibration(plan, sign * eps));
  }
  const Eigen::VectorXd fit = design.colPivHouseholderQr().solve(logs);
  const Eigen::VectorXd raw = design.leftCols(2).colPivHouseholderQr().solve(logs);
  return {raw(1), fit(1)};
}
}  // namespace

TEST_CASE("robust plans stay exactly rest-to-rest on the nominal plant", "[robust]") {
  for (int m = 1; m <= 3; ++m) {
    const auto plan = flexarm::plan_rest_to_rest(paper_model(), RestToRest<double>{0, 1.5, 2.0}, {std::nullopt, m});
    CHECK(plan.degree() == 12 * m + 7);
    auto sample = plan.make_sample();
    plan.evaluate(2.0, sample);
    CHECK(sample.deflection.cwiseAbs().maxCoeff() < 1e-14);  // rounding of the tables' end columns (delta ~1e-3)
    // Duhamel on the nominal plant: 1e-9 of the plan's scale phi'(0) tau_max / omega_1^2.
    const double scale = paper_model().input_gains()(0) * plan.peak_torque() /
                         std::pow(paper_model().frequencies()(0), 2);
    CHECK(residual_vibration(plan, 0.0) < 1e-9 * scale);
  }
}

TEST_CASE("residual vibration falls as eps^m for a small frequency error eps", "[robust]") {
  for (int m = 1; m <= 3; ++m) {
    const auto plan = flexarm::plan_rest_to_rest(paper_model(), RestToRest<double>{0, 1.5, 2.0}, {std::nullopt, m});
    for (double sign : {1.0, -1.0}) {
      const PowerFit fit = residual_power(plan, sign);
      INFO("m = " << m << ", sign of the error " << sign << ": raw log-log slope " << fit.raw_slope
                  << ", leading power " << fit.leading_power);
      // The leading power comes out within 0.01 of m; 0.05 leaves room for the fit. The raw slope over the range is
      // bent by the next order (see residual_power) by up to 0.2.
      CHECK(fit.leading_power == Approx(m).margin(0.05));
      CHECK(fit.raw_slope == Approx(m).margin(0.2));
      // docs/optimization.md's "leading powers 1.00, 2.00, 3.00" are those of a plant above the model: to the digits printed.
      if (sign > 0) CHECK(fit.leading_power == Approx(m).margin(0.005));
    }
  }
}

TEST_CASE("what robustness buys at +-10 % frequency error: docs/optimization.md's table and its claims", "[robust][report]") {
  // docs/optimization.md's table (90 deg, T = 1 s and 2 s, m = 1 .. 3): peak torque [N m] and the worst mode's residual
  // amplitude at -10 % and +10 % [rad], each as printed, so within half a unit of its last digit.
  struct Row {
    double duration;
    int m;
    double peak, below, above;
  };
  const Row table[] = {{1.0, 1, 9.13, 1.2e-2, 9.6e-5}, {1.0, 2, 9.42, 1.1e-2, 3.6e-3}, {1.0, 3, 9.08, 3.4e-3, 1.7e-3},
                       {2.0, 1, 2.79, 9.0e-6, 2.7e-7}, {2.0, 2, 3.91, 3.5e-6, 7.9e-8}, {2.0, 3, 4.47, 1.4e-5, 1.0e-7}};
  auto as_printed = [](double value, double printed, double unit) {
    // (1e-9: a value printed exactly at half a unit still counts)
    return std::abs(value - printed) <= unit / 2 * (1 + 1e-9);
  };
  auto unit_of = [](double printed) { return std::pow(10.0, std::floor(std::log10(printed)) - 1); };  // 2 digits
  double peak[2][3] = {}, below[2][3] = {};  // [T = 1 s, 2 s][m - 1]
  for (const Row& row : table) {
    const auto plan =
        flexarm::plan_rest_to_rest(paper_model(), RestToRest<double>{0, 1.5708, row.duration}, {std::nullopt, row.m});
    const double low = residual_vibration(plan, -0.1), high = residual_vibration(plan, 0.1);
    INFO("T = " << row.duration << " s, m = " << row.m << ": degree " << plan.degree() << ", peak "
                << plan.peak_torque() << " N m, residual " << low << " rad at -10 %, " << high << " rad at +10 %");
    CHECK(plan.degree() == 12 * row.m + 7);
    CHECK(as_printed(plan.peak_torque(), row.peak, 0.01));
    CHECK(as_printed(low, row.below, unit_of(row.below)));
    CHECK(as_printed(high, row.above, unit_of(row.above)));
    const int t = row.duration == 1.0 ? 0 : 1;
    peak[t][row.m - 1] = plan.peak_torque();
    below[t][row.m - 1] = low;
  }
  // "It can help or hurt": at T = 1 s m = 3 leaves less vibration at -10 % than m = 1, at T = 2 s more.
  CHECK(below[0][2] < below[0][0]);
  CHECK(below[1][2] > below[1][0]);
  // "Raises the peak torque (by 60 % for m = 3 at T = 2 s)": to the percent printed.
  CHECK(peak[1][2] / peak[1][0] - 1 == Approx(0.60).margin(0.005));
}
