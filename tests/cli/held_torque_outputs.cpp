// The CSV of a held-torque plan read as a zero-order-hold controller applies it: row k's tau held from t_k to
// t_(k+1), the row at T the rest after the move. That torque, integrated exactly against the arm's modes (closed
// form per step, written here apart from the library's), must leave what the plan promises; the grid of every plan
// ends with a row at exactly T holding the end state. Rates that do not divide a second, durations not exact in
// binary.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "paper_model.hpp"

using cli_test::parse_csv;
using cli_test::run;

#ifdef FLEXARM_OPTIMIZATION_HAS_COMPARE
namespace {

double number(const std::string& cell) { return std::strtod(cell.c_str(), nullptr); }

struct HeldResidual {
  double angle_error = 0;      ///< |theta(T) - theta_f| [rad]
  double rate_error = 0;       ///< |theta'(T)| [rad/s]
  double worst_fraction = 0;   ///< max_i of mode i's amplitude after T over its unshaped envelope
  std::size_t levels = 0;
};

/// Applies column tau of `csv` as held levels (row k on [t_k, t_(k+1))) from rest at 0 to the last row's time, on
/// the paper's three undamped modes, and measures the state left at the end. Each mode's phasor
/// z = delta' + i omega delta obeys z' = i omega z + g tau: over a step of constant tau it moves to
/// e^(i omega h) z + g tau (e^(i omega h) - 1) / (i omega), exactly.
HeldResidual held_residual(const cli_test::Csv& csv, double travel) {
  const auto model = flexarm::testing::paper_model();
  const double J = model.total_inertia();
  std::vector<std::complex<double>> phasor(3, 0.0);
  double angle = 0, rate = 0;
  for (std::size_t k = 0; k + 1 < csv.rows.size(); ++k) {
    const double tau = number(csv.rows[k][1]);
    const double h = number(csv.rows[k + 1][0]) - number(csv.rows[k][0]);
    angle += rate * h + tau * h * h / (2 * J);  // eq. (2), exactly
    rate += tau * h / J;
    for (int i = 0; i < 3; ++i) {
      const double omega = model.frequencies()(i);
      const std::complex<double> turn = std::polar(1.0, omega * h), i_omega(0, omega);
      phasor[static_cast<std::size_t>(i)] =
          turn * phasor[static_cast<std::size_t>(i)] + model.input_gains()(i) * tau * (turn - 1.0) / i_omega;
    }
  }
  const double T = number(csv.rows.back()[0]);
  const double reference = 4 * J * travel / (T * T);  // the rigid bang-bang torque of the move
  HeldResidual result;
  result.angle_error = std::abs(angle - travel);
  result.rate_error = std::abs(rate);
  result.levels = csv.rows.size() - 1;
  for (int i = 0; i < 3; ++i) {
    const double omega = model.frequencies()(i);
    const double amplitude = std::abs(phasor[static_cast<std::size_t>(i)]) / omega;
    const double envelope = 4 * reference * std::abs(model.input_gains()(i)) / (omega * omega);
    result.worst_fraction = std::max(result.worst_fraction, amplitude / envelope);
  }
  return result;
}

/// The grid k / rate, then T: every time as the tool printed it.
void check_grid(const cli_test::Csv& csv, double rate, double T) {
  for (std::size_t k = 0; k + 1 < csv.rows.size(); ++k)
    REQUIRE(number(csv.rows[k][0]) == static_cast<double>(k) / rate);
  REQUIRE(number(csv.rows.back()[0]) == T);
}

}  // namespace

TEST_CASE("a held-torque CSV applied tick by tick leaves the modes at rest", "[held-torque]") {
  struct Case {
    std::vector<std::string> args;
    double rate;
  };
  const std::vector<Case> cases = {
      {{"--profile", "min-peak", "--family", "steps", "--time", "2", "--rate", "1000"}, 1000},
      {{"--profile", "min-time", "--family", "steps", "--torque-limit", "1", "--rate", "1000"}, 1000},
      {{"--profile", "min-peak", "--family", "steps", "--time", "2", "--rate", "300"}, 300},
      {{"--profile", "min-time", "--family", "steps", "--torque-limit", "1", "--rate", "300"}, 300},
      {{"--profile", "min-peak", "--family", "steps", "--time", "1.7", "--rate", "3000"}, 3000},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"plan", "--modes", "3", "--to", "90"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto result = run(args);
    INFO(result.err);
    REQUIRE(result.status == 0);
    const auto csv = parse_csv(result.out);
    const double T = number(csv.rows.back()[0]);
    CAPTURE(c.args, T);
    check_grid(csv, c.rate, T);
    // N levels and the row at T: its torque is the torque after the move.
    CHECK(number(csv.rows.back()[1]) == 0);
    const HeldResidual residual = held_residual(csv, M_PI / 2);
    CHECK(std::abs(std::round(T * c.rate) - static_cast<double>(residual.levels)) < 0.5);
    // The plans cancel every mode exactly (to the LP's and the closed form's rounding, ~1e-13): 1e-9 of the
    // envelope leaves room for the 17 digits of the CSV, and any level off by one tick leaves percents.
    CHECK(residual.worst_fraction <= 1e-9);
    // The rigid motion ends at theta_f at rest: the rounding of N summed steps in double (N <= 5100).
    CHECK(residual.angle_error <= 1e-10);
    CHECK(residual.rate_error <= 1e-10);
    // And the row at T says so: theta, theta_c at 90 deg, every rate and deflection at zero (1e-12: the rounding of
    // the plan's own closed-form propagation).
    const auto& last = csv.rows.back();
    CHECK(number(last[3]) == Approx(M_PI / 2).margin(1e-12));
    CHECK(number(last[5]) == Approx(M_PI / 2).margin(1e-12));
    for (std::size_t column : {4u, 6u, 8u, 9u, 10u, 11u, 12u, 13u}) CHECK(std::abs(number(last[column])) < 1e-12);
  }
}

TEST_CASE("every plan's grid ends with a row at exactly T holding the end state", "[held-torque]") {
  struct Case {
    std::vector<std::string> args;
    double rate, T;  // T < 0: the one the plan finds
  };
  const std::vector<Case> cases = {
      {{"--rate", "300", "--time", "1.234"}, 300, 1.234},
      {{"--rate", "300", "--time", "1.236"}, 300, 1.236},
      {{"--rate", "3000", "--time", "0.7001"}, 3000, 0.7001},
      {{"--profile", "min-time", "--torque-limit", "1", "--family", "smooth"}, 1000, -1},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"plan"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto result = run(args);
    INFO(result.err);
    REQUIRE(result.status == 0);
    const auto csv = parse_csv(result.out);
    const double T = c.T > 0 ? c.T : number(csv.rows.back()[0]);
    CAPTURE(c.args, T);
    check_grid(csv, c.rate, T);
    CHECK(number(csv.rows[csv.rows.size() - 2][0]) < T);  // no tick past T
    // At rest at 90 deg: the polynomial plans' own end state, to its rounding (1e-9: the smooth family's spline
    // sums more terms than the paper's polynomial).
    const auto& last = csv.rows.back();
    CHECK(number(last[3]) == Approx(M_PI / 2).margin(1e-9));
    CHECK(number(last[5]) == Approx(M_PI / 2).margin(1e-9));
    for (std::size_t column : {4u, 6u, 8u, 9u, 10u, 11u, 12u, 13u}) CHECK(std::abs(number(last[column])) < 1e-9);
  }
}
#endif
