// flexarm plan: the plan sampled at the rate (CSV, or JSON with the summary and the modal data), and its plot.
#include <cmath>
#include <optional>
#include <flexarm/table_export/table_header.hpp>
#include <nlohmann/json.hpp>

#include "arm_model.hpp"
#include "cli_error.hpp"
#include "commands.hpp"
#include "gnuplot.hpp"
#include "optimal_plan.hpp"
#include "output.hpp"
#include "plan_sampling.hpp"
#include "report.hpp"
#include "version.hpp"

namespace flexarm::cli {
namespace {

Figure plan_figure(const Table& table, const std::string& title) {
  const std::vector<double> t = table.values("t");
  Plot torque{title + ": torque", "t [s]", "tau [N m]", {}, false, "top right"};
  torque.series.push_back({"tau_d", t, table.values("tau"), "lines", ""});
  Plot angles{"angles", "t [s]", "[rad]", {}, false};
  angles.series.push_back({"y (design output)", t, table.values("y"), "lines", ""});
  angles.series.push_back({"theta_c (clamped joint)", t, table.values("theta_c"), "lines", "dt 2"});
  if (has_column(table, "theta_m"))
    angles.series.push_back({"theta_m (motor)", t, table.values("theta_m"), "lines", "dt 3"});
  const std::vector<double> tip = table.values("y_tip");
  if (!tip.empty() && !std::isnan(tip.front())) angles.series.push_back({"y_t (tip)", t, tip, "lines", "dt 4"});
  return {torque, angles};
}

/// --name and --scalar for --format cpp, checked before any work so that a bad flag costs nothing and writes nothing.
void check_export_flags(const PlanOptions& options, const std::string& format) {
  if (format != "cpp" && (options.export_name || options.export_scalar))
    throw UsageError(std::string(options.export_name ? "--name" : "--scalar") + " applies only to --format cpp");
  try {
    if (options.export_name) embedded::validate_identifier(*options.export_name);
    if (options.export_scalar) embedded::table_scalar_from_name(*options.export_scalar);
  } catch (const InvalidInput& error) {
    throw UsageError(std::string("--") + error.what());
  }
}

}  // namespace

void run_plan(const CommonOptions& common, const PlanOptions& options) {
  const std::string format = chosen_format(common.format, {"csv", "json", "cpp"});
  check_export_flags(options, format);
  check_output_path(common.output);
  check_output_path(common.plot);
  check_optimal_flags(options);
  if (options.profile != "min-time") plan_times(options);  // a grid too large fails before any work
  const ArmInput input = load_arm(common.params_file, common.overrides);
  const bool optimized = is_optimal_profile(options.profile);
  const ArmModel model = build_model(input, planned_modes(input, common.modes, options));
  OptimalReport optimal;
  const Plan<double> plan = make_plan(model.modal(), options, &optimal);
  if (optimized) report_unplanned(input, plan, optimal);
  const std::vector<double> times = plan_times(plan.duration(), options.rate);
  // The table only where the whole of it is needed (a plot, JSON's columns); CSV alone goes out row by row.
  std::optional<Table> table;
  if (!common.plot.empty() || format == "json") table = plan_table(plan, options, times);

  std::unique_ptr<AtomicFile> plot;
  if (!common.plot.empty())
    plot = render_svg(plan_figure(*table, printf_string("%g deg", options.to_deg - options.from_deg) +
                                              printf_string(" in %g s", plan.duration()) +
                                              (optimized ? " (" + options.profile + ", " + optimal.family + ")" : "")),
                      common.plot);

  Producer content;
  if (format == "csv") {
    content = [&](Sink& sink) {
      if (table) {
        write_csv(*table, sink);
      } else {
        write_plan_csv(plan, options, times, sink);
      }
    };
  } else if (format == "cpp") {
    const std::string header = embedded::plan_table_header(
        plan, options.export_name.value_or("flexarm_plan"),
        embedded::table_scalar_from_name(options.export_scalar.value_or("float")));
    content = [header](Sink& sink) { sink.write(header); };
  } else {
    nlohmann::json summary = {{"duration", plan.duration()},
                              {"initial_angle", options.from_deg * kDegree},
                              {"final_angle", options.to_deg * kDegree},
                              {"degree", plan.degree()},
                              {"robust_order", plan.robust_order()},
                              {"rate_hz", options.rate},
                              {"samples", table->rows()},
                              {"peak_torque", plan.peak_torque()},
                              {"state_to_state", options.from.any() || options.to.any()},
                              {"profile", options.profile}};
    if (optimized) summary["optimal"] = optimal_report_json(optimal);
    nlohmann::json document = {{"command", "plan"}, {"version", FLEXARM_VERSION}, {"arm", arm_json(input)},
                               {"model", model_json(model)}, {"plan", summary},
                               {"samples", nullptr}};
    content = [document = std::move(document), &table](Sink& sink) {
      write_json_with_table(document, "samples", *table, sink);
    };
  }
  const bool on_stdout = written_in_place(common.output);
  stream_outputs(common.output, content, *common.out, {plot.get()});
  // An optimal plan's report goes beside the output (as simulate's): to stderr when the output takes stdout.
  if (optimized && format != "json") {
    if (on_stdout)
      *common.err << optimal_report_text(optimal) << std::flush;
    else
      write_output("-", optimal_report_text(optimal), *common.out);
  }
}

}  // namespace flexarm::cli
