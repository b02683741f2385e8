#pragma once
// The Pareto front of two objective terms (e.g. the lumbar disc pressure against the peak STHT): the
// designs where neither term can fall without the other rising, each the optimum of one sub-problem of
// the n-variable design search (design_driver.hpp), every sub-problem sharing one evaluation cache.
//
// Anchors: the designs that minimise each term alone (f1 → A, f2 → B). Between them, for N points:
//   epsilon       (default) minimise f1 subject to f2 <= ε_k, ε_k = f2(A) - k/(N-1)·(f2(A) - f2(B)),
//                 k = 1..N-2: a TermBound, i.e. an NLopt inequality constraint (GN_ORIG_DIRECT_L+LN_COBYLA).
//                 Finds non-convex parts of the front too.
//   weighted-sum  minimise (1-t)·f1/r1 + t·f2/r2 (the fixed references, references.hpp), t = k/(N-1):
//                 unconstrained, cheaper; sees only the convex hull of the front.
// A sub-problem's optimum can be dominated by another's (an anchor on a flat term: the disc pressure's
// plateau leaves f2 free there; or a sub-problem stopped by its budget): dominated points and duplicates
// are removed from the front and listed, with a warning saying how many.
#include <string>
#include <vector>

#include "seatpan/optimizer/cache.hpp"
#include "seatpan/optimizer/design_driver.hpp"
#include "seatpan/optimizer/design_space.hpp"
#include "seatpan/optimizer/evaluator.hpp"
#include "seatpan/optimizer/objective.hpp"

namespace seatpan::optimizer {

enum class ParetoMethod { epsilon, weighted_sum };

struct ParetoOptions {
  std::string first = "pressure", second = "stht";  // two distinct term names of the objective
  int points = 5;                                   // >= 2: the two anchors and points - 2 between
  ParetoMethod method = ParetoMethod::epsilon;
  DesignOptions design;  // every sub-problem's search: budget per variable, constraints, progress, cancel
};

struct ParetoPoint {
  std::vector<double> x;             // the full design vector
  double first = 0.0, second = 0.0;  // the two terms' raw metrics (their units, e.g. MPa and 1)
  std::vector<TermValue> terms;      // every term of the objective at x (contributions of the sub-problem)
  std::string subproblem;            // "min pressure", "min pressure s.t. stht <= 1.42", "weights 0.75, 0.25"
  int evaluations = 0;               // new model solves of its sub-problem
  bool on_bound = false;
};

struct ParetoResult {
  std::vector<ParetoPoint> front;  // non-dominated, by `first` ascending
  std::vector<ParetoPoint>
      dominated;             // sub-problem optima removed (dominated by a front point, or equal to one)
  std::string method;        // "epsilon" / "weighted-sum"
  int evaluation_count = 0;  // new model solves, all sub-problems
  int cache_hits = 0;
  std::vector<std::string> warnings;
  double elapsed_s = 0.0;
};

// a dominates b: no worse in both terms, better in one.
bool dominates(const ParetoPoint& a, const ParetoPoint& b);
// Splits `points` into the non-dominated ones (by first, then second, ascending; of equal pairs the
// first given) and the rest, in the order given.
void split_dominated(std::vector<ParetoPoint> points, std::vector<ParetoPoint>& front,
                     std::vector<ParetoPoint>& removed);

// Throws std::invalid_argument (unknown or equal term names, points < 2, and as optimize_design),
// Cancelled, EvaluationError, std::runtime_error. `prototype` gives the terms and references; its weights
// are not used. progress: phase is "pareto k/N <phase>".
ParetoResult pareto_front(Evaluator& evaluator, const Objective& prototype, const DesignSpace& space,
                          const ParetoOptions& options, EvaluationCache* cache = nullptr);

}  // namespace seatpan::optimizer
