#pragma once
// seatpan-service's one configuration story, the same on a workstation and in the container: a flag
// wins over its environment variable (--max-queue <- SEATPAN_MAX_QUEUE), the variable over the
// default; the service logs every effective setting with where it came from (docs/deploy.md).
#include <nlohmann/json.hpp>
#include <string>

namespace CLI {
class App;
class Error;
}  // namespace CLI

namespace seatpan::dds {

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
