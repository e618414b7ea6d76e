// flexarm compare: the comparison table (text or JSON), the residual-vs-frequency-error curves (CSV, SVG).
// Built with flexarm::optimization only (src/cli/CMakeLists.txt).
#include "compare_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <flexarm/optimization/compare.hpp>
#include <memory>
#include <nlohmann/json.hpp>

#include "arm_model.hpp"
#include "cli_error.hpp"
#include "gnuplot.hpp"
#include "output.hpp"
#include "report.hpp"
#include "table.hpp"
#include "units.hpp"
#include "version.hpp"

namespace flexarm::cli {
namespace {

namespace opt = flexarm::optimization;

std::string text_table(const opt::Comparison& comparison, const ModalModel<double>& model) {
  std::string out;
  if (comparison.given_torque)
    out += "tau_max = " + printf_string("%g", comparison.torque_limit) + " N m, rigid bang-bang time " +
           printf_string("%.4f", comparison.rigid_time) + " s; ";
  else
    out += "T = " + printf_string("%g", comparison.duration) + " s, rigid floor " +
           printf_string("%.4f", comparison.reference_torque) + " N m; ";
  out += "move " + printf_string("%g", comparison.travel / kDegree) + " deg, n_e = " + std::to_string(model.modes()) +
         "\nresidual: max_i A_i / (4 tau_ref |phi_i'(0)| / omega^2) in %, A_i the mode's amplitude after the move "
         "(Duhamel), omega = omega_i (1 + e) the plant's own frequency, tau_ref = " +
         printf_string("%g", comparison.reference_torque) + " N m; +-e: the worse of both signs\n";
  int width = 36;  // the labels' column: as wide as the longest
  for (const auto& row : comparison.methods) width = std::max(width, static_cast<int>(row.label.size()));
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %9s %9s %9s %7s %10s", width, "method", "T [s]", "peak", "rms", "/floor",
                "nominal %");
  out += line;
  for (const double e : comparison.frequency_errors) {
    std::snprintf(line, sizeof line, " %9s", ("+-" + printf_string("%g", 100 * e) + " %").c_str());
    out += line;
  }
  out += "\n";
  for (const auto& row : comparison.methods) {
    std::snprintf(line, sizeof line, "%-*s %9.4f %9.4f %9.4f %7.3f %10.3g", width, row.label.c_str(), row.duration,
                  row.peak, row.rms, row.floor_ratio, row.residual);
    out += line;
    for (const double value : row.residual_at) out += printf_string(" %9.3g", value);
    out += "\n";
  }
  return out;
}

nlohmann::json comparison_json(const opt::Comparison& comparison) {
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& row : comparison.methods) {
    nlohmann::json at = nlohmann::json::object();
    for (std::size_t k = 0; k < row.residual_at.size(); ++k)
      at[printf_string("%g", comparison.frequency_errors[k])] = row.residual_at[k];
    methods.push_back({{"method", row.key},
                       {"label", row.label},
                       {"duration", row.duration},
                       {"peak_torque", row.peak},
                       {"rms_torque", row.rms},
                       {"floor_ratio", row.floor_ratio},
                       {"residual_percent", row.residual},
                       {"residual_percent_at_error", at},
                       {"curve_percent", row.curve},
                       {"lp_solves", row.lp_solves}});
  }
  nlohmann::json document = {{"given", comparison.given_torque ? "torque_limit" : "duration"},
                             {"reference_torque", comparison.reference_torque},
                             {"travel", comparison.travel},
                             {"frequency_errors", comparison.frequency_errors},
                             {"curve_errors", comparison.curve_errors},
                             {"residual_definition",
                              "percent of 4 tau_ref |phi_i'(0)| / omega^2 at the plant's own frequency "
                              "omega = omega_i (1 + e), worst mode, undamped Duhamel response"},
                             {"methods", methods}};
  if (comparison.given_torque) {
    document["torque_limit"] = comparison.torque_limit;
    document["rigid_time"] = comparison.rigid_time;
  } else {
    document["duration"] = comparison.duration;
  }
  return document;
}

Table curve_table(const opt::Comparison& comparison) {
  Table table;
  table.columns.emplace_back("frequency_error");
  for (const auto& row : comparison.methods) table.columns.push_back(row.key);
  for (std::size_t k = 0; k < comparison.curve_errors.size(); ++k) {
    table.cells.push_back(comparison.curve_errors[k]);
    for (const auto& row : comparison.methods) table.cells.push_back(row.curve[k]);
  }
  return table;
}

Figure curve_figure(const opt::Comparison& comparison) {
  Plot plot{"residual vibration against plant frequency error", "frequency error [%]",
            "residual [% of unshaped bang-bang]", {}, false, "top center"};
  std::vector<double> x;
  for (const double e : comparison.curve_errors) x.push_back(100 * e);
  const char* dashes[] = {"", "dt 2", "dt 3", "dt 4"};
  std::size_t k = 0;
  for (const auto& row : comparison.methods) {
    std::vector<double> y;
    for (const double value : row.curve) y.push_back(std::min(value, 100.0));  // clipped: the unshaped level
    plot.series.push_back({row.label, x, y, "lines", dashes[k++ % 4]});
  }
  return {plot};
}

}  // namespace

void add_compare_options(CLI::App& app, CompareCommandOptions& options) {
  const auto positive = CLI::PositiveNumber;
  CLI::Option* limit = app.add_option("--torque-limit", options.torque_limit,
                                      "tau_max [N m]: compare move times (default 1 N m)")
                           ->check(positive)->type_name("N_M");
  app.add_option("--time", options.time, "T [s]: compare peak torques instead")->check(positive)->type_name("T")
      ->excludes(limit);
  app.add_option("--from", options.from_deg, "initial angle [deg] (default 0)")->type_name("DEG");
  app.add_option("--to", options.to_deg, "final angle [deg] (default 90)")->type_name("DEG");
  std::string keys;
  for (const auto method : opt::all_methods()) keys += (keys.empty() ? "" : ",") + opt::method_key(method);
  app.add_option("--methods", options.methods, "methods, comma-separated (default all: " + keys + ")")
      ->delimiter(',')->type_name("LIST");
  app.add_option("--intervals", options.intervals, "knot intervals of the LPs' B-spline (default 32)")
      ->check(CLI::Range(4, 512))->type_name("N");
  app.add_option("--band", options.band, "robust minimum time: +-relative frequency band (default 0.15)")
      ->check(CLI::Range(0.0, 0.9))->type_name("X");
  app.add_option("--tolerance", options.tolerance,
                 "robust minimum time: residual tolerance, fraction of the unshaped bang-bang's (default 0.05)")
      ->check(positive)->type_name("X");
  app.add_option("--family", options.family,
                 "the LPs' family: smooth (default, a B-spline) or steps (the torque held over each period of --rate)")
      ->check(CLI::IsMember({"smooth", "steps"}))->type_name("NAME");
  app.add_option("--rate", options.rate, "steps family: the control rate [Hz] (default 1000)")
      ->check(positive)->type_name("HZ");
  app.add_option("--curves", options.curves, "residual vs frequency error (-30 % .. +30 %) per method, CSV")
      ->type_name("FILE.csv");
}

void run_compare(const CommonOptions& common, const CompareCommandOptions& options) {
  const std::string format = chosen_format(common.format, {"table", "json"});
  if (!std::isfinite(options.from_deg) || !std::isfinite(options.to_deg) || options.from_deg == options.to_deg)
    throw UsageError("--from and --to must be finite and different angles [deg]");
  check_output_path(common.output);
  check_output_path(common.plot);
  check_output_path(options.curves);
  const ArmInput input = load_arm(common.params_file, common.overrides);
  const ArmModel model = build_model(input, common.modes);

  opt::CompareOptions compare;
  if (options.time)
    compare.duration = *options.time;
  else
    compare.torque_limit = options.torque_limit.value_or(1.0);
  compare.search.family.intervals = options.intervals;
  compare.band = options.band;
  if (options.family == "steps") compare.search.torque_family = opt::TorqueFamily::steps;
  compare.search.control_rate = options.rate;
  compare.tolerance = options.tolerance;
  if (!options.methods.empty()) {
    compare.methods.clear();
    try {
      for (const auto& key : options.methods) compare.methods.push_back(opt::method_from_key(key));
    } catch (const InvalidInput& error) {
      throw UsageError(std::string(error.what()) + " (from --methods)");
    }
  }
  opt::Comparison comparison;
  try {
    const Travel<double> angles{options.from_deg * kDegree, options.to_deg * kDegree};
    comparison = opt::compare_methods(model.modal(), angles, compare);
  } catch (const InvalidInput& error) {
    throw UsageError(error.what());
  } catch (const flexarm::Error& error) {  // InfeasibleLimits, LpError, NumericalLimit
    throw Failure(error.what());
  }

  std::unique_ptr<AtomicFile> plot, curves;
  if (!common.plot.empty()) plot = render_svg(curve_figure(comparison), common.plot);
  if (!options.curves.empty()) {
    curves = std::make_unique<AtomicFile>(options.curves);
    curves->write(to_csv(curve_table(comparison)));
  }
  std::string content;
  if (format == "table") {
    content = text_table(comparison, model.modal());
  } else {
    nlohmann::json document = {{"command", "compare"}, {"version", FLEXARM_VERSION}, {"arm", arm_json(input)},
                               {"model", model_json(model)}, {"comparison", comparison_json(comparison)}};
    content = dump(document);
  }
  write_outputs(common.output, content, *common.out, {plot.get(), curves.get()});
}

}  // namespace flexarm::cli
