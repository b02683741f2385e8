#pragma once
// The band of a minimum: the design points whose J is within a relative tolerance of the lowest J
// evaluated. One concept, used at three tolerances:
//   flat bands  rtol = 0.5 % and 2 %: the honest answer. Every angle in the 0.5 % band is as good as the
//               optimum to within half a percent of J; a wide band says "the angle hardly matters".
//   plateau     rtol = plateau_rtol (1e-6): J flat to round-off (the paper's disc pressure above 18.7°).
//               It decides WHICH evaluated point is reported (reported_point below).
// 1-D: the band is the contiguous run, in angle order, of evaluated points with J <= threshold that
// contains the best point, threshold = J_min + rtol·|J_min| (rtol itself when J_min = 0). Between two
// samples inside, J is taken to stay inside; beyond the run's ends the next samples are outside, so each
// true edge lies between the run's end and that sample (or the bound). The driver evaluates further
// points to shrink that gap below xtol (driver.hpp, "band" phase).
// n-D: every evaluated point within the threshold; lo/hi are their bounding box.
#include <cstddef>
#include <optional>
#include <vector>

#include "seatpan/optimizer/session.hpp"

namespace seatpan::optimizer {

struct Band {
  double rtol = 0.0;
  double j_min = 0.0;
  double threshold = 0.0;      // J <= threshold is inside
  std::vector<double> lo, hi;  // outermost evaluated points inside (bounding box in n-D)
  std::size_t points = 0;      // evaluated points inside
  std::size_t best = 0;        // index into the log of the lowest J (ties → smallest x)
  std::size_t lowest = 0;      // 1-D: index of the point at lo (n-D: = best)
  // 1-D only: the evaluated points just outside the run (indices into the log).
  std::optional<std::size_t> below, above;
  double width() const { return hi.at(0) - lo.at(0); }  // 1-D
};

// Throws std::logic_error for an empty log, std::invalid_argument for rtol not finite or < 0.
Band find_band(const std::vector<EvaluationRecord>& log, double rtol);

// 1-D: where the band's edges are known to lie. The true lower edge is in [lower_outer, lo], the upper
// in [hi, upper_outer]; outer = the evaluated point beyond, else the bound (= lo when lo is the bound).
struct BandEdges {
  double lower_outer = 0.0, upper_outer = 0.0;
  bool lower_outer_evaluated = false, upper_outer_evaluated = false;
  double lower_gap(const Band& b) const { return b.lo.at(0) - lower_outer; }
  double upper_gap(const Band& b) const { return upper_outer - b.hi.at(0); }
};
BandEdges band_edges(const Band& band, const std::vector<EvaluationRecord>& log, double lower, double upper);

// 1-D: the next angle that narrows the less well known edge of `band` (gap > xtol): the midpoint of the
// gap, or the bound itself when nothing beyond the edge was evaluated. nullopt: both edges within xtol.
// `gap` (optional) receives the width of the edge interval the probe halves.
std::optional<double> next_edge_probe(const Band& band, const std::vector<EvaluationRecord>& log,
                                      double lower, double upper, double xtol, double* gap = nullptr);

// The reported optimum (index into the log). 1-D: when the plateau band (rtol = plateau_rtol) is wider
// than min_width (the driver passes xtol: narrower is just the curvature of a smooth minimum) its LOWEST
// angle, otherwise the best point. Why the lowest angle: it is where the paper places the disc-pressure
// optimum (the onset 18.7° of the flat part), and, since STHT rises above its own minimum (14.8°), it is
// the limit of the weighted optimum as the STHT weight goes to 0⁺ — so the optimum moves continuously
// with the weights instead of jumping to the middle of the plateau. n-D: the best point.
std::size_t reported_point(const std::vector<EvaluationRecord>& log, double plateau_rtol, double min_width);
bool is_plateau(const Band& plateau, double min_width);

}  // namespace seatpan::optimizer
