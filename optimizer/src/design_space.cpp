#include "seatpan/optimizer/design_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace seatpan::optimizer {

void DesignSpace::add(DesignVariable v) {
  if (v.name.empty()) throw std::invalid_argument("design space: a variable needs a name");
  if (has(v.name)) throw std::invalid_argument(fmt::format("design space: duplicate variable '{}'", v.name));
  if (!std::isfinite(v.value))
    throw std::invalid_argument(
        fmt::format("design space: value of '{}' must be finite, got {}", v.name, v.value));
  if (v.varied) {
    if (!std::isfinite(v.lower) || !std::isfinite(v.upper) || !(v.lower < v.upper))
      throw std::invalid_argument(
          fmt::format("design space: bounds of '{}' must be finite with lower < upper, got [{}, {}]", v.name,
                      v.lower, v.upper));
    if (!(std::isfinite(v.xtol) && v.xtol > 0.0 && v.xtol < v.upper - v.lower))
      throw std::invalid_argument(
          fmt::format("design space: xtol of '{}' must be > 0 and below its range {} {}, got {}", v.name,
                      v.upper - v.lower, v.unit, v.xtol));
    if (v.value < v.lower || v.value > v.upper)
      throw std::invalid_argument(
          fmt::format("design space: start {} {} of '{}' is outside its bounds [{}, {}]", v.value, v.unit,
                      v.name, v.lower, v.upper));
  }
  variables_.push_back(std::move(v));
}

std::vector<std::size_t> DesignSpace::varied() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < variables_.size(); ++i)
    if (variables_[i].varied) out.push_back(i);
  return out;
}

bool DesignSpace::has(const std::string& name) const {
  return std::any_of(variables_.begin(), variables_.end(), [&](const auto& v) { return v.name == name; });
}

std::size_t DesignSpace::index(const std::string& name) const {
  std::string names;
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    if (variables_[i].name == name) return i;
    names += (i ? ", " : "") + variables_[i].name;
  }
  throw std::invalid_argument(fmt::format("design space: no variable '{}' (has: {})", name, names));
}

std::vector<double> DesignSpace::full(const std::vector<double>& u) const {
  const auto idx = varied();
  if (u.size() != idx.size())
    throw std::invalid_argument(
        fmt::format("design space: {} unit coordinate(s) for {} varied variable(s)", u.size(), idx.size()));
  std::vector<double> x;
  x.reserve(variables_.size());
  for (const auto& v : variables_) x.push_back(v.value);
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const DesignVariable& v = variables_[idx[k]];
    const double t = std::clamp(u[k], 0.0, 1.0);
    // The bounds exactly at t = 0 and 1 (no round-off past them: the model refuses values outside).
    x[idx[k]] = t == 1.0 ? v.upper : v.lower + t * (v.upper - v.lower);
  }
  return x;
}

std::vector<double> DesignSpace::unit(const std::vector<double>& x) const {
  if (x.size() != variables_.size())
    throw std::invalid_argument(
        fmt::format("design space: {} value(s) for {} variable(s)", x.size(), variables_.size()));
  std::vector<double> u;
  for (std::size_t i : varied()) {
    const DesignVariable& v = variables_[i];
    u.push_back((x[i] - v.lower) / (v.upper - v.lower));
  }
  return u;
}

std::vector<double> DesignSpace::unit_xtol() const {
  std::vector<double> t;
  for (std::size_t i : varied())
    t.push_back(variables_[i].xtol / (variables_[i].upper - variables_[i].lower));
  return t;
}

std::string DesignSpace::describe(const std::vector<double>& x) const {
  std::string s;
  for (std::size_t i = 0; i < variables_.size() && i < x.size(); ++i)
    s += fmt::format("{}{} = {:.6g}{}{}", i ? ", " : "", variables_[i].name, x[i],
                     variables_[i].unit.empty() ? "" : " ", variables_[i].unit);
  return s;
}

void check_constraint(const DesignConstraint& c) {
  if (c.name.empty()) throw std::invalid_argument("design constraint: a constraint needs a name");
  if (!c.g) throw std::invalid_argument(fmt::format("design constraint '{}' has no function", c.name));
  if (!(std::isfinite(c.tolerance) && c.tolerance >= 0.0))
    throw std::invalid_argument(fmt::format(
        "design constraint '{}': tolerance must be finite and >= 0, got {}", c.name, c.tolerance));
}

}  // namespace seatpan::optimizer
