// Measures what the DDS service adds on top of the solver: for each request, round trip seen by the
// client minus `elapsed_s` (the solver time the service reports). Then a burst of requests published
// at once: throughput and losses.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <numeric>
#include <set>

#include "seatpan/dds/client.hpp"
#include "seatpan/dds/qos_profiles.hpp"
#include "seatpan/dds/security.hpp"

int main(int argc, char** argv) {
  using namespace seatpan;
  using Clock = std::chrono::steady_clock;
  CLI::App cli{"bench_service: seatpan-service overhead and burst throughput"};
  int domain = 0, count = 200, burst = 100;
  std::optional<std::string> security_dir, identity;
  cli.add_option("--domain", domain, "DDS domain id");
  cli.add_option("--security", security_dir, "DDS Security profile directory (scripts/dds-security)");
  cli.add_option("--identity", identity, "identity in the profile (default: client)");
  cli.add_option("--count", count, "sequential requests for the latency figures");
  cli.add_option("--burst", burst, "requests published at once");
  CLI11_PARSE(cli, argc, argv);

  dds::Client client(domain, fmt::format("bench-{}", dds::default_client_id()),
                     dds::resolve_security(security_dir, identity, "client"));
  if (!client.wait_for_service(std::chrono::seconds(10))) {
    fmt::print(stderr, "bench_service: no seatpan-service on domain {}\n", domain);
    return 1;
  }
  auto spec_for = [](int i) {
    app::JobSpec s;  // distinct contents (fresh store per run): every request is computed, none reused
    s.model = app::Model::lumped7;
    s.angle_min_deg = 0.0;
    s.angle_max_deg = 20.0 + 1e-6 * i;
    s.excitation.points = 50;
    return s;
  };
  std::vector<double> overhead_ms, total_ms;
  for (int i = 0; i < count; ++i) {
    const auto t0 = Clock::now();
    const std::string id = client.publish(spec_for(i));
    const auto r = client.await(id, std::chrono::seconds(30));
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (!r || r->answer.status != seatpan_OK) {
      fmt::print(stderr, "bench_service: request {} failed: {}\n", i, r ? r->answer.message : "no answer");
      return 1;
    }
    total_ms.push_back(ms);
    overhead_ms.push_back(ms - 1e3 * r->answer.result.elapsed_s);
  }
  auto pct = [](std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * (v.size() - 1))];
  };
  fmt::print("sequential requests: {}\n", count);
  fmt::print("round trip   ms: median {:.3f}  p90 {:.3f}  max {:.3f}\n", pct(total_ms, 0.5),
             pct(total_ms, 0.9), pct(total_ms, 1.0));
  fmt::print("overhead     ms: median {:.3f}  p90 {:.3f}  max {:.3f}   (round trip - solver elapsed_s)\n",
             pct(overhead_ms, 0.5), pct(overhead_ms, 0.9), pct(overhead_ms, 1.0));

  std::set<std::string> ids;
  const auto b0 = Clock::now();
  // The whole burst goes out at once: the KEEP_ALL readers (qos_profiles.hpp) push back when a
  // client has more than kReaderSamplesPerClient unread samples, so nothing is overwritten or lost.
  for (int i = 0; i < burst; ++i) ids.insert(client.publish(spec_for(5000 + i)));
  std::size_t duplicates = 0;
  const auto got = client.await_all(ids, std::chrono::seconds(120), &duplicates);
  const double s = std::chrono::duration<double>(Clock::now() - b0).count();
  std::size_t ok = 0;
  for (const auto& [id, r] : got) ok += r.answer.status == seatpan_OK;
  fmt::print("burst of {}: {} answered ({} OK, {} lost, {} duplicates) in {:.3f} s = {:.0f} requests/s\n",
             burst, got.size(), ok, ids.size() - got.size(), duplicates, s, got.size() / s);
  fmt::print("OVERHEAD_MEDIAN_MS {:.4f}\n", pct(overhead_ms, 0.5));
  fmt::print("ROUNDTRIP_MEDIAN_MS {:.4f}\n", pct(total_ms, 0.5));
  fmt::print("BURST_PER_S {:.2f}\n", got.size() / s);
  return got.size() == ids.size() ? 0 : 1;
}
