#pragma once
// Adapts a named model (the FE spine at a mesh level and occupant, or a lumped reference model) to the
// optimizer's Evaluator interface: angle in, metrics out. The only place where the job layer meets the model.
#include <memory>

#include "seatpan/app/job.hpp"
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
};

}  // namespace seatpan::app
