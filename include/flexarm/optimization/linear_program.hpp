/// @file
/// A small dense linear program and its solution by COIN-OR CLP (EPL-licensed; Debian's coinor-libclp-dev):
///   minimise c^T x  subject to  row_lower <= A x <= row_upper,  lower <= x <= upper.
/// Every optimisation in flexarm::optimization is one of these (or a sequence of them).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <stdexcept>
#include <string>

#include "flexarm/error.hpp"

namespace flexarm::optimization {

/// +infinity for an unbounded side.
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct LinearProgram {
  Eigen::VectorXd objective;                 ///< c, one per column
  Eigen::VectorXd lower, upper;              ///< column bounds (+-kUnbounded allowed)
  Eigen::MatrixXd rows;                      ///< A (dense; zeros are dropped before CLP sees it)
  Eigen::VectorXd row_lower, row_upper;      ///< row bounds (+-kUnbounded allowed)
};

enum class LpStatus { optimal, infeasible, unbounded, failed };

struct LpSolution {
  LpStatus status = LpStatus::failed;
  Eigen::VectorXd x;      ///< the primal solution (when optimal)
  double objective = 0;   ///< c^T x
  int iterations = 0;     ///< simplex iterations
  std::string message;    ///< CLP's status in words
};

/// An LP that CLP could not solve (numerical trouble, iteration limit), or that is unbounded.
class LpError : public StandardError<std::runtime_error> {
 public:
  explicit LpError(const std::string& message) : StandardError(Status::lp_failure, message) {}
};

/// Solves with CLP's dual simplex (no output). Never throws for an infeasible or failed LP: see status.
/// @throws flexarm::InvalidInput (a std::invalid_argument) naming the first vector whose size disagrees.
LpSolution solve(const LinearProgram& program);

}  // namespace flexarm::optimization
