#include "seatpan/dds/service.hpp"

#include <unistd.h>

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>

#include "seatpan/dds/log.hpp"
#include "seatpan/dds/qos_profiles.hpp"
#include "seatpan/dds/result_sample.hpp"

#ifndef SEATPAN_VERSION
#define SEATPAN_VERSION "unknown"
#endif

namespace seatpan::dds {

namespace {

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

}  // namespace

Service::Service(ServiceConfig config, JobRunner runner)
    : config_(std::move(config)),
      runner_(std::move(runner)),
      store_(config_.store_path),
      domain_(config_.domain),
      queue_(config_.max_queue) {
  if (config_.workers < 1) throw std::invalid_argument("--workers must be at least 1");
  if (config_.max_queue < 1) throw std::invalid_argument("--max-queue must be at least 1");
  if (!(config_.request_timeout_s > 0)) throw std::invalid_argument("--request-timeout must be positive");
  if (config_.service_id.empty()) config_.service_id = default_service_id();
  if (config_.service_id.size() > seatpan_MAX_ID)
    throw std::invalid_argument(fmt::format("--service-id is longer than {} characters", seatpan_MAX_ID));
  const dds_entity_t pp = domain_.participant.get();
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

void Service::run() {
  for (int i = 0; i < config_.workers; ++i) workers_.emplace_back([this] { work(); });
  publish_status("running");
  log_event("info", "ready",
            {{"service_id", config_.service_id},
             {"version", SEATPAN_VERSION},
             {"workers", config_.workers},
             {"max_queue", config_.max_queue},
             {"store", config_.store_path}});
  auto last_status = Clock::now();
  while (!stopping_) {
    // A short timeout doubles as the tick of the request-deadline watchdog and the status heartbeat.
    check(dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(50)), "dds_waitset_wait");
    if (stopping_) break;
    take_requests();
    check_deadlines();
    if (Clock::now() - last_status >= std::chrono::seconds(1)) {
      publish_status("running");
      reap_idle_clients();
      last_status = Clock::now();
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
    for (dds_return_t i = 0; i < n; ++i)
      if (infos[i].valid_data) handle(*static_cast<const seatpan_DesignRequest*>(samples[i]));
    dds_return_loan(request_reader_.get(), samples.data(), n);
    if (n < kBatch) return;
  }
}

void Service::handle(const seatpan_DesignRequest& r) {
  const std::string client_id = bounded(r.client_id), request_id = bounded(r.request_id);
  try {
    if (client_id.empty()) {
      // Results are keyed on client_id: without one there is nobody to address an answer to.
      log_event("warn", "request.unanswerable", {{"request_id", request_id}, {"reason", "empty client_id"}});
      ++rejected_;
      return;
    }
    {
      std::lock_guard lock(mutex_);
      if (in_flight_.contains(request_id)) {
        log_event("info", "request.duplicate_in_flight",
                  {{"client_id", client_id}, {"request_id", request_id}});
        return;  // the job already running answers it: still exactly one final result
      }
    }
    app::JobSpec spec;
    std::string content_key, invalid;
    try {
      spec = spec_from_request(r, config_.policy);
      content_key = dds::content_key(spec);
    } catch (const InvalidRequest& e) {
      invalid = e.what();
    }
    const bool ids_ok = invalid.empty() || (invalid.find("'client_id'") == std::string::npos &&
                                            invalid.find("'request_id'") == std::string::npos);
    if (ids_ok) {
      if (auto stored = store_.find_request(request_id)) {
        if (stored->content_key == content_key) {
          log_event("info", "request.replayed", {{"client_id", client_id}, {"request_id", request_id}});
          finish(client_id, request_id, r.seq, content_key, std::move(stored->answer), false);
        } else {
          ++rejected_;
          finish(client_id, request_id, r.seq, content_key,
                 {seatpan_INVALID_REQUEST,
                  fmt::format("invalid field 'request_id': '{}' was already used for a different request",
                              request_id),
                  {},
                  false},
                 false);
        }
        return;
      }
    }
    if (!invalid.empty()) {
      ++rejected_;
      log_event("info", "request.invalid",
                {{"client_id", client_id}, {"request_id", request_id}, {"reason", invalid}});
      finish(client_id, request_id, r.seq, content_key, {seatpan_INVALID_REQUEST, invalid, {}, false},
             ids_ok);
      return;
    }
    if (auto same = store_.find_content(content_key)) {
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
    {
      std::lock_guard lock(mutex_);
      in_flight_.emplace(request_id, job);
    }
    if (!queue_.try_push(job)) {
      {
        std::lock_guard lock(mutex_);
        in_flight_.erase(request_id);
      }
      ++rejected_;
      log_event("info", "request.busy", {{"client_id", client_id}, {"request_id", request_id}});
      finish(client_id, request_id, r.seq, content_key,
             {seatpan_BUSY,
              fmt::format("the queue is full ({} jobs waiting); retry later", queue_.capacity()),
              {},
              false},
             true);
      return;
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
      finish(client_id, request_id, r.seq, "", {seatpan_SOLVER_FAILURE, e.what(), {}, false}, false);
    } catch (const std::exception& e2) {
      log_event("error", "result.unpublished", {{"request_id", request_id}, {"reason", e2.what()}});
    }
  }
}

void Service::work() {
  while (auto job = queue_.pop()) {
    ++running_;
    const auto t0 = Clock::now();
    Answer a = execute(**job);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const seatpan_Status status = a.status;
    finish((*job)->client_id, (*job)->request_id, (*job)->seq, (*job)->content_key, std::move(a), true);
    {
      std::lock_guard lock(mutex_);
      in_flight_.erase((*job)->request_id);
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
  for (auto& [id, job] : in_flight_)
    if (now > job->deadline && !job->cancel) {
      log_event("info", "job.timeout", {{"request_id", id}});
      cancel_job(*job, CancelReason::timeout);
    }
}

void Service::finish(const std::string& client_id, const std::string& request_id, unsigned long long seq,
                     const std::string& content_key, Answer answer, bool store) {
  if (store) {
    try {
      store_.put(request_id, client_id, content_key, answer);
    } catch (const std::exception& e) {
      log_event("error", "store.failed", {{"request_id", request_id}, {"reason", e.what()}});
    }
  }
  const Correlation c{client_id, request_id, seq};
  const ServiceIdentity who{config_.service_id, SEATPAN_VERSION};
  std::unique_ptr<ResultSample> sample;
  try {
    sample = std::make_unique<ResultSample>(answer, c, who);
  } catch (const std::length_error& e) {
    sample = std::make_unique<ResultSample>(Answer{seatpan_SOLVER_FAILURE, e.what(), {}, false}, c, who);
  }
  const dds_return_t rc = dds_write(result_writer_.get(), &sample->sample());
  if (rc < 0) {
    log_event("error", "result.write_failed", {{"request_id", request_id}, {"reason", dds_strretcode(rc)}});
    return;
  }
  ++served_;
  {
    std::lock_guard lock(mutex_);
    client_seen_[client_id] = Clock::now();
  }
  log_event("info", "result.published",
            {{"client_id", client_id},
             {"request_id", request_id},
             {"status", status_name(sample->sample().status)},
             {"cached", answer.cached}});
}

void Service::publish_progress(const Job& job, const app::Progress& p) {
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
    seatpan_DesignResult key{};
    copy_bounded(key.client_id, client, "client_id");
    dds_unregister_instance(result_writer_.get(), &key);
    seatpan_Progress pkey{};
    copy_bounded(pkey.client_id, client, "client_id");
    dds_unregister_instance(progress_writer_.get(), &pkey);
    log_event("info", "client.expired", {{"client_id", client}});
  }
}

void Service::shut_down() {
  log_event("info", "stopping", {{"in_flight", running_.load()}, {"queued", queue_.size()}});
  publish_status("stopping");
  // Queued jobs have not started: they are cancelled at once. Running ones get the grace period.
  for (const JobPtr& job : queue_.close_and_drain()) {
    cancel_job(*job, CancelReason::stopping);
    finish(job->client_id, job->request_id, job->seq, job->content_key,
           {seatpan_CANCELLED, "cancelled: the service stopped before the job started", {}, false}, true);
    std::lock_guard lock(mutex_);
    in_flight_.erase(job->request_id);
  }
  const auto grace_end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(config_.grace_s));
  while (running_ > 0 && Clock::now() < grace_end) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  {
    std::lock_guard lock(mutex_);
    for (auto& [id, job] : in_flight_) cancel_job(*job, CancelReason::stopping);
  }
  for (auto& w : workers_) w.join();
  workers_.clear();
  // Results must reach the clients before the writer (and its history) goes away.
  if (dds_wait_for_acks(result_writer_.get(), DDS_SECS(3)) < 0) log_event("warn", "result.acks_timeout");
  seatpan_ServiceStatus key{};
  copy_bounded(key.service_id, config_.service_id, "service_id");
  publish_status("stopped");
  dds_writedispose(status_writer_.get(), &key);
  dds_wait_for_acks(status_writer_.get(), DDS_SECS(1));
  log_event("info", "stopped", {{"served", served_.load()}, {"computed", computed_.load()}});
}

}  // namespace seatpan::dds
