#include "plan_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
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
  if (options.profile == "bang-coast-bang" && (options.degree || options.from.any() || options.to.any()))
    throw UsageError("--profile bang-coast-bang plans rest-to-rest moves: --degree and --from-*/--to-* do not apply");
  ProfileOptions profile;
  profile.degree = options.degree;
  profile.robust_order = options.robust;
  StateToStateOptions transfer;
  transfer.degree = options.degree;
  try {
    if (is_optimal_profile(options.profile)) {
      OptimalReport report;
      Plan<double> plan = make_optimal_plan(model, options, report);
      if (optimal) *optimal = std::move(report);
      return plan;
    }
    if (options.from.any() || options.to.any()) {
      const int n = model.modes();
      // A state-to-state transfer has robust order 1.
      detail::require(options.robust == 1, "robust_order", options.robust, "1 for a state-to-state transfer");
      return plan_state_to_state(model,
                                 StateToState<double>{boundary(options.from, options.from_deg, n, "from"),
                                                      boundary(options.to, options.to_deg, n, "to"), options.time},
                                 transfer);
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

std::vector<std::string> plan_columns(int modes, bool motor, bool friction) {
  std::vector<std::string> columns = {"t", "tau"};
  if (friction) columns.emplace_back("tau_friction");  // tau's friction part (docs/friction.md)
  columns.insert(columns.end(), {"y", "theta", "theta_dot", "theta_c", "theta_c_dot"});
  if (motor) columns.insert(columns.end(), {"theta_m", "theta_m_dot"});
  columns.emplace_back("y_tip");
  for (int i = 1; i <= modes; ++i) columns.push_back("delta_" + std::to_string(i));
  for (int i = 1; i <= modes; ++i) columns.push_back("delta_dot_" + std::to_string(i));
  return columns;
}

namespace {

/// True when the plan's torque is exactly 0 at a rest end: y_d's derivatives vanish there through order 2 m n_e + 2,
/// the highest that the inversion of eq. (13) reads (orders 1..r for the polynomial of degree 2r + 1, 1..r + 2 for
/// the bang-coast-bang pieces of degree 2r + 3).
bool torque_vanishes_at_rest(const Plan<double>& plan, const std::string& profile) {
  const int needed = 2 * plan.robust_order() * plan.model().modes() + 2;
  if (profile == "polynomial") return (plan.degree() - 1) / 2 >= needed;
  if (profile == "bang-coast-bang") return (plan.degree() + 1) / 2 >= needed;
  return false;
}

}  // namespace

PlanRows::PlanRows(const Plan<double>& plan, const PlanOptions& move)
    : plan_(plan),
      columns_(plan_columns(plan.model().modes(), plan.model().has_hub_gains(), !plan.friction().empty())),
      motor_(plan.model().has_hub_gains()),  // an elastic joint: theta_m differs from theta_c
      sample_(plan.make_sample()) {
  const int n = plan.model().modes();
  const bool state_to_state = move.from.any() || move.to.any();
  const ArmState<double> initial = state_to_state ? boundary(move.from, move.from_deg, n, "from")
                                                  : ArmState<double>::rest(move.from_deg * kDegree, n);
  const ArmState<double> final_state = state_to_state ? boundary(move.to, move.to_deg, n, "to")
                                                      : ArmState<double>::rest(move.to_deg * kDegree, n);
  if (plan.held_torque() == nullptr) {  // a held-torque plan's ends are its ticks' closed-form states already
    start_ = exact_end(0, initial);
    end_ = exact_end(plan.duration(), final_state);
  }
  zero_end_torque_ = !state_to_state && torque_vanishes_at_rest(plan, move.profile);
}

PlanSample<double> PlanRows::exact_end(double t, const ArmState<double>& state) const {
  PlanSample<double> sample = plan_.make_sample();
  plan_.evaluate(t, sample);  // the quantities that are not the state's
  const bool at_rest = state.angle_rate == 0 && (state.deflection.array() == 0).all() &&
                       (state.deflection_rate.array() == 0).all();
  sample.angle = state.angle;
  sample.angle_rate = state.angle_rate;
  sample.deflection = state.deflection;
  sample.deflection_rate = state.deflection_rate;
  if (at_rest || plan_.robust_order() == 1)  // y_d = theta + c^T delta + gamma theta' + d^T delta' (eq. (14))
    sample.output = plan_.design().output(state.angle, state.deflection, state.angle_rate, state.deflection_rate);
  set_clamped_and_tip_angles(plan_.model(), sample);  // eqs. (4), (5)
  set_motor_angle(plan_.model(), sample);
  return sample;
}

void PlanRows::load(const PlanSample<double>& sample, double torque, double friction, double* cell) const {
  *cell++ = sample.time;
  *cell++ = torque;
  if (!plan_.friction().empty()) *cell++ = friction;
  *cell++ = sample.output;
  *cell++ = sample.angle;
  *cell++ = sample.angle_rate;
  *cell++ = sample.clamped_angle;
  *cell++ = sample.clamped_angle_rate;
  if (motor_) {
    *cell++ = sample.motor_angle;
    *cell++ = sample.motor_angle_rate;
  }
  *cell++ = sample.tip_angle;
  const Eigen::Index n = sample.deflection.size();
  for (Eigen::Index i = 0; i < n; ++i) *cell++ = sample.deflection(i);
  for (Eigen::Index i = 0; i < n; ++i) *cell++ = sample.deflection_rate(i);
}

void PlanRows::row(double t, double* out) {
  const bool before = t <= 0 && start_, after = t >= plan_.duration() && end_;
  if (before || after) {
    PlanSample<double>& end = before ? *start_ : *end_;
    end.time = t;
    const bool inside = t >= 0 && t <= plan_.duration();
    // (the end sample is evaluated at 0 or T: its friction part is the plan's there, the breakaway or the stop)
    const double friction = inside ? end.friction_torque : 0.0;
    load(end, !inside ? 0.0 : zero_end_torque_ ? friction : plan_.torque(t), friction, out);
    return;
  }
  plan_.evaluate(t, sample_);
  // The real-time evaluator a controller calls (equal to sample.torque up to rounding).
  load(sample_, plan_.torque(t), sample_.friction_torque, out);
}

Table plan_table(const Plan<double>& plan, const PlanOptions& move, const std::vector<double>& times) {
  PlanRows rows(plan, move);
  Table table;
  table.columns = rows.columns();
  table.cells.reserve(times.size() * table.columns.size());  // reserved, not zeroed: every cell is written once
  std::vector<double> row(table.columns.size());
  for (const double t : times) {
    rows.row(t, row.data());
    table.cells.insert(table.cells.end(), row.begin(), row.end());
  }
  return table;
}

void write_plan_csv(const Plan<double>& plan, const PlanOptions& move, const std::vector<double>& times, Sink& sink) {
  PlanRows rows(plan, move);
  const std::size_t width = rows.columns().size();
  std::vector<double> row(width);
  const auto writer = std::make_unique<CsvWriter>(sink);
  writer->header(rows.columns());
  for (const double t : times) {
    rows.row(t, row.data());
    writer->row(row.data(), width);
  }
  writer->finish();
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
