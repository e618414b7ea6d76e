// Building the modal model of eqs. (2)-(3) from arm data (ModalModel<double>::from_arm) for n_e = 3, 10, 40,
// against a naive baseline in the same run: the paper's characteristic equation with plain sinh/cosh, a coarse
// scan with bisection, the 4x4 boundary system of eq. (1) solved by Eigen's LU kernel, Simpson normalisation.
// The baseline reports its worst relative frequency error against flexarm as a counter (it breaks down for
// high modes, where sinh and cosh cancel). Beside them, the arm of docs/elastic_joint.md behind its elastic joint
// (I_R = 1 kg m^2, k = 100 N m/rad) and the same arm with a rigid joint (k infinite: I_R added to the hub).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "flexarm/arm_parameters.hpp"
#include "flexarm/beam_modes.hpp"
#include "flexarm/modal_model.hpp"

namespace {

struct NaiveModel {
  double total_inertia;
  std::vector<double> frequencies, input_gains, tip_gains;
};

/// The characteristic equation of Sect. II as printed (unscaled, sinh/cosh).
double naive_characteristic(const flexarm::ArmParameters<double>& arm, double beta) {
  const double l = arm.length(), rho = arm.linear_density();
  const double j0 = arm.hub_inertia(), mp = arm.payload_mass(), jp = arm.payload_inertia();
  const double s = std::sin(beta * l), c = std::cos(beta * l), sh = std::sinh(beta * l), ch = std::cosh(beta * l);
  const double b3 = beta * beta * beta, b4 = b3 * beta, b6 = b3 * b3, b7 = b6 * beta;
  return (c * sh - s * ch) - 2 * mp / rho * beta * s * sh - 2 * jp / rho * b3 * c * ch - j0 / rho * b3 * (1 + c * ch) -
         mp / (rho * rho) * b4 * (j0 + jp) * (c * sh - s * ch) + j0 * jp / (rho * rho) * b6 * (c * sh + s * ch) -
         j0 * jp * mp / (rho * rho * rho) * b7 * (1 - c * ch);
}

NaiveModel naive_from_arm(const flexarm::ArmParameters<double>& arm, int modes) {
  const double l = arm.length(), rho = arm.linear_density(), ei = arm.flexural_rigidity();
  const double j0 = arm.hub_inertia(), mp = arm.payload_mass(), jp = arm.payload_inertia();
  NaiveModel model{arm.total_inertia(), {}, {}, {}};
  const double step = 0.1 / l;  // coarse scan in beta
  double lo = step, f_lo = naive_characteristic(arm, lo);
  while (static_cast<int>(model.frequencies.size()) < modes) {
    const double hi = lo + step, f_hi = naive_characteristic(arm, hi);
    if ((f_lo < 0) != (f_hi < 0)) {
      double a = lo, b = hi, f_a = f_lo;
      for (int k = 0; k < 60; ++k) {  // bisection to double precision
        const double mid = (a + b) / 2, f_mid = naive_characteristic(arm, mid);
        if ((f_mid < 0) == (f_a < 0)) {
          a = mid;
          f_a = f_mid;
        } else {
          b = mid;
        }
      }
      const double beta = (a + b) / 2, w2 = beta * beta * beta * beta * ei / rho;
      // Boundary conditions of Sect. II on phi = A sin + B cos + C sinh + D cosh (eq. (1)).
      const double bl = beta * l, s = std::sin(bl), c = std::cos(bl), sh = std::sinh(bl), ch = std::cosh(bl);
      Eigen::Matrix4d m;
      m << 0, 1, 0, 1,  //
          w2 * j0 * beta, -ei * beta * beta, w2 * j0 * beta, ei * beta * beta,
          -ei * beta * beta * s - w2 * jp * beta * c, -ei * beta * beta * c + w2 * jp * beta * s,
          ei * beta * beta * sh - w2 * jp * beta * ch, ei * beta * beta * ch - w2 * jp * beta * sh,
          -ei * beta * beta * beta * c + w2 * mp * s, ei * beta * beta * beta * s + w2 * mp * c,
          ei * beta * beta * beta * ch + w2 * mp * sh, ei * beta * beta * beta * sh + w2 * mp * ch;
      const Eigen::Vector4d v = Eigen::FullPivLU<Eigen::Matrix4d>(m).kernel().col(0);
      const auto phi = [&](double x, int k) {
        const double bx = beta * x, p = std::pow(beta, k);
        const double trig[4] = {std::sin(bx), std::cos(bx), -std::sin(bx), -std::cos(bx)};
        const double hyp_odd = k % 2 == 0 ? std::sinh(bx) : std::cosh(bx), hyp_even = k % 2 == 0 ? std::cosh(bx) : std::sinh(bx);
        return p * (v(0) * trig[k % 4] + v(1) * trig[(k + 1) % 4] + v(2) * hyp_odd + v(3) * hyp_even);
      };
      const int intervals = 400;  // Simpson
      double integral = 0;
      for (int i = 0; i <= intervals; ++i) {
        const double x = l * i / intervals, weight = (i == 0 || i == intervals) ? 1 : (i % 2 ? 4 : 2);
        integral += weight * phi(x, 0) * phi(x, 0);
      }
      integral *= l / (3 * intervals);
      const double norm = rho * integral + j0 * phi(0, 1) * phi(0, 1) + mp * phi(l, 0) * phi(l, 0) +
                          jp * phi(l, 1) * phi(l, 1);
      double scale = 1 / std::sqrt(norm);
      if (phi(0, 1) < 0) scale = -scale;
      model.frequencies.push_back(std::sqrt(w2));
      model.input_gains.push_back(scale * phi(0, 1));
      model.tip_gains.push_back(scale * phi(l, 0) / l);
    }
    lo = hi;
    f_lo = f_hi;
  }
  return model;
}

void flexarm_from_arm(benchmark::State& state) {
  const auto arm = flexarm::paper_arm<double>();
  const int modes = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto model = flexarm::ModalModel<double>::from_arm(arm, modes);
    benchmark::DoNotOptimize(model);
  }
}

void naive_baseline(benchmark::State& state) {
  const auto arm = flexarm::paper_arm<double>();
  const int modes = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto model = naive_from_arm(arm, modes);
    benchmark::DoNotOptimize(model);
  }
  // Accuracy of the baseline against flexarm: worst relative error of omega_i and of phi_i'(0).
  const auto reference = flexarm::ModalModel<double>::from_arm(arm, modes);
  const NaiveModel naive = naive_from_arm(arm, modes);
  double frequency_error = 0, gain_error = 0;
  for (int i = 0; i < modes; ++i) {
    frequency_error = std::max(frequency_error, std::abs(naive.frequencies[static_cast<std::size_t>(i)] /
                                                             reference.frequencies()(i) - 1));
    gain_error = std::max(gain_error, std::abs(naive.input_gains[static_cast<std::size_t>(i)] /
                                                   reference.input_gains()(i) - 1));
  }
  state.counters["freq_rel_err"] = frequency_error;
  state.counters["gain_rel_err"] = gain_error;
}

/// EI = 0.6, l = 0.7, rho = 4, J0 = Jp = 0, Mp = 2, I_R = 1 (docs/elastic_joint.md), with joint stiffness k.
flexarm::ArmParameters<double> elastic_joint_arm(double stiffness) {
  flexarm::ArmData<double> data{0.7, 4.0, 0.6, 0.0, 2.0, 0.0};
  data.rotor_inertia = 1.0;
  data.joint_stiffness = stiffness;
  return flexarm::ArmParameters<double>(data);
}

void elastic_joint_from_arm(benchmark::State& state) {
  const auto arm = elastic_joint_arm(100.0);
  const int modes = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto model = flexarm::ModalModel<double>::from_arm(arm, modes);
    benchmark::DoNotOptimize(model);
  }
}

void rigid_joint_from_arm(benchmark::State& state) {
  const auto arm = elastic_joint_arm(std::numeric_limits<double>::infinity());
  const int modes = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto model = flexarm::ModalModel<double>::from_arm(arm, modes);
    benchmark::DoNotOptimize(model);
  }
}

}  // namespace

BENCHMARK(elastic_joint_from_arm)->Arg(3)->Arg(10)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(rigid_joint_from_arm)->Arg(3)->Arg(10)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(flexarm_from_arm)->Arg(3)->Arg(10)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(naive_baseline)->Arg(3)->Arg(10)->Arg(40)->Unit(benchmark::kMicrosecond);
