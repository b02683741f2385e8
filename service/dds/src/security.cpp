#include "seatpan/dds/security.hpp"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace seatpan::dds {

namespace {

std::optional<std::string> env(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return std::nullopt;
  return std::string(v);
}

// Cyclone expands ${...} in its configuration and the path goes into XML text: refuse what would not
// survive either instead of pointing the plugins at another file.
void check_path_text(const std::string& dir, const std::string& origin) {
  for (const char c : dir)
    if (c == '$' || c == '<' || c == '>' || c == '&' || c == '"' || c == ',')
      throw std::invalid_argument(origin + ": the path '" + dir + "' contains '" + std::string(1, c) +
                                  "', which the DDS configuration cannot carry; use another directory");
}

void check_identity(const std::string& name, const std::string& origin) {
  if (name.empty()) throw std::invalid_argument(origin + ": the identity name is empty");
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      throw std::invalid_argument(origin + ": identity '" + name +
                                  "' may only hold letters, digits, '_', '-' and '.'");
}

}  // namespace

std::optional<Security> resolve_security(const std::optional<std::string>& dir_flag,
                                         const std::optional<std::string>& identity_flag,
                                         const std::string& default_identity) {
  const bool dir_from_flag = dir_flag && !dir_flag->empty();
  const auto dir = dir_from_flag ? dir_flag : env("SEATPAN_SECURITY");
  const std::string dir_origin = dir_from_flag ? "--security" : "SEATPAN_SECURITY";
  const bool id_from_flag = identity_flag && !identity_flag->empty();
  const auto identity = id_from_flag ? identity_flag : env("SEATPAN_IDENTITY");
  const std::string id_origin = id_from_flag ? "--identity" : "SEATPAN_IDENTITY";
  if (!dir) {
    if (identity) throw std::invalid_argument(id_origin + " needs --security DIR (or SEATPAN_SECURITY)");
    return std::nullopt;
  }
  Security s;
  std::error_code ec;
  const auto abs = std::filesystem::absolute(*dir, ec);
  if (ec || !std::filesystem::is_directory(abs, ec))
    throw std::invalid_argument(dir_origin + ": '" + *dir +
                                "' is not a directory (make a profile with scripts/dds-security DIR)");
  s.dir = abs.lexically_normal().string();
  if (s.dir.size() > 1 && s.dir.back() == '/') s.dir.pop_back();
  check_path_text(s.dir, dir_origin);
  s.identity = identity ? *identity : default_identity;
  check_identity(s.identity, identity ? id_origin : "default identity");
  const std::vector<std::string> files = {"identity_ca.pem",        "permissions_ca.pem",
                                          "governance.p7s",         "permissions.p7s",
                                          s.identity + "_cert.pem", s.identity + "_key.pem"};
  for (const auto& f : files)
    if (!std::filesystem::is_regular_file(std::filesystem::path(s.dir) / f, ec))
      throw std::invalid_argument(
          dir_origin + ": the security profile '" + s.dir + "' has no " + f +
          (f.ends_with("_cert.pem") || f.ends_with("_key.pem")
               ? " (no identity '" + s.identity + "'; --identity / SEATPAN_IDENTITY names it)"
               : std::string(" (make the profile with scripts/dds-security DIR)")));
  return s;
}

std::string security_config_xml(const Security& s) {
  const std::string d = "file:" + s.dir + "/";
  return "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain Id=\"any\"><Security>"
         "<Authentication>"
         "<Library path=\"dds_security_auth\" initFunction=\"init_authentication\" "
         "finalizeFunction=\"finalize_authentication\"/>"
         "<IdentityCA>" +
         d +
         "identity_ca.pem</IdentityCA>"
         "<IdentityCertificate>" +
         d + s.identity +
         "_cert.pem</IdentityCertificate>"
         "<PrivateKey>" +
         d + s.identity +
         "_key.pem</PrivateKey>"
         "</Authentication>"
         "<AccessControl>"
         "<Library path=\"dds_security_ac\" initFunction=\"init_access_control\" "
         "finalizeFunction=\"finalize_access_control\"/>"
         "<PermissionsCA>" +
         d +
         "permissions_ca.pem</PermissionsCA>"
         "<Governance>" +
         d +
         "governance.p7s</Governance>"
         "<Permissions>" +
         d +
         "permissions.p7s</Permissions>"
         "</AccessControl>"
         "<Cryptographic>"
         "<Library path=\"dds_security_crypto\" initFunction=\"init_crypto\" "
         "finalizeFunction=\"finalize_crypto\"/>"
         "</Cryptographic>"
         "</Security></Domain></CycloneDDS>";
}

}  // namespace seatpan::dds
