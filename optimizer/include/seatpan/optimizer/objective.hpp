#pragma once
// The seat-comfort objective J(x) = Σ_k w_k · m_k(x) / r_k, with FIXED references r_k (references.hpp).
//
// Two standard terms:
//   "stht"      m = Metrics::stht_peak, the peak seat-to-head transmissibility over the band;
//               r = kSthtReference = 1.0 (rigid transmission).
//   "pressure"  m = the worst nucleus pressure over the selected discs (disc_selection.hpp; default the
//               lumbar discs L1-L2 ... L5-S1); r = kDiscPressureReferenceMpa = 0.46 MPa (Wilke 1999,
//               L4-L5 sitting relaxed without a backrest).
// Further terms (e.g. Metrics::extra["iso2631_aw"]) are added with add_term(), each with its own stated
// reference. Because no reference depends on the design, J at a design is the same whatever the search
// range, the start of a sweep or the other points evaluated; a weight is "the importance of one reference
// unit of that metric" (one rigid transmission, one relaxed-sitting disc pressure).
//
// Missing metrics (NaN, or no discs = "this model does not have it", e.g. the lumped models): the first
// metrics the objective sees (bind()) decide which terms the model provides. A term with weight > 0 whose
// metric is missing there is dropped for the whole run and a warning naming the term is recorded
// (warnings()); it never contributes a value. If every weighted term is dropped the objective is unusable
// → std::invalid_argument. A disc selection that matches no disc of the model → std::invalid_argument
// naming it. A NaN or infinite metric for a term that *is* in use, at any other point, is an error
// (std::runtime_error naming the term): the optimiser never compares values that were not computed.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "seatpan/optimizer/disc_selection.hpp"
#include "seatpan/optimizer/evaluator.hpp"
#include "seatpan/optimizer/references.hpp"

namespace seatpan::optimizer {

using MetricFn = std::function<double(const Metrics&)>;  // NaN = not provided by this model

struct Term {
  std::string name;  // unique; "stht", "pressure", "extra:<key>", ...
  double weight = 0.0;
  MetricFn metric;
  double reference = 1.0;  // r_k: finite and > 0, in the metric's units
};

struct Weights {
  double stht = 1.0;
  double pressure = 1.0;
};

struct TermValue {
  std::string name;
  double weight = 0.0;
  std::optional<double> value;  // the raw metric (nullopt: not provided by the model)
  double reference = 1.0;       // r_k
  double contribution = 0.0;    // weight · value / reference (0 for unused terms)
  bool used = false;            // weight > 0 and the model provides the metric
};

struct ObjectiveValue {
  double value = 0.0;  // J
  std::vector<TermValue> terms;
  const TermValue& term(const std::string& name) const;  // throws std::out_of_range naming it
};

class Objective {
 public:
  // The standard objective: "stht" and "pressure" terms. Weights must be finite, ≥ 0, not both zero;
  // references finite and > 0.
  explicit Objective(Weights weights, DiscSelection discs = DiscSelection{}, References references = {});

  // A further term; the same rules on its weight and reference. Throws std::invalid_argument on a
  // duplicate name, or if called after bind().
  void add_term(Term term);
  // A term reading Metrics::extra[key] (NaN when the model does not report that key).
  static Term extra_term(const std::string& key, double weight, double reference);

  // Decides from the model's first metrics (at design point `at`, for the messages) which weighted terms
  // it provides (see above). Idempotent: a bound objective keeps its decision. Throws
  // std::invalid_argument if no weighted term is usable or the disc selection matches no disc.
  void bind(const DesignPoint& at, const Metrics& first);
  bool bound() const { return bound_; }

  // J and every component. Throws std::logic_error before bind(), std::runtime_error if a used metric
  // is NaN/infinite.
  ObjectiveValue evaluate(const Metrics& metrics) const;

  const DiscSelection& discs() const { return discs_; }
  const std::vector<Term>& terms() const { return terms_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  DiscSelection discs_;
  std::vector<Term> terms_;
  std::vector<bool> used_;
  std::vector<std::string> warnings_;
  bool bound_ = false;
};

}  // namespace seatpan::optimizer
