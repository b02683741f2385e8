// libFuzzer target: the JSON job file (`seatpan-request --file`). Text that is not JSON is refused by
// nlohmann::json::parse (any nlohmann::json::exception: parse_error, out_of_range for 1e400, ...), as
// seatpan-request does; a JSON value that is not a valid job must be refused with std::invalid_argument
// naming the key. An accepted job holds the file's values and survives a round trip through its own
// JSON form unchanged.
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "job_json_adapter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  seatpan::app::JobSpec spec;
  try {
    spec = seatpan::fuzz::job_from_json(j);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const auto once = seatpan::fuzz::job_to_json(spec);
  // Every value the file gave is the job's value: a number the reader wrapped or clamped (an integer
  // beyond int read as another integer) would differ here. nlohmann compares numbers by value.
  const nlohmann::json flat = j.flatten();  // kept: items() of a temporary would dangle
  for (const auto& [pointer, value] : flat.items()) {
    if (value.is_null()) continue;  // flatten()'s mark of an empty object or array ({} is a valid job)
    const nlohmann::json::json_pointer p(pointer);
    if (!once.contains(p) || once.at(p) != value) __builtin_trap();
  }
  try {
    const auto twice = seatpan::fuzz::job_to_json(seatpan::fuzz::job_from_json(once));
    if (once != twice) __builtin_trap();  // the job's JSON form does not read back as the same job
  } catch (...) {
    __builtin_trap();  // an accepted job's own JSON form is refused
  }
  return 0;
}
