#include "seatpan/optimizer/session.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "seatpan/optimizer/errors.hpp"

namespace seatpan::optimizer {
namespace {

std::optional<double> provided(double v) { return std::isnan(v) ? std::nullopt : std::optional<double>(v); }

bool better(const EvaluationRecord& a, const EvaluationRecord& b) {
  if (a.objective != b.objective) return a.objective < b.objective;
  return a.x < b.x;
}

}  // namespace

EvaluationSession::EvaluationSession(Evaluator& evaluator, Objective& objective, EvaluationCache* cache,
                                     int budget, ProgressFn progress, const std::atomic<bool>* cancel)
    : evaluator_(evaluator),
      objective_(objective),
      cache_(cache ? cache : &own_cache_),
      budget_(budget),
      progress_(std::move(progress)),
      cancel_(cancel) {
  if (budget < 1)
    throw std::invalid_argument(fmt::format("evaluation budget (maxeval) must be >= 1, got {}", budget));
}

const EvaluationRecord& EvaluationSession::evaluate(const std::vector<double>& x) {
  if (auto it = log_index_.find(cache_->key(x)); it != log_index_.end()) {
    ++cache_hits_;
    return log_[it->second];
  }
  bool solved = false;
  const Metrics& m = metrics_for(x, solved);
  return record(x, m, !solved);
}

const Metrics& EvaluationSession::metrics_for(const std::vector<double>& x, bool& solved) {
  // A new point of this run counts against the budget even when a shared cache holds it, so the run
  // takes the same path whatever the cache contains.
  if (points() >= limit()) throw BudgetExhausted{};
  if (const Metrics* m = cache_->find(x)) {
    ++cache_hits_;
    return *m;
  }
  if (cancel_requested())
    throw Cancelled(fmt::format("cancelled after {} evaluation(s)", new_evaluations_), new_evaluations_);
  Metrics metrics;
  try {
    metrics = evaluator_.evaluate(DesignPoint{x});
  } catch (const Cancelled& e) {
    // The evaluator stopped inside the evaluation (its own poll of the caller's flag): a cancellation, not
    // a failure of the model at x.
    throw Cancelled(
        fmt::format("{} at {}; {} evaluation(s) completed", e.what(), format_point(x), new_evaluations_),
        new_evaluations_);
  } catch (const std::exception& e) {
    throw EvaluationError(
        fmt::format("evaluator '{}' failed at {}: {}", evaluator_.name(), format_point(x), e.what()), x);
  }
  ++new_evaluations_;
  solved = true;
  return cache_->insert(x, std::move(metrics));
}

const EvaluationRecord& EvaluationSession::record(const std::vector<double>& x, const Metrics& m,
                                                  bool from_cache) {
  objective_.bind(DesignPoint{x}, m);  // no-op once bound; a bad disc selection is refused here
  EvaluationRecord rec;
  rec.x = x;
  try {
    rec.value = objective_.evaluate(m);
    if (const auto disc = objective_.discs().worst(m)) {
      rec.disc_pressure_max_mpa = disc->max_mpa;
      rec.disc_pressure_level = disc->level;
    }
  } catch (const std::exception& e) {
    throw EvaluationError(fmt::format("evaluator '{}' at {}: unusable metrics: {}", evaluator_.name(),
                                      format_point(x), e.what()),
                          x);
  }
  rec.objective = rec.value.value;
  rec.stht_peak = provided(m.stht_peak);
  rec.phase = phase_;
  rec.from_cache = from_cache;
  log_index_.emplace(cache_->key(x), log_.size());
  log_.push_back(std::move(rec));

  if (progress_) {
    const EvaluationRecord& b = best();
    progress_(Progress{points(), budget_, b.x, b.objective, phase_});
  }
  return log_.back();
}

const EvaluationRecord& EvaluationSession::best() const {
  if (log_.empty()) throw std::logic_error("EvaluationSession::best(): nothing evaluated yet");
  return *std::min_element(log_.begin(), log_.end(), better);
}

}  // namespace seatpan::optimizer
