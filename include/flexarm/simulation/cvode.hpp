/// @file
/// A small C++ wrapper over SUNDIALS 6.4 CVODE for a dense system x' = f(t, x) with a known Jacobian.
/// It owns every SUNDIALS object by RAII (SUNContext, N_Vector, SUNMatrix, SUNLinearSolver, CVODE memory),
/// passes the right-hand side as a C++ callable through user_data, maps N_Vector data with Eigen::Map,
/// captures CVODE's error messages (nothing is printed to stderr) and turns every negative return flag
/// into a SimulationError that names the call. C++ exceptions thrown by the callables are caught inside
/// the C trampolines (they must never cross C frames) and rethrown, unchanged, after CVODE returns.
#pragma once

#include <Eigen/Core>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/simulation/error.hpp"

namespace flexarm::simulation {

/// The linear multistep family CVODE uses (both with Newton iteration on the dense linear solver).
enum class Method { bdf, adams };

/// CVODE's counters, summed over re-initialisations.
struct IntegratorStats {
  long steps = 0;                    ///< internal time steps
  long rhs_evaluations = 0;          ///< right-hand-side calls (not counting those for the Jacobian)
  long jacobian_evaluations = 0;     ///< Jacobian calls
  long linear_solver_setups = 0;     ///< LU factorisations
  long error_test_failures = 0;      ///< rejected steps (local error too large)
  long nonlinear_convergence_failures = 0;
  double last_step = 0;              ///< the last step size taken [s]
};

/// x' = f(t, x) integrated by CVODE with the dense direct linear solver and the user's Jacobian.
class Cvode {
 public:
  using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
  /// Writes f(t, x) into xdot.
  using Rhs = std::function<void(double t, const ConstVectorRef& x, Eigen::Ref<Eigen::VectorXd> xdot)>;
  /// Writes df/dx (size x size, column-major as SUNDIALS' dense matrix) into jacobian.
  using Jacobian = std::function<void(double t, const ConstVectorRef& x, Eigen::Ref<Eigen::MatrixXd> jacobian)>;
  /// g(t, x), a continuous function whose zero crossings CVODE locates (an event: a friction mode's end).
  using Root = std::function<double(double t, const ConstVectorRef& x)>;

  struct Settings {
    double relative_tolerance = 1e-10;
    double absolute_tolerance = 1e-12;
    Method method = Method::bdf;
    long max_steps = 1'000'000;  ///< for the object's whole life, over every advance() and re-initialisation
    std::optional<double> max_step_size;  ///< the largest step [s]; none: no limit (CVODE's default)
  };

  /// @throws flexarm::InvalidInput when size < 1, a tolerance is not finite and > 0, max_steps < 1,
  ///         or max_step_size is given and not finite and > 0.
  /// @throws SimulationError when a SUNDIALS object cannot be created or configured.
  Cvode(int size, Rhs rhs, Jacobian jacobian, const Settings& settings);
  ~Cvode();
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  /// Starts (or restarts, through CVodeReInit: history discarded, counters kept) at (t0, x0).
  /// SUNDIALS 6.4 has no CVodeClearStopTime: after a restart, set a stop time ahead of t0 (or none at all).
  void initialize(double t0, const ConstVectorRef& x0);
  /// Makes CVODE locate the zero crossings of g (set before initialize()): those where g increases (direction
  /// +1), decreases (-1) or both (0). advance() then stops at one and root_found() says so. Kept over restarts.
  void set_root(Root g, int direction = 0);
  /// True when the last advance() stopped at a zero of the root function (time() is there).
  bool root_found() const noexcept { return root_found_; }

  /// CVODE will not step past t_stop (a discontinuity of f, or the end of the run); must lie ahead of time().
  void set_stop_time(double t_stop);
  /// Integrates to t_out (CV_NORMAL: CVODE steps past it and interpolates, unless a stop time intervenes).
  /// @return true when it stopped at the stop time instead, false when it reached t_out.
  /// @throws SimulationError for a CVODE failure (e.g. CV_TOO_MUCH_WORK when max_steps run out), or the
  ///         exception the right-hand side or the Jacobian threw.
  bool advance(double t_out);

  /// The time of the current state (the last t_out or stop time reached).
  double time() const noexcept { return time_; }
  /// The state at time().
  Eigen::Map<const Eigen::VectorXd> state() const;
  IntegratorStats stats() const;
  /// Warnings CVODE reported (e.g. "t + h = t on the next step"), in order; they are never printed.
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }

 private:
  struct Handles;
  friend struct CvodeCallbacks;

  void check(int flag, const char* function) const;
  void accumulate_stats();

  int size_;
  Rhs rhs_;
  Jacobian jacobian_;
  Root root_;
  int root_direction_ = 0;
  Settings settings_;
  std::unique_ptr<Handles> handles_;
  double time_ = 0;
  bool initialized_ = false;
  bool root_found_ = false;
  IntegratorStats previous_;      // counters of the segments before the last CVodeReInit
  std::exception_ptr pending_;    // an exception caught in a trampoline, rethrown after CVODE returns
  std::string last_error_;        // CVODE's last error message (captured by the error handler)
  std::vector<std::string> warnings_;
};

}  // namespace flexarm::simulation
