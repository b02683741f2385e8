#pragma once
// Adapts a named model (the FE spine at a mesh level and occupant, or a lumped reference model) to the
// optimizer's Evaluator interface: angle in, metrics out. The only place where the job layer meets the model.
#include <memory>
#include <optional>

#include "seatpan/app/job.hpp"
#include "seatpan/comfort/excitation.hpp"
#include "seatpan/optimizer/evaluator.hpp"
#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace seatpan::app {

// Builds the model a validated job names at one seat-pan angle (spec.angle_deg by default).
spine::SpineModel build_model(const JobSpec& spec, double angle_deg);
spine::SpineModel build_model(const JobSpec& spec);
// `cancel` (may be null): polled inside the evaluation (EvaluationOptions::cancelled).
spine::EvaluationOptions evaluation_options(const Excitation& e, const std::atomic<bool>* cancel = nullptr);
optimizer::Metrics to_metrics(const spine::EvaluationResult& r);

// The metrics carry the head's ISO 2631-1 a_w and VDV under the job's vibration only when a comfort term
// is weighted (comfort_weighted): otherwise they stay NaN and no comfort figure is computed, so that a
// job without comfort terms costs and gives exactly what it did before they existed.
class ModelEvaluator final : public optimizer::Evaluator {
 public:
  // `cancel` (may be null; must outlive the evaluator): when it becomes true, evaluate() stops inside the
  // evaluation (before and after the model build, between the analysis steps, in the Lanczos iterations)
  // and throws optimizer::Cancelled.
  explicit ModelEvaluator(JobSpec spec, const std::atomic<bool>* cancel = nullptr);
  optimizer::Metrics evaluate(const optimizer::DesignPoint& point) override;
  std::string name() const override;
  int solves() const { return solves_; }  // FE evaluations actually run (tests: caching)

 private:
  JobSpec spec_;
  const std::atomic<bool>* cancel_;
  int solves_ = 0;
  std::optional<comfort::Excitation> vibration_;  // built at the first evaluation that needs it
};

}  // namespace seatpan::app
