#pragma once
// One run's bookkeeping, shared by the NLopt driver and the sweep: cache look-up, the evaluation
// budget, cancellation, turning evaluator exceptions into EvaluationError, J via the Objective, the
// ordered evaluation log and progress reports. Everything the driver returns as "evaluated" comes
// from here, so the reported optimum is always a point that was actually solved.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "seatpan/optimizer/cache.hpp"
#include "seatpan/optimizer/evaluator.hpp"
#include "seatpan/optimizer/objective.hpp"
#include "seatpan/optimizer/progress.hpp"

namespace seatpan::optimizer {

struct EvaluationRecord {
  std::vector<double> x;  // x[0] = angle, deg
  double objective = 0.0;
  std::optional<double> stht_peak;              // nullopt: not provided by the model
  std::optional<double> disc_pressure_max_mpa;  // worst selected disc; nullopt: no discs (lumped models)
  std::string disc_pressure_level;              // that disc, e.g. "L5-S1" (empty with no discs)
  ObjectiveValue value;                         // J with every term
  std::string phase;                            // which phase asked for it
  bool from_cache = false;                      // metrics came from a cache filled before this run
  double angle_deg() const { return x.at(0); }
};

// Thrown by EvaluationSession::evaluate when a new point would exceed the budget (counted in points());
// the driver ends the current phase.
struct BudgetExhausted {};

class EvaluationSession {
 public:
  // `cache` may be shared between runs (sweep then optimise); nullptr → a private one.
  EvaluationSession(Evaluator& evaluator, Objective& objective, EvaluationCache* cache, int budget,
                    ProgressFn progress = {}, const std::atomic<bool>* cancel = nullptr);
  EvaluationSession(const EvaluationSession&) = delete;
  EvaluationSession& operator=(const EvaluationSession&) = delete;

  // The record for x: from this run's log, else the cache, else a new model evaluation. Throws
  // Cancelled, BudgetExhausted (only for a new evaluation) or EvaluationError naming x. The first metrics
  // of the run bind the objective (Objective::bind), which may throw std::invalid_argument.
  const EvaluationRecord& evaluate(const std::vector<double>& x);

  void set_phase(std::string phase) { phase_ = std::move(phase); }
  const std::string& phase() const { return phase_; }
  int new_evaluations() const { return new_evaluations_; }  // model solves this run
  // Distinct points evaluated this run, cached or solved: what the budget counts, so that a run with a
  // pre-filled shared cache follows the same path as a fresh one (and costs fewer solves).
  int points() const { return static_cast<int>(log_.size()); }
  int cache_hits() const { return cache_hits_; }
  int budget() const { return budget_; }
  int remaining() const { return limit() - points(); }
  // A phase's own cap on points() (never above the run's budget); -1 = none.
  void set_phase_limit(int total) { phase_limit_ = total; }
  // A cap on points() for several phases (the driver's search, within maxeval; the band phase then
  // lifts it); -1 = none.
  void set_cap(int total) { cap_ = total; }
  int capped_budget() const { return cap_ < 0 ? budget_ : std::min(budget_, cap_); }
  int limit() const {
    int l = budget_;
    if (phase_limit_ >= 0) l = std::min(l, phase_limit_);
    if (cap_ >= 0) l = std::min(l, cap_);
    return l;
  }
  bool cancel_requested() const { return cancel_ && cancel_->load(); }
  const std::vector<EvaluationRecord>& log() const { return log_; }  // distinct points, in order
  // Lowest J; ties → the lexicographically smallest x (deterministic). Throws if nothing evaluated.
  const EvaluationRecord& best() const;
  Objective& objective() { return objective_; }
  const EvaluationCache& cache() const { return *cache_; }
  const Evaluator& evaluator() const { return evaluator_; }

 private:
  const Metrics& metrics_for(const std::vector<double>& x, bool& solved);
  const EvaluationRecord& record(const std::vector<double>& x, const Metrics& m, bool from_cache);

  Evaluator& evaluator_;
  Objective& objective_;
  EvaluationCache own_cache_;
  EvaluationCache* cache_;
  int budget_;
  ProgressFn progress_;
  const std::atomic<bool>* cancel_;
  std::string phase_;
  int phase_limit_ = -1;
  int cap_ = -1;
  int new_evaluations_ = 0;
  int cache_hits_ = 0;
  std::vector<EvaluationRecord> log_;
  std::map<std::vector<std::int64_t>, std::size_t> log_index_;  // cache key → index into log_
};

}  // namespace seatpan::optimizer
