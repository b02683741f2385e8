#pragma once
// The client side of the request/reply protocol, used by seatpan-request, the integration tests and
// the benchmark. Results are keyed on the client id; the client keeps the ones for its own id (possibly
// received before it asked for them) and drops other clients' results.
//
// Who may answer: a DesignResult or Progress is accepted only from a participant that publishes the
// ServiceStatus of the service id the result names, and a service id belongs to the first participant
// that claimed it while that claim's status writer is matched (docs/service.md, "Who may answer").
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "seatpan.h"
#include "seatpan/app/job.hpp"
#include "seatpan/dds/answer.hpp"
#include "seatpan/dds/domain.hpp"
#include "seatpan/dds/peer_watch.hpp"

namespace seatpan::dds {

struct Received {
  Answer answer;
  std::string request_id, service_id, service_version;
  unsigned long long seq = 0;
};

struct ProgressUpdate {
  std::string request_id, phase;
  unsigned evaluations = 0, max_evaluations = 0;
  double best_angle_deg = 0.0, best_objective = 0.0;
};

struct StatusUpdate {
  std::string service_id, version, state;
  unsigned workers = 0, queue_capacity = 0, queue_length = 0, in_flight = 0;
  unsigned long long served = 0, computed = 0, rejected = 0;
  double uptime_s = 0.0;
  bool alive = true;  // false once the service disposed its status or lost liveliness
  // Appended fields (empty / 0 from a service that predates them).
  std::string store;          // ok | degraded
  std::string store_problem;  // why degraded
  unsigned clients = 0, max_clients = 0;
};

// A default client id, stable for the process and bounded: "<host>:<pid>".
std::string default_client_id();

class Client {
 public:
  // With `security` (resolve_security), the participant authenticates with that profile's identity.
  Client(dds_domainid_t domain, std::string client_id,
         const std::optional<Security>& security = std::nullopt);
  // Not copyable or movable: the result and progress topics' filters point at client_id_.
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  const std::string& client_id() const { return client_id_; }

  // Publishes a job; returns its request id (a random UUID unless given). Does not need a matched service:
  // the request writer is transient-local, so a service that starts later still receives it.
  std::string publish(const app::JobSpec& spec, std::string request_id = {});
  // Publishes a prepared wire sample as is (tests use it for malformed requests).
  void publish_raw(const seatpan_DesignRequest& r);

  // Waits for the result of `request_id` until `timeout`; progress samples for it go to `on_progress`.
  std::optional<Received> await(const std::string& request_id, std::chrono::duration<double> timeout,
                                const std::function<void(const ProgressUpdate&)>& on_progress = {});
  // Waits for the first result among `ids` (returned and no longer awaited) until `timeout`; progress
  // samples for any of them go to `on_progress`. Lets a caller follow the parts of a study together.
  std::optional<Received> await_any(const std::set<std::string>& ids, std::chrono::duration<double> timeout,
                                    const std::function<void(const ProgressUpdate&)>& on_progress = {});
  // Waits for the results of all `ids`; returns those that arrived in time. A duplicate result for an
  // id is counted in `duplicates` (if given).
  std::map<std::string, Received> await_all(const std::set<std::string>& ids,
                                            std::chrono::duration<double> timeout,
                                            std::size_t* duplicates = nullptr);

  // True once a service's request reader and result writer are both matched and the match has settled
  // for kMatchSettle (see client.cpp); immediately for a match seen settled before.
  bool wait_for_service(std::chrono::duration<double> timeout);
  // True while a service's request reader and result writer are both matched (no settling: for a client
  // that has published already and only needs to know whether anyone will answer).
  bool service_matched() const;
  // Blocks until every published request is acknowledged by the matched services (or timeout).
  // Only requests published *after* a service matched count: Cyclone starts a new match as if the
  // reader had acknowledged everything already written (the history is still sent on request), so a
  // caller that must not exit before delivery waits for the service first, then publishes.
  bool wait_for_acks(std::chrono::duration<double> timeout);
  // The latest status of every service seen so far (transient-local: a late client sees it at once),
  // each from the participant that holds the service id (a status from another participant under the
  // same id is dropped and counted in forged_statuses()).
  std::map<std::string, StatusUpdate> statuses();
  // Samples dropped because they did not come from the service they name (see the file comment).
  std::size_t forged_results() const { return forged_results_; }
  std::size_t forged_statuses() const { return forged_statuses_; }

 private:
  using Guid = std::array<unsigned char, 16>;  // a participant's GUID prefix + entity id
  struct Claim {
    Guid participant{};
    dds_instance_handle_t status_writer = 0;
    StatusUpdate status;
  };
  struct Held {  // a result from a participant whose status has not (yet) been seen
    Guid participant{};
    Received result;
  };
  std::optional<Guid> participant_of(dds_entity_t reader, dds_instance_handle_t writer);
  bool status_writer_matched(dds_instance_handle_t writer) const;
  bool answers_for(const Guid& participant, const std::string& service_id) const;
  void take_statuses();
  void accept(Received r);
  void take_results();
  void take_progress(const std::set<std::string>& request_ids,
                     const std::function<void(const ProgressUpdate&)>& on_progress);

  std::string client_id_;
  std::uint64_t seq_;  // from a random start, see client.cpp
  Domain domain_;
  Entity request_writer_, result_reader_, progress_reader_, status_reader_;
  Entity waitset_, result_condition_, progress_condition_;
  std::optional<PeerWatch> peers_;  // logs QoS conflicts and lost/rejected samples (JSON lines, stderr)
  std::map<std::string, Received> received_;        // own results not yet handed out
  std::map<std::string, std::size_t> seen_;         // how often a result arrived, by request id
  std::map<std::string, std::uint64_t> published_;  // seq of each request this Client published
  std::map<std::pair<dds_entity_t, dds_instance_handle_t>, Guid> writer_participant_;  // lookup cache
  std::map<std::string, Claim> services_;                                              // by service id
  std::deque<Held> held_;                                                              // bounded by kMaxHeld
  std::size_t forged_results_ = 0, forged_statuses_ = 0;
  static constexpr std::size_t kMaxHeld = 64;
  // When both endpoints were first seen matched (wait_for_service), and how long a fresh match settles.
  std::optional<std::chrono::steady_clock::time_point> matched_since_;
  static constexpr std::chrono::milliseconds kMatchSettle{1000};
};

}  // namespace seatpan::dds
