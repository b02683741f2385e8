#include "seatpan/optimizer/objective.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "seatpan/optimizer/errors.hpp"

namespace seatpan::optimizer {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_term(const Term& t) {
  if (!std::isfinite(t.weight) || t.weight < 0.0)
    throw std::invalid_argument(
        fmt::format("objective: weight of term '{}' must be finite and >= 0, got {}", t.name, t.weight));
  if (!std::isfinite(t.reference) || t.reference <= 0.0)
    throw std::invalid_argument(
        fmt::format("objective: reference of term '{}' must be finite and > 0, got {}", t.name, t.reference));
  if (!t.metric) throw std::invalid_argument(fmt::format("objective: term '{}' has no metric", t.name));
}

std::optional<double> available(double v) { return std::isnan(v) ? std::nullopt : std::optional<double>(v); }

}  // namespace

const TermValue& ObjectiveValue::term(const std::string& name) const {
  for (const auto& t : terms)
    if (t.name == name) return t;
  throw std::out_of_range(fmt::format("objective: no term named '{}'", name));
}

Objective::Objective(Weights weights, DiscSelection discs, References references) : discs_(std::move(discs)) {
  add_term({"stht", weights.stht, [](const Metrics& m) { return m.stht_peak; }, references.stht});
  add_term({"pressure", weights.pressure,
            [sel = discs_](const Metrics& m) {
              const auto worst = sel.worst(m);
              return worst ? worst->max_mpa : kNaN;
            },
            references.disc_pressure_mpa});
  if (weights.stht == 0.0 && weights.pressure == 0.0)
    throw std::invalid_argument("objective: weights (stht, pressure) must not both be zero");
}

void Objective::add_term(Term term) {
  if (bound_) throw std::invalid_argument(fmt::format("objective: term '{}' added after bind()", term.name));
  check_term(term);
  for (const auto& t : terms_)
    if (t.name == term.name)
      throw std::invalid_argument(fmt::format("objective: duplicate term '{}'", term.name));
  terms_.push_back(std::move(term));
}

Term Objective::extra_term(const std::string& key, double weight, double reference) {
  return {"extra:" + key, weight,
          [key](const Metrics& m) {
            auto it = m.extra.find(key);
            return it == m.extra.end() ? kNaN : it->second;
          },
          reference};
}

void Objective::bind(const DesignPoint& at, const Metrics& first) {
  if (bound_) return;
  used_.assign(terms_.size(), false);
  warnings_.clear();
  bool any_used = false;
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const Term& t = terms_[k];
    // Every term is read, weighted or not: a disc selection that matches no disc is refused here.
    const double v = t.metric(first);
    if (t.weight == 0.0) continue;
    if (std::isnan(v)) {
      warnings_.push_back(
          fmt::format("term '{}' (weight {}) dropped: the model does not provide this metric (none at {})",
                      t.name, t.weight, format_point(at.x)));
      continue;
    }
    used_[k] = true;
    any_used = true;
  }
  if (!any_used) {
    std::string why;
    for (const auto& w : warnings_) why += "; " + w;
    throw std::invalid_argument("objective: no weighted term is available from this model" + why);
  }
  bound_ = true;
}

ObjectiveValue Objective::evaluate(const Metrics& metrics) const {
  if (!bound_) throw std::logic_error("objective: evaluate() called before bind()");
  ObjectiveValue out;
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const Term& t = terms_[k];
    const double v = t.metric(metrics);
    TermValue tv{t.name, t.weight, available(v), t.reference, 0.0, used_[k]};
    if (used_[k]) {
      if (!std::isfinite(v))
        throw std::runtime_error(
            fmt::format("objective: metric of term '{}' is {} (must be finite)", t.name, v));
      tv.contribution = t.weight * v / t.reference;
      out.value += tv.contribution;
    }
    out.terms.push_back(std::move(tv));
  }
  return out;
}

}  // namespace seatpan::optimizer
