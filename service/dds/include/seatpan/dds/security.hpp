#pragma once
// DDS Security (authentication, access control, encryption with Cyclone's plugins) from a profile
// directory made by scripts/dds-security: the identity CA, the permissions CA, the signed governance
// and permissions documents and, per identity NAME, NAME_cert.pem and NAME_key.pem (docs/deploy.md,
// "DDS Security").
#include <optional>
#include <string>

namespace seatpan::dds {

struct Security {
  std::string dir;       // absolute path of the profile directory
  std::string identity;  // NAME of NAME_cert.pem / NAME_key.pem in dir
};

// The --security / --identity flags if given, else $SEATPAN_SECURITY / $SEATPAN_IDENTITY, else no
// security (and `default_identity`: "service" for the service, "client" for clients). Checks that
// every file of the profile is there; throws std::invalid_argument naming the missing one.
std::optional<Security> resolve_security(const std::optional<std::string>& dir_flag,
                                         const std::optional<std::string>& identity_flag,
                                         const std::string& default_identity);

// The profile as a Cyclone configuration fragment (<CycloneDDS><Domain><Security>...), to be appended to
// the CYCLONEDDS_URI configuration.
std::string security_config_xml(const Security& s);

}  // namespace seatpan::dds
