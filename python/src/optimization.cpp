// The optimal profiles of flexarm::optimization (linear programs solved by CLP): the minimum-peak plan of a given
// duration and the minimum-time plan under a torque limit, optionally rate-limited and frequency-robust.
#include <string>

#include "bindings.hpp"
#include "flexarm/optimization/linear_program.hpp"
#include "flexarm/optimization/minimum_peak.hpp"

namespace flexarm::python {
namespace {

using namespace flexarm::optimization;

ProfileFamily make_family(std::optional<int> intervals, std::optional<int> degree, int grid, int refinements,
                          double grading, const std::string& method, double finest) {
  ProfileFamily family;
  if (method != "grid" && method != "refined")
    throw InvalidInput("method", "method = '" + method + "' is invalid: allowed 'grid' or 'refined'");
  family.method = method == "grid" ? SmoothMethod::grid : SmoothMethod::refined;
  family.finest = finest;
  family.intervals = intervals;
  family.degree = degree;
  family.grid = grid;
  family.refinements = refinements;
  family.grading = grading;
  return family;
}

RobustnessBand make_band(const std::optional<DoubleArray>& tolerance, double band, int samples, int polygon,
                         std::optional<double> fraction) {
  RobustnessBand robustness;
  if (tolerance) robustness.tolerance = to_std_vector(*tolerance, "tolerance");
  robustness.band = band;
  robustness.samples = samples;
  robustness.polygon = polygon;
  robustness.fraction = fraction;
  return robustness;
}

/// The family argument: 'smooth' or 'steps', or a ProfileFamily (the smooth family with that spline and grid).
struct FamilyChoice {
  TorqueFamily torque_family = TorqueFamily::smooth;
  ProfileFamily spline;
};

FamilyChoice family_of(const py::object& family) {
  FamilyChoice choice;
  if (family.is_none()) return choice;
  if (py::isinstance<ProfileFamily>(family)) {
    choice.spline = family.cast<ProfileFamily>();
    return choice;
  }
  const std::string name = py::str(family);
  if (py::isinstance<py::str>(family) && (name == "smooth" || name == "steps")) {
    if (name == "steps") choice.torque_family = TorqueFamily::steps;
    return choice;
  }
  throw InvalidInput("family", "family = '" + name + "' is invalid: allowed 'smooth', 'steps' or a ProfileFamily");
}

/// The robustness constraints: a RobustnessBand, or band and tolerance as the tool's --band and --tolerance (the
/// tolerance a fraction of the unshaped bang-bang's envelope), or none.
std::optional<RobustnessBand> robustness_of(const std::optional<RobustnessBand>& robustness,
                                            std::optional<double> band, std::optional<double> tolerance) {
  if (band.has_value() != tolerance.has_value())
    throw InvalidInput(band ? "tolerance" : "band",
                       "band and tolerance make a robust plan (residual <= tolerance x the unshaped envelope for "
                       "every frequency error in +-band): give both or neither");
  if (!band) return robustness;
  if (robustness) throw InvalidInput("robustness", "give robustness or band and tolerance, not both");
  RobustnessBand resolved;
  resolved.band = *band;
  resolved.fraction = *tolerance;
  return resolved;
}

/// The options minimum_peak_plan() and minimum_time_plan() share, from their keyword arguments.
SearchOptions search_of(const py::object& family, std::optional<double> rate_limit,
                        const std::optional<RobustnessBand>& robustness, double control_rate,
                        std::optional<double> band, std::optional<double> tolerance,
                        std::optional<int> iteration_limit) {
  const FamilyChoice choice = family_of(family);
  SearchOptions search;
  search.torque_family = choice.torque_family;
  search.family = choice.spline;
  search.control_rate = control_rate;
  search.rate_limit = rate_limit;
  search.robustness = robustness_of(robustness, band, tolerance);
  search.iteration_limit = iteration_limit;
  return search;
}

py::dict residuals_of(const MinimumPeakResult& result) {
  py::dict residuals;
  for (const FrequencyResidual& residual : result.residuals) residuals[py::float_(residual.error)] = residual.percent;
  return residuals;
}

/// The Plan's own view on a result that carries one: duration, peak_torque, degree, pieces, torque(t), sample(t).
template <class Result, class Class>
void add_plan_view(Class& result_class, const Plan<double>& (*plan_of)(const Result&)) {
  result_class
      .def_property_readonly(
          "peak_torque", [plan_of](const Result& result) { return plan_of(result).peak_torque(); },
          "plan.peak_torque: max |tau_d| over [0, T] [N m].")
      .def_property_readonly(
          "degree", [plan_of](const Result& result) { return plan_of(result).degree(); }, "plan.degree.")
      .def_property_readonly(
          "pieces", [plan_of](const Result& result) { return plan_of(result).pieces(); }, "plan.pieces.")
      .def_property_readonly(
          "breakpoints", [plan_of](const Result& result) { return to_array(plan_of(result).breakpoints()); },
          "plan.breakpoints [s].")
      .def(
          "torque", [plan_of](const Result& result, const py::object& t) { return plan_torque(plan_of(result), t); },
          py::arg("t"), kTorqueDoc)
      .def(
          "sample", [plan_of](const Result& result, const py::object& t) { return plan_sample(plan_of(result), t); },
          py::arg("t"), kSampleDoc)
      .def(
          "control_reference",
          [plan_of](const Result& result, const py::object& t) { return plan_control_reference(plan_of(result), t); },
          py::arg("t"), kControlReferenceDoc);
}

const Plan<double>& peak_plan(const MinimumPeakResult& result) { return result.plan; }
const Plan<double>& time_plan(const MinimumTimeResult& result) { return result.best.plan; }

const char* const kResidualsDoc =
    "{frequency error: residual [%]} at -0.2, -0.1, -0.05, 0.05, 0.1, 0.2: the residual the plan leaves with every\n"
    "plant frequency off by that relative error, worst mode, in % of the unshaped rigid bang-bang's envelope\n"
    "on that plant, 4 tau_ref |phi_i'(0)| / (omega_i (1 + e))^2 (tau_ref: reference_torque), as `flexarm plan --profile`\n"
    "reports it.";

}  // namespace

void bind_optimization(py::module_& module) {
  static py::exception<InfeasibleLimits> infeasible(module, "InfeasibleLimits",
                                                    error_bases(module, PyExc_RuntimeError));
  auto& lp_error = py::register_exception<LpError>(module, "LpError", error_bases(module, PyExc_RuntimeError));
  set_error_kind(infeasible, Status::infeasible_limits);
  set_error_kind(lp_error, Status::lp_failure);
  infeasible.doc() = "No move of the kind asked for meets the limits (a RuntimeError); `smallest_feasible_duration` "
                     "is the smallest duration that does [s], or None when unknown.";
  lp_error.doc() = "CLP failed to solve a linear program (a RuntimeError).";
  infeasible.attr("smallest_feasible_duration") = py::none();
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const InfeasibleLimits& error) {
      py::object raised = py::handle(infeasible.ptr())(error.what());
      raised.attr("smallest_feasible_duration") = py::cast(error.smallest_feasible_duration());
      PyErr_SetObject(infeasible.ptr(), raised.ptr());
    }
  });

  py::class_<ProfileFamily>(module, "ProfileFamily", "The B-spline family of the optimal profiles, and the LP grid.")
      .def(py::init(&make_family), py::arg("intervals") = 64, py::arg("degree") = py::none(), py::arg("grid") = 12,
           py::arg("refinements") = 6, py::arg("grading") = 0.0, py::arg("method") = "grid",
           py::arg("finest") = 4e-3,
           "ProfileFamily(intervals=64, degree=None, grid=12, refinements=6, grading=0.0, method='grid', finest=4e-3)\n\n"
           "Knot intervals (None: 64, or 96 for method='refined'), spline degree (None: 2 n_e + 4), torque\n"
           "constraint points per interval, rounds of refinement at the peaks the grid missed, and knot grading a\n"
           "in [0, 1): the grid LP. method='refined':\n"
           "the LP with knots crowded at the steps optimum's switches (intervals: the uniform ones beside them,\n"
           "finest: the shortest knot interval, of T; degree None: 2 n_e + 8) and Bernstein bounds, what\n"
           "family='smooth' takes (with 96 intervals).")
      .def_readonly("intervals", &ProfileFamily::intervals, "Knot intervals.")
      .def_readonly("degree", &ProfileFamily::degree, "Spline degree (None: 2 n_e + 4).")
      .def_readonly("grid", &ProfileFamily::grid, "Torque constraint points per interval.")
      .def_readonly("refinements", &ProfileFamily::refinements, "Rounds of refinement.")
      .def_readonly("grading", &ProfileFamily::grading, "Knot grading a in [0, 1).");

  py::class_<RobustnessBand>(module, "RobustnessBand",
                             "Frequency-robustness constraints: the residual amplitude of each mode i after T at most "
                             "tolerance[i] (omega_i / omega)^2 (the same fraction of that plant's own unshaped envelope) for plant "
                             "frequencies omega over omega_i (1 +- band).")
      .def(py::init(&make_band), py::arg("tolerance") = py::none(), py::arg("band") = 0.15, py::arg("samples") = 9,
           py::arg("polygon") = 12, py::arg("fraction") = py::none(),
           "RobustnessBand(tolerance=None, band=0.15, samples=9, polygon=12, fraction=None)\n\n"
           "tolerance: one per mode at its nominal frequency, in the units of delta_i (see\n"
           "unshaped_bang_bang_tolerance()); without it,\n"
           "fraction V in (0, 1) sets it to V x the unshaped rigid bang-bang's envelope (band then in (0, 0.5]).")
      .def_property_readonly(
          "tolerance", [](const RobustnessBand& band) { return to_array(band.tolerance); }, "Per mode, in delta_i.")
      .def_readonly("band", &RobustnessBand::band, "The relative half-width of each band.")
      .def_readonly("samples", &RobustnessBand::samples, "Frequencies sampled per band.")
      .def_readonly("polygon", &RobustnessBand::polygon, "Sides of the bounding polygon.")
      .def_readonly("fraction", &RobustnessBand::fraction,
                    "Without tolerance: V x the unshaped bang-bang's envelope (None: not used).");

  module.def(
      "unshaped_bang_bang_tolerance",
      [](const ModalModel<double>& model, double torque_limit, double fraction) {
        return to_array(unshaped_bang_bang_tolerance(model, torque_limit, fraction));
      },
      py::arg("model"), py::arg("torque_limit"), py::arg("fraction") = 0.05,
      "fraction x 4 tau_max |phi_i'(0)| / omega_i^2 per mode: `fraction` of the envelope of the residual that the\n"
      "unshaped rigid bang-bang under tau_max leaves in mode i.");
  module.def(
      "reported_frequency_errors", [] { return to_array(reported_frequency_errors()); },
      "The relative frequency errors of every optimal result's residuals: -0.2, -0.1, -0.05, 0.05, 0.1, 0.2.");

  py::class_<MinimumPeakResult> peak_result(module, "MinimumPeakResult",
                                            "An optimal profile of given duration: its Plan, and what the search "
                                            "found. torque(), sample() and the Plan's properties act on `plan`.");
  peak_result.def_readonly("plan", &MinimumPeakResult::plan, "The optimal profile's Plan.")
      .def_property_readonly(
          "duration", [](const MinimumPeakResult& result) { return result.plan.duration(); }, "T [s].")
      .def_readonly("peak", &MinimumPeakResult::peak, "plan.peak_torque [N m].")
      .def_readonly("lp_bound", &MinimumPeakResult::lp_bound, "The LP's peak on its refined grid [N m]: <= peak.")
      .def_readonly("rigid_floor", &MinimumPeakResult::rigid_floor, "4 J |theta_f - theta_i| / T^2 [N m].")
      .def_readonly("lp_solves", &MinimumPeakResult::lp_solves, "LPs solved.")
      .def_readonly("grid_points", &MinimumPeakResult::grid_points,
                    "Torque constraint points in the last LP (steps family: the steps).")
      .def_readonly("reference_torque", &MinimumPeakResult::reference_torque,
                    "tau_ref of the residual percentages [N m].")
      .def_property_readonly("residuals", &residuals_of, kResidualsDoc);
  add_plan_view<MinimumPeakResult>(peak_result, &peak_plan);

  py::class_<MinimumTimeResult> time_result(module, "MinimumTimeResult",
                                            "The shortest move under the limits: its Plan, and what the search "
                                            "found. torque(), sample() and the Plan's properties act on `plan`.");
  time_result.def_readonly("best", &MinimumTimeResult::best, "The minimum-peak result at the shortest T found.")
      .def_property_readonly(
          "plan", [](const MinimumTimeResult& result) { return result.best.plan; }, "best.plan.")
      .def_readonly("duration", &MinimumTimeResult::duration, "That T [s].")
      .def_readonly("shortest_infeasible", &MinimumTimeResult::shortest_infeasible,
                    "The bracket's lower end [s]: duration is within relative_tolerance of it.")
      .def_readonly("rigid_time", &MinimumTimeResult::rigid_time, "2 sqrt(J |theta_f - theta_i| / tau_max) [s].")
      .def_readonly("lp_solves", &MinimumTimeResult::lp_solves, "LPs solved.")
      .def_property_readonly(
          "reference_torque", [](const MinimumTimeResult& result) { return result.best.reference_torque; },
          "tau_ref of the residual percentages (tau_max) [N m].")
      .def_property_readonly(
          "residuals", [](const MinimumTimeResult& result) { return residuals_of(result.best); }, kResidualsDoc);
  add_plan_view<MinimumTimeResult>(time_result, &time_plan);

  module.def(
      "minimum_peak_plan",
      [](const ModalModel<double>& model, double final_angle, double duration, double initial_angle,
         const py::object& family, std::optional<double> rate_limit, std::optional<double> torque_limit,
         const std::optional<RobustnessBand>& robustness, double control_rate, std::optional<double> band,
         std::optional<double> tolerance, std::optional<int> iteration_limit) {
        MinimumPeakOptions options;
        options.search = search_of(family, rate_limit, robustness, control_rate, band, tolerance, iteration_limit);
        options.torque_limit = torque_limit;
        py::gil_scoped_release release;
        return minimum_peak_plan(model, rest_to_rest(initial_angle, final_angle, duration), options);
      },
      py::arg("model"), py::arg("final_angle"), py::arg("duration"), py::arg("initial_angle") = 0.0,
      py::arg("family") = "smooth", py::arg("rate_limit") = py::none(), py::arg("torque_limit") = py::none(),
      py::arg("robustness") = py::none(), py::arg("control_rate") = 1000.0, py::arg("band") = py::none(),
      py::arg("tolerance") = py::none(), py::arg("iteration_limit") = py::none(),
      "minimum_peak_plan(model, final_angle, duration, initial_angle=0.0, family='smooth', rate_limit=None,\n"
      "                  torque_limit=None, robustness=None, control_rate=1000.0, band=None, tolerance=None,\n"
      "                  iteration_limit=None) -> MinimumPeakResult\n\n"
      "The rest-to-rest plan of duration T [s] with the lowest peak torque (a linear program), as\n"
      "`flexarm plan --profile min-peak`. family: 'smooth' (a B-spline design output, torque and torque rate\n"
      "continuous; a ProfileFamily sets its spline and grid) or 'steps' (the torque held over each period of\n"
      "control_rate [Hz], the exact optimum for such a controller; T a whole number of periods). Optionally\n"
      "|tau_d'| <= rate_limit [N m/s], and robustness: a RobustnessBand, or band B and tolerance V as the tool's\n"
      "--band and --tolerance (residual <= V x the unshaped envelope for every frequency error in +-B).\n"
      "iteration_limit (steps family, the tool's --iteration-limit): the most simplex iterations its LPs may take.\n"
      "Raises InvalidInput for a bad move, family, rate or limit; InfeasibleLimits when the limits cannot be met\n"
      "(or the optimum exceeds torque_limit); LpError (naming CLP's status, e.g. iteration_limit spent).");

  module.def(
      "minimum_time_plan",
      [](const ModalModel<double>& model, double final_angle, double torque_limit, double initial_angle,
         std::optional<double> rate_limit, const std::optional<RobustnessBand>& robustness, const py::object& family,
         double relative_tolerance, double longest, double control_rate, std::optional<double> band,
         std::optional<double> tolerance, std::optional<int> iteration_limit) {
        MinimumTimeOptions options;
        options.torque_limit = torque_limit;
        options.search = search_of(family, rate_limit, robustness, control_rate, band, tolerance, iteration_limit);
        options.relative_tolerance = relative_tolerance;
        options.longest = longest;
        py::gil_scoped_release release;
        return minimum_time_plan(model, Travel<double>{initial_angle, final_angle}, options);
      },
      py::arg("model"), py::arg("final_angle"), py::arg("torque_limit"), py::arg("initial_angle") = 0.0,
      py::arg("rate_limit") = py::none(), py::arg("robustness") = py::none(), py::arg("family") = "smooth",
      py::arg("relative_tolerance") = 1e-3, py::arg("longest") = 1e3, py::arg("control_rate") = 1000.0,
      py::arg("band") = py::none(), py::arg("tolerance") = py::none(), py::arg("iteration_limit") = py::none(),
      "minimum_time_plan(model, final_angle, torque_limit, initial_angle=0.0, rate_limit=None, robustness=None,\n"
      "                  family='smooth', relative_tolerance=1e-3, longest=1e3, control_rate=1000.0, band=None,\n"
      "                  tolerance=None, iteration_limit=None) -> MinimumTimeResult\n\n"
      "The shortest rest-to-rest move with |tau_d| <= torque_limit [N m], as `flexarm plan --profile min-time`:\n"
      "in the smooth family to relative_tolerance on T, in the steps family exactly (the fewest periods of\n"
      "control_rate [Hz]). family, rate_limit, robustness, band, tolerance and iteration_limit as in\n"
      "minimum_peak_plan().\n"
      "Raises InvalidInput for torque_limit <= 0, equal angles or other bad input; InfeasibleLimits when no T up\n"
      "to `longest` meets the limits; LpError.");

  module.def(
      "minimum_peak_piecewise_constant",
      [](const ModalModel<double>& model, double final_angle, double duration, int steps, double initial_angle) {
        py::gil_scoped_release release;
        return minimum_peak_piecewise_constant(model, rest_to_rest(initial_angle, final_angle, duration), steps)
            .torque;
      },
      py::arg("model"), py::arg("final_angle"), py::arg("duration"), py::arg("steps"), py::arg("initial_angle") = 0.0,
      "minimum_peak_piecewise_constant(model, final_angle, duration, steps, initial_angle=0.0)\n"
      "    -> PiecewiseConstantTorque\n\n"
      "The lowest-peak torque constant on `steps` equal steps of [0, T] that brings the rigid body and every\n"
      "modelled mode (exact zero-order hold, with damping) from rest to rest: a lower bound for every smooth\n"
      "family as steps grows. Raises InvalidInput for a bad move or steps < 2 n_e + 2; LpError.");
  bind_compare(module);
}

}  // namespace flexarm::python
