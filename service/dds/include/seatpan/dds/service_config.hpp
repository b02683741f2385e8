#pragma once
// seatpan-service's one configuration story, the same on a workstation and in the container: a flag
// wins over its environment variable (--max-queue <- SEATPAN_MAX_QUEUE), the variable over the
// default; the service logs every effective setting with where it came from (docs/deploy.md).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "seatpan/dds/service.hpp"

namespace CLI {
class App;
class Error;
}  // namespace CLI

namespace seatpan::dds {

// The service's own settings besides ServiceConfig's fields.
struct ServiceFlags {
  std::optional<std::string> security_dir;
  std::string identity = "service";
  std::string log_level = "info";
};

// Adds --security, --identity and --log-level, then binds every option of `cli` to its variable
// (bind_environment): call after all other options are declared.
void add_config_options(CLI::App& cli, ServiceFlags& flags);

// After parse, with config.domain resolved: sets the log level and the security profile, creates the
// default store directory, and logs the `config` line. Throws std::invalid_argument for a bad setting.
void apply_config(const CLI::App& cli, const ServiceFlags& flags, ServiceConfig& config);

// The variable of a long flag: "--max-queue" -> "SEATPAN_MAX_QUEUE".
std::string env_name(const std::string& flag);

// Binds every long option of `cli` except --help and --version to its variable and records each
// option's current value as its default (call after the options and their defaults are set up).
void bind_environment(CLI::App& cli);

// After a parse error: the variable the bad value came from, if it came from one ("" otherwise), so that
// the message can name it (CLI11 names only the flag).
std::string environment_origin(const CLI::App& cli, const CLI::Error& error);

// After parse: {name: {"value": ..., "from": "flag" | "env SEATPAN_X" | "default"}} per option; the
// value is the text given (or the default's), null for an option unset with no default.
nlohmann::json effective_settings(const CLI::App& cli);

// Where the result store lives unless --store / SEATPAN_STORE says otherwise:
// $XDG_STATE_HOME/seatpan/seatpan-results.sqlite, else $HOME/.local/state/seatpan/seatpan-results.sqlite
// (the XDG base directory rule for state); "" when neither variable is set (absolute).
std::string default_store_path();

}  // namespace seatpan::dds
