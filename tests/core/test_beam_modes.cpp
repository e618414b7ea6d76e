// Beam modes of Sect. II: the paper's frequencies, the clamped-free and pinned-free limits, orthonormality,
// boundary conditions, high modes and a seeded random sweep of arms.
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "flexarm/beam_modes.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using flexarm::ArmData;
using flexarm::ArmParameters;
using flexarm::BeamModes;

const double pi = boost::math::constants::pi<double>();

ArmParameters<double> make_arm(double length, double density, double rigidity, double hub, double mass,
                               double inertia) {
  return ArmParameters<double>(ArmData<double>{length, density, rigidity, hub, mass, inertia});
}

struct NamedArm {
  std::string name;
  ArmParameters<double> arm;
};

/// The paper's arm and arms that stress each boundary term.
std::vector<NamedArm> test_arms() {
  return {{"paper", flexarm::paper_arm<double>()},
          {"heavy payload", make_arm(1.0, 1.0, 1.0, 0.1, 100.0, 0.0)},
          {"payload inertia", make_arm(0.8, 2.0, 5.0, 0.05, 0.5, 0.2)},
          {"tiny hub", make_arm(1.2, 0.5, 3.0, 1e-8, 0.1, 1e-3)},
          {"pinned-free", make_arm(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)},
          {"everything heavy", make_arm(1.0, 1.0, 1.0, 1e6, 1e6, 1e6)}};
}

/// An n-point Gauss-Legendre rule on [-1, 1] by Newton's method on P_n: a quadrature independent of the
/// library's (Boost's tabulated gauss<>).
struct Rule {
  std::vector<double> nodes, weights;
};
Rule gauss_legendre(int n) {
  Rule rule;
  for (int i = 1; i <= n; ++i) {
    double x = std::cos(pi * (i - 0.25) / (n + 0.5));
    double derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / derivative;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;  // Newton's step on the Gauss-Legendre nodes in [-1, 1]: below an ulp of 1
    }
    rule.nodes.push_back(x);
    rule.weights.push_back(2 / ((1 - x * x) * derivative * derivative));
  }
  return rule;
}

/// Nodes and weights on [0, l], panels no longer than 1/beta_max (16 points each: exact to ~1e-25 there).
Rule composite_rule(double length, double beta_max) {
  const Rule base = gauss_legendre(16);
  const int panels = static_cast<int>(std::ceil(beta_max * length));
  const double width = length / panels;
  Rule rule;
  for (int p = 0; p < panels; ++p)
    for (std::size_t k = 0; k < base.nodes.size(); ++k) {
      rule.nodes.push_back(width * (p + (base.nodes[k] + 1) / 2));
      rule.weights.push_back(width * base.weights[k] / 2);
    }
  return rule;
}

double largest_coefficient(const flexarm::BeamMode<double>& mode) {
  const auto& c = mode.coefficients;
  return std::max({std::abs(c.sin_coefficient), std::abs(c.cos_coefficient), std::abs(c.growing_coefficient),
                   std::abs(c.decaying_coefficient)});
}

}  // namespace

TEST_CASE("the paper's arm has the paper's first three frequencies", "[beam_modes]") {
  const BeamModes<double> modes(flexarm::paper_arm<double>(), 3);
  // Sect. IV prints f_i = omega_i/(2 pi) to 4 decimals: agreement to half a unit of the last digit.
  const double printed[] = {4.0524, 12.3440, 22.8727};
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK_THAT(modes[i].frequency / (2 * pi), WithinAbs(printed[i], 5e-5));  // half a unit of the printed 4th decimal
  }
  // J from the modes' data and from the arm: sums of 5 terms, a few ulps
  CHECK_THAT(modes.total_inertia(), WithinRel(flexarm::paper_arm<double>().total_inertia(), 1e-15));
}

TEST_CASE("a very stiff hub gives the clamped-free roots 1 + cos b cosh b = 0", "[beam_modes]") {
  const double j0 = 1e6;  // l = rho = 1, so j0 = J0
  const int count = 60;
  const BeamModes<double> modes(make_arm(1.0, 1.0, 1.0, j0, 0.0, 0.0), count);
  const double printed[] = {1.87510, 4.69409, 7.85476, 10.99554};
  for (int i = 0; i < 4; ++i) CHECK_THAT(modes[i].beta, WithinAbs(printed[i], 5e-6));  // printed to 5 decimals
  for (int i = 0; i < count; ++i) {
    // Independent reference: cos b + sech b = 0 solved here near (2i+1) pi/2.
    const double guess = (2 * i + 1) * pi / 2;
    const auto clamped = [](double b) { return std::cos(b) + 1 / std::cosh(b); };
    std::uintmax_t iterations = 100;
    const auto bracket = boost::math::tools::toms748_solve(clamped, guess - 0.6, guess + 0.6,
                                                           boost::math::tools::eps_tolerance<double>(50), iterations);
    const double reference = (bracket.first + bracket.second) / 2;
    const double b = modes[i].beta;
    CAPTURE(i, b, reference);
    // The finite hub moves a root by about 1/(j0 b^3) (first-order perturbation of F); 2x that, plus rounding.
    CHECK_THAT(b, WithinAbs(reference, 2 / (j0 * b * b * b) + 1e-13 * b));
    // (2i+1) pi/2 is the asymptote: exact up to 2 e^{-b} (cos b = -sech b).
    if (i >= 4) CHECK_THAT(b, WithinAbs(guess, 3 * std::exp(-b) + 2 / (j0 * b * b * b) + 1e-13 * b));
  }
}

TEST_CASE("no hub and no payload give the pinned-free roots tan b = tanh b", "[beam_modes]") {
  const int count = 60;
  const BeamModes<double> modes(make_arm(1.0, 1.0, 1.0, 0.0, 0.0, 0.0), count);
  const double printed[] = {3.92660, 7.06858, 10.21018};
  for (int i = 0; i < 3; ++i) CHECK_THAT(modes[i].beta, WithinAbs(printed[i], 5e-6));  // printed to 5 decimals
  for (int i = 3; i < count; ++i) {
    // (4i+1) pi/4 up to e^{-2b} (tanh b = 1 - 2 e^{-2b}); 1e-10 once b > 12, rounding 1e-13 b.
    const double asymptote = (4 * (i + 1) + 1) * pi / 4;
    CAPTURE(i);
    CHECK_THAT(modes[i].beta, WithinAbs(asymptote, 2 * std::exp(-2 * asymptote) + 1e-13 * asymptote));
  }
}

TEST_CASE("40 modes are orthonormal, orthogonal to rigid rotation, and satisfy the boundary conditions",
          "[beam_modes]") {
  const int count = 40;
  for (const NamedArm& named : test_arms()) {
    SECTION(named.name) {
      const ArmParameters<double>& arm = named.arm;
      const BeamModes<double> modes(arm, count);
      const double l = arm.length(), rho = arm.linear_density(), ei = arm.flexural_rigidity();
      const double j0 = arm.hub_inertia(), mp = arm.payload_mass(), jp = arm.payload_inertia();
      const Rule rule = composite_rule(l, modes[count - 1].beta);
      std::vector<std::vector<double>> values(count);
      for (int i = 0; i < count; ++i)
        for (double x : rule.nodes) values[static_cast<std::size_t>(i)].push_back(modes[i].shape(x));

      for (int i = 0; i < count; ++i) {
        const auto& mi = modes[i];
        const auto& vi = values[static_cast<std::size_t>(i)];
        CAPTURE(i, mi.beta);
        for (int j = 0; j <= i; ++j) {
          const auto& mj = modes[j];
          const auto& vj = values[static_cast<std::size_t>(j)];
          // The end values from the accessors: shape() is accurate to eps times the coefficients only, which a
          // heavy end (J0 = 1e6) multiplies.
          double inner = j0 * mi.base_slope() * mj.base_slope() + mp * mi.tip_value() * mj.tip_value() +
                         jp * mi.tip_slope() * mj.tip_slope();
          for (std::size_t k = 0; k < rule.nodes.size(); ++k) inner += rho * rule.weights[k] * vi[k] * vj[k];
          CAPTURE(j);
          // Kinetic-energy orthonormality of Sect. II; 1e-10 leaves room for 40-mode rounding (observed ~1e-13).
          CHECK_THAT(inner, WithinAbs(i == j ? 1.0 : 0.0, 1e-10));
        }
        // Orthogonality to the rigid rotation w = x (no net angular momentum), relative to sqrt(J) (Cauchy-Schwarz).
        double rigid = j0 * mi.base_slope() + mp * l * mi.tip_value() + jp * mi.tip_slope();
        for (std::size_t k = 0; k < rule.nodes.size(); ++k) rigid += rho * rule.weights[k] * rule.nodes[k] * vi[k];
        CHECK_THAT(rigid / std::sqrt(arm.total_inertia()), WithinAbs(0.0, 1e-10));

        // The four boundary conditions of Sect. II, each divided by its natural size (as the solver scales them).
        const double beta = mi.beta, omega2 = mi.frequency * mi.frequency, size = largest_coefficient(mi);
        const double b3 = std::pow(beta * l, 3);
        const double hub_weight = j0 / (rho * l * l * l) * b3, tip_inertia_weight = jp / (rho * l * l * l) * b3;
        const double tip_mass_weight = mp / (rho * l) * beta * l;
        CHECK_THAT(mi.shape(0) / size, WithinAbs(0.0, 1e-10));
        CHECK_THAT((ei * mi.shape(0, 2) + omega2 * j0 * mi.shape(0, 1)) / (ei * beta * beta * size * (1 + hub_weight)),
                   WithinAbs(0.0, 1e-10));
        CHECK_THAT((ei * mi.shape(l, 2) - omega2 * jp * mi.shape(l, 1)) /
                       (ei * beta * beta * size * (1 + tip_inertia_weight)),
                   WithinAbs(0.0, 1e-10));
        CHECK_THAT((ei * mi.shape(l, 3) + omega2 * mp * mi.shape(l)) /
                       (ei * beta * beta * beta * size * (1 + tip_mass_weight)),
                   WithinAbs(0.0, 1e-10));  // (as the two conditions above)
        // omega = beta^2 sqrt(EI/rho) (Sect. II).
        CHECK_THAT(mi.frequency, WithinRel(beta * beta * std::sqrt(ei / rho), 1e-14));
        // The end values agree with the shape (they come from the boundary conditions when an end is heavy).
        CHECK(mi.base_slope() > 0);
        CHECK_THAT(mi.base_slope(), WithinAbs(mi.shape(0, 1), 1e-10 * beta * size));
        CHECK_THAT(mi.tip_value(), WithinAbs(mi.shape(l), 1e-10 * size));
        CHECK_THAT(mi.tip_slope(), WithinAbs(mi.shape(l, 1), 1e-10 * beta * size));
      }
    }
  }
}

TEST_CASE("60 modes of every arm are finite, strictly increasing and distinct", "[beam_modes]") {
  for (const NamedArm& named : test_arms()) {
    CAPTURE(named.name);
    const BeamModes<double> modes(named.arm, 60);
    REQUIRE(modes.count() == 60);
    for (int i = 0; i < 60; ++i) {
      CAPTURE(i);
      CHECK(std::isfinite(modes[i].beta));
      CHECK(std::isfinite(modes[i].base_slope()));
      CHECK(std::isfinite(modes[i].tip_value()));
      // Distinct roots are at least ~pi apart for high modes; 1e-6 relative rules out a root found twice.
      if (i > 0) CHECK(modes[i].beta > modes[i - 1].beta * (1 + 1e-6));
    }
  }
}

TEST_CASE("a seeded random sweep of arms over many decades finds every requested root", "[beam_modes][sweep]") {
  // FLEXARM_SWEEP_COUNT raises the number of arms (default 300).
  const char* override_count = std::getenv("FLEXARM_SWEEP_COUNT");
  const int arms = override_count ? std::atoi(override_count) : 300;
  std::mt19937_64 generator(42);
  std::uniform_real_distribution<double> exponent(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto log_uniform = [&](double decades) { return std::pow(10.0, decades * exponent(generator)); };
  int checked = 0;
  for (int n = 0; n < arms; ++n) {
    const double l = log_uniform(1), rho = log_uniform(2), ei = log_uniform(3);
    // Dimensionless j0, m, jp log-uniform over 1e-8..1e8, or exactly zero one time in five.
    const auto weight = [&] { return unit(generator) < 0.2 ? 0.0 : log_uniform(8); };
    const double j0 = weight() * rho * l * l * l, mp = weight() * rho * l, jp = weight() * rho * l * l * l;
    const ArmParameters<double> arm = make_arm(l, rho, ei, j0, mp, jp);
    CAPTURE(n, l, rho, ei, j0, mp, jp);
    const BeamModes<double> all(arm, 60);  // throws NumericalLimit if the two counts disagree
    REQUIRE(all.count() == 60);
    for (int i = 1; i < 60; ++i) REQUIRE(all[i].beta > all[i - 1].beta);
    // The bound behind max_modes: b_n < (n + 3/2) pi.
    for (int i = 0; i < 60; ++i) REQUIRE(all[i].beta * l < (i + 1 + 1.5) * pi);
    // A shorter request finds the same first roots (no root depends on where the scan stops).
    const int fewer = 1 + n % 7;
    const BeamModes<double> some(arm, fewer);
    for (int i = 0; i < fewer; ++i) REQUIRE_THAT(some[i].beta, WithinRel(all[i].beta, 1e-14));
    ++checked;
  }
  CHECK(checked == arms);
}

TEST_CASE("the paper's coefficients of eq. (1) reproduce the shape where they are offered", "[beam_modes]") {
  const BeamModes<double> modes(flexarm::paper_arm<double>(), 10);
  const double l = modes.arm().length();
  int offered = 0;
  for (int i = 0; i < modes.count(); ++i) {
    const auto paper = modes[i].paper_coefficients();
    const double b = modes[i].beta * l;
    // Offered while cosh(b) <= 1/sqrt(eps), i.e. b <= ~18.7 for double.
    CHECK(paper.has_value() == (std::cosh(b) * std::sqrt(std::numeric_limits<double>::epsilon()) <= 1));
    if (!paper) continue;
    ++offered;
    for (double x : {0.0, 0.3 * l, 0.77 * l, l}) {
      const double bx = modes[i].beta * x;
      const double eq1 = paper->sin_coefficient * std::sin(bx) + paper->cos_coefficient * std::cos(bx) +
                         paper->sinh_coefficient * std::sinh(bx) + paper->cosh_coefficient * std::cosh(bx);
      // Eq. (1) cancels by ~cosh(b): its error is eps cosh(b) times the coefficients' size.
      CHECK_THAT(eq1, WithinAbs(modes[i].shape(x), 8 * std::numeric_limits<double>::epsilon() * std::cosh(b) *
                                                        largest_coefficient(modes[i])));
    }
  }
  CHECK(offered >= 4);
}

TEST_CASE("deflection sums the modes", "[beam_modes]") {
  const BeamModes<double> modes(flexarm::paper_arm<double>(), 3);
  const Eigen::Vector3d delta(0.01, -0.002, 0.0005);
  const double x = 0.5;
  const double expected = modes[0].shape(x) * delta(0) + modes[1].shape(x) * delta(1) + modes[2].shape(x) * delta(2);
  CHECK_THAT(modes.deflection(x, delta), WithinRel(expected, 1e-15));  // a sum of three products: a few ulps
  CHECK_THROWS_AS(modes.deflection(x, Eigen::Vector2d(0.0, 0.0)), flexarm::InvalidInput);
}

TEST_CASE("long double modes agree with double", "[beam_modes]") {
  const BeamModes<double> in_double(flexarm::paper_arm<double>(), 40);
  const BeamModes<long double> in_long(flexarm::paper_arm<long double>(), 40);
  for (int i = 0; i < 40; ++i) {
    CAPTURE(i);
    // Both are correct to their own precision: double's ~1e-16 relative root error, with margin.
    CHECK_THAT(static_cast<double>(in_long[i].beta), WithinRel(in_double[i].beta, 1e-14));
    CHECK_THAT(static_cast<double>(in_long[i].base_slope()), WithinRel(in_double[i].base_slope(), 1e-12));
  }
}

TEST_CASE("invalid mode counts and evaluation points are rejected with their range", "[beam_modes]") {
  const auto arm = flexarm::paper_arm<double>();
  for (int bad : {0, -3, flexarm::max_modes<double>() + 1}) {
    CAPTURE(bad);
    CHECK_THROWS_MATCHES(BeamModes<double>(arm, bad), flexarm::InvalidInput,
                         Catch::Matchers::Predicate<flexarm::InvalidInput>(
                             [](const flexarm::InvalidInput& e) { return e.field() == "modes"; }));
    CHECK_THROWS_WITH(BeamModes<double>(arm, bad),
                      Contains("modes = " + std::to_string(bad)) &&
                          Contains("1 to " + std::to_string(flexarm::max_modes<double>())));
  }
  const BeamModes<double> modes(arm, 2);
  CHECK_THROWS_WITH(modes[0].shape(-0.1), Contains("x = -0.1") && Contains("[0, " + flexarm::detail::format_value(0.7) + "]"));
  CHECK_THROWS_WITH(modes[0].shape(0.8), Contains("x = 0.8"));
  CHECK_THROWS_WITH(modes[0].shape(0.3, 4), Contains("derivative = 4") && Contains("0 to 3"));
  CHECK_THROWS_AS(modes[0].shape(std::nan("")), flexarm::InvalidInput);
}

TEST_CASE("max_modes: double resolves at least 60 modes and the limit itself works", "[beam_modes]") {
  CHECK(flexarm::max_modes<double>() >= 60);
  CHECK(flexarm::max_modes<long double>() >= flexarm::max_modes<double>());
  const BeamModes<double> modes(make_arm(1.0, 1.0, 1.0, 0.01, 0.1, 0.001), flexarm::max_modes<double>());
  const double last = modes[modes.count() - 1].beta;
  CHECK(std::isfinite(std::cosh(last)));  // the documented reason for the limit
  CHECK(std::isfinite(modes[modes.count() - 1].base_slope()));
}
