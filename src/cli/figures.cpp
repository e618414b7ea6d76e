// flexarm figures: the data behind the paper's Figs. 1-10 (Sect. IV), one CSV and one SVG each.
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <memory>

#include "cli_error.hpp"
#include "commands.hpp"
#include "flexarm/beam_modes.hpp"
#include "gnuplot.hpp"
#include "arm_model.hpp"
#include "output.hpp"
#include "plan_sampling.hpp"

namespace flexarm::cli {
namespace {

struct FigureData {
  std::string name;
  Table table;
  Figure figure;
};

/// Columns of `source` picked (and renamed) into a new table.
Table pick(const Table& source, const std::vector<std::pair<std::string, std::string>>& columns) {
  Table out;
  std::vector<std::size_t> index;
  for (const auto& [from, to] : columns) {
    index.push_back(source.column(from));
    out.columns.push_back(to);
  }
  out.cells.reserve(source.rows() * index.size());
  for (std::size_t r = 0; r < source.rows(); ++r)
    for (std::size_t c : index) out.cells.push_back(source.at(r, c));
  return out;
}

Plot lines(const std::string& title, const std::string& ylabel, const Table& table,
           const std::vector<std::pair<std::string, std::string>>& series) {
  Plot plot{title, "t [s]", ylabel, {}, false, ylabel.rfind("tau", 0) == 0 ? "top right" : "top left"};
  const std::vector<double> t = table.values("t");
  const char* dashes[] = {"", "dt 2", "dt 4", "dt 5"};
  std::size_t k = 0;
  for (const auto& [column, label] : series) plot.series.push_back({label, t, table.values(column), "lines", dashes[k++ % 4]});
  return plot;
}

/// The link drawn at `snapshots` + 1 instants: columns t, s (along the link), x, y [m]; behind an elastic joint also
/// theta_m, the rotor's angle, which arm_picture draws as a short segment at the base.
Table stroboscopic(const Plan<double>& plan, const BeamModes<double>& beam, int snapshots, int points) {
  const bool motor = plan.model().has_hub_gains();
  Table table;
  table.columns = {"t", "s", "x", "y"};
  if (motor) table.columns.emplace_back("theta_m");
  PlanSample<double> sample = plan.make_sample();
  const double length = beam.arm().length();
  for (int k = 0; k <= snapshots; ++k) {
    const double t = plan.duration() * k / snapshots;
    plan.evaluate(t, sample);
    const double c = std::cos(sample.angle), s = std::sin(sample.angle);
    for (int j = 0; j <= points; ++j) {
      const double along = length * j / points;
      const double w = beam.deflection(along, sample.deflection);  // w(x, t) = sum phi_i(x) delta_i(t)
      table.cells.insert(table.cells.end(), {t, along, along * c - w * s, along * s + w * c});
      if (motor) table.cells.push_back(sample.motor_angle);
    }
  }
  return table;
}

Plot arm_picture(const std::string& title, const Table& table) {
  Plot plot{title, "x [m]", "y [m]", {}, true, "off"};
  Series link{"", {}, {}, "lines", ""};
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (r > 0 && table.at(r, 0) != table.at(r - 1, 0)) {
      link.x.push_back(std::nan(""));
      link.y.push_back(std::nan(""));
    }
    link.x.push_back(table.at(r, 2));
    link.y.push_back(table.at(r, 3));
  }
  plot.series.push_back(std::move(link));
  if (has_column(table, "theta_m")) {
    // The rotor as a segment of a fifth of the link at theta_m, once per instant: its lead over the hub is the
    // joint's twist.
    const std::size_t angle = table.column("theta_m");
    const double radius = table.at(table.rows() - 1, 1) / 5;
    Series rotor{"", {}, {}, "lines", "dt 2"};
    for (std::size_t r = 0; r < table.rows(); ++r) {
      if (r > 0 && table.at(r, 0) == table.at(r - 1, 0)) continue;
      rotor.x.insert(rotor.x.end(), {0.0, radius * std::cos(table.at(r, angle)), std::nan("")});
      rotor.y.insert(rotor.y.end(), {0.0, radius * std::sin(table.at(r, angle)), std::nan("")});
    }
    plot.series.push_back(std::move(rotor));
  }
  return plot;
}

}  // namespace

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = {
      "fig01_design_output", "fig02_joint_and_tip",  "fig03_deflections",     "fig04_torque",
      "fig05_stroboscopic",  "fig06_torque_by_modes", "fig07_joint_by_modes", "fig08_stroboscopic_fast",
      "fig09_torque_fast",   "fig10_joint_and_tip_fast"};
  return names;
}

void run_figures(const CommonOptions& common, const std::string& folder) {
  if (!common.format.empty() && common.format != "csv") throw UsageError("figures writes CSV only (--format csv)");
  if (common.output != "-" || !common.plot.empty()) throw UsageError("figures writes into --out DIR; -o and --plot do not apply");
  if (folder.empty()) throw UsageError("--out needs a folder");
  const ArmInput input = load_arm(common.params_file, common.overrides);
  if (!physical_arm(input)) throw UsageError("figures needs a physical arm (the stroboscopic views draw the mode shapes)");
  const int n = model_modes(input, common.modes);

  PlanOptions slow;  // the paper's move: 90 deg in T = 2 s
  PlanOptions fast = slow;
  fast.time = 1;
  const ArmModel model = build_model(input, n);
  const BeamModes<double>& beam = *model.beam_modes();
  const Plan<double> plan = make_plan(model.modal(), slow);
  const Plan<double> plan_fast = make_plan(model.modal(), fast);
  const Table main = plan_table(plan, slow, plan_times(slow));
  const Table quick = plan_table(plan_fast, fast, plan_times(fast));
  const std::string modes_label = " (n_e = " + std::to_string(n) + ")";

  std::vector<FigureData> figures;
  const auto add = [&figures](const std::string& name, Table table, Figure figure) {
    figures.push_back({name, std::move(table), std::move(figure)});
  };
  const auto& names = figure_names();
  {
    Table t = pick(main, {{"t", "t"}, {"y", "y"}});
    add(names[0], t, {lines("Fig. 1: design output y_d" + modes_label, "y [rad]", t, {{"y", "y_d"}})});
  }
  {
    Table t = pick(main, {{"t", "t"}, {"theta_c", "theta_c"}, {"y_tip", "y_tip"}});
    add(names[1], t, {lines("Fig. 2: clamped joint angle and tip angle", "[rad]", t, {{"theta_c", "theta_c"}, {"y_tip", "y_t"}})});
  }
  {
    std::vector<std::pair<std::string, std::string>> columns = {{"t", "t"}}, series;
    for (int i = 1; i <= n; ++i) {
      columns.emplace_back("delta_" + std::to_string(i), "delta_" + std::to_string(i));
      series.emplace_back("delta_" + std::to_string(i), "delta_" + std::to_string(i));
    }
    Table t = pick(main, columns);
    add(names[2], t, {lines("Fig. 3: flexible modes", "delta_i", t, series)});
  }
  {
    Table t = pick(main, {{"t", "t"}, {"tau", "tau"}});
    add(names[3], t, {lines("Fig. 4: rest-to-rest torque", "tau [N m]", t, {{"tau", "tau_d"}})});
  }
  {
    Table t = stroboscopic(plan, beam, 20, 50);
    add(names[4], t, {arm_picture("Fig. 5: stroboscopic view of the arm (T = 2 s)", t)});
  }
  {
    // Figs. 6 and 7: n_e = 1, 3, 5, each with its default degree 4 n_e + 7.
    Table torque, joint;
    torque.columns = {"t"};
    joint.columns = {"t"};
    std::vector<Table> runs;
    for (int modes : {1, 3, 5}) {
      const Plan<double> p = make_plan(modes == n ? model.modal() : build_model(input, modes).modal(), slow);
      runs.push_back(plan_table(p, slow, plan_times(slow)));
      torque.columns.push_back("tau_ne" + std::to_string(modes));
      joint.columns.push_back("theta_c_ne" + std::to_string(modes));
    }
    for (std::size_t r = 0; r < runs.front().rows(); ++r) {
      torque.cells.push_back(runs.front().at(r, 0));
      joint.cells.push_back(runs.front().at(r, 0));
      for (const Table& run : runs) {
        torque.cells.push_back(run.at(r, run.column("tau")));
        joint.cells.push_back(run.at(r, run.column("theta_c")));
      }
    }
    add(names[5], torque, {lines("Fig. 6: rest-to-rest torque for n_e = 1, 3, 5", "tau [N m]", torque,
                                 {{"tau_ne1", "n_e = 1"}, {"tau_ne3", "n_e = 3"}, {"tau_ne5", "n_e = 5"}})});
    add(names[6], joint, {lines("Fig. 7: clamped joint angle for n_e = 1, 3, 5", "theta_c [rad]", joint,
                                {{"theta_c_ne1", "n_e = 1"}, {"theta_c_ne3", "n_e = 3"}, {"theta_c_ne5", "n_e = 5"}})});
  }
  {
    Table t = stroboscopic(plan_fast, beam, 20, 50);
    add(names[7], t, {arm_picture("Fig. 8: stroboscopic view of the arm (faster motion, T = 1 s)", t)});
  }
  {
    Table t = pick(quick, {{"t", "t"}, {"tau", "tau"}});
    add(names[8], t, {lines("Fig. 9: rest-to-rest torque (faster motion, T = 1 s)", "tau [N m]", t, {{"tau", "tau_d"}})});
  }
  {
    Table t = pick(quick, {{"t", "t"}, {"theta_c", "theta_c"}, {"y_tip", "y_tip"}});
    add(names[9], t, {lines("Fig. 10: clamped joint and tip angle (faster motion, T = 1 s)", "[rad]", t,
                            {{"theta_c", "theta_c"}, {"y_tip", "y_t"}})});
  }

  // Everything computed: now the folder, then every file to a temporary, then all renamed.
  if (::mkdir(folder.c_str(), 0777) != 0 && errno != EEXIST)
    throw Failure("cannot create folder '" + folder + "': " + std::strerror(errno));
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) throw Failure("'" + folder + "' is not a folder");
  const std::string prefix = folder.back() == '/' ? folder : folder + "/";
  std::vector<std::unique_ptr<AtomicFile>> pending;
  for (const FigureData& figure : figures) {
    auto csv = std::make_unique<AtomicFile>(prefix + figure.name + ".csv");
    csv->write(to_csv(figure.table));
    pending.push_back(std::move(csv));
    pending.push_back(render_svg(figure.figure, prefix + figure.name + ".svg"));
  }
  for (auto& file : pending) file->commit();
}

}  // namespace flexarm::cli
