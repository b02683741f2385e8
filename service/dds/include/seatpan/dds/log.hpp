#pragma once
// Structured logs: one JSON object per line on stderr, {"ts", "level", "event", ...fields}, so that a
// log collector (or a test) can parse them and concurrent threads never interleave within a line.
#include <nlohmann/json.hpp>
#include <string_view>

namespace seatpan::dds {

// Lines below `level` (debug < info < warn < error) are dropped; the default is info. Throws
// std::invalid_argument for another name.
void set_log_level(std::string_view level);

void log_event(std::string_view level, std::string_view event,
               nlohmann::json fields = nlohmann::json::object());

}  // namespace seatpan::dds
