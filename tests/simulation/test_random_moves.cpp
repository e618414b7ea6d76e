// Seeded random cases: random arms, moves, durations, mode counts and plan kinds. Each case ends either in a plan
// whose torque, integrated by CVODE on an independent model of the same arm, leaves delta and delta' at rest at T,
// or in a clean refusal (InvalidInput or NumericalLimit naming the field to change); anything else fails.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <flexarm/arm_parameters.hpp>
#include <flexarm/beam_modes.hpp>
#include <flexarm/modal_model.hpp>
#include <flexarm/planner.hpp>
#include <flexarm/simulation/laws.hpp>
#include <flexarm/simulation/simulator.hpp>
#include <random>
#include <string>
#include <vector>

using namespace flexarm;
using namespace flexarm::simulation;

namespace {

constexpr std::uint64_t kSeed = 20240611;  // any fixed value: the cases are the same on every run
constexpr int kCases = 200;

enum class Kind { rest_to_rest, free_response, hermite };
const char* name_of(Kind kind) {
  switch (kind) {
    case Kind::rest_to_rest: return "rest-to-rest";
    case Kind::free_response: return "state-to-state (free response)";
    case Kind::hermite: return "state-to-state (Hermite)";
  }
  return "?";
}

struct Case {
  ArmData<double> data;
  int modes = 1;
  Kind kind = Kind::rest_to_rest;
  double initial_angle = 0, final_angle = 0;
  double periods = 1;   // the duration in periods of the first mode, f_1 T
  double duration = 0;  // T [s], from periods once the arm's f_1 is known
  // The initial deformation in clamped-angle units (eq. (4)): phi_i'(0) delta_i and phi_i'(0) delta_i' / omega_i.
  std::vector<double> clamped_deflection, clamped_rate;
  double angle_rate = 0;
  std::string broken_field;  // non-empty: this field is set out of its range and must be the one refused
};

// From the generator's raw bits, not std::uniform_real_distribution, whose algorithm each standard library picks:
// the same cases everywhere.
double uniform(std::mt19937_64& random, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(random() >> 11) * 0x1p-53;
}
int uniform_int(std::mt19937_64& random, int lo, int hi) {
  return lo + static_cast<int>(random() % static_cast<std::uint64_t>(hi - lo + 1));
}
double log_uniform(std::mt19937_64& random, double lo, double hi) {
  return std::exp(uniform(random, std::log(lo), std::log(hi)));
}
// The lower end of a ">= 0" range is itself valid (ArmParameters' validation): a quarter of the draws take it.
double zero_or(std::mt19937_64& random, double lo, double hi) {
  return uniform(random, 0, 1) < 0.25 ? 0.0 : log_uniform(random, lo, hi);
}

// Arms from a few tens of centimetres to 1.5 m, light to heavy, flexible to stiff, around the paper's (0.7 m,
// 2.975 kg/m, 2.45 N m^2, J0 1.95e-3 kg m^2, Mp 0.117 kg); l, rho, EI > 0 and J0, Mp, Jp >= 0 as ArmParameters asks.
Case draw(std::mt19937_64& random) {
  Case c;
  c.data.length = uniform(random, 0.3, 1.5);
  c.data.linear_density = log_uniform(random, 0.5, 6);
  c.data.flexural_rigidity = log_uniform(random, 0.5, 50);
  c.data.hub_inertia = zero_or(random, 1e-4, 2e-2);
  c.data.payload_mass = zero_or(random, 1e-2, 0.5);
  c.data.payload_inertia = zero_or(random, 1e-5, 1e-3);
  c.modes = uniform_int(random, 1, 6);
  c.kind = static_cast<Kind>(uniform_int(random, 0, 2));
  c.initial_angle = uniform(random, -M_PI, M_PI);
  c.final_angle = c.initial_angle + uniform(random, -M_PI, M_PI);
  // From near the shortest the planner accepts (f_1 T = 0.066 for the paper's arm, three modes) to 20 periods.
  c.periods = log_uniform(random, 0.1, 20);
  if (c.kind != Kind::rest_to_rest) {
    // A small deformation: each mode up to 10 mrad of clamped angle, and its rate up to omega_i times that.
    for (int i = 0; i < c.modes; ++i) {
      c.clamped_deflection.push_back(uniform(random, -1e-2, 1e-2));
      c.clamped_rate.push_back(uniform(random, -1e-2, 1e-2));
    }
    c.angle_rate = uniform(random, -0.5, 0.5);
  }
  // One case in ten breaks one input, to check the refusal names it.
  if (uniform(random, 0, 1) < 0.1) {
    const char* fields[] = {"length", "linear_density", "flexural_rigidity", "hub_inertia", "payload_mass",
                            "duration"};
    const int k = uniform_int(random, 0, 5);
    const double bad = uniform(random, 0, 1) < 0.5 ? -uniform(random, 0.1, 1) : std::nan("");
    c.broken_field = fields[k];
    double* targets[] = {&c.data.length,       &c.data.linear_density, &c.data.flexural_rigidity,
                         &c.data.hub_inertia, &c.data.payload_mass,   &c.duration};
    *targets[k] = bad;
  }
  return c;
}

ArmState<double> initial_state(const Case& c, const ModalModel<double>& model) {
  auto state = ArmState<double>::rest(c.initial_angle, c.modes);
  if (c.kind == Kind::rest_to_rest) return state;
  state.angle_rate = c.angle_rate;
  for (int i = 0; i < c.modes; ++i) {
    const double gain = model.input_gains()(i);
    state.deflection(i) = c.clamped_deflection[static_cast<std::size_t>(i)] / gain;
    state.deflection_rate(i) = c.clamped_rate[static_cast<std::size_t>(i)] * model.frequencies()(i) / gain;
  }
  return state;
}

Plan<double> plan_case(const Case& c, const ModalModel<double>& model, const ArmState<double>& initial) {
  if (c.kind == Kind::rest_to_rest)
    return plan_rest_to_rest(model, RestToRest<double>{c.initial_angle, c.final_angle, c.duration});
  StateToStateOptions options;
  options.hermite = c.kind == Kind::hermite;
  return plan_state_to_state(model, {initial, ArmState<double>::rest(c.final_angle, c.modes), c.duration}, options);
}

// The size of the transfer in joint-angle units, each term weighed as the planner's end check weighs states
// (end_check.hpp): angles, rates times T, deflections through phi_i'(0).
double transfer_size(const ModalModel<double>& model, const ArmState<double>& initial, double final_angle,
                     double T) {
  double size = std::abs(final_angle - initial.angle) + std::abs(initial.angle_rate) * T;
  for (int i = 0; i < model.modes(); ++i)
    size += std::abs(model.input_gains()(i)) *
            (std::abs(initial.deflection(i)) + std::abs(initial.deflection_rate(i)) * T);
  return size;
}

// The largest excursion of the planned state from the final rest state, in the units of the end error: what
// CVODE's relative tolerance is measured against.
double peak_excursion(const Plan<double>& plan, double final_angle) {
  const auto& gains = plan.model().input_gains();
  const double T = plan.duration();
  auto sample = plan.make_sample();
  double peak = 0;
  for (int j = 0; j <= 400; ++j) {
    plan.evaluate(T * j / 400, sample);
    peak = std::max({peak, std::abs(sample.angle - final_angle), std::abs(sample.angle_rate) * T,
                     gains.cwiseProduct(sample.deflection).cwiseAbs().maxCoeff(),
                     gains.cwiseProduct(sample.deflection_rate).cwiseAbs().maxCoeff() * T});
  }
  return peak;
}

// A refusal names what to change: InvalidInput its field, NumericalLimit the duration or the arm's data.
bool names_a_field(const std::string& message) {
  for (const char* field : {"duration", "length", "linear_density", "flexural_rigidity", "hub_inertia",
                            "payload_mass", "payload_inertia", "frequencies", "J0/(rho l^3)"})
    if (message.find(field) != std::string::npos) return true;
  return false;
}

// What one case ended in. The case runs outside Catch's INFO scopes: Catch 2 keeps a scope's message when an
// exception leaves it, so each refusal would otherwise carry its message into every later case's report.
struct Outcome {
  enum { planned, invalid_input, numerical_limit } kind = planned;
  std::string message, field;  // a refusal's message, and InvalidInput's field
  double duration = 0, error = 0, transfer = 0, peak = 0;
  long steps = 0;
};

Outcome run(Case& c) {
  Outcome out;
  try {
    const auto model = ModalModel<double>::from_arm(ArmParameters<double>(c.data), c.modes);
    if (c.broken_field != "duration") c.duration = c.periods * 2 * M_PI / model.frequencies()(0);
    const double T = out.duration = c.duration;
    const auto initial = initial_state(c, model);
    const auto plan = plan_case(c, model, initial);
    // An independent integration of eqs. (2)-(3) from the initial state under the plan's torque, to T. The step
    // limit keeps CVODE from striding over the torque's flat start (its first derivatives zero) straight to T.
    SimulationOptions options;
    options.relative_tolerance = 1e-12;  // 100x tighter than the default: some cases take 1e5 steps
    options.absolute_tolerance = 1e-14;
    options.max_step_size = T / 100;
    const auto result = simulate(model, feedforward_law(plan), initial, {0.0, T}, options);
    const auto& end = result.samples.back();
    out.error = std::max(std::abs(end.angle - c.final_angle), std::abs(end.angle_rate) * T);
    for (int i = 0; i < c.modes; ++i) {
      const double gain = std::abs(model.input_gains()(i));
      out.error =
          std::max({out.error, gain * std::abs(end.deflection(i)), gain * std::abs(end.deflection_rate(i)) * T});
    }
    out.transfer = transfer_size(model, initial, c.final_angle, T);
    out.peak = peak_excursion(plan, c.final_angle);
    out.steps = result.statistics.steps;
  } catch (const InvalidInput& e) {
    out.kind = Outcome::invalid_input;
    out.message = e.what();
    out.field = e.field();
  } catch (const NumericalLimit& e) {
    out.kind = Outcome::numerical_limit;
    out.message = e.what();
  }
  return out;
}

}  // namespace

TEST_CASE("random arms, moves, durations and mode counts: a plan at rest at T on CVODE, or a named refusal",
          "[simulation][random][slow]") {
  std::mt19937_64 random(kSeed);
  int planned = 0;
  for (int k = 0; k < kCases; ++k) {
    Case c = draw(random);
    const Outcome out = run(c);
    INFO("seed " << kSeed << ", case " << k << ": " << name_of(c.kind) << ", n_e = " << c.modes << ", l = "
                 << c.data.length << " m, rho = " << c.data.linear_density << " kg/m, EI = " << c.data.flexural_rigidity
                 << " N m^2, J0 = " << c.data.hub_inertia << ", Mp = " << c.data.payload_mass << ", Jp = "
                 << c.data.payload_inertia << ", " << c.initial_angle << " -> " << c.final_angle << " rad, f_1 T = "
                 << c.periods << ", T = " << out.duration << " s"
                 << (c.broken_field.empty() ? "" : ", broken: " + c.broken_field));
    switch (out.kind) {
      case Outcome::planned: {
        INFO("end error " << out.error << " rad; transfer " << out.transfer << " rad, peak excursion " << out.peak
                          << " rad, " << out.steps << " CVODE steps");
        CHECK(c.broken_field.empty());
        REQUIRE(std::isfinite(out.error));
        REQUIRE(std::isfinite(out.peak));
        // The planner's end check accepts 1e-6 of the transfer (measured here up to 1e-7). CVODE's global error
        // is relative to the largest state it passes through, up to 4e7 times the transfer below f_1 T ~ 0.3:
        // measured up to 6e-11 of it at rtol 1e-12, bound 1e-9.
        CHECK(out.error <= 1e-6 * out.transfer + 1e-9 * out.peak);
        ++planned;
        break;
      }
      case Outcome::invalid_input: {
        INFO("InvalidInput: " << out.message);
        CHECK(!out.field.empty());
        CHECK(out.message.find(out.field) != std::string::npos);
        if (!c.broken_field.empty()) CHECK(out.field == c.broken_field);
        break;
      }
      case Outcome::numerical_limit: {
        INFO("NumericalLimit: " << out.message);
        CHECK(c.broken_field.empty());  // a broken input is refused by validation, before any computation
        CHECK(names_a_field(out.message));
        break;
      }
    }
  }
  CHECK(planned >= kCases / 2);  // most draws are ordinary moves: the sweep checks plans, not only refusals
}
