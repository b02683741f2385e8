#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "data_files.hpp"
#include "seatpan/spine/damping.hpp"
#include "seatpan/spine/evaluation.hpp"

namespace seatpan::spine {
namespace {

// The one validation of a damping file's contents, for the installed file and for any other path.
// `file()` names the file in an error only, so that a valid installed file costs no look-up.
template <class FileName>
double damping_ratio_of(const nlohmann::json& j, const FileName& file) {
  if (!j.is_object()) throw std::runtime_error(fmt::format("evaluation: {} is not a JSON object", file()));
  if (!j.contains("modal_damping_ratio") || !j["modal_damping_ratio"].is_number())
    throw std::runtime_error(
        fmt::format("evaluation: {} has no numeric field 'modal_damping_ratio'", file()));
  const double z = j["modal_damping_ratio"].get<double>();
  if (!(z > 0.0 && z < 1.0))
    throw std::runtime_error(
        fmt::format("evaluation: {}: modal_damping_ratio {} must lie in (0, 1)", file(), z));
  return z;
}

}  // namespace

// damping.json is read once per process (data_json), like the rest of the spine data.
double default_damping_ratio() {
  return damping_ratio_of(detail::data_json("damping.json"),
                          [] { return detail::data_file("damping.json"); });
}

double load_damping_ratio(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("evaluation: cannot open {}", path));
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("evaluation: {} is not valid JSON: {}", path, e.what()));
  }
  return damping_ratio_of(j, [&] { return path; });
}

}  // namespace seatpan::spine
