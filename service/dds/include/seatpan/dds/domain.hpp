#pragma once
// One DDS participant with the four seatpan topics. Service, client and tests all create their
// endpoints from this so that topic names and types cannot drift apart.
#include <memory>
#include <optional>

#include "seatpan.h"
#include "seatpan/dds/entity.hpp"
#include "seatpan/dds/security.hpp"

namespace seatpan::dds {

inline constexpr const char* kRequestTopic = "seatpan_DesignRequest";
inline constexpr const char* kResultTopic = "seatpan_DesignResult";
inline constexpr const char* kProgressTopic = "seatpan_Progress";
inline constexpr const char* kStatusTopic = "seatpan_ServiceStatus";

// The --domain flag if given, else the SEATPAN_DOMAIN environment variable, else Cyclone's default
// (the domain of CYCLONEDDS_URI). Throws std::invalid_argument for a value outside 0..230.
dds_domainid_t resolve_domain(std::optional<int> flag);

// With `security`, the domain is created explicitly with the CYCLONEDDS_URI configuration plus the
// profile's <Security> section (security.hpp); a process can hold one configuration per domain id, so
// every Domain on that id in the process must use the same profile (else std::invalid_argument).
// DDS Security needs an explicit domain id: Cyclone's default becomes 0.
struct Domain {
  explicit Domain(dds_domainid_t id, const std::optional<Security>& security = std::nullopt);
  std::shared_ptr<void> secured_domain;  // the explicit domain, shared in the process; outlives participant
  Entity participant;
  Entity request_topic, result_topic, progress_topic, status_topic;
};

}  // namespace seatpan::dds
