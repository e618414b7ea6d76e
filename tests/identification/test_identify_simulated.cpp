// Identification of the 10-mode arm from one simulated experiment (an independent CVODE integration, a
// quantised noisy encoder and a noisy torque record): accuracy, honest uncertainties, the plan made with the
// identified model on the true plant, and the robustness cases of docs/identification.md.
#include <catch2/catch.hpp>
#include <flexarm/identification/identification.hpp>
#include <flexarm/planner.hpp>
#include <flexarm/simulation/laws.hpp>
#include <flexarm/simulation/simulator.hpp>
#include <random>
#include <sstream>

#include "experiment.hpp"

using namespace flexarm;
using namespace flexarm::identification;
using flexarm::testing::ten_mode_arm;

namespace {

ExcitationRequest request(double duration) {
  ExcitationRequest r;  // 1-80 Hz, 1 kHz, 1 N m, 4 periods
  r.duration = duration;
  r.model = ten_mode_arm();
  return r;
}

const Excitation& excitation_40s() {
  static const Excitation e = excite(request(40));
  return e;
}

const testing::CleanRecord& clean_40s() {
  static const auto record = testing::simulate_experiment(ten_mode_arm(), excitation_40s());
  return record;
}

IdentifiedModel run_identification(const testing::Record& data, IdentificationOptions options = {}) {
  if (options.tip_sensor == TipSensor::angle) options.tip = data.tip;
  if (options.tip_sensor == TipSensor::acceleration) options.tip = data.tip_acceleration;
  return identify(data.t, data.torque, data.clamped, options);
}

/// The nominal case, identified once for every section that looks at it.
const IdentifiedModel& nominal() {
  static const IdentifiedModel id = [] {
    IdentificationOptions options;
    options.tip_sensor = TipSensor::angle;
    return run_identification(testing::measure(clean_40s(), 1.0), options);
  }();
  return id;
}

/// Relative errors of the reported modes and of J, and the worst |error| / sigma over all of them.
struct Errors {
  double inertia = 0, frequency = 0, gain = 0, damping = 0, tip = 0;
  double worst_sigmas = 0;
  std::string text;
};

Errors errors_of(const IdentifiedModel& id, const ModalModel<double>& truth, bool tip) {
  Errors e;
  std::ostringstream out;
  out.precision(3);
  const auto track = [&](double value, double true_value, double sigma, double& worst_relative, const char* name,
                         int mode) {
    const double relative = std::abs(value / true_value - 1);
    worst_relative = std::max(worst_relative, relative);
    e.worst_sigmas = std::max(e.worst_sigmas, std::abs(value - true_value) / sigma);
    out << name << mode << " " << relative << " (" << std::abs(value - true_value) / sigma << " sigma)  ";
  };
  track(id.model.total_inertia(), truth.total_inertia(), id.total_inertia_sigma, e.inertia, "J", 0);
  for (int i = 0; i < id.model.modes(); ++i) {
    track(id.model.frequencies()(i), truth.frequencies()(i), id.frequency_sigma(i), e.frequency, "w", i + 1);
    track(id.model.input_gains()(i), truth.input_gains()(i), id.input_gain_sigma(i), e.gain, "g", i + 1);
    track(id.model.damping()(i), truth.damping()(i), id.damping_sigma(i), e.damping, "z", i + 1);
    if (tip) track(id.model.tip_gains()(i), truth.tip_gains()(i), id.tip_gain_sigma(i), e.tip, "t", i + 1);
  }
  e.text = out.str();
  return e;
}

/// The accuracy the identification must reach on these records: frequencies 2e-4, J 3e-3, |g| 5e-3, zeta 5e-2.
void check_required_accuracy(const Errors& e) {
  // the requirement, relative: what a plan made on the identified model needs to leave the arm near rest (below)
  CHECK(e.frequency < 2e-4);
  CHECK(e.inertia < 3e-3);
  CHECK(e.gain < 5e-3);
  CHECK(e.damping < 5e-2);
}

std::string all_warnings(const IdentifiedModel& id) {
  std::string text;
  for (const auto& w : id.warnings) text += w + "\n";
  return text;
}

bool warns(const IdentifiedModel& id, const std::string& words) {
  return all_warnings(id).find(words) != std::string::npos;
}

}  // namespace

TEST_CASE("the one-sample CVODE map is CVODE restarted at every hold edge") {
  // 3 s of the experiment both ways (the full restarting run costs ~0.55 s per simulated second).
  auto short_request = request(3);
  short_request.periods = 3;
  const Excitation e = excite(short_request);
  const auto fast = testing::simulate_experiment(ten_mode_arm(), e, 0.02);
  const auto reference = testing::simulate_experiment_restarting(ten_mode_arm(), e, 0.02);
  double worst = 0, peak = 0;
  for (std::size_t k = 0; k < fast.clamped.size(); ++k) {
    worst = std::max(worst, std::abs(fast.clamped[k] - reference.clamped[k]));
    peak = std::max(peak, std::abs(reference.clamped[k]));
  }
  INFO("one-sample map vs restarting CVODE over 3 s: max |d theta_c| = " << worst << " rad of " << peak
                                                                         << "; restarting run " << reference.seconds
                                                                         << " s, map " << fast.seconds << " s");
  // Both integrate at rtol <= 1e-10 (measured ~1e-11 of the peak): 1e-8 of the peak is 1000 x below the
  // encoder's noise (1e-5 rad on ~0.03 rad).
  CHECK(worst < 1e-8 * peak);
}

TEST_CASE("the held responses are the sampled plant's") {
  // theta_c after a unit torque held for one sample, from the closed-form held modes (a1, a2, b1, b2) and from
  // the CVODE one-sample map: two independent routes to the same sampled pulse response.
  const auto& plant = ten_mode_arm();
  const double h = 1e-3;
  const auto map = testing::one_sample_by_cvode(plant, h, 0);
  const int n = plant.modes();
  Eigen::VectorXd x = map.input;
  std::vector<HeldMode> modes;
  for (int i = 0; i < n; ++i) modes.emplace_back(plant.frequencies()(i), plant.damping()(i), h);
  Eigen::VectorXd now = Eigen::VectorXd::Zero(n), before = Eigen::VectorXd::Zero(n);
  double worst = 0, peak = 0;
  for (int k = 1; k <= 400; ++k) {
    // Held difference equations driven by tau_0 = 1 (tau_k = 0 after): delta at sample k.
    double held = h * h / 2 * (2 * k - 1) / plant.total_inertia();  // rigid: theta_k = h^2 (2k - 1) / (2 J)
    for (int i = 0; i < n; ++i) {
      const HeldMode& m = modes[static_cast<std::size_t>(i)];
      const double next = -m.a1 * now(i) - m.a2 * before(i) + (k == 1 ? m.b1 : k == 2 ? m.b2 : 0.0);
      before(i) = now(i);
      now(i) = next;
      held += plant.input_gains()(i) * plant.input_gains()(i) * next;
    }
    const double simulated = x(0) + plant.input_gains().dot(x.segment(2, n));
    worst = std::max(worst, std::abs(held - simulated));
    peak = std::max(peak, std::abs(simulated));
    x = map.transition * x;
  }
  INFO("held pulse response vs CVODE, 400 samples: worst difference " << worst / peak << " of the peak");
  CHECK(worst < 1e-9 * peak);  // CVODE's single steps at rtol 1e-13, accumulated over 400 samples
}

TEST_CASE("the excitation: exact lines, within the limit, no drift") {
  const Excitation& e = excitation_40s();
  REQUIRE(e.period_samples == 10000);
  REQUIRE(e.first_line == 10);
  REQUIRE(e.last_line == 800);
  double peak = 0;
  for (double v : e.torque) peak = std::max(peak, std::abs(v));
  CHECK(peak <= 1.0);
  CHECK(peak == Approx(1.0).epsilon(1e-12));  // the excitation is scaled so its peak is the limit: one division
  // Clipping brings Schroeder's 2.09 down (measured 1.57).
  CHECK(e.crest_factor < 1.65);
  // No net impulse and the first moment zero (to rounding): theta returns to 0 at the end of every period.
  double sum = 0, moment = 0;
  for (int k = 0; k < e.period_samples; ++k) {
    sum += e.torque[static_cast<std::size_t>(k)];
    moment += k * e.torque[static_cast<std::size_t>(k)];
  }
  // a sum of 1e4 values of size <= 1: rounding ~1e4 eps; the moment weighs each by k <= 1e4 (1e-5 of the count, with
  // room for the sum's rounding growing with k)
  CHECK(std::abs(sum) < 1e-9);
  CHECK(std::abs(moment) < 1e-5 * e.period_samples);
  REQUIRE(e.excursion);
  INFO("crest factor " << e.crest_factor << ", rms " << e.rms_torque << " N m, excursion max |theta| "
                       << e.excursion->max_angle << " rad, |theta_c| " << e.excursion->max_clamped_angle << " rad, end "
                       << e.excursion->end_angle << " rad");
  // rad: the plant's theta after whole periods of zero impulse and moment, to CVODE's rtol
  CHECK(std::abs(e.excursion->end_angle) < 1e-9);
  CHECK(e.crest_factor < 2);  // peak / rms, what the torque limit costs in excitation: measured 1.57
  // The simulated plant agrees: theta_c is back at its start after 4 periods (to the modes' ringing).
  CHECK(e.excursion->max_angle < 0.1);
  // Periodic: every period is the first.
  for (int m = 1; m < e.periods; ++m)
    CHECK(e.torque[static_cast<std::size_t>(m * e.period_samples + 123)] == e.torque[123]);
}

TEST_CASE("identification of the 10-mode arm from a 40 s experiment") {
  const IdentifiedModel& id = nominal();
  const Errors e = errors_of(id, ten_mode_arm().truncated(3), true);
  INFO("40 s, 1-80 Hz: " << e.text << " chi2/dof " << id.weighted_residual << ", fitted modes " << id.fitted.size()
                         << "\n"
                         << all_warnings(id));
  CHECK(id.weighted_residual < 2);  // chi2/dof ~ 1 when the noise estimate is right: measured 1.00 to 1.23 here
  // and in the cases below (friction the model lacks included)
  // The requirement, and (second line) what a careful fit reaches here (measured about half of it).
  check_required_accuracy(e);
  CHECK(e.frequency < 2e-5);
  CHECK(e.inertia < 6e-4);
  CHECK(e.gain < 5e-4);
  CHECK(e.damping < 5e-3);
  CHECK(e.tip < 1e-3);
  // Every true value within 3 standard uncertainties, and the residual as the noise predicts.
  CHECK(e.worst_sigmas < 3);
  CHECK(id.weighted_residual < 1.3);
  CHECK(id.weighted_residual > 0.8);
  // The fit found the band's five modes and the sixth just above it (84.6 Hz).
  REQUIRE(id.fitted.size() >= 6);
  CHECK(id.fitted[5].frequency / ten_mode_arm().frequencies()(5) == Approx(1).epsilon(0.02));
  CHECK(id.warnings.empty());
}

TEST_CASE("a tip accelerometer gives the tip gains too") {
  // An accelerometer sees the modes the fit leaves out at full strength (their acceleration does not fade with
  // frequency as their deflection does), so it is read over 1-40 Hz, well below the unfitted 7th mode; over
  // 1-80 Hz the tip gains were measured up to 1.4e-3 off (docs/identification.md).
  IdentificationOptions options;
  options.tip_sensor = TipSensor::acceleration;
  options.high_hz = 40;
  const auto id = run_identification(testing::measure(clean_40s(), 1.0), options);
  const Errors e = errors_of(id, ten_mode_arm().truncated(3), true);
  INFO("tip accelerometer, 1-40 Hz: " << e.text << " chi2/dof " << id.weighted_residual << "\n" << all_warnings(id));
  CHECK(id.weighted_residual < 2);  // chi2/dof, as for the 40 s record
  // The collocated values to the requirement; the tip gains to the angle sensor's 1e-3 (measured 1.8e-4 at
  // worst); every value within 3 standard uncertainties.
  check_required_accuracy(e);
  CHECK(e.tip < 1e-3);
  CHECK(e.worst_sigmas < 3);
}

TEST_CASE("a plan made with the identified model leaves the true plant at rest") {
  const IdentifiedModel& id = nominal();
  const auto& plant = ten_mode_arm();
  const double T = 1, final_angle = M_PI / 2;
  const auto plan = plan_rest_to_rest(id.model, RestToRest<double>{0, final_angle, T});
  simulation::SimulationOptions options;
  options.breakpoints = {T};
  const auto result = simulation::simulate(plant, simulation::feedforward_law(plan), {}, {0.0, T}, options);
  const auto& end = result.samples.back();
  // The envelope of what the unshaped rigid bang-bang leaves: 4 tau_max g_i / omega_i^2, tau_max = 4 J dtheta / T^2.
  const double tau_max = 4 * plant.total_inertia() * final_angle / (T * T);
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    const double omega = plant.frequencies()(i);
    const double amplitude = std::hypot(end.deflection(i), end.deflection_rate(i) / omega);
    const double envelope = 4 * tau_max * plant.input_gains()(i) / (omega * omega);
    worst = std::max(worst, amplitude / envelope);
  }
  INFO("90 deg in 1 s planned on the identified model: worst planned mode's residual "
       << worst * 100 << " % of the rigid bang-bang envelope");
  // of the unshaped envelope: 0.1 %, a residual a thousand times below the rigid bang-bang's
  CHECK(worst < 1e-3);
}

TEST_CASE("robustness: a short experiment, ten times the noise, friction the model lacks") {
  SECTION("10 s (2.5 s periods, 0.4 Hz lines)") {
    const auto clean = testing::simulate_experiment(ten_mode_arm(), excite(request(10)));
    const auto id = run_identification(testing::measure(clean, 1.0));
    const Errors e = errors_of(id, ten_mode_arm().truncated(3), false);
    INFO("10 s: " << e.text << " chi2/dof " << id.weighted_residual << "\n" << all_warnings(id));
    CHECK(id.weighted_residual < 2);  // chi2/dof, as for the 40 s record
    check_required_accuracy(e);
    // Measured 3.5 sigma at worst (omega_2): 2.5 s periods leave a start-up transient that each period's own
    // leakage fit removes, which makes the noise estimate slightly optimistic near the resonances.
    CHECK(e.worst_sigmas < 4);
  }
  SECTION("noise 10 x larger on the encoder and the torque record") {
    testing::Measurement loud;
    loud.angle_noise = 1e-4;
    loud.torque_noise = 0.05;
    loud.seed = 7;
    const auto id = run_identification(testing::measure(clean_40s(), 1.0, loud));
    const Errors e = errors_of(id, ten_mode_arm().truncated(3), false);
    INFO("noise x10: " << e.text << " chi2/dof " << id.weighted_residual << "\n" << all_warnings(id));
    CHECK(id.weighted_residual < 2);  // chi2/dof, as for the 40 s record
    check_required_accuracy(e);
    CHECK(e.worst_sigmas < 3);
  }
  SECTION("viscous joint friction b = 0.02 N m s/rad (time constant J / b = 20 s)") {
    const auto clean = testing::simulate_experiment(ten_mode_arm(), excitation_40s(), 0.02);
    const auto id = run_identification(testing::measure(clean, 1.0));
    const Errors e = errors_of(id, ten_mode_arm().truncated(3), false);
    INFO("friction: " << e.text << " chi2/dof " << id.weighted_residual << "\n" << all_warnings(id));
    CHECK(id.weighted_residual < 2);  // chi2/dof, as for the 40 s record
    // The model lacks the friction: the values stay within the requirement (J measured 1.7e-3 off, 3.9 sigma),
    // the uncertainties no longer cover it.
    check_required_accuracy(e);
  }
}

TEST_CASE("a band that misses a mode says so") {
  const auto data = testing::measure(clean_40s(), 1.0);
  SECTION("the third mode (22.9 Hz) above a 1-20 Hz band") {
    IdentificationOptions options;
    options.high_hz = 20;
    try {
      const auto id = run_identification(data, options);
      INFO(all_warnings(id));
      CHECK(warns(id, "mode 3"));
      CHECK(warns(id, "outside the band"));
    } catch (const IdentificationError& error) {
      CHECK(std::string(error.what()).find("asked for") != std::string::npos);
    }
  }
  SECTION("the first mode (4.05 Hz) below a 5-80 Hz band") {
    IdentificationOptions options;
    options.low_hz = 5;
    const auto id = run_identification(data, options);
    INFO(all_warnings(id));
    CHECK(warns(id, "mode 1"));
    CHECK(warns(id, "outside the band"));
  }
}

TEST_CASE("a random excitation: the whole record, its leakage fitted") {
  // White torque, uniform in [-1, 1] N m and held, over 40 s: nothing repeats, the joint wanders off and ends
  // moving. One DFT of the record with the transient terms of the fit gives no leakage bias at all.
  Excitation random;
  random.sample_rate = 1000;
  random.period_samples = 40000;
  random.periods = 1;
  std::mt19937_64 generator(11);
  std::uniform_real_distribution<double> level(-1, 1);
  for (int k = 0; k < random.period_samples; ++k) random.torque.push_back(level(generator));
  const auto data = testing::measure(testing::simulate_experiment(ten_mode_arm(), random), 1.0);
  const auto id = run_identification(data);
  REQUIRE(id.estimate == SpectralEstimate::whole_record);
  const Errors e = errors_of(id, ten_mode_arm().truncated(3), false);
  INFO("random 40 s, whole record: " << e.text << " chi2/dof " << id.weighted_residual << "\n" << all_warnings(id));
  CHECK(id.weighted_residual < 2);  // chi2/dof, as for the 40 s record
  // The requirement of the periodic experiment holds; the uncertainties come from a local noise estimate.
  check_required_accuracy(e);
  CHECK(e.worst_sigmas < 3);
}

TEST_CASE("a record treated as not periodic: the Welch estimate is never silent") {
  // The Welch path is weak on this lightly damped arm (docs/identification.md): it must then fail with a typed
  // error or warn, never return a model without saying how it was estimated.
  IdentificationOptions options;
  options.estimate = SpectralEstimate::welch;
  options.welch_segment = 10000;
  try {
    const auto id = run_identification(testing::measure(clean_40s(), 1.0), options);
    CHECK(warns(id, "Welch"));
  } catch (const IdentificationError& error) {
    CHECK(std::string(error.what()).find("asked for") != std::string::npos);
  }
}

TEST_CASE("the period of a narrow-band excitation is detected exactly") {
  // 1-10 Hz: the torque's autocorrelation peak at the period is ~100 samples wide, and its top must be found, not
  // the first lag above 0.9 (which read 2496 samples for the true 2500, 0.4006 Hz lines).
  auto narrow = request(10);
  narrow.high_hz = 10;
  const Excitation e = excite(narrow);
  REQUIRE(e.period_samples == 2500);
  const auto data = testing::measure(testing::simulate_experiment(ten_mode_arm(), e), 1.0);
  IdentificationOptions options;
  options.modes = 1;
  options.high_hz = 10;
  const auto id = run_identification(data, options);
  CHECK(id.periodic);
  CHECK(id.resolution_hz == Approx(0.4).epsilon(1e-12));  // 1000 Hz / 2500 samples, to rounding
  const Errors errors = errors_of(id, ten_mode_arm().truncated(1), false);
  CHECK(errors.frequency < 2e-4);  // the library's requirement (test above)
}
