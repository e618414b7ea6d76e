#include "plan_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cli_error.hpp"
#include "flexarm/bang_coast_bang.hpp"
#include "optimal_plan.hpp"
#include "report.hpp"

namespace flexarm::cli {
namespace {

/// The flag behind a field of the planner's validation.
std::string flag_of(const std::string& field) {
  if (field == "duration") return "--time";
  if (field == "initial_angle") return "--from";
  if (field == "final_angle") return "--to";
  if (field == "degree") return "--degree";
  if (field == "robust_order") return "--robust";
  if (field == "modes") return "--modes";
  if (field == "transition") return "--transition";
  if (field == "coast") return "--coast";
  if (field == "control_rate") return "--rate";
  if (field == "torque_limit") return "--torque-limit";
  if (field == "rate_limit") return "--rate-limit";
  if (field.rfind("initial", 0) == 0) return "--from-*";
  if (field.rfind("final", 0) == 0) return "--to-*";
  return "";
}

ArmState<double> boundary(const BoundaryFlags& flags, double angle_deg, int n, const char* which) {
  ArmState<double> state = ArmState<double>::rest(angle_deg * kDegree, n);
  if (flags.rate_deg) state.angle_rate = *flags.rate_deg * kDegree;
  const auto fill = [&](const std::optional<std::vector<double>>& values, Eigen::VectorXd& out, const char* name) {
    if (!values) return;
    if (static_cast<int>(values->size()) != n)
      throw UsageError(std::string("--") + which + "-" + name + " lists " + counted(values->size(), "value") +
                       " for " + std::to_string(n) + " modes");
    for (int i = 0; i < n; ++i) out(i) = (*values)[static_cast<std::size_t>(i)];
  };
  fill(flags.deflection, state.deflection, "deflection");
  fill(flags.deflection_rate, state.deflection_rate, "deflection-rate");
  return state;
}

}  // namespace

Plan<double> make_plan(const ModalModel<double>& model, const PlanOptions& options, OptimalReport* optimal) {
  if (!std::isfinite(options.from_deg)) throw UsageError("--from must be a finite angle [deg]");
  if (!std::isfinite(options.to_deg)) throw UsageError("--to must be a finite angle [deg]");
  check_optimal_flags(options);
  if (options.profile != "bang-coast-bang" && options.shape_given)
    throw UsageError("--transition and --coast shape a bang-coast-bang profile: add --profile bang-coast-bang");
  if (options.profile == "bang-coast-bang" && (options.degree != 0 || options.from.any() || options.to.any()))
    throw UsageError("--profile bang-coast-bang plans rest-to-rest moves: --degree and --from-*/--to-* do not apply");
  ProfileOptions profile;
  profile.degree = options.degree;
  profile.robust_order = options.robust;
  try {
    if (is_optimal_profile(options.profile)) {
      OptimalReport report;
      Plan<double> plan = make_optimal_plan(model, options, report);
      if (optimal) *optimal = std::move(report);
      return plan;
    }
    if (options.from.any() || options.to.any()) {
      const int n = model.modes();
      return plan_state_to_state(model, boundary(options.from, options.from_deg, n, "from"),
                                 boundary(options.to, options.to_deg, n, "to"), options.time, profile);
    }
    RestToRest<double> move;
    move.initial_angle = options.from_deg * kDegree;
    move.final_angle = options.to_deg * kDegree;
    move.duration = options.time;
    if (options.profile == "bang-coast-bang") {
      BangCoastBangOptions shape;
      shape.transition = options.transition;
      shape.coast = options.coast;
      shape.robust_order = options.robust;
      return plan_bang_coast_bang(model, move, shape);
    }
    return plan_rest_to_rest(model, move, profile);
  } catch (const InvalidInput& error) {
    const std::string flag = flag_of(error.field());
    throw UsageError(std::string(error.what()) + (flag.empty() ? "" : " (from " + flag + ")"));
  } catch (const NumericalLimit& error) {
    throw Failure(error.what());
  }
}

std::vector<std::string> plan_columns(int modes, bool motor) {
  std::vector<std::string> columns = {"t", "tau", "y", "theta", "theta_dot", "theta_c", "theta_c_dot"};
  if (motor) columns.insert(columns.end(), {"theta_m", "theta_m_dot"});
  columns.emplace_back("y_tip");
  for (int i = 1; i <= modes; ++i) columns.push_back("delta_" + std::to_string(i));
  for (int i = 1; i <= modes; ++i) columns.push_back("delta_dot_" + std::to_string(i));
  return columns;
}

Table plan_table(const Plan<double>& plan, const std::vector<double>& times) {
  const int n = plan.model().modes();
  Table table;
  const bool motor = plan.model().has_hub_gains();  // an elastic joint: theta_m differs from theta_c
  table.columns = plan_columns(n, motor);
  table.cells.resize(times.size() * table.columns.size());
  PlanSample<double> sample = plan.make_sample();
  double* cell = table.cells.data();
  for (const double t : times) {
    plan.evaluate(t, sample);
    *cell++ = t;
    *cell++ = plan.torque(t);  // the real-time evaluator a controller calls (equal to sample.torque up to rounding)
    *cell++ = sample.output;
    *cell++ = sample.angle;
    *cell++ = sample.angle_rate;
    *cell++ = sample.clamped_angle;
    *cell++ = sample.clamped_angle_rate;
    if (motor) {
      *cell++ = sample.motor_angle;
      *cell++ = sample.motor_angle_rate;
    }
    *cell++ = sample.tip_angle;
    for (int i = 0; i < n; ++i) *cell++ = sample.deflection(i);
    for (int i = 0; i < n; ++i) *cell++ = sample.deflection_rate(i);
  }
  return table;
}

std::vector<double> plan_times(const PlanOptions& options, double extra_time) {
  return plan_times(options.time, options.rate, extra_time);
}

std::vector<double> plan_times(double duration, double rate, double extra_time) {
  const double samples = std::round((duration + extra_time) * rate);
  if (!(samples <= 5e7))
    throw UsageError("--time x --rate asks for " + printf_string("%.0f", samples) + " samples: at most 50 million");
  std::vector<double> times = sample_times(duration + extra_time, rate);
  if (extra_time > 0) {  // the row at T, with the end state, among the samples of the settling time
    const auto after = std::lower_bound(times.begin(), times.end(), duration - detail::boundary_slack(duration));
    if (after == times.end() || std::abs(*after - duration) > detail::boundary_slack(duration)) {
      times.insert(after, duration);
    } else {
      *after = duration;
    }
  }
  return times;
}

std::vector<double> sample_times(double duration, double rate) {
  if (!(duration * rate <= 1e9)) throw std::invalid_argument("the sample grid is too large");
  return flexarm::sample_times(duration, rate);
}

}  // namespace flexarm::cli
