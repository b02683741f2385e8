#include "seatpan/optimizer/driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "nlopt_phase.hpp"
#include "refine.hpp"
#include "seatpan/optimizer/algorithm.hpp"
#include "seatpan/optimizer/errors.hpp"

namespace seatpan::optimizer {
namespace {

void check_inside(const std::vector<double>& x, const OptimizeOptions& o, const char* field) {
  if (x.size() != o.lower.size())
    throw std::invalid_argument(fmt::format("optimize: {} has {} coordinate(s), the bounds have {}", field,
                                            x.size(), o.lower.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || x[i] < o.lower[i] || x[i] > o.upper[i])
      throw std::invalid_argument(
          fmt::format("optimize: {} {} is outside the bounds [{}, {}] in coordinate {}", field,
                      format_point(x), o.lower[i], o.upper[i], i));
}

void validate(const OptimizeOptions& o) {
  if (o.lower.empty() || o.lower.size() != o.upper.size())
    throw std::invalid_argument(
        fmt::format("optimize: bounds need the same number (>= 1) of lower ({}) and upper ({}) values",
                    o.lower.size(), o.upper.size()));
  for (std::size_t i = 0; i < o.lower.size(); ++i)
    if (!std::isfinite(o.lower[i]) || !std::isfinite(o.upper[i]) || !(o.lower[i] < o.upper[i]))
      throw std::invalid_argument(
          fmt::format("optimize: range of coordinate {} must be finite with lower < upper, got [{}, {}]", i,
                      o.lower[i], o.upper[i]));
  if (!(std::isfinite(o.xtol) && o.xtol > 0.0))
    throw std::invalid_argument(fmt::format("optimize: xtol must be finite and > 0, got {}", o.xtol));
  if (o.maxeval < 1)
    throw std::invalid_argument(fmt::format("optimize: maxeval must be >= 1, got {}", o.maxeval));
  if (!(std::isfinite(o.plateau_rtol) && o.plateau_rtol >= 0.0))
    throw std::invalid_argument(
        fmt::format("optimize: plateau_rtol must be finite and >= 0, got {}", o.plateau_rtol));
  if (o.start) check_inside(*o.start, o, "start");
  for (double r : o.band_rtol)
    if (!(std::isfinite(r) && r >= 0.0 && r < 1.0))
      throw std::invalid_argument(fmt::format("optimize: band_rtol values must be within [0, 1), got {}", r));
  if (o.band_maxeval < 0)
    throw std::invalid_argument(fmt::format("optimize: band_maxeval must be >= 0, got {}", o.band_maxeval));
}

// Where the local phase starts and how far it may go. Per coordinate, the nearest evaluated values
// either side of the best point (or the bounds) span the cell DIRECT left around it. In 1-D that cell
// is a bracket (the minimum lies inside if J is unimodal between the samples), so BOBYQA is confined
// to it; in n-D the cell is no bracket (a curved valley leaves it), so only the initial step uses it.
detail::NloptPhase local_after_global(const EvaluationSession& s, const OptimizeOptions& o,
                                      const std::string& alg, int budget) {
  const auto& best = s.best().x;
  const std::size_t n = best.size();
  detail::NloptPhase ph{"local", alg, o.lower, o.upper, best, std::vector<double>(n), o.xtol, budget};
  std::vector<double> lo = o.lower, hi = o.upper;
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& r : s.log()) {
      const double v = r.x[i];
      if (v < best[i] && v > lo[i]) lo[i] = v;
      if (v > best[i] && v < hi[i]) hi[i] = v;
    }
    const double below = best[i] - lo[i], above = hi[i] - best[i];
    const double side = below > 0.0 && above > 0.0 ? std::min(below, above) : std::max(below, above);
    // BOBYQA needs the box at least two initial steps wide.
    (*ph.initial_step)[i] = std::min(0.5 * side, 0.45 * (hi[i] - lo[i]));
  }
  if (n == 1) {
    ph.lower = lo;
    ph.upper = hi;
  } else {
    // Unconfined, BOBYQA's trust region must be able to travel along a valley: a cell-sized first
    // step shrinks below xtol long before it gets anywhere (seen on Rosenbrock's valley).
    for (std::size_t i = 0; i < n; ++i)
      (*ph.initial_step)[i] = std::max((*ph.initial_step)[i], 0.25 * (o.upper[i] - o.lower[i]));
    // NLopt's xtol is a step-size test, not an error bound, and n-D has no bracket phase to certify
    // the answer: stop at a tenth of it so the error itself ends up below xtol.
    ph.xtol = 0.1 * o.xtol;
  }
  return ph;
}

bool bracketed(const detail::NloptPhase& ph, double xtol) {
  for (std::size_t i = 0; i < ph.x0.size(); ++i)
    if (ph.x0[i] - ph.lower[i] > xtol || ph.upper[i] - ph.x0[i] > xtol) return false;
  return true;
}

std::string join_reasons(const std::vector<PhaseReport>& phases) {
  std::string s;
  for (const auto& p : phases)
    s += fmt::format("{}{} ({}): {}", s.empty() ? "" : "; ", p.phase, p.algorithm, p.stop_reason);
  return s;
}

FlatBand flat_band(const std::vector<EvaluationRecord>& log, double rtol, const OptimizeOptions& o) {
  const Band b = find_band(log, rtol);
  FlatBand f{rtol, b.lo, b.hi, {}, {}, false};
  if (b.lo.size() == 1) {
    const BandEdges e = band_edges(b, log, o.lower[0], o.upper[0]);
    f.lo_outer = {e.lower_outer};
    f.hi_outer = {e.upper_outer};
    f.located = e.lower_gap(b) <= o.xtol && e.upper_gap(b) <= o.xtol;
  }
  return f;
}

}  // namespace

std::string FlatBand::label() const { return fmt::format("{:g}%", 100.0 * rtol); }

OptimizeResult optimize(Evaluator& evaluator, Objective& objective, const OptimizeOptions& options,
                        EvaluationCache* cache) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(options);
  const Strategy strategy = parse_strategy(options.algorithm);
  const std::size_t n = options.lower.size();

  const int band_budget = n == 1 && !options.band_rtol.empty() ? options.band_maxeval : 0;
  EvaluationSession session(evaluator, objective, cache, options.maxeval + band_budget, options.progress,
                            options.cancel);
  session.set_cap(options.maxeval);  // the search; the band phase has its own budget
  OptimizeResult out;
  out.strategy = strategy.name;
  out.budget = options.maxeval + band_budget;

  const int m = options.maxeval;
  if (!strategy.global.empty() && session.remaining() > 0) {
    const int g = strategy.local.empty()
                      ? session.remaining()
                      : std::min(session.remaining(), std::max(1, static_cast<int>(std::lround(0.4 * m))));
    std::vector<double> centre(n);
    for (std::size_t i = 0; i < n; ++i) centre[i] = 0.5 * (options.lower[i] + options.upper[i]);
    out.phases.push_back(detail::run_nlopt_phase(
        session,
        {"global", strategy.global, options.lower, options.upper, centre, std::nullopt, options.xtol, g}));
  }
  if (!strategy.local.empty() && session.remaining() > 0) {
    detail::NloptPhase ph;
    if (strategy.global.empty()) {
      std::vector<double> x0(n), step(n);
      for (std::size_t i = 0; i < n; ++i) {
        x0[i] = options.start ? (*options.start)[i] : 0.5 * (options.lower[i] + options.upper[i]);
        step[i] = 0.25 * (options.upper[i] - options.lower[i]);
      }
      // n-D: a tenth of xtol for the step test, as in local_after_global.
      ph = {"local",
            strategy.local,
            options.lower,
            options.upper,
            x0,
            step,
            n == 1 ? options.xtol : 0.1 * options.xtol,
            session.remaining()};
    } else {
      const int l = std::min(session.remaining(), std::max(1, static_cast<int>(std::lround(0.3 * m))));
      ph = local_after_global(session, options, strategy.local, l);
    }
    if (!strategy.global.empty() && bracketed(ph, options.xtol))
      out.phases.push_back({"local", strategy.local, "",
                            "skipped: the global phase already bracketed the optimum within xtol", 0, 0});
    else
      out.phases.push_back(detail::run_nlopt_phase(session, ph));
  }
  if (options.refine && n == 1)
    detail::refine_1d(session, options.lower[0], options.upper[0], options.xtol, options.plateau_rtol,
                      out.phases);

  out.search_points = session.points();
  session.set_cap(-1);
  if (band_budget > 0)
    detail::locate_bands(session, options.lower[0], options.upper[0], options.xtol, options.band_rtol,
                         band_budget, out.phases);
  out.band_points = session.points() - out.search_points;

  out.plateau = find_band(session.log(), options.plateau_rtol);
  out.optimum = session.log()[reported_point(session.log(), options.plateau_rtol, options.xtol)];
  out.x = out.optimum.x;
  for (std::size_t i = 0; i < n; ++i) {
    // A small allowance for the bound arithmetic: "within xtol" must hold for x = bound ± xtol exactly.
    const double slack = options.xtol * (1.0 + 1e-9);
    out.at_bound.push_back(out.x[i] - options.lower[i] <= slack || options.upper[i] - out.x[i] <= slack);
    out.on_bound = out.on_bound || out.at_bound.back();
  }
  for (double rtol : options.band_rtol) {
    out.bands.push_back(flat_band(session.log(), rtol, options));
    const FlatBand& f = out.bands.back();
    if (n == 1 && !f.located)
      out.warnings.push_back(
          fmt::format("the {} band's edges are known only to lie in [{:.3f}, {:.3f}] and [{:.3f}, {:.3f}] "
                      "deg (band budget "
                      "band_maxeval = {} used up before xtol = {} deg)",
                      f.label(), f.lo_outer[0], f.lo[0], f.hi[0], f.hi_outer[0], band_budget, options.xtol));
  }
  if (const Metrics* mm = session.cache().find(out.x)) out.metrics = *mm;
  if (n == 1) {
    double lo = 0.0, hi = 0.0;
    detail::neighbours_1d(session.log(), out.x[0], options.lower[0], options.upper[0], lo, hi);
    out.bracket_lo = {lo};
    out.bracket_hi = {hi};
  }
  out.evaluations = session.log();
  out.evaluation_count = session.new_evaluations();
  out.cache_hits = session.cache_hits();
  for (auto it = out.phases.rbegin(); it != out.phases.rend(); ++it)
    if (it->phase == "global" || it->phase == "local") {
      if (!it->nlopt_result.empty()) {
        out.nlopt_result = it->nlopt_result;
        break;
      }
    }
  if (out.nlopt_result.empty()) out.nlopt_result = "NONE";
  out.stop_reason = out.phases.empty() ? "no phase ran" : join_reasons(out.phases);
  out.warnings.insert(out.warnings.begin(), objective.warnings().begin(), objective.warnings().end());
  out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (options.progress)
    options.progress(Progress{out.evaluation_count, out.budget, out.x, out.optimum.objective, "done"});
  return out;
}

}  // namespace seatpan::optimizer
