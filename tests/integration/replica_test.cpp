// Replicas that share the work (docs/service.md, "Replicas"): seatpan-service processes with one --pool
// on one domain, each request computed by the replica that wins its key (rendezvous hashing over the
// live replicas). A SIGKILLed replica's requests are taken over by the survivors, a replica that joins
// takes a share, and the client counts exactly one result per request, equal to one service alone.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <map>
#include <set>

#include "seatpan/app/job.hpp"
#include "seatpan/dds/client.hpp"
#include "seatpan/dds/replica_set.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {

using namespace std::chrono_literals;

constexpr int kRequests = 30;

// Distinct contents (no request is answered by reusing another's result), each a cheap lumped7 job.
app::JobSpec spec_for(int i) { return cheap_spec(0.0, 30.0 + 0.25 * i); }

// One worker and a cancellable pause per job: 30 jobs last several seconds, so a kill or a join lands
// while every replica still has work queued and running.
std::vector<std::string> pool_flags(const char* delay_s) {
  return {"--pool", "itest", "--workers", "1", "--job-delay", delay_s};
}

// Waits until every replica's log shows the other `peers` joined its pool.
void wait_for_pool(const std::deque<Replica>& replicas, std::size_t peers) {
  for (const auto& r : replicas)
    ASSERT_TRUE(ServiceTest::wait_for_lines(r.log, {"\"event\":\"pool.joined\""}, peers, 20s))
        << r.service_id << " did not see its " << peers << " peers; log " << r.log;
}

}  // namespace

TEST_F(ServiceTest, ThreeReplicasAnswerEveryRequestOnceThroughAKill) {
  for (const char* id : {"replica-a", "replica-b", "replica-c"}) start_replica(id, pool_flags("0.25"));
  ASSERT_FALSE(HasFailure());
  wait_for_pool(replicas_, 2);
  ASSERT_FALSE(HasFailure());
  dds::Client client(domain(), "replica-client");
  ASSERT_TRUE(client.wait_for_service(20s));
  std::map<std::string, int> index;  // request id -> i
  for (int i = 0; i < kRequests; ++i) index[client.publish(spec_for(i))] = i;
  std::set<std::string> pending;
  for (const auto& [id, i] : index) pending.insert(id);

  std::map<std::string, dds::Received> got;
  while (got.size() < 8) {  // about a quarter answered: every replica still has work
    auto r = client.await_any(pending, 60s);
    ASSERT_TRUE(r) << "no result within 60 s after " << got.size();
    pending.erase(r->request_id);
    got.emplace(r->request_id, std::move(*r));
  }
  kill_replica(replicas_[1], SIGKILL);  // replica-b: no final words, no dispose
  std::size_t duplicates = 0;
  for (auto& [id, r] : client.await_all(pending, 120s)) got.emplace(id, std::move(r));
  ASSERT_EQ(got.size(), index.size()) << "requests never answered after the kill";
  std::this_thread::sleep_for(2s);  // a second answer to any of them would arrive by now
  std::set<std::string> all;
  for (const auto& [id, i] : index) all.insert(id);
  client.await_all(all, 0s, &duplicates);
  EXPECT_EQ(duplicates, 0u) << "the client received a second final result for some request";

  // The same answers as one service alone: the same code in this process (round-off identical).
  dds::ReplicaSet three("replica-a");
  three.add("replica-b");
  three.add("replica-c");
  std::map<std::string, int> by_service;
  int taken_over = 0;
  for (const auto& [id, r] : got) {
    ASSERT_EQ(r.answer.status, seatpan_OK) << r.answer.message;
    const app::JobResult local = app::run_job(spec_for(index.at(id)));
    EXPECT_NEAR(r.answer.result.optimal_angle_deg, local.optimal_angle_deg, 1e-9) << id;
    EXPECT_NEAR(r.answer.result.objective, local.objective, 1e-9) << id;
    ++by_service[r.service_id];
    if (three.winner("replica-client", id) == "replica-b" && r.service_id != "replica-b") ++taken_over;
  }
  for (const auto& [sid, n] : by_service) std::printf("answered by %s: %d\n", sid.c_str(), n);
  std::printf("replica-b's requests taken over by the survivors: %d\n", taken_over);
  EXPECT_GT(taken_over, 0) << "the killed replica had nothing left to take over: the test proves nothing";
  EXPECT_GT(by_service["replica-a"], 0);
  EXPECT_GT(by_service["replica-c"], 0);
  // Each result came from the replica that won its key: among all three, or, for replica-b's keys
  // answered after the kill, among the two survivors (a survivor's own keys never move).
  dds::ReplicaSet two("replica-a");
  two.add("replica-c");
  for (const auto& [id, r] : got) {
    const std::string& w3 = three.winner("replica-client", id);
    if (w3 != "replica-b")
      EXPECT_EQ(r.service_id, w3) << id;
    else
      EXPECT_TRUE(r.service_id == "replica-b" || r.service_id == two.winner("replica-client", id)) << id;
  }

  // replica-b comes back with its store: it wins its keys again, and answers none of them a second
  // time (its QUEUED rows meet the peers' results, the client's redelivered history is not a new ask).
  // The log file is the same (appended): counts before and after the restart.
  const auto published_before = lines_of(replicas_[1].log, {"\"event\":\"result.published\""}).size();
  const auto started_before = lines_of(replicas_[1].log, {"\"event\":\"job.start\""}).size();
  Replica& back = start_replica("replica-b", pool_flags("0.25"));
  ASSERT_FALSE(HasFailure());
  ASSERT_TRUE(wait_for_lines(back.log, {"\"event\":\"pool.settled\""}, 2, 20s));
  std::this_thread::sleep_for(3s);
  client.await_all(all, 0s, &duplicates);
  EXPECT_EQ(duplicates, 0u) << "the replica that came back answered again";
  EXPECT_EQ(lines_of(back.log, {"\"event\":\"result.published\""}).size(), published_before);
  EXPECT_EQ(lines_of(back.log, {"\"event\":\"job.start\""}).size(), started_before) << "it computed again";
}

TEST_F(ServiceTest, AStoppingReplicaHandsItsWorkOver) {
  for (const char* id : {"replica-a", "replica-b"}) start_replica(id, pool_flags("0.3"));
  ASSERT_FALSE(HasFailure());
  wait_for_pool(replicas_, 1);
  ASSERT_FALSE(HasFailure());
  dds::Client client(domain(), "replica-client");
  ASSERT_TRUE(client.wait_for_service(20s));
  std::set<std::string> all;
  for (int i = 0; i < 20; ++i) all.insert(client.publish(spec_for(i)));
  std::set<std::string> pending = all;
  std::map<std::string, dds::Received> got;
  while (got.size() < 4) {
    auto r = client.await_any(pending, 60s);
    ASSERT_TRUE(r) << "no result within 60 s after " << got.size();
    pending.erase(r->request_id);
    got.emplace(r->request_id, std::move(*r));
  }
  Replica& a = replicas_[0];
  ASSERT_EQ(kill(a.pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(a.pid, &status, 0), a.pid);
  a.pid = -1;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  for (auto& [id, r] : client.await_all(pending, 120s)) got.emplace(id, std::move(r));
  ASSERT_EQ(got.size(), all.size()) << "requests never answered after a replica stopped";
  std::this_thread::sleep_for(2s);
  std::size_t duplicates = 0;
  client.await_all(all, 0s, &duplicates);
  EXPECT_EQ(duplicates, 0u);
  for (const auto& [id, r] : got) EXPECT_EQ(r.answer.status, seatpan_OK) << r.answer.message;  // no CANCELLED
  EXPECT_EQ(lines_of(a.log, {"\"event\":\"pool.hand_over\""}).size(), 1u);
}

TEST_F(ServiceTest, AReplicaJoiningMidRunTakesAShare) {
  for (const char* id : {"replica-a", "replica-b"}) start_replica(id, pool_flags("0.4"));
  ASSERT_FALSE(HasFailure());
  wait_for_pool(replicas_, 1);
  ASSERT_FALSE(HasFailure());
  dds::Client client(domain(), "replica-client");
  ASSERT_TRUE(client.wait_for_service(20s));
  std::set<std::string> all;
  for (int i = 0; i < kRequests; ++i) all.insert(client.publish(spec_for(i)));
  std::set<std::string> pending = all;
  std::map<std::string, dds::Received> got;
  while (got.size() < 4) {
    auto r = client.await_any(pending, 60s);
    ASSERT_TRUE(r) << "no result within 60 s after " << got.size();
    pending.erase(r->request_id);
    got.emplace(r->request_id, std::move(*r));
  }
  start_replica("replica-c", pool_flags("0.4"));
  ASSERT_FALSE(HasFailure());
  for (auto& [id, r] : client.await_all(pending, 120s)) got.emplace(id, std::move(r));
  ASSERT_EQ(got.size(), all.size()) << "requests never answered";
  std::this_thread::sleep_for(2s);
  std::size_t duplicates = 0;
  client.await_all(all, 0s, &duplicates);
  EXPECT_EQ(duplicates, 0u) << "the client received a second final result for some request";
  std::map<std::string, int> by_service;
  for (const auto& [id, r] : got) {
    EXPECT_EQ(r.answer.status, seatpan_OK) << r.answer.message;
    ++by_service[r.service_id];
  }
  for (const auto& [sid, n] : by_service) std::printf("answered by %s: %d\n", sid.c_str(), n);
  EXPECT_GT(by_service["replica-c"], 0) << "the replica that joined took no share";
  EXPECT_GT(by_service["replica-a"], 0);
  EXPECT_GT(by_service["replica-b"], 0);
}

}  // namespace seatpan::itest
