#include "flexarm/optimization/linear_program.hpp"

#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>
#include <cmath>
#include <vector>

#include "sparse_lp.hpp"

namespace flexarm::optimization {

using internal::clp_bound;

LpSolution solve(const LinearProgram& program) {
  const Eigen::Index columns = program.objective.size(), row_count = program.rows.rows();
  if (program.lower.size() != columns || program.upper.size() != columns || program.rows.cols() != columns ||
      program.row_lower.size() != row_count || program.row_upper.size() != row_count)
    throw std::invalid_argument("linear program: inconsistent sizes");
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
