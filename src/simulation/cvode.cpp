// The CVODE wrapper: RAII over the SUNDIALS 6.4 objects, C trampolines, error capture.
#include "flexarm/simulation/cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <type_traits>

#include "flexarm/error.hpp"

namespace flexarm::simulation {
namespace {

std::string flag_name(int flag) {
  // CVodeGetReturnFlagName returns a malloc'ed string.
  char* name = CVodeGetReturnFlagName(flag);
  std::string result = name ? name : "unknown flag";
  std::free(name);
  return result;
}

struct ContextDeleter {
  void operator()(SUNContext context) const noexcept { SUNContext_Free(&context); }
};
struct VectorDeleter {
  void operator()(N_Vector vector) const noexcept { N_VDestroy(vector); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix matrix) const noexcept { SUNMatDestroy(matrix); }
};
struct SolverDeleter {
  void operator()(SUNLinearSolver solver) const noexcept { SUNLinSolFree(solver); }
};
struct MemoryDeleter {
  void operator()(void* memory) const noexcept { CVodeFree(&memory); }
};

}  // namespace

// Declared in this order so that they are destroyed in the reverse one: CVODE memory first, context last.
struct Cvode::Handles {
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> context;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> state;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> matrix;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter> solver;
  std::unique_ptr<void, MemoryDeleter> memory;
};

// The C entry points CVODE calls. They never let a C++ exception escape into C frames.
struct CvodeCallbacks {
  static int rhs(sunrealtype t, N_Vector x, N_Vector xdot, void* user_data) noexcept {
    auto& self = *static_cast<Cvode*>(user_data);
    try {
      const Eigen::Map<const Eigen::VectorXd> in(N_VGetArrayPointer(x), self.size_);
      Eigen::Map<Eigen::VectorXd> out(N_VGetArrayPointer(xdot), self.size_);
      self.rhs_(t, in, out);
      return 0;
    } catch (...) {
      if (!self.pending_) self.pending_ = std::current_exception();
      return -1;  // unrecoverable: CVODE stops with CV_RHSFUNC_FAIL and we rethrow
    }
  }

  static int jacobian(sunrealtype t, N_Vector x, N_Vector /*fx*/, SUNMatrix jac, void* user_data, N_Vector,
                      N_Vector, N_Vector) noexcept {
    auto& self = *static_cast<Cvode*>(user_data);
    try {
      const Eigen::Map<const Eigen::VectorXd> in(N_VGetArrayPointer(x), self.size_);
      // SUNDIALS' dense matrix stores its columns contiguously: column-major, as Eigen's default.
      Eigen::Map<Eigen::MatrixXd> out(SUNDenseMatrix_Data(jac), self.size_, self.size_);
      self.jacobian_(t, in, out);
      return 0;
    } catch (...) {
      if (!self.pending_) self.pending_ = std::current_exception();
      return -1;
    }
  }

  static int root(sunrealtype t, N_Vector x, sunrealtype* g, void* user_data) noexcept {
    auto& self = *static_cast<Cvode*>(user_data);
    try {
      const Eigen::Map<const Eigen::VectorXd> in(N_VGetArrayPointer(x), self.size_);
      g[0] = self.root_(t, in);
      return 0;
    } catch (...) {
      if (!self.pending_) self.pending_ = std::current_exception();
      return -1;
    }
  }

  static void error_handler(int error_code, const char* module, const char* function, char* message,
                            void* user_data) noexcept {
    auto& self = *static_cast<Cvode*>(user_data);
    try {
      std::string text = std::string(module ? module : "CVODE") + "::" + (function ? function : "?") + ": " +
                         (message ? message : "");
      if (error_code == CV_WARNING)
        self.warnings_.push_back(std::move(text));
      else
        self.last_error_ = std::move(text);
    } catch (...) {
      // Out of memory while recording a message: nothing sensible to do, and nothing may escape.
    }
  }
};

Cvode::Cvode(int size, Rhs rhs, Jacobian jacobian, const Settings& settings)
    : size_(size), rhs_(std::move(rhs)), jacobian_(std::move(jacobian)), settings_(settings),
      handles_(std::make_unique<Handles>()) {
  detail::require(size >= 1, "size", size, "at least 1");
  detail::require(std::isfinite(settings.relative_tolerance) && settings.relative_tolerance > 0,
                  "relative_tolerance", settings.relative_tolerance, "a finite value > 0");
  detail::require(std::isfinite(settings.absolute_tolerance) && settings.absolute_tolerance > 0,
                  "absolute_tolerance", settings.absolute_tolerance, "a finite value > 0");
  detail::require(settings.max_steps >= 1, "max_steps", settings.max_steps, "at least 1");
  if (settings.max_step_size)
    detail::require(std::isfinite(*settings.max_step_size) && *settings.max_step_size > 0, "max_step_size",
                    *settings.max_step_size, "a finite value > 0 [s]");
  if (!rhs_) throw InvalidInput("rhs", "rhs is empty: allowed a callable");
  if (!jacobian_) throw InvalidInput("jacobian", "jacobian is empty: allowed a callable");

  SUNContext context = nullptr;
  check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
  handles_->context.reset(context);

  handles_->state.reset(N_VNew_Serial(size, context));
  if (!handles_->state) throw SimulationError("N_VNew_Serial", 0, "N_VNew_Serial failed: out of memory");
  N_VConst(0.0, handles_->state.get());
  handles_->matrix.reset(SUNDenseMatrix(size, size, context));
  if (!handles_->matrix) throw SimulationError("SUNDenseMatrix", 0, "SUNDenseMatrix failed: out of memory");
  handles_->solver.reset(SUNLinSol_Dense(handles_->state.get(), handles_->matrix.get(), context));
  if (!handles_->solver) throw SimulationError("SUNLinSol_Dense", 0, "SUNLinSol_Dense failed");
  handles_->memory.reset(CVodeCreate(settings.method == Method::bdf ? CV_BDF : CV_ADAMS, context));
  if (!handles_->memory) throw SimulationError("CVodeCreate", 0, "CVodeCreate failed: out of memory");

  // The error handler first, so that nothing after this point prints to stderr.
  check(CVodeSetErrHandlerFn(handles_->memory.get(), &CvodeCallbacks::error_handler, this), "CVodeSetErrHandlerFn");
}

Cvode::~Cvode() = default;

void Cvode::check(int flag, const char* function) const {
  if (flag >= 0) return;
  std::ostringstream message;
  message.precision(17);
  message << function << " failed with " << flag_name(flag) << " (" << flag << ")";
  if (initialized_) message << " at t = " << time_;
  if (!last_error_.empty()) message << ": " << last_error_;
  throw SimulationError(function, flag, message.str());
}

void Cvode::initialize(double t0, const ConstVectorRef& x0) {
  if (x0.size() != size_) detail::throw_size("initial state", x0.size(), std::to_string(size_) + " (the system size)");
  detail::require(std::isfinite(t0), "initial time", t0, "a finite value");
  for (Eigen::Index i = 0; i < x0.size(); ++i)
    detail::require(std::isfinite(x0(i)), "initial state[" + std::to_string(i) + "]", x0(i), "a finite value");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(handles_->state.get()), size_) = x0;
  void* memory = handles_->memory.get();
  if (!initialized_) {
    check(CVodeInit(memory, &CvodeCallbacks::rhs, t0, handles_->state.get()), "CVodeInit");
    check(CVodeSetUserData(memory, this), "CVodeSetUserData");
    check(CVodeSStolerances(memory, settings_.relative_tolerance, settings_.absolute_tolerance), "CVodeSStolerances");
    check(CVodeSetLinearSolver(memory, handles_->solver.get(), handles_->matrix.get()), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(memory, &CvodeCallbacks::jacobian), "CVodeSetJacFn");
    if (settings_.max_step_size) check(CVodeSetMaxStep(memory, *settings_.max_step_size), "CVodeSetMaxStep");
    if (root_) {
      check(CVodeRootInit(memory, 1, &CvodeCallbacks::root), "CVodeRootInit");
      check(CVodeSetRootDirection(memory, &root_direction_), "CVodeSetRootDirection");
      // A root function that stays zero for a while (a joint at rest) is expected, not worth a warning.
      check(CVodeSetNoInactiveRootWarn(memory), "CVodeSetNoInactiveRootWarn");
    }
    initialized_ = true;
  } else {
    accumulate_stats();  // CVodeReInit zeroes CVODE's counters
    check(CVodeReInit(memory, t0, handles_->state.get()), "CVodeReInit");
  }
  time_ = t0;
}

void Cvode::set_root(Root g, int direction) {
  if (initialized_) throw SimulationError("CVodeRootInit", CV_ILL_INPUT, "Cvode::set_root called after initialize");
  root_ = std::move(g);
  root_direction_ = direction;
}

void Cvode::set_stop_time(double t_stop) {
  check(CVodeSetStopTime(handles_->memory.get(), t_stop), "CVodeSetStopTime");
}

bool Cvode::advance(double t_out) {
  if (!initialized_) throw SimulationError("CVode", CV_NO_MALLOC, "Cvode::advance called before initialize");
  void* memory = handles_->memory.get();
  // max_steps bounds the whole simulation, whereas CVODE's mxstep counts per CVode call: pass what is left.
  const long remaining = settings_.max_steps - stats().steps;
  if (remaining <= 0) {
    sunrealtype reached = 0;
    check(CVodeGetCurrentTime(memory, &reached), "CVodeGetCurrentTime");
    if (t_out > reached) {
      std::ostringstream message;
      message.precision(17);
      message << "CVode failed with CV_TOO_MUCH_WORK (" << CV_TOO_MUCH_WORK << ") at t = " << time_
              << ": the step budget max_steps = " << settings_.max_steps << " is used up before t = " << t_out;
      throw SimulationError("CVode", CV_TOO_MUCH_WORK, message.str());
    }
  } else {
    check(CVodeSetMaxNumSteps(memory, remaining), "CVodeSetMaxNumSteps");
  }
  last_error_.clear();
  root_found_ = false;
  sunrealtype reached = time_;
  const int flag = CVode(memory, t_out, handles_->state.get(), &reached, CV_NORMAL);
  if (flag < 0) {
    if (pending_) {
      std::exception_ptr error = pending_;
      pending_ = nullptr;
      std::rethrow_exception(error);
    }
    std::ostringstream context;
    context.precision(17);
    context << "CVode (integrating from t = " << time_ << " to " << t_out << ", max_steps = " << settings_.max_steps
            << ")";
    const std::string function = context.str();
    std::ostringstream message;
    message.precision(17);
    message << function << " failed with " << flag_name(flag) << " (" << flag << ")";
    if (!last_error_.empty()) message << ": " << last_error_;
    throw SimulationError("CVode", flag, message.str());
  }
  time_ = reached;
  root_found_ = flag == CV_ROOT_RETURN;
  return flag == CV_TSTOP_RETURN;
}

Eigen::Map<const Eigen::VectorXd> Cvode::state() const {
  return Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(handles_->state.get()), size_);
}

IntegratorStats Cvode::stats() const {
  IntegratorStats total = previous_;
  if (!initialized_) return total;
  void* memory = handles_->memory.get();
  long value = 0;
  if (CVodeGetNumSteps(memory, &value) == CV_SUCCESS) total.steps += value;
  if (CVodeGetNumRhsEvals(memory, &value) == CV_SUCCESS) total.rhs_evaluations += value;
  if (CVodeGetNumJacEvals(memory, &value) == CV_SUCCESS) total.jacobian_evaluations += value;
  if (CVodeGetNumLinSolvSetups(memory, &value) == CV_SUCCESS) total.linear_solver_setups += value;
  if (CVodeGetNumErrTestFails(memory, &value) == CV_SUCCESS) total.error_test_failures += value;
  if (CVodeGetNumNonlinSolvConvFails(memory, &value) == CV_SUCCESS) total.nonlinear_convergence_failures += value;
  sunrealtype last = 0;
  if (CVodeGetLastStep(memory, &last) == CV_SUCCESS && last != 0) total.last_step = last;
  return total;
}

void Cvode::accumulate_stats() {
  const double last = previous_.last_step;
  previous_ = stats();
  if (previous_.last_step == 0) previous_.last_step = last;
}

}  // namespace flexarm::simulation
