// The seat's fields over DDS: a request with a backrest is the in-process job's, two requests that
// differ only in the back angle never share a stored result, and a client built before any field was
// appended to DesignRequest (schema 1 as it first shipped) is answered as before.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {

nlohmann::json parse(const Command& c) {
  try {
    return nlohmann::json::parse(c.out);
  } catch (const std::exception&) {
    ADD_FAILURE() << "no JSON (exit " << c.exit_code << "): '" << c.out << "'";
    return nlohmann::json::object();
  }
}

// A short FE job on the cushion with a backrest at `back_deg` and a 20 mm lumbar support.
std::vector<std::string> backrest_args(const std::string& back_deg) {
  return {
      "--model",          "fe", "--mesh",  "coarse", "--seat-contact", "cushion", "--back-angle", back_deg,
      "--lumbar-support", "20", "--range", "10,20",  "--maxeval",      "3",       "--json"};
}

app::JobSpec backrest_spec(double back_deg) {
  app::JobSpec s;
  s.model = app::Model::fe;
  s.mesh = app::Mesh::coarse;
  s.seat_contact = app::SeatContact::cushion;
  s.back_angle_deg = back_deg;
  s.lumbar_support_mm = 20.0;
  s.angle_min_deg = 10.0, s.angle_max_deg = 20.0;
  s.maxeval = 3;
  return s;
}

}  // namespace

// The DDS path changes no number (compared to 1e-9 as the other agreement tests, through the JSON text of
// seatpan-request); the back angle is part of the stored result's key.
TEST_F(ServiceTest, BackrestRequestEqualsInProcessJobAndKeysTheStore) {
  start_service({"--workers", "1"});
  const auto at30 = parse(request(backrest_args("30"), 170));
  ASSERT_EQ(at30["status"], "OK") << at30.dump();
  EXPECT_EQ(at30["cached"], false);
  const app::JobResult local = app::run_job(backrest_spec(30.0));
  EXPECT_NEAR(at30["optimal_angle_deg"].get<double>(), local.optimal_angle_deg, 1e-9);
  EXPECT_NEAR(at30["objective"].get<double>(), local.objective, 1e-9);
  EXPECT_NEAR(at30["stht_peak"].get<double>(), local.stht_peak, 1e-9);
  ASSERT_EQ(at30["evaluations"].size(), local.evaluations.size());
  for (std::size_t i = 0; i < local.evaluations.size(); ++i)
    EXPECT_NEAR(at30["evaluations"][i]["objective"].get<double>(), local.evaluations[i].objective, 1e-9) << i;

  // Only the back angle differs: computed anew, and a different answer.
  const auto at35 = parse(request(backrest_args("35"), 170));
  ASSERT_EQ(at35["status"], "OK") << at35.dump();
  EXPECT_EQ(at35["cached"], false) << "a request with another back angle was answered from the store";
  EXPECT_NE(at35["stht_peak"], at30["stht_peak"]);
  // The first again: from the store, the same answer.
  const auto again = parse(request(backrest_args("30"), 60));
  EXPECT_EQ(again["cached"], true);
  EXPECT_EQ(again["objective"], at30["objective"]);
  EXPECT_EQ(log_lines({"job.start"}).size(), 2u);
}

#ifdef SEATPAN_SCHEMA1_CLIENT_EXE
// A client of schema 1's DesignRequest (none of the appended members: seat_contact, calibration, the
// seat's) sends the integration tests' cheap job: it is answered with the in-process job's numbers
// (bit for bit: its client prints them exactly), and a current client's request of the same contents is
// then answered from the store, so the old request keeps the content key it always had.
TEST_F(ServiceTest, Schema1ClientIsAnsweredAsBefore) {
  start_service({"--workers", "1"});
  const Command old =
      run({SEATPAN_SCHEMA1_CLIENT_EXE, std::to_string(domain()), "schema1-client", "old-1"}, 150);
  ASSERT_EQ(old.exit_code, 0) << old.out;
  const auto j = parse(old);
  EXPECT_EQ(j["status"], 0) << j.dump();  // OK
  EXPECT_EQ(j["cached"], false);
  const app::JobResult local = app::run_job(cheap_spec());
  EXPECT_EQ(j["optimal_angle_deg"].get<double>(), local.optimal_angle_deg);
  EXPECT_EQ(j["objective"].get<double>(), local.objective);
  EXPECT_EQ(j["stht_peak"].get<double>(), local.stht_peak);
  EXPECT_EQ(j["evaluations"].get<std::size_t>(), local.evaluations.size());

  const auto now = parse(
      request({"--model", "lumped7", "--range", "0,40", "--weights", "1,1", "--points", "100", "--json"}));
  ASSERT_EQ(now["status"], "OK") << now.dump();
  EXPECT_EQ(now["cached"], true) << "the old request's contents got another key than the current client's";
  EXPECT_NEAR(now["objective"].get<double>(), local.objective, 1e-12 * std::abs(local.objective));
}
#endif

}  // namespace seatpan::itest
