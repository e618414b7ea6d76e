// flexarm modes: the modal table of the arm (text, CSV or JSON), and a plot of the mode shapes.
#include <nlohmann/json.hpp>

#include "arm_model.hpp"
#include "cli_error.hpp"
#include "commands.hpp"
#include "gnuplot.hpp"
#include "output.hpp"
#include "report.hpp"
#include "version.hpp"

namespace flexarm::cli {

void run_modes(const CommonOptions& common) {
  const std::string format = chosen_format(common.format, {"table", "csv", "json"});
  check_output_path(common.output);
  check_output_path(common.plot);
  const ArmInput input = load_arm(common.params_file, common.overrides);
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
  write_outputs(common.output, content, *common.out, {plot.get()});
}

}  // namespace flexarm::cli
