// What the validator refuses never reaches a worker, and the store, the log and the published result
// always say the same thing about a request.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <thread>

#include "seatpan/dds/client.hpp"
#include "seatpan/dds/service.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {
using namespace std::chrono_literals;
}

TEST_F(ServiceTest, UnknownAlgorithmIsRefusedByTheValidator) {
  start_service();
  const Command c =
      request({"--model", "lumped7", "--algorithm", "GN_NONSENSE", "--request-id", "alg-1", "--json"});
  EXPECT_EQ(c.exit_code, 2) << c.out;
  EXPECT_NE(c.out.find("'algorithm'"), std::string::npos) << c.out;
  EXPECT_EQ(log_lines({"request.invalid", "alg-1"}).size(), 1u);
  EXPECT_TRUE(log_lines({"job.start"}).empty()) << "a worker saw the request";
}

// 1 900 points are inside IDL's 2 000, but the solver's curve adds points near every resonance and no
// longer fits a DesignResult: refused up front, naming the field, instead of SOLVER_FAILURE after the run.
TEST_F(ServiceTest, PointsWhoseCurveCannotBeReturnedAreRefusedUpFront) {
  start_service();
  const Command c = request({"--model", "lumped7", "--points", "1900", "--request-id", "pts-1", "--json"});
  EXPECT_EQ(c.exit_code, 2) << c.out;
  EXPECT_NE(c.out.find("'points'"), std::string::npos) << c.out;
  EXPECT_TRUE(log_lines({"job.start"}).empty()) << "a worker saw the request";
}

// A job whose answer does not fit the DesignResult bounds: the client gets SOLVER_FAILURE, and the store
// row says SOLVER_FAILURE too (it said OK while the client got SOLVER_FAILURE). In-process service with a
// runner that returns a 2 500-point curve.
TEST_F(ServiceTest, StoreAndResultAgreeWhenAnAnswerDoesNotFit) {
  const auto store = dir_ / "inproc.sqlite";
  dds::ServiceConfig config;
  config.domain = domain();
  config.store_path = store.string();
  config.service_id = "inproc";
  dds::Service service(config, [](const app::JobSpec&, const app::ProgressFn&, const std::atomic<bool>*) {
    app::JobResult r;
    r.optimal_angle_deg = 10.0;
    r.stht_frequency_hz.assign(2500, 1.0);
    r.stht.assign(2500, 1.0);
    return r;
  });
  std::thread serving([&] { service.run(); });
  dds::Client client(domain(), "fit-client");
  const std::string id = client.publish(cheap_spec());
  const auto got = client.await(id, 30s);
  service.stop();
  serving.join();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->answer.status, seatpan_SOLVER_FAILURE) << got->answer.message;
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(store.c_str(), &db), SQLITE_OK);
  std::string status;
  sqlite3_exec(
      db, "SELECT status FROM answers",
      [](void* out, int n, char** v, char**) {
        if (n > 0 && v[0]) *static_cast<std::string*>(out) = v[0];
        return 0;
      },
      &status, nullptr);
  sqlite3_close(db);
  EXPECT_EQ(status, "SOLVER_FAILURE") << "the store disagrees with the published result";
}

}  // namespace seatpan::itest
