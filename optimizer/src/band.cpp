#include "seatpan/optimizer/band.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace seatpan::optimizer {

Band find_band(const std::vector<EvaluationRecord>& log, double rtol) {
  if (log.empty()) throw std::logic_error("find_band: no evaluated points");
  if (!(std::isfinite(rtol) && rtol >= 0.0))
    throw std::invalid_argument("find_band: band tolerance must be finite and >= 0");

  // Best = lowest J, ties → smallest x, the same order EvaluationSession::best() uses.
  std::size_t best = 0;
  for (std::size_t i = 1; i < log.size(); ++i)
    if (log[i].objective < log[best].objective ||
        (log[i].objective == log[best].objective && log[i].x < log[best].x))
      best = i;

  Band b;
  b.rtol = rtol;
  b.best = best;
  b.j_min = log[best].objective;
  b.threshold = b.j_min + (b.j_min == 0.0 ? rtol : rtol * std::fabs(b.j_min));
  auto inside = [&](std::size_t i) { return log[i].objective <= b.threshold; };
  const std::size_t n = log[best].x.size();

  if (n != 1) {
    b.lo = b.hi = log[best].x;
    for (std::size_t i = 0; i < log.size(); ++i) {
      if (!inside(i)) continue;
      ++b.points;
      for (std::size_t d = 0; d < n; ++d) {
        b.lo[d] = std::min(b.lo[d], log[i].x[d]);
        b.hi[d] = std::max(b.hi[d], log[i].x[d]);
      }
    }
    b.lowest = best;
    return b;
  }

  std::vector<std::size_t> order(log.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t c) { return log[a].x[0] < log[c].x[0]; });
  const std::size_t at =
      static_cast<std::size_t>(std::find(order.begin(), order.end(), best) - order.begin());
  std::size_t first = at, last = at;
  while (first > 0 && inside(order[first - 1])) --first;
  while (last + 1 < order.size() && inside(order[last + 1])) ++last;

  b.lo = log[order[first]].x;
  b.hi = log[order[last]].x;
  b.points = last - first + 1;
  b.lowest = order[first];
  if (first > 0) b.below = order[first - 1];
  if (last + 1 < order.size()) b.above = order[last + 1];
  return b;
}

BandEdges band_edges(const Band& band, const std::vector<EvaluationRecord>& log, double lower, double upper) {
  BandEdges e;
  e.lower_outer = band.below ? log[*band.below].x[0] : std::min(lower, band.lo.at(0));
  e.upper_outer = band.above ? log[*band.above].x[0] : std::max(upper, band.hi.at(0));
  e.lower_outer_evaluated = band.below.has_value();
  e.upper_outer_evaluated = band.above.has_value();
  return e;
}

std::optional<double> next_edge_probe(const Band& band, const std::vector<EvaluationRecord>& log,
                                      double lower, double upper, double xtol, double* gap) {
  const BandEdges e = band_edges(band, log, lower, upper);
  const double lo_gap = e.lower_gap(band), hi_gap = e.upper_gap(band);
  if (lo_gap <= xtol && hi_gap <= xtol) return std::nullopt;
  // The less well known edge first; ties → the lower edge (deterministic).
  const bool lower_edge = lo_gap >= hi_gap;
  if (gap) *gap = lower_edge ? lo_gap : hi_gap;
  if (lower_edge) return e.lower_outer_evaluated ? 0.5 * (band.lo[0] + e.lower_outer) : e.lower_outer;
  return e.upper_outer_evaluated ? 0.5 * (band.hi[0] + e.upper_outer) : e.upper_outer;
}

bool is_plateau(const Band& plateau, double min_width) {
  return plateau.lo.size() == 1 && plateau.width() > min_width;
}

std::size_t reported_point(const std::vector<EvaluationRecord>& log, double plateau_rtol, double min_width) {
  const Band p = find_band(log, plateau_rtol);
  return is_plateau(p, min_width) ? p.lowest : p.best;
}

}  // namespace seatpan::optimizer
