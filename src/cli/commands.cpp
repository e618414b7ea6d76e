// modes and plan; simulate and figures are in their own files.
#include "commands.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_error.hpp"
#include "gnuplot.hpp"
#include "arm_model.hpp"
#include "output.hpp"
#include "plan_sampling.hpp"
#include "report.hpp"

#ifndef FLEXARM_VERSION
#define FLEXARM_VERSION "unknown"
#endif

namespace flexarm::cli {
namespace {

std::string chosen_format(const CommonOptions& common, std::initializer_list<const char*> allowed) {
  std::string format = common.format.empty() ? *allowed.begin() : common.format;
  std::string list;
  for (const char* name : allowed) {
    if (format == name) return format;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  throw UsageError("--format = '" + format + "' is invalid: allowed " + list);
}

/// Commits the plot (if any) then writes the main output: both or neither, as far as the system allows.
void finish(const CommonOptions& common, std::unique_ptr<AtomicFile> plot, const std::string& content) {
  if (common.output.empty() || common.output == "-" || is_special(common.output)) {
    if (plot) plot->commit();
    write_output(common.output, content, *common.out);
    return;
  }
  AtomicFile file(common.output);
  file.write(content);
  if (plot) plot->commit();
  file.commit();
}

Figure plan_figure(const Table& table, const std::string& title) {
  const std::vector<double> t = table.values("t");
  Plot torque{title + ": torque", "t [s]", "tau [N m]", {}, false, "top right"};
  torque.series.push_back({"tau_d", t, table.values("tau"), "lines", ""});
  Plot angles{"angles", "t [s]", "[rad]", {}, false};
  angles.series.push_back({"y (design output)", t, table.values("y"), "lines", ""});
  angles.series.push_back({"theta_c (clamped joint)", t, table.values("theta_c"), "lines", "dt 2"});
  const std::vector<double> tip = table.values("y_tip");
  if (!tip.empty() && !std::isnan(tip.front())) angles.series.push_back({"y_t (tip)", t, tip, "lines", "dt 4"});
  return {torque, angles};
}

}  // namespace

ArmInput load_arm(const CommonOptions& options) {
  ArmInput input;
  bool identified_flags = false;
  for (const auto& [key, values] : options.overrides) {
    const KeySpec* spec = find_key(key);
    if (spec && spec->kind == KeyKind::identified) identified_flags = true;
  }
  if (!options.params_file.empty()) {
    input = read_parameter_file(options.params_file);
  } else if (identified_flags) {
    input.source = "command line";
  } else {
    input = default_arm_input();
  }
  for (const auto& [key, values] : options.overrides) {
    const KeySpec* spec = find_key(key);
    std::string flag = "--" + key;
    for (char& c : flag) c = c == '_' ? '-' : c;
    if (spec && !spec->is_list && values.size() != 1) throw UsageError(flag + " takes one number");
    if (values.empty()) throw UsageError(flag + " needs at least one number");
    input.set_from_flag(key, values);
  }
  return input;
}

void run_modes(const CommonOptions& common) {
  const std::string format = chosen_format(common, {"table", "csv", "json"});
  check_output_path(common.output);
  check_output_path(common.plot);
  const ArmInput input = load_arm(common);
  const ArmModel model = build_model(input, common.modes);

  std::unique_ptr<AtomicFile> plot;
  if (!common.plot.empty()) {
    const BeamModes<double>* beam = model.beam_modes();
    if (!beam) throw UsageError("--plot draws the mode shapes, which an identified model does not have");
    Plot shapes{"mode shapes phi_i(x)", "x [m]", "phi_i(x) [1/sqrt(kg)]", {}, false, "bottom left"};
    for (int i = 0; i < model.modes(); ++i) {
      Series series{"mode " + std::to_string(i + 1), {}, {}, "lines", ""};
      for (int k = 0; k <= 200; ++k) {
        const double x = beam->arm().length() * k / 200.0;
        series.x.push_back(x);
        series.y.push_back((*beam)[i].shape(x));
      }
      shapes.series.push_back(std::move(series));
    }
    plot = render_svg({shapes}, common.plot);
  }

  std::string content;
  if (format == "table") {
    content = modal_text(model, input);
  } else if (format == "csv") {
    content = to_csv(modal_table(model));
  } else {
    nlohmann::json document = {{"command", "modes"}, {"version", FLEXARM_VERSION}, {"arm", arm_json(input)},
                               {"model", model_json(model)}};
    content = dump(document);
  }
  finish(common, std::move(plot), content);
}

void run_plan(const CommonOptions& common, const PlanOptions& options) {
  const std::string format = chosen_format(common, {"csv", "json"});
  check_output_path(common.output);
  check_output_path(common.plot);
  const std::vector<double> times = plan_times(options);
  const ArmInput input = load_arm(common);
  const ArmModel model = build_model(input, common.modes);
  const Plan<double> plan = make_plan(model.modal(), options);
  const Table table = plan_table(plan, times);

  std::unique_ptr<AtomicFile> plot;
  if (!common.plot.empty())
    plot = render_svg(plan_figure(table, printf_string("%g deg", options.to_deg - options.from_deg) +
                                             printf_string(" in %g s", options.time)),
                      common.plot);

  std::string content;
  if (format == "csv") {
    content = to_csv(table);
  } else {
    nlohmann::json summary = {{"duration", plan.duration()},
                              {"initial_angle", options.from_deg * kDegree},
                              {"final_angle", options.to_deg * kDegree},
                              {"degree", plan.degree()},
                              {"robust_order", plan.robust_order()},
                              {"rate_hz", options.rate},
                              {"samples", times.size()},
                              {"peak_torque", plan.peak_torque()},
                              {"state_to_state", options.from.any() || options.to.any()}};
    nlohmann::json document = {{"command", "plan"}, {"version", FLEXARM_VERSION}, {"arm", arm_json(input)},
                               {"model", model_json(model)}, {"plan", summary},
                               {"samples", columns_json(table)}};
    content = dump(document);
  }
  finish(common, std::move(plot), content);
}

}  // namespace flexarm::cli
