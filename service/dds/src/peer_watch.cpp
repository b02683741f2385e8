#include "seatpan/dds/peer_watch.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cstring>

#include "seatpan/dds/log.hpp"

namespace seatpan::dds {

namespace {

template <typename G>
std::array<unsigned char, 16> bytes(const G& g) {
  std::array<unsigned char, 16> out{};
  static_assert(sizeof g.v == out.size());
  std::memcpy(out.data(), g.v, out.size());
  return out;
}

std::string text(const std::array<unsigned char, 16>& g) {
  std::string s;
  for (std::size_t i = 0; i < g.size(); ++i)
    s += fmt::format("{}{:02x}", i > 0 && i % 4 == 0 ? ":" : "", g[i]);
  return s;
}

const char* policy_name(std::uint32_t id) {
  static constexpr std::array<const char*, 26> names = {"INVALID",
                                                        "USER_DATA",
                                                        "DURABILITY",
                                                        "PRESENTATION",
                                                        "DEADLINE",
                                                        "LATENCY_BUDGET",
                                                        "OWNERSHIP",
                                                        "OWNERSHIP_STRENGTH",
                                                        "LIVELINESS",
                                                        "TIME_BASED_FILTER",
                                                        "PARTITION",
                                                        "RELIABILITY",
                                                        "DESTINATION_ORDER",
                                                        "HISTORY",
                                                        "RESOURCE_LIMITS",
                                                        "ENTITY_FACTORY",
                                                        "WRITER_DATA_LIFECYCLE",
                                                        "READER_DATA_LIFECYCLE",
                                                        "TOPIC_DATA",
                                                        "GROUP_DATA",
                                                        "TRANSPORT_PRIORITY",
                                                        "LIFESPAN",
                                                        "DURABILITY_SERVICE",
                                                        "PROPERTY",
                                                        "TYPE_CONSISTENCY_ENFORCEMENT",
                                                        "DATA_REPRESENTATION"};
  return id < names.size() ? names[id] : "UNKNOWN";
}

const char* rejected_reason(dds_sample_rejected_status_kind k) {
  switch (k) {
    case DDS_REJECTED_BY_INSTANCES_LIMIT:
      return "instances limit";
    case DDS_REJECTED_BY_SAMPLES_LIMIT:
      return "samples limit";
    case DDS_REJECTED_BY_SAMPLES_PER_INSTANCE_LIMIT:
      return "samples per instance limit";
    default:
      return "not rejected";
  }
}

// The data representations an endpoint offers or accepts; a peer that announces none means XCDR1
// (DDS-XTypes 1.3, 7.6.3.1.1), which is what DDSI peers that predate XTypes send.
std::vector<std::string> representations(const dds_qos_t* qos) {
  std::uint32_t n = 0;
  dds_data_representation_id_t* values = nullptr;
  std::vector<std::string> out;
  if (!dds_qget_data_representation(qos, &n, &values) || n == 0) {
    out.emplace_back("XCDR1 (not announced)");
  } else {
    for (std::uint32_t i = 0; i < n; ++i) {
      switch (values[i]) {
        case DDS_DATA_REPRESENTATION_XCDR1:
          out.emplace_back("XCDR1");
          break;
        case DDS_DATA_REPRESENTATION_XCDR2:
          out.emplace_back("XCDR2");
          break;
        case 1:
          out.emplace_back("XML");
          break;
        default:
          out.push_back(fmt::format("{}", values[i]));
      }
    }
  }
  dds_free(values);
  return out;
}

bool offers_xcdr2(const nlohmann::json& qos) {
  for (const auto& r : qos.value("data_representation", nlohmann::json::array()))
    if (r == "XCDR2") return true;
  return false;
}

template <typename T>
std::vector<dds_instance_handle_t> matched_handles(dds_entity_t e, T get) {
  std::vector<dds_instance_handle_t> h(16);
  for (;;) {
    const dds_return_t n = get(e, h.data(), h.size());
    if (n < 0) return {};
    if (static_cast<std::size_t>(n) <= h.size()) {
      h.resize(static_cast<std::size_t>(n));
      return h;
    }
    h.resize(static_cast<std::size_t>(n) + 16);
  }
}

}  // namespace

std::string guid_text(const dds_guid_t& g) { return text(bytes(g)); }

nlohmann::json matching_qos(const dds_qos_t* qos) {
  nlohmann::json j = nlohmann::json::object();
  if (!qos) return j;
  dds_reliability_kind_t rel{};
  dds_duration_t blocking = 0;
  if (dds_qget_reliability(qos, &rel, &blocking))
    j["reliability"] = rel == DDS_RELIABILITY_RELIABLE ? "reliable" : "best_effort";
  dds_durability_kind_t dur{};
  if (dds_qget_durability(qos, &dur)) {
    static constexpr std::array<const char*, 4> names = {"volatile", "transient_local", "transient",
                                                         "persistent"};
    j["durability"] = names.at(static_cast<std::size_t>(dur));
  }
  j["data_representation"] = representations(qos);
  dds_liveliness_kind_t live{};
  dds_duration_t lease = 0;
  if (dds_qget_liveliness(qos, &live, &lease)) {
    j["liveliness"] = live == DDS_LIVELINESS_AUTOMATIC               ? "automatic"
                      : live == DDS_LIVELINESS_MANUAL_BY_PARTICIPANT ? "manual_by_participant"
                                                                     : "manual_by_topic";
    if (lease != DDS_INFINITY) j["lease_s"] = static_cast<double>(lease) * 1e-9;
  }
  dds_ownership_kind_t own{};
  if (dds_qget_ownership(qos, &own)) j["ownership"] = own == DDS_OWNERSHIP_SHARED ? "shared" : "exclusive";
  std::uint32_t np = 0;
  char** ps = nullptr;
  if (dds_qget_partition(qos, &np, &ps) && np > 0) {
    auto& parts = j["partition"] = nlohmann::json::array();
    for (std::uint32_t i = 0; i < np; ++i) {
      parts.push_back(ps[i]);
      dds_free(ps[i]);
    }
  }
  dds_free(ps);
  return j;
}

PeerWatch::PeerWatch(dds_entity_t participant, std::string side, bool routine)
    : side_(std::move(side)),
      routine_(routine),
      participants_(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
                    "dds_create_reader(DCPSParticipant)"),
      publications_(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                    "dds_create_reader(DCPSPublication)"),
      subscriptions_(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
                     "dds_create_reader(DCPSSubscription)") {
  dds_guid_t g{};
  check(dds_get_guid(participant, &g), "dds_get_guid");
  self_ = bytes(g);
}

void PeerWatch::watch_reader(dds_entity_t reader, std::string topic) {
  Watched w;
  w.entity = reader;
  w.topic = std::move(topic);
  w.reader = true;
  watched_.push_back(std::move(w));
}

void PeerWatch::watch_writer(dds_entity_t writer, std::string topic) {
  Watched w;
  w.entity = writer;
  w.topic = std::move(topic);
  watched_.push_back(std::move(w));
}

nlohmann::json PeerWatch::identity(const Guid& endpoint, const Guid& participant) const {
  nlohmann::json j = {{"peer_participant", text(participant)}, {"peer_endpoint", text(endpoint)}};
  if (auto it = names_.find(participant); it != names_.end()) j["peer_name"] = it->second;
  return j;
}

bool PeerWatch::matched_to(const Watched& w, const Guid& remote) const {
  return w.matched_guids.contains(remote);
}

void PeerWatch::take_discovery() {
  constexpr int kBatch = 16;
  std::array<void*, kBatch> samples{};
  std::array<dds_sample_info_t, kBatch> infos{};
  for (;;) {
    samples.fill(nullptr);
    const dds_return_t n = dds_take(participants_.get(), samples.data(), infos.data(), kBatch, kBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto& p = *static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      const Guid key = bytes(p.key);
      char* name = nullptr;
      if (infos[i].instance_state != DDS_IST_ALIVE) {
        names_.erase(key);
      } else if (infos[i].valid_data && dds_qget_entity_name(p.qos, &name) && name) {
        if (names_.size() < 4096) names_[key] = name;
      }
      dds_free(name);
    }
    dds_return_loan(participants_.get(), samples.data(), n);
    if (n < kBatch) break;
  }
  for (const dds_entity_t reader : {publications_.get(), subscriptions_.get()}) {
    for (;;) {
      samples.fill(nullptr);
      const dds_return_t n = dds_take(reader, samples.data(), infos.data(), kBatch, kBatch);
      if (n <= 0) break;
      for (dds_return_t i = 0; i < n; ++i) {
        const auto& e = *static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
        const Guid key = bytes(e.key);
        if (infos[i].instance_state != DDS_IST_ALIVE) {
          remote_.erase(key);
          continue;
        }
        if (!infos[i].valid_data || bytes(e.participant_key) == self_ || !e.topic_name) continue;
        const bool watched = std::any_of(watched_.begin(), watched_.end(),
                                         [&](const Watched& w) { return w.topic == e.topic_name; });
        if (!watched) continue;
        auto [it, fresh] = remote_.try_emplace(key);
        Remote& r = it->second;
        if (fresh) r.seen = Clock::now();
        r.participant = bytes(e.participant_key);
        r.topic = e.topic_name;
        r.type = e.type_name ? e.type_name : "";
        r.qos = matching_qos(e.qos);
        r.writer = reader == publications_.get();
      }
      dds_return_loan(reader, samples.data(), n);
      if (n < kBatch) break;
    }
  }
}

void PeerWatch::update_matches(Watched& w) {
  const auto handles = w.reader ? matched_handles(w.entity, dds_get_matched_publications)
                                : matched_handles(w.entity, dds_get_matched_subscriptions);
  const std::set<dds_instance_handle_t> now(handles.begin(), handles.end());
  for (auto it = w.matched.begin(); it != w.matched.end();) {
    if (now.contains(it->first)) {
      ++it;
      continue;
    }
    nlohmann::json f = {{"side", side_}, {"topic", w.topic}};
    f.update(identity(it->second.guid, it->second.participant));
    if (routine_) log_event("info", "dds.unmatched", f);
    w.matched_guids.erase(it->second.guid);
    it = w.matched.erase(it);
  }
  for (const auto h : now) {
    if (w.matched.contains(h)) continue;
    dds_builtintopic_endpoint_t* ep = w.reader ? dds_get_matched_publication_data(w.entity, h)
                                               : dds_get_matched_subscription_data(w.entity, h);
    if (!ep) continue;  // gone again already
    const Peer p{bytes(ep->key), bytes(ep->participant_key)};
    dds_builtintopic_free_endpoint(ep);
    w.matched.emplace(h, p);
    w.matched_guids.insert(p.guid);
    nlohmann::json f = {{"side", side_}, {"topic", w.topic}};
    f.update(identity(p.guid, p.participant));
    if (routine_) log_event("info", "dds.matched", f);
  }
}

void PeerWatch::report_unmatched(Watched& w) {
  const auto now = Clock::now();
  for (auto& [guid, r] : remote_) {
    if (r.topic != w.topic || r.writer != w.reader || now - r.seen < kUnmatchedGrace) continue;
    if (r.reported.contains(w.entity) || matched_to(w, guid)) continue;
    r.reported.insert(w.entity);
    // The likeliest cause first: Cyclone raises an incompatible-QoS status for a QoS conflict (logged as
    // dds.incompatible_qos), but none for a type name, partition or type it refused.
    std::string why;
    if (r.type != w.type)
      why = fmt::format("type name '{}' is not '{}'", r.type, w.type);
    else if (r.qos.value("partition", nlohmann::json::array()) !=
             w.qos.value("partition", nlohmann::json::array()))
      why = "partitions differ (seatpan uses the default partition)";
    else if (!offers_xcdr2(r.qos))
      why = "no common data representation: seatpan's types are XCDR2 only";
    else
      why = "QoS and type name agree: the type itself (its TypeInformation or layout) was refused";
    nlohmann::json f = {
        {"side", side_},       {"topic", w.topic},  {"peer_role", r.writer ? "writer" : "reader"},
        {"peer_type", r.type}, {"peer_qos", r.qos}, {"local_qos", w.qos},
        {"reason", why}};
    f.update(identity(guid, r.participant));
    log_event("warn", "dds.peer_unmatched", f);
  }
}

void PeerWatch::poll_endpoint(Watched& w) {
  if (w.type.empty()) {  // first poll: the local endpoint's own type and QoS, for comparisons
    std::array<char, 256> type{};
    if (dds_get_type_name(dds_get_topic(w.entity), type.data(), type.size()) >= 0) w.type = type.data();
    Qos q;
    if (dds_get_qos(w.entity, q.get()) == DDS_RETCODE_OK) w.qos = matching_qos(q.get());
  }
  std::uint32_t total = 0;
  std::int32_t current = 0;
  if (w.reader) {
    dds_subscription_matched_status_t m{};
    dds_get_subscription_matched_status(w.entity, &m);
    total = m.total_count;
    current = static_cast<std::int32_t>(m.current_count);
  } else {
    dds_publication_matched_status_t m{};
    dds_get_publication_matched_status(w.entity, &m);
    total = m.total_count;
    current = static_cast<std::int32_t>(m.current_count);
  }
  if (total != w.match_total || current != w.match_current) {
    update_matches(w);
    w.match_total = total;
    w.match_current = current;
  }

  std::uint32_t policy = 0, incompatible = 0;
  if (w.reader) {
    dds_requested_incompatible_qos_status_t s{};
    dds_get_requested_incompatible_qos_status(w.entity, &s);
    incompatible = s.total_count;
    policy = s.last_policy_id;
  } else {
    dds_offered_incompatible_qos_status_t s{};
    dds_get_offered_incompatible_qos_status(w.entity, &s);
    incompatible = s.total_count;
    policy = s.last_policy_id;
  }
  if (incompatible != w.incompatible) {
    take_discovery();  // the peer's announcement may have arrived together with the conflict
    nlohmann::json peers = nlohmann::json::array();
    for (const auto& [guid, r] : remote_) {
      if (r.topic != w.topic || r.writer != w.reader || matched_to(w, guid)) continue;
      nlohmann::json p = identity(guid, r.participant);
      p["peer_type"] = r.type;
      p["peer_qos"] = r.qos;
      peers.push_back(std::move(p));
    }
    log_event("warn", "dds.incompatible_qos",
              {{"side", side_},
               {"topic", w.topic},
               {"kind", w.reader ? "requested" : "offered"},
               {"policy", policy_name(policy)},
               {"count", incompatible - w.incompatible},
               {"local_qos", w.qos},
               {"unmatched_peers", peers}});
    w.incompatible = incompatible;
  }

  if (w.reader) {
    dds_sample_lost_status_t lost{};
    dds_get_sample_lost_status(w.entity, &lost);
    if (lost.total_count != w.lost) {
      log_event("warn", "dds.sample_lost",
                {{"side", side_}, {"topic", w.topic}, {"count", lost.total_count - w.lost}});
      w.lost = lost.total_count;
    }
    dds_sample_rejected_status_t rej{};
    dds_get_sample_rejected_status(w.entity, &rej);
    if (rej.total_count != w.rejected) {
      log_event("warn", "dds.sample_rejected",
                {{"side", side_},
                 {"topic", w.topic},
                 {"count", rej.total_count - w.rejected},
                 {"reason", rejected_reason(rej.last_reason)}});
      w.rejected = rej.total_count;
    }
    dds_liveliness_changed_status_t live{};
    dds_get_liveliness_changed_status(w.entity, &live);
    // A writer becoming alive is the normal start of a match, and one deleted leaves as unmatched; only a
    // writer whose lease expired (not_alive) tells a peer something it cannot see otherwise.
    if (routine_ && live.not_alive_count > w.not_alive) {
      nlohmann::json f = {{"side", side_},
                          {"topic", w.topic},
                          {"alive", live.alive_count},
                          {"not_alive", live.not_alive_count}};
      if (auto it = w.matched.find(live.last_publication_handle); it != w.matched.end())
        f.update(identity(it->second.guid, it->second.participant));
      log_event("warn", "dds.liveliness_changed", f);
    }
    w.alive = live.alive_count;
    w.not_alive = live.not_alive_count;
  } else {
    dds_liveliness_lost_status_t live{};
    dds_get_liveliness_lost_status(w.entity, &live);
    if (live.total_count != w.liveliness_lost) {
      log_event("warn", "dds.liveliness_lost",
                {{"side", side_}, {"topic", w.topic}, {"count", live.total_count - w.liveliness_lost}});
      w.liveliness_lost = live.total_count;
    }
  }
}

void PeerWatch::poll() {
  take_discovery();
  for (auto& w : watched_) poll_endpoint(w);
  // Once a second: it walks every known remote endpoint.
  if (Clock::now() - last_unmatched_check_ >= std::chrono::seconds(1)) {
    for (auto& w : watched_) report_unmatched(w);
    last_unmatched_check_ = Clock::now();
  }
}

}  // namespace seatpan::dds
