#pragma once
// seatpan-service: DesignRequest in, DesignResult out. One I/O thread owns the DDS reads (a WaitSet:
// never work inside a listener, which runs on Cyclone's own threads), a bounded queue admits jobs, a
// pool of worker threads runs them and writes results (Cyclone writers are thread-safe).
#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "seatpan.h"
#include "seatpan/app/job.hpp"
#include "seatpan/dds/answer.hpp"
#include "seatpan/dds/bounded_queue.hpp"
#include "seatpan/dds/domain.hpp"
#include "seatpan/dds/peer_watch.hpp"
#include "seatpan/dds/replica_set.hpp"
#include "seatpan/dds/request_spec.hpp"
#include "seatpan/dds/result_store.hpp"
#include "seatpan/dds/writer_id_limit.hpp"

namespace seatpan::dds {

struct ServiceConfig {
  dds_domainid_t domain = DDS_DOMAIN_DEFAULT;
  int workers = 1;
  std::size_t max_queue = 16;      // jobs waiting for a worker; beyond that a request is answered BUSY
  double request_timeout_s = 600;  // from receipt to result; beyond that the job is cancelled: TIMEOUT
  double grace_s = 5;              // on stop, exit within this; running jobs may run until its last second
  double result_ttl_s = 600;       // a client's result/progress instance is unregistered after this idle time
  std::size_t max_clients = 256;   // client ids with live result instances (the longest idle makes room)
  std::size_t max_ids_per_writer = 16;  // client ids one request writer may use (WriterIdLimit)
  double job_delay_s = 0;  // fault injection for tests: a cancellable pause at the start of each job
  std::string store_path = "seatpan-results.sqlite";
  std::size_t store_max_rows = kDefaultStoreRows;  // beyond, the oldest answers are evicted
  std::string service_id;                          // default: host:pid
  std::optional<Security> security;                // DDS Security profile (none: unsecured)
  RequestPolicy policy;
  // Replicas (docs/service.md, "Replicas"): services announcing the same non-empty pool share the work;
  // empty: this service answers every request alone (the behaviour before pools).
  std::string pool;
  double pool_settle_s = 2;  // a replica learns its peers this long before it computes anything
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
  // yielded: another replica answered the request or has the better claim on it (pool only).
  enum class CancelReason : int { none = 0, timeout = 1, stopping = 2, yielded = 3 };
  struct Job {
    std::string client_id, request_id, content_key;
    unsigned long long seq = 0;
    app::JobSpec spec;
    Clock::time_point deadline;
    std::atomic<bool> cancel{false};
    std::atomic<int> reason{0};
    // Pool only: a result from another replica arrived (set by the I/O thread); a worker started it.
    std::atomic<bool> answered_elsewhere{false}, started{false};
    std::mutex progress_mutex;  // guards last_progress (workers write it, the I/O thread re-sends it)
    app::Progress last_progress;
  };
  using JobPtr = std::shared_ptr<Job>;
  // A request is identified by (client id, request id): request ids are only unique per client.
  using RequestKey = std::pair<std::string, std::string>;

  void resume_pending();
  void take_requests();
  void handle(const seatpan_DesignRequest& r, dds_time_t written);
  void work();
  Answer execute(Job& job);
  void cancel_job(Job& job, CancelReason why);
  // How an answer holds the client's place in the client table (and so its result instance's history):
  // a computed or stored answer reserves one; a refusal (invalid, conflict, BUSY) only refreshes a place
  // the client already has, so a flood of refusals under new ids cannot push real clients out.
  enum class Track { reserve, if_known };
  // Stores (unless told otherwise) and publishes the one final answer to a request.
  // Returns the status sent (SOLVER_FAILURE if the answer did not fit the DesignResult bounds).
  seatpan_Status finish(const std::string& client_id, const std::string& request_id, unsigned long long seq,
                        const std::string& content_key, Answer answer, bool store,
                        Track track = Track::reserve);
  // Holds a place in the client table for a client about to be served (evicting the longest idle one
  // if it is full); false if every place belongs to a client with work in flight.
  bool reserve_client(const std::string& client_id);
  bool touch_client(const std::string& client_id);  // refreshes an existing place only
  void answer_refused();  // BUSY for the requests WriterIdLimit kept out of the reader
  void forget_unmatched_writers();
  void release_instances(const std::string& client_id);
  void publish_progress(Job& job, const app::Progress& p);
  void publish_status(const char* state);
  // A store operation failed / succeeded: the failure is logged and reported in ServiceStatus.
  void store_failed(const std::string& why);
  void store_ok();
  std::string store_problem();  // empty while the store is healthy
  void check_deadlines();
  void reap_idle_clients();
  void shut_down();

  // Replicas (config_.pool non-empty; I/O thread unless said otherwise), docs/service.md "Replicas".
  using Guid = std::array<unsigned char, 16>;  // a participant's GUID
  struct Peer {
    Guid participant{};
    dds_instance_handle_t status_writer = 0;
  };
  struct PeerResult {  // a result published by another replica, kept until its publisher is known
    Guid participant{};
    std::string service_id, client_id, request_id;
    Answer answer;
    Clock::time_point received;
  };
  struct EarlyRequest {  // received before the pool settled: handled once the peers are known
    seatpan_DesignRequest sample;
    dds_time_t written;
  };
  bool pooled() const { return !config_.pool.empty(); }
  bool leads(const RequestKey& key);  // this replica wins the key (always, alone); locks mutex_
  bool should_run(const Job& job);    // under mutex_: wins, not claimed by a live peer, unanswered
  bool claimed_elsewhere(const RequestKey& key);  // under mutex_
  void park(const JobPtr& job);                   // under mutex_: not ours (now); kept until answered
  void take_statuses();                           // membership, from the peers' ServiceStatus
  void take_peer_results();                       // answered by another replica: stored, never recomputed
  void take_peer_progress();                      // a peer's running job: its claim
  void answered_elsewhere(PeerResult r);
  void join(const std::string& service_id);
  void leave(const std::string& service_id, const std::string& why);
  void rebalance();                // parked requests this replica now wins go to its queue
  void resend_running_progress();  // the claims' heartbeat
  std::optional<Guid> participant_of(dds_entity_t reader, dds_instance_handle_t writer);

  ServiceConfig config_;
  JobRunner runner_;
  WriterIdLimit id_limit_;    // outlives domain_: it is the request topic's filter
  std::string store_notice_;  // set once at start-up (a damaged store was replaced), before store_
  std::unique_ptr<ResultStore> store_;
  Domain domain_;
  Entity request_reader_, result_writer_, progress_writer_, status_writer_;
  Entity waitset_, read_condition_, stop_condition_;
  std::optional<PeerWatch> peer_watch_;  // logs QoS conflicts, lost/rejected samples and matches (I/O thread)
  Entity status_reader_, peer_result_reader_, peer_progress_reader_;  // pool only
  BoundedQueue<JobPtr> queue_;
  std::vector<std::thread> workers_;

  std::mutex mutex_;                        // guards in_flight_ and client_seen_
  std::map<RequestKey, JobPtr> in_flight_;  // queued or running
  std::set<RequestKey> resumed_;            // resumed from the store by this run (I/O thread only)
  std::mutex store_problem_mutex_;
  std::string store_problem_;  // the last store operation's failure, empty once one succeeds
  std::map<std::string, Clock::time_point> client_seen_;  // last answer per client instance, <= max_clients
  std::size_t refused_dropped_logged_ = 0;                // I/O thread only
  std::atomic<bool> stopping_{false};
  std::atomic<unsigned> running_{0};
  std::atomic<unsigned long long> served_{0}, computed_{0}, rejected_{0};
  const Clock::time_point started_ = Clock::now();
  const dds_time_t started_wall_ = dds_time();  // requests written before it are a history's redelivery

  // Pool state. replicas_, parked_ and claims_ are guarded by mutex_; the rest is the I/O thread's.
  ReplicaSet replicas_{""};                   // set to this service's id in the constructor
  std::map<RequestKey, JobPtr> parked_;       // requests another replica wins: kept until answered
  std::map<RequestKey, std::string> claims_;  // a live peer is running the request (its progress)
  std::map<std::string, Peer> peers_;         // running pool members by service id
  std::map<Guid, std::string> peer_ids_;      // participant -> service id, of every pool member seen
  std::deque<PeerResult> held_results_;       // from participants not (yet) known as pool members
  std::vector<EarlyRequest> early_;           // until the pool settled
  bool settled_ = false, rebalance_due_ = false;
  std::atomic<bool> hand_over_{false};  // stopping with live peers: queued and running work is left to them
};

}  // namespace seatpan::dds
