#include "seatpan/dds/service.hpp"
#include "seatpan/dds/take_all.hpp"

#include <unistd.h>

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "seatpan/app/job_json.hpp"
#include "seatpan/dds/log.hpp"
#include "seatpan/dds/qos_profiles.hpp"
#include "seatpan/dds/result_sample.hpp"

#ifndef SEATPAN_VERSION
#define SEATPAN_VERSION "unknown"
#endif

namespace seatpan::dds {

namespace {

// On stop, the last part of --grace that is left to the cancellation of running jobs: the longest gap
// between two cancellation polls of an evaluation (the system assembly, 0.4 s on the default mesh) with
// room for a loaded machine, and the acknowledgement of the results.
constexpr double kCancelAllowanceS = 1.0;

std::string default_service_id() {
  std::array<char, 64> host{};
  if (gethostname(host.data(), host.size() - 1) != 0) host = {'h', 'o', 's', 't'};
  return fmt::format("{:.40}:{}", host.data(), getpid());
}

// Text of a bounded wire string without trusting its terminator (used only to address an answer).
template <std::size_t N>
std::string bounded(const char (&s)[N]) {
  return std::string(s, strnlen(s, N - 1));
}

Entity make_endpoint(dds_entity_t handle, const char* what) { return Entity(handle, what); }

// Results held for a publisher not yet known as a pool member: bounded, and dropped after a while (a
// peer's status arrives within a second of its results; what stays unknown is not from a member).
constexpr std::size_t kMaxHeldResults = 1024;
constexpr auto kHoldResults = std::chrono::seconds(30);
constexpr std::size_t kMaxClaims = 65536;

// Opens the store; a damaged file is moved aside (kept for inspection, never deleted) and a new store is
// started in its place, with `notice` saying so: the service keeps answering, durably, and reports the
// loss of the earlier answers in ServiceStatus. Every other failure (0-byte, read-only, unopenable)
// stops the start-up with the store's own message.
std::unique_ptr<ResultStore> open_store(const std::string& path, std::size_t max_rows, std::string& notice) {
  try {
    return std::make_unique<ResultStore>(path, max_rows);
  } catch (const StoreDamaged& e) {
    const std::string aside = fmt::format("{}.damaged-{}", path, std::time(nullptr));
    std::error_code ec;
    std::filesystem::rename(path, aside, ec);
    if (ec) throw std::runtime_error(fmt::format("{}; it cannot be moved aside: {}", e.what(), ec.message()));
    for (const char* suffix : {"-wal", "-shm"}) std::filesystem::rename(path + suffix, aside + suffix, ec);
    notice = fmt::format("{}; moved to '{}', answers stored before are not available", e.what(), aside);
    log_event("error", "store.damaged", {{"store", path}, {"moved_to", aside}, {"reason", e.what()}});
    return std::make_unique<ResultStore>(path, max_rows);
  }
}

}  // namespace

Service::Service(ServiceConfig config, JobRunner runner)
    : config_(std::move(config)),
      runner_(std::move(runner)),
      id_limit_(config_.max_ids_per_writer, kReaderInstances - 64),
      store_(open_store(config_.store_path, config_.store_max_rows, store_notice_)),
      domain_(config_.domain, config_.security),
      queue_(config_.max_queue) {
  if (config_.workers < 1) throw std::invalid_argument("--workers must be at least 1");
  if (config_.max_queue < 1) throw std::invalid_argument("--max-queue must be at least 1");
  if (!(config_.request_timeout_s > 0)) throw std::invalid_argument("--request-timeout must be positive");
  if (config_.service_id.empty()) config_.service_id = default_service_id();
  if (config_.service_id.size() > seatpan_MAX_ID)
    throw std::invalid_argument(fmt::format("--service-id is longer than {} characters", seatpan_MAX_ID));
  if (config_.max_clients < 1) throw std::invalid_argument("--max-clients must be at least 1");
  if (config_.max_ids_per_writer < 1) throw std::invalid_argument("--max-ids-per-writer must be at least 1");
  if (config_.pool.size() > seatpan_MAX_NAME)
    throw std::invalid_argument(fmt::format("--pool is longer than {} characters", seatpan_MAX_NAME));
  if (std::any_of(config_.pool.begin(), config_.pool.end(), [](char c) { return c <= ' ' || c > '~'; }))
    throw std::invalid_argument("--pool must be printable ASCII without spaces");
  replicas_ = ReplicaSet(config_.service_id);
  const dds_entity_t pp = domain_.participant.get();
  id_limit_.install(domain_.request_topic.get());  // before the reader exists (Cyclone's rule)
  {
    Qos q;
    set_request_qos(q.get());
    set_lossless_reader(q.get());
    request_reader_ = make_endpoint(dds_create_reader(pp, domain_.request_topic.get(), q.get(), nullptr),
                                    "dds_create_reader(DesignRequest)");
  }
  {
    Qos q;
    set_result_qos(q.get());
    result_writer_ = make_endpoint(dds_create_writer(pp, domain_.result_topic.get(), q.get(), nullptr),
                                   "dds_create_writer(DesignResult)");
  }
  {
    Qos q;
    set_progress_qos(q.get());
    progress_writer_ = make_endpoint(dds_create_writer(pp, domain_.progress_topic.get(), q.get(), nullptr),
                                     "dds_create_writer(Progress)");
  }
  {
    Qos q;
    set_status_qos(q.get());
    status_writer_ = make_endpoint(dds_create_writer(pp, domain_.status_topic.get(), q.get(), nullptr),
                                   "dds_create_writer(ServiceStatus)");
  }
  peer_watch_.emplace(pp, "service", true);
  peer_watch_->watch_reader(request_reader_.get(), kRequestTopic);
  peer_watch_->watch_writer(result_writer_.get(), kResultTopic);
  peer_watch_->watch_writer(progress_writer_.get(), kProgressTopic);
  peer_watch_->watch_writer(status_writer_.get(), kStatusTopic);
  if (pooled()) {
    // The peers' statuses (membership), results (answered: stored, never recomputed) and progress (a
    // running job's claim). Polled on the I/O thread's 50 ms tick; no listeners.
    Qos sq;
    set_status_qos(sq.get());
    dds_qset_history(sq.get(), DDS_HISTORY_KEEP_LAST, 8);
    status_reader_ = make_endpoint(dds_create_reader(pp, domain_.status_topic.get(), sq.get(), nullptr),
                                   "dds_create_reader(ServiceStatus)");
    Qos rq;
    set_result_qos(rq.get());
    set_lossless_reader(rq.get());
    peer_result_reader_ = make_endpoint(dds_create_reader(pp, domain_.result_topic.get(), rq.get(), nullptr),
                                        "dds_create_reader(DesignResult)");
    Qos pq;
    set_progress_qos(pq.get());
    peer_progress_reader_ =
        make_endpoint(dds_create_reader(pp, domain_.progress_topic.get(), pq.get(), nullptr),
                      "dds_create_reader(Progress)");
  }
  waitset_ = Entity(dds_create_waitset(pp), "dds_create_waitset");
  read_condition_ =
      Entity(dds_create_readcondition(request_reader_.get(), DDS_ANY_STATE), "dds_create_readcondition");
  stop_condition_ = Entity(dds_create_guardcondition(pp), "dds_create_guardcondition");
  check(dds_waitset_attach(waitset_.get(), read_condition_.get(), 0), "dds_waitset_attach(requests)");
  check(dds_waitset_attach(waitset_.get(), stop_condition_.get(), 0), "dds_waitset_attach(stop)");
}

Service::~Service() {
  stop();
  queue_.close_and_drain();
  for (auto& w : workers_)
    if (w.joinable()) w.join();
}

void Service::stop() {
  if (!stopping_.exchange(true)) dds_set_guardcondition(stop_condition_.get(), true);
}

void Service::resume_pending() {
  // Requests accepted by an earlier run and never answered (it was killed): queued again, in the order
  // they were accepted, beyond the queue's capacity if need be (they were admitted under it once).
  std::vector<PendingRequest> rows;
  try {
    rows = store_->pending();
  } catch (const std::exception& e) {
    store_failed(e.what());
    return;
  }
  for (auto& p : rows) {
    auto job = std::make_shared<Job>();
    job->client_id = p.client_id;
    job->request_id = p.request_id;
    job->content_key = p.content_key;
    job->seq = p.seq;
    job->deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(config_.request_timeout_s));
    try {
      job->spec = app::spec_from_json(nlohmann::json::parse(p.job));
    } catch (const std::exception& e) {
      finish(p.client_id, p.request_id, p.seq, p.content_key,
             {seatpan_SOLVER_FAILURE,
              fmt::format("the stored request cannot be resumed: {}", e.what()),
              {},
              false},
             true);
      continue;
    }
    resumed_.insert({p.client_id, p.request_id});
    log_event("info", "request.resumed", {{"client_id", p.client_id}, {"request_id", p.request_id}});
    if (pooled()) {
      // Whose it is now is decided once the pool settled; answered meanwhile (a peer's result
      // history arrives during the settling), it is dropped.
      std::lock_guard lock(mutex_);
      park(job);
      continue;
    }
    {
      std::lock_guard lock(mutex_);
      in_flight_.emplace(RequestKey{p.client_id, p.request_id}, job);
    }
    queue_.push_beyond_capacity(job);
  }
}

void Service::run() {
  resume_pending();
  for (int i = 0; i < config_.workers; ++i) workers_.emplace_back([this] { work(); });
  publish_status("running");
  log_event("info", "ready",
            {{"service_id", config_.service_id},
             {"version", SEATPAN_VERSION},
             {"workers", config_.workers},
             {"max_queue", config_.max_queue},
             {"store", config_.store_path},
             {"store_max_rows", config_.store_max_rows},
             {"max_clients", config_.max_clients},
             {"max_ids_per_writer", config_.max_ids_per_writer},
             {"result_ttl_s", config_.result_ttl_s},
             {"pool", config_.pool}});
  auto last_status = Clock::now();
  while (!stopping_) {
    // A short timeout doubles as the tick of the request-deadline watchdog and the status heartbeat.
    check(dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(50)), "dds_waitset_wait");
    if (stopping_) break;
    if (pooled()) {
      take_statuses();
      take_peer_results();
      take_peer_progress();
    }
    take_requests();
    answer_refused();
    check_deadlines();
    peer_watch_->poll();
    if (pooled() && !settled_ &&
        Clock::now() - started_ >= std::chrono::duration<double>(config_.pool_settle_s)) {
      settled_ = true;
      std::vector<std::string> members;
      {
        std::lock_guard lock(mutex_);
        members.assign(replicas_.members().begin(), replicas_.members().end());
      }
      log_event("info", "pool.settled", {{"pool", config_.pool}, {"members", members}});
      for (const auto& e : std::exchange(early_, {})) handle(e.sample, e.written);
      rebalance_due_ = true;
    }
    if (Clock::now() - last_status >= std::chrono::seconds(1)) {
      publish_status("running");
      reap_idle_clients();
      forget_unmatched_writers();
      if (pooled()) {
        resend_running_progress();
        rebalance_due_ = true;  // also picks up what a missed status change left parked
      }
      last_status = Clock::now();
    }
    if (settled_ && rebalance_due_) {
      rebalance_due_ = false;
      rebalance();
    }
  }
  shut_down();
}

void Service::take_requests() {
  constexpr int kBatch = 16;
  std::array<void*, kBatch> samples{};
  std::array<dds_sample_info_t, kBatch> infos{};
  for (;;) {
    samples.fill(nullptr);  // null pointers: Cyclone loans its own buffers
    const dds_return_t n = dds_take(request_reader_.get(), samples.data(), infos.data(), kBatch, kBatch);
    if (n < 0) {
      log_event("error", "dds.take_failed", {{"reason", dds_strretcode(n)}});
      return;
    }
    if (n == 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto& r = *static_cast<const seatpan_DesignRequest*>(samples[i]);
      if (pooled() && !settled_ && early_.size() < static_cast<std::size_t>(kReaderSamplesTotal))
        early_.push_back({r, infos[i].source_timestamp});  // whose it is needs the peers
      else
        handle(r, infos[i].source_timestamp);
    }
    dds_return_loan(request_reader_.get(), samples.data(), n);
    if (n < kBatch) return;
  }
}

void Service::handle(const seatpan_DesignRequest& r, dds_time_t written) {
  const std::string client_id = bounded(r.client_id), request_id = bounded(r.request_id);
  try {
    if (client_id.empty()) {
      // Results are keyed on client_id: without one there is nobody to address an answer to.
      log_event("warn", "request.unanswerable", {{"request_id", request_id}, {"reason", "empty client_id"}});
      ++rejected_;
      return;
    }
    app::JobSpec spec;
    std::string content_key, invalid;
    try {
      spec = spec_from_request(r, config_.policy);
      content_key = dds::content_key(spec);
    } catch (const InvalidRequest& e) {
      invalid = e.what();
    }
    const auto answer_now = [&](seatpan_Status status, std::string message, const char* event) {
      ++rejected_;
      log_event("info", event, {{"client_id", client_id}, {"request_id", request_id}, {"reason", message}});
      finish(client_id, request_id, r.seq, content_key, {status, std::move(message), {}, false}, false,
             Track::if_known);
    };
    const auto conflict = [&] {
      answer_now(seatpan_INVALID_REQUEST,
                 fmt::format("invalid field 'request_id': '{}' was already used by client '{}' for a request "
                             "with different contents (choose a new request id)",
                             request_id, client_id),
                 "request.conflict");
    };
    const RequestKey key{client_id, request_id};
    // In a pool every replica sees every request; only the one that wins its key answers it (a refusal
    // or a stored answer as much as a computed one). The others park it, durably, until it is answered.
    const bool lead = leads(key);
    bool in_flight = false, same_contents = false;
    {
      std::lock_guard lock(mutex_);
      for (const auto* table : {&in_flight_, &parked_})
        if (auto it = table->find(key); it != table->end()) {
          in_flight = true;
          same_contents = invalid.empty() && it->second->content_key == content_key;
        }
    }
    // The client's writer history redelivers (once, at the match) requests this run resumed from the
    // store: the resumed job answers them, a second answer would be a second final result.
    const bool resumed_here = invalid.empty() && resumed_.erase(key) > 0;
    if (in_flight && same_contents) {
      log_event("info", "request.duplicate_in_flight",
                {{"client_id", client_id}, {"request_id", request_id}});
      return;  // the job already queued or running answers it: still exactly one final result
    }
    if (!lead && (in_flight || !invalid.empty())) return;  // the winner refuses it
    // An invalid request is answered with its own reason, whatever was sent before under its id.
    if (!invalid.empty()) return answer_now(seatpan_INVALID_REQUEST, invalid, "request.invalid");
    if (in_flight) return conflict();
    // A store that fails to answer a lookup is treated as not holding the request: it is computed
    // (and the failure reported), never answered SOLVER_FAILURE for the store's sake.
    std::optional<StoredAnswer> stored;
    std::optional<Answer> same;
    try {
      stored = store_->find_request(client_id, request_id);
      if (!stored) same = store_->find_content(content_key);
      store_ok();
    } catch (const std::exception& e) {
      store_failed(e.what());
      stored.reset();
      same.reset();
    }
    if (stored) {
      // An empty key: a peer's result stored before its request arrived here (its contents unknown).
      if (stored->content_key != content_key && !stored->content_key.empty())
        return lead ? conflict() : void();
      if (resumed_here) {
        log_event("info", "request.duplicate_resumed",
                  {{"client_id", client_id}, {"request_id", request_id}});
        return;
      }
      // Answered in the pool already. A request written before this replica started is its client's
      // history redelivered at the match, not a new ask: answering it would be a second final result.
      if (pooled() && (!lead || written < started_wall_)) {
        log_event("info", "request.answered_before", {{"client_id", client_id}, {"request_id", request_id}});
        return;
      }
      log_event("info", "request.replayed", {{"client_id", client_id}, {"request_id", request_id}});
      finish(client_id, request_id, r.seq, content_key, std::move(stored->answer), false);
      return;
    }
    if (same && lead) {
      log_event("info", "request.reused", {{"client_id", client_id}, {"request_id", request_id}});
      same->message = "reused the result of an identical earlier request";
      finish(client_id, request_id, r.seq, content_key, std::move(*same), true);
      return;
    }
    auto job = std::make_shared<Job>();
    job->client_id = client_id;
    job->request_id = request_id;
    job->content_key = content_key;
    job->seq = r.seq;
    job->spec = spec;
    job->deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(config_.request_timeout_s));
    if (!lead) {
      // Recorded as the winner records it, so that a takeover (also after this replica restarts)
      // has it; a failure only costs that durability: the winner still has the request.
      try {
        store_->put_pending(client_id, request_id, r.seq, content_key, app::to_json(spec).dump());
        store_ok();
      } catch (const std::exception& e) {
        store_failed(e.what());
      }
      std::lock_guard lock(mutex_);
      park(job);
      return;
    }
    // Admission. Only the I/O thread pushes, so a queue that has room now still has room at the push.
    // A request is durable (its store row committed) before it is queued: a restarted service resumes
    // it even when the client's writer history no longer holds it. A BUSY request was not accepted and
    // is not stored: its client retries with a new request.
    if (!reserve_client(client_id))
      return answer_now(seatpan_BUSY,
                        fmt::format("all {} client places (--max-clients) are held by clients with jobs "
                                    "in flight; retry later",
                                    config_.max_clients),
                        "request.busy");
    if (queue_.size() >= queue_.capacity())
      return answer_now(seatpan_BUSY,
                        fmt::format("the queue is full ({} jobs waiting); retry later", queue_.capacity()),
                        "request.busy");
    try {
      store_->put_pending(client_id, request_id, r.seq, content_key, app::to_json(spec).dump());
    } catch (const std::exception& e) {
      store_failed(e.what());
      return answer_now(
          seatpan_BUSY,
          fmt::format("the service cannot record the request durably ({}); retry later", e.what()),
          "request.busy");
    }
    store_ok();
    {
      std::lock_guard lock(mutex_);
      in_flight_.emplace(key, job);
    }
    if (!queue_.try_push(job)) {  // closed: the service is stopping
      {
        std::lock_guard lock(mutex_);
        in_flight_.erase(key);
      }
      try {
        store_->drop_pending(client_id, request_id);
      } catch (const std::exception& e) {
        store_failed(e.what());
      }
      return answer_now(seatpan_BUSY, "the service is stopping; retry later", "request.busy");
    }
    log_event("info", "request.queued",
              {{"client_id", client_id},
               {"request_id", request_id},
               {"model", spec.model},
               {"queue", queue_.size()}});
    publish_progress(*job, {0, spec.maxeval, 0.0, 0.0, "queued"});
  } catch (const std::exception& e) {
    // A store or DDS failure must not take the service down; the request still gets an answer if possible.
    log_event("error", "request.failed",
              {{"client_id", client_id}, {"request_id", request_id}, {"reason", e.what()}});
    try {
      finish(client_id, request_id, r.seq, "", {seatpan_SOLVER_FAILURE, e.what(), {}, false}, false,
             Track::if_known);
    } catch (const std::exception& e2) {
      log_event("error", "result.unpublished", {{"request_id", request_id}, {"reason", e2.what()}});
    }
  }
}

void Service::work() {
  while (auto job = queue_.pop()) {
    const RequestKey key{(*job)->client_id, (*job)->request_id};
    if (pooled()) {
      // Whose it is may have changed while it waited (a replica joined, a peer claimed or answered it).
      std::lock_guard lock(mutex_);
      if (!should_run(**job)) {
        in_flight_.erase(key);
        if (!(*job)->answered_elsewhere) park(*job);
        log_event("info", "request.handed_over",
                  {{"client_id", key.first},
                   {"request_id", key.second},
                   {"to", replicas_.winner(key.first, key.second)}});
        continue;
      }
      (*job)->started = true;
    }
    ++running_;
    const auto t0 = Clock::now();
    Answer a = execute(**job);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (pooled()) {
      // A peer answered it, or has the better claim, or this replica stops with live peers: no result
      // from here (the peer's is, or will be, the one final result).
      const int why = (*job)->reason;
      const bool yielded = (*job)->answered_elsewhere || why == static_cast<int>(CancelReason::yielded) ||
                           (why == static_cast<int>(CancelReason::stopping) && hand_over_);
      if (yielded) {
        {
          std::lock_guard lock(mutex_);
          in_flight_.erase(key);
          if (!(*job)->answered_elsewhere && !stopping_) {
            (*job)->cancel = false;
            (*job)->reason = static_cast<int>(CancelReason::none);
            (*job)->started = false;
            park(*job);
          }
        }
        log_event("info", "job.yielded",
                  {{"request_id", key.second}, {"answered_elsewhere", (*job)->answered_elsewhere.load()}});
        --running_;
        continue;
      }
    }
    const seatpan_Status status =
        finish((*job)->client_id, (*job)->request_id, (*job)->seq, (*job)->content_key, std::move(a), true);
    {
      std::lock_guard lock(mutex_);
      in_flight_.erase({(*job)->client_id, (*job)->request_id});
    }
    // Logged once the result is out and stored: the log line is not on the path from solver to client.
    log_event("info", "job.end",
              {{"request_id", (*job)->request_id}, {"status", status_name(status)}, {"seconds", seconds}});
    --running_;
  }
}

Answer Service::execute(Job& job) {
  const auto t0 = Clock::now();
  log_event("info", "job.start", {{"request_id", job.request_id}, {"model", job.spec.model}});
  Answer a;
  if (pooled()) publish_progress(job, {0, job.spec.maxeval, 0.0, 0.0, "started"});  // the claim
  try {
    if (config_.job_delay_s > 0) {
      const auto until = t0 + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(config_.job_delay_s));
      while (!job.cancel && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (job.cancel) throw app::JobCancelled("cancelled before the solver started");
    ++computed_;
    const app::ProgressFn progress = [&](const app::Progress& p) { publish_progress(job, p); };
    a.result = runner_(job.spec, progress, &job.cancel);
    a.status = seatpan_OK;
    a.message = a.result.message.empty() ? "ok" : a.result.message;
  } catch (const app::JobCancelled& e) {
    if (job.reason == static_cast<int>(CancelReason::timeout)) {
      a.status = seatpan_TIMEOUT;
      a.message = fmt::format("the request exceeded the service's time limit of {} s (--request-timeout)",
                              config_.request_timeout_s);
    } else {
      a.status = seatpan_CANCELLED;
      a.message = fmt::format("cancelled: the service is stopping ({})", e.what());
    }
  } catch (const std::invalid_argument& e) {
    a.status = seatpan_INVALID_REQUEST;
    a.message = e.what();
  } catch (const std::exception& e) {
    a.status = seatpan_SOLVER_FAILURE;
    a.message = fmt::format("solver failure: {}", e.what());
  }
  return a;
}

void Service::cancel_job(Job& job, CancelReason why) {
  int none = static_cast<int>(CancelReason::none);
  if (job.reason.compare_exchange_strong(none, static_cast<int>(why))) job.cancel = true;
}

void Service::check_deadlines() {
  const auto now = Clock::now();
  std::lock_guard lock(mutex_);
  for (auto& [key, job] : in_flight_)
    if (now > job->deadline && !job->cancel) {
      log_event("info", "job.timeout", {{"client_id", key.first}, {"request_id", key.second}});
      cancel_job(*job, CancelReason::timeout);
    }
}

seatpan_Status Service::finish(const std::string& client_id, const std::string& request_id,
                               unsigned long long seq, const std::string& content_key, Answer answer,
                               bool store, Track track) {
  // The sample is made first: an answer that does not fit the DesignResult bounds becomes a
  // SOLVER_FAILURE saying so, and that (not the unsendable answer) is what is stored, logged and sent.
  const Correlation c{client_id, request_id, seq};
  const ServiceIdentity who{config_.service_id, SEATPAN_VERSION};
  std::unique_ptr<ResultSample> sample;
  try {
    sample = std::make_unique<ResultSample>(answer, c, who);
  } catch (const std::length_error& e) {
    answer = {seatpan_SOLVER_FAILURE,
              fmt::format("the answer does not fit a DesignResult: {}", e.what()),
              {},
              false};
    sample = std::make_unique<ResultSample>(answer, c, who);
  }
  if (store) {
    try {
      store_->put(client_id, request_id, content_key, answer);
      store_ok();
    } catch (const std::exception& e) {
      store_failed(e.what());
    }
  }
  const dds_return_t rc = dds_write(result_writer_.get(), &sample->sample());
  if (rc < 0) {
    log_event("error", "result.write_failed", {{"request_id", request_id}, {"reason", dds_strretcode(rc)}});
    return answer.status;
  }
  ++served_;
  // A client without a place in the table (every place held by a client with work in flight, or an
  // answer that takes none) still gets its answer (reliable: the writer keeps it until the matched readers
  // acknowledged it), but its instance is released at once: no history for a late joiner, nothing held.
  const bool kept = track == Track::reserve ? reserve_client(client_id) : touch_client(client_id);
  if (!kept) release_instances(client_id);
  log_event("info", "result.published",
            {{"client_id", client_id},
             {"request_id", request_id},
             {"status", status_name(sample->sample().status)},
             {"cached", answer.cached}});
  return answer.status;
}

void Service::store_failed(const std::string& why) {
  log_event("error", "store.failed", {{"reason", why}});
  std::lock_guard lock(store_problem_mutex_);
  store_problem_ = why;
}

void Service::store_ok() {
  std::lock_guard lock(store_problem_mutex_);
  store_problem_.clear();
}

std::string Service::store_problem() {
  std::lock_guard lock(store_problem_mutex_);
  if (store_problem_.empty()) return store_notice_;
  return store_notice_.empty() ? store_problem_ : store_problem_ + "; " + store_notice_;
}

void Service::publish_progress(Job& job, const app::Progress& p) {
  {
    std::lock_guard lock(job.progress_mutex);
    job.last_progress = p;
  }
  seatpan_Progress s{};
  copy_bounded(s.client_id, job.client_id, "client_id");
  copy_bounded(s.request_id, job.request_id, "request_id");
  s.evaluations = static_cast<std::uint32_t>(std::max(0, p.evaluations));
  s.max_evaluations = static_cast<std::uint32_t>(std::max(0, p.max_evaluations));
  s.best_angle_deg = p.best_angle_deg;
  s.best_objective = p.best_objective;
  std::snprintf(s.phase, sizeof s.phase, "%s", p.phase.c_str());
  // Best effort by design: a lost progress sample is harmless, so a failure is only logged.
  if (const dds_return_t rc = dds_write(progress_writer_.get(), &s); rc < 0)
    log_event("warn", "progress.write_failed",
              {{"request_id", job.request_id}, {"reason", dds_strretcode(rc)}});
}

void Service::publish_status(const char* state) {
  seatpan_ServiceStatus s{};
  copy_bounded(s.service_id, config_.service_id, "service_id");
  copy_bounded(s.version, SEATPAN_VERSION, "version");
  copy_bounded(s.state, state, "state");
  s.workers = static_cast<std::uint32_t>(config_.workers);
  s.queue_capacity = static_cast<std::uint32_t>(config_.max_queue);
  s.queue_length = static_cast<std::uint32_t>(queue_.size());
  s.in_flight = running_;
  s.served = served_;
  s.computed = computed_;
  s.rejected = rejected_;
  s.uptime_s = std::chrono::duration<double>(Clock::now() - started_).count();
  {
    std::lock_guard lock(mutex_);
    s.clients = static_cast<std::uint32_t>(client_seen_.size());
  }
  s.max_clients = static_cast<std::uint32_t>(config_.max_clients);
  const std::string problem = store_problem();
  copy_bounded(s.store, problem.empty() ? "ok" : "degraded", "store");
  copy_bounded(s.pool, config_.pool, "pool");
  std::snprintf(s.store_problem, sizeof s.store_problem, "%s", problem.c_str());
  if (const dds_return_t rc = dds_write(status_writer_.get(), &s); rc < 0)
    log_event("warn", "status.write_failed", {{"reason", dds_strretcode(rc)}});
}

void Service::reap_idle_clients() {
  // Cyclone keeps per-instance state in the writers for every client id ever answered; unregistering
  // an idle client's instances is what keeps memory bounded however many clients come and go.
  const auto limit = Clock::now() - std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(config_.result_ttl_s));
  std::vector<std::string> idle;
  {
    std::lock_guard lock(mutex_);
    for (auto it = client_seen_.begin(); it != client_seen_.end();) {
      const bool busy = std::any_of(in_flight_.begin(), in_flight_.end(),
                                    [&](const auto& kv) { return kv.second->client_id == it->first; });
      if (it->second < limit && !busy) {
        idle.push_back(it->first);
        it = client_seen_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (const auto& client : idle) {
    release_instances(client);
    log_event("info", "client.expired", {{"client_id", client}});
  }
}

void Service::release_instances(const std::string& client_id) {
  // Unregistering drops the instance from the writer's history index; its samples are freed once the
  // matched readers acknowledged them (Cyclone's whc), so memory follows the live clients only.
  seatpan_DesignResult key{};
  copy_bounded(key.client_id, client_id, "client_id");
  dds_unregister_instance(result_writer_.get(), &key);
  seatpan_Progress pkey{};
  copy_bounded(pkey.client_id, client_id, "client_id");
  dds_unregister_instance(progress_writer_.get(), &pkey);
}

bool Service::touch_client(const std::string& client_id) {
  std::lock_guard lock(mutex_);
  auto it = client_seen_.find(client_id);
  if (it == client_seen_.end()) return false;
  it->second = Clock::now();
  return true;
}

bool Service::reserve_client(const std::string& client_id) {
  // The table is bounded (--max-clients): a new client takes the place of the one idle the longest, whose
  // instances are released as if its --result-ttl had passed. Only when every place belongs to a client
  // with a job queued or running is the new one refused.
  std::string evicted;
  {
    std::lock_guard lock(mutex_);
    if (auto it = client_seen_.find(client_id); it != client_seen_.end()) {
      it->second = Clock::now();
      return true;
    }
    if (client_seen_.size() >= config_.max_clients) {
      std::set<std::string> busy;
      for (const auto& [key, job] : in_flight_) busy.insert(key.first);
      auto oldest = client_seen_.end();
      for (auto it = client_seen_.begin(); it != client_seen_.end(); ++it)
        if (!busy.contains(it->first) && (oldest == client_seen_.end() || it->second < oldest->second))
          oldest = it;
      if (oldest == client_seen_.end()) return false;
      evicted = oldest->first;
      client_seen_.erase(oldest);
    }
    client_seen_.emplace(client_id, Clock::now());
  }
  if (!evicted.empty()) {
    release_instances(evicted);
    log_event("info", "client.evicted", {{"client_id", evicted}, {"for", client_id}});
  }
  return true;
}

void Service::answer_refused() {
  for (const auto& r : id_limit_.take_refused()) {
    ++rejected_;
    log_event("info", "request.busy",
              {{"client_id", r.client_id}, {"request_id", r.request_id}, {"reason", "writer id limit"}});
    finish(r.client_id, r.request_id, r.seq, "",
           {seatpan_BUSY,
            fmt::format("the request's writer already uses {} client ids (--max-ids-per-writer); use one "
                        "client id per writer",
                        id_limit_.per_writer()),
            {},
            false},
           false, Track::if_known);
  }
}

void Service::forget_unmatched_writers() {
  std::vector<dds_instance_handle_t> handles(kReaderInstances);
  const dds_return_t n = dds_get_matched_publications(request_reader_.get(), handles.data(), handles.size());
  if (n < 0) return;
  handles.resize(std::min<std::size_t>(static_cast<std::size_t>(n), handles.size()));
  id_limit_.retain({handles.begin(), handles.end()});
  if (const std::size_t dropped = id_limit_.dropped(); dropped > refused_dropped_logged_) {
    log_event("warn", "request.refused_unanswered", {{"count", dropped - refused_dropped_logged_}});
    refused_dropped_logged_ = dropped;
  }
}

// ---- Replicas (docs/service.md, "Replicas") ----------------------------------------------------------

bool Service::leads(const RequestKey& key) {
  if (!pooled()) return true;
  std::lock_guard lock(mutex_);
  return replicas_.wins(key.first, key.second);
}

bool Service::claimed_elsewhere(const RequestKey& key) {
  const auto it = claims_.find(key);
  return it != claims_.end() && it->second != config_.service_id && replicas_.contains(it->second);
}

bool Service::should_run(const Job& job) {
  if (!pooled()) return true;
  const RequestKey key{job.client_id, job.request_id};
  return !job.answered_elsewhere && replicas_.wins(key.first, key.second) && !claimed_elsewhere(key);
}

void Service::park(const JobPtr& job) { parked_[{job->client_id, job->request_id}] = job; }

std::optional<Service::Guid> Service::participant_of(dds_entity_t reader, dds_instance_handle_t writer) {
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, writer);
  if (!ep) return std::nullopt;  // no longer matched
  Guid g{};
  static_assert(sizeof ep->participant_key.v == std::tuple_size_v<Guid>);
  std::memcpy(g.data(), ep->participant_key.v, g.size());
  dds_builtintopic_free_endpoint(ep);
  return g;
}

void Service::join(const std::string& service_id) {
  std::lock_guard lock(mutex_);
  if (!replicas_.add(service_id)) return;
  rebalance_due_ = true;
  log_event("info", "pool.joined", {{"service_id", service_id}, {"members", replicas_.members().size()}});
}

void Service::leave(const std::string& service_id, const std::string& why) {
  peers_.erase(service_id);
  std::lock_guard lock(mutex_);
  if (!replicas_.remove(service_id)) return;
  std::erase_if(claims_, [&](const auto& kv) { return kv.second == service_id; });
  rebalance_due_ = true;
  log_event("info", "pool.left",
            {{"service_id", service_id}, {"reason", why}, {"members", replicas_.members().size()}});
}

void Service::take_statuses() {
  take_all<8>(status_reader_.get(), [&](void* p, const dds_sample_info_t& info) {
    const auto& s = *static_cast<const seatpan_ServiceStatus*>(p);
    const std::string id = bounded(s.service_id);  // a key field: valid in an invalid sample too
    if (id == config_.service_id) return;
    const auto peer = peers_.find(id);
    if (!info.valid_data) {
      // Disposed (stopped) or no writer alive (lease expired): only the member's own writer, or Cyclone's
      // verdict that no writer is left, takes it out.
      if (peer != peers_.end() && (info.publication_handle == peer->second.status_writer ||
                                   info.instance_state == DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE))
        leave(id,
              info.instance_state == DDS_NOT_ALIVE_DISPOSED_INSTANCE_STATE ? "disposed" : "liveliness lost");
      return;
    }
    if (bounded(s.pool) != config_.pool) return;
    const auto who = participant_of(status_reader_.get(), info.publication_handle);
    if (!who) return;
    if (peer != peers_.end() && peer->second.participant != *who) return;  // a second claim on a live id
    peer_ids_[*who] = id;
    if (bounded(s.state) == "running") {
      peers_[id] = {*who, info.publication_handle};
      join(id);
    } else {
      leave(id, bounded(s.state));
    }
  });
  // A killed peer disposes nothing: its writer is unmatched once its lease expired.
  std::vector<dds_instance_handle_t> handles(256);
  const dds_return_t n = dds_get_matched_publications(status_reader_.get(), handles.data(), handles.size());
  if (n < 0 || static_cast<std::size_t>(n) > handles.size()) return;
  handles.resize(static_cast<std::size_t>(n));
  std::vector<std::string> gone;
  for (const auto& [id, peer] : peers_)
    if (std::find(handles.begin(), handles.end(), peer.status_writer) == handles.end()) gone.push_back(id);
  for (const auto& id : gone) leave(id, "unmatched");
}

void Service::take_peer_results() {
  take_all<16>(peer_result_reader_.get(), [&](void* p, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    const auto& s = *static_cast<const seatpan_DesignResult*>(p);
    if (bounded(s.service_id) == config_.service_id) return;  // its own, delivered locally
    const auto who = participant_of(peer_result_reader_.get(), info.publication_handle);
    if (!who) return;
    PeerResult r{*who,
                 bounded(s.service_id),
                 bounded(s.client_id),
                 bounded(s.request_id),
                 answer_from_sample(s),
                 Clock::now()};
    if (held_results_.size() >= kMaxHeldResults) held_results_.pop_front();
    held_results_.push_back(std::move(r));
  });
  // Accepted from a participant that publishes the status of the pool member the result names (as a
  // client accepts it): a peer outside the pool cannot mark requests answered.
  const auto now = Clock::now();
  for (auto it = held_results_.begin(); it != held_results_.end();) {
    const auto id = peer_ids_.find(it->participant);
    if (id != peer_ids_.end() && id->second == it->service_id) {
      answered_elsewhere(std::move(*it));
      it = held_results_.erase(it);
    } else if (now - it->received > kHoldResults) {
      log_event(
          "warn", "pool.result_ignored",
          {{"service_id", it->service_id}, {"request_id", it->request_id}, {"reason", "not a pool member"}});
      it = held_results_.erase(it);
    } else {
      ++it;
    }
  }
}

void Service::answered_elsewhere(PeerResult r) {
  const RequestKey key{r.client_id, r.request_id};
  // Stored as if computed here (first answer wins), so that this replica never recomputes it: not for a
  // replay, nor for identical contents (the QUEUED row's content key stays). INVALID_REQUEST and BUSY
  // are not stored by any replica; the request is answered all the same.
  try {
    if (r.answer.status == seatpan_INVALID_REQUEST || r.answer.status == seatpan_BUSY)
      store_->drop_pending(r.client_id, r.request_id);
    else
      store_->put(r.client_id, r.request_id, "", r.answer);
    store_ok();
  } catch (const std::exception& e) {
    store_failed(e.what());
  }
  bool known = false;
  {
    std::lock_guard lock(mutex_);
    known = parked_.erase(key) > 0;
    claims_.erase(key);
    if (auto it = in_flight_.find(key); it != in_flight_.end()) {
      known = true;
      it->second->answered_elsewhere = true;
      cancel_job(*it->second, CancelReason::yielded);
    }
  }
  if (known)
    log_event("info", "request.answered_elsewhere",
              {{"client_id", r.client_id}, {"request_id", r.request_id}, {"by", r.service_id}});
}

void Service::take_peer_progress() {
  take_all<16>(peer_progress_reader_.get(), [&](void* p, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    const auto& s = *static_cast<const seatpan_Progress*>(p);
    if (bounded(s.phase) == "queued") return;  // queued is not running: no claim (a joiner may take it)
    const auto who = participant_of(peer_progress_reader_.get(), info.publication_handle);
    if (!who) return;
    const auto id = peer_ids_.find(*who);
    if (id == peer_ids_.end() || id->second == config_.service_id) return;
    const RequestKey key{bounded(s.client_id), bounded(s.request_id)};
    std::lock_guard lock(mutex_);
    if (!replicas_.contains(id->second)) return;
    const auto mine = in_flight_.find(key);
    if (mine == in_flight_.end() && !parked_.contains(key)) return;  // bounded by what this one holds
    if (claims_.size() >= kMaxClaims && !claims_.contains(key)) return;
    claims_[key] = id->second;
    // Both running it (their views of the pool differed): the one with the lower weight yields.
    if (mine != in_flight_.end() && mine->second->started &&
        rendezvous_weight(id->second, key.first, key.second) >
            rendezvous_weight(config_.service_id, key.first, key.second)) {
      log_event("info", "job.yield", {{"request_id", key.second}, {"to", id->second}});
      cancel_job(*mine->second, CancelReason::yielded);
    }
  });
}

void Service::rebalance() {
  std::vector<JobPtr> take;
  {
    std::lock_guard lock(mutex_);
    for (auto it = parked_.begin(); it != parked_.end();) {
      if (replicas_.wins(it->first.first, it->first.second) && !claimed_elsewhere(it->first)) {
        in_flight_[it->first] = it->second;
        take.push_back(it->second);
        it = parked_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (const JobPtr& job : take) {
    // Beyond the queue's capacity if need be: the pool admitted it once.
    queue_.push_beyond_capacity(job);
    log_event("info", "request.taken_over", {{"client_id", job->client_id}, {"request_id", job->request_id}});
    publish_progress(*job, {0, job->spec.maxeval, 0.0, 0.0, "queued"});
  }
}

void Service::resend_running_progress() {
  // A running job's last progress, once a second: a peer that joined since (or lost a best-effort
  // sample) learns the claim within a second, however long one evaluation takes.
  std::vector<JobPtr> running;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [key, job] : in_flight_)
      if (job->started) running.push_back(job);
  }
  for (const JobPtr& job : running) {
    app::Progress p;
    {
      std::lock_guard lock(job->progress_mutex);
      p = job->last_progress;
    }
    publish_progress(*job, p);
  }
}

void Service::shut_down() {
  log_event("info", "stopping", {{"in_flight", running_.load()}, {"queued", queue_.size()}});
  publish_status("stopping");
  if (pooled()) {
    // With live peers, a stopping replica hands its work over at once: "stopping" takes it out of their
    // pool, they take over what it won (its rows stay QUEUED here), so it answers nothing more itself.
    std::lock_guard lock(mutex_);
    hand_over_ = replicas_.members().size() > 1;
  }
  if (hand_over_) {
    log_event("info", "pool.hand_over", {{"queued", queue_.size()}, {"running", running_.load()}});
    for (const JobPtr& job : queue_.close_and_drain()) cancel_job(*job, CancelReason::stopping);
    std::lock_guard lock(mutex_);
    for (auto& [id, job] : in_flight_) cancel_job(*job, CancelReason::stopping);
  }
  // Queued jobs have not started: they are cancelled at once. Running ones get the grace period.
  for (const JobPtr& job : queue_.close_and_drain()) {
    cancel_job(*job, CancelReason::stopping);
    finish(job->client_id, job->request_id, job->seq, job->content_key,
           {seatpan_CANCELLED, "cancelled: the service stopped before the job started", {}, false}, true);
    std::lock_guard lock(mutex_);
    in_flight_.erase({job->client_id, job->request_id});
  }
  // Running jobs may finish until the last second of the grace period; then they are cancelled, which
  // reaches inside an evaluation at its next analysis step (a fraction of a second on the default mesh),
  // so that the CANCELLED results are out and the service has exited within --grace.
  const auto seconds = [](double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  const auto grace_end = Clock::now() + seconds(config_.grace_s);
  const auto cancel_at = grace_end - seconds(std::min(kCancelAllowanceS, config_.grace_s));
  while (running_ > 0 && Clock::now() < cancel_at) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  {
    std::lock_guard lock(mutex_);
    for (auto& [id, job] : in_flight_) cancel_job(*job, CancelReason::stopping);
  }
  for (auto& w : workers_) w.join();
  workers_.clear();
  // Results must reach the clients before the writer (and its history) goes away: within what is left of
  // the grace period, but at least 1 s (a live client acknowledges in milliseconds) and at most 3 s.
  const double ack_s = std::clamp(std::chrono::duration<double>(grace_end - Clock::now()).count(), 1.0, 3.0);
  if (dds_wait_for_acks(result_writer_.get(), static_cast<dds_duration_t>(ack_s * 1e9)) < 0)
    log_event("warn", "result.acks_timeout");
  seatpan_ServiceStatus key{};
  copy_bounded(key.service_id, config_.service_id, "service_id");
  publish_status("stopped");
  dds_writedispose(status_writer_.get(), &key);
  dds_wait_for_acks(status_writer_.get(), DDS_SECS(1));
  log_event("info", "stopped", {{"served", served_.load()}, {"computed", computed_.load()}});
}

}  // namespace seatpan::dds
