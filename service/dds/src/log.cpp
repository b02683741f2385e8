#include "seatpan/dds/log.hpp"

#include <fmt/chrono.h>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

namespace seatpan::dds {

namespace {

// -1 for a name that is no level.
int rank(std::string_view level) {
  if (level == "debug") return 0;
  if (level == "info") return 1;
  if (level == "warn") return 2;
  if (level == "error") return 3;
  return -1;
}

std::atomic<int> threshold{1};

}  // namespace

void set_log_level(std::string_view level) {
  const int r = rank(level);
  if (r < 0)
    throw std::invalid_argument("log level '" + std::string(level) +
                                "' is not one of debug, info, warn, error");
  threshold = r;
}

void log_event(std::string_view level, std::string_view event, nlohmann::json fields) {
  if (rank(level) < threshold.load()) return;
  static std::mutex mutex;
  const auto now = std::chrono::floor<std::chrono::microseconds>(std::chrono::system_clock::now());
  nlohmann::json line = {{"ts", fmt::format("{:%FT%T}Z", now)}, {"level", level}, {"event", event}};
  if (fields.is_object()) line.update(fields);
  // Replace invalid UTF-8 (e.g. from a peer's string) instead of throwing inside a log call.
  const std::string text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  std::lock_guard lock(mutex);
  std::fwrite(text.data(), 1, text.size(), stderr);
  std::fflush(stderr);
}

}  // namespace seatpan::dds
