// Every request the service accepted into its queue survives a crash: it is in the store before it is
// queued, and a service restarted on the same store resumes all of them, however many are beyond the
// client's writer history (64 per client), and answers each exactly once.
#include <gtest/gtest.h>
#include <signal.h>

#include "seatpan/dds/client.hpp"
#include "seatpan/dds/qos_profiles.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {
using namespace std::chrono_literals;
}

TEST_F(ServiceTest, EveryQueuedRequestSurvivesAKill) {
  constexpr int kQueued = 150;
  static_assert(kQueued > dds::kRequestDepth);
  start_service({"--workers", "1", "--job-delay", "60", "--max-queue", "1000"});
  dds::Client client(domain(), "durable-client");
  ASSERT_TRUE(client.wait_for_service(20s));
  std::set<std::string> ids;
  for (int i = 0; i < kQueued; ++i) ids.insert(client.publish(cheap_spec(0, 20.0 + 0.01 * i)));
  ASSERT_TRUE(wait_for_log({"request.queued"}, kQueued, 60s));
  kill_service(SIGKILL);
  ASSERT_EQ(wait_service(10s), -SIGKILL);
  start_service({"--workers", "2", "--max-queue", "1000"});
  std::size_t duplicates = 0;
  const auto results = client.await_all(ids, 120s, &duplicates);
  EXPECT_EQ(results.size(), ids.size()) << "accepted requests lost in the crash";
  // A second answer to any of them would come within moments of the others: wait, then count again.
  client.await_all({"no-such-request"}, 3s);
  client.await_all(ids, 0s, &duplicates);
  EXPECT_EQ(duplicates, 0u);
  int ok = 0;
  for (const auto& [id, r] : results) ok += r.answer.status == seatpan_OK;
  EXPECT_EQ(ok, static_cast<int>(results.size()));
}

}  // namespace seatpan::itest
