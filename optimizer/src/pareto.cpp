#include "seatpan/optimizer/pareto.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

namespace seatpan::optimizer {

bool dominates(const ParetoPoint& a, const ParetoPoint& b) {
  return a.first <= b.first && a.second <= b.second && (a.first < b.first || a.second < b.second);
}

void split_dominated(std::vector<ParetoPoint> points, std::vector<ParetoPoint>& front,
                     std::vector<ParetoPoint>& removed) {
  front.clear();
  removed.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool out = false;
    for (std::size_t j = 0; j < points.size() && !out; ++j) {
      if (j == i) continue;
      const bool equal = points[j].first == points[i].first && points[j].second == points[i].second;
      out = dominates(points[j], points[i]) || (equal && j < i);
    }
    (out ? removed : front).push_back(points[i]);
  }
  std::stable_sort(front.begin(), front.end(), [](const ParetoPoint& a, const ParetoPoint& b) {
    return a.first != b.first ? a.first < b.first : a.second < b.second;
  });
}

namespace {

std::size_t term_index(const Objective& o, const std::string& name) {
  std::string names;
  for (std::size_t k = 0; k < o.terms().size(); ++k) {
    if (o.terms()[k].name == name) return k;
    names += (k ? ", " : "") + o.terms()[k].name;
  }
  throw std::invalid_argument(fmt::format("pareto: no term '{}' (the objective has {})", name, names));
}

}  // namespace

ParetoResult pareto_front(Evaluator& evaluator, const Objective& prototype, const DesignSpace& space,
                          const ParetoOptions& options, EvaluationCache* cache) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t i1 = term_index(prototype, options.first), i2 = term_index(prototype, options.second);
  if (i1 == i2)
    throw std::invalid_argument(
        fmt::format("pareto: the two terms must differ, got '{}' twice", options.first));
  if (options.points < 2)
    throw std::invalid_argument(fmt::format("pareto: points must be >= 2, got {}", options.points));
  for (const auto& b : options.design.term_bounds)
    if (b.term == options.second)
      throw std::invalid_argument(
          fmt::format("pareto: a term bound on '{}' would clash with the front's own bounds", b.term));

  EvaluationCache own;
  EvaluationCache* shared = cache ? cache : &own;
  ParetoResult out;
  out.method = options.method == ParetoMethod::epsilon ? "epsilon" : "weighted-sum";
  const int total = options.points;
  int index = 0;

  auto solve = [&](std::vector<double> weights, std::vector<TermBound> bounds, std::string label) {
    ++index;
    Objective objective = prototype.reweighted(weights);
    DesignOptions d = options.design;
    d.line_search_1d = false;  // one cache, one coordinate system for every sub-problem
    d.term_bounds.insert(d.term_bounds.end(), bounds.begin(), bounds.end());
    if (options.design.progress)
      d.progress = [&, k = index](const Progress& p) {
        Progress q = p;
        q.phase = fmt::format("pareto {}/{} {}", k, total, p.phase);
        options.design.progress(q);
      };
    const DesignResult r = optimize_design(evaluator, objective, space, d, shared);
    ParetoPoint pt;
    pt.x = r.x;
    pt.terms = r.optimum.record.value.terms;
    const auto& t1 = pt.terms.at(i1);
    const auto& t2 = pt.terms.at(i2);
    if (!t1.value || !t2.value)
      throw std::invalid_argument(fmt::format("pareto: the model does not provide term '{}'",
                                              !t1.value ? options.first : options.second));
    pt.first = *t1.value;
    pt.second = *t2.value;
    pt.subproblem = std::move(label);
    pt.evaluations = r.evaluation_count;
    pt.on_bound = r.on_bound;
    out.evaluation_count += r.evaluation_count;
    out.cache_hits += r.cache_hits;
    for (const auto& w : r.warnings) out.warnings.push_back(fmt::format("{}: {}", pt.subproblem, w));
    return pt;
  };
  auto weights_of = [&](double w1, double w2) {
    std::vector<double> w(prototype.terms().size(), 0.0);
    w[i1] = w1;
    w[i2] = w2;
    return w;
  };

  std::vector<ParetoPoint> points;
  const ParetoPoint a = solve(weights_of(1.0, 0.0), {}, "min " + options.first);
  const ParetoPoint b = solve(weights_of(0.0, 1.0), {}, "min " + options.second);
  points.push_back(a);
  for (int k = 1; k + 1 < total; ++k) {
    const double t = static_cast<double>(k) / (total - 1);
    if (options.method == ParetoMethod::epsilon) {
      const double eps = a.second - t * (a.second - b.second);
      points.push_back(solve(weights_of(1.0, 0.0), {{options.second, eps}},
                             fmt::format("min {} s.t. {} <= {:.6g}", options.first, options.second, eps)));
    } else {
      points.push_back(solve(weights_of(1.0 - t, t), {}, fmt::format("weights {:g}, {:g}", 1.0 - t, t)));
    }
  }
  points.push_back(b);

  split_dominated(std::move(points), out.front, out.dominated);
  if (!out.dominated.empty()) {
    std::string which;
    for (const auto& p : out.dominated)
      which += fmt::format("{}{} ({} {:.6g}, {} {:.6g})", which.empty() ? "" : "; ", p.subproblem,
                           options.first, p.first, options.second, p.second);
    out.warnings.push_back(
        fmt::format("{} of {} sub-problem optima removed from the front as dominated or "
                    "duplicate: {}",
                    out.dominated.size(), total, which));
  }
  out.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace seatpan::optimizer
