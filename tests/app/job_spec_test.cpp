// Validation of job specs and their JSON form: every bad field is rejected with a message naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "job_rejection.hpp"
#include "seatpan/app/job.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/schema.hpp"

using seatpan::app::JobSpec;
namespace app = seatpan::app;

namespace {

using seatpan::app::testing::rejection;

}  // namespace

TEST(JobSpec, DefaultsArePaperCaseAndValid) {
  JobSpec s;
  EXPECT_NO_THROW(seatpan::app::validate(s));
  EXPECT_EQ(s.angle_min_deg, 0.0);
  EXPECT_EQ(s.angle_max_deg, 40.0);
  EXPECT_DOUBLE_EQ(s.excitation.rms_g, 0.1);
  EXPECT_EQ(s.weight_stht, s.weight_pressure);
}

TEST(JobSpec, EachBadFieldIsNamed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;
    void (*mutate)(JobSpec&, double);
  };
  const Case cases[] = {
      // Unknown names cannot reach a JobSpec (typed options): JobSpecJson.UnknownNamesAreNamed.
      {"calibration",
       [](JobSpec& s, double) { s.calibration = app::Calibration::seated, s.model = app::Model::lumped7; }},
      {"calibration",
       [](JobSpec& s, double) {
         s.calibration = app::Calibration::seated, s.seat_contact = app::SeatContact::tissue;
       }},
      {"body_mass_kg", [](JobSpec& s, double) { s.body_mass_kg = 500, s.stature_m = 1.7; }},
      {"stature_m", [](JobSpec& s, double) { s.body_mass_kg = 70, s.stature_m = 3.0; }},
      {"range_deg", [](JobSpec& s, double v) { s.angle_min_deg = v; }},
      {"range_deg", [](JobSpec& s, double) { s.angle_min_deg = 30, s.angle_max_deg = 10; }},
      {"range_deg", [](JobSpec& s, double) { s.angle_max_deg = 60; }},
      {"weights", [](JobSpec& s, double) { s.weight_stht = 0, s.weight_pressure = 0; }},
      {"weights", [](JobSpec& s, double) { s.weight_stht = -1; }},
      {"weights", [](JobSpec& s, double v) { s.weight_pressure = v; }},
      {"excitation.rms_g", [](JobSpec& s, double) { s.excitation.rms_g = 0; }},
      {"excitation.fmin_hz", [](JobSpec& s, double) { s.excitation.fmin_hz = 0.01; }},
      {"excitation.fmax_hz", [](JobSpec& s, double) { s.excitation.fmax_hz = 150; }},
      {"excitation.fmax_hz", [](JobSpec& s, double) { s.excitation.fmin_hz = 10, s.excitation.fmax_hz = 5; }},
      {"excitation.points", [](JobSpec& s, double) { s.excitation.points = 1; }},
      {"xtol_deg", [](JobSpec& s, double) { s.xtol_deg = 0; }},
      {"maxeval", [](JobSpec& s, double) { s.maxeval = 0; }},
      {"algorithm", [](JobSpec& s, double) { s.algorithm = ""; }},
  };
  for (const auto& c : cases) {
    JobSpec s;
    c.mutate(s, nan);
    const auto msg = rejection(s);
    EXPECT_NE(msg.find(c.field), std::string::npos) << "field " << c.field << " -> '" << msg << "'";
  }
}

TEST(JobSpecJson, RoundTripAndUnknownKeys) {
  JobSpec s;
  s.model = app::Model::fe;
  s.angle_min_deg = 5;
  s.angle_max_deg = 30;
  s.weight_stht = 2;
  s.excitation.points = 300;
  s.seat_contact = app::SeatContact::tissue;
  const auto back = seatpan::app::spec_from_json(seatpan::app::to_json(s));
  EXPECT_EQ(back.model, app::Model::fe);
  EXPECT_EQ(back.seat_contact, app::SeatContact::tissue);
  EXPECT_EQ(back.angle_min_deg, 5);
  EXPECT_EQ(back.angle_max_deg, 30);
  EXPECT_EQ(back.weight_stht, 2);
  EXPECT_EQ(back.excitation.points, 300);

  EXPECT_THROW(seatpan::app::spec_from_json({{"colour", "red"}}), std::invalid_argument);
  EXPECT_THROW(seatpan::app::spec_from_json({{"weights", {1}}}), std::invalid_argument);
  EXPECT_THROW(seatpan::app::spec_from_json({{"maxeval", 2.5}}), std::invalid_argument);
  EXPECT_THROW(seatpan::app::spec_from_json({{"excitation", {{"rms", 1}}}}), std::invalid_argument);
  EXPECT_THROW(seatpan::app::spec_from_json(nlohmann::json::array()), std::invalid_argument);
}

TEST(JobSpecJson, IntegersBeyondIntAreRefusedAsWrittenNotWrapped) {
  // get<int>() wraps 2^32 + 100 to 100 (a valid points value), and get<int64_t>() wraps 2^64 - 1 to -1:
  // every such number is refused, naming the field and quoting the number the file holds.
  const auto refusal = [](const char* text) {
    try {
      seatpan::app::spec_from_json(nlohmann::json::parse(text));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  for (const char* big : {"4294967396", "18446744073709551615", "9223372036854775807", "-4294967196",
                          "-9223372036854775808", "2147483648"}) {
    const std::string points = refusal((std::string(R"({"excitation": {"points": )") + big + "}}").c_str());
    EXPECT_NE(points.find("invalid field 'points'"), std::string::npos) << big << ": " << points;
    EXPECT_NE(points.find(std::string("(got ") + big + ")"), std::string::npos) << big << ": " << points;
    const std::string maxeval = refusal((std::string(R"({"maxeval": )") + big + "}").c_str());
    EXPECT_NE(maxeval.find("invalid field 'maxeval'"), std::string::npos) << big << ": " << maxeval;
    EXPECT_NE(maxeval.find(std::string("(got ") + big + ")"), std::string::npos) << big << ": " << maxeval;
  }
  // Beyond uint64 nlohmann reads a float: not an integer.
  EXPECT_NE(refusal(R"({"maxeval": 18446744073709551616})").find("must be an integer"), std::string::npos);
  // The limits themselves still hold for values that fit.
  EXPECT_EQ(refusal(R"({"maxeval": 500})"), "accepted");
  EXPECT_NE(refusal(R"({"maxeval": 501})").find("invalid field 'maxeval'"), std::string::npos);
}
