#include "seatpan/app/job_json.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "seatpan/app/schema.hpp"

namespace seatpan::app {

using nlohmann::json;

namespace {

// Non-finite numbers ("not modelled", NaN) are null in JSON and come back as NaN.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}
double number_from(const json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}
std::vector<double> numbers_from(const json& j) {
  std::vector<double> v;
  for (const auto& x : j.get_ref<const json::array_t&>()) v.push_back(number_from(x));
  return v;
}

}  // namespace

void to_json(json& j, const Evaluation& e) {
  j = {{"angle_deg", number(e.angle_deg)},
       {"objective", number(e.objective)},
       {"stht_peak", number(e.stht_peak)},
       {"disc_pressure_max_mpa", number(e.disc_pressure_max_mpa)},
       {"disc_pressure_level", e.disc_pressure_level}};
}

void from_json(const json& j, Evaluation& e) {
  e = {number_from(j.at("angle_deg")), number_from(j.at("objective")), number_from(j.at("stht_peak")),
       number_from(j.at("disc_pressure_max_mpa")), j.value("disc_pressure_level", std::string())};
}

json flat_bands_json(const std::vector<FlatBandDeg>& bands) {
  json j = json::object();
  for (const auto& b : bands) j[b.label] = {number(b.lo_deg), number(b.hi_deg)};
  return j;
}

void to_json(json& j, const JobResult& r) {
  j = {{"optimal_angle_deg", number(r.optimal_angle_deg)},
       {"objective", number(r.objective)},
       {"stht_term", number(r.stht_term)},
       {"pressure_term", number(r.pressure_term)},
       {"stht_peak", number(r.stht_peak)},
       {"stht_peak_frequency_hz", number(r.stht_peak_frequency_hz)},
       {"disc_pressure_max_mpa", number(r.disc_pressure_max_mpa)},
       {"disc_pressure_level", r.disc_pressure_level},
       {"disc_selection", r.disc_selection},
       {"frequencies_hz", numbers(r.frequencies_hz)},
       {"evaluations", r.evaluations},
       {"stht_curve", {{"frequency_hz", numbers(r.stht_frequency_hz)}, {"stht", numbers(r.stht)}}},
       {"flat_band_deg", flat_bands_json(r.flat_bands)},
       {"on_bound", r.on_bound},
       {"warnings", r.warnings},
       {"nlopt_result", r.nlopt_result},
       {"message", r.message},
       {"elapsed_s", number(r.elapsed_s)}};
}

void from_json(const json& j, JobResult& r) {
  r = JobResult{};
  r.optimal_angle_deg = number_from(j.at("optimal_angle_deg"));
  r.objective = number_from(j.at("objective"));
  r.stht_term = number_from(j.at("stht_term"));
  r.pressure_term = number_from(j.at("pressure_term"));
  r.stht_peak = number_from(j.at("stht_peak"));
  r.stht_peak_frequency_hz = number_from(j.at("stht_peak_frequency_hz"));
  r.disc_pressure_max_mpa = number_from(j.at("disc_pressure_max_mpa"));
  r.disc_pressure_level = j.at("disc_pressure_level").get<std::string>();
  r.frequencies_hz = numbers_from(j.at("frequencies_hz"));
  r.evaluations = j.at("evaluations").get<std::vector<Evaluation>>();
  r.stht_frequency_hz = numbers_from(j.at("stht_curve").at("frequency_hz"));
  r.stht = numbers_from(j.at("stht_curve").at("stht"));
  // Not carried by a DDS result (its message holds the warnings): optional.
  r.disc_selection = j.value("disc_selection", std::string());
  if (j.contains("flat_band_deg"))
    for (const auto& [label, edges] : j.at("flat_band_deg").items())
      r.flat_bands.push_back({label, number_from(edges.at(0)), number_from(edges.at(1)), true});
  r.on_bound = j.value("on_bound", false);
  if (j.contains("warnings")) r.warnings = j.at("warnings").get<std::vector<std::string>>();
  r.nlopt_result = j.at("nlopt_result").get<std::string>();
  if (j.contains("message")) r.message = j.at("message").get<std::string>();
  r.elapsed_s = number_from(j.at("elapsed_s"));
}

json to_json(const JobResult& r) {
  json j;
  to_json(j, r);
  return j;
}

void to_json(json& j, const JobSpec& s) {
  j = json::object();
  const bool custom_body = s.body_mass_kg != 0.0 || s.stature_m != 0.0;
  for_each_field([&](const auto& row) {
    if (row.json.empty()) return;
    if (custom_body && row.key == "occupant") return;  // the preset is not used: it is not written
    const json::json_pointer p{std::string(row.json)};
    if constexpr (Field<std::decay_t<decltype(row.of(s))>>::optional_number) {
      if (row.of(s)) j[p] = *row.of(s);  // unset: not written
    } else {
      j[p] = row.of(s);
    }
  });
}

json to_json(const JobSpec& s) {
  json j;
  to_json(j, s);
  return j;
}

namespace {

[[noreturn]] void reject(std::string_view key, std::string_view why) {
  throw std::invalid_argument(fmt::format("invalid field '{}' ({}): {}", key, where(key), why));
}

// The keys of an object (at `pointer`) must be rows' JSON pointers or lead to them; arrays must hold
// exactly the rows below them.
void check_known(const json& node, const std::string& pointer) {
  std::size_t below = 0;
  bool known = false, indexed = false;
  for_each_field([&](const auto& row) {
    const std::string_view p = row.json;
    if (p.empty()) return;
    if (p == pointer) known = true;
    if (p.size() > pointer.size() + 1 && p.starts_with(pointer) && p[pointer.size()] == '/') {
      ++below;
      indexed = std::isdigit(static_cast<unsigned char>(p[pointer.size() + 1])) != 0;
    }
  });
  const std::string name = pointer.empty() ? "request" : "field '" + pointer.substr(1) + "'";
  if (known) return;  // a leaf: its type is checked when it is read
  if (below == 0) throw std::invalid_argument("unknown " + name);
  if (indexed) {
    if (!node.is_array() || node.size() != below)
      throw std::invalid_argument(fmt::format("{} must be an array of {} values", name, below));
    return;
  }
  if (!node.is_object()) throw std::invalid_argument(name + " must be a JSON object");
  for (const auto& [k, v] : node.items()) check_known(v, pointer + "/" + k);
}

template <class T>
void read(const json& v, const Field<T>& row, JobSpec& s) {
  if constexpr (std::is_same_v<T, double>) {
    if (!v.is_number()) reject(row.key, "must be a number");
    row.at(s) = v.get<double>();
  } else if constexpr (Field<T>::optional_number) {
    // null is unset, as a missing key is.
    if (v.is_null()) return;
    if (!v.is_number()) reject(row.key, fmt::format("must be a number, or null for {}", row.unset));
    row.at(s) = v.get<double>();
  } else if constexpr (std::is_same_v<T, int>) {
    if (!v.is_number_integer()) reject(row.key, "must be an integer");
    // Beyond int, get<int>() would wrap (4294967396 -> 100), and get<int64_t>() wraps an unsigned beyond
    // int64 (18446744073709551615 -> -1): compare in the number's own type and print it as written.
    const bool fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <=
                                                   static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                                             : v.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                                   v.get<std::int64_t>() <= std::numeric_limits<int>::max();
    if (!fits) reject(row.key, fmt::format("must be within {}..{} (got {})", row.min, row.max, v.dump()));
    row.at(s) = v.get<int>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!v.is_string()) reject(row.key, "must be a string");
    row.at(s) = v.get<std::string>();
  } else {
    try {
      row.at(s) = v.get<T>();
    } catch (const std::invalid_argument& e) {
      reject(row.key, e.what());
    }
  }
}

}  // namespace

void from_json(const json& j, JobSpec& s) {
  if (!j.is_object()) throw std::invalid_argument("request must be a JSON object");
  check_known(j, "");
  s = JobSpec{};
  for_each_field([&](const auto& row) {
    if (row.json.empty()) return;
    const json::json_pointer p{std::string(row.json)};
    if (j.contains(p)) read(j.at(p), row, s);
  });
  if (j.contains("occupant") && (s.body_mass_kg != 0.0 || s.stature_m != 0.0))
    reject("occupant", "a custom body (body_mass_kg, stature_m) replaces the preset: give one or the other");
}

JobSpec spec_from_json(const json& j) {
  JobSpec s = j.get<JobSpec>();
  validate(s);
  return s;
}

}  // namespace seatpan::app
