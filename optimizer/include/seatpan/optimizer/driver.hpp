#pragma once
// The bounded NLopt driver: minimises the Objective over a box of design variables (today x = {θ},
// degrees, default 0–40°) with a budget of model evaluations.
//
// Default strategy ("default" = GN_DIRECT_L+LN_BOBYQA), for maxeval M:
//   global     DIRECT-L over the whole box                                            ≈ 0.4·M
//   local      BOBYQA from the best point, inside the box spanned by its nearest
//              evaluated neighbours (DIRECT's bracket), xtol absolute in degrees      ≤ 0.3·M
//   bracket    1-D: golden-section steps until the best evaluated point has evaluated
//              neighbours within xtol on both sides (a minimum of a J unimodal there
//              is then within xtol of it, kinks included — BOBYQA's quadratic model
//              is not reliable at a kink such as the disc-pressure plateau onset)     the rest of M
//   plateau    1-D, instead of bracket when J is flat to plateau_rtol (band.hpp):
//              bisect both edges of the flat interval to xtol                        the rest of M
//   band       1-D: bisect the edges of the flat bands (J within 0.5 % and 2 % of the
//              minimum, band.hpp), the least well known edge first, until each is
//              within xtol                                                           ≤ band_maxeval
// maxeval is strict (NLopt's is not): it counts the distinct points of the search (global to plateau);
// the band phase has its own budget, so a run evaluates at most maxeval + band_maxeval points. Revisiting
// a point costs nothing, and a point found in a shared cache counts but is not solved again. The
// reported optimum is always an evaluated point chosen by the plateau rule (band.hpp, reported_point).
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "seatpan/optimizer/band.hpp"
#include "seatpan/optimizer/cache.hpp"
#include "seatpan/optimizer/evaluator.hpp"
#include "seatpan/optimizer/objective.hpp"
#include "seatpan/optimizer/progress.hpp"
#include "seatpan/optimizer/session.hpp"

namespace seatpan::optimizer {

struct OptimizeOptions {
  std::vector<double> lower{0.0}, upper{40.0};  // finite, lower < upper, per design variable
  std::string algorithm = "default";            // see algorithm.hpp
  double xtol = 0.1;                            // absolute, in the variables' units (deg); > 0
  int maxeval = 25;                             // distinct points of the search; >= 1
  std::optional<std::vector<double>> start;     // start of a local-only strategy; default = centre
  double plateau_rtol = 1e-6;                   // J flat within plateau_rtol·|J_min|
  bool refine = true;                           // 1-D bracket/plateau phases
  std::vector<double> band_rtol{0.005, 0.02};   // the flat bands reported (band.hpp); each in [0, 1)
  int band_maxeval = 16;                        // new points the band phase may add; >= 0
  ProgressFn progress;
  const std::atomic<bool>* cancel = nullptr;  // true → Cancelled is thrown between evaluations
};

struct PhaseReport {
  std::string phase;         // "global", "local", "bracket", "plateau", "band"
  std::string algorithm;     // NLopt name, or "golden-section" / "bisection"
  std::string nlopt_result;  // NLopt result name; for our own phases "XTOL_REACHED"/"MAXEVAL_REACHED"
  std::string stop_reason;   // one sentence
  int evaluations = 0;       // new model evaluations in this phase
  int calls = 0;             // objective calls (cache hits included)
};

// One flat band of the answer: the angles whose J is within rtol of the minimum (band.hpp).
struct FlatBand {
  double rtol = 0.0;           // 0.005 = "0.5%"
  std::vector<double> lo, hi;  // evaluated points inside at its ends (n-D: the bounding box)
  // 1-D: the true edges lie in [lo_outer, lo] and [hi, hi_outer] (outer = the evaluated point beyond
  // the edge, or the bound); `located` when both intervals are within xtol.
  std::vector<double> lo_outer, hi_outer;
  bool located = false;
  std::string label() const;  // "0.5%", "2%"
};

struct OptimizeResult {
  std::vector<double> x;  // the reported optimum (an evaluated point)
  double angle_deg() const { return x.at(0); }
  EvaluationRecord optimum;                   // J, S, P and every term at x
  Metrics metrics;                            // the model's full output at x (STHT curve, modes, ...)
  std::vector<EvaluationRecord> evaluations;  // every distinct point, in evaluation order
  int evaluation_count = 0;                   // new model solves in this run (<= evaluations.size())
  int band_points = 0;                        // distinct points the band phase added
  int cache_hits = 0;
  int budget = 0;
  std::string strategy;      // e.g. "default"
  std::string nlopt_result;  // result of the last NLopt phase
  std::string stop_reason;   // why the run ended, phase by phase
  std::vector<PhaseReport> phases;
  Band plateau;                 // J flat to plateau_rtol around the optimum ([lo, hi] = {x, x} when not flat)
  std::vector<FlatBand> bands;  // one per OptimizeOptions::band_rtol, same order
  // Per coordinate: the optimum lies within xtol of a bound — the search would have gone further.
  std::vector<bool> at_bound;
  bool on_bound = false;  // any coordinate at_bound
  int search_points = 0;  // distinct points of the search phases (<= maxeval)
  // 1-D: nearest evaluated angles either side of the optimum (or the bounds): if J is unimodal
  // there, its minimiser lies in [bracket_lo, bracket_hi].
  std::vector<double> bracket_lo, bracket_hi;
  std::vector<std::string> warnings;  // e.g. a dropped term, a band edge not located
  double elapsed_s = 0.0;
};

// Throws std::invalid_argument (bad options, naming the field), Cancelled, EvaluationError (naming the
// point), std::runtime_error (NLopt failure). `cache` may be shared with a sweep; nullptr = private.
OptimizeResult optimize(Evaluator& evaluator, Objective& objective, const OptimizeOptions& options,
                        EvaluationCache* cache = nullptr);

}  // namespace seatpan::optimizer
