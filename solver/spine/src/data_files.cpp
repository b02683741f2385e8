#include "data_files.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "seatpan/spine/anatomy.hpp"

namespace seatpan::spine {

std::string data_directory() {
  if (const char* env = std::getenv("SEATPAN_DATA_DIR"); env && *env) return env;
  namespace fs = std::filesystem;
  // An installed program, <prefix>/bin/seatpan, finds <prefix>/share/seatpan/data wherever the tree was
  // installed or copied to (cmake --install --prefix, an image's COPY).
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / SEATPAN_RELATIVE_DATA_DIR;
    if (fs::exists(installed / "anatomy.json", ec)) return installed.string();
  }
  if (fs::exists(fs::path(SEATPAN_INSTALL_DATA_DIR) / "anatomy.json")) return SEATPAN_INSTALL_DATA_DIR;
  return SEATPAN_SOURCE_DATA_DIR;
}

namespace detail {

std::string data_file(const std::string& name) {
  const std::string dir = data_directory();
  const std::filesystem::path path = std::filesystem::path(dir) / name;
  if (!std::filesystem::exists(path))
    throw std::runtime_error("spine data: " + name + " not found in " + dir +
                             " (SEATPAN_DATA_DIR, else the installed share dir, else the source tree)");
  return path.string();
}

nlohmann::json read_json(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(what + ": cannot open '" + path + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(what + ": '" + path + "' is not valid JSON: " + e.what());
  }
}

const nlohmann::json& data_json(const std::string& name) {
  static std::mutex mutex;
  // Node-based: a returned reference stays valid as other files are added.
  static std::map<std::string, std::unique_ptr<const nlohmann::json>> parsed;
  const std::lock_guard lock(mutex);
  if (const auto it = parsed.find(name); it != parsed.end()) return *it->second;
  nlohmann::json j = read_json(data_file(name), "spine data");
  return *parsed.emplace(name, std::make_unique<const nlohmann::json>(std::move(j))).first->second;
}

}  // namespace detail
}  // namespace seatpan::spine
