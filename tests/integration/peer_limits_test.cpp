// Denial of service through DDS instance limits: every per-peer resource is bounded and a bound that is
// reached is answered BUSY, never by silence; a client reads only its own results, however many other
// clients' results the service's writer history holds.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstring>

#include "raw_peer.hpp"
#include "seatpan/dds/client.hpp"
#include "seatpan/dds/request_spec.hpp"
#include "seatpan/dds/result_sample.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {

using namespace std::chrono_literals;

// Takes every DesignResult `reader` holds; adds the client ids answered that start with `prefix`.
void take_answered(const dds::Entity& reader, const std::string& prefix, std::set<std::string>& answered) {
  std::array<void*, 64> samples{};
  std::array<dds_sample_info_t, 64> infos{};
  for (;;) {
    samples.fill(nullptr);
    const dds_return_t n = dds_take(reader.get(), samples.data(), infos.data(), 64, 64);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i)
      if (infos[i].valid_data) {
        const std::string id = static_cast<const seatpan_DesignResult*>(samples[i])->client_id;
        if (id.starts_with(prefix)) answered.insert(id);
      }
    dds_return_loan(reader.get(), samples.data(), n);
  }
}

}  // namespace

// One live peer publishes requests under 4 200 client ids (more than the service's reader keeps instances
// for) and keeps them registered. A legitimate client is still served, and every one of the peer's
// requests is answered (INVALID_REQUEST or BUSY).
TEST_F(ServiceTest, APeerWithManyClientIdsDoesNotStopIntake) {
  constexpr int kIds = 4200;
  start_service();
  RawPeer evil(domain());
  const dds::Entity answers = evil.reader(evil.dom.result_topic, dds::set_result_qos);
  const dds::Entity w = evil.writer(evil.dom.request_topic, dds::set_request_qos);
  ASSERT_TRUE(RawPeer::wait_matched(w, 1, 20s));
  for (int i = 0; i < kIds; ++i) {
    seatpan_DesignRequest r{};
    dds::fill_request(r, cheap_spec(), "evil-" + std::to_string(i), "e", 1);
    r.schema_version = 7;  // invalid: answered at once, nothing to compute
    dds_write(w.get(), &r);
  }
  dds::Client victim(domain(), "dos-victim");
  const std::string id = victim.publish(cheap_spec(0, 30));
  const auto got = victim.await(id, 60s);
  ASSERT_TRUE(got) << "a legitimate client was not answered";
  EXPECT_EQ(got->answer.status, seatpan_OK) << got->answer.message;
  std::set<std::string> answered;
  for (int i = 0; i < 300 && answered.size() < kIds; ++i) {
    take_answered(answers, "evil-", answered);
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_EQ(answered.size(), static_cast<std::size_t>(kIds)) << "requests left unanswered";
}

// The service's result history holds results for 4 200 other client ids (late joiners get them all
// unless the client filters): a new client still receives its own result.
TEST_F(ServiceTest, AClientReceivesItsOwnResultAmongManyOthers) {
  constexpr int kIds = 4200;
  start_service();
  RawPeer other(domain());
  const dds::Entity w = other.writer(other.dom.result_topic, dds::set_result_qos);
  dds::Answer a;
  a.status = seatpan_INVALID_REQUEST;
  a.message = "someone else's answer";
  for (int i = 0; i < kIds; ++i) {
    const dds::ResultSample s(a, {"other-" + std::to_string(i), "x", 1}, {"itest-1", "0"});
    ASSERT_EQ(dds_write(w.get(), &s.sample()), 0);
  }
  dds::Client c(domain(), "dos-own");
  ASSERT_TRUE(c.wait_for_service(20s));
  const std::string id = c.publish(cheap_spec(0, 30));
  const auto got = c.await(id, 60s);
  ASSERT_TRUE(got) << "the client's own result did not arrive";
  EXPECT_EQ(got->answer.status, seatpan_OK) << got->answer.message;
}

// Many distinct, short-lived client ids: the service holds result instances for at most --max-clients of
// them at any time (counted from its status, not timed), releases them after --result-ttl, and its
// resident set levels off from wave to wave instead of growing with every new id.
TEST_F(ServiceTest, ClientInstancesAreBoundedAndReleased) {
  constexpr int kWaves = 5, kIdsPerWave = 400, kMaxClients = 50;
  start_service(
      {"--max-clients", std::to_string(kMaxClients), "--result-ttl", "1", "--max-ids-per-writer", "4096"});
  dds::Client observer(domain(), "observer");
  ASSERT_TRUE(observer.wait_for_service(20s));
  // Computed once: every request of the waves has these contents and is answered from the store (a
  // stored answer takes a place in the client table; a refusal would not).
  app::JobSpec spec = cheap_spec();
  spec.excitation.points = 40;
  const auto first = observer.await(observer.publish(spec), 30s);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->answer.status, seatpan_OK) << first->answer.message;
  std::vector<long> rss;
  unsigned most_clients = 0;
  unsigned long long answered = 1;  // the observer's
  for (int wave = 0; wave < kWaves; ++wave) {
    {
      // A fresh peer per wave: its request instances in the service's reader go when it goes.
      RawPeer peer(domain());
      const dds::Entity w = peer.writer(peer.dom.request_topic, dds::set_request_qos);
      ASSERT_TRUE(RawPeer::wait_matched(w, 1, 20s));
      for (int i = 0; i < kIdsPerWave; ++i) {
        seatpan_DesignRequest r{};
        dds::fill_request(r, spec, fmt::format("wave{}-{}", wave, i), "w", 1);
        ASSERT_EQ(dds_write(w.get(), &r), 0);
      }
      answered += kIdsPerWave;
      bool all = false;
      for (int i = 0; i < 600 && !all; ++i) {
        const auto st = observer.statuses();
        if (st.contains("itest-1")) {
          most_clients = std::max(most_clients, st.at("itest-1").clients);
          all = st.at("itest-1").served >= answered;
        }
        std::this_thread::sleep_for(50ms);
      }
      ASSERT_TRUE(all) << "wave " << wave << " not answered";
    }
    bool released = false;
    for (int i = 0; i < 600 && !released; ++i) {
      const auto st = observer.statuses();
      released = st.contains("itest-1") && st.at("itest-1").clients == 0;
      std::this_thread::sleep_for(50ms);
    }
    ASSERT_TRUE(released) << "result instances not released after --result-ttl (wave " << wave << ")";
    rss.push_back(service_rss_kib());
  }
  std::printf("service RSS (KiB) after each wave of %d new client ids:", kIdsPerWave);
  for (long r : rss) std::printf(" %ld", r);
  std::printf("\n");
  EXPECT_LE(most_clients, static_cast<unsigned>(kMaxClients));
  EXPECT_GT(most_clients, 0u);
  // Levelling off: waves 2..5 (1 600 new ids) add less than 4 MiB (SQLite's page cache alone may take 2);
  // the unbounded per-id growth measured before (about 9 KiB per id) would be 14 MiB.
  EXPECT_LT(rss.back() - rss[1], 4096) << "RSS grows with the number of distinct client ids";
}

}  // namespace seatpan::itest
