#include "seatpan/dds/request_spec.hpp"

#include <fmt/format.h>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "seatpan/app/schema.hpp"
#include "seatpan/app/vibration.hpp"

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

template <typename Seq>
std::vector<double> doubles(const Seq& seq, std::string_view field) {
  if (seq._length > seatpan_MAX_EXCITATION_POINTS || (seq._length > 0 && seq._buffer == nullptr))
    reject(field, fmt::format("has {} entries, the limit is {}", seq._length, seatpan_MAX_EXCITATION_POINTS));
  return std::vector<double>(seq._buffer, seq._buffer + seq._length);
}

// The comfort block of the request (see the IDL): the vibration by value and the comfort weights.
void read_vibration(const seatpan_DesignRequest& r, app::JobSpec& s) {
  s.weight_head_aw = r.weight_head_aw;
  s.weight_head_vdv = r.weight_head_vdv;
  const std::string kind = text(r.excitation, "excitation", true);
  const std::string road_class = text(r.road_class, "road_class", true);
  auto frequency = doubles(r.excitation_frequency_hz, "excitation_frequency_hz");
  auto values = doubles(r.excitation_values, "excitation_values");
  const auto only = [&](bool road, bool step, bool freq, bool vals) {
    if (!road && (!road_class.empty() || r.road_speed_kmh != 0.0))
      reject("road_class",
             fmt::format("road_class and road_speed_kmh are for excitation road, not '{}'", kind));
    if (!step && r.time_step_s != 0.0)
      reject("time_step_s", fmt::format("is for excitation time, not '{}'", kind));
    if (!freq && !frequency.empty())
      reject("excitation_frequency_hz", fmt::format("is for excitation psd, not '{}'", kind));
    if (!vals && !values.empty())
      reject("excitation_values", fmt::format("are for excitation psd or time, not '{}'", kind));
  };
  if (kind.empty() || kind == "sine") {  // empty: a client that predates the block
    only(false, false, false, false);
    s.vibration = {};
  } else if (kind == "road") {
    only(true, false, false, false);
    // The form app::validate reads (class and speed checked there); {} prints the speed exactly.
    s.vibration = {fmt::format("road:{}:{}", road_class, r.road_speed_kmh), {}, {}};
  } else if (kind == "psd") {
    only(false, false, true, true);
    if (frequency.size() != values.size())
      reject("excitation_values",
             fmt::format("has {} entries for {} frequencies", values.size(), frequency.size()));
    if (frequency.size() < 2) reject("excitation_frequency_hz", "a PSD needs at least 2 points");
    s.vibration = {"psd", comfort::Psd{std::move(frequency), std::move(values)}, {}};
  } else if (kind == "time") {
    only(false, true, false, true);
    s.vibration = {"time", {}, comfort::TimeHistory{r.time_step_s, std::move(values)}};
  } else {
    reject("excitation", fmt::format("'{}' is not one of sine, psd, time, road", kind));
  }
}

// The scalar members of the comfort block; the sequences are RequestSample's.
void write_vibration(seatpan_DesignRequest& out, const app::JobSpec& s) {
  out.weight_head_aw = s.weight_head_aw;
  out.weight_head_vdv = s.weight_head_vdv;
  const std::string& form = s.vibration.form;
  const std::string kind = form.substr(0, form.find(':'));
  copy_bounded(out.excitation, kind, "excitation");
  if (kind == "road") {
    app::comfort_excitation(s);  // the class and speed checked, with the job's message
    const auto second = form.find(':', 5);
    copy_bounded(out.road_class, form.substr(5, second - 5), "road_class");
    out.road_speed_kmh = std::stod(form.substr(second + 1));
  }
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
  read_vibration(r, s);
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
  // Nor the design search's fields: refuse rather than answer a different question.
  if (!s.vary.empty())
    reject("vary", "the DDS request carries no design variables so far: run seatpan optimize --vary locally");
  try {
    write_vibration(out, s);
  } catch (const std::invalid_argument& e) {
    throw InvalidRequest(e.what());
  }
  const std::string kind(out.excitation);
  if (kind == "psd" || kind == "time")
    reject("excitation", fmt::format("'{}' carries values: send it as a RequestSample", kind));
}

RequestSample::RequestSample(const app::JobSpec& s, std::string_view client_id, std::string_view request_id,
                             std::uint64_t seq) {
  app::JobSpec scalars = s;
  scalars.vibration = {};  // fill_request writes everything but the values
  fill_request(r_, scalars, client_id, request_id, seq);
  app::Vibration v;
  try {
    v = app::with_values(s);
  } catch (const std::invalid_argument& e) {
    throw InvalidRequest(e.what());
  }
  const std::string kind = s.vibration.form.substr(0, s.vibration.form.find(':'));
  if (kind == "psd" && v.psd) {
    frequency_ = v.psd->frequency_hz;
    values_ = v.psd->density;
  } else if (kind == "time" && v.history) {
    r_.time_step_s = v.history->dt_s;
    values_ = v.history->acceleration_ms2;
  } else {
    write_vibration(r_, s);
    return;
  }
  copy_bounded(r_.excitation, kind, "excitation");
  for (const auto* x : {&frequency_, &values_})
    if (x->size() > seatpan_MAX_EXCITATION_POINTS)
      reject("excitation", fmt::format("{} has {} points, a request carries at most {}", s.vibration.form,
                                       x->size(), seatpan_MAX_EXCITATION_POINTS));
  const auto point_to = [](auto& seq, std::vector<double>& v) {
    seq._maximum = seq._length = static_cast<std::uint32_t>(v.size());
    seq._buffer = v.empty() ? nullptr : v.data();
    seq._release = false;
  };
  point_to(r_.excitation_frequency_hz, frequency_);
  point_to(r_.excitation_values, values_);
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
         // The comfort block, likewise only when not the default (a request without it is today's): the
         // comfort weights, and the vibration by value (a file's contents, never its path).
         (s.weight_head_aw != 0.0 || s.weight_head_vdv != 0.0
              ? fmt::format(";comfort={:a},{:a}", s.weight_head_aw, s.weight_head_vdv)
              : "") +
         (s.vibration.form != "sine" ? ";excitation=" + app::vibration_key(s) : "") +
         // Answers stored by an older revision of the numbers are not reused (app::kResultsRevision).
         fmt::format(";r{}", app::kResultsRevision);
}

}  // namespace seatpan::dds
