// The optimal profiles of flexarm::optimization (linear programs solved by CLP): the minimum-peak plan of a given
// duration and the minimum-time plan under a torque limit, optionally rate-limited and frequency-robust.
#include <string>

#include "bindings.hpp"
#include "flexarm/optimization/linear_program.hpp"
#include "flexarm/optimization/minimum_peak.hpp"

namespace flexarm::python {
namespace {

using namespace flexarm::optimization;

ProfileFamily make_family(int intervals, int degree, int grid, int refinements, double grading) {
  ProfileFamily family;
  family.intervals = intervals;
  family.degree = degree;
  family.grid = grid;
  family.refinements = refinements;
  family.grading = grading;
  return family;
}

RobustnessBand make_band(const DoubleArray& tolerance, double band, int samples, int polygon) {
  RobustnessBand robustness;
  robustness.tolerance = to_std_vector(tolerance, "tolerance");
  robustness.band = band;
  robustness.samples = samples;
  robustness.polygon = polygon;
  return robustness;
}

}  // namespace

void bind_optimization(py::module_& module) {
  static py::exception<InfeasibleLimits> infeasible(module, "InfeasibleLimits", PyExc_RuntimeError);
  auto& lp_error = py::register_exception<LpError>(module, "LpError", PyExc_RuntimeError);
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
      .def(py::init(&make_family), py::arg("intervals") = 64, py::arg("degree") = 0, py::arg("grid") = 12,
           py::arg("refinements") = 6, py::arg("grading") = 0.0,
           "ProfileFamily(intervals=64, degree=0, grid=12, refinements=6, grading=0.0)\n\n"
           "Knot intervals, spline degree (0: 2 n_e + 4), torque constraint points per interval, rounds of\n"
           "refinement at the peaks the grid missed, and knot grading a in [0, 1).")
      .def_readonly("intervals", &ProfileFamily::intervals, "Knot intervals.")
      .def_readonly("degree", &ProfileFamily::degree, "Spline degree (0: 2 n_e + 4).")
      .def_readonly("grid", &ProfileFamily::grid, "Torque constraint points per interval.")
      .def_readonly("refinements", &ProfileFamily::refinements, "Rounds of refinement.")
      .def_readonly("grading", &ProfileFamily::grading, "Knot grading a in [0, 1).");

  py::class_<RobustnessBand>(module, "RobustnessBand",
                             "Frequency-robustness constraints: the residual amplitude of each mode i after T at most "
                             "tolerance[i] for plant frequencies over omega_i (1 +- band).")
      .def(py::init(&make_band), py::arg("tolerance"), py::arg("band") = 0.15, py::arg("samples") = 9,
           py::arg("polygon") = 12,
           "RobustnessBand(tolerance, band=0.15, samples=9, polygon=12)\n\n"
           "tolerance: one per mode, in the units of delta_i (see unshaped_bang_bang_tolerance()).")
      .def_property_readonly(
          "tolerance", [](const RobustnessBand& band) { return to_array(band.tolerance); }, "Per mode, in delta_i.")
      .def_readonly("band", &RobustnessBand::band, "The relative half-width of each band.")
      .def_readonly("samples", &RobustnessBand::samples, "Frequencies sampled per band.")
      .def_readonly("polygon", &RobustnessBand::polygon, "Sides of the bounding polygon.");

  module.def(
      "unshaped_bang_bang_tolerance",
      [](const ModalModel<double>& model, double torque_limit, double fraction) {
        return to_array(unshaped_bang_bang_tolerance(model, torque_limit, fraction));
      },
      py::arg("model"), py::arg("torque_limit"), py::arg("fraction") = 0.05,
      "fraction x 4 tau_max |phi_i'(0)| / omega_i^2 per mode: `fraction` of the envelope of the residual that the\n"
      "unshaped rigid bang-bang under tau_max leaves in mode i.");

  py::class_<MinimumPeakResult>(module, "MinimumPeakResult", "An optimal profile of given duration, as a Plan.")
      .def_readonly("plan", &MinimumPeakResult::plan, "The optimal profile's Plan (its peak_torque is the true peak).")
      .def_readonly("peak", &MinimumPeakResult::peak, "plan.peak_torque [N m].")
      .def_readonly("lp_bound", &MinimumPeakResult::lp_bound, "The LP's peak on its refined grid [N m]: <= peak.")
      .def_readonly("rigid_floor", &MinimumPeakResult::rigid_floor, "4 J |theta_f - theta_i| / T^2 [N m].")
      .def_readonly("lp_solves", &MinimumPeakResult::lp_solves, "LPs solved.")
      .def_readonly("grid_points", &MinimumPeakResult::grid_points, "Torque constraint points in the last LP.");

  py::class_<MinimumTimeResult>(module, "MinimumTimeResult", "The shortest move under the limits, as a Plan.")
      .def_readonly("best", &MinimumTimeResult::best, "The minimum-peak result at the shortest feasible T found.")
      .def_property_readonly(
          "plan", [](const MinimumTimeResult& result) { return result.best.plan; }, "best.plan.")
      .def_readonly("duration", &MinimumTimeResult::duration, "That T [s].")
      .def_readonly("shortest_infeasible", &MinimumTimeResult::shortest_infeasible,
                    "The bracket's lower end [s]: duration is within relative_tolerance of it.")
      .def_readonly("rigid_time", &MinimumTimeResult::rigid_time, "2 sqrt(J |theta_f - theta_i| / tau_max) [s].")
      .def_readonly("lp_solves", &MinimumTimeResult::lp_solves, "LPs solved.");

  module.def(
      "minimum_peak_plan",
      [](const ModalModel<double>& model, double final_angle, double duration, double initial_angle,
         const std::optional<ProfileFamily>& family, std::optional<double> rate_limit,
         std::optional<double> torque_limit, const std::optional<RobustnessBand>& robustness) {
        MinimumPeakOptions options;
        options.family = family.value_or(ProfileFamily{});
        options.rate_limit = rate_limit;
        options.torque_limit = torque_limit;
        options.robustness = robustness;
        py::gil_scoped_release release;
        return minimum_peak_plan(model, rest_to_rest(initial_angle, final_angle, duration), options);
      },
      py::arg("model"), py::arg("final_angle"), py::arg("duration"), py::arg("initial_angle") = 0.0,
      py::arg("family") = py::none(), py::arg("rate_limit") = py::none(), py::arg("torque_limit") = py::none(),
      py::arg("robustness") = py::none(),
      "minimum_peak_plan(model, final_angle, duration, initial_angle=0.0, family=None, rate_limit=None,\n"
      "                  torque_limit=None, robustness=None) -> MinimumPeakResult\n\n"
      "The rest-to-rest plan of duration T [s] with the lowest peak torque in the spline family (an LP), with\n"
      "optionally |tau_d'| <= rate_limit [N m/s] and a RobustnessBand. Raises InvalidInput for a bad move, family or\n"
      "limit; InfeasibleLimits when the limits cannot be met (or the optimum exceeds torque_limit); LpError.");

  module.def(
      "minimum_time_plan",
      [](const ModalModel<double>& model, double final_angle, double torque_limit, double initial_angle,
         std::optional<double> rate_limit, const std::optional<RobustnessBand>& robustness,
         const std::optional<ProfileFamily>& family, double relative_tolerance, double longest) {
        MinimumTimeOptions options;
        options.torque_limit = torque_limit;
        options.rate_limit = rate_limit;
        options.robustness = robustness;
        options.family = family.value_or(ProfileFamily{});
        options.relative_tolerance = relative_tolerance;
        options.longest = longest;
        py::gil_scoped_release release;
        return minimum_time_plan(model, RestToRestAngles{initial_angle, final_angle}, options);
      },
      py::arg("model"), py::arg("final_angle"), py::arg("torque_limit"), py::arg("initial_angle") = 0.0,
      py::arg("rate_limit") = py::none(), py::arg("robustness") = py::none(), py::arg("family") = py::none(),
      py::arg("relative_tolerance") = 1e-3, py::arg("longest") = 1e3,
      "minimum_time_plan(model, final_angle, torque_limit, initial_angle=0.0, rate_limit=None, robustness=None,\n"
      "                  family=None, relative_tolerance=1e-3, longest=1e3) -> MinimumTimeResult\n\n"
      "The shortest rest-to-rest move with |tau_d| <= torque_limit [N m] in the spline family, to\n"
      "relative_tolerance on T. Raises InvalidInput for torque_limit <= 0, equal angles or other bad input;\n"
      "InfeasibleLimits when no T up to `longest` meets the limits; LpError.");
}

}  // namespace flexarm::python
