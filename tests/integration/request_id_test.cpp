// Requests are identified by (client id, request id), never by the request id alone: another client's
// id cannot spoil, swallow or answer a request, and different contents under one (client, request id)
// are refused as a conflict. Generated request ids are random (not guessable from the client id).
#include <gtest/gtest.h>

#include <regex>

#include "seatpan/dds/client.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {
using namespace std::chrono_literals;
}

TEST_F(ServiceTest, SecondClientReusingAnInFlightIdGetsItsOwnAnswer) {
  start_service({"--workers", "1", "--job-delay", "1"});
  dds::Client a(domain(), "ids-a"), b(domain(), "ids-b");
  ASSERT_TRUE(a.wait_for_service(20s));
  ASSERT_TRUE(b.wait_for_service(20s));
  a.publish(cheap_spec(0, 30), "shared-1");
  ASSERT_TRUE(wait_for_log({"request.queued", "shared-1"}, 1, 20s));
  b.publish(cheap_spec(0, 25), "shared-1");
  const auto ra = a.await("shared-1", 60s), rb = b.await("shared-1", 60s);
  ASSERT_TRUE(ra) << "the first client was not answered";
  ASSERT_TRUE(rb) << "the second client was not answered";
  ASSERT_EQ(ra->answer.status, seatpan_OK) << ra->answer.message;
  ASSERT_EQ(rb->answer.status, seatpan_OK) << rb->answer.message;
  // Each got the answer to its own contents (the in-process job is the reference).
  EXPECT_NEAR(ra->answer.result.optimal_angle_deg, app::run_job(cheap_spec(0, 30)).optimal_angle_deg, 1e-9);
  EXPECT_NEAR(rb->answer.result.optimal_angle_deg, app::run_job(cheap_spec(0, 25)).optimal_angle_deg, 1e-9);
}

TEST_F(ServiceTest, AnotherClientsEarlierUseOfAnIdDoesNotSpoilARequest) {
  start_service();
  dds::Client evil(domain(), "ids-evil"), victim(domain(), "ids-victim");
  evil.publish(cheap_spec(0, 20), "victim-next");
  const auto e = evil.await("victim-next", 30s);
  ASSERT_TRUE(e);
  victim.publish(cheap_spec(0, 30), "victim-next");
  const auto v = victim.await("victim-next", 30s);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->answer.status, seatpan_OK) << v->answer.message;
  EXPECT_NEAR(v->answer.result.optimal_angle_deg, app::run_job(cheap_spec(0, 30)).optimal_angle_deg, 1e-9);
}

// Two publishers under one client id (a misconfiguration, or a careless restart) reuse a request id with
// other contents while the first is still running: the second gets a conflict, the first its own result.
TEST_F(ServiceTest, DifferentContentsUnderAnInFlightIdAreAConflict) {
  start_service({"--workers", "1", "--job-delay", "1"});
  dds::Client first(domain(), "ids-same"), second(domain(), "ids-same");
  ASSERT_TRUE(first.wait_for_service(20s));
  ASSERT_TRUE(second.wait_for_service(20s));
  first.publish(cheap_spec(0, 30), "dup-1");
  ASSERT_TRUE(wait_for_log({"request.queued", "dup-1"}, 1, 20s));
  second.publish(cheap_spec(0, 20), "dup-1");
  const auto s = second.await("dup-1", 30s);
  ASSERT_TRUE(s) << "the conflicting request was not answered";
  EXPECT_EQ(s->answer.status, seatpan_INVALID_REQUEST) << s->answer.message;
  EXPECT_NE(s->answer.message.find("'request_id'"), std::string::npos) << s->answer.message;
  const auto f = first.await("dup-1", 60s);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->answer.status, seatpan_OK) << f->answer.message;
  EXPECT_NEAR(f->answer.result.optimal_angle_deg, app::run_job(cheap_spec(0, 30)).optimal_angle_deg, 1e-9);
}

TEST_F(ServiceTest, GeneratedRequestIdsAreRandom) {
  dds::Client c(domain(), "ids-gen");
  const std::regex uuid4("[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}");
  std::set<std::string> ids;
  for (int i = 0; i < 4; ++i) {
    const std::string id = c.publish(cheap_spec());
    EXPECT_TRUE(std::regex_match(id, uuid4)) << "not a random (version 4) UUID: " << id;
    ids.insert(id);
  }
  EXPECT_EQ(ids.size(), 4u);
}

}  // namespace seatpan::itest
