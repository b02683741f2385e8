#pragma once
// Which discs the objective's pressure term looks at: the maximum over a group of the model's discs.
//   "all"      every disc the model reports;
//   a region   every disc whose DiscMetric::region is that label ("lumbar" = L1-L2 ... L5-S1 in the spine
//              model, the default: the lumbar discs are the ones tied to low-back pain);
//   a level    the one disc with that DiscMetric::level, e.g. "L4-L5".
// The optimizer knows no anatomy: regions and levels are labels the evaluator attaches. A name that
// matches no disc of the model is refused with a message naming it and listing what the model has.
#include <optional>
#include <string>

#include "seatpan/optimizer/evaluator.hpp"

namespace seatpan::optimizer {

class DiscSelection {
 public:
  // Throws std::invalid_argument for an empty name or one containing white space.
  explicit DiscSelection(std::string name = "lumbar");
  const std::string& name() const { return name_; }

  // The most loaded selected disc; nullopt when the model has no discs at all (not modelled). Throws
  // std::invalid_argument naming the selection when the model has discs but none matches.
  std::optional<DiscMetric> worst(const Metrics& metrics) const;

 private:
  std::string name_;
};

}  // namespace seatpan::optimizer
