#pragma once
// What a peer that is not answered needs to see in the log: every requested/offered incompatible QoS,
// lost or rejected sample, liveliness change and match of the watched endpoints, and every remote
// endpoint on their topics that stays unmatched (a type Cyclone refused raises no status at all), each
// with the peer's identity (participant and endpoint GUID, participant name, type name, QoS).
//
// Polled, not listened: poll() runs on the thread that owns the endpoints (the service's I/O thread,
// the client's waiting loop), never inside a Cyclone listener thread. It compares each status's total
// counts with the last ones seen, so another reader of the same status (which resets its *_change
// fields) cannot hide an event.
#include <array>
#include <chrono>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seatpan/dds/entity.hpp"

namespace seatpan::dds {

// A GUID as Cyclone's traces print it, "xxxxxxxx:xxxxxxxx:xxxxxxxx:xxxxxxxx".
std::string guid_text(const dds_guid_t& g);
// The QoS a peer's match depends on: reliability, durability, data representation, liveliness, ownership.
nlohmann::json matching_qos(const dds_qos_t* qos);

class PeerWatch {
 public:
  // `side` names this process in the log lines ("service", "client"). `routine`: also log every match,
  // unmatch and lost liveliness (the service does; a client logs only what is wrong, on its user's terminal).
  PeerWatch(dds_entity_t participant, std::string side, bool routine);

  void watch_reader(dds_entity_t reader, std::string topic);
  void watch_writer(dds_entity_t writer, std::string topic);

  // Logs what happened since the last call. Cheap when nothing did: a few status reads and two empty
  // takes on the built-in topics.
  void poll();

  // A remote endpoint that has been discovered this long and is still unmatched is reported once.
  static constexpr std::chrono::seconds kUnmatchedGrace{5};

 private:
  using Guid = std::array<unsigned char, 16>;
  using Clock = std::chrono::steady_clock;
  struct Remote {  // an endpoint of another participant on a watched topic
    Guid participant{};
    std::string topic, type;
    nlohmann::json qos;
    Clock::time_point seen;
    bool writer = false;
    std::set<dds_entity_t> reported;  // local endpoints it was reported unmatched for
  };
  struct Peer {  // a matched remote endpoint
    Guid guid{}, participant{};
  };
  struct Watched {
    dds_entity_t entity = 0;
    std::string topic, type;
    bool reader = false;
    nlohmann::json qos;
    std::map<dds_instance_handle_t, Peer> matched;
    std::set<Guid> matched_guids;  // the endpoint GUIDs of `matched`
    // Last totals seen.
    std::uint32_t incompatible = 0, lost = 0, rejected = 0, liveliness_lost = 0, match_total = 0;
    std::int32_t match_current = 0;
    std::uint32_t alive = 0, not_alive = 0;
  };

  void poll_endpoint(Watched& w);
  void update_matches(Watched& w);
  void take_discovery();
  void report_unmatched(Watched& w);
  nlohmann::json identity(const Guid& endpoint, const Guid& participant) const;
  bool matched_to(const Watched& w, const Guid& remote) const;

  std::string side_;
  bool routine_;
  Guid self_{};
  Entity participants_, publications_, subscriptions_;  // built-in topic readers
  std::vector<Watched> watched_;
  std::map<Guid, Remote> remote_;
  std::map<Guid, std::string> names_;  // participant GUID -> its entity name, when it announces one
  Clock::time_point last_unmatched_check_{};
};

}  // namespace seatpan::dds
