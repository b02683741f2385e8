#pragma once
// Test fixture: seatpan-service as a child process on the loopback config, with helpers to run
// seatpan-request and to read the service's structured log.
#include <gtest/gtest.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "seatpan/app/job.hpp"

namespace seatpan::itest {

struct Command {
  int exit_code = -1;
  std::string out;  // stdout
};

class ServiceTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // Starts seatpan-service with the test's domain and store plus `extra` flags; waits for its "ready" line.
  void start_service(const std::vector<std::string>& extra = {});
  // Starts seatpan-service like start_service but expects it to exit (a refused start-up): its exit code.
  int run_service_to_exit(const std::vector<std::string>& extra, std::chrono::seconds limit);
  std::filesystem::path store_path() const { return dir_ / "results.sqlite"; }
  void kill_service(int signal);                 // sends `signal`, does not wait
  int wait_service(std::chrono::seconds limit);  // exit code, or -signal; fails the test on timeout
  // Runs seatpan-request with --domain and `args`; bounded by `timeout` (killed beyond).
  Command request(const std::vector<std::string>& args, int timeout_s = 60);
  // Runs another program (`argv`, bounded by `timeout` like request()): its stdout and exit code.
  Command run(const std::vector<std::string>& argv, int timeout_s = 60);
  // Same, but with stdout and stderr on a pseudo-terminal (what a person at a shell sees, both interleaved).
  Command request_on_terminal(const std::vector<std::string>& args, int timeout_s = 60);
  // Lines of the service log containing all of `needles`.
  std::vector<std::string> log_lines(const std::vector<std::string>& needles) const;
  bool wait_for_log(const std::vector<std::string>& needles, std::size_t count,
                    std::chrono::seconds limit) const;
  long service_rss_kib() const;

  int domain() const { return domain_; }
  // timeout -s KILL <s> seatpan-request --domain <this test's> <args>
  std::vector<std::string> request_argv(const std::vector<std::string>& args, int timeout_s) const;
  std::filesystem::path dir_;  // scratch folder of this test
  pid_t service_pid_ = -1;
  bool pass_store_ = true;  // false: start the service without --store (its default store)

 private:
  void spawn_service(const std::vector<std::string>& extra);
  int domain_ = 0;
  int runs_ = 0;  // service starts in this test (each has its own log)
  std::filesystem::path log_;
};

// The cheap job most tests use: lumped7 over the paper's range with equal weights.
app::JobSpec cheap_spec(double lo = 0.0, double hi = 40.0);

}  // namespace seatpan::itest
