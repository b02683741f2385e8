#include "seatpan/dds/request_spec.hpp"

#include <fmt/format.h>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "seatpan/app/schema.hpp"

namespace seatpan::dds {

namespace {

[[noreturn]] void reject(std::string_view field, std::string_view why) {
  throw InvalidRequest(fmt::format("invalid field '{}': {}", field, why));
}

// A bounded string from the wire: must be NUL-terminated inside its array (a local writer could hand
// over a full array), printable ASCII, and non-empty when required.
template <std::size_t N>
std::string text(const char (&s)[N], std::string_view field, bool allow_empty = false) {
  const std::size_t n = strnlen(s, N);
  if (n == N) reject(field, fmt::format("is not terminated within its bound of {} characters", N - 1));
  if (n == 0 && !allow_empty) reject(field, "must not be empty");
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x21 || c > 0x7e)
      reject(field, fmt::format("contains a non-printable or space character at {}", i));
  }
  return std::string(s, n);
}

// An enumerated field from the wire: a known name (empty = `empty_is`, for fields older clients lack).
template <app::Choice E>
E choice(std::string_view key, const std::string& v, std::optional<E> empty_is = std::nullopt) {
  if (v.empty() && empty_is) return *empty_is;
  if (const auto e = app::parse<E>(v)) return *e;
  reject(key, fmt::format("'{}' is not one of {}", v, app::name_list<E>()));
}

// An optional number from the wire: a has_ flag and the value. A value without its flag would be ignored:
// refused. An older client sends neither (both 0).
std::optional<double> optional_number(bool has, double v, std::string_view key) {
  if (has) return v;
  if (v != 0.0)
    reject(key, fmt::format("{} is given without has_{} (set the flag, or send 0 for unset)", v, key));
  return std::nullopt;
}

// A count from the wire (unsigned long) into the job's int: larger than any limit is refused here, the
// limits themselves are app::validate's.
int count(std::uint32_t v, std::string_view key) {
  if (v > static_cast<std::uint32_t>(std::numeric_limits<int>::max()))
    reject(key, fmt::format("{} is out of range", v));
  return static_cast<int>(v);
}

}  // namespace

void copy_bounded(char* dst, std::size_t capacity, std::string_view text, std::string_view field) {
  if (text.size() + 1 > capacity)
    reject(field, fmt::format("is {} characters long, the limit is {}", text.size(), capacity - 1));
  std::memcpy(dst, text.data(), text.size());
  dst[text.size()] = '\0';
}

void check_ids(const seatpan_DesignRequest& r) {
  text(r.client_id, "client_id");
  text(r.request_id, "request_id");
}

// Wire checks only (ids, schema version, terminated printable strings, names, this service's meshes);
// every limit is app::validate's, the same as for the command line and the job file.
app::JobSpec spec_from_request(const seatpan_DesignRequest& r, const RequestPolicy& policy) {
  check_ids(r);
  if (r.schema_version != kSchemaVersion)
    reject("schema_version",
           fmt::format("{} is not supported (this service speaks {})", r.schema_version, kSchemaVersion));
  app::JobSpec s;
  s.model = choice<app::Model>("model", text(r.model, "model"));
  s.mesh = choice<app::Mesh>("mesh", text(r.mesh, "mesh"));
  if (!policy.allowed_meshes.contains(std::string(app::name(s.mesh))))
    reject("mesh", fmt::format("'{}' is not one of {} (allowed by this service's --allowed-mesh)",
                               app::name(s.mesh), fmt::join(policy.allowed_meshes, ", ")));
  s.occupant = choice<app::Occupant>("occupant", text(r.occupant, "occupant"));
  // Empty only from clients that predate the field (see the IDL): the default they knew.
  s.seat_contact = choice<app::SeatContact>("seat_contact", text(r.seat_contact, "seat_contact", true),
                                            app::SeatContact::rigid);
  s.calibration = choice<app::Calibration>("calibration", text(r.calibration, "calibration", true),
                                           app::Calibration::none);
  s.body_mass_kg = r.body_mass_kg;
  s.stature_m = r.stature_m;
  // A preset next to a custom body is what every client sends (the IDL: ignored then); the job keeps the
  // default, which is what it means.
  if (s.body_mass_kg != 0.0 || s.stature_m != 0.0) s.occupant = app::JobSpec{}.occupant;
  s.angle_min_deg = r.angle_min_deg;
  s.angle_max_deg = r.angle_max_deg;
  s.weight_stht = r.weight_stht;
  s.weight_pressure = r.weight_pressure;
  s.excitation = {r.rms_g, r.fmin_hz, r.fmax_hz, count(r.points, "points")};
  s.algorithm = text(r.algorithm, "algorithm");
  s.xtol_deg = r.xtol_deg;
  s.maxeval = count(r.maxeval, "maxeval");
  s.back_angle_deg = optional_number(r.has_back_angle_deg, r.back_angle_deg, "back_angle_deg");
  s.lumbar_support_mm = r.lumbar_support_mm;
  s.cushion_stiffness_n_per_mm3 = optional_number(
      r.has_cushion_stiffness_n_per_mm3, r.cushion_stiffness_n_per_mm3, "cushion_stiffness_n_per_mm3");
  s.cushion_damping_n_s_per_mm3 = optional_number(
      r.has_cushion_damping_n_s_per_mm3, r.cushion_damping_n_s_per_mm3, "cushion_damping_n_s_per_mm3");
  s.spine_share = optional_number(r.has_spine_share, r.spine_share, "spine_share");
  try {
    app::validate(s);
  } catch (const std::invalid_argument& e) {
    throw InvalidRequest(e.what());
  }
  return s;
}

void fill_request(seatpan_DesignRequest& out, const app::JobSpec& s, std::string_view client_id,
                  std::string_view request_id, std::uint64_t seq) {
  out = seatpan_DesignRequest{};
  copy_bounded(out.client_id, client_id, "client_id");
  copy_bounded(out.request_id, request_id, "request_id");
  out.seq = seq;
  out.schema_version = kSchemaVersion;
  out.angle_min_deg = s.angle_min_deg;
  out.angle_max_deg = s.angle_max_deg;
  out.weight_stht = s.weight_stht;
  out.weight_pressure = s.weight_pressure;
  out.rms_g = s.excitation.rms_g;
  out.fmin_hz = s.excitation.fmin_hz;
  out.fmax_hz = s.excitation.fmax_hz;
  if (s.excitation.points < 0) reject("points", "must not be negative");
  out.points = static_cast<std::uint32_t>(s.excitation.points);
  copy_bounded(out.occupant, app::name(s.occupant), "occupant");
  out.body_mass_kg = s.body_mass_kg;
  out.stature_m = s.stature_m;
  copy_bounded(out.mesh, app::name(s.mesh), "mesh");
  copy_bounded(out.seat_contact, app::name(s.seat_contact), "seat_contact");
  copy_bounded(out.calibration, app::name(s.calibration), "calibration");
  copy_bounded(out.model, app::name(s.model), "model");
  copy_bounded(out.algorithm, s.algorithm, "algorithm");
  out.xtol_deg = s.xtol_deg;
  if (s.maxeval < 0) reject("maxeval", "must not be negative");
  out.maxeval = static_cast<std::uint32_t>(s.maxeval);
  out.has_back_angle_deg = s.back_angle_deg.has_value();
  out.back_angle_deg = s.back_angle_deg.value_or(0.0);
  out.lumbar_support_mm = s.lumbar_support_mm;
  out.has_cushion_stiffness_n_per_mm3 = s.cushion_stiffness_n_per_mm3.has_value();
  out.cushion_stiffness_n_per_mm3 = s.cushion_stiffness_n_per_mm3.value_or(0.0);
  out.has_cushion_damping_n_s_per_mm3 = s.cushion_damping_n_s_per_mm3.has_value();
  out.cushion_damping_n_s_per_mm3 = s.cushion_damping_n_s_per_mm3.value_or(0.0);
  out.has_spine_share = s.spine_share.has_value();
  out.spine_share = s.spine_share.value_or(0.0);
  // The IDL has no disc field yet: refuse rather than silently answer for the lumbar discs.
  if (s.disc != "lumbar") reject("disc", "the DDS request carries only the default 'lumbar' so far");
}

namespace {

// ";back_angle_deg=0x1.4p+4" for each seat field that is set (a lumped model refuses them all).
std::string seat_key(const app::JobSpec& s) {
  std::string key;
  const auto add = [&](std::string_view name, std::optional<double> v) {
    if (v) key += fmt::format(";{}={:a}", name, *v);
  };
  add("back_angle_deg", s.back_angle_deg);
  add("lumbar_support_mm", s.lumbar_support_mm != 0.0 ? std::optional(s.lumbar_support_mm) : std::nullopt);
  add("cushion_stiffness_n_per_mm3", s.cushion_stiffness_n_per_mm3);
  add("cushion_damping_n_s_per_mm3", s.cushion_damping_n_s_per_mm3);
  add("spine_share", s.spine_share);
  return key;
}

}  // namespace

std::string content_key(const app::JobSpec& s) {
  // %a prints doubles exactly, so two keys are equal only for bit-identical inputs and one revision of
  // the results. The mesh only matters for the FE model; the occupant preset only without a custom body.
  const bool custom = s.body_mass_kg != 0.0 || s.stature_m != 0.0;
  const bool fe = s.model == app::Model::fe;
  return fmt::format("v{};{};{};{};{:a};{:a};{:a};{:a};{:a};{:a};{:a};{:a};{:a};{};{:a};{};{}",
                     kSchemaVersion, app::name(s.model), fe ? app::name(s.mesh) : "-",
                     custom ? "-" : app::name(s.occupant), s.body_mass_kg, s.stature_m, s.angle_min_deg,
                     s.angle_max_deg, s.weight_stht, s.weight_pressure, s.excitation.rms_g,
                     s.excitation.fmin_hz, s.excitation.fmax_hz, s.excitation.points, s.xtol_deg, s.algorithm,
                     s.maxeval) +
         // Appended only when not the default (a request without the field is a "rigid" one).
         (fe && s.seat_contact != app::SeatContact::rigid ? ";" + std::string(app::name(s.seat_contact))
                                                          : "") +
         (fe && s.calibration != app::Calibration::none
              ? ";calibration=" + std::string(app::name(s.calibration))
              : "") +
         // The seat, each only when set (a request without it keeps the key it had before the fields).
         seat_key(s) +
         // Answers stored by an older revision of the numbers are not reused (app::kResultsRevision).
         fmt::format(";r{}", app::kResultsRevision);
}

}  // namespace seatpan::dds
