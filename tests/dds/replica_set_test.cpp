// Rendezvous hashing (ReplicaSet): one winner that every replica computes alike, an even share per
// replica, and minimal movement when a replica leaves or joins.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "seatpan/dds/replica_set.hpp"

namespace seatpan::dds {

namespace {

std::string request(int i) { return "req-" + std::to_string(i); }

}  // namespace

TEST(ReplicaSet, WeightIsAFixedFunctionOfItsInputs) {
  // The hash must not change between builds or hosts: replicas of different builds in one pool must
  // agree on the winner. The value is from an independent implementation of the documented function
  // (Python: FNV-1a 64 over each id followed by a 0xff byte, then the splitmix64 finaliser).
  EXPECT_EQ(rendezvous_weight("a", "b", "c"), 1220888558286029193ull);
  EXPECT_NE(rendezvous_weight("ab", "c", "d"), rendezvous_weight("a", "bc", "d"));
  EXPECT_NE(rendezvous_weight("a", "b", "c"), rendezvous_weight("b", "b", "c"));
}

TEST(ReplicaSet, EveryMemberViewAgreesOnTheWinner) {
  ReplicaSet a("svc-a"), b("svc-b"), c("svc-c");
  for (auto* s : {&a, &b, &c})
    for (const char* m : {"svc-a", "svc-b", "svc-c"}) s->add(m);
  for (int i = 0; i < 500; ++i) {
    const int winners =
        a.wins("client", request(i)) + b.wins("client", request(i)) + c.wins("client", request(i));
    ASSERT_EQ(winners, 1) << request(i);
  }
}

TEST(ReplicaSet, SharesAreEvenWithinSamplingNoise) {
  ReplicaSet s("r0");
  for (int m = 1; m < 4; ++m) s.add("r" + std::to_string(m));
  std::map<std::string, int> count;
  constexpr int n = 8000;
  for (int i = 0; i < n; ++i) ++count[s.winner("host:1234", request(i))];
  ASSERT_EQ(count.size(), 4u);
  // Binomial(8000, 1/4): standard deviation 38.7; 5 sigma = 194.
  for (const auto& [id, k] : count) EXPECT_NEAR(k, n / 4, 194) << id;
}

TEST(ReplicaSet, OnlyTheLeaversRequestsMoveAndTheyMoveToTheSurvivors) {
  ReplicaSet before("r0"), after("r0");
  for (const char* m : {"r1", "r2"}) {
    before.add(m);
    after.add(m);
  }
  ASSERT_TRUE(after.remove("r2"));
  EXPECT_FALSE(after.remove("r0")) << "self is always a member";
  int moved = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::string& w0 = before.winner("c", request(i));
    const std::string& w1 = after.winner("c", request(i));
    if (w0 != "r2")
      EXPECT_EQ(w0, w1) << "a request of a survivor moved: " << request(i);
    else
      ++moved;
  }
  EXPECT_GT(moved, 800);  // about 1000 of 3000 were r2's
}

TEST(ReplicaSet, AJoinerTakesAboutItsShareFromEveryone) {
  ReplicaSet before("r0"), after("r0");
  before.add("r1");
  after.add("r1");
  after.add("r2");
  int taken = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::string& w0 = before.winner("c", request(i));
    const std::string& w1 = after.winner("c", request(i));
    if (w1 == "r2")
      ++taken;
    else
      EXPECT_EQ(w0, w1) << "a request moved between old members: " << request(i);
  }
  EXPECT_NEAR(taken, 1000, 5 * 25.8);  // Binomial(3000, 1/3): sigma 25.8
}

}  // namespace seatpan::dds
