// Bad input to excite() and identify(): every case names its field, the value and the allowed range
// (flexarm::InvalidInput), or throws the typed IdentificationError when the data cannot give a model.
#include <catch2/catch.hpp>
#include <cmath>
#include <flexarm/identification/identification.hpp>
#include <stdexcept>
#include <type_traits>

#include "experiment.hpp"
#include "flexarm_error.hpp"

using namespace flexarm;
using namespace flexarm::identification;

namespace {

/// A small valid record: 6 s, 1.5 s periods, 1-30 Hz, from the one-sample CVODE map (no noise: none is needed).
const testing::Record& record() {
  static const testing::Record data = [] {
    ExcitationRequest r;
    r.duration = 6;
    r.high_hz = 30;
    const auto clean = testing::simulate_experiment(testing::ten_mode_arm(), excite(r));
    return testing::measure(clean, 1.0);
  }();
  return data;
}

IdentificationOptions band_1_30() {
  IdentificationOptions o;
  o.high_hz = 30;
  return o;
}

void expect_invalid(const std::function<void()>& call, const std::string& field, const std::string& words) {
  try {
    call();
    FAIL("no exception; expected InvalidInput on " << field);
  } catch (const InvalidInput& error) {
    CHECK(error.field() == field);
    CHECK_THAT(error.what(), Catch::Contains(words));
  }
}

}  // namespace

TEST_CASE("the record as given identifies (the reference for the bad cases below)") {
  const auto& d = record();
  const auto id = identify(d.t, d.torque, d.clamped, band_1_30());
  CHECK(id.model.modes() == 3);
}

TEST_CASE("identify: missing, non-finite and mismatched values") {
  const auto& d = record();
  auto tau = d.torque;
  tau[100] = std::nan("");
  expect_invalid([&] { identify(d.t, tau, d.clamped, band_1_30()); }, "tau[100]", "a finite value");
  auto theta = d.clamped;
  theta[7] = HUGE_VAL;
  expect_invalid([&] { identify(d.t, d.torque, theta, band_1_30()); }, "theta_c[7]", "a finite value");
  auto shorter = d.clamped;
  shorter.pop_back();
  expect_invalid([&] { identify(d.t, d.torque, shorter, band_1_30()); }, "theta_c", "one per time");
  auto options = band_1_30();
  options.tip_sensor = TipSensor::angle;  // and no tip signal
  expect_invalid([&] { identify(d.t, d.torque, d.clamped, options); }, "tip", "one per time");
}

TEST_CASE("identify: the time grid must be uniform and increasing") {
  const auto& d = record();
  auto t = d.t;
  t[50] += 0.1e-3;  // a tenth of a sample late
  expect_invalid([&] { identify(t, d.torque, d.clamped, band_1_30()); }, "t[50]", "uniform sampling");
  t = d.t;
  std::swap(t[10], t[11]);
  expect_invalid([&] { identify(t, d.torque, d.clamped, band_1_30()); }, "t[11]", "strictly increasing");
  const std::vector<double> few(20, 0.0);
  expect_invalid([&] { identify(few, few, few, band_1_30()); }, "t", "at least 64 samples");
}

TEST_CASE("identify: the band, the periods and the excited lines") {
  const auto& d = record();
  auto options = band_1_30();
  options.high_hz = 600;  // Nyquist is 500 Hz
  expect_invalid([&] { identify(d.t, d.torque, d.clamped, options); }, "high_hz", "(1, 500) Hz");
  options = band_1_30();
  options.low_hz = 0.1;  // below the 1 / 1.5 s line spacing
  expect_invalid([&] { identify(d.t, d.torque, d.clamped, options); }, "low_hz", "line spacing");
  // Two periods only: one is dropped, and one cannot give the noise.
  const std::vector<double> t(d.t.begin(), d.t.begin() + 3000), tau(d.torque.begin(), d.torque.begin() + 3000),
      theta(d.clamped.begin(), d.clamped.begin() + 3000);
  options = band_1_30();
  options.period = 1.5;
  expect_invalid([&] { identify(t, tau, theta, options); }, "t", "at least 3 whole periods");
  options.period = 1.5004;
  expect_invalid([&] { identify(d.t, d.torque, d.clamped, options); }, "period", "a whole number");
  // A band where nothing was excited (the torque has lines up to 30 Hz only).
  options = band_1_30();
  options.low_hz = 40;
  options.high_hz = 90;
  expect_invalid([&] { identify(d.t, d.torque, d.clamped, options); }, "high_hz", "excited lines");
}

TEST_CASE("identify: a mode the excitation never reached, a fit that does not converge") {
  const auto& d = record();
  // 1-30 Hz excites the first three modes; five asked for: the data cannot show them.
  auto options = band_1_30();
  options.modes = 5;
  CHECK_THROWS_AS(identify(d.t, d.torque, d.clamped, options), IdentificationError);
  options = band_1_30();
  options.max_evaluations = 1;
  CHECK_THROWS_AS(identify(d.t, d.torque, d.clamped, options), IdentificationError);
  // Caught as any flexarm refusal, of its own kind, and still a std::runtime_error.
  static_assert(std::is_convertible_v<IdentificationError*, std::exception*>, "one unambiguous std::exception");
  CHECK_THAT(testing::flexarm_error_message<std::runtime_error>(Status::identification_failure,
                                                                [&] { identify(d.t, d.torque, d.clamped, options); }),
             Catch::Contains("max_evaluations = 1"));
}

TEST_CASE("excite: the band, the duration and the limit") {
  ExcitationRequest r;
  r.high_hz = 500;
  expect_invalid([&] { excite(r); }, "high_hz", "(1, 500) Hz");
  r = {};
  r.low_hz = 0;
  expect_invalid([&] { excite(r); }, "low_hz", "(0, 500) Hz");
  r = {};
  r.torque_limit = -1;
  expect_invalid([&] { excite(r); }, "torque_limit", "> 0");
  r = {};
  r.periods = 2;
  expect_invalid([&] { excite(r); }, "periods", "at least 3");
  r = {};
  r.duration = 0.004;
  expect_invalid([&] { excite(r); }, "duration", "4 samples a period");
  r = {};
  r.duration = 0.4;  // 0.1 s periods: 10 Hz lines, one in [1, 10]
  r.high_hz = 10;
  expect_invalid([&] { excite(r); }, "high_hz", "at least two lines");
}
