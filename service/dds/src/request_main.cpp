// seatpan-request: publishes one seat-design request, shows its progress, prints its result.
#include <unistd.h>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "seatpan/app/job_json.hpp"
#include "seatpan/dds/answer_json.hpp"
#include "seatpan/dds/client.hpp"

namespace {

using namespace seatpan;

constexpr int kUsageError = 1;  // bad flags, unreadable file, DDS failure
constexpr int kNoAnswer = 7;    // no result within --timeout

app::JobSpec read_spec_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--file: cannot open '" + path + "'");
  try {
    return app::spec_from_json(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("--file '" + path + "': not valid JSON: " + e.what());
  }
}

// A one-line bar on the terminal, redrawn in place; only ever used when stderr is a TTY.
void draw_progress(const dds::ProgressUpdate& p) {
  constexpr int kWidth = 30;
  const int filled = p.max_evaluations
                         ? static_cast<int>(kWidth * std::min(1.0, double(p.evaluations) / p.max_evaluations))
                         : 0;
  fmt::print(stderr, "\r[{:#<{}}{:<{}}] {:>3}/{:<3} best {:6.2f} deg  {:<8}", "", filled, "", kWidth - filled,
             p.evaluations, p.max_evaluations, p.best_angle_deg, p.phase);
  std::fflush(stderr);
}

// The job appends the answer's warnings to the message as "; warning: ..." (app::JobResult::warnings: the
// optimum on a bound, a wide flat band); the IDL has no field for them yet, so they are found there.
void print_warnings(const std::string& message) {
  const std::string tag = "warning: ";
  for (auto at = message.find(tag); at != std::string::npos; at = message.find(tag, at + tag.size())) {
    const auto end = message.find("; ", at);
    fmt::print(stderr, "seatpan-request: {}\n",
               message.substr(at, end == std::string::npos ? end : end - at));
  }
}

void print_table(const dds::Received& r) {
  const auto& a = r.answer;
  const auto& j = a.result;
  fmt::print("status                 {}\n", dds::status_name(a.status));
  fmt::print("message                {}\n", a.message);
  fmt::print("request id             {}\n", r.request_id);
  if (a.status != seatpan_OK) return;
  fmt::print("optimal angle          {:.3f} deg\n", j.optimal_angle_deg);
  fmt::print("objective              {:.6g}  (STHT term {:.6g}, pressure term {:.6g})\n", j.objective,
             j.stht_term, j.pressure_term);
  fmt::print("peak STHT              {:.4f} at {:.2f} Hz\n", j.stht_peak, j.stht_peak_frequency_hz);
  if (std::isfinite(j.disc_pressure_max_mpa))
    fmt::print("max disc pressure      {:.4g} MPa at {}\n", j.disc_pressure_max_mpa, j.disc_pressure_level);
  else
    fmt::print("max disc pressure      not modelled by this model\n");
  fmt::print("first modes            {:.3g} Hz\n", fmt::join(j.frequencies_hz, ", "));
  fmt::print("evaluations            {} ({})\n", j.evaluations.size(), j.nlopt_result);
  fmt::print("solver time            {:.3f} s{}\n", j.elapsed_s,
             a.cached ? " (answered from the store)" : "");
  fmt::print("service                {} {}\n", r.service_id, r.service_version);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"seatpan-request: ask a seatpan-service for the optimal seat-pan angle"};
  std::optional<int> domain;
  app::JobSpec spec;
  std::vector<double> range, weights, band;
  std::string file, client_id, request_id, await_id;
  double timeout_s = 600;
  bool json = false, no_wait = false;
  cli.add_option("--domain", domain, "DDS domain id (default: $SEATPAN_DOMAIN, else Cyclone's default)");
  cli.add_option("--file", file, "request as JSON (the `seatpan optimize` job format); flags override it");
  auto* o_model = cli.add_option("--model", spec.model, "fe | lumped7 | kim4")->capture_default_str();
  auto* o_mesh = cli.add_option("--mesh", spec.mesh, "coarse | default | fine")->capture_default_str();
  auto* o_occ = cli.add_option("--occupant", spec.occupant, "f05 | m50 | m95")->capture_default_str();
  auto* o_mass = cli.add_option("--mass", spec.body_mass_kg, "custom body mass, kg (with --stature)");
  auto* o_stature = cli.add_option("--stature", spec.stature_m, "custom stature, m (with --mass)");
  auto* o_contact =
      cli.add_option("--seat-contact", spec.seat_contact, "rigid | tissue (model fe)")->capture_default_str();
  auto* o_calibration =
      cli.add_option("--calibration", spec.calibration, "none | seated (model fe)")->capture_default_str();
  auto* o_range =
      cli.add_option("--range", range, "angle range LO,HI in degrees")->delimiter(',')->expected(2);
  auto* o_weights = cli.add_option("--weights", weights, "weights WS,WP (STHT, disc pressure)")
                        ->delimiter(',')
                        ->expected(2);
  auto* o_rms = cli.add_option("--rms-g", spec.excitation.rms_g, "RMS seat acceleration, g");
  auto* o_band =
      cli.add_option("--band", band, "frequency band FMIN,FMAX in Hz")->delimiter(',')->expected(2);
  auto* o_points = cli.add_option("--points", spec.excitation.points, "frequency points");
  auto* o_alg = cli.add_option("--algorithm", spec.algorithm, "default | an NLopt GN_*/LN_* name");
  auto* o_xtol = cli.add_option("--xtol", spec.xtol_deg, "angle tolerance, degrees");
  auto* o_maxeval = cli.add_option("--maxeval", spec.maxeval, "maximum objective evaluations");
  cli.add_option("--timeout", timeout_s, "seconds to wait for the result")->check(CLI::PositiveNumber);
  cli.add_flag("--json", json, "print the result as one JSON object");
  cli.add_option("--client-id", client_id, "client id (default: host:pid)");
  cli.add_option("--request-id", request_id, "request id (default: generated, unique)");
  cli.add_flag("--no-wait", no_wait,
               "wait for a service, publish, wait until it acknowledged the request, exit");
  cli.add_option("--await", await_id, "publish nothing; wait for the result of an earlier request id");
  CLI11_PARSE(cli, argc, argv);

  try {
    if (!file.empty()) {
      // The file is the base; flags given explicitly on the command line override its fields.
      const app::JobSpec from_file = read_spec_file(file);
      const app::JobSpec flags = spec;
      spec = from_file;
      if (o_model->count()) spec.model = flags.model;
      if (o_mesh->count()) spec.mesh = flags.mesh;
      if (o_occ->count()) spec.occupant = flags.occupant;
      if (o_mass->count()) spec.body_mass_kg = flags.body_mass_kg;
      if (o_stature->count()) spec.stature_m = flags.stature_m;
      if (o_contact->count()) spec.seat_contact = flags.seat_contact;
      if (o_calibration->count()) spec.calibration = flags.calibration;
      if (o_rms->count()) spec.excitation.rms_g = flags.excitation.rms_g;
      if (o_points->count()) spec.excitation.points = flags.excitation.points;
      if (o_alg->count()) spec.algorithm = flags.algorithm;
      if (o_xtol->count()) spec.xtol_deg = flags.xtol_deg;
      if (o_maxeval->count()) spec.maxeval = flags.maxeval;
    }
    if (o_range->count()) std::tie(spec.angle_min_deg, spec.angle_max_deg) = std::pair(range[0], range[1]);
    if (o_weights->count())
      std::tie(spec.weight_stht, spec.weight_pressure) = std::pair(weights[0], weights[1]);
    if (o_band->count())
      std::tie(spec.excitation.fmin_hz, spec.excitation.fmax_hz) = std::pair(band[0], band[1]);

    dds::Client client(dds::resolve_domain(domain), client_id.empty() ? dds::default_client_id() : client_id);
    std::string id = await_id;
    if (id.empty()) {
      if (no_wait) {
        // Match first, then publish, then wait for the acknowledgement: a request written before the
        // match is "acknowledged" at once by Cyclone and would be lost when this process exits before
        // the service fetched it from the history (see Client::wait_for_acks).
        if (!client.wait_for_service(std::chrono::duration<double>(timeout_s))) {
          fmt::print(stderr,
                     "seatpan-request: no seatpan-service matched within {} s; nothing was published (is it "
                     "running on this domain with the same CYCLONEDDS_URI?)\n",
                     timeout_s);
          return kNoAnswer;
        }
      }
      id = client.publish(spec, request_id);
      if (no_wait) {
        if (!client.wait_for_acks(std::chrono::duration<double>(timeout_s))) {
          fmt::print(stderr, "seatpan-request: request '{}' was not acknowledged within {} s\n", id,
                     timeout_s);
          return kNoAnswer;
        }
        if (json)
          fmt::print("{}\n", nlohmann::json{{"request_id", id}, {"client_id", client.client_id()}}.dump());
        else
          fmt::print("published {}\n", id);
        return 0;
      }
    }
    const bool tty = isatty(STDERR_FILENO) == 1;
    std::function<void(const dds::ProgressUpdate&)> bar;
    if (tty) bar = draw_progress;
    auto result = client.await(id, std::chrono::duration<double>(timeout_s), bar);
    if (tty) fmt::print(stderr, "\r{:80}\r", "");
    if (!result) {
      fmt::print(stderr,
                 "seatpan-request: no result for request '{}' within {} s (is seatpan-service running on "
                 "this domain with the same CYCLONEDDS_URI?)\n",
                 id, timeout_s);
      return kNoAnswer;
    }
    if (json) {
      nlohmann::json j = dds::to_json(result->answer);
      j["request_id"] = result->request_id;
      j["client_id"] = client.client_id();
      j["service_id"] = result->service_id;
      j["service_version"] = result->service_version;
      fmt::print("{}\n", j.dump());
    } else {
      print_table(*result);
    }
    if (result->answer.status != seatpan_OK)
      fmt::print(stderr, "seatpan-request: {}\n", result->answer.message);
    else
      print_warnings(result->answer.message);
    return dds::exit_code(result->answer.status);
  } catch (const std::exception& e) {
    fmt::print(stderr, "seatpan-request: {}\n", e.what());
    return kUsageError;
  }
}
