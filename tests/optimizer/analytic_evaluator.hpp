#pragma once
// Evaluators with closed-form metrics, so every optimum the tests expect is known exactly.
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "seatpan/optimizer/evaluator.hpp"
#include "seatpan/optimizer/references.hpp"

namespace seatpan::optimizer::testing {

// metrics = f(x); counts the calls that reach the "model" (what the cache must keep low).
class AnalyticEvaluator : public Evaluator {
 public:
  using Fn = std::function<Metrics(const std::vector<double>&)>;
  AnalyticEvaluator(std::string name, Fn f) : name_(std::move(name)), f_(std::move(f)) {}
  Metrics evaluate(const DesignPoint& p) override {
    ++calls;
    points.push_back(p.x);
    return f_(p.x);
  }
  std::string name() const override { return name_; }
  int calls = 0;
  std::vector<std::vector<double>> points;

 private:
  std::string name_;
  Fn f_;
};

// One lumbar disc carrying pressure p (MPa): what the pressure term of the default objective reads.
inline std::vector<DiscMetric> one_lumbar_disc(double p) { return {{"L4-L5", "lumbar", p}}; }

// J = S/S_ref with weights (1, 0): the objective is then the STHT metric itself (S_ref = 1).
inline AnalyticEvaluator stht_only(std::string name, std::function<double(const std::vector<double>&)> s) {
  return AnalyticEvaluator(std::move(name), [s = std::move(s)](const std::vector<double>& x) {
    Metrics m;
    m.stht_peak = s(x);
    m.discs = one_lumbar_disc(1.0);
    return m;
  });
}

// The synthetic seated model of the weight tests, shaped like the paper's Figs. 4 and 6: STHT an
// inverted bell with its minimum at 14.8°, disc pressure falling linearly until 18.7° then flat.
struct SyntheticSeat {
  static constexpr double s_min_deg = 14.8, p_knee_deg = 18.7;
  static double stht(double a) { return 1.0 + 0.3 * std::pow((a - s_min_deg) / 20.0, 2); }
  static double pressure(double a) { return 0.5 + 0.01 * std::max(p_knee_deg - a, 0.0); }
  static AnalyticEvaluator evaluator() {
    return AnalyticEvaluator("synthetic-seat", [](const std::vector<double>& x) {
      Metrics m;
      m.stht_peak = stht(x[0]);
      m.discs = one_lumbar_disc(pressure(x[0]));
      return m;
    });
  }
  // argmin of ws·S/S_ref + wp·P/P_ref (the fixed references, references.hpp) for ws > 0, by setting
  // dJ/dθ = 0 below the knee.
  static double exact_optimum(double ws, double wp) {
    const double s_ref = kSthtReference, p_ref = kDiscPressureReferenceMpa;
    const double a = s_min_deg + (wp / p_ref * 0.01) / (ws / s_ref * 0.6 / 400.0);
    return std::min(a, p_knee_deg);
  }
};

}  // namespace seatpan::optimizer::testing
