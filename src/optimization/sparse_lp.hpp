// A linear program built row by row in sparse form and solved by CLP, that keeps its basis between solves: rows
// added after a solve (the refinements of a grid or a band) start the next solve from the last optimum.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "flexarm/optimization/linear_program.hpp"

namespace flexarm::optimization::internal {

/// A bound in CLP's convention (COIN_DBL_MAX for kUnbounded).
double clp_bound(double value);
/// CLP's status (ClpModel::status()) as an LpStatus and its words.
void set_status(int clp_status, LpSolution& solution);

class SparseLp {
 public:
  /// Columns with their bounds (+-kUnbounded allowed) and objective coefficients; the objective is maximised.
  SparseLp(const std::vector<double>& lower, const std::vector<double>& upper, const std::vector<double>& objective);
  ~SparseLp();
  SparseLp(const SparseLp&) = delete;
  SparseLp& operator=(const SparseLp&) = delete;

  /// A column added after construction (free for rows added from now on); its index.
  int add_column(double lower, double upper, double objective);
  /// lower <= sum values[k] x[columns[k]] <= upper, kept until the next solve().
  void add_row(const std::vector<int>& columns, const std::vector<double>& values, double lower, double upper);
  /// A starting point for the first solve: column j nonbasic at its upper bound where start[j] > 0, at its lower
  /// bound where start[j] < 0 (a guess of the optimum's signs saves most of the simplex iterations).
  void start_at_bounds(const std::vector<double>& start);
  /// At most `count` simplex iterations a solve (then the status says so).
  void limit_iterations(int count);
  int rows() const;
  int columns() const;
  /// Whether row `row` held at one of its bounds in the last solve (its slack nonbasic): the rows that shaped the
  /// optimum, the others could go without changing it.
  bool binding(int row) const;

  /// Maximises, by the dual simplex from the last basis (or the start given). The primal solution is in x when
  /// the status is optimal.
  LpSolution solve();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flexarm::optimization::internal
