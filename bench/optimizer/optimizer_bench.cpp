// Evaluations and error of the default strategy against a dense 0.1° sweep (401 evaluations) on
// analytic stand-ins shaped like the seat objective. Not a pass/fail test: it prints a table.
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "seatpan/optimizer/driver.hpp"
#include "seatpan/optimizer/sweep.hpp"

namespace {

using namespace seatpan::optimizer;

class Fn : public Evaluator {
 public:
  Fn(std::string n, std::function<double(double)> s, std::function<double(double)> p)
      : name_(std::move(n)), s_(std::move(s)), p_(std::move(p)) {}
  Metrics evaluate(const DesignPoint& x) override {
    Metrics m;
    m.stht_peak = s_(x.angle_deg());
    m.discs = {{"L4-L5", "lumbar", p_(x.angle_deg())}};
    return m;
  }
  std::string name() const override { return name_; }

 private:
  std::string name_;
  std::function<double(double)> s_, p_;
};

double bell(double a) { return 1.0 + 0.3 * std::pow((a - 14.8) / 20.0, 2); }
double knee(double a) { return 0.5 + 0.01 * std::max(18.7 - a, 0.0); }
double one(double) { return 1.0; }

}  // namespace

int main() {
  struct Case {
    const char* name;
    Weights w;
    std::function<double(double)> s, p;
  };
  const Case cases[] = {
      {"bell STHT only", {1, 0}, bell, knee},
      {"knee pressure only", {0, 1}, bell, knee},
      {"equal weights", {1, 1}, bell, knee},
      {"w_p = 0.1", {1, 0.1}, bell, knee},
      {"|a-17.3| kink", {1, 0}, [](double a) { return 1.0 + std::fabs(a - 17.3) / 40.0; }, one},
      {"gaussian well",
       {1, 0},
       [](double a) { return 1.5 - 0.5 * std::exp(-std::pow((a - 23.456) / 3.0, 2)); },
       one},
  };
  // evals = the search's points (maxeval bounds them), ratio = sweep / evals; band = the points the band
  // phase added to locate the 0.5 % and 2 % band edges to xtol (band_maxeval bounds them).
  std::printf("%-20s %10s %10s %10s %8s %8s %8s %6s  %s\n", "case", "opt_deg", "sweep_deg", "diff_deg",
              "evals", "sweep", "ratio", "band", "nlopt/stop");
  for (const auto& c : cases) {
    Fn f1(c.name, c.s, c.p), f2(c.name, c.s, c.p);
    Objective j1(c.w), j2(c.w);
    const OptimizeResult r = optimize(f1, j1, OptimizeOptions{});
    SweepOptions so;
    so.step_deg = 0.1;
    const SweepResult s = sweep(f2, j2, so);
    const double sd = s.rows[s.best].angle_deg();
    std::printf("%-20s %10.3f %10.3f %10.3f %8d %8d %7.1fx %6d  %s\n", c.name, r.angle_deg(), sd,
                r.angle_deg() - sd, r.search_points, s.evaluation_count,
                double(s.evaluation_count) / r.search_points, r.band_points, r.nlopt_result.c_str());
  }
}
