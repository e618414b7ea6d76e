// The flexarm command-line tool as a function: the table of subcommands, their flags (CLI11), and error
// reporting. Each subcommand's work is in its own file (modes.cpp, plan.cpp, simulate.cpp, figures.cpp,
// compare_command.cpp); main.cpp only calls run_cli() with the process's streams.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <sstream>
#include <string_view>

#include "run_cli.hpp"

#include "cli_error.hpp"
#include "commands.hpp"
#include "compare_command.hpp"
#include "identification_commands.hpp"
#include "parameters.hpp"
#include "two_link_command.hpp"
#include "version.hpp"

namespace cli = flexarm::cli;

namespace {

constexpr const char* kExamples = R"(Examples:
  flexarm plan                                  the paper's 90 deg move in 2 s (n_e = 3), CSV on stdout
  flexarm plan --to 45 --time 1.5 -o move.csv   another move, into a file
  flexarm plan --payload-mass 0.5 --plot tau.svg   a heavier payload, with a plot
  flexarm plan --params my_arm.yaml --modes 4 --rate 10000
  flexarm modes                                 the modal table of the paper's arm
  flexarm simulate --plant-modes 6 --payload-scale 1.2 --kp 20 --kd 1
  flexarm figures --out figures/                the data and plots of the paper's Figs. 1-10
Exit status: 0 success, 1 failure (file, value in a file, output), 2 usage error (command line).)";

/// x > 0 (finite), with a short message.
const CLI::Validator positive(
    [](std::string& text) {
      const double value = std::strtod(text.c_str(), nullptr);
      return std::isfinite(value) && value > 0 ? std::string() : "must be a finite number > 0, got " + text;
    },
    "> 0");
const CLI::Validator non_negative(
    [](std::string& text) {
      const double value = std::strtod(text.c_str(), nullptr);
      return std::isfinite(value) && value >= 0 ? std::string() : "must be a finite number >= 0, got " + text;
    },
    ">= 0");

/// Keys' values as flags: --length 0.7, --damping 0.01,0.02,0.03.
struct ParameterFlags {
  std::map<std::string, double> scalars;
  std::map<std::string, std::vector<double>> lists;
  std::map<std::string, CLI::Option*> options;
};

/// --plot writes SVG only: a name with another extension (.png, .pdf) would hold a file its name misdescribes.
CLI::Validator svg_name() {
  return CLI::Validator(
      [](const std::string& path) -> std::string {
        const std::string name = path.substr(path.find_last_of('/') + 1);
        const auto dot = name.find_last_of('.');
        if (dot == std::string::npos || dot == 0) return "";
        std::string extension = name.substr(dot);
        std::transform(extension.begin(), extension.end(), extension.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (extension == ".svg") return "";
        return "'" + path + "' ends in " + name.substr(dot) + ": the plot is written as SVG only; give a name ending in .svg";
      },
      "");  // no text of its own in --help: the type name says FILE.svg
}

void add_common(CLI::App& app, cli::CommonOptions& common, ParameterFlags& flags, const char* format_help) {
  app.add_option("--params", common.params_file, "YAML parameter file (default: the paper's arm, data/paper_arm.yaml)")
      ->type_name("FILE");
  for (const auto& key : cli::parameter_keys()) {
    const std::string flag = cli::flag_of_key(key.name);
    CLI::Option* option = key.is_list ? app.add_option(flag, flags.lists[key.name], key.description)->delimiter(',')->type_name("LIST")
                                      : app.add_option(flag, flags.scalars[key.name], key.description)->type_name("X");
    option->group("Arm parameters (override the file)");
    flags.options[key.name] = option;
  }
  app.add_option("--modes", common.modes,
                 "number of modes n_e (default 3; identified model: all listed; min-peak, min-time: every mode up to "
                 "a tenth of --rate, at least 3)")
      ->check(CLI::Range(1, 64))->type_name("N");
  app.add_option("--format", common.format, format_help)->type_name("FORMAT");
  app.add_option("-o,--output", common.output, "output file, written atomically (default: standard output)")->type_name("FILE");
  app.add_option("--plot", common.plot, "also draw an SVG plot with gnuplot (a name ending in .svg, or with no extension)")
      ->check(svg_name())->type_name("FILE.svg");
}

void add_plan_options(CLI::App& app, cli::PlanOptions& plan) {
  app.add_option("--time", plan.time, "duration T [s] (default 2; min-time finds it)")
      ->check(positive)->type_name("T")->each([&plan](const std::string&) { plan.time_given = true; });
  app.add_option("--from", plan.from_angles, "initial angle [deg] (default 0); a two-link arm: shoulder,elbow (0,0)")
      ->delimiter(',')->type_name("DEG");
  app.add_option("--to", plan.to_angles, "final angle [deg] (default 90); a two-link arm: shoulder,elbow (90,90)")
      ->delimiter(',')->type_name("DEG");
  app.add_flag("--linearized", plan.linearized,
               "a two-link arm: plan on the arm linearised at the mid elbow angle (docs/two_link.md#figures)");
  app.add_option("--degree", plan.degree, "degree of the design-output polynomial, odd (default 4 m n_e + 7: 19 for n_e = 3)")
      ->type_name("D");
  app.add_option("--robust", plan.robust, "robust order m: each mode factor raised to m (1, 2 or 3; default 1)")
      ->check(CLI::Range(1, 3))->type_name("M");
  app.add_option("--rate", plan.rate, "sample rate [Hz] (default 1000); samples at t = k / rate, k = 0..round(T rate)")
      ->check(positive)->type_name("HZ");
  const char* group = "State-to-state (non-rest boundary states)";
  app.add_option("--from-rate", plan.from.rate_deg, "initial angular rate [deg/s]")->group(group)->type_name("DEG/S");
  app.add_option("--from-deflection", plan.from.deflection, "initial deflections delta_i")->delimiter(',')->group(group)->type_name("LIST");
  app.add_option("--from-deflection-rate", plan.from.deflection_rate, "initial deflection rates delta_i'")->delimiter(',')->group(group)->type_name("LIST");
  app.add_option("--to-rate", plan.to.rate_deg, "final angular rate [deg/s]")->group(group)->type_name("DEG/S");
  app.add_option("--to-deflection", plan.to.deflection, "final deflections delta_i")->delimiter(',')->group(group)->type_name("LIST");
  app.add_option("--to-deflection-rate", plan.to.deflection_rate, "final deflection rates delta_i'")->delimiter(',')->group(group)->type_name("LIST");
}

void add_profile_options(CLI::App& app, cli::PlanOptions& plan) {
  app.add_option("--profile", plan.profile,
                 "polynomial (default), bang-coast-bang, min-peak (at --time) or min-time (under --torque-limit)")
      ->check(CLI::IsMember({"polynomial", "bang-coast-bang", "min-peak", "min-time"}))->type_name("NAME");
  const auto note_shape = [&plan](const std::string&) { plan.shape_given = true; };
  app.add_option("--transition", plan.transition,
                 "bang-coast-bang: each of the four transitions, fraction of T in (0, 0.25] (default 0.1)")
      ->type_name("X")->each(note_shape);
  app.add_option("--coast", plan.coast, "bang-coast-bang: coast phase, fraction of T (default 0)")
      ->type_name("X")->each(note_shape);
  const char* group = "Optimal profiles (min-peak, min-time: docs/optimal_profiles.md)";
  app.add_option("--family", plan.family, "steps (default: the torque held over each period of --rate, the exact "
                                          "optimum for that controller) or smooth (a spline, torque rate continuous)")
      ->check(CLI::IsMember({"smooth", "steps"}))->group(group)->type_name("NAME");
  app.add_option("--rate-limit", plan.rate_limit, "torque-rate limit |d tau/dt| <= R [N m/s]")
      ->check(positive)->group(group)->type_name("R");
  app.add_option("--band", plan.band, "robust: relative frequency error B in (0, 0.5] every mode must tolerate")
      ->group(group)->type_name("B");
  app.add_option("--tolerance", plan.tolerance,
                 "robust: residual <= V x the unshaped rigid bang-bang's envelope over the band, V in (0, 1)")
      ->group(group)->type_name("V");
  app.add_option("--iteration-limit", plan.iteration_limit,
                 "steps family: the most simplex iterations the LPs may take, a bound on the solve time (spent: exit 1)")
      ->check(CLI::Range(1, 1000000000))->group(group)->type_name("N");
}

void add_export_options(CLI::App& app, cli::PlanOptions& plan) {
  const char* group = "Export (--format cpp: a C++ header defining the plan table, docs/embedded.md)";
  app.add_option("--name", plan.export_name, "the plan's C++ identifier (default flexarm_plan)")
      ->group(group)->type_name("NAME");
  app.add_option("--scalar", plan.export_scalar, "the table's scalar type: float (default) or double")
      ->group(group)->type_name("TYPE");
}

void add_simulate_options(CLI::App& app, cli::SimulateOptions& sim) {
  const char* plant = "Plant (the simulated arm)";
  app.add_option("--plant-modes", sim.plant_modes, "modes of the simulated arm (default: --modes)")
      ->check(CLI::Range(1, 64))->group(plant)->type_name("N");
  app.add_option("--stiffness-scale", sim.stiffness_scale, "plant EI / model EI (default 1)")
      ->check(positive)->group(plant)->type_name("X");
  app.add_option("--payload-scale", sim.payload_scale, "plant payload (Mp, Jp) / model payload (default 1)")
      ->check(non_negative)->group(plant)->type_name("X");
  app.add_option("--plant-damping", sim.plant_damping, "plant damping ratios zeta_i (one for all, or one per mode)")
      ->delimiter(',')->group(plant)->type_name("LIST");
  app.add_option("--plant-friction-scale", sim.plant_friction_scale,
                 "plant joint friction / model joint friction: all four values (docs/friction.md; default 1)")
      ->check(non_negative)->group(plant)->type_name("X");
  app.add_option("--initial-angle", sim.initial_angle_deg, "plant initial angle [deg] (default --from)")->group(plant)->type_name("DEG");
  app.add_option("--initial-rate", sim.initial_rate_deg, "plant initial rate [deg/s] (default 0)")->group(plant)->type_name("DEG/S");
  app.add_option("--initial-deflection", sim.initial_deflection, "plant initial deflections delta_i")
      ->delimiter(',')->group(plant)->type_name("LIST");
  app.add_option("--initial-deflection-rate", sim.initial_deflection_rate, "plant initial deflection rates")
      ->delimiter(',')->group(plant)->type_name("LIST");
  const char* control = "Control";
  app.add_option("--kp", sim.kp, "joint PD gain k_p of eq. (15) [N m/rad] (default 0: feedforward only)")
      ->check(non_negative)->group(control)->type_name("KP");
  app.add_option("--kd", sim.kd, "joint PD gain k_d of eq. (15) [N m s/rad] (default 0)")
      ->check(non_negative)->group(control)->type_name("KD");
  app.add_option("--settle", sim.settle, "time simulated after T, for the residual vibration [s] (default 1)")
      ->check(non_negative)->group(control)->type_name("S");
  app.add_option("--torque-limit", sim.torque_limit, "actuator saturation |tau| <= LIMIT [N m]")
      ->check(positive)->group(control)->type_name("LIMIT");
  app.add_flag("--no-friction-compensation", sim.no_friction_compensation,
               "plan without the joint friction part tau_f (docs/friction.md)")
      ->group(control);
  const char* replanning = "Disturbance and replanning (docs/state_to_state.md)";
  app.add_option("--disturbance-time", sim.disturbance_time, "start of a 1 ms torque pulse on the plant, in [0, T) [s]")
      ->group(replanning)->type_name("S");
  app.add_option("--disturbance-torque-impulse", sim.disturbance_impulse, "the pulse's impulse [N m s]")
      ->group(replanning)->type_name("N_M_S");
  app.add_option("--replan-at", sim.replan_at, "replan from the plant's state at this time in (0, T) [s]")
      ->group(replanning)->type_name("S");
}

/// What the command line sets for one subcommand: each subcommand has its own, as CLI11 binds every flag to a
/// variable.
struct CommandLine {
  cli::CommonOptions common;
  ParameterFlags parameters;
  cli::PlanOptions plan;
  cli::SimulateOptions simulate;
  std::string folder;  ///< figures --out
  cli::CompareCommandOptions compare;
  cli::ExciteOptions excite;
  cli::IdentifyOptions identify;
};

/// A subcommand: its name and help, the flags it takes besides the common ones, and what it runs once parsed.
struct Subcommand {
  const char* name;
  const char* summary;
  const char* format_help;
  const char* footer;
  void (*add_options)(CLI::App& app, CommandLine& line);
  void (*run)(const CommandLine& line);
};

const Subcommand kSubcommands[] = {
    {"modes", "the modal table: beta_i, omega_i, f_i, phi_i'(0), phi_i(l)/l, c_i and J", "table (default), csv or json",
     "Example: flexarm modes --modes 5 --payload-mass 0.2",
     [](CLI::App&, CommandLine&) {}, [](const CommandLine& line) { cli::run_modes(line.common); }},
    {"plan", "the rest-to-rest (or state-to-state) plan sampled at a rate, as CSV",
     "csv (default), json (summary, modal data and samples) or cpp (a C++ header: the plan table)",
     "CSV columns: t,tau,y,theta,theta_dot,theta_c,theta_c_dot,y_tip,delta_1..delta_N,delta_dot_1..delta_dot_N\n"
     "Example: flexarm plan --to 45 --time 1 --rate 10000 -o move.csv --plot move.svg\n"
     "Example: flexarm plan --format cpp --name paper_move -o paper_move.hpp   (for a microcontroller)\n"
     "Example: flexarm plan --profile min-time --torque-limit 1 --family steps --band 0.15 --tolerance 0.05",
     [](CLI::App& app, CommandLine& line) {
       add_plan_options(app, line.plan);
       add_profile_options(app, line.plan);
       app.add_option("--torque-limit", line.plan.torque_limit,
                      "min-time: |tau| <= TAU [N m]; min-peak: a limit its peak must meet")
           ->check(positive)->group("Optimal profiles (min-peak, min-time: docs/optimal_profiles.md)")->type_name("TAU");
       add_export_options(app, line.plan);
     },
     [](const CommandLine& line) {
       if (cli::is_two_link_file(line.common.params_file)) return cli::run_two_link_plan(line.common, line.plan);
       cli::run_plan(line.common, cli::one_link_angles(line.plan));
     }},
    {"simulate", "the plan run through the CVODE simulator, with residual vibration after T",
     "csv (default) or json (summary and modal data)",
     "The residual summary goes to stderr (to stdout when -o is given).\n"
     "Example: flexarm simulate --plant-modes 6 --stiffness-scale 0.9 --kp 20 --kd 1 -o run.csv\n"
     "Example: flexarm simulate --profile min-time --torque-limit 1 --family steps --stiffness-scale 0.9\n"
     "Example: flexarm simulate --disturbance-time 0.8 --disturbance-torque-impulse 0.05 --replan-at 0.9",
     [](CLI::App& app, CommandLine& line) {
       add_plan_options(app, line.plan);
       add_profile_options(app, line.plan);
       add_simulate_options(app, line.simulate);
     },
     [](const CommandLine& line) {
       if (cli::is_two_link_file(line.common.params_file))
         return cli::run_two_link_simulate(line.common, line.plan, line.simulate);
       cli::PlanOptions plan = cli::one_link_angles(line.plan);  // the actuator's limit is also min-time's tau_max
       if (plan.profile == "min-time") plan.torque_limit = line.simulate.torque_limit;
       cli::run_simulate(line.common, plan, line.simulate);
     }},
    {"figures", "the data and SVG plots of the paper's Figs. 1-10", "csv (the only format)",
     "Example: flexarm figures --out figures/",
     [](CLI::App& app, CommandLine& line) {
       app.add_option("--out", line.folder, "folder for fig01_*.csv/.svg .. fig10_*.csv/.svg (created if missing)")
           ->required()->type_name("DIR");
     },
     [](const CommandLine& line) { cli::run_figures(line.common, line.folder); }},
    {"excite", "a periodic multisine torque for identifying the arm, as CSV t,tau (zero-order hold)",
     "csv (the only format)",
     "The report (crest factor, rms, peak, the arm's excursion) goes to stderr (to stdout when -o is given).\n"
     "Example: flexarm excite --band 1,80 --duration 40 --rate 1000 --torque-limit 1 -o exc.csv --plot exc.svg",
     [](CLI::App& app, CommandLine& line) { cli::add_excite_options(app, line.excite); },
     [](const CommandLine& line) { cli::run_excite(line.common, line.excite); }},
    {"identify", "the modal model from a measured CSV t,tau,theta_c, as the parameter file --params reads",
     "yaml (default: the parameter file) or json",
     "The report (each value +- its standard uncertainty) goes to stderr (to stdout when -o is given).\n"
     "Example: flexarm identify --data run.csv --modes 3 --band 1,80 -o arm.yaml --plot fit.svg",
     [](CLI::App& app, CommandLine& line) { cli::add_identify_options(app, line.identify); },
     [](const CommandLine& line) { cli::run_identify(line.common, line.identify); }},
#ifdef FLEXARM_OPTIMIZATION_HAS_COMPARE  // compare_command.cpp is built with flexarm::optimization only
    {"compare", "flexarm's profiles against ZV/ZVD/EI input shaping: time or peak, RMS, residual vibration",
     "table (default) or json", "Example: flexarm compare --torque-limit 1 --curves residual.csv --plot residual.svg",
     [](CLI::App& app, CommandLine& line) { cli::add_compare_options(app, line.compare); },
     [](const CommandLine& line) { cli::run_compare(line.common, line.compare); }},
#endif
};

void collect(const ParameterFlags& flags, cli::CommonOptions& common) {
  for (const auto& [name, option] : flags.options) {
    if (option->count() == 0) continue;
    const auto list = flags.lists.find(name);
    common.overrides[name] = list != flags.lists.end() ? list->second : std::vector<double>{flags.scalars.at(name)};
  }
}

/// CLI11's message on one line, with a suggestion for an unknown argument.
std::string describe(const CLI::ParseError& error, const CLI::App& app) {
  std::string message = error.what();
  std::replace(message.begin(), message.end(), '\n', ' ');
  const auto colon = message.find(": ");
  if (message.rfind("The following argument", 0) != 0 || colon == std::string::npos) return message;
  std::istringstream words(message.substr(colon + 2));
  std::string unknown, word;
  while (words >> word)  // an unknown flag explains the words after it: name it first
    if (unknown.empty() || (word.rfind('-', 0) == 0 && unknown.rfind('-', 0) != 0)) unknown = word;
  // The innermost subcommand parsed, or the top level.
  const CLI::App* scope = &app;
  for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) scope = sub = sub->get_subcommands().front();
  std::vector<std::string> candidates;
  if (unknown.rfind('-', 0) == 0) {
    for (const CLI::Option* option : scope->get_options())
      for (const auto& name : option->get_lnames()) candidates.push_back("--" + name);
  } else {
    for (const CLI::App* sub : app.get_subcommands({})) candidates.push_back(sub->get_name());
  }
  std::string what = unknown.rfind('-', 0) == 0 ? "unknown option '" : "unknown subcommand or argument '";
  std::string out = what + unknown + "'";
  const std::string suggestion = cli::nearest(unknown.substr(0, unknown.find('=')), candidates);
  if (!suggestion.empty()) out += " (did you mean '" + suggestion + "'?)";
  return out;
}

}  // namespace

int cli::run_cli(int argc, char** argv, std::ostream& out, std::ostream& err) {
  // Answered before the options are built (most of the start-up): scripts probe the tool with it.
  if (argc == 2 && std::string_view(argv[1]) == "--version") {
    out << "flexarm " FLEXARM_VERSION "\n" << std::flush;
    return 0;
  }
  CLI::App app{"flexarm " FLEXARM_VERSION ": rest-to-rest torque profiles for a one-link flexible arm\n"
               "(De Luca & Di Giovanni 2001). SI units; angles in degrees on the command line, radians in the output.",
               "flexarm"};
  app.set_version_flag("--version", "flexarm " FLEXARM_VERSION);
  app.require_subcommand(1);
  app.footer(kExamples);

  std::vector<CommandLine> lines(std::size(kSubcommands));  // never resized: CLI11 holds pointers into it
  std::vector<CLI::App*> commands;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const Subcommand& subcommand = kSubcommands[k];
    CLI::App* command = app.add_subcommand(subcommand.name, subcommand.summary);
    add_common(*command, lines[k].common, lines[k].parameters, subcommand.format_help);
    subcommand.add_options(*command, lines[k]);
    command->footer(subcommand.footer);
    commands.push_back(command);
  }

  // An unknown subcommand: CLI11 would only say that one is required.
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  if (argc > 1 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    err << "flexarm: unknown subcommand '" << cli::one_line(argv[1]) << "' (did you mean '" << cli::nearest(argv[1], names)
              << "'?; subcommands: " << [&] { std::string list; for (const auto& name : names) list += (list.empty() ? "" : ", ") + name; return list; }() << ")\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error, out, err);  // --help, --version
    err << "flexarm: " << cli::one_line(describe(error, app)) << " (see flexarm --help)\n";
    return 2;
  }

  try {
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (!commands[k]->parsed()) continue;
      CommandLine& line = lines[k];
      collect(line.parameters, line.common);
      line.common.out = &out;
      line.common.err = &err;
      kSubcommands[k].run(line);
    }
  } catch (const cli::Error& error) {
    err << "flexarm: " << error.what() << '\n';
    return error.exit_status();
  } catch (const std::exception& error) {
    err << "flexarm: " << cli::one_line(error.what()) << '\n';
    return 1;
  }
  return 0;
}
