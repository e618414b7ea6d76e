// flexarm identify: the modal model from a measured CSV (flexarm::identification::identify), written as the
// parameter file `--params` reads (or JSON), its report as a table, and a plot of the measured and fitted response.
#include <cmath>
#include <cstdlib>
#include <tuple>

#include "cli_error.hpp"
#include "csv_input.hpp"
#include "flexarm/error.hpp"
#include "flexarm/identification/identify.hpp"
#include "flexarm/identification/model_yaml.hpp"
#include "gnuplot.hpp"
#include "identification_commands.hpp"
#include "identify_report.hpp"
#include "output.hpp"

namespace flexarm::cli {
namespace {

using identification::IdentificationOptions;

/// The flag behind an IdentificationOptions field (or a data column), for messages.
std::string flag_of_field(const std::string& field) {
  if (field == "low_hz" || field == "high_hz") return "--band";
  if (field == "period") return "--period";
  if (field == "modes") return "--modes";
  if (field == "max_evaluations") return "--max-evaluations";
  return "";
}

/// " (line L)" for a field naming a sample, "t[17]": the file line that row came from.
std::string line_of_field(const std::string& field, const std::vector<int>& lines) {
  const auto open = field.find('[');
  if (open == std::string::npos || field.back() != ']') return "";
  const std::size_t row = std::strtoul(field.c_str() + open + 1, nullptr, 10);
  return row < lines.size() ? " (line " + std::to_string(lines[row]) + ")" : "";
}

IdentificationOptions options_of(const CommonOptions& common, const IdentifyOptions& flags) {
  IdentificationOptions options;
  if (common.modes) options.modes = *common.modes;
  if (!flags.band.empty()) std::tie(options.low_hz, options.high_hz) = band_of(flags.band);
  options.period = flags.period;
  options.max_evaluations = flags.max_evaluations;
  if (flags.tip_kind == "angle") options.tip_sensor = identification::TipSensor::angle;
  if (flags.tip_kind == "acceleration") options.tip_sensor = identification::TipSensor::acceleration;
  return options;
}

}  // namespace

void run_identify(const CommonOptions& common, const IdentifyOptions& flags) {
  const std::string format = chosen_format(common.format, {"yaml", "json"});
  if (!common.params_file.empty() || !common.overrides.empty())
    throw UsageError("identify reads no arm: --params and the arm's flags do not apply (it identifies the arm)");
  if (flags.tip_column.empty() != flags.tip_kind.empty())
    throw UsageError("--tip-column and --tip-kind go together (the tip sensor's column and what it measures)");
  IdentificationOptions options = options_of(common, flags);
  check_output_path(common.output);
  check_output_path(common.plot);

  std::vector<std::string> names = {flags.time_column, flags.torque_column, flags.angle_column};
  std::vector<std::string> choosers = {"--time-column", "--torque-column", "--angle-column"};
  if (!flags.tip_column.empty()) {
    names.push_back(flags.tip_column);
    choosers.emplace_back("--tip-column");
  }
  DataColumns data = read_data_columns(flags.data, names, choosers);
  if (!flags.tip_column.empty()) options.tip = std::move(data.values[3]);

  const identification::IdentifiedModel id = [&] {
    try {
      return identification::identify(data.values[0], data.values[1], data.values[2], options);
    } catch (const InvalidInput& error) {
      const std::string flag = flag_of_field(error.field());
      throw Failure(flags.data + ": " + error.what() + line_of_field(error.field(), data.lines) +
                    (flag.empty() ? "" : " (from " + flag + ")"));
    } catch (const identification::IdentificationError& error) {
      throw Failure(flags.data + ": no model identified: " + error.what());
    }
  }();
  const double rate = static_cast<double>(data.lines.size() - 1) / (data.values[0].back() - data.values[0].front());

  std::unique_ptr<AtomicFile> plot;
  if (!common.plot.empty()) plot = render_svg(response_figure(id, rate), common.plot);
  const std::string content =
      format == "yaml" ? identification::to_parameter_yaml(id, flags.data) : identified_json(id, flags.data);

  // The report goes beside the model: to stderr when the model takes stdout, else to stdout.
  const std::string report = identified_text(id, flags.data, options.low_hz, options.high_hz);
  const bool model_on_stdout = written_in_place(common.output);
  write_outputs(common.output, content, *common.out, {plot.get()});
  if (model_on_stdout)
    *common.err << report << std::flush;
  else
    write_output("-", report, *common.out);
}

}  // namespace flexarm::cli
