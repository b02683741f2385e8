#pragma once
// The design space of a seat: named variables, each either varied within bounds or held at a fixed value,
// and the inequality constraints a seat has (g(x) <= 0). The optimizer knows the variables only by name,
// unit and bounds; which model parameter a name stands for is the evaluator's business (the app layer).
//
// The full design vector lists every variable in the order they were added, varied or fixed; the
// evaluator always receives that full vector. The search itself runs over the varied variables only, in
// unit coordinates u_i = (x_i - lower_i) / (upper_i - lower_i) in [0, 1]: variables as different as an
// angle in degrees and a foam stiffness in N/mm^3 then weigh alike in DIRECT's cells, BOBYQA's trust
// region and the cache's resolution (cache.hpp: 1e-9 of a range).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace seatpan::optimizer {

struct DesignVariable {
  std::string name;    // unique, e.g. "angle", "back", "cushion-k"
  std::string unit;    // for messages and reports, e.g. "deg"
  double value = 0.0;  // fixed: its value; varied: the start of a local-only search (inside the bounds)
  bool varied = false;
  double lower = 0.0, upper = 0.0;  // varied: finite, lower < upper
  double xtol = 0.0;                // varied: > 0, absolute in `unit`: the optimum is known to this
};

// g(x) <= 0 on the full design vector (DesignSpace order) is feasible. Cheap: a function of the design,
// never of the model's response (bounds on a response are TermBounds, design_driver.hpp).
struct DesignConstraint {
  std::string name;  // a sentence a user reads, e.g. "trunk-thigh angle >= 95 deg"
  std::function<double(const std::vector<double>& x)> g;
  double tolerance = 1e-9;  // g <= tolerance counts as feasible, in g's units; >= 0
};

class DesignSpace {
 public:
  // Throws std::invalid_argument naming the variable: duplicate or empty name, non-finite value, a varied
  // variable with bad bounds, xtol <= 0 or xtol >= the range, or a start outside its bounds.
  void add(DesignVariable variable);

  const std::vector<DesignVariable>& variables() const { return variables_; }
  std::size_t size() const { return variables_.size(); }
  std::vector<std::size_t> varied() const;  // indices of the varied variables, in order
  std::size_t varied_count() const { return varied().size(); }
  // Index of the named variable; throws std::invalid_argument listing the names.
  std::size_t index(const std::string& name) const;
  bool has(const std::string& name) const;

  // Unit coordinates of the varied variables → the full design vector (fixed values filled in). Each u
  // is clamped to [0, 1] first (BOBYQA may step a rounding error outside, nlopt#625).
  std::vector<double> full(const std::vector<double>& u) const;
  // The full design vector → unit coordinates of the varied variables.
  std::vector<double> unit(const std::vector<double>& x) const;
  // The varied variables' xtol in unit coordinates.
  std::vector<double> unit_xtol() const;
  // "angle = 12.3 deg, back = 25 deg" for messages.
  std::string describe(const std::vector<double>& x) const;

 private:
  std::vector<DesignVariable> variables_;
};

// Throws std::invalid_argument naming the constraint for an empty name, no function or a bad tolerance.
void check_constraint(const DesignConstraint& c);

}  // namespace seatpan::optimizer
