#include "seatpan/app/design_job.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"
#include "seatpan/app/seat_constraints.hpp"
#include "seatpan/optimizer/design_driver.hpp"
#include "seatpan/optimizer/errors.hpp"
#include "seatpan/optimizer/pareto.hpp"
#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/seat.hpp"

namespace seatpan::app {

namespace {

// A DDS result carries at most 500 evaluations (IDL EVALUATIONS_BOUND), as the maxeval row says.
constexpr int kMaxDesignEvaluations = 500;

std::pair<double, double> field_limits(std::string_view key);

std::optional<double> cushion_value(const JobSpec& s, const std::optional<double>& v, double data) {
  if (s.seat_contact != SeatContact::cushion) return std::nullopt;
  return v.value_or(data);
}

const std::vector<DesignVariableRow> kRows{
    {"angle", "angle_deg", "deg", [](const JobSpec& s) -> std::optional<double> { return s.angle_deg; },
     [](JobSpec& s, double v) { s.angle_deg = v; },
     [](const JobSpec& s) {
       return std::pair{s.angle_min_deg, s.angle_max_deg};
     },
     true},
    {"back", "back_angle_deg", "deg", [](const JobSpec& s) { return s.back_angle_deg; },
     [](JobSpec& s, double v) { s.back_angle_deg = v; },
     [](const JobSpec&) { return field_limits("back_angle_deg"); }, true},
    {"lumbar", "lumbar_support_mm", "mm",
     [](const JobSpec& s) -> std::optional<double> {
       return s.back_angle_deg ? std::optional<double>(s.lumbar_support_mm) : std::nullopt;
     },
     [](JobSpec& s, double v) { s.lumbar_support_mm = v; },
     [](const JobSpec&) { return field_limits("lumbar_support_mm"); }, false},
    {"cushion-k", "cushion_stiffness_n_per_mm3", "N/mm^3",
     [](const JobSpec& s) {
       return cushion_value(s, s.cushion_stiffness_n_per_mm3,
                            spine::default_seat_data().cushion.area_stiffness_n_per_mm3);
     },
     [](JobSpec& s, double v) { s.cushion_stiffness_n_per_mm3 = v; },
     [](const JobSpec&) { return field_limits("cushion_stiffness_n_per_mm3"); }, false},
    {"cushion-c", "cushion_damping_n_s_per_mm3", "N s/mm^3",
     [](const JobSpec& s) {
       return cushion_value(s, s.cushion_damping_n_s_per_mm3,
                            spine::default_seat_data().cushion.area_damping_n_s_per_mm3);
     },
     [](JobSpec& s, double v) { s.cushion_damping_n_s_per_mm3 = v; },
     [](const JobSpec&) { return field_limits("cushion_damping_n_s_per_mm3"); }, false},
};

[[noreturn]] void reject(std::string_view key, std::string_view why) {
  throw std::invalid_argument(fmt::format("invalid field '{}' ({}): {}", key, where(key), why));
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  if (trim(s).empty()) return out;
  std::size_t i = 0;
  while (true) {
    const std::size_t j = s.find(sep, i);
    out.push_back(trim(s.substr(i, j == std::string::npos ? std::string::npos : j - i)));
    if (j == std::string::npos) return out;
    i = j + 1;
  }
}

const DesignVariableRow* row_named(std::string_view name) {
  for (const auto& r : kRows)
    if (r.name == name) return &r;
  return nullptr;
}

// The limits of the schema row a design variable sets.
std::pair<double, double> field_limits(std::string_view key) {
  std::pair<double, double> out{-std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::infinity()};
  for_each_field([&](const auto& row) {
    using T = std::decay_t<decltype(row.of(JobSpec{}))>;
    if constexpr (Field<T>::numeric) {
      if (row.key == key) out = {double(row.min), double(row.max)};
    } else if constexpr (Field<T>::optional_number) {
      if (row.key == key) out = {row.min, row.max};
    }
  });
  return out;
}

double parse_number(const std::string& text, std::string_view key, const std::string& entry) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    reject(key, fmt::format("'{}': '{}' is not a number", entry, text));
  return v;
}

std::map<std::string, std::pair<double, double>> parse_bounds(const JobSpec& s) {
  std::map<std::string, std::pair<double, double>> out;
  for (const auto& entry : split(s.bounds, ',')) {
    const auto eq = entry.find('='), colon = entry.find(':');
    if (eq == std::string::npos || colon == std::string::npos || colon < eq)
      reject("bounds", fmt::format("'{}' is not NAME=LO:HI", entry));
    const std::string name = trim(entry.substr(0, eq));
    const double lo = parse_number(trim(entry.substr(eq + 1, colon - eq - 1)), "bounds", entry);
    const double hi = parse_number(trim(entry.substr(colon + 1)), "bounds", entry);
    if (!row_named(name))
      reject("bounds",
             fmt::format("'{}': no design variable '{}' (one of {})", entry, name, design_variable_names()));
    if (out.contains(name)) reject("bounds", fmt::format("'{}' is given twice", name));
    if (!(lo < hi)) reject("bounds", fmt::format("'{}': needs LO < HI", entry));
    out[name] = {lo, hi};
  }
  return out;
}

std::pair<std::string, std::string> pareto_terms(const JobSpec& s) {
  const auto t = split(s.pareto, ',');
  return {t.at(0), t.at(1)};
}

double xtol_of(const DesignVariableRow& row, const JobSpec& s, double lo, double hi) {
  // Angles (deg) take xtol_deg itself; other units the same fraction of their range as xtol_deg is of
  // the 40 deg pan range (0.1 deg: 1/400).
  return row.degrees ? s.xtol_deg : (hi - lo) * s.xtol_deg / 40.0;
}

bool is_varied(const std::vector<std::string>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The rows of a job's design space, in design_variables() order.
std::vector<const DesignVariableRow*> space_rows(const JobSpec& s) {
  const auto names = split(s.vary, ',');
  std::vector<const DesignVariableRow*> out;
  for (const auto& r : kRows)
    if (is_varied(names, r.name) || r.get(s)) out.push_back(&r);
  return out;
}

// The model at a full design vector (the job's space_rows() order): the job's fields with the varied
// variables' values (the fixed ones are the job's own fields already).
class DesignEvaluator final : public optimizer::Evaluator {
 public:
  DesignEvaluator(JobSpec spec, const std::atomic<bool>* cancel)
      : spec_(std::move(spec)),
        cancel_(cancel),
        rows_(space_rows(spec_)),
        names_(split(spec_.vary, ',')),
        name_(ModelEvaluator(spec_).name()) {}
  optimizer::Metrics evaluate(const optimizer::DesignPoint& p) override {
    JobSpec s = spec_;
    for (std::size_t i = 0; i < rows_.size(); ++i)
      if (is_varied(names_, rows_[i]->name)) rows_[i]->set(s, p.x.at(i));
    // The 1-D search's evaluator at this design: the same model, comfort figures and cancellation.
    const double angle = s.angle_deg;
    return ModelEvaluator(std::move(s), cancel_).evaluate(optimizer::DesignPoint{{angle}});
  }
  std::string name() const override { return name_; }

 private:
  JobSpec spec_;
  const std::atomic<bool>* cancel_;
  std::vector<const DesignVariableRow*> rows_;
  std::vector<std::string> names_;
  std::string name_;
};

double value_or_nan(const std::optional<double>& v) {
  return v ? *v : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

const std::vector<DesignVariableRow>& design_variables() { return kRows; }

std::string design_variable_names() {
  std::string s;
  for (const auto& r : kRows) s += (s.empty() ? "" : ", ") + std::string(r.name);
  return s;
}

std::vector<std::string> varied_names(const JobSpec& spec) { return split(spec.vary, ','); }

void check_design(const JobSpec& s) {
  const auto names = varied_names(s);
  if (names.empty()) {
    if (!trim(s.bounds).empty()) reject("bounds", "applies to the variables of vary, and vary is empty");
    if (!trim(s.pareto).empty()) reject("pareto", "needs design variables (vary)");
    if (s.pareto_points != JobSpec{}.pareto_points) reject("pareto_points", "applies with pareto only");
    return;
  }
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (!row_named(n))
      reject("vary", fmt::format("'{}' is not a design variable (one of {})", n, design_variable_names()));
    if (!seen.insert(n).second) reject("vary", fmt::format("'{}' is named twice", n));
  }
  if (s.model != Model::fe)
    reject("vary", "needs model fe (the lumped models have no seat and no angle effect)");
  const bool backrest = s.back_angle_deg.has_value() || is_varied(names, "back");
  if (is_varied(names, "lumbar") && !backrest)
    reject("vary", "lumbar needs a backrest: set back_angle_deg or vary back too");
  for (const char* c : {"cushion-k", "cushion-c"})
    if (is_varied(names, c) && s.seat_contact != SeatContact::cushion)
      reject("vary", fmt::format("{} is the cushion's foam: needs seat_contact cushion (got {})", c,
                                 name(s.seat_contact)));
  if (s.lumbar_support_mm > 0.0 && !backrest) reject("lumbar_support_mm", "needs a backrest");
  const int n = static_cast<int>(names.size());
  if (s.maxeval * n > kMaxDesignEvaluations)
    reject("maxeval",
           fmt::format("{} per variable x {} variables = {} evaluations; a result carries at most {}",
                       s.maxeval, n, s.maxeval * n, kMaxDesignEvaluations));
  const auto bounds = parse_bounds(s);
  for (const auto& [name, b] : bounds) {
    if (!seen.contains(name)) reject("bounds", fmt::format("'{}' is not in vary ({})", name, s.vary));
    const DesignVariableRow& row = *row_named(name);
    const auto [lo, hi] = field_limits(row.key);
    if (b.first < lo || b.second > hi)
      reject("bounds", fmt::format("{}={:g}:{:g} is outside the limits of {} ({:g}..{:g} {})", name, b.first,
                                   b.second, row.key, lo, hi, row.unit));
  }
  if (bounds.contains("angle") &&
      (s.angle_min_deg != JobSpec{}.angle_min_deg || s.angle_max_deg != JobSpec{}.angle_max_deg))
    reject("bounds", "the angle's bounds are given twice (--range and --bounds angle=): give one");
  for (const auto& name : names) {
    const DesignVariableRow& row = *row_named(name);
    const auto b = bounds.contains(name) ? bounds.at(name) : row.range(s);
    if (xtol_of(row, s, b.first, b.second) >= b.second - b.first)
      reject("bounds", fmt::format("the range of {} ({:g}..{:g} {}) must be wider than its tolerance", name,
                                   b.first, b.second, row.unit));
  }
  if (!trim(s.pareto).empty()) {
    const auto t = split(s.pareto, ',');
    const std::set<std::string> terms{"stht", "pressure"};
    if (t.size() != 2 || !terms.contains(t[0]) || !terms.contains(t[1]) || t[0] == t[1])
      reject("pareto", fmt::format("'{}' must name two different terms of stht, pressure", s.pareto));
    if (s.model != Model::fe) reject("pareto", "needs model fe (a lumped model has no disc pressure)");
  } else if (s.pareto_points != JobSpec{}.pareto_points) {
    reject("pareto_points", "applies with pareto only");
  }
}

optimizer::DesignSpace design_space(const JobSpec& s) {
  const auto names = varied_names(s);
  const auto bounds = parse_bounds(s);
  optimizer::DesignSpace space;
  for (const DesignVariableRow* row : space_rows(s)) {
    const std::string name(row->name);
    optimizer::DesignVariable v{name, std::string(row->unit), 0.0, false, 0.0, 0.0, 0.0};
    if (is_varied(names, name)) {
      const auto b = bounds.contains(name) ? bounds.at(name) : row->range(s);
      v.varied = true;
      v.lower = b.first;
      v.upper = b.second;
      v.xtol = xtol_of(*row, s, b.first, b.second);
      // The start of a local-only search: the job's value, else the middle of the range.
      v.value = std::clamp(row->get(s).value_or(0.5 * (b.first + b.second)), v.lower, v.upper);
    } else {
      v.value = *row->get(s);
    }
    space.add(std::move(v));
  }
  return space;
}

std::vector<optimizer::DesignConstraint> design_constraints(const JobSpec& spec,
                                                            const optimizer::DesignSpace& space) {
  // The trunk-thigh angle needs the backrest's angle: a design space without it has no such constraint,
  // and one that varies neither angle leaves the seat's geometry as the user chose it.
  const auto names = varied_names(spec);
  if (!space.has("back") || (!is_varied(names, "angle") && !is_varied(names, "back"))) return {};
  return trunk_thigh_constraints(space, comfortable_trunk_thigh_range());
}

JobResult run_design_job(const JobSpec& spec, const ProgressFn& progress, const std::atomic<bool>* cancel) {
  validate(spec);
  const auto t0 = std::chrono::steady_clock::now();
  const optimizer::DesignSpace space = design_space(spec);
  const std::size_t angle = space.index("angle");

  DesignEvaluator evaluator(spec, cancel);
  optimizer::Objective objective(
      optimizer::Weights{spec.weight_stht, spec.weight_pressure, spec.weight_head_aw, spec.weight_head_vdv},
      optimizer::DiscSelection{spec.disc});
  optimizer::DesignOptions options;
  options.algorithm = spec.algorithm;
  options.maxeval_per_variable = spec.maxeval;
  options.constraints = design_constraints(spec, space);
  options.cancel = cancel;
  if (progress)
    options.progress = [&progress, angle](const optimizer::Progress& p) {
      progress(Progress{p.evaluations, p.budget, p.best_x.empty() ? 0.0 : p.best_x.at(angle),
                        p.best_objective, p.phase});
    };

  optimizer::EvaluationCache cache;
  optimizer::DesignResult r;
  std::optional<optimizer::ParetoResult> front;
  try {
    r = optimizer::optimize_design(evaluator, objective, space, options, &cache);
    if (!trim(spec.pareto).empty()) {
      optimizer::ParetoOptions po;
      std::tie(po.first, po.second) = pareto_terms(spec);
      po.points = spec.pareto_points;
      po.design = options;
      // The front's sub-problems key their cache by unit coordinates; the 1-D driver keys by the angle.
      optimizer::EvaluationCache own;
      front = optimizer::pareto_front(evaluator, objective, space, po, r.one_dimensional ? &own : &cache);
    }
  } catch (const optimizer::Cancelled& e) {
    throw JobCancelled(e.what());
  } catch (const optimizer::EvaluationError& e) {
    throw std::runtime_error(e.what());
  }

  JobResult out;
  const auto& o = r.optimum.record;
  out.optimal_angle_deg = r.x.at(angle);
  out.objective = o.objective;
  out.stht_term = o.value.term(optimizer::StandardTerm::stht).contribution;
  out.pressure_term = o.value.term(optimizer::StandardTerm::pressure).contribution;
  out.stht_peak = r.metrics.stht_peak;
  out.stht_peak_frequency_hz = r.metrics.stht_peak_frequency_hz;
  out.disc_pressure_max_mpa = value_or_nan(o.disc_pressure_max_mpa);
  out.disc_pressure_level = o.disc_pressure_level;
  out.disc_selection = spec.disc;
  out.frequencies_hz = r.metrics.frequencies_hz;
  out.stht_frequency_hz = r.metrics.stht_frequency_hz;
  out.stht = r.metrics.stht;
  for (const auto& e : r.evaluations)
    out.evaluations.push_back({e.x().at(angle), e.record.objective, value_or_nan(e.record.stht_peak),
                               value_or_nan(e.record.disc_pressure_max_mpa), e.record.disc_pressure_level,
                               value_or_nan(e.record.value.term(optimizer::StandardTerm::head_aw).value),
                               value_or_nan(e.record.value.term(optimizer::StandardTerm::head_vdv).value),
                               e.x()});
  // The 1-D driver locates the bands' edges; in n-D a band is only the bounding box of the points in it.
  if (r.one_dimensional)
    for (const auto& b : r.bands)
      out.flat_bands.push_back({b.label(), b.lo.at(angle), b.hi.at(angle), b.located});
  for (std::size_t i = 0; i < space.size(); ++i) {
    const auto& v = space.variables()[i];
    out.design.push_back({v.name, std::string(space_rows(spec).at(i)->key), v.unit, r.x[i], v.varied, v.lower,
                          v.upper, r.at_bound.at(i)});
    if (r.at_bound.at(i))
      out.warnings.push_back(
          fmt::format("the optimum {} = {:.4g} {} lies on a bound of its range [{:g}, {:g}]: J still falls "
                      "towards it, so "
                      "the best design may lie beyond the range",
                      v.name, r.x[i], v.unit, v.lower, v.upper));
  }
  out.on_bound = r.on_bound;
  for (const auto& c : r.optimum.constraints) out.constraints.push_back({c.name, c.value, c.satisfied});
  out.warnings.insert(out.warnings.end(), r.warnings.begin(), r.warnings.end());
  std::string stop = r.stop_reason;
  if (front) {
    out.pareto_terms = {pareto_terms(spec).first, pareto_terms(spec).second};
    for (const auto& p : front->front) out.pareto.push_back({p.x, p.first, p.second, p.subproblem});
    for (const auto& p : front->dominated)
      out.pareto_removed.push_back({p.x, p.first, p.second, p.subproblem});
    out.warnings.insert(out.warnings.end(), front->warnings.begin(), front->warnings.end());
    stop += fmt::format("; Pareto front ({}): {} design(s) from {} sub-problem(s), {} solve(s)",
                        front->method, front->front.size(), spec.pareto_points, front->evaluation_count);
  }
  out.nlopt_result = r.nlopt_result;
  for (const auto& w : out.warnings) out.message += "warning: " + w + "; ";
  out.message += stop;
  out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace seatpan::app
