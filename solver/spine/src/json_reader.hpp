#pragma once
// Internal: the checked reading of a data file's JSON (anatomy.json, calibrations.json, posture.json,
// seat.json), with errors that name the file and the field: "seat.json: field 'cushion.thickness_mm'
// must be > 0, got 0". What is particular to one file (an isotropic material, posture points) stays with
// its parser, built on these.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>

namespace seatpan::spine::detail {

struct JsonReader {
  std::string file;  // named in every message

  // std::runtime_error "FILE: field 'FIELD' WHAT".
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: field '{}' {}", file, field, what));
  }
  // j[key], where `path` is j's place in the file ("cushion."), the prefix of the field in messages.
  const nlohmann::json& at(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path + key, "is missing");
    return j.at(key);
  }
  double number(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    const nlohmann::json& v = at(j, key, path);
    if (!v.is_number()) fail(path + key, "is not a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path + key, "is not finite");
    return x;
  }
  double positive(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    const double x = number(j, key, path);
    if (!(x > 0.0)) fail(path + key, fmt::format("must be > 0, got {}", x));
    return x;
  }
  double non_negative(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    const double x = number(j, key, path);
    if (x < 0.0) fail(path + key, fmt::format("must be >= 0, got {}", x));
    return x;
  }
  // In (0, 1).
  double fraction(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    const double x = positive(j, key, path);
    if (!(x < 1.0)) fail(path + key, fmt::format("must be < 1, got {}", x));
    return x;
  }
  int integer(const nlohmann::json& j, const std::string& key, const std::string& path, int min) const {
    const nlohmann::json& v = at(j, key, path);
    if (!v.is_number_integer()) fail(path + key, "is not an integer");
    // get<long long>() wraps an unsigned beyond it (18446744073709551615 -> -1, "must be >= 1, got -1").
    if (v.is_number_unsigned() &&
        v.get<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<int>::max()))
      fail(path + key, fmt::format("is too large ({})", v.get<unsigned long long>()));
    const auto x = v.get<long long>();
    if (x < min) fail(path + key, fmt::format("must be >= {}, got {}", min, x));
    if (x > std::numeric_limits<int>::max()) fail(path + key, fmt::format("is too large ({})", x));
    return static_cast<int>(x);
  }
  std::string text(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    const nlohmann::json& v = at(j, key, path);
    if (!v.is_string()) fail(path + key, "is not a string");
    return v.get<std::string>();
  }
  // [low, high] with low < high.
  std::pair<double, double> range(const nlohmann::json& j, const std::string& key,
                                  const std::string& path) const {
    const nlohmann::json& v = at(j, key, path);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
        !(v[0].get<double>() < v[1].get<double>()))
      fail(path + key, "must be [low, high] with low < high");
    return {v[0].get<double>(), v[1].get<double>()};
  }
  // The range the file states for `key` next to it ("<key>_range": [low, high]); `value` (key's, or one
  // of its entries) must lie inside it.
  std::pair<double, double> stated_range(const nlohmann::json& j, const std::string& key,
                                         const std::string& path, double value) const {
    const auto r = range(j, key + "_range", path);
    if (!(value >= r.first && value <= r.second))
      fail(path + key, fmt::format("= {} lies outside its range [{}, {}]", value, r.first, r.second));
    return r;
  }
};

}  // namespace seatpan::spine::detail
