// A peer the service does not answer can see why in the service's log: a reader or writer with
// incompatible QoS, or an endpoint on a seatpan topic with another type, is logged with the peer's
// participant GUID (dds::PeerWatch). The peers here are bare Cyclone participants on loopback.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "raw_peer.hpp"
#include "seatpan/dds/client.hpp"
#include "seatpan/dds/peer_watch.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {
using namespace std::chrono_literals;

std::string participant_guid(const RawPeer& p) {
  dds_guid_t g{};
  dds::check(dds_get_guid(p.dom.participant.get(), &g), "dds_get_guid");
  return dds::guid_text(g);
}

// The one log line with all of `needles`, parsed.
nlohmann::json only_line(const std::vector<std::string>& lines) {
  EXPECT_EQ(lines.size(), 1u);
  return lines.empty() ? nlohmann::json::object() : nlohmann::json::parse(lines.front());
}

}  // namespace

TEST_F(ServiceTest, BestEffortRequestWriterIsLoggedAsIncompatible) {
  start_service();
  RawPeer peer(domain());
  const std::string guid = participant_guid(peer);
  // The service's request reader is reliable: a best-effort writer offers less than it requests.
  const dds::Entity w = peer.writer(peer.dom.request_topic, [](dds_qos_t* q) {
    dds::set_request_qos(q);
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  });
  const std::vector<std::string> needles = {R"("event":"dds.incompatible_qos")", R"("kind":"requested")",
                                            R"("policy":"RELIABILITY")", guid};
  ASSERT_TRUE(wait_for_log(needles, 1, 20s)) << "no incompatible-QoS line naming the peer " << guid;
  const auto line = only_line(log_lines(needles));
  EXPECT_EQ(line["level"], "warn");
  EXPECT_EQ(line["topic"], dds::kRequestTopic);
  EXPECT_EQ(line["local_qos"]["reliability"], "reliable");
  ASSERT_EQ(line["unmatched_peers"].size(), 1u) << line.dump();
  EXPECT_EQ(line["unmatched_peers"][0]["peer_participant"], guid);
  EXPECT_EQ(line["unmatched_peers"][0]["peer_qos"]["reliability"], "best_effort");
  EXPECT_TRUE(log_lines({R"("event":"dds.matched")", guid}).empty()) << "an incompatible writer matched";
}

TEST_F(ServiceTest, PersistentResultReaderIsLoggedAsIncompatible) {
  start_service();
  RawPeer peer(domain());
  const std::string guid = participant_guid(peer);
  // The service's result writer is transient-local: a reader asking for persistent asks for more.
  const dds::Entity r = peer.reader(peer.dom.result_topic, [](dds_qos_t* q) {
    dds::set_result_qos(q);
    dds_qset_durability(q, DDS_DURABILITY_PERSISTENT);
  });
  const std::vector<std::string> needles = {R"("event":"dds.incompatible_qos")", R"("kind":"offered")",
                                            R"("policy":"DURABILITY")", guid};
  ASSERT_TRUE(wait_for_log(needles, 1, 20s)) << "no incompatible-QoS line naming the peer " << guid;
  const auto line = only_line(log_lines(needles));
  EXPECT_EQ(line["topic"], dds::kResultTopic);
  EXPECT_EQ(line["local_qos"]["durability"], "transient_local");
  ASSERT_EQ(line["unmatched_peers"].size(), 1u) << line.dump();
  EXPECT_EQ(line["unmatched_peers"][0]["peer_qos"]["durability"], "persistent");
}

TEST_F(ServiceTest, EndpointWithAnotherTypeIsLoggedAsUnmatched) {
  start_service();
  RawPeer peer(domain());
  const std::string guid = participant_guid(peer);
  // Cyclone raises no status for a type it will not match: the service reports the endpoint once it
  // has stayed unmatched for PeerWatch::kUnmatchedGrace.
  const dds::Entity topic(dds_create_topic(peer.dom.participant.get(), &seatpan_Progress_desc,
                                           dds::kRequestTopic, nullptr, nullptr),
                          "dds_create_topic(wrong type)");
  const dds::Entity w = peer.writer(topic, dds::set_request_qos);
  const std::vector<std::string> needles = {R"("event":"dds.peer_unmatched")", guid};
  ASSERT_TRUE(wait_for_log(needles, 1, 30s)) << "no unmatched-peer line naming " << guid;
  const auto line = only_line(log_lines(needles));
  EXPECT_EQ(line["topic"], dds::kRequestTopic);
  EXPECT_EQ(line["peer_role"], "writer");
  EXPECT_EQ(line["peer_type"], "seatpan::Progress");
  EXPECT_NE(line["reason"].get<std::string>().find("type name"), std::string::npos) << line.dump();
}

TEST_F(ServiceTest, MatchedClientIsLoggedWithItsParticipant) {
  start_service();
  dds::Client client(domain(), "peer-watch-client");
  ASSERT_TRUE(client.wait_for_service(20s));
  ASSERT_TRUE(wait_for_log({R"("event":"dds.matched")", dds::kRequestTopic}, 1, 20s));
  ASSERT_TRUE(wait_for_log({R"("event":"dds.matched")", dds::kResultTopic}, 1, 20s));
  const auto line = only_line(log_lines({R"("event":"dds.matched")", dds::kRequestTopic}));
  // The request writer's participant is the one of its result reader (one Client, one participant).
  const auto other = only_line(log_lines({R"("event":"dds.matched")", dds::kResultTopic}));
  EXPECT_EQ(line["peer_participant"], other["peer_participant"]);
  EXPECT_NE(line["peer_endpoint"], other["peer_endpoint"]);
  EXPECT_TRUE(log_lines({R"("event":"dds.incompatible_qos")"}).empty());
  EXPECT_TRUE(log_lines({R"("event":"dds.peer_unmatched")"}).empty());
}

}  // namespace seatpan::itest
