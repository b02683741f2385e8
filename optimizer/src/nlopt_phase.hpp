#pragma once
// One NLopt run inside an EvaluationSession (private to the driver).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/session.hpp"

namespace seatpan::optimizer::detail {

struct NloptPhase {
  std::string phase;      // "global" / "local"
  std::string algorithm;  // NLopt name
  std::vector<double> lower, upper, x0;
  std::optional<std::vector<double>> initial_step;
  double xtol = 0.1;
  int budget = 1;  // new evaluations this phase may use
};

// What a phase of the n-variable design search adds (design_driver.cpp); the 1-D driver passes none.
using PhaseFn = std::function<double(EvaluationSession&, const std::vector<double>& x)>;
struct PhaseHooks {
  std::vector<double> xtol_abs;  // per coordinate; empty = NloptPhase::xtol for all
  // The value NLopt minimises; empty = J of session.evaluate(x). NaN marks a point infeasible: the
  // original DIRECT (GN_ORIG_DIRECT*) treats it as a hidden constraint and never compares its value.
  PhaseFn objective;
  // NLopt inequality constraints c(x) <= tolerance (LN_COBYLA); they may evaluate the model through the
  // session (a point already evaluated costs nothing).
  std::vector<PhaseFn> constraints;
  std::vector<double> tolerances;  // one per constraint
};

// Runs the phase; rethrows Cancelled / EvaluationError raised inside the objective or a constraint
// (NLopt 2.7.1 would swallow them), maps an exhausted budget to MAXEVAL_REACHED.
PhaseReport run_nlopt_phase(EvaluationSession& session, const NloptPhase& phase,
                            const PhaseHooks* hooks = nullptr);

}  // namespace seatpan::optimizer::detail
