// seatpan-service: serves seat-design requests on a DDS domain until SIGINT/SIGTERM.
#include <signal.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <iostream>
#include <sstream>
#include <thread>

#include "positive_seconds.hpp"
#include "seatpan/app/job.hpp"
#include "seatpan/dds/log.hpp"
#include "seatpan/dds/service.hpp"
#include "seatpan/dds/service_config.hpp"
#include "seatpan/fe/process_policy.hpp"

namespace {

// Set by the stop-signal handler when a thread without the blocked mask received SIGINT/SIGTERM.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");
extern "C" void record_stop_signal(int sig) { g_stop_signal.store(sig); }

std::set<std::string> split_meshes(const std::string& list) {
  std::set<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.insert(item);
  for (const auto& m : out)
    if (m != "coarse" && m != "default" && m != "fine")
      throw std::invalid_argument("--allowed-mesh: '" + m + "' is not one of coarse, default, fine");
  if (out.empty()) throw std::invalid_argument("--allowed-mesh must name at least one mesh level");
  return out;
}

#ifndef SEATPAN_VERSION
#define SEATPAN_VERSION "unknown"
#endif

}  // namespace

int main(int argc, char** argv) {
  seatpan::fe::apply_process_policy();  // heap policy, SuiteSparse allocator: before any FE work
  using namespace seatpan;
  CLI::App cli{"seatpan-service: optimal seat-pan angle over DDS"};
  cli.set_version_flag("--version", "seatpan-service " SEATPAN_VERSION);
  std::optional<int> domain;
  dds::ServiceConfig config;
  config.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  config.max_queue = 64;
  config.store_path = dds::default_store_path();
  std::string meshes = "coarse,default,fine";
  dds::ServiceFlags flags;
  cli.add_option("--domain", domain, "DDS domain id (default: $SEATPAN_DOMAIN, else Cyclone's default)");
  cli.add_option("--workers", config.workers, "worker threads (default: number of cores)")
      ->check(CLI::Range(1, 256));
  cli.add_option("--max-queue", config.max_queue, "jobs waiting for a worker before requests get BUSY")
      ->check(CLI::Range(1, 100000));
  cli.add_option("--request-timeout", config.request_timeout_s,
                 "seconds from receipt to result, else TIMEOUT")
      ->check(dds::kPositiveSeconds);
  cli.add_option(
         "--grace", config.grace_s,
         "on SIGTERM, exit within S seconds: running jobs may finish until the last one, then are cancelled")
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--store", config.store_path, "SQLite file of stored results")->capture_default_str();
  cli.add_option("--store-max-rows", config.store_max_rows,
                 "answers kept in the store; beyond, the oldest are evicted")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100'000'000}))
      ->capture_default_str();
  cli.add_option("--max-clients", config.max_clients,
                 "client ids whose results are kept for late joiners; a new one replaces the longest idle")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100'000}))
      ->capture_default_str();
  cli.add_option("--max-ids-per-writer", config.max_ids_per_writer,
                 "client ids one request writer may use; its requests under more ids are answered BUSY")
      ->check(CLI::Range(std::size_t{1}, std::size_t{4096}))
      ->capture_default_str();
  cli.add_option("--allowed-mesh", meshes, "comma-separated mesh levels this service accepts")
      ->capture_default_str();
  cli.add_option("--service-id", config.service_id, "service id (default: host:pid)");
  cli.add_option("--pool", config.pool,
                 "share the work with the services of this pool on the domain (replicas; default: none, "
                 "answer every request alone)");
  cli.add_option("--result-ttl", config.result_ttl_s,
                 "seconds after which an idle client's instances are released")
      ->check(dds::kPositiveSeconds)
      ->capture_default_str();
  cli.add_option("--job-delay", config.job_delay_s,
                 "fault injection for tests: cancellable pause per job, seconds")
      ->check(CLI::NonNegativeNumber);
  // --security, --identity, --log-level; then every flag also reads SEATPAN_<FLAG> (service_config.hpp).
  dds::add_config_options(cli, flags);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    if (const auto origin = dds::environment_origin(cli, e); !origin.empty())
      std::cerr << "seatpan-service: that value came from the environment: " << origin << "\n";
    return rc == 0 ? 0 : 2;  // a usage error exits 2, as `seatpan` and `seatpan-request`
  }

  // Signals are taken synchronously by one thread (sigwait) instead of an async handler: stop() locks and
  // talks to Cyclone, which a handler must not do. The mask is inherited by every thread created later.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  // Threads started before main (OpenBLAS starts its pool in a library constructor) do not carry that mask,
  // and the kernel may hand a process-directed SIGTERM to one of them: its default action would kill the
  // service without a final answer. A handler that only records the signal closes that gap; the signal
  // thread below picks the record up.
  struct sigaction on_stop {};
  on_stop.sa_handler = record_stop_signal;
  sigemptyset(&on_stop.sa_mask);
  sigaction(SIGINT, &on_stop, nullptr);
  sigaction(SIGTERM, &on_stop, nullptr);

  try {
    config.policy.allowed_meshes = split_meshes(meshes);
    config.domain = dds::resolve_domain(domain);
    dds::apply_config(cli, flags, config);  // logs every effective setting and its origin
    dds::Service service(
        config, [](const app::JobSpec& spec, const app::ProgressFn& progress,
                   const std::atomic<bool>* cancel) { return app::run_job(spec, progress, cancel); });
    std::atomic<bool> done{false};
    std::thread signals([&] {
      const timespec tick{0, 100'000'000};
      while (!done) {
        int sig = sigtimedwait(&stop_signals, nullptr, &tick);
        if (sig <= 0) sig = g_stop_signal.exchange(0);
        if (sig > 0) {
          dds::log_event("info", "signal", {{"signal", sig == SIGINT ? "SIGINT" : "SIGTERM"}});
          service.stop();
        }
      }
    });
    service.run();
    done = true;
    signals.join();
    return 0;
  } catch (const std::exception& e) {
    dds::log_event("error", "fatal", {{"reason", e.what()}});
    return 1;
  }
}
