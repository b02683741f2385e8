#pragma once
// seatpan-service: DesignRequest in, DesignResult out. One I/O thread owns the DDS reads (a WaitSet:
// never work inside a listener, which runs on Cyclone's own threads), a bounded queue admits jobs, a
// pool of worker threads runs them and writes results (Cyclone writers are thread-safe).
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "seatpan.h"
#include "seatpan/app/job.hpp"
#include "seatpan/dds/answer.hpp"
#include "seatpan/dds/bounded_queue.hpp"
#include "seatpan/dds/domain.hpp"
#include "seatpan/dds/request_spec.hpp"
#include "seatpan/dds/result_store.hpp"

namespace seatpan::dds {

struct ServiceConfig {
  dds_domainid_t domain = DDS_DOMAIN_DEFAULT;
  int workers = 1;
  std::size_t max_queue = 16;      // jobs waiting for a worker; beyond that a request is answered BUSY
  double request_timeout_s = 600;  // from receipt to result; beyond that the job is cancelled: TIMEOUT
  double grace_s = 5;              // on stop, running jobs may finish this long before being cancelled
  double result_ttl_s = 600;       // a client's result/progress instance is unregistered after this idle time
  double job_delay_s = 0;          // fault injection for tests: a cancellable pause at the start of each job
  std::string store_path = "seatpan-results.sqlite";
  std::string service_id;  // default: host:pid
  RequestPolicy policy;
};

using JobRunner =
    std::function<app::JobResult(const app::JobSpec&, const app::ProgressFn&, const std::atomic<bool>*)>;

class Service {
 public:
  // Creates the participant, endpoints and store; throws DdsError / std::runtime_error naming what failed.
  Service(ServiceConfig config, JobRunner runner);
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;
  ~Service();

  // Serves until stop(); then stops taking requests, gives every queued or running job a final result
  // and disposes the status instance. Call once, from one thread.
  void run();
  // Thread-safe, idempotent: asks run() to return.
  void stop();

  const std::string& service_id() const { return config_.service_id; }

 private:
  using Clock = std::chrono::steady_clock;
  enum class CancelReason : int { none = 0, timeout = 1, stopping = 2 };
  struct Job {
    std::string client_id, request_id, content_key;
    unsigned long long seq = 0;
    app::JobSpec spec;
    Clock::time_point deadline;
    std::atomic<bool> cancel{false};
    std::atomic<int> reason{0};
  };
  using JobPtr = std::shared_ptr<Job>;

  void take_requests();
  void handle(const seatpan_DesignRequest& r);
  void work();
  Answer execute(Job& job);
  void cancel_job(Job& job, CancelReason why);
  // Stores (unless told otherwise) and publishes the one final answer to a request.
  void finish(const std::string& client_id, const std::string& request_id, unsigned long long seq,
              const std::string& content_key, Answer answer, bool store);
  void publish_progress(const Job& job, const app::Progress& p);
  void publish_status(const char* state);
  void check_deadlines();
  void reap_idle_clients();
  void shut_down();

  ServiceConfig config_;
  JobRunner runner_;
  ResultStore store_;
  Domain domain_;
  Entity request_reader_, result_writer_, progress_writer_, status_writer_;
  Entity waitset_, read_condition_, stop_condition_;
  BoundedQueue<JobPtr> queue_;
  std::vector<std::thread> workers_;

  std::mutex mutex_;                                      // guards in_flight_ and client_seen_
  std::map<std::string, JobPtr> in_flight_;               // queued or running, by request id
  std::map<std::string, Clock::time_point> client_seen_;  // last answer per client instance
  std::atomic<bool> stopping_{false};
  std::atomic<unsigned> running_{0};
  std::atomic<unsigned long long> served_{0}, computed_{0}, rejected_{0};
  const Clock::time_point started_ = Clock::now();
};

}  // namespace seatpan::dds
