// seatpan-fastdds-client: publishes one DesignRequest (lumped7, 0..40 deg, equal weights) with eProsima
// Fast DDS and waits for its DesignResult from a seatpan-service on loopback, printing what it sees at
// each step. Written from idl/seatpan.idl and docs/service.md only: fastddsgen's types, the QoS of the
// wire contract, and the XCDR2 data representation on the request writer and the result reader.
//
// Fast DDS 2.9 (Debian bookworm) accepts the representation QoS but neither announces it in discovery nor
// encodes XCDR2 (Fast CDR 1), so the service refuses both endpoints; its log says so (dds.incompatible_qos,
// policy DATA_REPRESENTATION). docs/service.md, "Clients of other DDS vendors", has the versions that can.
//
// Exit status: 0 an OK result, 2 the service's endpoints never matched, 3 no result in time, 4 a result
// that is not OK, 1 a usage or set-up error.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <unistd.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <thread>

#include "seatpanPubSubTypes.h"

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;
using Clock = std::chrono::steady_clock;

namespace {

const char* status_name(seatpan::Status s) {
  static const char* names[] = {"OK", "INVALID_REQUEST", "SOLVER_FAILURE", "CANCELLED", "BUSY", "TIMEOUT"};
  return static_cast<unsigned>(s) < 6 ? names[s] : "?";
}

int usage() {
  std::fprintf(stderr,
               "usage: seatpan-fastdds-client [--domain N] [--timeout S] "
               "[--match-timeout S]\n");
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  int domain = 0;
  double timeout_s = 60, match_timeout_s = 20;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage();
    if (a == "--domain")
      domain = std::stoi(argv[++i]);
    else if (a == "--timeout")
      timeout_s = std::stod(argv[++i]);
    else if (a == "--match-timeout")
      match_timeout_s = std::stod(argv[++i]);
    else
      return usage();
  }

  // Loopback only, like tests/dds/loopback.xml: UDP on 127.0.0.1, no shared memory, and unicast
  // discovery to the well-known metatraffic ports of participant indexes 0..40 (7400 + 250 d + 10 + 2 i).
  DomainParticipantQos pqos;
  pqos.name("seatpan-fastdds-client");
  pqos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  pqos.transport().user_transports.push_back(udp);
  for (int idx = 0; idx <= 40; ++idx) {
    Locator_t loc;
    IPLocator::setIPv4(loc, 127, 0, 0, 1);
    loc.port = static_cast<uint32_t>(7400 + 250 * domain + 10 + 2 * idx);
    pqos.wire_protocol().builtin.initialPeersList.push_back(loc);
  }
  DomainParticipant* pp = DomainParticipantFactory::get_instance()->create_participant(domain, pqos);
  if (!pp) {
    std::fprintf(stderr, "create_participant failed\n");
    return 1;
  }
  TypeSupport request_type(new seatpan::DesignRequestPubSubType);
  TypeSupport result_type(new seatpan::DesignResultPubSubType);
  request_type.register_type(pp);
  result_type.register_type(pp);
  Topic* request_topic =
      pp->create_topic("seatpan_DesignRequest", request_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* result_topic =
      pp->create_topic("seatpan_DesignResult", result_type.get_type_name(), TOPIC_QOS_DEFAULT);

  // docs/service.md, QoS per topic: requests and results reliable and transient-local.
  DataWriterQos wqos = DATAWRITER_QOS_DEFAULT;
  wqos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  wqos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  wqos.history().kind = KEEP_LAST_HISTORY_QOS;
  wqos.history().depth = 64;
  DataReaderQos rqos = DATAREADER_QOS_DEFAULT;
  rqos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  rqos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  rqos.history().kind = KEEP_LAST_HISTORY_QOS;
  rqos.history().depth = 64;
  // seatpan's types are @appendable, which Cyclone DDS 0.10 sends and accepts in XCDR2 only.
  wqos.representation().m_value.push_back(XCDR2_DATA_REPRESENTATION);
  rqos.type_consistency().representation.m_value.push_back(XCDR2_DATA_REPRESENTATION);
  Publisher* pub = pp->create_publisher(PUBLISHER_QOS_DEFAULT);
  Subscriber* sub = pp->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  DataWriter* writer = pub->create_datawriter(request_topic, wqos);
  DataReader* reader = sub->create_datareader(result_topic, rqos);
  if (!writer || !reader) {
    std::fprintf(stderr, "create_datawriter/create_datareader failed\n");
    return 1;
  }
  std::printf(
      "fastdds: participant %s (Fast DDS %s), domain %d\n",
      [&] {
        std::ostringstream s;
        s << pp->guid();
        return s.str();
      }()
          .c_str(),
      FASTDDS_VERSION_TEXT, domain);

  // Fast DDS's view of the match (the service logs its own: dds.matched / dds.incompatible_qos).
  const auto match_end = Clock::now() + std::chrono::duration<double>(match_timeout_s);
  PublicationMatchedStatus pm{};
  SubscriptionMatchedStatus sm{};
  for (;;) {
    writer->get_publication_matched_status(pm);
    reader->get_subscription_matched_status(sm);
    if ((pm.current_count > 0 && sm.current_count > 0) || Clock::now() > match_end) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("fastdds: request writer matched %d reader(s), result reader matched %d writer(s)\n",
              pm.current_count, sm.current_count);
  if (pm.current_count == 0 || sm.current_count == 0) return 2;
  std::this_thread::sleep_for(std::chrono::seconds(1));  // let the service's side of the match settle

  seatpan::DesignRequest r;
  const std::string client_id = "fastdds:" + std::to_string(getpid());
  const std::string request_id = "fastdds-" + std::to_string(getpid()) + "-1";
  r.client_id(client_id);
  r.request_id(request_id);
  r.seq(1);
  r.schema_version(1);
  r.angle_min_deg(0);
  r.angle_max_deg(40);
  r.weight_stht(1);
  r.weight_pressure(1);
  r.rms_g(0.1);
  r.fmin_hz(0.5);
  r.fmax_hz(20);
  r.points(200);
  r.occupant("m50");
  r.mesh("coarse");
  r.model("lumped7");
  r.algorithm("default");
  r.xtol_deg(0.1);
  r.maxeval(25);
  r.seat_contact("rigid");
  r.calibration("none");
  if (!writer->write(&r)) {
    std::fprintf(stderr, "write failed\n");
    return 1;
  }
  std::printf("fastdds: published request %s for client %s\n", request_id.c_str(), client_id.c_str());

  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  std::size_t others = 0;
  while (Clock::now() < end) {
    if (!reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 200000000))) continue;
    seatpan::DesignResult res;
    SampleInfo info;
    while (reader->take_next_sample(&res, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (res.client_id().to_string() != client_id || res.request_id().to_string() != request_id) {
        ++others;  // other clients' results (the service keeps them for late joiners)
        continue;
      }
      std::printf(
          "fastdds: result %s: status %s, optimal angle %.6f deg, objective %.9f, %zu evaluations, "
          "%zu STHT points, service %s %s, message '%s' (%zu other clients' results skipped)\n",
          res.request_id().c_str(), status_name(res.status()), res.optimal_angle_deg(), res.objective(),
          res.evaluations().size(), res.stht().size(), res.service_id().c_str(),
          res.service_version().c_str(), res.message().c_str(), others);
      return res.status() == seatpan::OK ? 0 : 4;
    }
  }
  std::printf("fastdds: no result within %.0f s (%zu other clients' results seen)\n", timeout_s, others);
  return 3;
}
