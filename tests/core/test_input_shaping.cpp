// Input-shaping baselines (Singer-Seering ZV, ZVD, EI): the defining properties of each shaper, their convolution
// over the modes, and the shaped rigid bang-bang torque (peak tau_max, rest-to-rest rigidly, modes cancelled).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <flexarm/flexarm.hpp>
#include <flexarm/input_shaping.hpp>

using flexarm::InputShaper;
using flexarm::ModalModel;
using flexarm::ShaperType;

namespace {
/// int tau(s) e^(-i omega s) ds of a piecewise-constant torque, exactly: the residual of an undamped mode after the
/// command is |gain| |F| / omega in amplitude sqrt(delta^2 + (delta'/omega)^2).
std::complex<double> spectrum(const flexarm::PiecewiseConstantTorque<double>& torque, double omega) {
  std::complex<double> sum(0, 0);
  const std::complex<double> i(0, 1);
  for (std::size_t k = 0; k < torque.levels().size(); ++k)
    sum += torque.levels()[k] * (std::exp(-i * omega * torque.times()[k]) - std::exp(-i * omega * torque.times()[k + 1])) /
           (i * omega);
  return sum;
}
}  // namespace

TEST_CASE("ZV, ZVD and EI: zero (or V) vibration at the design frequency, insensitivity as designed", "[shaping]") {
  const double omega = 25.0;
  const double zeta = GENERATE(0.0, 0.05);
  CAPTURE(zeta);
  const auto zv = flexarm::make_shaper(ShaperType::zv, omega, zeta);
  const auto zvd = flexarm::make_shaper(ShaperType::zvd, omega, zeta);
  const auto ei = flexarm::make_shaper(ShaperType::ei, omega, zeta);
  const double period = 2 * M_PI / (omega * std::sqrt(1 - zeta * zeta));
  // closed forms of the shapers' impulse times and amplitudes: a few ulps
  CHECK(zv.duration() == Approx(period / 2).epsilon(1e-14));
  CHECK(zvd.duration() == Approx(period).epsilon(1e-14));
  CHECK(ei.duration() == Approx(period).epsilon(1e-14));
  for (const auto* shaper : {&zv, &zvd, &ei}) {
    double sum = 0;
    for (const auto& impulse : shaper->impulses()) sum += impulse.amplitude;
    CHECK(sum == Approx(1).epsilon(1e-15));  // amplitudes in closed form summing to 1: a few ulps
  }
  // the residual of the mode a shaper is designed for vanishes but for rounding of its few impulses
  CHECK(zv.residual_ratio(omega, zeta) < 1e-15);
  CHECK(zvd.residual_ratio(omega, zeta) < 1e-15);
  // ZVD: the derivative vanishes too, so the residual grows as eps^2; ZV as eps.
  const double eps = 1e-3;
  if (zeta == 0) CHECK(zv.residual_ratio(omega * (1 + eps), zeta) == Approx(M_PI / 2 * eps).epsilon(0.01));
  CHECK(zv.residual_ratio(omega * (1 + eps), zeta) > 1e-4);
  CHECK(zvd.residual_ratio(omega * (1 + eps), zeta) < 1e-5);
  if (zeta == 0) {
    // EI: V at the design frequency, a maximum there, zeros at cos(omega pi / omega_0) = -(1 - V) / (1 + V).
    CHECK(ei.residual_ratio(omega) == Approx(0.05).epsilon(1e-12));
    CHECK(ei.residual_ratio(omega * (1 + eps)) < 0.05);
    CHECK(ei.residual_ratio(omega * (1 - eps)) < 0.05);
    const double zero = std::acos(-0.95 / 1.05) / M_PI;  // omega / omega_0 of the upper zero
    CHECK(ei.residual_ratio(omega * zero) < 1e-12);
    CHECK(ei.residual_ratio(omega * (2 - zero)) < 1e-12);
    // The band of frequency ratios around 1 where V <= 5 %: ZVD's is cos^2(pi r / 2) <= 0.05, +-14.4 %;
    // EI's reaches beyond its zeros (+-14 %) to about +-20 %.
    auto band = [&](const InputShaper<double>& shaper) {
      double r = 0;
      while (shaper.residual_ratio(omega * (1 + r)) <= 0.05 + 1e-12 && shaper.residual_ratio(omega * (1 - r)) <= 0.05 + 1e-12)
        r += 1e-4;
      return r;
    };
    // the scan's 1e-4 step in r, doubled
    CHECK(band(zvd) == Approx(1 - 2 * std::acos(std::sqrt(0.05)) / M_PI).margin(2e-4));
    CHECK(band(ei) > 0.19);
    CHECK(band(ei) < 0.22);
  }
}

TEST_CASE("shapers convolved over the modes: every mode cancelled, durations add", "[shaping]") {
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  const auto type = GENERATE(ShaperType::zv, ShaperType::zvd, ShaperType::ei);
  const auto shaper = flexarm::shaper_for_modes(model, type);
  double duration = 0;
  for (int i = 0; i < 3; ++i) duration += flexarm::make_shaper(type, model.frequencies()(i)).duration();
  CHECK(shaper.duration() == Approx(duration).epsilon(1e-14));  // sums of three durations: a few ulps
  CHECK(shaper.impulses().size() == (type == ShaperType::zv ? 8u : 27u));
  for (int i = 0; i < 3; ++i)
    CHECK(shaper.residual_ratio(model.frequencies()(i)) <= (type == ShaperType::ei ? 0.05 + 1e-12 : 1e-14));
}

TEST_CASE("the shaped rigid bang-bang: peak tau_max, rigidly rest-to-rest, residual = V x unshaped", "[shaping]") {
  const auto model = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  const double J = model.total_inertia(), travel = M_PI / 2, limit = GENERATE(1.0, 3.0);
  const auto bang = flexarm::rigid_bang_bang(J, travel, limit);
  CHECK(bang.duration() == Approx(2 * std::sqrt(J * travel / limit)).epsilon(1e-15));  // a closed form: an ulp or two
  const auto type = GENERATE(ShaperType::zv, ShaperType::zvd, ShaperType::ei);
  const auto shaper = flexarm::shaper_for_modes(model, type);
  const auto shaped = flexarm::shaped_bang_bang(model, travel, limit, type);
  // sums of durations, the peak by construction: a few ulps
  CHECK(shaped.duration() == Approx(bang.duration() + shaper.duration()).epsilon(1e-14));
  CHECK(shaped.peak() <= limit * (1 + 1e-14));
  // Rigid body: zero net impulse, and the travel int (T - s) tau(s) ds / J.
  double impulse = 0, moment = 0;
  const double T = shaped.duration();
  for (std::size_t k = 0; k < shaped.levels().size(); ++k) {
    const double a = shaped.times()[k], b = shaped.times()[k + 1];
    impulse += shaped.levels()[k] * (b - a);
    moment += shaped.levels()[k] * ((T - a) * (T - a) - (T - b) * (T - b)) / 2;
  }
  // the impulse and the moment summed over the ~100 levels of the convolved steps: rounding of the sum, 1e-12 of the
  // move
  CHECK(impulse == Approx(0).margin(1e-12));
  CHECK(moment / J == Approx(travel).epsilon(1e-12));
  for (double error : {0.0, 0.1, -0.2}) {
    for (int i = 0; i < 3; ++i) {
      const double omega = model.frequencies()(i) * (1 + error);
      CHECK(std::abs(spectrum(shaped, omega)) ==
            // |spectrum| <= the total impulse ~ 1: the convolution theorem, rounded over ~100 levels
            Approx(std::abs(spectrum(bang, omega)) * shaper.residual_ratio(omega)).margin(1e-12));
    }
  }
}

TEST_CASE("input shaping: validation by field", "[shaping][errors]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(flexarm::make_shaper(ShaperType::zv, 0.0), Contains("frequency = 0 is invalid"));
  CHECK_THROWS_WITH(flexarm::make_shaper(ShaperType::zv, 10.0, 1.0), Contains("damping = 1 is invalid"));
  CHECK_THROWS_WITH(flexarm::make_shaper(ShaperType::ei, 10.0, 0.0, 0.0), Contains("tolerance = 0 is invalid"));
  CHECK_THROWS_WITH(flexarm::rigid_bang_bang(1.0, 1.0, 0.0), Contains("torque_limit = 0 is invalid"));
  CHECK_THROWS_WITH(flexarm::rigid_bang_bang(1.0, 1.0, -2.0), Contains("a finite value > 0 [N m]"));
  CHECK_THROWS_AS(InputShaper<double>({{-1.0, 1.0}}), flexarm::InvalidInput);
}
