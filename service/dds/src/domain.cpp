#include "seatpan/dds/domain.hpp"

#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace seatpan::dds {

namespace {

// Cyclone maps domain d to ports 7400 + 250 d + ..., which must stay below 65536.
constexpr int kMaxDomain = 230;

dds_domainid_t checked(long id, const std::string& origin) {
  if (id < 0 || id > kMaxDomain)
    throw std::invalid_argument(origin + ": domain id " + std::to_string(id) + " is outside 0.." +
                                std::to_string(kMaxDomain));
  return static_cast<dds_domainid_t>(id);
}

// The domain entity of a secured Domain, deleted with the last Domain that uses it.
struct ExplicitDomain {
  dds_entity_t handle = 0;
  std::string fragment;
  ExplicitDomain(const ExplicitDomain&) = delete;
  ExplicitDomain& operator=(const ExplicitDomain&) = delete;
  ExplicitDomain(dds_entity_t h, std::string f) : handle(h), fragment(std::move(f)) {}
  ~ExplicitDomain() { dds_delete(handle); }
};

std::mutex secured_mutex;
std::map<dds_domainid_t, std::weak_ptr<ExplicitDomain>> secured_live;  // guarded by secured_mutex

// An unsecured participant on a domain this process created with a security profile would silently
// join with that profile's identity: refuse it instead.
void check_not_secured(dds_domainid_t id) {
  std::lock_guard lock(secured_mutex);
  const auto it = secured_live.find(id);
  if (it != secured_live.end() && !it->second.expired())
    throw std::invalid_argument(
        "DDS domain " + std::to_string(id) +
        " is already in use in this process with DDS Security; give the same profile");
}

std::shared_ptr<void> make_secured_domain(dds_domainid_t id, const Security& security) {
  const std::string fragment = security_config_xml(security);
  std::lock_guard lock(secured_mutex);
  if (auto d = secured_live[id].lock()) {
    if (d->fragment != fragment)
      throw std::invalid_argument("DDS domain " + std::to_string(id) +
                                  " is already in use in this process with another security identity");
    return d;
  }
  const char* uri = std::getenv("CYCLONEDDS_URI");
  const std::string config = uri && *uri ? std::string(uri) + "," + fragment : fragment;
  const dds_entity_t handle = dds_create_domain(id, config.c_str());
  if (handle == DDS_RETCODE_PRECONDITION_NOT_MET)
    throw std::invalid_argument("DDS domain " + std::to_string(id) +
                                " is already in use in this process without DDS Security");
  if (handle < 0)
    throw DdsError("DDS Security: creating domain " + std::to_string(id) + " with the profile '" +
                   security.dir + "' failed: " + dds_strretcode(handle) + " (Cyclone's log above says why)");
  auto d = std::make_shared<ExplicitDomain>(handle, fragment);
  secured_live[id] = d;
  return d;
}

// A participant that the security plugins refuse (a certificate not from the identity CA, a subject not
// in the permissions, a signature that does not verify) fails with DDS_RETCODE_ERROR; Cyclone logs the
// plugin's reason on its own log (stderr with the shipped configurations).
dds_entity_t create_participant(dds_domainid_t id, const std::optional<Security>& security) {
  if (!security) check_not_secured(id == DDS_DOMAIN_DEFAULT ? 0 : id);
  const dds_entity_t pp = dds_create_participant(id, nullptr, nullptr);
  if (pp < 0 && security)
    throw DdsError(
        "DDS Security refused the participant of identity '" + security->identity + "' with the profile '" +
        security->dir + "' (" + dds_strretcode(pp) +
        "): an expired or foreign certificate, an identity without a grant in the permissions, or a "
        "governance/permissions document whose signature does not verify; Cyclone's log says which");
  return pp;
}

}  // namespace

dds_domainid_t resolve_domain(std::optional<int> flag) {
  if (flag) return checked(*flag, "--domain");
  if (const char* env = std::getenv("SEATPAN_DOMAIN"); env && *env) {
    char* end = nullptr;
    const long id = std::strtol(env, &end, 10);
    if (*end != '\0')
      throw std::invalid_argument(std::string("SEATPAN_DOMAIN: '") + env + "' is not an integer");
    return checked(id, "SEATPAN_DOMAIN");
  }
  return DDS_DOMAIN_DEFAULT;
}

Domain::Domain(dds_domainid_t id, const std::optional<Security>& security)
    : secured_domain(security ? make_secured_domain(id == DDS_DOMAIN_DEFAULT ? 0 : id, *security) : nullptr),
      participant(create_participant(security && id == DDS_DOMAIN_DEFAULT ? 0 : id, security),
                  "dds_create_participant"),
      request_topic(
          dds_create_topic(participant.get(), &seatpan_DesignRequest_desc, kRequestTopic, nullptr, nullptr),
          "dds_create_topic(DesignRequest)"),
      result_topic(
          dds_create_topic(participant.get(), &seatpan_DesignResult_desc, kResultTopic, nullptr, nullptr),
          "dds_create_topic(DesignResult)"),
      progress_topic(
          dds_create_topic(participant.get(), &seatpan_Progress_desc, kProgressTopic, nullptr, nullptr),
          "dds_create_topic(Progress)"),
      status_topic(
          dds_create_topic(participant.get(), &seatpan_ServiceStatus_desc, kStatusTopic, nullptr, nullptr),
          "dds_create_topic(ServiceStatus)") {}

}  // namespace seatpan::dds
