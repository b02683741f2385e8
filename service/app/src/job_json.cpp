#include "seatpan/app/job_json.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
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

// {"angle_deg": 12.3, ...}: a design vector by the job fields it sets.
json design_object(const std::vector<DesignValue>& vars, const std::vector<double>& x) {
  json d = json::object();
  for (std::size_t i = 0; i < vars.size() && i < x.size(); ++i) d[vars[i].key] = number(x[i]);
  return d;
}

json pareto_json(const JobResult& r, const std::vector<ParetoDesign>& points) {
  json a = json::array();
  for (const auto& p : points)
    a.push_back(
        {{"design", design_object(r.design, p.design)},
         {"terms", {{r.pareto_terms.at(0), number(p.first)}, {r.pareto_terms.at(1), number(p.second)}}},
         {"subproblem", p.subproblem}});
  return a;
}

// The n-variable search's part of a result: "design" (the contract's), the variables searched, the
// constraints at the optimum and, with a front, "pareto" and "pareto_removed".
void add_design_json(json& j, const JobResult& r) {
  std::vector<double> x;
  json vars = json::array();
  for (const auto& v : r.design) {
    x.push_back(v.value);
    vars.push_back({{"name", v.name},
                    {"key", v.key},
                    {"unit", v.unit},
                    {"varied", v.varied},
                    {"lower", number(v.lower)},
                    {"upper", number(v.upper)},
                    {"at_bound", v.at_bound}});
  }
  j["design"] = design_object(r.design, x);
  j["design_variables"] = vars;
  json c = json::array();
  for (const auto& k : r.constraints)
    c.push_back({{"name", k.name}, {"g", number(k.value)}, {"satisfied", k.satisfied}});
  j["constraints"] = c;
  if (!r.pareto_terms.empty()) {
    j["pareto_terms"] = r.pareto_terms;
    j["pareto"] = pareto_json(r, r.pareto);
    j["pareto_removed"] = pareto_json(r, r.pareto_removed);
  }
}

void read_design_json(const json& j, JobResult& r) {
  if (!j.contains("design_variables")) return;
  for (const auto& v : j.at("design_variables")) {
    DesignValue d;
    d.name = v.at("name").get<std::string>();
    d.key = v.at("key").get<std::string>();
    d.unit = v.at("unit").get<std::string>();
    d.varied = v.at("varied").get<bool>();
    d.lower = number_from(v.at("lower"));
    d.upper = number_from(v.at("upper"));
    d.at_bound = v.at("at_bound").get<bool>();
    d.value = number_from(j.at("design").at(d.key));
    r.design.push_back(d);
  }
  for (const auto& c : j.at("constraints"))
    r.constraints.push_back(
        {c.at("name").get<std::string>(), number_from(c.at("g")), c.at("satisfied").get<bool>()});
  if (!j.contains("pareto_terms")) return;
  r.pareto_terms = j.at("pareto_terms").get<std::vector<std::string>>();
  for (const auto* key : {"pareto", "pareto_removed"})
    for (const auto& p : j.at(key)) {
      ParetoDesign d;
      for (const auto& v : r.design) d.design.push_back(number_from(p.at("design").at(v.key)));
      d.first = number_from(p.at("terms").at(r.pareto_terms.at(0)));
      d.second = number_from(p.at("terms").at(r.pareto_terms.at(1)));
      d.subproblem = p.at("subproblem").get<std::string>();
      (std::string(key) == "pareto" ? r.pareto : r.pareto_removed).push_back(std::move(d));
    }
}

}  // namespace

void to_json(json& j, const Evaluation& e) {
  j = {{"angle_deg", number(e.angle_deg)},
       {"objective", number(e.objective)},
       {"stht_peak", number(e.stht_peak)},
       {"disc_pressure_max_mpa", number(e.disc_pressure_max_mpa)},
       {"disc_pressure_level", e.disc_pressure_level}};
  // The comfort figures only where they were computed (a comfort term weighted): a job without them
  // reads as it always did.
  if (std::isfinite(e.head_aw_ms2) || std::isfinite(e.head_vdv_ms175)) {
    j["head_aw_ms2"] = number(e.head_aw_ms2);
    j["head_vdv_ms175"] = number(e.head_vdv_ms175);
  }
  if (!e.design.empty()) j["design"] = numbers(e.design);  // n-variable search only
}

void from_json(const json& j, Evaluation& e) {
  e = {number_from(j.at("angle_deg")), number_from(j.at("objective")), number_from(j.at("stht_peak")),
       number_from(j.at("disc_pressure_max_mpa")), j.value("disc_pressure_level", std::string())};
  if (j.contains("head_aw_ms2")) e.head_aw_ms2 = number_from(j.at("head_aw_ms2"));
  if (j.contains("head_vdv_ms175")) e.head_vdv_ms175 = number_from(j.at("head_vdv_ms175"));
  if (j.contains("design")) e.design = numbers_from(j.at("design"));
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
  if (std::isfinite(r.head_aw_ms2) || std::isfinite(r.head_vdv_ms175)) {
    j["head_aw_term"] = number(r.head_aw_term);
    j["head_vdv_term"] = number(r.head_vdv_term);
    j["head_aw_ms2"] = number(r.head_aw_ms2);
    j["head_vdv_ms175"] = number(r.head_vdv_ms175);
  }
  if (!r.design.empty()) add_design_json(j, r);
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
  // Only in a result with comfort terms (to_json).
  if (j.contains("head_aw_ms2")) {
    r.head_aw_term = number_from(j.at("head_aw_term"));
    r.head_vdv_term = number_from(j.at("head_vdv_term"));
    r.head_aw_ms2 = number_from(j.at("head_aw_ms2"));
    r.head_vdv_ms175 = number_from(j.at("head_vdv_ms175"));
  }
  read_design_json(j, r);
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
    // The design search's fields only when set: a 1-D job's file stays what it always was.
    if constexpr (std::is_same_v<std::decay_t<decltype(row.of(s))>, std::string> ||
                  std::is_same_v<std::decay_t<decltype(row.of(s))>, int>)
      if (row.group == Group::design && row.of(s) == row.of(JobSpec{})) return;
    const json::json_pointer p{std::string(row.json)};
    if constexpr (Field<std::decay_t<decltype(row.of(s))>>::optional_number) {
      if (row.of(s)) j[p] = *row.of(s);  // unset: not written
    } else {
      j[p] = row.of(s);
    }
  });
  // A vibration carried by value (a DDS request's: the service stores its pending jobs in this form).
  if (s.vibration.psd)
    j["excitation"]["values"] = {{"frequency_hz", s.vibration.psd->frequency_hz},
                                 {"psd", s.vibration.psd->density}};
  else if (s.vibration.history)
    j["excitation"]["values"] = {{"time_step_s", s.vibration.history->dt_s},
                                 {"acceleration_ms2", s.vibration.history->acceleration_ms2}};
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

namespace {

// "excitation.values": the vibration's values (to_json's form), not a schema row of its own.
void read_values(const json& v, JobSpec& s) {
  const auto numbers_of = [](const json& a, const char* key) {
    if (!a.is_array()) reject("excitation", fmt::format("values.{} must be an array of numbers", key));
    std::vector<double> out;
    for (const auto& x : a) {
      if (!x.is_number()) reject("excitation", fmt::format("values.{} must be an array of numbers", key));
      out.push_back(x.get<double>());
    }
    return out;
  };
  if (!v.is_object()) reject("excitation", "values must be a JSON object");
  if (v.size() == 2 && v.contains("frequency_hz") && v.contains("psd"))
    s.vibration.psd =
        comfort::Psd{numbers_of(v.at("frequency_hz"), "frequency_hz"), numbers_of(v.at("psd"), "psd")};
  else if (v.size() == 2 && v.contains("time_step_s") && v.contains("acceleration_ms2") &&
           v.at("time_step_s").is_number())
    s.vibration.history = comfort::TimeHistory{v.at("time_step_s").get<double>(),
                                               numbers_of(v.at("acceleration_ms2"), "acceleration_ms2")};
  else
    reject("excitation",
           "values must be {\"frequency_hz\": [...], \"psd\": [...]} or {\"time_step_s\": DT, "
           "\"acceleration_ms2\": [...]}");
}

}  // namespace

void from_json(const json& in, JobSpec& s) {
  if (!in.is_object()) throw std::invalid_argument("request must be a JSON object");
  json j = in;
  std::optional<json> values;
  if (j.contains("excitation") && j["excitation"].is_object() && j["excitation"].contains("values")) {
    values = j["excitation"]["values"];
    j["excitation"].erase("values");
  }
  check_known(j, "");
  s = JobSpec{};
  for_each_field([&](const auto& row) {
    if (row.json.empty()) return;
    const json::json_pointer p{std::string(row.json)};
    if (j.contains(p)) read(j.at(p), row, s);
  });
  if (values) read_values(*values, s);
  if (j.contains("occupant") && (s.body_mass_kg != 0.0 || s.stature_m != 0.0))
    reject("occupant", "a custom body (body_mass_kg, stature_m) replaces the preset: give one or the other");
}

JobSpec spec_from_json(const json& j) {
  JobSpec s = j.get<JobSpec>();
  validate(s);
  return s;
}

}  // namespace seatpan::app
