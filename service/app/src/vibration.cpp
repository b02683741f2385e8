#include "seatpan/app/vibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <variant>

#include "seatpan/app/schema.hpp"
#include "seatpan/comfort/excitation_files.hpp"
#include "seatpan/comfort/road_profile.hpp"
#include "seatpan/comfort/time_metrics.hpp"

namespace seatpan::app {

namespace {

[[noreturn]] void reject(std::string_view why) {
  throw std::invalid_argument(fmt::format("invalid field 'excitation' ({}): {}", where("excitation"), why));
}

std::string usage(const std::string& form) {
  return fmt::format("'{}' is not one of {} (class A-E, 0 < KMH <= 300, e.g. road:C:60)", form,
                     kVibrationForms);
}

// "kind:rest" -> kind ("sine", "psd", ...), rest (the file, or the road's "CLASS:KMH"; "" without ':').
std::pair<std::string, std::string> split_form(const std::string& form) {
  const auto colon = form.find(':');
  if (colon == std::string::npos) return {form, ""};
  return {form.substr(0, colon), form.substr(colon + 1)};
}

struct RoadCase {
  comfort::RoadClass road;
  double speed_kmh;
};

RoadCase parse_road(const std::string& form, const std::string& rest) {
  const auto colon = rest.find(':');
  if (colon == std::string::npos) reject(usage(form));
  comfort::RoadClass road{};
  try {
    road = comfort::parse_road_class(rest.substr(0, colon));
  } catch (const std::invalid_argument& e) {
    reject(e.what());
  }
  const std::string kmh = rest.substr(colon + 1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(kmh.data(), kmh.data() + kmh.size(), v);
  // (0, 300] km/h: the range road_floor_psd documents (the quarter car is a road vehicle's).
  if (kmh.empty() || ec != std::errc() || ptr != kmh.data() + kmh.size() || !(v > 0 && v <= 300))
    reject(fmt::format("road speed '{}' must be a number of km/h in (0, 300]", kmh));
  return {road, v};
}

// The file's refusals are std::runtime_error "FILE:LINE: reason": invalid input of the job.
template <class F>
auto read_file(F&& read) {
  try {
    return read();
  } catch (const std::runtime_error& e) {
    reject(e.what());
  }
}

void check_history(const comfort::TimeHistory& h, const std::string& what) {
  try {
    h.check(what);
  } catch (const std::exception& e) {
    reject(e.what());
  }
  if (h.duration_s() < comfort::kMtvvWindowS)
    reject(fmt::format("{}: too short: {:.4g} s of signal; at least 1 s (the MTVV's running-RMS window)",
                       what, h.duration_s()));
}

void check_psd(const comfort::Psd& p, const std::string& what) {
  try {
    p.check(what);
  } catch (const std::exception& e) {
    reject(e.what());
  }
}

// FNV-1a over the bytes of the doubles, from two offset bases: 128 bits of digest.
std::string digest(const std::vector<double>& a, const std::vector<double>& b) {
  std::uint64_t h1 = 14695981039346656037ull, h2 = 0x9e3779b97f4a7c15ull;
  const auto feed = [&](const std::vector<double>& v) {
    for (double x : v) {
      unsigned char bytes[sizeof(double)];
      std::memcpy(bytes, &x, sizeof x);
      for (unsigned char c : bytes) {
        h1 = (h1 ^ c) * 1099511628211ull;
        h2 = (h2 ^ c) * 1099511628211ull;
      }
    }
  };
  feed(a);
  feed(b);
  return fmt::format("{}:{:016x}{:016x}", a.size() + b.size(), h1, h2);
}

// The comfort figures cover the band common to ISO's 0.5-80 Hz, the FE grid (fmin..fmax) and the input: a
// PSD with nothing there is refused now, not at the first evaluation.
void check_band(const comfort::Psd& p, const JobSpec& spec, const std::string& what) {
  const double lo = std::max(spec.excitation.fmin_hz, 0.5), hi = std::min(spec.excitation.fmax_hz, 80.0);
  if (!(p.fmax_hz() > lo && p.fmin_hz() < hi))
    reject(
        fmt::format("{}'s {:.4g}-{:.4g} Hz has no frequency in the band {:g}-{:g} Hz of the comfort "
                    "figures (ISO 2631-1's 0.5-80 Hz within fmin_hz..fmax_hz)",
                    what, p.fmin_hz(), p.fmax_hz(), lo, hi));
}

comfort::Excitation road_excitation_of(const JobSpec& spec, const std::string& form,
                                       const std::string& rest) {
  const RoadCase r = parse_road(form, rest);
  auto e = comfort::road_excitation(r.road, r.speed_kmh);  // the quarter car's data file: runtime_error
  check_band(std::get<comfort::Psd>(e.input), spec, "the road");
  return e;
}

}  // namespace

Vibration with_values(const JobSpec& spec) {
  Vibration v = spec.vibration;
  const auto parts = split_form(v.form);
  const std::string& kind = parts.first;
  const std::string& file = parts.second;
  if (kind == "psd" && !v.psd) {
    if (file.empty()) reject("'psd' without a file needs its values (psd:FILE.csv)");
    v.psd = read_file([&file] { return comfort::read_psd_csv(file); });
  } else if (kind == "time" && !v.history) {
    if (file.empty()) reject("'time' without a file needs its values (time:FILE.csv)");
    v.history = read_file([&file] { return comfort::read_time_history_csv(file); });
  }
  return v;
}

comfort::Excitation comfort_excitation(const JobSpec& spec) {
  const std::string& form = spec.vibration.form;
  const auto [kind, rest] = split_form(form);
  if ((spec.vibration.psd && kind != "psd") || (spec.vibration.history && kind != "time"))
    reject(fmt::format("'{}' does not take the values of a {}", form,
                       spec.vibration.psd ? "PSD" : "time history"));
  if (kind == "road") return road_excitation_of(spec, form, rest);
  try {
    if (form == "sine")
      return comfort::sine_sweep_excitation({spec.excitation.fmin_hz, spec.excitation.fmax_hz,
                                             spec.excitation.rms_g * comfort::kStandardGravity});
    const double lo = std::max(spec.excitation.fmin_hz, 0.5), hi = std::min(spec.excitation.fmax_hz, 80.0);
    if (kind == "psd") {
      const Vibration v = with_values(spec);
      check_psd(*v.psd, form);
      check_band(*v.psd, spec, "the PSD");
      return comfort::psd_excitation(*v.psd, form);
    }
    if (kind == "time") {
      const Vibration v = with_values(spec);
      check_history(*v.history, form);
      if (!(0.5 * v.history->sample_rate_hz() > lo))
        reject(
            fmt::format("the time history's Nyquist frequency {:g} Hz is below the band {:g}-{:g} Hz of "
                        "the comfort figures",
                        0.5 * v.history->sample_rate_hz(), lo, hi));
      return comfort::time_history_excitation(*v.history, form);
    }
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).starts_with("invalid field")) throw;
    reject(e.what());
  }
  reject(usage(form));
}

std::string vibration_key(const JobSpec& spec) {
  const std::string& form = spec.vibration.form;
  const auto [kind, rest] = split_form(form);
  if (form == "sine") return "sine";
  if (kind == "road") {
    const RoadCase r = parse_road(form, rest);
    return fmt::format("road:{}:{:a}", comfort::road_class_letter(r.road), r.speed_kmh);
  }
  const Vibration v = with_values(spec);
  if (v.psd) return "psd:" + digest(v.psd->frequency_hz, v.psd->density);
  if (v.history) return fmt::format("time:{:a}:", v.history->dt_s) + digest({}, v.history->acceleration_ms2);
  reject(usage(form));
}

bool comfort_weighted(const JobSpec& spec) { return spec.weight_head_aw > 0.0 || spec.weight_head_vdv > 0.0; }

comfort::TransferFunction seat_to_head(const spine::EvaluationResult& r) {
  return comfort::TransferFunction::from_modulus_phase(r.frequency_hz, r.stht, r.phase_deg,
                                                       "the seat-to-head transmissibility");
}

comfort::ComfortMetrics assess_comfort(const spine::EvaluationResult& r, const comfort::Excitation& input) {
  return comfort::assess(seat_to_head(r), input);
}

}  // namespace seatpan::app
