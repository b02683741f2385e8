#include "seatpan/dds/request_spec.hpp"

#include <fmt/format.h>
#include <cmath>
#include <cstring>

#include "seatpan/optimizer/algorithm.hpp"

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

double finite(double v, std::string_view field) {
  if (!std::isfinite(v)) reject(field, fmt::format("must be finite (got {})", v));
  return v;
}

void within(double v, double lo, double hi, std::string_view field, std::string_view unit) {
  finite(v, field);
  if (v < lo || v > hi) reject(field, fmt::format("must be within {}..{} {} (got {})", lo, hi, unit, v));
}

void one_of(const std::string& v, const std::set<std::string>& allowed, std::string_view field,
            std::string_view context = "") {
  if (allowed.contains(v)) return;
  reject(field, fmt::format("'{}' is not one of {}{}", v, fmt::join(allowed, ", "), context));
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

app::JobSpec spec_from_request(const seatpan_DesignRequest& r, const RequestPolicy& policy) {
  check_ids(r);
  if (r.schema_version != kSchemaVersion)
    reject("schema_version",
           fmt::format("{} is not supported (this service speaks {})", r.schema_version, kSchemaVersion));
  app::JobSpec s;
  s.model = text(r.model, "model");
  one_of(s.model, {"fe", "lumped7", "kim4"}, "model");
  s.mesh = text(r.mesh, "mesh");
  one_of(s.mesh, {"coarse", "default", "fine"}, "mesh");
  one_of(s.mesh, policy.allowed_meshes, "mesh", " (allowed by this service's --allowed-mesh)");
  s.occupant = text(r.occupant, "occupant");
  one_of(s.occupant, {"f05", "m50", "m95"}, "occupant");
  // Empty only from clients that predate the field (see the IDL); anything else must be a known name.
  s.seat_contact = text(r.seat_contact, "seat_contact", true);
  if (s.seat_contact.empty()) s.seat_contact = "rigid";
  one_of(s.seat_contact, {"rigid", "tissue"}, "seat_contact");
  s.calibration = text(r.calibration, "calibration", true);
  if (s.calibration.empty()) s.calibration = "none";
  one_of(s.calibration, {"none", "seated"}, "calibration");
  s.body_mass_kg = finite(r.body_mass_kg, "body_mass_kg");
  s.stature_m = finite(r.stature_m, "stature_m");
  if (s.body_mass_kg != 0.0 || s.stature_m != 0.0) {
    within(s.body_mass_kg, 40.0, 150.0, "body_mass_kg",
           "kg (set both body_mass_kg and stature_m, or neither)");
    within(s.stature_m, 1.40, 2.10, "stature_m", "m (set both body_mass_kg and stature_m, or neither)");
  }
  within(r.angle_min_deg, 0.0, 40.0, "angle_min_deg", "degrees");
  within(r.angle_max_deg, 0.0, 40.0, "angle_max_deg", "degrees");
  if (!(r.angle_min_deg < r.angle_max_deg)) reject("angle_max_deg", "must be above angle_min_deg");
  s.angle_min_deg = r.angle_min_deg;
  s.angle_max_deg = r.angle_max_deg;
  within(r.weight_stht, 0.0, 1e6, "weight_stht", "");
  within(r.weight_pressure, 0.0, 1e6, "weight_pressure", "");
  if (r.weight_stht == 0.0 && r.weight_pressure == 0.0)
    reject("weight_stht", "weight_stht and weight_pressure must not both be zero");
  s.weight_stht = r.weight_stht;
  s.weight_pressure = r.weight_pressure;
  finite(r.rms_g, "rms_g");
  if (!(r.rms_g > 0.0 && r.rms_g <= 1.0))
    reject("rms_g", fmt::format("must be within (0, 1] g (got {})", r.rms_g));
  within(r.fmin_hz, 0.1, 100.0, "fmin_hz", "Hz");
  within(r.fmax_hz, 0.1, 100.0, "fmax_hz", "Hz");
  if (!(r.fmin_hz < r.fmax_hz)) reject("fmax_hz", "must be above fmin_hz");
  s.excitation = {r.rms_g, r.fmin_hz, r.fmax_hz, 0};
  if (r.points < 2 || r.points > kMaxRequestPoints)
    reject("points", fmt::format("must be within 2..{} (got {}; the solver adds points near each resonance, "
                                 "and the curve must fit the {} a DesignResult carries)",
                                 kMaxRequestPoints, r.points, seatpan_MAX_POINTS));
  s.excitation.points = static_cast<int>(r.points);
  s.algorithm = text(r.algorithm, "algorithm");
  // The optimizer's own list of names (derivative-free, deterministic): an unknown name is refused
  // here, not by a worker after the request was queued.
  try {
    optimizer::parse_strategy(s.algorithm);
  } catch (const std::invalid_argument& e) {
    reject("algorithm", e.what());
  }
  finite(r.xtol_deg, "xtol_deg");
  if (!(r.xtol_deg > 0.0 && r.xtol_deg <= 10.0))
    reject("xtol_deg", fmt::format("must be within (0, 10] degrees (got {})", r.xtol_deg));
  s.xtol_deg = r.xtol_deg;
  if (r.maxeval < 1 || r.maxeval > seatpan_MAX_EVALUATIONS)
    reject("maxeval", fmt::format("must be within 1..{} (got {})", seatpan_MAX_EVALUATIONS, r.maxeval));
  s.maxeval = static_cast<int>(r.maxeval);
  // The job's own semantic checks (shared with the CLI) come last; its message already names the field.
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
  copy_bounded(out.occupant, s.occupant, "occupant");
  out.body_mass_kg = s.body_mass_kg;
  out.stature_m = s.stature_m;
  copy_bounded(out.mesh, s.mesh, "mesh");
  copy_bounded(out.seat_contact, s.seat_contact, "seat_contact");
  copy_bounded(out.calibration, s.calibration, "calibration");
  copy_bounded(out.model, s.model, "model");
  copy_bounded(out.algorithm, s.algorithm, "algorithm");
  out.xtol_deg = s.xtol_deg;
  if (s.maxeval < 0) reject("maxeval", "must not be negative");
  out.maxeval = static_cast<std::uint32_t>(s.maxeval);
  // The IDL has no disc field yet: refuse rather than silently answer for the lumbar discs.
  if (s.disc != "lumbar") reject("disc", "the DDS request carries only the default 'lumbar' so far");
}

std::string content_key(const app::JobSpec& s) {
  // %a prints doubles exactly, so two keys are equal only for bit-identical inputs and one revision of
  // the results. The mesh only matters for the FE model; the occupant preset only without a custom body.
  const bool custom = s.body_mass_kg != 0.0 || s.stature_m != 0.0;
  return fmt::format("v{};{};{};{};{:a};{:a};{:a};{:a};{:a};{:a};{:a};{:a};{:a};{};{:a};{};{}",
                     kSchemaVersion, s.model, s.model == "fe" ? s.mesh : "-", custom ? "-" : s.occupant,
                     s.body_mass_kg, s.stature_m, s.angle_min_deg, s.angle_max_deg, s.weight_stht,
                     s.weight_pressure, s.excitation.rms_g, s.excitation.fmin_hz, s.excitation.fmax_hz,
                     s.excitation.points, s.xtol_deg, s.algorithm, s.maxeval) +
         // Appended only when not the default (a request without the field is a "rigid" one).
         (s.model == "fe" && s.seat_contact != "rigid" ? ";" + s.seat_contact : "") +
         (s.model == "fe" && s.calibration != "none" ? ";calibration=" + s.calibration : "") +
         // Answers stored by an older revision of the numbers are not reused (app::kResultsRevision).
         fmt::format(";r{}", app::kResultsRevision);
}

}  // namespace seatpan::dds
