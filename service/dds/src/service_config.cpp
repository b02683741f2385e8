#include "seatpan/dds/service_config.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "seatpan/dds/log.hpp"
#include "seatpan/dds/security.hpp"

namespace seatpan::dds {

namespace {

bool bindable(const CLI::Option* opt) {
  const std::string& name = opt->get_single_name();
  return !opt->get_lnames().empty() && name != "help" && name != "version";
}

bool from_flag(const CLI::App& cli, const CLI::Option* opt) {
  const auto& order = cli.parse_order();
  return std::find(order.begin(), order.end(), opt) != order.end();
}

std::string env_of(const CLI::Option* opt) { return env_name("--" + opt->get_lnames().front()); }

}  // namespace

std::string env_name(const std::string& flag) {
  std::string out = "SEATPAN_";
  for (const char c : flag.substr(flag.find_first_not_of('-')))
    out += c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

void bind_environment(CLI::App& cli) {
  for (CLI::Option* opt : cli.get_options()) {
    if (!bindable(opt)) continue;
    opt->envname(env_of(opt));
    opt->capture_default_str();
  }
}

std::string environment_origin(const CLI::App& cli, const CLI::Error& error) {
  const std::string what = error.what();
  for (const CLI::Option* opt : cli.get_options()) {
    if (!bindable(opt) || from_flag(cli, opt) || opt->count() == 0) continue;
    const std::string var = env_of(opt);
    const char* value = std::getenv(var.c_str());
    if (value && what.find("--" + opt->get_lnames().front()) != std::string::npos) return var + "=" + value;
  }
  return {};
}

nlohmann::json effective_settings(const CLI::App& cli) {
  nlohmann::json out = nlohmann::json::object();
  for (const CLI::Option* opt : cli.get_options()) {
    if (!bindable(opt)) continue;
    nlohmann::json entry;
    const auto& results = opt->results();
    if (!results.empty()) {
      std::string text;
      for (const auto& r : results) text += (text.empty() ? "" : ",") + r;
      entry["value"] = text;
      entry["from"] = from_flag(cli, opt) ? std::string("flag") : "env " + env_of(opt);
    } else {
      const std::string d = opt->get_default_str();
      entry["value"] = d.empty() ? nlohmann::json() : nlohmann::json(d);
      entry["from"] = "default";
    }
    out[opt->get_lnames().front()] = entry;
  }
  return out;
}

void add_config_options(CLI::App& cli, ServiceFlags& flags) {
  cli.add_option("--security", flags.security_dir,
                 "DDS Security profile directory (scripts/dds-security); default: unsecured");
  cli.add_option("--identity", flags.identity,
                 "identity in the --security profile (NAME_cert.pem, NAME_key.pem)");
  cli.add_option("--log-level", flags.log_level, "log lines below this level are dropped")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));
  bind_environment(cli);
}

void apply_config(const CLI::App& cli, const ServiceFlags& flags, ServiceConfig& config) {
  set_log_level(flags.log_level);
  const bool identity_given = cli.get_option("--identity")->count() > 0;
  config.security = resolve_security(
      flags.security_dir, identity_given ? std::optional(flags.identity) : std::nullopt, "service");
  if (config.security && config.domain == DDS_DOMAIN_DEFAULT) config.domain = 0;  // see domain.hpp
  if (config.store_path.empty())
    throw std::invalid_argument("neither XDG_STATE_HOME nor HOME is set: give --store or SEATPAN_STORE");
  if (cli.get_option("--store")->count() == 0)  // the default place is ours to create
    std::filesystem::create_directories(std::filesystem::path(config.store_path).parent_path());
  log_event("info", "config",
            {{"domain", config.domain == DDS_DOMAIN_DEFAULT ? nlohmann::json("CYCLONEDDS_URI's, else 0")
                                                            : nlohmann::json(config.domain)},
             {"security", config.security ? config.security->dir + " as " + config.security->identity
                                          : std::string("off")},
             {"settings", effective_settings(cli)}});
}

std::string default_store_path() {
  namespace fs = std::filesystem;
  const char* state = std::getenv("XDG_STATE_HOME");
  // The XDG rule: a relative XDG_STATE_HOME is invalid and is ignored.
  if (state && *state && fs::path(state).is_absolute())
    return (fs::path(state) / "seatpan" / "seatpan-results.sqlite").string();
  const char* home = std::getenv("HOME");
  if (home && *home && fs::path(home).is_absolute())
    return (fs::path(home) / ".local" / "state" / "seatpan" / "seatpan-results.sqlite").string();
  return {};
}

}  // namespace seatpan::dds
