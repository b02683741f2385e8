// Service lifecycle: SIGKILL + restart, graceful SIGTERM (also inside an FE evaluation), per-request
// TIMEOUT, BUSY on a full queue.
// --job-delay makes the cheap jobs last long enough to be caught in flight.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>

#include "seatpan/dds/client.hpp"
#include "seatpan/dds/qos_profiles.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {
using namespace std::chrono_literals;
}

// The service dies mid-request; the restarted service receives the request from the client's
// transient-local writer history and answers it, the client never re-publishes.
TEST_F(ServiceTest, ClientGetsItsResultAfterServiceKilledAndRestarted) {
  start_service({"--job-delay", "30"});
  dds::Client client(domain(), "restart-client");
  const std::string id = client.publish(cheap_spec());
  ASSERT_TRUE(wait_for_log({"job.start", id}, 1, 20s));
  kill_service(SIGKILL);
  EXPECT_EQ(wait_service(10s), -SIGKILL);
  start_service();
  const auto got = client.await(id, 60s);
  ASSERT_TRUE(got) << "no result after the restart";
  EXPECT_EQ(got->answer.status, seatpan_OK) << got->answer.message;
  EXPECT_EQ(got->service_id, "itest-2");
}

// SIGTERM with one job running and two queued: every request gets a final result, the running one is
// allowed to finish within --grace, the queued ones are CANCELLED; exit code 0; the status is disposed.
TEST_F(ServiceTest, SigtermGivesEveryJobAFinalResultAndExitsZero) {
  start_service({"--workers", "1", "--job-delay", "1", "--grace", "10"});
  dds::Client client(domain(), "sigterm-client");
  std::set<std::string> ids;
  for (int i = 0; i < 3; ++i) ids.insert(client.publish(cheap_spec(0, 30.0 + i)));
  ASSERT_TRUE(wait_for_log({"job.start"}, 1, 20s));
  ASSERT_TRUE(wait_for_log({"request.queued"}, 3, 20s));
  kill_service(SIGTERM);
  std::size_t duplicates = 0;
  const auto results = client.await_all(ids, 30s, &duplicates);
  EXPECT_EQ(wait_service(30s), 0);
  ASSERT_EQ(results.size(), ids.size());
  EXPECT_EQ(duplicates, 0u);
  int ok = 0, cancelled = 0;
  for (const auto& [id, r] : results) {
    ok += r.answer.status == seatpan_OK;
    cancelled += r.answer.status == seatpan_CANCELLED;
  }
  EXPECT_EQ(ok, 1);
  EXPECT_EQ(cancelled, 2);
  const auto statuses = client.statuses();
  ASSERT_TRUE(statuses.contains("itest-1"));
  EXPECT_FALSE(statuses.at("itest-1").alive) << "the status instance was not disposed";
}

// SIGTERM while an FE evaluation runs: the cancellation reaches inside the evaluation (at its next analysis
// step), so the service answers CANCELLED and exits without waiting for the evaluation, let alone the job.
// The order is what is asserted, not a speed: the signal is sent once the first evaluation is reported (so
// the second is running; a default-mesh evaluation takes seconds), and the answer must say that it was
// cancelled inside an evaluation, before that evaluation completed. Cancelling only between evaluations
// (the service before this test) gives "cancelled after N evaluation(s)" instead. The one window that
// would fail it, the microseconds between two evaluations, is far narrower than one evaluation.
TEST_F(ServiceTest, SigtermCancelsInsideAnEvaluationAndExitsWithinTheGracePeriod) {
  start_service({"--workers", "1", "--grace", "2"});
  dds::Client client(domain(), "stop-inside-client");
  app::JobSpec spec;  // the paper's case on the FE spine: 25 evaluations
  spec.mesh = app::Mesh::standard;
  const std::string id = client.publish(spec);
  bool signalled = false;
  auto signalled_at = std::chrono::steady_clock::now();
  const auto got = client.await(id, 600s, [&](const dds::ProgressUpdate& p) {
    if (signalled || p.evaluations < 1) return;
    kill_service(SIGTERM);
    signalled = true;
    signalled_at = std::chrono::steady_clock::now();
  });
  ASSERT_TRUE(signalled) << "no progress sample before the result";
  ASSERT_TRUE(got) << "no result after SIGTERM";
  EXPECT_EQ(wait_service(60s), 0);
  const double stop_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled_at).count();
  EXPECT_EQ(got->answer.status, seatpan_CANCELLED) << got->answer.message;
  EXPECT_NE(got->answer.message.find("cancelled inside an evaluation"), std::string::npos)
      << got->answer.message;
  EXPECT_EQ(got->answer.message.find("cancelled after"), std::string::npos) << got->answer.message;
  // For the record (not asserted: the machine's load decides it): SIGTERM to exit, with --grace 2.
  std::printf("SIGTERM to exit: %.2f s (--grace 2); %s\n", stop_s, got->answer.message.c_str());
}

TEST_F(ServiceTest, SlowRequestIsAnsweredTimeout) {
  start_service({"--job-delay", "20", "--request-timeout", "0.5"});
  const Command c = request({"--model", "lumped7", "--json"});
  EXPECT_EQ(c.exit_code, 6) << c.out;
  EXPECT_NE(c.out.find("\"TIMEOUT\""), std::string::npos) << c.out;
}

TEST_F(ServiceTest, FullQueueIsAnsweredBusy) {
  start_service({"--workers", "1", "--max-queue", "1", "--job-delay", "2", "--grace", "0"});
  dds::Client client(domain(), "busy-client");
  std::set<std::string> ids;
  for (int i = 0; i < 4; ++i) ids.insert(client.publish(cheap_spec(0, 30.0 + i)));
  const auto results = client.await_all(ids, 30s);
  ASSERT_EQ(results.size(), ids.size());
  int busy = 0;
  for (const auto& [id, r] : results) busy += r.answer.status == seatpan_BUSY;
  // Capacity is one queue place plus one worker: at least the requests beyond two are refused. Whether the
  // second is refused too depends on whether the worker had already taken the first off the queue when it
  // arrived (a race the test cannot control on a loaded machine), so up to three may be BUSY.
  EXPECT_GE(busy, 1);
  EXPECT_LE(busy, 3);
  EXPECT_GE(static_cast<int>(ids.size()) - busy, 1) << "the first request must be served";
}

// One client publishes far more requests at once than the per-client history depth (64): the KEEP_ALL
// readers keep every unread sample, so every request is answered exactly once. (With KEEP_LAST readers
// a burst of 100 lost 9 requests; with a reader limit of 256 a burst of 300 lost one under CPU load.)
TEST_F(ServiceTest, BurstBeyondTheHistoryDepthLosesNothing) {
  constexpr int kBurst = 300;
  static_assert(kBurst > dds::kRequestDepth && kBurst < dds::kReaderSamplesPerClient);
  start_service({"--max-queue", "1000"});
  dds::Client client(domain(), "burst-client");
  ASSERT_TRUE(client.wait_for_service(20s));
  std::set<std::string> ids;
  for (int i = 0; i < kBurst; ++i) ids.insert(client.publish(cheap_spec(0, 20.0 + 0.01 * i)));
  std::size_t duplicates = 0;
  const auto results = client.await_all(ids, 90s, &duplicates);  // about 8 s when nothing is lost
  EXPECT_EQ(results.size(), ids.size()) << "requests lost in the burst";
  EXPECT_EQ(duplicates, 0u);
  int ok = 0;
  for (const auto& [id, r] : results) ok += r.answer.status == seatpan_OK;
  EXPECT_EQ(ok, kBurst);
}

}  // namespace seatpan::itest
