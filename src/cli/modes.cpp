// flexarm modes: the modal table of the arm (text, CSV or JSON), and a plot of the mode shapes.
#include <nlohmann/json.hpp>
#include <utility>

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
    Figure figure{shapes};
    if (model.modal().has_hub_gains()) {
      // Behind an elastic joint: the rotor's modal angle psi_R beside the hub's phi'(0); their difference twists
      // the spring.
      Plot twist{"joint twist per mode", "mode i", "[rad/sqrt(kg m^2)]", {}, false, "top right"};
      Series rotor{"psi_R (rotor)", {}, {}, "points pt 7", ""}, hub{"phi'(0) (hub)", {}, {}, "points pt 5", ""},
          spring{"psi_R - phi'(0) (twist)", {}, {}, "impulses", ""};
      for (Series* series : {&rotor, &hub, &spring}) {
        series->x.reserve(static_cast<std::size_t>(model.modes()));
        series->y.reserve(static_cast<std::size_t>(model.modes()));
      }
      for (int i = 0; i < model.modes(); ++i) {
        const double rotor_angle = (*beam)[i].rotor_angle(), hub_slope = (*beam)[i].base_slope();
        for (Series* series : {&rotor, &hub, &spring}) series->x.push_back(static_cast<double>(i + 1));
        rotor.y.push_back(rotor_angle);
        hub.y.push_back(hub_slope);
        spring.y.push_back(rotor_angle - hub_slope);
      }
      twist.series.push_back(std::move(spring));
      twist.series.push_back(std::move(rotor));
      twist.series.push_back(std::move(hub));
      figure.push_back(std::move(twist));
    }
    plot = render_svg(figure, common.plot);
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
