#pragma once
// The one place where the fuzz target meets the JSON job-file API, so that a change of that API (e.g. a
// from_json overload) is a change of these functions only.
#include <nlohmann/json.hpp>

#include "seatpan/app/job_json.hpp"

namespace seatpan::fuzz {

// JSON -> job as `seatpan-request --file` reads it (after nlohmann::json::parse, whose errors it reports
// as a bad file); a bad job is std::invalid_argument naming the key.
inline app::JobSpec job_from_json(const nlohmann::json& j) { return app::spec_from_json(j); }
inline nlohmann::json job_to_json(const app::JobSpec& spec) { return app::to_json(spec); }

}  // namespace seatpan::fuzz
