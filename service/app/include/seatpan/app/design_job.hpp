#pragma once
// The n-variable design job (JobSpec::vary, docs/design.md): which job fields a seat designer may vary,
// the design space and constraints a job implies, and the run that fills a JobResult with the design,
// its terms and, on request, the Pareto front. run_job hands a job with `vary` to run_design_job.
#include <atomic>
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
  double (*get)(const JobSpec&);                       // the fixed value when not varied
  void (*set)(JobSpec&, double);                       // the model of a design point
  std::pair<double, double> (*range)(const JobSpec&);  // default bounds
  double xtol_fraction;  // tolerance as a fraction of the searched range (the angle's: xtol_deg)
};

// Every variable, in the order of the design vector (JobResult::design).
const std::vector<DesignVariableRow>& design_variables();
std::string design_variable_names();  // "angle, back, ..."

// Throws std::invalid_argument "invalid field 'vary' ..." etc. for unknown or repeated names, malformed
// bounds, bounds of a variable not varied or outside its field's limits, a bad pareto pair or one
// without vary, and maxeval × (varied variables) over 500. Called by validate().
void check_design(const JobSpec& spec);

// The varied names in the given order.
std::vector<std::string> varied_names(const JobSpec& spec);

// The design space of a checked job (every variable; the varied ones with their bounds and xtol).
optimizer::DesignSpace design_space(const JobSpec& spec);

// Its constraints: the trunk-thigh angle range (seat_constraints.hpp) when the job has a backrest and
// varies the pan or the back angle; none otherwise.
std::vector<optimizer::DesignConstraint> design_constraints(const JobSpec& spec,
                                                            const optimizer::DesignSpace& space);

// The search (and the front). Throws as run_job.
JobResult run_design_job(const JobSpec& spec, const ProgressFn& progress = {},
                         const std::atomic<bool>* cancel = nullptr);

}  // namespace seatpan::app
