#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "seatpan/spine/damping.hpp"
#include "seatpan/spine/evaluation.hpp"

namespace seatpan::spine {
namespace {

// Same lookup order as the rest of the spine data: SEATPAN_DATA_DIR, the installed share dir, the source
// tree.
std::filesystem::path damping_file() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("SEATPAN_DATA_DIR")) dirs.emplace_back(env);
  dirs.emplace_back(SEATPAN_INSTALL_DATA_DIR);
  dirs.emplace_back(SEATPAN_SOURCE_DATA_DIR);
  for (const auto& d : dirs)
    if (std::filesystem::exists(d / "damping.json")) return d / "damping.json";
  throw std::runtime_error(fmt::format("evaluation: damping.json not found in SEATPAN_DATA_DIR, {} or {}",
                                       SEATPAN_INSTALL_DATA_DIR, SEATPAN_SOURCE_DATA_DIR));
}

}  // namespace

double default_damping_ratio() { return load_damping_ratio(damping_file().string()); }

double load_damping_ratio(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("evaluation: cannot open {}", path));
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("evaluation: {} is not valid JSON: {}", path, e.what()));
  }
  if (!j.is_object()) throw std::runtime_error(fmt::format("evaluation: {} is not a JSON object", path));
  if (!j.contains("modal_damping_ratio") || !j["modal_damping_ratio"].is_number())
    throw std::runtime_error(fmt::format("evaluation: {} has no numeric field 'modal_damping_ratio'", path));
  const double z = j["modal_damping_ratio"].get<double>();
  if (!(z > 0.0 && z < 1.0))
    throw std::runtime_error(
        fmt::format("evaluation: {}: modal_damping_ratio {} must lie in (0, 1)", path, z));
  return z;
}

}  // namespace seatpan::spine
