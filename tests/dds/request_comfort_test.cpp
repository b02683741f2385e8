// The comfort block of DesignRequest (idl/seatpan.idl): a request without it (today's clients) is
// today's job with today's store key; the excitation travels by value (a psd or time file's contents,
// never its path) and keys the stored result; malformed members are refused by name.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include "seatpan/app/schema.hpp"
#include "seatpan/dds/request_spec.hpp"

namespace {

using seatpan::dds::InvalidRequest;
using seatpan::dds::RequestPolicy;
namespace app = seatpan::app;

app::JobSpec lumped() {
  app::JobSpec s;
  s.model = app::Model::lumped7;
  return s;
}

std::string rejection(const seatpan_DesignRequest& r) {
  try {
    seatpan::dds::spec_from_request(r, RequestPolicy{});
  } catch (const InvalidRequest& e) {
    return e.what();
  }
  return {};
}

struct TempFile {
  std::filesystem::path path;
  TempFile(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() / ("seatpan-request-" + name)) {
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
};

}  // namespace

// A schema-1 request: the members after calibration are zero and empty, as Cyclone hands them to the
// service for a writer that does not know them. The job is the sine without comfort terms, and the store
// key is exactly the one of today's format (so today's stored answers are still found).
TEST(RequestComfort, ARequestWithoutTheBlockIsTodaysJobAndKey) {
  seatpan_DesignRequest r{};
  seatpan::dds::fill_request(r, lumped(), "client-a", "req-1", 1);
  r.weight_head_aw = r.weight_head_vdv = 0.0;
  r.excitation[0] = r.road_class[0] = '\0';
  r.road_speed_kmh = r.time_step_s = 0.0;
  r.excitation_frequency_hz = {};
  r.excitation_values = {};
  const auto s = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(s.vibration.form, "sine");
  EXPECT_EQ(s.weight_head_aw, 0.0);
  EXPECT_EQ(s.weight_head_vdv, 0.0);
  const app::JobSpec d = lumped();
  const std::string today =
      fmt::format("v1;lumped7;-;m50;{:a};{:a};{:a};{:a};{:a};{:a};{:a};{:a};{:a};{};{:a};default;{};r{}", 0.0,
                  0.0, d.angle_min_deg, d.angle_max_deg, d.weight_stht, d.weight_pressure, d.excitation.rms_g,
                  d.excitation.fmin_hz, d.excitation.fmax_hz, d.excitation.points, d.xtol_deg, d.maxeval,
                  app::kResultsRevision);
  EXPECT_EQ(seatpan::dds::content_key(s), today);
}

TEST(RequestComfort, RoadAndWeightsTravelAndKeyTheResult) {
  app::JobSpec s = lumped();
  s.vibration.form = "road:C:60";
  s.weight_head_aw = 2.0;
  seatpan_DesignRequest r{};
  seatpan::dds::fill_request(r, s, "client-a", "req-1", 1);
  EXPECT_STREQ(r.excitation, "road");
  EXPECT_STREQ(r.road_class, "C");
  EXPECT_EQ(r.road_speed_kmh, 60.0);
  const auto back = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(back.vibration.form, "road:C:60");
  EXPECT_EQ(back.weight_head_aw, 2.0);
  const std::string key = seatpan::dds::content_key(back);
  EXPECT_EQ(key, seatpan::dds::content_key(s));
  // Every change of the block is another job.
  for (auto change : {+[](seatpan_DesignRequest& x) { x.road_speed_kmh = 61; },
                      +[](seatpan_DesignRequest& x) { std::strcpy(x.road_class, "D"); },
                      +[](seatpan_DesignRequest& x) { x.weight_head_aw = 1.0; },
                      +[](seatpan_DesignRequest& x) { x.weight_head_vdv = 1.0; }}) {
    auto y = r;
    change(y);
    EXPECT_NE(seatpan::dds::content_key(seatpan::dds::spec_from_request(y, RequestPolicy{})), key);
  }
  // A sine job keys apart from the road job with the same weights, and from the job without them.
  app::JobSpec sine = s;
  sine.vibration.form = "sine";
  EXPECT_NE(seatpan::dds::content_key(sine), key);
  sine.weight_head_aw = 0.0;
  EXPECT_NE(seatpan::dds::content_key(sine), seatpan::dds::content_key(s));
}

TEST(RequestComfort, APsdFileTravelsByValueAndKeysByItsContents) {
  const char* text = "frequency [Hz], psd [(m/s^2)^2/Hz]\n0.5, 0.01\n10, 0.02\n20, 0.01\n";
  const TempFile a("a.csv", text), b("b.csv", text);
  const TempFile c("c.csv", "frequency [Hz], psd [(m/s^2)^2/Hz]\n0.5, 0.01\n10, 0.03\n20, 0.01\n");
  app::JobSpec s = lumped();
  s.weight_head_aw = 1.0;
  s.vibration.form = "psd:" + a.path.string();
  seatpan_DesignRequest plain{};
  EXPECT_THROW(seatpan::dds::fill_request(plain, s, "client-a", "req-1", 1), InvalidRequest);
  const seatpan::dds::RequestSample sample(s, "client-a", "req-1", 1);
  const auto& r = sample.sample();
  EXPECT_STREQ(r.excitation, "psd");
  ASSERT_EQ(r.excitation_frequency_hz._length, 3u);
  EXPECT_EQ(r.excitation_frequency_hz._buffer[1], 10.0);
  EXPECT_EQ(r.excitation_values._buffer[1], 0.02);
  EXPECT_FALSE(r.excitation_values._release);
  const auto back = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(back.vibration.form, "psd");  // no path on the service's side
  ASSERT_TRUE(back.vibration.psd.has_value());
  EXPECT_EQ(back.vibration.psd->density, (std::vector<double>{0.01, 0.02, 0.01}));
  const std::string key = seatpan::dds::content_key(back);
  EXPECT_EQ(key, seatpan::dds::content_key(s));  // the file's key is of its values
  app::JobSpec same = s, other = s;
  same.vibration.form = "psd:" + b.path.string();
  other.vibration.form = "psd:" + c.path.string();
  EXPECT_EQ(seatpan::dds::content_key(same), key);
  EXPECT_NE(seatpan::dds::content_key(other), key);
}

TEST(RequestComfort, ATimeHistoryTravelsByValue) {
  std::string text = "time [s], acceleration [m/s^2]\n";
  for (int i = 0; i < 1500; ++i) text += fmt::format("{:.3f}, {:.6f}\n", i * 1e-3, std::sin(i * 0.03));
  const TempFile f("t.csv", text);
  app::JobSpec s = lumped();
  s.weight_head_vdv = 1.0;
  s.vibration.form = "time:" + f.path.string();
  const seatpan::dds::RequestSample sample(s, "client-a", "req-1", 1);
  EXPECT_STREQ(sample.sample().excitation, "time");
  EXPECT_NEAR(sample.sample().time_step_s, 1e-3, 1e-15);
  EXPECT_EQ(sample.sample().excitation_values._length, 1500u);
  EXPECT_EQ(sample.sample().excitation_frequency_hz._length, 0u);
  const auto back = seatpan::dds::spec_from_request(sample.sample(), RequestPolicy{});
  ASSERT_TRUE(back.vibration.history.has_value());
  EXPECT_EQ(back.vibration.history->acceleration_ms2.size(), 1500u);
  EXPECT_EQ(seatpan::dds::content_key(back), seatpan::dds::content_key(s));
}

TEST(RequestComfort, MalformedMembersAreRefusedByName) {
  app::JobSpec s = lumped();
  s.vibration.form = "road:C:60";
  seatpan_DesignRequest good{};
  seatpan::dds::fill_request(good, s, "client-a", "req-1", 1);
  double two[2] = {1.0, 2.0}, one[1] = {0.1};
  const struct {
    const char* name;
    const char* field;
    std::function<void(seatpan_DesignRequest&)> corrupt;
  } cases[] = {
      {"unknown kind", "excitation", [](auto& r) { std::strcpy(r.excitation, "bumps"); }},
      {"unknown road class", "excitation", [](auto& r) { std::strcpy(r.road_class, "Q"); }},
      {"road too fast", "excitation", [](auto& r) { r.road_speed_kmh = 301; }},
      {"NaN speed", "excitation", [](auto& r) { r.road_speed_kmh = std::nan(""); }},
      {"road class on a sine", "road_class", [](auto& r) { std::strcpy(r.excitation, "sine"); }},
      {"time step on a road", "time_step_s", [](auto& r) { r.time_step_s = 0.001; }},
      {"values on a road", "excitation_values",
       [&](auto& r) {
         r.excitation_values = {1, 1, one, false};
       }},
      {"psd with too few points", "excitation_frequency_hz",
       [&](auto& r) {
         std::strcpy(r.excitation, "psd"), r.road_class[0] = '\0', r.road_speed_kmh = 0;
         r.excitation_frequency_hz = {1, 1, one, false}, r.excitation_values = {1, 1, one, false};
       }},
      {"psd lengths differ", "excitation_values",
       [&](auto& r) {
         std::strcpy(r.excitation, "psd"), r.road_class[0] = '\0', r.road_speed_kmh = 0;
         r.excitation_frequency_hz = {2, 2, two, false}, r.excitation_values = {1, 1, one, false};
       }},
      {"negative weight", "weight_head_aw", [](auto& r) { r.weight_head_aw = -1; }},
      {"unterminated kind", "excitation",
       [](auto& r) { std::memset(r.excitation, 'x', sizeof r.excitation); }},
  };
  EXPECT_EQ(rejection(good), "");
  for (const auto& c : cases) {
    auto r = good;
    c.corrupt(r);
    const std::string msg = rejection(r);
    EXPECT_NE(msg.find(std::string("'") + c.field + "'"), std::string::npos) << c.name << ": " << msg;
  }
}
