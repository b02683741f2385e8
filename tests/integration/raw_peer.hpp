#pragma once
// A bare DDS peer for the hostile-peer tests: its own participant with the seatpan topics and writers with
// the same QoS as the service's and the client's, writing whatever samples a test hands it (forged
// results and statuses, requests under many client ids).
#include <chrono>
#include <thread>

#include "seatpan/dds/domain.hpp"
#include "seatpan/dds/entity.hpp"
#include "seatpan/dds/qos_profiles.hpp"

namespace seatpan::itest {

struct RawPeer {
  explicit RawPeer(dds_domainid_t domain) : dom(domain) {}

  // A writer on `topic` with the QoS `set_qos` gives (one of dds::set_*_qos).
  dds::Entity writer(const dds::Entity& topic, void (*set_qos)(dds_qos_t*)) const {
    dds::Qos q;
    set_qos(q.get());
    return dds::Entity(dds_create_writer(dom.participant.get(), topic.get(), q.get(), nullptr),
                       "dds_create_writer(raw peer)");
  }
  // A reader without content filter or resource limits (sees every client's results).
  dds::Entity reader(const dds::Entity& topic, void (*set_qos)(dds_qos_t*)) const {
    dds::Qos q;
    set_qos(q.get());
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_ALL, 0);
    return dds::Entity(dds_create_reader(dom.participant.get(), topic.get(), q.get(), nullptr),
                       "dds_create_reader(raw peer)");
  }
  // Waits until `writer` matches at least `count` readers.
  static bool wait_matched(const dds::Entity& writer, std::uint32_t count, std::chrono::seconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      dds_publication_matched_status_t st{};
      dds_get_publication_matched_status(writer.get(), &st);
      if (st.current_count >= count) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  dds::Domain dom;
};

}  // namespace seatpan::itest
