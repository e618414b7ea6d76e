#include "sparse_lp.hpp"

#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>

namespace flexarm::optimization::internal {

double clp_bound(double value) {
  if (value == kUnbounded) return COIN_DBL_MAX;
  if (value == -kUnbounded) return -COIN_DBL_MAX;
  return value;
}

struct SparseLp::Impl {
  ClpSimplex simplex;
  bool solved = false;
  // Rows waiting for the next solve, row-major.
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> indices;
  std::vector<double> values, lower, upper;
  std::vector<double> start;
};

void set_status(int clp_status, LpSolution& solution) {
  switch (clp_status) {
    case 0: solution.status = LpStatus::optimal; solution.message = "optimal"; break;
    case 1: solution.status = LpStatus::infeasible; solution.message = "primal infeasible"; break;
    case 2: solution.status = LpStatus::unbounded; solution.message = "dual infeasible (unbounded)"; break;
    case 3: solution.status = LpStatus::failed; solution.message = "stopped on iterations or time"; break;
    default: solution.status = LpStatus::failed; solution.message = "stopped on errors"; break;
  }
}

SparseLp::SparseLp(const std::vector<double>& lower, const std::vector<double>& upper,
                   const std::vector<double>& objective)
    : impl_(std::make_unique<Impl>()) {
  const int count = static_cast<int>(objective.size());
  std::vector<double> low(lower.size()), up(upper.size());
  for (std::size_t j = 0; j < lower.size(); ++j) {
    low[j] = clp_bound(lower[j]);
    up[j] = clp_bound(upper[j]);
  }
  const std::vector<CoinBigIndex> starts(static_cast<std::size_t>(count) + 1, 0);
  impl_->simplex.setLogLevel(0);
  impl_->simplex.loadProblem(count, 0, starts.data(), nullptr, nullptr, low.data(), up.data(), objective.data(),
                             nullptr, nullptr);
  impl_->simplex.setOptimizationDirection(-1);  // maximise
  impl_->simplex.setPrimalTolerance(1e-10);
  impl_->simplex.setDualTolerance(1e-10);
}

SparseLp::~SparseLp() = default;

int SparseLp::add_column(double lower, double upper, double objective) {
  impl_->simplex.addColumn(0, nullptr, nullptr, clp_bound(lower), clp_bound(upper), objective);
  return impl_->simplex.numberColumns() - 1;
}

void SparseLp::add_row(const std::vector<int>& columns, const std::vector<double>& values, double lower,
                       double upper) {
  impl_->indices.insert(impl_->indices.end(), columns.begin(), columns.end());
  impl_->values.insert(impl_->values.end(), values.begin(), values.end());
  impl_->starts.push_back(static_cast<CoinBigIndex>(impl_->indices.size()));
  impl_->lower.push_back(clp_bound(lower));
  impl_->upper.push_back(clp_bound(upper));
}

void SparseLp::limit_iterations(int count) { impl_->simplex.setMaximumIterations(count); }

void SparseLp::start_at_bounds(const std::vector<double>& start) { impl_->start = start; }

int SparseLp::rows() const { return impl_->simplex.numberRows() + static_cast<int>(impl_->lower.size()); }
int SparseLp::columns() const { return impl_->simplex.numberColumns(); }
bool SparseLp::binding(int row) const { return impl_->simplex.getRowStatus(row) != ClpSimplex::basic; }

LpSolution SparseLp::solve() {
  Impl& lp = *impl_;
  if (!lp.lower.empty()) {
    lp.simplex.addRows(static_cast<int>(lp.lower.size()), lp.lower.data(), lp.upper.data(), lp.starts.data(),
                       lp.indices.data(), lp.values.data());
    lp.starts.assign(1, 0);
    lp.indices.clear();
    lp.values.clear();
    lp.lower.clear();
    lp.upper.clear();
  }
  if (!lp.solved && !lp.start.empty()) {
    lp.simplex.createStatus();
    double* solution = lp.simplex.primalColumnSolution();
    for (std::size_t j = 0; j < lp.start.size(); ++j) {
      const int column = static_cast<int>(j);
      if (lp.start[j] > 0) {
        lp.simplex.setColumnStatus(column, ClpSimplex::atUpperBound);
        solution[j] = lp.simplex.columnUpper()[j];
      } else if (lp.start[j] < 0) {
        lp.simplex.setColumnStatus(column, ClpSimplex::atLowerBound);
        solution[j] = lp.simplex.columnLower()[j];
      }
    }
    // The others at a finite bound, or free at zero.
    for (int j = static_cast<int>(lp.start.size()); j < lp.simplex.numberColumns(); ++j) {
      const double lower = lp.simplex.columnLower()[j], upper = lp.simplex.columnUpper()[j];
      if (lower > -COIN_DBL_MAX) {
        lp.simplex.setColumnStatus(j, ClpSimplex::atLowerBound);
        solution[j] = lower;
      } else if (upper < COIN_DBL_MAX) {
        lp.simplex.setColumnStatus(j, ClpSimplex::atUpperBound);
        solution[j] = upper;
      } else {
        lp.simplex.setColumnStatus(j, ClpSimplex::isFree);
        solution[j] = 0;
      }
    }
  }
  // Without CLP's scaling: with it, the primal simplex stopped short of the optimum on the band's rows.
  lp.simplex.scaling(0);
  lp.simplex.dual();
  lp.solved = true;
  LpSolution solution;
  solution.iterations = lp.simplex.numberIterations();
  set_status(lp.simplex.status(), solution);
  if (solution.status == LpStatus::optimal) {
    solution.x = Eigen::Map<const Eigen::VectorXd>(lp.simplex.primalColumnSolution(), lp.simplex.numberColumns());
    solution.objective = lp.simplex.objectiveValue();
  }
  return solution;
}

}  // namespace flexarm::optimization::internal
