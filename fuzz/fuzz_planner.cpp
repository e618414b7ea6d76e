// Fuzz target: the planner given arbitrary, possibly absurd, inputs: a physical arm or an identified model (any
// doubles, NaN and infinities included), n_e, T, the angles, the degree, the robust order, damping, and for a
// state-to-state plan the two boundary states. Every input must either throw flexarm::InvalidInput or
// flexarm::NumericalLimit, or give a plan whose torque and states are finite everywhere on [0, T] and whose end
// states are the ones asked for (at rest for a rest-to-rest plan), to 1e-9 of the size of the motion (the largest
// value of that quantity over 257 samples).
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>
#include <limits>
#include <optional>

namespace {

using flexarm::ModalModel;
using Vector = Eigen::VectorXd;

/// A double: any bit pattern (NaN, infinities, subnormals, huge) or, more often, a plausible magnitude.
double any_value(FuzzedDataProvider& input) {
  switch (input.ConsumeIntegralInRange(0, 3)) {
    case 0: {
      const auto bits = input.ConsumeIntegral<std::uint64_t>();
      double value;
      std::memcpy(&value, &bits, sizeof value);
      return value;
    }
    default:
      return std::pow(10.0, input.ConsumeFloatingPointInRange(-8.0, 8.0)) * (input.ConsumeBool() ? -1 : 1);
  }
}

double positive_value(FuzzedDataProvider& input) {
  const double value = any_value(input);
  return input.ConsumeIntegralInRange(0, 7) == 0 ? value : std::abs(value);
}

[[noreturn]] void fail(const char* what, double got, double allowed) {
  std::fprintf(stderr, "fuzz_planner: %s: %.17g (allowed %.17g)\n", what, got, allowed);
  std::abort();
}

/// |got - want| within 1e-9 of `scale` (the size of that quantity over the plan, or of the value asked for), or
/// below the smallest normal double (a motion in the subnormal range has lost its relative precision, and is zero).
void check_close(const char* what, double got, double want, double scale) {
  const double allowed = std::max(1e-9 * std::max(scale, std::abs(want)), std::numeric_limits<double>::min());
  if (!(std::abs(got - want) <= allowed)) fail(what, got - want, allowed);
}

ModalModel<double> make_model(FuzzedDataProvider& input, int modes) {
  std::optional<Vector> damping;
  if (input.ConsumeBool()) {
    damping = Vector(modes);
    const double common = input.ConsumeBool() ? any_value(input) : input.ConsumeFloatingPointInRange(0.0, 0.99);
    for (int i = 0; i < modes; ++i) (*damping)(i) = input.ConsumeBool() ? common : input.ConsumeProbability<double>();
  }
  if (input.ConsumeBool()) {
    flexarm::ArmData<double> data;
    data.length = positive_value(input);
    data.linear_density = positive_value(input);
    data.flexural_rigidity = positive_value(input);
    data.hub_inertia = input.ConsumeBool() ? 0.0 : positive_value(input);
    data.payload_mass = input.ConsumeBool() ? 0.0 : positive_value(input);
    data.payload_inertia = input.ConsumeBool() ? 0.0 : positive_value(input);
    if (std::getenv("FLEXARM_FUZZ_VERBOSE"))
      std::fprintf(stderr, "arm: l %.17g rho %.17g EI %.17g J0 %.17g Mp %.17g Jp %.17g, %d modes\n", data.length,
                   data.linear_density, data.flexural_rigidity, data.hub_inertia, data.payload_mass,
                   data.payload_inertia, modes);
    return ModalModel<double>::from_arm(flexarm::ArmParameters<double>(data), modes, damping);
  }
  const double inertia = positive_value(input);
  Vector omega(modes), gains(modes), tips(modes);
  double frequency = positive_value(input);
  for (int i = 0; i < modes; ++i) {
    omega(i) = frequency;
    // The next frequency: a ratio from barely above 1 to huge, or any value at all.
    frequency = input.ConsumeIntegralInRange(0, 9) == 0 ? any_value(input)
                                                        : frequency * (1 + positive_value(input));
    gains(i) = any_value(input);
    tips(i) = any_value(input);
  }
  if (std::getenv("FLEXARM_FUZZ_VERBOSE"))
    std::fprintf(stderr, "identified: J %.17g, omega_1 %.17g, omega_n %.17g, %d modes\n", inertia, omega(0),
                 omega(modes - 1), modes);
  return ModalModel<double>(inertia, omega, gains, input.ConsumeBool() ? std::optional<Vector>(tips) : std::nullopt,
                            damping);
}

flexarm::ArmState<double> make_state(FuzzedDataProvider& input, int modes) {
  flexarm::ArmState<double> state = flexarm::ArmState<double>::rest(any_value(input), modes);
  if (input.ConsumeBool()) state.angle_rate = any_value(input);
  for (int i = 0; i < modes; ++i) {
    if (input.ConsumeBool()) state.deflection(i) = any_value(input) * 1e-3;
    if (input.ConsumeBool()) state.deflection_rate(i) = any_value(input) * 1e-3;
  }
  return state;
}

/// The largest |value| of each state quantity over the samples of the plan: the size of the motion.
struct Peaks {
  double angle = 0, angle_rate = 0;
  Eigen::VectorXd deflection, deflection_rate;
};

void check_state(const Peaks& peaks, const flexarm::ArmState<double>& got, const flexarm::ArmState<double>& want) {
  check_close("angle", got.angle, want.angle, peaks.angle);
  check_close("angle rate", got.angle_rate, want.angle_rate, peaks.angle_rate);
  for (Eigen::Index i = 0; i < got.deflection.size(); ++i) {
    check_close("deflection", got.deflection(i), want.deflection(i), peaks.deflection(i));
    check_close("deflection rate", got.deflection_rate(i), want.deflection_rate(i), peaks.deflection_rate(i));
  }
}

constexpr double kMaxStateToStatePhase = 2000;  // [rad]

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  // Mostly small mode counts (fast runs); one in eight up to past the planner's limit of 64.
  int modes = input.ConsumeIntegralInRange(0, 7) == 0 ? input.ConsumeIntegralInRange(0, 66)
                                                      : input.ConsumeIntegralInRange(0, 10);
  const double duration = input.ConsumeBool() ? any_value(input) : input.ConsumeFloatingPointInRange(1e-3, 10.0);
  flexarm::ProfileOptions options;
  if (!input.ConsumeBool()) options.degree = input.ConsumeIntegralInRange(-1, 260);
  options.robust_order = input.ConsumeIntegralInRange(0, 4);
  const bool state_to_state = input.ConsumeIntegralInRange(0, 3) == 0;
  // A state-to-state plan evaluates its Hermite part by de Casteljau's algorithm, O(degree^2) per point: at degree
  // 211 a plan takes ~15 s under the sanitizers (~0.2 s in a release build): n_e <= 12 and degree <= 99 keep it fast.
  if (state_to_state) {
    modes = std::min(modes, 12);
    if (options.degree) options.degree = std::min(*options.degree, 99);
  }
  if (std::getenv("FLEXARM_FUZZ_VERBOSE"))
    std::fprintf(stderr, "T %.17g, degree %d, m %d, %s\n", duration, options.degree.value_or(0), options.robust_order,
                 state_to_state ? "state to state" : "rest to rest");
  try {
    const ModalModel<double> model = make_model(input, modes);
    std::optional<flexarm::Plan<double>> plan;
    flexarm::ArmState<double> initial, final_state;
    if (state_to_state) {
      // A transfer to rest tabulates one piece per ~400 rad of the highest mode's phase omega_n T (the free
      // response): past 2000 rad one input would outlast the fuzzer's timeout under the sanitizers.
      if (modes > 0 && std::isfinite(duration) && duration > 0 &&
          model.frequencies().maxCoeff() * duration > kMaxStateToStatePhase)
        return 0;
      initial = make_state(input, modes);
      final_state = make_state(input, modes);
      plan.emplace(flexarm::plan_state_to_state(model, {initial, final_state, duration}, {options.degree}));
    } else {
      const flexarm::RestToRest<double> move{any_value(input), any_value(input), duration};
      initial = flexarm::ArmState<double>::rest(move.initial_angle, modes);
      final_state = flexarm::ArmState<double>::rest(move.final_angle, modes);
      plan.emplace(flexarm::plan_rest_to_rest(model, move, options));
    }
    if (!std::isfinite(plan->peak_torque())) fail("peak torque", plan->peak_torque(), 0);
    auto sample = plan->make_sample();
    const bool tip = model.has_tip_gains();
    Peaks peaks;
    peaks.deflection = peaks.deflection_rate = Eigen::VectorXd::Zero(modes);
    for (int k = 0; k <= 256; ++k) {
      const double t = k == 256 ? plan->duration() : plan->duration() * k / 256;
      if (!std::isfinite(plan->torque(t))) fail("torque", plan->torque(t), t);
      if (plan->evaluate(t, sample) != flexarm::EvalStatus::ok) fail("status at t", t, plan->duration());
      const double values[] = {sample.torque, sample.torque_rate, sample.output, sample.output_rate, sample.angle,
                               sample.angle_rate, sample.angle_acceleration, sample.clamped_angle,
                               sample.clamped_angle_rate, tip ? sample.tip_angle : 0.0, tip ? sample.tip_angle_rate : 0.0};
      for (const double value : values)
        if (!std::isfinite(value)) fail("a sample value", value, t);
      if (!sample.deflection.allFinite() || !sample.deflection_rate.allFinite() ||
          !sample.deflection_acceleration.allFinite())
        fail("a deflection", 0, t);
      peaks.angle = std::max(peaks.angle, std::abs(sample.angle));
      peaks.angle_rate = std::max(peaks.angle_rate, std::abs(sample.angle_rate));
      peaks.deflection = peaks.deflection.cwiseMax(sample.deflection.cwiseAbs());
      peaks.deflection_rate = peaks.deflection_rate.cwiseMax(sample.deflection_rate.cwiseAbs());
      const auto reference = plan->control_reference(t);
      if (!std::isfinite(reference.clamped_angle) || !std::isfinite(reference.clamped_angle_rate))
        fail("control reference", reference.clamped_angle, t);
    }
    check_state(peaks, plan->initial_state(), initial);
    check_state(peaks, plan->final_state(), final_state);
  } catch (const flexarm::InvalidInput&) {
  } catch (const flexarm::NumericalLimit&) {
  }
  return 0;
}
