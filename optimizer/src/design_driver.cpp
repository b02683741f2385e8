#include "seatpan/optimizer/design_driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "nlopt_phase.hpp"
#include "seatpan/optimizer/algorithm.hpp"
#include "seatpan/optimizer/band.hpp"
#include "seatpan/optimizer/errors.hpp"
#include "seatpan/optimizer/session.hpp"

namespace seatpan::optimizer {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A term bound counts as satisfied within this relative margin (COBYLA's constraint tolerance too): the
// ε of a Pareto point is itself a computed metric, and round-off must not make its own design infeasible.
constexpr double kTermBoundRtol = 1e-9;

double term_bound_tolerance(const TermBound& b) {
  return kTermBoundRtol * std::max(std::fabs(b.max), 1e-300);
}

// The model behind the search's coordinates: unit coordinates of the varied variables (n-D) or the one
// varied variable's own value (1-D), always handing the evaluator the full design vector.
class SpaceEvaluator final : public Evaluator {
 public:
  SpaceEvaluator(Evaluator& inner, const DesignSpace& space, bool unit)
      : inner_(inner), space_(space), unit_(unit), varied_(space.varied()) {}
  std::vector<double> full(const std::vector<double>& c) const {
    if (unit_) return space_.full(c);
    std::vector<double> x;
    for (const auto& v : space_.variables()) x.push_back(v.value);
    x[varied_.at(0)] = c.at(0);
    return x;
  }
  Metrics evaluate(const DesignPoint& p) override {
    const auto x = full(p.x);
    try {
      return inner_.evaluate(DesignPoint{x});
    } catch (const std::exception& e) {
      last_failure_ = fmt::format("{}: {}", space_.describe(x), e.what());
      throw;
    }
  }
  std::string name() const override { return inner_.name(); }
  const std::string& last_failure() const { return last_failure_; }

 private:
  Evaluator& inner_;
  const DesignSpace& space_;
  bool unit_;
  std::vector<std::size_t> varied_;
  std::string last_failure_;
};

void validate(const Objective& objective, const DesignSpace& space, const DesignOptions& o) {
  if (space.varied_count() == 0) throw std::invalid_argument("optimize_design: no variable is varied");
  if (o.maxeval_per_variable < 1)
    throw std::invalid_argument(
        fmt::format("optimize_design: maxeval_per_variable must be >= 1, got {}", o.maxeval_per_variable));
  if (!(o.global_share > 0.0 && o.global_share < 1.0))
    throw std::invalid_argument(
        fmt::format("optimize_design: global_share must be in (0, 1), got {}", o.global_share));
  for (const auto& c : o.constraints) check_constraint(c);
  for (const auto& b : o.term_bounds) {
    const auto& terms = objective.terms();
    if (std::none_of(terms.begin(), terms.end(), [&](const Term& t) { return t.name == b.term; })) {
      std::string names;
      for (const auto& t : terms) names += (names.empty() ? "" : ", ") + t.name;
      throw std::invalid_argument(fmt::format(
          "optimize_design: term bound on '{}': no such term (the objective has {})", b.term, names));
    }
    if (!std::isfinite(b.max))
      throw std::invalid_argument(fmt::format("optimize_design: term bound on '{}' must be finite", b.term));
  }
  for (double r : o.band_rtol)
    if (!(std::isfinite(r) && r >= 0.0 && r < 1.0))
      throw std::invalid_argument(
          fmt::format("optimize_design: band_rtol values must be within [0, 1), got {}", r));
}

// The strategy, and for a constrained problem the check that its algorithms honour constraints.
Strategy design_strategy(const std::string& name, bool constrained) {
  if (constrained && name == "default") return {name, "GN_ORIG_DIRECT_L", "LN_COBYLA"};
  Strategy s = parse_strategy(name);
  if (constrained) {
    const bool global_ok = s.global.empty() || s.global == "GN_ORIG_DIRECT" || s.global == "GN_ORIG_DIRECT_L";
    const bool local_ok = s.local.empty() || s.local == "LN_COBYLA";
    if (!global_ok || !local_ok)
      throw std::invalid_argument(
          fmt::format("optimize_design: algorithm '{}' ignores constraints; with constraints use default "
                      "(GN_ORIG_DIRECT_L+LN_COBYLA), GN_ORIG_DIRECT, GN_ORIG_DIRECT_L, LN_COBYLA or a "
                      "GLOBAL+LOCAL pair of them",
                      name));
  }
  return s;
}

}  // namespace

std::vector<ConstraintValue> constraint_values(const std::vector<DesignConstraint>& constraints,
                                               const std::vector<TermBound>& bounds,
                                               const EvaluationRecord& record) {
  std::vector<ConstraintValue> out;
  for (const auto& c : constraints) {
    const double g = c.g(record.x);
    out.push_back({c.name, g, g <= c.tolerance});
  }
  for (const auto& b : bounds) {
    const TermValue& t = record.value.term(b.term);
    if (!t.value)
      throw std::invalid_argument(
          fmt::format("term bound on '{}': the model does not provide this metric", b.term));
    const double g = *t.value - b.max;
    out.push_back({fmt::format("{} <= {:.6g}", b.term, b.max), g, g <= term_bound_tolerance(b)});
  }
  return out;
}

namespace {

bool feasible(const std::vector<ConstraintValue>& v) {
  return std::all_of(v.begin(), v.end(), [](const ConstraintValue& c) { return c.satisfied; });
}

DesignResult from_1d(const OptimizeResult& r, const SpaceEvaluator& space_eval) {
  DesignResult out;
  out.one_dimensional = true;
  out.x = space_eval.full(r.x);
  for (const auto& e : r.evaluations) {
    DesignEvaluation d{e, {}, true};
    d.record.x = space_eval.full(e.x);
    out.evaluations.push_back(std::move(d));
  }
  out.optimum = {r.optimum, {}, true};
  out.optimum.record.x = out.x;
  out.metrics = r.metrics;
  out.evaluation_count = r.evaluation_count;
  out.cache_hits = r.cache_hits;
  out.budget = r.budget;
  out.search_points = r.search_points;
  out.strategy = r.strategy;
  out.nlopt_result = r.nlopt_result;
  out.stop_reason = r.stop_reason;
  out.phases = r.phases;
  for (FlatBand b : r.bands) {
    b.lo = space_eval.full(b.lo);
    b.hi = space_eval.full(b.hi);
    if (!b.lo_outer.empty()) b.lo_outer = space_eval.full(b.lo_outer);
    if (!b.hi_outer.empty()) b.hi_outer = space_eval.full(b.hi_outer);
    out.bands.push_back(std::move(b));
  }
  out.on_bound = r.on_bound;
  out.warnings = r.warnings;
  out.elapsed_s = r.elapsed_s;
  return out;
}

}  // namespace

DesignResult optimize_design(Evaluator& evaluator, Objective& objective, const DesignSpace& space,
                             const DesignOptions& options, EvaluationCache* cache) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(objective, space, options);
  const auto varied = space.varied();
  const std::size_t n = varied.size();
  const bool constrained = !options.constraints.empty() || !options.term_bounds.empty();

  if (n == 1 && !constrained && options.line_search_1d) {
    // Exactly today's 1-D search (driver.hpp), in the variable's own units.
    const DesignVariable& v = space.variables()[varied[0]];
    SpaceEvaluator line(evaluator, space, false);
    OptimizeOptions o;
    o.lower = {v.lower};
    o.upper = {v.upper};
    o.algorithm = options.algorithm;
    o.xtol = v.xtol;
    o.maxeval = options.maxeval_per_variable;
    o.band_rtol = options.band_rtol;
    o.cancel = options.cancel;
    if (options.progress)
      o.progress = [&](const Progress& p) {
        options.progress(Progress{p.evaluations, p.budget, line.full(p.best_x), p.best_objective, p.phase});
      };
    DesignResult out = from_1d(optimize(line, objective, o, cache), line);
    out.global_algorithm = parse_strategy(options.algorithm).global;
    out.local_algorithm = parse_strategy(options.algorithm).local;
    out.at_bound.assign(space.size(), false);
    out.at_bound[varied[0]] = out.on_bound;
    return out;
  }

  const Strategy strategy = design_strategy(options.algorithm, constrained);
  SpaceEvaluator unit_eval(evaluator, space, true);
  const int budget = options.maxeval_per_variable * static_cast<int>(n);

  // Feasibility of a logged point (unit coordinates → the full design for the design constraints).
  auto values_of = [&](const EvaluationRecord& r) {
    EvaluationRecord full = r;
    full.x = space.full(r.x);
    return constraint_values(options.constraints, options.term_bounds, full);
  };
  auto best_feasible = [&](const std::vector<EvaluationRecord>& log) -> const EvaluationRecord* {
    const EvaluationRecord* best = nullptr;
    for (const auto& r : log) {
      if (!feasible(values_of(r))) continue;
      if (!best || r.objective < best->objective || (r.objective == best->objective && r.x < best->x))
        best = &r;
    }
    return best;
  };

  const EvaluationSession* watched = nullptr;
  ProgressFn session_progress;
  if (options.progress)
    session_progress = [&](const Progress& p) {
      const EvaluationRecord* b = watched ? best_feasible(watched->log()) : nullptr;
      if (!b) return;  // nothing feasible yet: no best design to show
      options.progress(Progress{p.evaluations, p.budget, space.full(b->x), b->objective, p.phase});
    };
  EvaluationSession session(unit_eval, objective, cache, budget, session_progress, options.cancel);
  watched = &session;

  DesignResult out;
  out.strategy = strategy.name;
  out.global_algorithm = strategy.global;
  out.local_algorithm = strategy.local;
  out.budget = budget;

  const std::vector<double> lo(n, 0.0), hi(n, 1.0);
  const std::vector<double> xtol_u = space.unit_xtol();
  std::vector<double> polish_xtol = xtol_u;
  // NLopt's xtol is a step-size test, not an error bound: stop at a tenth of it (as the 1-D driver does
  // in n-D, driver.cpp) so that the error itself ends up below xtol.
  for (double& t : polish_xtol) t *= 0.1;

  detail::PhaseHooks global_hooks;
  global_hooks.xtol_abs = xtol_u;
  if (constrained)
    global_hooks.objective = [&](EvaluationSession& s, const std::vector<double>& u) -> double {
      const auto x = space.full(u);
      for (const auto& c : options.constraints)
        if (c.g(x) > c.tolerance) return kNaN;  // infeasible design: no model evaluation
      const EvaluationRecord& r = s.evaluate(u);
      return feasible(values_of(r)) ? r.objective : kNaN;
    };
  detail::PhaseHooks local_hooks;
  local_hooks.xtol_abs = polish_xtol;
  for (const auto& c : options.constraints) {
    local_hooks.constraints.push_back(
        [&space, &c](EvaluationSession&, const std::vector<double>& u) { return c.g(space.full(u)); });
    local_hooks.tolerances.push_back(c.tolerance);
  }
  for (const auto& b : options.term_bounds) {
    local_hooks.constraints.push_back([&b](EvaluationSession& s, const std::vector<double>& u) {
      const TermValue& t = s.evaluate(u).value.term(b.term);
      if (!t.value)
        throw std::invalid_argument(
            fmt::format("term bound on '{}': the model does not provide this metric", b.term));
      return *t.value - b.max;
    });
    local_hooks.tolerances.push_back(term_bound_tolerance(b));
  }

  // COBYLA approaches an active constraint from both sides, and its last feasible point can lie a step
  // short of the boundary. Bisect the segment from the best feasible point to the best infeasible one
  // with a lower J until it is shorter than a tenth of every variable's xtol (or J stops falling).
  auto boundary_phase = [&](EvaluationSession& s) {
    PhaseReport rep{"boundary", "bisection", "XTOL_REACHED", "", 0, 0};
    s.set_phase("boundary");
    const int before = s.points();
    const EvaluationRecord* f = best_feasible(s.log());
    const EvaluationRecord* in = nullptr;
    for (const auto& r : s.log())
      if (f && r.objective < f->objective && !feasible(values_of(r)) &&
          (!in || r.objective < in->objective || (r.objective == in->objective && r.x < in->x)))
        in = &r;
    if (!f || !in) {
      rep.stop_reason = "no infeasible point below the best feasible J: nothing to bisect";
      return rep;
    }
    std::vector<double> uf = f->x, ui = in->x;
    double jf = f->objective;
    auto short_enough = [&] {
      for (std::size_t i = 0; i < n; ++i)
        if (std::fabs(uf[i] - ui[i]) > polish_xtol[i]) return false;
      return true;
    };
    rep.stop_reason = "segment to the constraint boundary shorter than a tenth of xtol";
    while (!short_enough()) {
      if (s.remaining() <= 0) {
        rep.nlopt_result = "MAXEVAL_REACHED";
        rep.stop_reason = "evaluation budget used up while bisecting towards the constraint boundary";
        break;
      }
      std::vector<double> m(n);
      for (std::size_t i = 0; i < n; ++i) m[i] = 0.5 * (uf[i] + ui[i]);
      ++rep.calls;
      const auto x = space.full(m);
      bool design_ok = true;
      for (const auto& c : options.constraints) design_ok = design_ok && c.g(x) <= c.tolerance;
      if (!design_ok) {  // infeasible by design: known without the model
        ui = m;
        continue;
      }
      const EvaluationRecord& r = s.evaluate(m);
      if (!feasible(values_of(r))) {
        ui = m;
      } else if (r.objective <= jf) {
        uf = m;
        jf = r.objective;
      } else {
        rep.stop_reason = "J rose on the segment to the constraint boundary";
        break;
      }
    }
    rep.evaluations = s.points() - before;
    return rep;
  };

  try {
    if (!strategy.global.empty()) {
      const int g = strategy.local.empty()
                        ? budget
                        : std::clamp(static_cast<int>(std::lround(options.global_share * budget)), 1, budget);
      const std::vector<double> centre(n, 0.5);
      out.phases.push_back(detail::run_nlopt_phase(
          session, {"global", strategy.global, lo, hi, centre, std::nullopt, xtol_u.front(), g},
          &global_hooks));
    }
    if (!strategy.local.empty() && session.remaining() > 0) {
      std::vector<double> x0(n), step(n);
      const EvaluationRecord* best = session.log().empty() ? nullptr : best_feasible(session.log());
      if (best) {
        x0 = best->x;
      } else {
        // Local-only, or the global phase found nothing feasible: the variables' start values.
        x0 = space.unit([&] {
          std::vector<double> x;
          for (const auto& v : space.variables()) x.push_back(v.value);
          return x;
        }());
      }
      for (std::size_t i = 0; i < n; ++i) {
        // The polish must be able to travel along a valley (a cell-sized first step shrinks below xtol
        // long before it gets anywhere, driver.cpp), and BOBYQA needs the box two steps wide.
        double side = 1.0;
        if (best && !strategy.global.empty()) {
          double below = 0.0, above = 1.0;
          for (const auto& r : session.log()) {
            if (r.x[i] < x0[i] && r.x[i] > below) below = r.x[i];
            if (r.x[i] > x0[i] && r.x[i] < above) above = r.x[i];
          }
          side = std::max(x0[i] - below, above - x0[i]);
        }
        step[i] = std::clamp(0.5 * side, 0.1, 0.25);
      }
      out.phases.push_back(detail::run_nlopt_phase(
          session, {"local", strategy.local, lo, hi, x0, step, polish_xtol.front(), session.remaining()},
          &local_hooks));
    }
    if (constrained && session.remaining() > 0) out.phases.push_back(boundary_phase(session));
  } catch (const EvaluationError& e) {
    const std::string& why = unit_eval.last_failure();
    throw EvaluationError(why.empty() ? std::string(e.what())
                                      : fmt::format("evaluator '{}' failed at {}", evaluator.name(), why),
                          e.point.size() == n ? space.full(e.point) : e.point);
  }
  out.search_points = session.points();

  const EvaluationRecord* best = best_feasible(session.log());
  if (!best) {
    std::string names;
    for (const auto& c : options.constraints) names += (names.empty() ? "" : "; ") + c.name;
    for (const auto& b : options.term_bounds)
      names += fmt::format("{}{} <= {:.6g}", names.empty() ? "" : "; ", b.term, b.max);
    throw std::runtime_error(
        fmt::format("optimize_design: none of the {} evaluated design(s) satisfies the constraints ({})",
                    session.points(), names));
  }
  std::vector<EvaluationRecord> feasible_log;
  for (const auto& r : session.log()) {
    DesignEvaluation d{r, values_of(r), true};
    d.feasible = feasible(d.constraints);
    d.record.x = space.full(r.x);
    if (d.feasible) feasible_log.push_back(d.record);
    out.evaluations.push_back(std::move(d));
  }
  out.optimum = {*best, values_of(*best), true};
  out.optimum.record.x = space.full(best->x);
  out.x = out.optimum.record.x;
  if (const Metrics* m = session.cache().find(best->x)) out.metrics = *m;
  for (double rtol : options.band_rtol) {
    const Band b = find_band(feasible_log, rtol);
    out.bands.push_back({rtol, b.lo, b.hi, {}, {}, false});
  }
  out.at_bound.assign(space.size(), false);
  for (std::size_t i : varied) {
    const DesignVariable& v = space.variables()[i];
    const double slack = v.xtol * (1.0 + 1e-9);
    out.at_bound[i] = out.x[i] - v.lower <= slack || v.upper - out.x[i] <= slack;
    out.on_bound = out.on_bound || out.at_bound[i];
  }
  out.evaluation_count = session.new_evaluations();
  out.cache_hits = session.cache_hits();
  for (auto it = out.phases.rbegin(); it != out.phases.rend(); ++it)
    if (!it->nlopt_result.empty()) {
      out.nlopt_result = it->nlopt_result;
      break;
    }
  if (out.nlopt_result.empty()) out.nlopt_result = "NONE";
  for (const auto& p : out.phases)
    out.stop_reason += fmt::format("{}{} ({}): {}", out.stop_reason.empty() ? "" : "; ", p.phase, p.algorithm,
                                   p.stop_reason);
  if (!out.phases.empty() && out.phases.back().nlopt_result == "MAXEVAL_REACHED")
    out.warnings.push_back(
        fmt::format("the {} phase used up the budget ({} evaluation(s), {} per variable) before its step "
                    "fell below xtol: "
                    "the optimum is known less well than xtol",
                    out.phases.back().phase, budget, options.maxeval_per_variable));
  out.warnings.insert(out.warnings.begin(), objective.warnings().begin(), objective.warnings().end());
  out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options.progress)
    options.progress(Progress{out.evaluation_count, out.budget, out.x, out.optimum.record.objective, "done"});
  return out;
}

}  // namespace seatpan::optimizer
