#pragma once
// The n-variable design search: minimises the Objective over the varied variables of a DesignSpace
// (design_space.hpp), the others held at their values, subject to DesignConstraints g(x) <= 0 and
// TermBounds on the model's response, with a budget of model evaluations per varied variable.
//
// One varied variable and nothing constraining it: exactly the 1-D driver (driver.hpp: bracket, plateau
// and band phases), called with maxeval = maxeval_per_variable and that variable's bounds and xtol: the
// answer is the 1-D driver's, bit for bit.
//
// Otherwise, for the budget M = maxeval_per_variable × (varied variables), in unit coordinates:
//   global  DIRECT-L over the box                                                         ≈ global_share·M
//           (constrained: the original DIRECT-L, GN_ORIG_DIRECT_L, which takes an infeasible point as a
//           hidden constraint: a design constraint is checked before the model is run, so an infeasible
//           design costs no evaluation; a term bound needs the model's answer first)
//   local   from the best feasible point: BOBYQA, or COBYLA with the constraints as NLopt inequality
//           constraints when there are any; stopping step a tenth of each variable's xtol     the rest
// As in 1-D the budget is strict and counts distinct points (a point in a shared cache counts but is not
// solved again), and the reported optimum is always an evaluated point: the feasible one with the lowest
// J (ties → the smallest unit coordinates). COBYLA may evaluate infeasible points on its way; they are in
// the log, marked infeasible, and never reported as the optimum.
#include <atomic>
#include <string>
#include <vector>

#include "seatpan/optimizer/cache.hpp"
#include "seatpan/optimizer/design_space.hpp"
#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/evaluator.hpp"
#include "seatpan/optimizer/objective.hpp"
#include "seatpan/optimizer/progress.hpp"

namespace seatpan::optimizer {

// An upper bound on one objective term's raw metric, e.g. {"pressure", 0.40} = worst selected disc
// pressure <= 0.40 MPa, whatever the term's weight: the ε-constraints of a Pareto front (pareto.hpp).
struct TermBound {
  std::string term;  // an Objective term's name
  double max = 0.0;  // in the metric's units; finite
};

struct DesignOptions {
  // "default": GN_DIRECT_L+LN_BOBYQA, with constraints GN_ORIG_DIRECT_L+LN_COBYLA. With constraints only
  // GN_ORIG_DIRECT, GN_ORIG_DIRECT_L and LN_COBYLA (and their GLOBAL+LOCAL pairs) are accepted: the other
  // algorithms would ignore the constraints.
  std::string algorithm = "default";
  int maxeval_per_variable = 25;  // >= 1; the 1-D driver's default maxeval
  double global_share = 0.5;      // of the budget, for the global phase of a GLOBAL+LOCAL strategy; (0, 1)
  std::vector<DesignConstraint> constraints;
  std::vector<TermBound> term_bounds;
  std::vector<double> band_rtol{0.005, 0.02};  // the flat bands reported (bounding boxes in n-D)
  // One varied variable, unconstrained: the 1-D driver (true), or the n-D search with n = 1 (false: the
  // Pareto front, whose sub-problems share one cache keyed by unit coordinates).
  bool line_search_1d = true;
  ProgressFn progress;  // best_x is the full design vector
  const std::atomic<bool>* cancel = nullptr;
};

// One constraint's value at a design: g (<= tolerance: satisfied). Term bounds are named
// "<term> <= <max>" and valued metric - max.
struct ConstraintValue {
  std::string name;
  double value = 0.0;
  bool satisfied = true;
};

struct DesignEvaluation {
  EvaluationRecord record;  // record.x = the full design vector; J, S, P and every term
  std::vector<ConstraintValue> constraints;
  bool feasible = true;
  const std::vector<double>& x() const { return record.x; }
};

struct DesignResult {
  std::vector<double> x;  // the full design vector of the optimum (an evaluated, feasible point)
  DesignEvaluation optimum;
  Metrics metrics;                            // the model's full output at x
  std::vector<DesignEvaluation> evaluations;  // every distinct point, in evaluation order
  int evaluation_count = 0;                   // new model solves
  int cache_hits = 0;
  int budget = 0;         // what the run could spend (1-D: maxeval + band_maxeval)
  int search_points = 0;  // distinct points of the search phases
  std::string strategy;   // e.g. "default"
  std::string global_algorithm, local_algorithm;
  std::string nlopt_result;
  std::string stop_reason;
  std::vector<PhaseReport> phases;
  std::vector<FlatBand> bands;  // feasible points within band_rtol of the minimum (full vectors)
  std::vector<bool> at_bound;   // per variable of the space: varied and within its xtol of a bound
  bool on_bound = false;
  bool one_dimensional = false;  // answered by the 1-D driver (driver.hpp)
  std::vector<std::string> warnings;
  double elapsed_s = 0.0;
};

// Throws std::invalid_argument (bad space, options, constraint or term name: naming it), Cancelled,
// EvaluationError (naming the design), std::runtime_error (NLopt failure, or no evaluated point feasible).
// `cache`: keyed by the varied variables' unit coordinates (the physical value when the 1-D driver
// answers), so share it only between runs over the same DesignSpace and the same path (the Pareto front's
// sub-problems do).
DesignResult optimize_design(Evaluator& evaluator, Objective& objective, const DesignSpace& space,
                             const DesignOptions& options, EvaluationCache* cache = nullptr);

// The constraint values of a full design vector and its record (term bounds read record.value).
std::vector<ConstraintValue> constraint_values(const std::vector<DesignConstraint>& constraints,
                                               const std::vector<TermBound>& bounds,
                                               const EvaluationRecord& record);

}  // namespace seatpan::optimizer
