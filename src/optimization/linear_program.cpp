#include "flexarm/optimization/linear_program.hpp"

#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "flexarm/error.hpp"

#include "sparse_lp.hpp"

namespace flexarm::optimization {

using internal::clp_bound;

namespace {

/// @throws InvalidInput "program.<field> has 2 values: allowed 3 (one per <per>)" when size != expected.
void require_size(Eigen::Index size, Eigen::Index expected, const char* field, const char* per) {
  if (size != expected)
    detail::throw_size(std::string("program.") + field, size, std::to_string(expected) + " (one per " + per + ")");
}

}  // namespace

LpSolution solve(const LinearProgram& program) {
  const Eigen::Index columns = program.objective.size(), row_count = program.rows.rows();
  require_size(program.lower.size(), columns, "lower", "column of the objective");
  require_size(program.upper.size(), columns, "upper", "column of the objective");
  if (program.rows.cols() != columns)
    detail::throw_invalid("program.rows.cols()", program.rows.cols(),
                          std::to_string(columns) + " (one per column of the objective)");
  require_size(program.row_lower.size(), row_count, "row_lower", "row of rows");
  require_size(program.row_upper.size(), row_count, "row_upper", "row of rows");
  // Column-major sparse form.
  std::vector<CoinBigIndex> start(static_cast<std::size_t>(columns) + 1, 0);
  std::vector<int> index;
  std::vector<double> value;
  for (Eigen::Index j = 0; j < columns; ++j) {
    for (Eigen::Index i = 0; i < row_count; ++i) {
      const double a = program.rows(i, j);
      if (a != 0) {
        index.push_back(static_cast<int>(i));
        value.push_back(a);
      }
    }
    start[static_cast<std::size_t>(j) + 1] = static_cast<CoinBigIndex>(index.size());
  }
  std::vector<double> lower(columns), upper(columns), objective(columns), row_lower(row_count), row_upper(row_count);
  for (Eigen::Index j = 0; j < columns; ++j) {
    lower[j] = clp_bound(program.lower(j));
    upper[j] = clp_bound(program.upper(j));
    objective[j] = program.objective(j);
  }
  for (Eigen::Index i = 0; i < row_count; ++i) {
    row_lower[i] = clp_bound(program.row_lower(i));
    row_upper[i] = clp_bound(program.row_upper(i));
  }
  ClpSimplex simplex;
  simplex.setLogLevel(0);
  simplex.loadProblem(static_cast<int>(columns), static_cast<int>(row_count), start.data(), index.data(), value.data(),
                      lower.data(), upper.data(), objective.data(), row_lower.data(), row_upper.data());
  simplex.setPrimalTolerance(1e-10);
  simplex.setDualTolerance(1e-10);
  simplex.dual();
  // The dual simplex can end "primal infeasible" on a feasible, degenerate LP (the dense piecewise-constant LP at
  // some step counts); the primal simplex from where it stopped settles it either way.
  if (simplex.status() == 1) simplex.primal(1);
  LpSolution solution;
  solution.iterations = simplex.numberIterations();
  internal::set_status(simplex.status(), solution);
  if (solution.status == LpStatus::optimal) {
    solution.x = Eigen::Map<const Eigen::VectorXd>(simplex.primalColumnSolution(), columns);
    solution.objective = simplex.objectiveValue();
  }
  return solution;
}

}  // namespace flexarm::optimization
