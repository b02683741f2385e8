#pragma once
// The n-variable design job (JobSpec::vary, docs/design.md): which job fields a seat designer may vary,
// the design space and constraints a job implies, and the run that fills a JobResult with the design,
// its terms and, on request, the Pareto front. run_job hands a job with `vary` to run_design_job.
#include <atomic>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "seatpan/app/job.hpp"
#include "seatpan/optimizer/design_space.hpp"

namespace seatpan::app {

// A job field a design search may vary, under its --vary name.
struct DesignVariableRow {
  std::string_view name;  // --vary name, e.g. "angle"
  std::string_view key;   // the JobSpec field (schema row key) it sets, e.g. "angle_deg"
  std::string_view unit;
  // The job's value; nullopt: this job's seat has no such part (no backrest, not a cushion seat), so the
  // variable is not in its design space unless varied.
  std::optional<double> (*get)(const JobSpec&);
  void (*set)(JobSpec&, double);                       // the model of a design point
  std::pair<double, double> (*range)(const JobSpec&);  // default bounds
  bool degrees;  // tolerance xtol_deg itself; otherwise the same fraction of the range as xtol_deg of 40 deg
};

// Every variable that may vary, in the order of the design vector (JobResult::design lists those of the
// job: the varied ones and those the job's seat has).
const std::vector<DesignVariableRow>& design_variables();
std::string design_variable_names();  // "angle, back, ..."

// Throws std::invalid_argument "invalid field 'vary' ..." etc. for unknown or repeated names, malformed
// bounds, bounds of a variable not varied or outside its field's limits, a bad pareto pair or one
// without vary, and maxeval × (varied variables) over 500. Called by validate().
void check_design(const JobSpec& spec);

// The varied names in the given order.
std::vector<std::string> varied_names(const JobSpec& spec);

// The design space of a checked job (the varied variables with their bounds and xtol, and every other one
// the job's seat has, fixed at its value).
optimizer::DesignSpace design_space(const JobSpec& spec);

// Its constraints: the trunk-thigh angle range (seat_constraints.hpp) when the design has a backrest and
// varies the pan or the back angle (a fixed pair is the user's own choice); none otherwise.
std::vector<optimizer::DesignConstraint> design_constraints(const JobSpec& spec,
                                                            const optimizer::DesignSpace& space);

// The search (and the front). Throws as run_job.
JobResult run_design_job(const JobSpec& spec, const ProgressFn& progress = {},
                         const std::atomic<bool>* cancel = nullptr);

}  // namespace seatpan::app
