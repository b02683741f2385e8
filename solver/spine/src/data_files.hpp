#pragma once
// Internal: the one way the spine library finds and reads its data files (anatomy.json,
// calibrations.json, damping.json, seat.json). The directory is data_directory() (anatomy.hpp); each
// file is parsed once per process and kept, so an evaluation does not go to the disk.
#include <nlohmann/json.hpp>
#include <string>

namespace seatpan::spine::detail {

// data_directory()/name. Throws std::runtime_error naming the file and the directory if it is missing.
std::string data_file(const std::string& name);

// The parsed contents of the JSON file `path`. Throws std::runtime_error "WHAT: cannot open 'PATH'" or
// "WHAT: 'PATH' is not valid JSON: ...".
nlohmann::json read_json(const std::string& path, const std::string& what);

// The parsed contents of data_directory()/name, read on first use and kept for the process (thread-safe).
// Throws std::runtime_error naming the file if it is missing or not valid JSON (and tries again on the
// next call).
const nlohmann::json& data_json(const std::string& name);

}  // namespace seatpan::spine::detail
