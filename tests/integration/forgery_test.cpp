// A peer that is not the service cannot answer a client's request (a forged DesignResult for the client's
// id and request id is dropped) nor change what the client sees of the real service's state (a forged
// ServiceStatus under the real service's id). Without DDS Security any peer can still pose as a service
// of its own (docs/service.md, "Who may answer"); these tests cover forging *another* service's answers.
#include <gtest/gtest.h>

#include "raw_peer.hpp"
#include "seatpan/dds/client.hpp"
#include "seatpan/dds/result_sample.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {
using namespace std::chrono_literals;
}

TEST_F(ServiceTest, ForgedResultIsNotAccepted) {
  start_service({"--job-delay", "2"});
  dds::Client victim(domain(), "forge-victim");
  ASSERT_TRUE(victim.wait_for_service(20s));
  const std::string id = victim.publish(cheap_spec(0, 30));
  RawPeer evil(domain());
  const dds::Entity w = evil.writer(evil.dom.result_topic, dds::set_result_qos);
  ASSERT_TRUE(RawPeer::wait_matched(w, 1, 20s));
  dds::Answer forged;
  forged.status = seatpan_OK;
  forged.message = "ok";
  forged.result.optimal_angle_deg = 13.37;
  // Posing as the real service too: its service id, its version string.
  for (const char* who : {"evil:666", "itest-1"}) {
    const dds::ResultSample s(forged, {victim.client_id(), id, 1}, {who, "0.0.0"});
    ASSERT_EQ(dds_write(w.get(), &s.sample()), 0);
  }
  const auto got = victim.await(id, 60s);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->service_id, "itest-1");
  ASSERT_EQ(got->answer.status, seatpan_OK) << got->answer.message;
  EXPECT_NE(got->answer.result.optimal_angle_deg, 13.37) << "the forged answer was accepted";
  EXPECT_NEAR(got->answer.result.optimal_angle_deg, app::run_job(cheap_spec(0, 30)).optimal_angle_deg, 1e-9);
}

TEST_F(ServiceTest, ForgedStatusCannotFlipTheRealServicesState) {
  start_service();
  dds::Client client(domain(), "forge-status");
  ASSERT_TRUE(client.wait_for_service(20s));
  RawPeer evil(domain());
  const dds::Entity w = evil.writer(evil.dom.status_topic, dds::set_status_qos);
  ASSERT_TRUE(RawPeer::wait_matched(w, 1, 20s));
  seatpan_ServiceStatus forged{};
  std::snprintf(forged.service_id, sizeof forged.service_id, "itest-1");
  std::snprintf(forged.version, sizeof forged.version, "0.0.0");
  std::snprintf(forged.state, sizeof forged.state, "stopping");
  int seen = 0, flipped = 0;
  for (int i = 0; i < 40; ++i) {
    ASSERT_EQ(dds_write(w.get(), &forged), 0);
    std::this_thread::sleep_for(50ms);
    const auto st = client.statuses();
    if (!st.contains("itest-1")) continue;
    ++seen;
    flipped += st.at("itest-1").state != "running";
  }
  EXPECT_GT(seen, 30);
  EXPECT_EQ(flipped, 0) << "a forged status changed the real service's state";
}

}  // namespace seatpan::itest
