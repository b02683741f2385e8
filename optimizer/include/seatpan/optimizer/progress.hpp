#pragma once
// Progress reported after every new (not cached) evaluation; the command line draws it on a terminal
// and the service republishes it on its Progress topic.
#include <functional>
#include <string>
#include <vector>

namespace seatpan::optimizer {

struct Progress {
  int evaluations = 0;         // distinct points evaluated so far in this run (what the budget counts)
  int budget = 0;              // the most this run will do (maxeval, or the sweep's grid size)
  std::vector<double> best_x;  // best evaluated design point so far (x[0] = angle, deg)
  double best_objective = 0.0;
  std::string phase;  // "global", "local", "bracket", "plateau", "band", "sweep" or "done"
  double best_angle_deg() const { return best_x.empty() ? 0.0 : best_x.front(); }
};

using ProgressFn = std::function<void(const Progress&)>;

}  // namespace seatpan::optimizer
