// flexarm excite: the periodic multisine experiment (flexarm::identification::excite) as CSV t,tau, its report
// (crest factor, rms, peak, the arm's excursion under it), and a plot of the torque and its spectrum.
#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>

#include "arm_model.hpp"
#include "cli_error.hpp"
#include "flexarm/error.hpp"
#include "flexarm/identification/excitation.hpp"
#include "gnuplot.hpp"
#include "identification_commands.hpp"
#include "output.hpp"
#include "report.hpp"
#include "table.hpp"
#include "units.hpp"

namespace flexarm::cli {
namespace {

using identification::Excitation;

/// The flag that sets an ExcitationRequest field, for messages.
std::string flag_of_field(const std::string& field) {
  if (field == "low_hz" || field == "high_hz") return "--band";
  if (field == "duration") return "--duration";
  if (field == "sample_rate") return "--rate";
  if (field == "torque_limit") return "--torque-limit";
  if (field == "periods") return "--periods";
  return "";
}

Figure excitation_figure(const Excitation& e, double high_hz) {
  const auto period = static_cast<std::size_t>(e.period_samples);
  const std::vector<double> one(e.torque.begin(), e.torque.begin() + static_cast<std::ptrdiff_t>(period));
  Plot torque{"multisine excitation: one period of " + printf_string("%g s", e.period()), "t [s]", "tau [N m]", {},
              false, "off"};
  Series samples{"tau", e.times(), one, "steps", ""};
  samples.x.resize(period);
  torque.series.push_back(std::move(samples));

  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, one);
  Plot lines{"its spectrum: amplitude of each line of " + printf_string("%g Hz", e.resolution_hz()), "f [Hz]",
             "|tau| [N m]", {}, false, "off"};
  Series amplitude{"", {}, {}, "impulses", ""};
  const auto shown = std::min(period / 2, static_cast<std::size_t>(std::ceil(1.5 * high_hz / e.resolution_hz())) + 1);
  for (std::size_t k = 1; k < shown; ++k) {
    amplitude.x.push_back(static_cast<double>(k) * e.resolution_hz());
    amplitude.y.push_back(2 * std::abs(spectrum[k]) / static_cast<double>(period));
  }
  lines.series.push_back(std::move(amplitude));
  return {torque, lines};
}

std::string report_text(const Excitation& e, const std::string& arm, int modes, bool undamped) {
  std::string text = "excitation: " + std::to_string(e.last_line - e.first_line + 1) + " lines from " +
                     printf_string("%g", e.first_line * e.resolution_hz()) + " to " +
                     printf_string("%g Hz", e.last_line * e.resolution_hz()) + " every " +
                     printf_string("%g Hz", e.resolution_hz()) + ", " + std::to_string(e.periods) + " periods of " +
                     printf_string("%g s", e.period()) + ", " + std::to_string(e.torque.size()) + " samples at " +
                     printf_string("%g Hz", e.sample_rate) + "\n";
  double peak = 0;
  for (double v : e.torque) peak = std::max(peak, std::abs(v));
  text += "torque: peak " + printf_string("%.6g N m", peak) + ", rms " + printf_string("%.6g N m", e.rms_torque) +
          ", crest factor " + printf_string("%.4g", e.crest_factor) + "\n";
  const auto& x = *e.excursion;
  text += "excursion (" + arm + ", " + std::to_string(modes) + " modes, from rest): max |theta| " +
          printf_string("%.4g rad", x.max_angle) + printf_string(" (%.3g deg)", x.max_angle / kDegree) +
          ", max |theta_c| " + printf_string("%.4g rad", x.max_clamped_angle) + ", max |theta'| " +
          printf_string("%.4g rad/s", x.max_angle_rate) + ", max |delta_i| " + printf_string("%.4g", x.max_deflection) +
          ", theta at the end " + printf_string("%.3g rad", x.end_angle) + "\n";
  if (undamped)
    text += "note: the model is undamped (give --damping): its excursion at a resonance grows with the duration\n";
  return text;
}

}  // namespace

void run_excite(const CommonOptions& common, const ExciteOptions& options) {
  chosen_format(common.format, {"csv"});
  const auto [low, high] = band_of(options.band);
  const double exact = options.duration * options.rate, samples = std::round(exact);
  if (!(samples <= 5e7))
    throw UsageError("--duration x --rate asks for " + printf_string("%.0f", samples) + " samples: at most 50 million");
  // Nothing is rounded: a record is a whole number of samples (1e-9 relative absorbs the decimal input's rounding).
  if (!(std::abs(exact - samples) <= 1e-9 * std::max(1.0, samples)) || samples < 1)
    throw UsageError("--duration " + printf_string("%g s", options.duration) + " at " +
                     printf_string("%g Hz", options.rate) + " is " + printf_string("%.6g", exact) +
                     " samples: not a whole number; choose a duration of a whole number of samples (" +
                     printf_string("%g s", std::max(1.0, std::floor(exact)) / options.rate) + " or " +
                     printf_string("%g s", (std::floor(exact) + 1) / options.rate) + ")");
  if (std::fmod(samples, options.periods) != 0)
    throw UsageError("--duration " + printf_string("%g s", options.duration) + " at " +
                     printf_string("%g Hz", options.rate) + " is " + printf_string("%.0f", samples) +
                     " samples: not a whole number of " + std::to_string(options.periods) +
                     " periods (--periods); choose a duration of N x periods samples");
  const double resolution = options.rate / (samples / options.periods);
  if (low < resolution * (1 - 1e-9))
    throw UsageError("--band " + format_pair(low, high) + ": F1 is below the line spacing 1 / period = " +
                     printf_string("%g Hz", resolution) + " (lengthen --duration or lower --periods)");
  check_output_path(common.output);
  check_output_path(common.plot);
  const ArmInput input = load_arm(common.params_file, common.overrides);
  const ArmModel model = build_model(input, common.modes);

  identification::ExcitationRequest request;
  request.low_hz = low;
  request.high_hz = high;
  request.duration = options.duration;
  request.sample_rate = options.rate;
  request.torque_limit = options.torque_limit;
  request.periods = options.periods;
  request.model = model.modal();
  Excitation excitation = [&] {
    try {
      return identification::excite(request);
    } catch (const InvalidInput& error) {
      const std::string flag = flag_of_field(error.field());
      throw UsageError(std::string(error.what()) + (flag.empty() ? "" : " (from " + flag + ")"));
    }
  }();

  std::unique_ptr<AtomicFile> plot;
  if (!common.plot.empty()) plot = render_svg(excitation_figure(excitation, high), common.plot);

  Table table;
  table.columns = {"t", "tau"};
  const std::vector<double> t = excitation.times();
  for (std::size_t k = 0; k < t.size(); ++k) table.cells.insert(table.cells.end(), {t[k], excitation.torque[k]});
  const std::string content =
      "# flexarm excite: periodic multisine " + format_pair(low, high) + " Hz, " + std::to_string(excitation.periods) +
      " periods of " + std::to_string(excitation.period_samples) + " samples, |tau| <= " +
      printf_string("%g N m", options.torque_limit) + "\n" +
      "# t [s] = k / rate; tau [N m]: tau[k] is held on [t_k, t_k + h), h = 1 / rate (zero-order hold)\n" +
      to_csv(table);

  // The report goes beside the CSV: to stderr when the CSV takes stdout, else to stdout (as simulate does).
  const std::string report = report_text(excitation, input.source, model.modes(), model.modal().damping().maxCoeff() == 0);
  const bool csv_on_stdout = written_in_place(common.output);
  write_outputs(common.output, content, *common.out, {plot.get()});
  if (csv_on_stdout)
    *common.err << report << std::flush;
  else
    write_output("-", report, *common.out);
}

}  // namespace flexarm::cli
