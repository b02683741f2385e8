#include "seatpan/optimizer/disc_selection.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace seatpan::optimizer {

DiscSelection::DiscSelection(std::string name) : name_(std::move(name)) {
  if (name_.empty() ||
      std::any_of(name_.begin(), name_.end(), [](unsigned char c) { return std::isspace(c) != 0; }))
    throw std::invalid_argument(fmt::format(
        "disc selection '{}' must be 'all', a region (e.g. 'lumbar') or a level (e.g. 'L4-L5')", name_));
}

std::optional<DiscMetric> DiscSelection::worst(const Metrics& metrics) const {
  if (metrics.discs.empty()) return std::nullopt;
  const bool all = name_ == "all";
  const DiscMetric* best = nullptr;
  for (const auto& d : metrics.discs)
    if ((all || d.region == name_ || d.level == name_) && (!best || d.max_mpa > best->max_mpa)) best = &d;
  if (best) return *best;
  std::set<std::string> regions;
  std::string levels;
  for (const auto& d : metrics.discs) {
    if (!d.region.empty()) regions.insert(d.region);
    levels += (levels.empty() ? "" : ", ") + d.level;
  }
  std::string region_list;
  for (const auto& r : regions) region_list += (region_list.empty() ? "" : ", ") + r;
  throw std::invalid_argument(fmt::format(
      "disc selection '{}' matches no disc of this model: use 'all', a region ({}) or a level ({})", name_,
      region_list, levels));
}

}  // namespace seatpan::optimizer
