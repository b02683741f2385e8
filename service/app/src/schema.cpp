#include "seatpan/app/schema.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "seatpan/optimizer/algorithm.hpp"
#include "seatpan/spine/anatomy.hpp"

namespace seatpan::app {

namespace {

template <class T>
std::string text_of(const T& v) {
  if constexpr (Unset<T>::optional)
    return v ? text_of(*v) : std::string("unset");
  else if constexpr (Choice<T>)
    return std::string(name(v));
  else if constexpr (std::is_same_v<T, std::string>)
    return v;
  else
    return fmt::format("{:g}", static_cast<double>(v));
}

[[noreturn]] void reject(std::string_view key, std::string_view why) {
  throw std::invalid_argument(fmt::format("invalid field '{}' ({}): {}", key, where(key), why));
}

template <class T>
std::string limits_text(const Field<T>& row) {
  const std::string unit = row.unit.empty() ? "" : " " + std::string(row.unit);
  const double lo = row.min, hi = row.max;
  if (row.lower == Lower::open) return fmt::format("({:g}, {:g}]{}", lo, hi, unit);
  return fmt::format("{:g}..{:g}{}", lo, hi, unit);
}

template <class T>
void check_row(const Field<T>& row, const JobSpec& s) {
  const T& v = row.of(s);
  if constexpr (Field<T>::numeric) {
    if (row.zero_unset && v == T{}) return;
    const bool finite = std::isfinite(static_cast<double>(v));
    const bool above = row.lower == Lower::open ? v > row.min : v >= row.min;
    if (!finite || !above || v > row.max)
      reject(row.key, fmt::format("must be within {}{} (got {})", limits_text(row),
                                  row.zero_unset ? ", or 0 for none" : "", text_of(v)));
  } else if constexpr (Field<T>::optional_number) {
    if (!v) return;
    const double x = *v;
    const bool above = row.lower == Lower::open ? x > row.min : x >= row.min;
    if (!std::isfinite(x) || !above || x > row.max)
      reject(row.key, fmt::format("must be within {}, or unset for {} (got {})", limits_text(row), row.unset,
                                  text_of(x)));
  } else if constexpr (Choice<T>) {
    if (static_cast<std::size_t>(v) >= Names<T>::values.size())
      reject(row.key, fmt::format("is not one of {}", name_list<T>()));
  }
}

// The seat's fields: a lumbar support is part of a backrest, the foam is the cushion's, and a lumped
// model has no seat (a value given for it would be ignored).
void check_seat(const JobSpec& s) {
  if (s.model != Model::fe) {
    const auto refuse_set = [&](bool set, std::string_view key) {
      if (set)
        reject(key, fmt::format("applies to model fe only ({} has no seat): leave it unset", name(s.model)));
    };
    refuse_set(s.back_angle_deg.has_value(), "back_angle_deg");
    refuse_set(s.lumbar_support_mm != 0.0, "lumbar_support_mm");
    refuse_set(s.cushion_stiffness_n_per_mm3.has_value(), "cushion_stiffness_n_per_mm3");
    refuse_set(s.cushion_damping_n_s_per_mm3.has_value(), "cushion_damping_n_s_per_mm3");
    refuse_set(s.spine_share.has_value(), "spine_share");
  }
  if (s.lumbar_support_mm > 0.0 && !s.back_angle_deg)
    reject("lumbar_support_mm",
           fmt::format("{:g} mm needs a backrest: set back_angle_deg too (a lumbar support is part of one)",
                       s.lumbar_support_mm));
  for (const auto& [set, key] :
       {std::pair{s.cushion_stiffness_n_per_mm3.has_value(), std::string_view("cushion_stiffness_n_per_mm3")},
        std::pair{s.cushion_damping_n_s_per_mm3.has_value(),
                  std::string_view("cushion_damping_n_s_per_mm3")}})
    if (set && s.seat_contact != SeatContact::cushion)
      reject(key,
             fmt::format("is the cushion's foam: needs seat_contact cushion (got {})", name(s.seat_contact)));
}

void check_relations(const JobSpec& s) {
  // A custom body: both fields, a body the spine carries, and no preset to ignore.
  const bool has_mass = s.body_mass_kg != 0.0, has_stature = s.stature_m != 0.0;
  if (has_mass && !has_stature) reject("stature_m", "must be given with body_mass_kg (both or neither)");
  if (has_stature && !has_mass) reject("body_mass_kg", "must be given with stature_m (both or neither)");
  if (has_mass) {
    const double bmi = s.body_mass_kg / (s.stature_m * s.stature_m);
    // The limit itself is accepted: 58.8 kg at 1.40 m is BMI 30 up to round-off.
    if (bmi > kMaxBodyMassIndex * (1.0 + 1e-12))
      reject("body_mass_kg",
             fmt::format("{:g} kg at {:g} m is a body-mass index of {:.1f} kg/m^2; the model carries at most "
                         "{:g} (a heavier trunk for its stature buckles the spine under its own weight): at "
                         "{:g} m at most {:.1f} kg",
                         s.body_mass_kg, s.stature_m, bmi, kMaxBodyMassIndex, s.stature_m,
                         kMaxBodyMassIndex * s.stature_m * s.stature_m));
    if (s.occupant != JobSpec{}.occupant)
      reject("occupant",
             fmt::format("'{}' would be ignored: a custom body (body_mass_kg, stature_m) replaces "
                         "the preset; give one or the other",
                         name(s.occupant)));
  }
  if (!(s.angle_min_deg < s.angle_max_deg))
    reject("angle_max_deg", fmt::format("must be above angle_min_deg ({:g} deg)", s.angle_min_deg));
  if (s.weight_stht == 0.0 && s.weight_pressure == 0.0)
    reject("weight_stht", "weight_stht and weight_pressure must not both be zero");
  if (!(s.excitation.fmin_hz < s.excitation.fmax_hz))
    reject("fmax_hz", fmt::format("must be above fmin_hz ({:g} Hz)", s.excitation.fmin_hz));
  if (s.calibration != Calibration::none && s.model != Model::fe)
    reject("calibration", "applies to model fe only");
  // A body fitted on the tissue seat may sit on the cushion (the same body on foam): the spine accepts it.
  if (s.calibration != Calibration::none && s.seat_contact == SeatContact::tissue)
    reject("calibration", fmt::format("'{}' sets the seat contact itself: leave seat_contact at rigid (or "
                                      "cushion: the same body on foam)",
                                      name(s.calibration)));
  check_seat(s);
  // The FE-only options of a lumped model would be ignored: only their defaults are accepted.
  if (s.model != Model::fe) {
    if (s.mesh != JobSpec{}.mesh)
      reject("mesh", fmt::format("applies to model fe only ({} has no mesh): leave it at {}", name(s.model),
                                 name(JobSpec{}.mesh)));
    if (s.seat_contact != JobSpec{}.seat_contact)
      reject("seat_contact", fmt::format("applies to model fe only ({} has no seat contact): leave it at {}",
                                         name(s.model), name(JobSpec{}.seat_contact)));
  }
  if (s.model == Model::fe) {
    // all | a region | a level of the anatomy's joints (the FE model has a disc at every joint but C1-C2,
    // which the objective refuses at the first evaluation, naming it).
    std::set<std::string> names = {"all"};
    for (const auto& j : spine::default_anatomy().joints) names.insert({j.level, j.region});
    if (!names.contains(s.disc)) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      reject("disc", fmt::format("'{}' is not one of {}", s.disc, list));
    }
  } else if (s.disc != JobSpec{}.disc) {
    reject("disc", fmt::format("applies to model fe only ({} has no discs): leave it at {}", name(s.model),
                               JobSpec{}.disc));
  }
  try {
    optimizer::parse_strategy(s.algorithm);
  } catch (const std::invalid_argument& e) {
    reject("algorithm", e.what());
  }
}

// "/range_deg/0" -> "range_deg[0]", "/excitation/rms_g" -> "excitation.rms_g".
std::string json_path(std::string_view pointer) {
  std::string out;
  std::size_t i = 1;
  while (i <= pointer.size()) {
    const std::size_t j = std::min(pointer.find('/', i), pointer.size());
    const std::string_view token = pointer.substr(i, j - i);
    const bool index = !token.empty() && token.find_first_not_of("0123456789") == std::string_view::npos;
    out += index ? "[" + std::string(token) + "]" : (out.empty() ? "" : ".") + std::string(token);
    i = j + 1;
  }
  return out;
}

}  // namespace

std::string where(std::string_view key) {
  std::string out;
  for_each_field([&](const auto& row) {
    if (row.key != key) return;
    if (!row.json.empty() && json_path(row.json) != key) out = json_path(row.json);
    const std::string_view flags = row.flags.substr(0, row.flags.find(','));
    if (!flags.empty()) out += (out.empty() ? "" : ", ") + std::string(flags);
  });
  for (const auto& p : kPairOptions)
    if (p.first == key || p.second == key)
      out += fmt::format(
          "{}{} {}", out.empty() ? "" : ", ", p.flag,
          p.value_names.substr(p.first == key ? 0 : p.value_names.find(',') + 1,
                               p.first == key ? p.value_names.find(',') : std::string_view::npos));
  return out;
}

void validate(const JobSpec& spec) {
  for_each_field([&](const auto& row) { check_row(row, spec); });
  check_relations(spec);
}

std::string markdown_table() {
  std::string t =
      "| field | unit | default | limits | job file | options | why |\n"
      "|---|---|---|---|---|---|---|\n";
  const JobSpec defaults;
  for_each_field([&](const auto& row) {
    using T = std::decay_t<decltype(row.of(defaults))>;
    std::string limits;
    if constexpr (Field<T>::numeric)
      limits = (row.zero_unset ? "0 or " : "") + limits_text(row);
    else if constexpr (Field<T>::optional_number)
      limits = "unset or " + limits_text(row);
    else if constexpr (Choice<T>)
      limits = name_list<T>();
    else
      limits = row.choices.empty() ? optimizer::valid_algorithm_names() : std::string(row.choices);
    std::string default_text = text_of(row.of(defaults));
    if constexpr (Field<T>::optional_number)
      if (!row.of(defaults)) default_text = "unset: " + std::string(row.unset);
    std::string options;
    for (const char c : row.flags) options += c == ',' ? std::string(", ") : std::string(1, c);
    for (const auto& p : kPairOptions)
      if (p.first == row.key || p.second == row.key)
        options += (options.empty() ? "" : ", ") + std::string(p.flag) + " " + std::string(p.value_names);
    t += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} |\n", row.key, row.unit.empty() ? "-" : row.unit,
                     default_text, limits, row.json.empty() ? "-" : "`" + json_path(row.json) + "`",
                     options.empty() ? "-" : options, row.reason);
  });
  return t;
}

}  // namespace seatpan::app
