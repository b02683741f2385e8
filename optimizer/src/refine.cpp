#include "refine.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "seatpan/optimizer/band.hpp"

namespace seatpan::optimizer::detail {
namespace {

constexpr double kGolden = 0.3819660112501051;  // (3 - √5) / 2

PhaseReport& report_for(std::vector<PhaseReport>& reports, const std::string& phase, const char* algorithm) {
  for (auto& r : reports)
    if (r.phase == phase) return r;
  reports.push_back({phase, algorithm, "", "", 0, 0});
  return reports.back();
}

struct Step {
  std::string phase;
  std::optional<double> x;  // nullopt: this phase has converged
};

// The next point to evaluate, and for which phase.
Step next_step(const EvaluationSession& session, double lower, double upper, double xtol, double rtol) {
  const auto& log = session.log();
  const Band p = find_band(log, rtol);
  // On a plateau, bisect its edges (an edge with nothing evaluated beyond it: test the bound first).
  if (is_plateau(p, xtol)) return {"plateau", next_edge_probe(p, log, lower, upper, xtol)};
  const double b = session.best().x[0];
  double a = lower, c = upper;
  neighbours_1d(log, b, lower, upper, a, c);
  if (b - a <= xtol && c - b <= xtol) return {"bracket", std::nullopt};
  // Golden section into the larger side keeps the bracket shrinking by ≥ 0.618 per two steps for any
  // unimodal J, kinks included.
  return {"bracket", c - b >= b - a ? b + kGolden * (c - b) : b - kGolden * (b - a)};
}

}  // namespace

void neighbours_1d(const std::vector<EvaluationRecord>& log, double x0, double lower, double upper,
                   double& below, double& above) {
  below = lower;
  above = upper;
  for (const auto& r : log) {
    const double x = r.x[0];
    if (x < x0 && x > below) below = x;
    if (x > x0 && x < above) above = x;
  }
}

void refine_1d(EvaluationSession& session, double lower, double upper, double xtol, double plateau_rtol,
               std::vector<PhaseReport>& reports) {
  while (true) {
    const Step step = next_step(session, lower, upper, xtol, plateau_rtol);
    PhaseReport& r =
        report_for(reports, step.phase, step.phase == "plateau" ? "bisection" : "golden-section");
    if (!step.x) {
      r.nlopt_result = "XTOL_REACHED";
      r.stop_reason =
          step.phase == "plateau"
              ? fmt::format("both edges of the flat interval located within xtol = {} deg", xtol)
              : fmt::format("optimum bracketed by evaluated neighbours within xtol = {} deg", xtol);
      return;
    }
    if (session.remaining() <= 0) {
      r.nlopt_result = "MAXEVAL_REACHED";
      r.stop_reason = fmt::format("evaluation budget (maxeval = {}) used up before reaching xtol = {} deg",
                                  session.capped_budget(), xtol);
      return;
    }
    session.set_phase(step.phase);
    const int before = session.points();
    session.evaluate({*step.x});
    ++r.calls;
    r.evaluations += session.points() - before;
    // A point already logged means the bracket cannot shrink further at the cache's resolution.
    if (session.points() == before) {
      r.nlopt_result = "XTOL_REACHED";
      r.stop_reason = "no new point left to evaluate at the cache resolution";
      return;
    }
  }
}

namespace {

// One edge of one band: the inside end a (evaluated, J <= threshold), the outside end b (evaluated, or an
// unevaluated bound), and the next inside point a2 (inwards of a), when there is one.
struct Edge {
  double a = 0.0, ja = 0.0, b = 0.0, jb = 0.0;
  bool b_evaluated = false;
  bool has_a2 = false;
  double a2 = 0.0, ja2 = 0.0;
  double gap() const { return std::fabs(b - a); }
};

Edge band_edge(const std::vector<EvaluationRecord>& log, const Band& band, bool upper_side, double lower,
               double upper) {
  const BandEdges e = band_edges(band, log, lower, upper);
  Edge edge;
  edge.a = upper_side ? band.hi[0] : band.lo[0];
  edge.b = upper_side ? e.upper_outer : e.lower_outer;
  edge.b_evaluated = upper_side ? e.upper_outer_evaluated : e.lower_outer_evaluated;
  const auto at_b = upper_side ? band.above : band.below;
  for (const auto& r : log) {
    const double x = r.x[0];
    if (x == edge.a) edge.ja = r.objective;
    if (at_b && x == edge.b) edge.jb = r.objective;
    // The nearest evaluated point inwards of a, if it is inside the band too.
    const bool inwards = upper_side ? x < edge.a : x > edge.a;
    if (inwards && r.objective <= band.threshold &&
        (!edge.has_a2 || std::fabs(x - edge.a) < std::fabs(edge.a2 - edge.a))) {
      edge.has_a2 = true;
      edge.a2 = x;
      edge.ja2 = r.objective;
    }
  }
  return edge;
}

// Where to evaluate next on an edge whose gap exceeds xtol. An unevaluated bound first. Otherwise the
// crossing J = threshold of the quadratic through a2, a and b (exact for a parabolic J, and J is smooth
// away from its kinks), else of the chord from a to b (false position), else (`bisect`) the midpoint;
// kept at least 0.45·xtol from both ends, so that an accurate estimate closes the gap to below xtol with
// the next probe, on the other side of the crossing.
double edge_probe(const Edge& e, double threshold, double xtol, bool bisect) {
  if (!e.b_evaluated) return e.b;
  const double h = e.b - e.a;
  auto inside_gap = [&](double t) { return t / h > 0.0 && t / h < 1.0; };
  double t = 0.5 * h;
  if (!bisect) {
    const double f1 = (e.jb - e.ja) / h;  // > 0 in the direction a -> b: jb > threshold >= ja
    bool found = false;
    if (e.has_a2) {
      // Newton form: q(a + t) = ja + f1·t + f2·t·(t - h), f2 the second divided difference.
      const double f2 = (f1 - (e.ja - e.ja2) / (e.a - e.a2)) / (e.b - e.a2);
      const double qa = f2, qb = f1 - f2 * h, qc = e.ja - threshold;
      if (std::fabs(qa) * h * h > 1e-12 * std::fabs(qb * h)) {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0)
          for (double sign : {-1.0, 1.0}) {
            const double root = (-qb + sign * std::sqrt(disc)) / (2.0 * qa);
            if (!found && inside_gap(root)) {
              t = root;
              found = true;
            }
          }
      }
    }
    if (!found) t = (threshold - e.ja) / f1;  // the chord
  }
  const double d = 0.45 * xtol;
  return std::clamp(e.a + t, std::min(e.a, e.b) + d, std::max(e.a, e.b) - d);
}

}  // namespace

void locate_bands(EvaluationSession& session, double lower, double upper, double xtol,
                  const std::vector<double>& rtols, int budget, std::vector<PhaseReport>& reports) {
  PhaseReport r{"band", "secant-bisection", "", "", 0, 0};
  session.set_phase("band");
  const int start = session.points();
  // Per edge (band, side): its gap when it was last probed, and how many probes in a row did not halve
  // it. After two such probes the next one bisects, so every edge at least halves in three probes
  // whatever J's shape. (One probe that does not halve is normal: an estimate on the crossing moves the
  // inside end only, and the next probe, 0.45·xtol beyond, closes the edge.)
  struct History {
    double gap = 0.0;
    int stalls = 0;
  };
  std::map<std::pair<std::size_t, bool>, History> history;
  while (true) {
    // The edge known least well, over every band (ties → the tighter band, then the lower edge).
    std::optional<std::pair<std::size_t, bool>> pick;
    Edge widest;
    double threshold = 0.0;
    for (std::size_t k = 0; k < rtols.size(); ++k) {
      const Band band = find_band(session.log(), rtols[k]);
      for (bool upper_side : {false, true}) {
        const Edge e = band_edge(session.log(), band, upper_side, lower, upper);
        if (e.gap() > xtol && (!pick || e.gap() > widest.gap())) {
          pick = std::pair{k, upper_side};
          widest = e;
          threshold = band.threshold;
        }
      }
    }
    if (!pick) {
      r.nlopt_result = "XTOL_REACHED";
      r.stop_reason = fmt::format("every band edge located within xtol = {} deg", xtol);
      break;
    }
    if (session.points() - start >= budget || session.remaining() <= 0) {
      r.nlopt_result = "MAXEVAL_REACHED";
      r.stop_reason =
          fmt::format("band budget ({} evaluation(s)) used up; the widest band edge is known to {:.3g} deg",
                      budget, widest.gap());
      break;
    }
    History& h = history[*pick];
    if (h.gap > 0.0) h.stalls = widest.gap() > 0.5 * h.gap ? h.stalls + 1 : 0;
    h.gap = widest.gap();
    const bool bisect = h.stalls >= 2;
    const int before = session.points();
    session.evaluate({edge_probe(widest, threshold, xtol, bisect)});
    ++r.calls;
    if (session.points() == before) {
      r.nlopt_result = "XTOL_REACHED";
      r.stop_reason = "no new point left to evaluate at the cache resolution";
      break;
    }
  }
  r.evaluations = session.points() - start;
  reports.push_back(std::move(r));
}

}  // namespace seatpan::optimizer::detail
