#include "seatpan/dds/client.hpp"
#include "seatpan/dds/take_all.hpp"

#include <unistd.h>

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cstring>
#include <mutex>
#include <random>
#include <vector>

#include "seatpan/dds/qos_profiles.hpp"
#include "seatpan/dds/request_spec.hpp"
#include "seatpan/dds/result_sample.hpp"

namespace seatpan::dds {

namespace {

using Clock = std::chrono::steady_clock;

dds_duration_t to_dds(std::chrono::duration<double> d) {
  return d.count() <= 0 ? 0 : static_cast<dds_duration_t>(d.count() * 1e9);
}

// 128 bits from the OS's random source, as a version-4 UUID: a request id another peer cannot predict
// (a predictable id let a peer pre-publish it or answer it).
std::string random_uuid() {
  static std::mutex mutex;
  static std::random_device rd;
  std::array<std::uint32_t, 4> w{};
  {
    std::lock_guard lock(mutex);
    for (auto& x : w) x = rd();
  }
  w[1] = (w[1] & 0xffff0fffu) | 0x00004000u;  // version 4
  w[2] = (w[2] & 0x3fffffffu) | 0x80000000u;  // variant 1
  return fmt::format("{:08x}-{:04x}-{:04x}-{:04x}-{:04x}{:08x}", w[0], w[1] >> 16, w[1] & 0xffffu, w[2] >> 16,
                     w[2] & 0xffffu, w[3]);
}

// Sequence numbers start at a random point per Client, so that two publishers under one client id tell
// their answers apart (see Client::take_results).
std::uint64_t random_seq_start() {
  std::random_device rd;
  return (static_cast<std::uint64_t>(rd()) << 20) | (rd() & 0xfffffu);
}

// Topic filters on the client's own result and progress topics: samples for other client ids never
// enter the readers (no instance, no history), so a client reads only its own results however many
// other clients' results the service's writer history holds for late joiners.
template <typename Sample>
bool own_client(const void* sample, void* arg) {
  const auto& s = *static_cast<const Sample*>(sample);
  return *static_cast<const std::string*>(arg) ==
         std::string_view(s.client_id, strnlen(s.client_id, sizeof s.client_id));
}

}  // namespace

std::string default_client_id() {
  std::array<char, 64> host{};
  if (gethostname(host.data(), host.size() - 1) != 0) std::strcpy(host.data(), "host");
  return fmt::format("{:.40}:{}", host.data(), getpid());
}

Client::Client(dds_domainid_t domain, std::string client_id, const std::optional<Security>& security)
    : client_id_(std::move(client_id)), seq_(random_seq_start()), domain_(domain, security) {
  if (client_id_.empty() || client_id_.size() > seatpan_MAX_ID)
    throw std::invalid_argument(fmt::format("--client-id must have 1..{} characters", seatpan_MAX_ID));
  const dds_entity_t pp = domain_.participant.get();
  // Set before the readers exist (Cyclone's rule for topic filters); each Client has its own topics.
  check(
      dds_set_topic_filter_and_arg(domain_.result_topic.get(), own_client<seatpan_DesignResult>, &client_id_),
      "dds_set_topic_filter_and_arg(DesignResult)");
  check(dds_set_topic_filter_and_arg(domain_.progress_topic.get(), own_client<seatpan_Progress>, &client_id_),
        "dds_set_topic_filter_and_arg(Progress)");
  {
    Qos q;  // the reply reader exists before the first request goes out
    set_result_qos(q.get());
    set_lossless_reader(q.get());
    result_reader_ = Entity(dds_create_reader(pp, domain_.result_topic.get(), q.get(), nullptr),
                            "dds_create_reader(DesignResult)");
  }
  {
    Qos q;
    set_progress_qos(q.get());
    progress_reader_ = Entity(dds_create_reader(pp, domain_.progress_topic.get(), q.get(), nullptr),
                              "dds_create_reader(Progress)");
  }
  {
    Qos q;
    set_status_qos(q.get());
    // The status instance is keyed on the service id, which any peer can write to: a deeper reader
    // history keeps the real service's sample next to a forger's until take_statuses() sorts them out.
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 8);
    status_reader_ = Entity(dds_create_reader(pp, domain_.status_topic.get(), q.get(), nullptr),
                            "dds_create_reader(ServiceStatus)");
  }
  {
    Qos q;
    set_request_qos(q.get());
    request_writer_ = Entity(dds_create_writer(pp, domain_.request_topic.get(), q.get(), nullptr),
                             "dds_create_writer(DesignRequest)");
  }
  peers_.emplace(pp, "client", false);
  peers_->watch_writer(request_writer_.get(), kRequestTopic);
  peers_->watch_reader(result_reader_.get(), kResultTopic);
  peers_->watch_reader(progress_reader_.get(), kProgressTopic);
  peers_->watch_reader(status_reader_.get(), kStatusTopic);
  waitset_ = Entity(dds_create_waitset(pp), "dds_create_waitset");
  result_condition_ =
      Entity(dds_create_readcondition(result_reader_.get(), DDS_ANY_STATE), "dds_create_readcondition");
  progress_condition_ =
      Entity(dds_create_readcondition(progress_reader_.get(), DDS_ANY_STATE), "dds_create_readcondition");
  check(dds_waitset_attach(waitset_.get(), result_condition_.get(), 0), "dds_waitset_attach(results)");
  check(dds_waitset_attach(waitset_.get(), progress_condition_.get(), 1), "dds_waitset_attach(progress)");
}

std::string Client::publish(const app::JobSpec& spec, std::string request_id) {
  const std::uint64_t seq = ++seq_;
  if (request_id.empty()) request_id = random_uuid();
  const RequestSample r(spec, client_id_, request_id, seq);  // a psd/time excitation by value
  publish_raw(r.sample());
  published_[request_id] = seq;
  return request_id;
}

void Client::publish_raw(const seatpan_DesignRequest& r) {
  check(dds_write(request_writer_.get(), &r), "dds_write(DesignRequest)");
}

std::optional<Client::Guid> Client::participant_of(dds_entity_t reader, dds_instance_handle_t writer) {
  const auto key = std::pair(reader, writer);
  if (auto it = writer_participant_.find(key); it != writer_participant_.end()) return it->second;
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, writer);
  if (!ep) return std::nullopt;  // no longer matched: its participant cannot be told any more
  Guid g{};
  static_assert(sizeof ep->participant_key.v == std::tuple_size_v<Guid>);
  std::memcpy(g.data(), ep->participant_key.v, g.size());
  dds_builtintopic_free_endpoint(ep);
  if (writer_participant_.size() >= 1024) writer_participant_.clear();  // a cache, bounded
  writer_participant_.emplace(key, g);
  return g;
}

bool Client::status_writer_matched(dds_instance_handle_t writer) const {
  std::vector<dds_instance_handle_t> handles(64);
  dds_return_t n = dds_get_matched_publications(status_reader_.get(), handles.data(), handles.size());
  if (n > static_cast<dds_return_t>(handles.size())) {  // more writers than room: ask again with enough
    handles.resize(static_cast<std::size_t>(n) + 16);
    n = dds_get_matched_publications(status_reader_.get(), handles.data(), handles.size());
  }
  if (n <= 0) return false;
  handles.resize(std::min(static_cast<std::size_t>(n), handles.size()));
  return std::find(handles.begin(), handles.end(), writer) != handles.end();
}

bool Client::answers_for(const Guid& participant, const std::string& service_id) const {
  const auto it = services_.find(service_id);
  return it != services_.end() && it->second.participant == participant;
}

void Client::take_statuses() {
  take_all<8>(status_reader_.get(), [&](void* p, const dds_sample_info_t& info) {
    const auto who = participant_of(status_reader_.get(), info.publication_handle);
    if (!who) return;
    if (!info.valid_data) {
      // A dispose or unregister counts only from the participant that holds the service id.
      for (auto& [id, claim] : services_)
        if (claim.participant == *who) claim.status.alive = false;
      return;
    }
    const auto& s = *static_cast<const seatpan_ServiceStatus*>(p);
    const std::string id(s.service_id, strnlen(s.service_id, sizeof s.service_id));
    if (auto it = services_.find(id); it != services_.end() && it->second.participant != *who &&
                                      status_writer_matched(it->second.status_writer)) {
      ++forged_statuses_;  // a second participant under a live service's id
      return;
    }
    // First claim, or the holder is gone (a service restarted under the same --service-id).
    services_[id] = {
        *who,
        info.publication_handle,
        {id, s.version, s.state, s.workers, s.queue_capacity, s.queue_length, s.in_flight, s.served,
         s.computed, s.rejected, s.uptime_s, true, s.store, s.store_problem, s.clients, s.max_clients}};
  });
}

void Client::accept(Received r) {
  // An answer to another publisher's request under this client id and request id (it carries that
  // publisher's seq) is not ours.
  if (auto p = published_.find(r.request_id); p != published_.end() && p->second != r.seq) return;
  if (seen_[r.request_id]++ == 0) received_.emplace(r.request_id, std::move(r));
}

void Client::take_results() {
  peers_->poll();
  take_statuses();
  for (auto it = held_.begin(); it != held_.end();) {
    if (answers_for(it->participant, it->result.service_id)) {
      accept(std::move(it->result));
      it = held_.erase(it);
    } else {
      ++it;
    }
  }
  take_all<16>(result_reader_.get(), [&](void* p, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    const auto& s = *static_cast<const seatpan_DesignResult*>(p);
    if (client_id_ != std::string_view(s.client_id, strnlen(s.client_id, sizeof s.client_id))) return;
    Received r{answer_from_sample(s), s.request_id, s.service_id, s.service_version, s.seq};
    const auto who = participant_of(result_reader_.get(), info.publication_handle);
    if (!who) {
      ++forged_results_;
      return;
    }
    if (answers_for(*who, r.service_id)) return accept(std::move(r));
    // Not (yet) known as that service: its status may still be on the way (a late joiner receives
    // both histories at once). Held, bounded; a forger's results are never released.
    if (held_.size() >= kMaxHeld) {
      held_.pop_front();
      ++forged_results_;
    }
    held_.push_back({*who, std::move(r)});
  });
}

void Client::take_progress(const std::set<std::string>& request_ids,
                           const std::function<void(const ProgressUpdate&)>& on_progress) {
  take_all<8>(progress_reader_.get(), [&](void* p, const dds_sample_info_t& info) {
    if (!info.valid_data || !on_progress) return;
    const auto& s = *static_cast<const seatpan_Progress*>(p);
    if (!request_ids.contains(s.request_id) || client_id_ != s.client_id) return;
    const auto who = participant_of(progress_reader_.get(), info.publication_handle);
    const bool from_service = who && std::any_of(services_.begin(), services_.end(), [&](const auto& kv) {
                                return kv.second.participant == *who;
                              });
    if (!from_service) return;
    on_progress(
        {s.request_id, s.phase, s.evaluations, s.max_evaluations, s.best_angle_deg, s.best_objective});
  });
}

std::optional<Received> Client::await(const std::string& request_id, std::chrono::duration<double> timeout,
                                      const std::function<void(const ProgressUpdate&)>& on_progress) {
  return await_any({request_id}, timeout, on_progress);
}

std::optional<Received> Client::await_any(const std::set<std::string>& ids,
                                          std::chrono::duration<double> timeout,
                                          const std::function<void(const ProgressUpdate&)>& on_progress) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
  for (;;) {
    take_results();
    take_progress(ids, on_progress);
    for (const auto& id : ids) {
      if (auto it = received_.find(id); it != received_.end()) {
        Received r = std::move(it->second);
        received_.erase(it);
        return r;
      }
    }
    const auto left = end - Clock::now();
    if (left <= Clock::duration::zero()) return std::nullopt;
    check(dds_waitset_wait(waitset_.get(), nullptr, 0, std::min(to_dds(left), DDS_MSECS(200))),
          "dds_waitset_wait");
  }
}

std::map<std::string, Received> Client::await_all(const std::set<std::string>& ids,
                                                  std::chrono::duration<double> timeout,
                                                  std::size_t* duplicates) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
  std::map<std::string, Received> out;
  for (;;) {
    take_results();
    take_progress({}, {});
    for (auto it = received_.begin(); it != received_.end();) {
      if (ids.contains(it->first)) {
        out.insert(std::move(*it));
        it = received_.erase(it);
      } else {
        ++it;
      }
    }
    const auto left = end - Clock::now();
    if (out.size() == ids.size() || left <= Clock::duration::zero()) break;
    check(dds_waitset_wait(waitset_.get(), nullptr, 0, std::min(to_dds(left), DDS_MSECS(200))),
          "dds_waitset_wait");
  }
  if (duplicates) {
    *duplicates = 0;
    for (const auto& id : ids)
      if (auto it = seen_.find(id); it != seen_.end() && it->second > 1) *duplicates += it->second - 1;
  }
  return out;
}

bool Client::service_matched() const {
  dds_publication_matched_status_t pub{};
  dds_subscription_matched_status_t sub{};
  check(dds_get_publication_matched_status(request_writer_.get(), &pub),
        "dds_get_publication_matched_status");
  check(dds_get_subscription_matched_status(result_reader_.get(), &sub),
        "dds_get_subscription_matched_status");
  return pub.current_count > 0 && sub.current_count > 0;
}

bool Client::wait_for_service(std::chrono::duration<double> timeout) {
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
  for (;;) {
    peers_->poll();
    if (service_matched()) {
      // The match is seen here first; the service's side may still be setting it up. Under CPU load the
      // first request of a burst written right after the match was lost (3 of 8 runs of
      // integration.ServiceTest.BurstBeyondTheHistoryDepthLosesNothing; none with a 1 s pause), so a
      // fresh match is given kMatchSettle before the first request goes out.
      if (!matched_since_) matched_since_ = Clock::now();
      if (Clock::now() >= *matched_since_ + kMatchSettle) return true;
    } else {
      matched_since_.reset();
    }
    if (Clock::now() >= end) return false;
    dds_sleepfor(DDS_MSECS(20));
  }
}

bool Client::wait_for_acks(std::chrono::duration<double> timeout) {
  return dds_wait_for_acks(request_writer_.get(), to_dds(timeout)) == DDS_RETCODE_OK;
}

std::map<std::string, StatusUpdate> Client::statuses() {
  take_statuses();
  std::map<std::string, StatusUpdate> out;
  for (auto& [id, claim] : services_) {
    // A killed service disposes nothing: its status writer is unmatched once its lease expires.
    if (!status_writer_matched(claim.status_writer)) claim.status.alive = false;
    out[id] = claim.status;
  }
  return out;
}

}  // namespace seatpan::dds
