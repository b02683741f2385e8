// Replicas that share the work (docs/service.md, "Replicas"): the client's side of bench/service/replicas.sh.
//   --mode throughput: publishes --requests distinct jobs at once to a pool of --replicas services and
//     prints requests/s, the count per service id and duplicates;
//   --mode overhead: --requests sequential jobs, round trip minus the solver's elapsed_s (what the pool
//     adds per request: every replica records every request and every result).
// Prints figures; exit code 1 only when a request is lost or not OK.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "seatpan/dds/client.hpp"

int main(int argc, char** argv) {
  using namespace seatpan;
  using Clock = std::chrono::steady_clock;
  CLI::App cli{"bench_replicas: throughput and per-request overhead of a seatpan-service pool"};
  int domain = 0, requests = 60, replicas = 1;
  std::string mode = "throughput", model = "lumped7";
  cli.add_option("--domain", domain, "DDS domain id");
  cli.add_option("--requests", requests, "requests")->check(CLI::Range(1, 100000));
  cli.add_option("--replicas", replicas, "services to wait for")->check(CLI::Range(1, 64));
  cli.add_option("--mode", mode)->check(CLI::IsMember({"throughput", "overhead"}));
  cli.add_option("--model", model)->check(CLI::IsMember({"lumped7", "coarse"}));
  CLI11_PARSE(cli, argc, argv);

  const auto t_client = Clock::now();
  dds::Client client(domain, fmt::format("bench-replicas-{}", dds::default_client_id()));
  // Discovery as a client sees it: until the status of every replica is in.
  for (;;) {
    const auto st = client.statuses();
    const auto alive = std::count_if(st.begin(), st.end(), [](const auto& kv) { return kv.second.alive; });
    if (alive >= replicas) break;
    if (Clock::now() - t_client > std::chrono::seconds(30)) {
      fmt::print(stderr, "bench_replicas: only {} of {} services seen in 30 s\n", alive, replicas);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double discovery_s = std::chrono::duration<double>(Clock::now() - t_client).count();
  if (!client.wait_for_service(std::chrono::seconds(10))) return 1;
  // A run-unique offset: distinct contents from every earlier run, so nothing is reused from a store.
  const double salt = 1e-7 * static_cast<double>(Clock::now().time_since_epoch().count() % 1000003);
  auto spec_for = [&](int i) {
    app::JobSpec s;
    if (model == "coarse") {
      s.model = app::Model::fe;
      s.mesh = app::Mesh::coarse;
      s.angle_min_deg = 10.0;
      s.angle_max_deg = 30.0 + 1e-6 * i + salt;
      s.maxeval = 8;
    } else {
      s.model = app::Model::lumped7;
      s.angle_min_deg = 0.0;
      s.angle_max_deg = 20.0 + 1e-6 * i + salt;
      s.excitation.points = 50;
    }
    return s;
  };
  fmt::print("client saw {} replicas' statuses {:.3f} s after it was created\n", replicas, discovery_s);

  if (mode == "overhead") {
    std::vector<double> overhead_ms;
    for (int i = 0; i < requests; ++i) {
      const auto t0 = Clock::now();
      const auto r = client.await(client.publish(spec_for(i)), std::chrono::seconds(60));
      if (!r || r->answer.status != seatpan_OK) {
        fmt::print(stderr, "bench_replicas: request {} failed: {}\n", i, r ? r->answer.message : "no answer");
        return 1;
      }
      overhead_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count() -
                            1e3 * r->answer.result.elapsed_s);
    }
    std::sort(overhead_ms.begin(), overhead_ms.end());
    const auto at = [&](double p) {
      return overhead_ms[static_cast<std::size_t>(p * (overhead_ms.size() - 1))];
    };
    fmt::print("replicas {}: {} sequential {} requests, overhead ms median {:.3f} p90 {:.3f} max {:.3f}\n",
               replicas, requests, model, at(0.5), at(0.9), at(1.0));
    fmt::print("OVERHEAD_MEDIAN_MS {:.4f}\n", at(0.5));
    return 0;
  }

  std::set<std::string> ids;
  const auto t0 = Clock::now();
  for (int i = 0; i < requests; ++i) ids.insert(client.publish(spec_for(i)));
  std::size_t duplicates = 0;
  const auto got = client.await_all(ids, std::chrono::seconds(1800), &duplicates);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::map<std::string, int> by_service;
  std::size_t ok = 0;
  for (const auto& [id, r] : got) {
    ok += r.answer.status == seatpan_OK;
    ++by_service[r.service_id];
  }
  std::string shares;
  for (const auto& [sid, n] : by_service) shares += fmt::format(" {}={}", sid, n);
  fmt::print(
      "replicas {}: {} {} requests: {} answered ({} OK, {} lost, {} duplicates) in {:.2f} s = {:.2f} "
      "requests/s;{}\n",
      replicas, requests, model, got.size(), ok, ids.size() - got.size(), duplicates, s, got.size() / s,
      shares);
  fmt::print("THROUGHPUT {:.4f}\n", got.size() / s);
  return got.size() == ids.size() && ok == got.size() ? 0 : 1;
}
