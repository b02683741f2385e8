#include "seatpan/dds/result_sample.hpp"

#include <fmt/format.h>
#include <cstring>
#include <stdexcept>

namespace seatpan::dds {

namespace {

template <std::size_t N>
void copy_text(char (&dst)[N], std::string_view text, std::string_view field) {
  if (text.size() >= N)
    throw std::length_error(
        fmt::format("result field '{}' is {} characters long, the limit is {}", field, text.size(), N - 1));
  std::memcpy(dst, text.data(), text.size());
  dst[text.size()] = '\0';
}

template <std::size_t N>
void copy_message(char (&dst)[N], std::string_view text) {
  if (text.size() >= N) {
    // The first N - 4 characters, then "..." and the terminator: exactly N characters.
    std::memcpy(dst, text.data(), N - 4);
    std::memcpy(dst + (N - 4), "...", 4);
  } else {
    std::memcpy(dst, text.data(), text.size());
    dst[text.size()] = '\0';
  }
}

template <typename Seq, typename T>
void point_to(Seq& seq, std::vector<T>& v, std::size_t bound, std::string_view field) {
  if (v.size() > bound)
    throw std::length_error(
        fmt::format("result field '{}' has {} entries, the limit is {}", field, v.size(), bound));
  seq._maximum = seq._length = static_cast<std::uint32_t>(v.size());
  seq._buffer = v.empty() ? nullptr : v.data();
  seq._release = false;
}

template <typename Seq>
std::vector<double> doubles(const Seq& seq) {
  return std::vector<double>(seq._buffer, seq._buffer + seq._length);
}

}  // namespace

ResultSample::ResultSample(const Answer& a, const Correlation& c, const ServiceIdentity& who) {
  const app::JobResult& r = a.result;
  copy_text(s_.client_id, c.client_id, "client_id");
  copy_text(s_.request_id, c.request_id, "request_id");
  s_.seq = c.seq;
  s_.status = a.status;
  copy_message(s_.message, a.message);
  s_.optimal_angle_deg = r.optimal_angle_deg;
  s_.objective = r.objective;
  s_.stht_term = r.stht_term;
  s_.pressure_term = r.pressure_term;
  s_.stht_peak = r.stht_peak;
  s_.stht_peak_frequency_hz = r.stht_peak_frequency_hz;
  s_.disc_pressure_max_mpa = r.disc_pressure_max_mpa;
  copy_text(s_.disc_pressure_level, r.disc_pressure_level, "disc_pressure_level");
  frequencies_ = r.frequencies_hz;
  point_to(s_.frequencies_hz, frequencies_, seatpan_MAX_MODES, "frequencies_hz");
  evaluations_.reserve(r.evaluations.size());
  for (const auto& e : r.evaluations)
    evaluations_.push_back({e.angle_deg, e.objective, e.stht_peak, e.disc_pressure_max_mpa});
  point_to(s_.evaluations, evaluations_, seatpan_EVALUATIONS_BOUND, "evaluations");
  stht_frequency_ = r.stht_frequency_hz;
  point_to(s_.stht_frequency_hz, stht_frequency_, seatpan_MAX_POINTS, "stht_frequency_hz");
  stht_ = r.stht;
  point_to(s_.stht, stht_, seatpan_MAX_POINTS, "stht");
  copy_text(s_.nlopt_result, r.nlopt_result, "nlopt_result");
  s_.elapsed_s = r.elapsed_s;
  s_.cached = a.cached;
  copy_text(s_.service_id, who.service_id, "service_id");
  copy_text(s_.service_version, who.version, "service_version");
}

Answer answer_from_sample(const seatpan_DesignResult& s) {
  Answer a;
  a.status = s.status;
  a.message = s.message;
  a.cached = s.cached;
  app::JobResult& r = a.result;
  r.optimal_angle_deg = s.optimal_angle_deg;
  r.objective = s.objective;
  r.stht_term = s.stht_term;
  r.pressure_term = s.pressure_term;
  r.stht_peak = s.stht_peak;
  r.stht_peak_frequency_hz = s.stht_peak_frequency_hz;
  r.disc_pressure_max_mpa = s.disc_pressure_max_mpa;
  r.disc_pressure_level = s.disc_pressure_level;
  r.frequencies_hz = doubles(s.frequencies_hz);
  for (std::uint32_t i = 0; i < s.evaluations._length; ++i) {
    const auto& e = s.evaluations._buffer[i];
    r.evaluations.push_back(
        {e.angle_deg, e.objective, e.stht_peak, e.disc_pressure_max_mpa, {}});  // no level on the wire
  }
  r.stht_frequency_hz = doubles(s.stht_frequency_hz);
  r.stht = doubles(s.stht);
  r.nlopt_result = s.nlopt_result;
  r.elapsed_s = s.elapsed_s;
  return a;
}

}  // namespace seatpan::dds
