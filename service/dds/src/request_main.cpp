// seatpan-request: publishes one seat-design request, shows its progress, prints its result.
#include <unistd.h>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "positive_seconds.hpp"
#include "seatpan/app/cli_options.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/progress_meter.hpp"
#include "seatpan/dds/answer_json.hpp"
#include "seatpan/dds/client.hpp"

namespace {

using namespace seatpan;

// Exit codes besides dds::exit_code(status) (docs/service.md): 2 also for a usage error, as `seatpan`
// (invalid input either way), 1 for a failure of seatpan-request itself (DDS), 7 for no answer in time.
constexpr int kFailure = 1;     // DDS or system failure
constexpr int kUsageError = 2;  // bad flags or values, unreadable or invalid --file
constexpr int kNoAnswer = 7;    // no result within --timeout
constexpr int kNoService = 8;   // no service matched within --match-timeout (and no --wait)

#ifndef SEATPAN_VERSION
#define SEATPAN_VERSION "unknown"
#endif

app::JobSpec read_spec_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--file: cannot open '" + path + "'");
  try {
    return app::spec_from_json(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("--file '" + path + "': not valid JSON: " + e.what());
  }
}

// What a person at a terminal sees while waiting: one line redrawn in place, in the style of `seatpan`'s
// progress (app::ProgressMeter): where the request stands, the service's progress, the elapsed time.
class TerminalStatus {
 public:
  explicit TerminalStatus(bool on) : on_(on) {}
  void set_phase(std::string phase) {
    state_.phase = std::move(phase);
    draw();
  }
  void progress(const dds::ProgressUpdate& p) {
    state_.done = static_cast<int>(p.evaluations);
    state_.total = static_cast<int>(p.max_evaluations);
    if (p.evaluations > 0) {
      state_.best_angle_deg = p.best_angle_deg;
      state_.best_objective = p.best_objective;
    }
    state_.phase = p.phase;
    draw();
  }
  void draw() const {
    if (!on_) return;
    fmt::print(stderr, "\r{}\033[K", meter_.line(state_));
    std::fflush(stderr);
  }
  void clear() const {
    if (on_) fmt::print(stderr, "\r\033[K");
  }

 private:
  bool on_;
  app::ProgressMeter meter_;
  // maxeval is a budget the optimiser usually stops short of: the ETA is an upper bound.
  app::ProgressState state_{0, 0, true, "evaluations", std::nullopt, std::nullopt, ""};
};

std::string domain_name(dds_domainid_t d) {
  return d == DDS_DOMAIN_DEFAULT ? std::string("Cyclone's default domain") : fmt::format("domain {}", d);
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
  cli.set_version_flag("--version", "seatpan-request " SEATPAN_VERSION);
  std::optional<int> domain;
  std::optional<std::string> security_dir, identity;
  app::JobSpec spec;
  std::string file, client_id, request_id, await_id;
  double timeout_s = 600, match_timeout_s = 5;
  bool json = false, no_wait = false, wait_for_service = false;
  cli.add_option("--domain", domain, "DDS domain id (default: $SEATPAN_DOMAIN, else Cyclone's default)");
  cli.add_option("--security", security_dir,
                 "DDS Security profile directory (scripts/dds-security; default: $SEATPAN_SECURITY, else "
                 "unsecured)");
  cli.add_option("--identity", identity,
                 "identity in the --security profile (default: $SEATPAN_IDENTITY, else client)");
  cli.add_option("--file", file, "request as JSON (the `seatpan optimize` job format); flags override it");
  // The job's options, from the schema's rows: the same flags, help and defaults as `seatpan optimize`.
  const app::JobOptions job_options(cli, spec,
                                    {app::Group::model, app::Group::seat, app::Group::range,
                                     app::Group::weights, app::Group::excitation, app::Group::search});
  cli.add_option("--timeout", timeout_s, "seconds to wait for the result")->check(dds::kPositiveSeconds);
  cli.add_option("--match-timeout", match_timeout_s,
                 "seconds to find a service before giving up with exit code 8 (unless --wait)")
      ->check(dds::kPositiveSeconds)
      ->capture_default_str();
  cli.add_flag("--wait", wait_for_service, "keep waiting for a service to appear, up to --timeout");
  cli.add_flag("--json", json, "print the result as one JSON object");
  cli.add_option("--client-id", client_id, "client id (default: host:pid)");
  cli.add_option("--request-id", request_id, "request id (default: generated, unique)");
  cli.add_flag("--no-wait", no_wait,
               "wait for a service, publish, wait until it acknowledged the request, exit");
  cli.add_option("--await", await_id, "publish nothing; wait for the result of an earlier request id");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : kUsageError;  // --help and --version exit 0
  }

  try {
    if (!file.empty()) {
      // The file is the base; flags given explicitly on the command line override its fields.
      app::JobSpec from_file = read_spec_file(file);
      job_options.override_fields(from_file);
      spec = from_file;
    }
    const dds_domainid_t domain_id = dds::resolve_domain(domain);
    const auto security = dds::resolve_security(security_dir, identity, "client");
    dds::Client client(security && domain_id == DDS_DOMAIN_DEFAULT ? 0 : domain_id,
                       client_id.empty() ? dds::default_client_id() : client_id, security);
    const auto seconds = [](double s) { return std::chrono::duration<double>(s); };
    // How long to look for a service: --match-timeout, or all of --timeout with --wait.
    const double find_s = wait_for_service ? timeout_s : std::min(match_timeout_s, timeout_s);
    const auto no_service = [&](std::string_view what) {
      fmt::print(stderr,
                 "seatpan-request: no seatpan-service matched on {} within {} s; {} (is one running on this "
                 "domain with the same CYCLONEDDS_URI and --security profile? --wait keeps waiting for one, "
                 "up to --timeout)\n",
                 domain_name(domain_id), find_s, what);
      return kNoService;
    };
    TerminalStatus status(isatty(STDERR_FILENO) == 1);
    std::string id = await_id;
    if (id.empty()) {
      if (no_wait) {
        // Match first, then publish, then wait for the acknowledgement: a request written before the
        // match is "acknowledged" at once by Cyclone and would be lost when this process exits before
        // the service fetched it from the history (see Client::wait_for_acks).
        status.set_phase("looking for a seatpan-service on " + domain_name(domain_id));
        const bool found = client.wait_for_service(seconds(find_s));
        status.clear();
        if (!found) return no_service("nothing was published");
      }
      id = client.publish(spec, request_id);
      if (no_wait) {
        if (!client.wait_for_acks(seconds(timeout_s))) {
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
    // Wait in short slices, so that a missing service is reported after --match-timeout instead of in
    // silence for all of --timeout, and the terminal line shows the time passing.
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    const auto on_progress = [&](const dds::ProgressUpdate& p) { status.progress(p); };
    bool matched = false;
    status.set_phase("looking for a seatpan-service on " + domain_name(domain_id));
    std::optional<dds::Received> result;
    for (;;) {
      result = client.await(id, seconds(std::clamp(timeout_s - elapsed(), 0.0, 0.25)), on_progress);
      if (result || elapsed() >= timeout_s) break;
      if (client.service_matched() != matched) {
        // A service that goes away may come back (a restart on the same store answers the request).
        matched = !matched;
        status.set_phase(matched ? "matched a seatpan-service, waiting for its answer"
                                 : "the seatpan-service went away; waiting for one to come back");
      }
      if (!matched && !wait_for_service && elapsed() >= find_s) {
        status.clear();
        return no_service("the request was not delivered");
      }
      status.draw();
    }
    status.clear();
    if (!result) {
      fmt::print(stderr,
                 "seatpan-request: no result for request '{}' within {} s (is seatpan-service running on "
                 "this domain with the same CYCLONEDDS_URI and --security profile?)\n",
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
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "seatpan-request: invalid input: {}\n", e.what());
    return kUsageError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "seatpan-request: error: {}\n", e.what());
    return kFailure;
  }
}
