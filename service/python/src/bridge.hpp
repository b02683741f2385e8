#pragma once
// The Python module's one door into seatpan: jobs go in and answers come out as JSON text, so the
// binding (module.cpp) knows neither the job types nor DDS. Jobs use the keys of the JSON job file that
// `seatpan-request --file` reads; answers are that job's result object plus "status" and "message".
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace seatpan::python {

struct ProgressInfo {
  std::string request_id;  // empty in-process
  int evaluations = 0, max_evaluations = 0;
  double best_angle_deg = 0.0, best_objective = 0.0;
  std::string phase;  // queued (DDS only) | global | local | done
};
using ProgressSink = std::function<void(const ProgressInfo&)>;

// The job as the service would read it, all defaults filled in; throws std::invalid_argument naming the
// field (the message a service would answer INVALID_REQUEST with).
std::string checked_job(const std::string& job_json);

// Runs the job on this thread (app::run_job). Every failure is an answer: status INVALID_REQUEST,
// SOLVER_FAILURE or CANCELLED (when *cancel became true) with the message, as the service answers.
std::string run_local(const std::string& job_json, const ProgressSink& progress,
                      const std::atomic<bool>* cancel);

// A DDS client (one participant) on a domain. Not thread-safe: one call at a time.
class ServiceLink {
 public:
  // domain: nullopt = $SEATPAN_DOMAIN, else the default of CYCLONEDDS_URI. client_id: empty = generated.
  // `security` / `identity`: a DDS Security profile (dds::resolve_security: else $SEATPAN_SECURITY /
  // $SEATPAN_IDENTITY, else unsecured; the identity defaults to "client").
  ServiceLink(std::optional<int> domain, std::string client_id, std::optional<std::string> security = {},
              std::optional<std::string> identity = {});
  ~ServiceLink();
  int domain() const { return domain_; }
  const std::string& client_id() const;
  // True once a service is matched (immediately when one was seen before), false after `timeout`.
  bool wait_for_service(std::chrono::duration<double> timeout);
  // Publishes a checked job; returns its request id. Throws std::invalid_argument for a bad job.
  std::string publish(const std::string& job_json);
  // The first answer among `ids` within `timeout` (with "request_id", "service_id", "service_version"),
  // or nullopt; progress of any of them goes to `progress`.
  std::optional<std::string> await_any(const std::set<std::string>& ids,
                                       std::chrono::duration<double> timeout, const ProgressSink& progress);

 private:
  struct Impl;
  int domain_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seatpan::python
