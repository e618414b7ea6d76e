// Identification of a 40 s, 1 kHz record (the 10-mode paper arm under the default 1-80 Hz multisine, or white
// torque for the whole-record estimate; encoder noise 1e-5 rad, torque noise 0.5 %), beside the baseline in the same run: the FFTs alone (every period of the
// torque and of theta_c, which any frequency-domain method needs). The data come from the held difference
// equations of zoh_response.hpp (a benchmark, not a test: the tests use CVODE).
#include <benchmark/benchmark.h>

#include <complex>
#include <flexarm/arm_parameters.hpp>
#include <flexarm/beam_modes.hpp>
#include <flexarm/identification/identification.hpp>
#include <random>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace {

using namespace flexarm;
using namespace flexarm::identification;

struct Data {
  std::vector<double> t, tau, theta_c;
  int period = 0;
};

/// The noisy record of the plant under the held torque of `e`.
Data measured_record(const Excitation& e) {
  Eigen::VectorXd damping(10);
  damping << 0.02, 0.012, 0.008, 0.006, 0.005, 0.005, 0.01, 0.015, 0.02, 0.03;
  const auto plant = ModalModel<double>::from_arm(paper_arm<double>(), 10, damping);
  const double h = 1 / e.sample_rate, J = plant.total_inertia();
  std::vector<HeldMode> modes;
  for (int i = 0; i < 10; ++i) modes.emplace_back(plant.frequencies()(i), damping(i), h);
  Eigen::VectorXd now = Eigen::VectorXd::Zero(10), before = Eigen::VectorXd::Zero(10);
  std::mt19937_64 generator(3);
  std::normal_distribution<double> unit(0, 1);
  Data d;
  d.t = e.times();
  d.period = e.period_samples;
  double angle = 0, rate = 0, tau_before = 0, clamped = 0;
  for (double tau : e.torque) {
    d.tau.push_back(tau + 0.005 * unit(generator));
    d.theta_c.push_back(clamped + 1e-5 * unit(generator));
    angle += h * rate + h * h * tau / (2 * J);
    rate += h * tau / J;
    clamped = angle;
    for (int i = 0; i < 10; ++i) {
      const HeldMode& m = modes[static_cast<std::size_t>(i)];
      const double next = -m.a1 * now(i) - m.a2 * before(i) + m.b1 * tau + m.b2 * tau_before;
      before(i) = now(i);
      now(i) = next;
      clamped += plant.input_gains()(i) * plant.input_gains()(i) * next;
    }
    tau_before = tau;
  }
  return d;
}

const Data& record() {
  static const Data data = measured_record(excite(ExcitationRequest{}));
  return data;
}

/// White held torque, uniform in +-1 N m: nothing repeats, so identify() takes the whole-record estimate.
const Data& random_record() {
  static const Data data = [] {
    Excitation e;
    e.sample_rate = 1000;
    e.period_samples = 40000;
    e.periods = 1;
    std::mt19937_64 generator(11);
    std::uniform_real_distribution<double> level(-1, 1);
    for (int k = 0; k < e.period_samples; ++k) e.torque.push_back(level(generator));
    return measured_record(e);
  }();
  return data;
}

void BM_identify_40s(benchmark::State& state) {
  const Data& d = record();
  for (auto _ : state) {
    const auto id = identify(d.t, d.tau, d.theta_c);
    benchmark::DoNotOptimize(id.model.total_inertia());
  }
}
BENCHMARK(BM_identify_40s)->Unit(benchmark::kMillisecond);

void BM_identify_40s_random_whole_record(benchmark::State& state) {
  const Data& d = random_record();
  for (auto _ : state) {
    const auto id = identify(d.t, d.tau, d.theta_c);
    benchmark::DoNotOptimize(id.model.total_inertia());
  }
}
BENCHMARK(BM_identify_40s_random_whole_record)->Unit(benchmark::kMillisecond);

void BM_baseline_period_ffts(benchmark::State& state) {
  const Data& d = record();
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  for (auto _ : state) {
    for (const auto* signal : {&d.tau, &d.theta_c})
      for (std::size_t start = 0; start + static_cast<std::size_t>(d.period) <= signal->size();
           start += static_cast<std::size_t>(d.period)) {
        const std::vector<double> segment(signal->begin() + static_cast<std::ptrdiff_t>(start),
                                          signal->begin() + static_cast<std::ptrdiff_t>(start) + d.period);
        fft.fwd(spectrum, segment);
        benchmark::DoNotOptimize(spectrum.data());
      }
  }
}
BENCHMARK(BM_baseline_period_ffts)->Unit(benchmark::kMillisecond);

}  // namespace
