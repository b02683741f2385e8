// The job's vibration (the schema row "excitation") and the comfort weights: the forms accepted, every
// refusal naming the field with the reason (FILE:LINE for a file), the job file's form, and the canonical
// key the result store uses (of the values, not of a path).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "job_rejection.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/schema.hpp"
#include "seatpan/app/vibration.hpp"

namespace app = seatpan::app;
using app::JobSpec;

namespace {

using app::testing::rejection;

JobSpec with(const std::string& form) {
  JobSpec s;
  s.vibration.form = form;
  return s;
}

// A file in the test's temporary directory, removed at the end of the test.
struct TempFile {
  std::filesystem::path path;
  TempFile(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() / ("seatpan-vibration-" + name)) {
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
  std::string str() const { return path.string(); }
};

const char* kFlatPsd = "frequency [Hz], psd [(m/s^2)^2/Hz]\n0.5, 0.01\n20, 0.01\n";

}  // namespace

TEST(JobSchemaVibration, TheFormsAreAccepted) {
  const TempFile psd("flat.csv", kFlatPsd);
  std::string history = "time [s], acceleration [m/s^2]\n";
  for (int i = 0; i < 2000; ++i) history += std::to_string(i * 1e-3) + ", 0.1\n";
  const TempFile time("steady.csv", history);
  for (const std::string& form :
       std::vector<std::string>{"sine", "road:A:30", "road:c:60", "road:E:300", "road:B:5",
                                "psd:" + psd.str(), "time:" + time.str()})
    EXPECT_EQ(rejection(with(form)), "") << form;
  EXPECT_EQ(app::where("excitation"), "excitation.input, --excitation");
}

TEST(JobSchemaVibration, EveryBadFormIsRefusedNamingTheFieldAndTheReason) {
  const TempFile negative("negative.csv", "frequency [Hz], psd [(m/s^2)^2/Hz]\n1, 0.1\n2, -0.1\n");
  const TempFile unsorted("unsorted.csv", "frequency [Hz], psd [(m/s^2)^2/Hz]\n2, 0.1\n1, 0.1\n");
  const TempFile nan_value("nan.csv", "frequency [Hz], psd [(m/s^2)^2/Hz]\n1, nan\n2, 0.1\n");
  const TempFile units("units.csv", "frequency [Hz], psd [m/s^2]\n1, 0.1\n2, 0.1\n");
  const TempFile high("high.csv", "frequency [Hz], psd [(m/s^2)^2/Hz]\n30, 0.1\n40, 0.1\n");
  const TempFile short_time("short.csv", "time [s], acceleration [m/s^2]\n0, 0\n0.25, 0.1\n0.5, 0\n");
  const struct {
    std::string form, reason;
  } cases[] = {
      {"", "is not one of"},
      {"bumpy", "is not one of sine | psd:FILE.csv"},
      {"road", "is not one of"},
      {"road:F:60", "A, B, C, D, E"},
      {"road:C", "is not one of"},
      {"road:C:0", "(0, 300]"},
      {"road:C:300.5", "(0, 300]"},
      {"road:C:-10", "(0, 300]"},
      {"road:C:fast", "(0, 300]"},
      {"road:C:nan", "(0, 300]"},
      {"psd", "needs its values"},
      {"time", "needs its values"},
      {"psd:/nonexistent/psd.csv", "/nonexistent/psd.csv: cannot open"},
      {"psd:" + negative.str(), negative.str() + ":3: PSD -0.1 is negative"},
      {"psd:" + unsorted.str(), unsorted.str() + ":3:"},
      {"psd:" + nan_value.str(), nan_value.str() + ":2:"},
      {"psd:" + units.str(), units.str() + ":1: unit"},
      {"psd:" + high.str(), "no frequency in the band 0.5-20 Hz"},
      {"road:B:0.5", "no frequency in the band 0.5-20 Hz"},  // 0.4 Hz at most at 0.5 km/h
      {"time:" + short_time.str(), short_time.str() + ": too short"},
  };
  for (const auto& c : cases) {
    const std::string msg = rejection(with(c.form));
    EXPECT_NE(msg.find("invalid field 'excitation' (excitation.input, --excitation)"), std::string::npos)
        << c.form << ": " << msg;
    EXPECT_NE(msg.find(c.reason), std::string::npos) << c.form << ": " << msg;
  }
}

TEST(JobSchemaVibration, CarriedValuesAreCheckedLikeAFile) {
  JobSpec s = with("psd");
  s.vibration.psd = seatpan::comfort::Psd{{1.0, 2.0}, {0.1, -0.1}};
  EXPECT_NE(rejection(s).find("'excitation'"), std::string::npos) << rejection(s);
  s.vibration.psd = seatpan::comfort::Psd{{1.0, 2.0}, {0.1, 0.1}};
  EXPECT_EQ(rejection(s), "");
  s = with("time");
  s.vibration.history = seatpan::comfort::TimeHistory{1e-3, std::vector<double>(500, 0.1)};  // 0.5 s
  EXPECT_NE(rejection(s).find("too short"), std::string::npos) << rejection(s);
  s.vibration.history = seatpan::comfort::TimeHistory{1e-3, std::vector<double>(1000, 0.1)};
  EXPECT_EQ(rejection(s), "");
}

TEST(JobSchemaVibration, AComfortWeightAloneIsAnObjective) {
  JobSpec s;
  s.weight_stht = s.weight_pressure = 0.0;
  EXPECT_NE(rejection(s).find("must not all be zero"), std::string::npos) << rejection(s);
  s.weight_head_vdv = 1.0;
  EXPECT_EQ(rejection(s), "");
  s.weight_head_vdv = 0.0, s.weight_head_aw = 1.0;
  EXPECT_EQ(rejection(s), "");
}

TEST(JobSchemaVibration, JobFileCarriesTheExcitationAndTheComfortWeights) {
  const auto j = nlohmann::json::parse(
      R"({"model": "lumped7", "excitation": {"input": "road:B:80", "rms_g": 0.2},
          "weight_head_aw": 2.5, "weight_head_vdv": 0.5})");
  const JobSpec s = app::spec_from_json(j);
  EXPECT_EQ(s.vibration.form, "road:B:80");
  EXPECT_EQ(s.excitation.rms_g, 0.2);
  EXPECT_EQ(s.weight_head_aw, 2.5);
  EXPECT_EQ(s.weight_head_vdv, 0.5);
  EXPECT_EQ(app::to_json(s)["excitation"]["input"], "road:B:80");
  EXPECT_EQ(app::to_json(app::spec_from_json(app::to_json(s))), app::to_json(s));
  // Today's job files (no input, no comfort weights) read as the sine without comfort terms.
  const JobSpec old = app::spec_from_json(nlohmann::json::parse(R"({"model": "kim4", "weights": [1, 2]})"));
  EXPECT_EQ(old.vibration.form, "sine");
  EXPECT_EQ(old.weight_head_aw, 0.0);
  EXPECT_EQ(old.weight_head_vdv, 0.0);
  try {
    app::spec_from_json(nlohmann::json::parse(R"({"excitation": {"input": "road:Z:80"}})"));
    FAIL() << "road class Z accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'excitation'"), std::string::npos) << e.what();
  }
}

TEST(JobSchemaVibration, TheKeyIsOfTheValuesNotOfThePath) {
  const TempFile a("a.csv", kFlatPsd), b("b.csv", kFlatPsd);
  const TempFile other("c.csv", "frequency [Hz], psd [(m/s^2)^2/Hz]\n0.5, 0.01\n20, 0.0100000001\n");
  const std::string ka = app::vibration_key(with("psd:" + a.str()));
  EXPECT_EQ(ka, app::vibration_key(with("psd:" + b.str())));      // the same contents elsewhere
  EXPECT_NE(ka, app::vibration_key(with("psd:" + other.str())));  // one value differs
  JobSpec carried = with("psd");
  carried.vibration.psd = seatpan::comfort::Psd{{0.5, 20.0}, {0.01, 0.01}};
  EXPECT_EQ(ka, app::vibration_key(carried));  // what a DDS request carries by value
  EXPECT_EQ(app::vibration_key(with("road:c:60")), app::vibration_key(with("road:C:60.0")));
  EXPECT_NE(app::vibration_key(with("road:C:60")), app::vibration_key(with("road:C:61")));
  EXPECT_NE(app::vibration_key(with("road:C:60")), app::vibration_key(with("road:D:60")));
  EXPECT_EQ(app::vibration_key(with("sine")), "sine");
}

// The values travel in the job's JSON too: the service stores a DDS request's pending job in this form.
TEST(JobSchemaVibration, ValuesRoundTripThroughTheJobJson) {
  JobSpec s = with("psd");
  s.weight_head_aw = 1.0;
  s.vibration.psd = seatpan::comfort::Psd{{0.5, 10.0, 20.0}, {0.01, 0.02, 0.01}};
  const auto j = app::to_json(s);
  EXPECT_EQ(j["excitation"]["values"]["psd"], nlohmann::json({0.01, 0.02, 0.01}));
  const JobSpec back = app::spec_from_json(j);
  ASSERT_TRUE(back.vibration.psd.has_value());
  EXPECT_EQ(back.vibration.psd->frequency_hz, s.vibration.psd->frequency_hz);
  EXPECT_EQ(app::vibration_key(back), app::vibration_key(s));
  JobSpec t = with("time");
  t.vibration.history = seatpan::comfort::TimeHistory{1e-3, std::vector<double>(1200, 0.2)};
  const JobSpec tb = app::spec_from_json(app::to_json(t));
  ASSERT_TRUE(tb.vibration.history.has_value());
  EXPECT_EQ(tb.vibration.history->dt_s, 1e-3);
  EXPECT_EQ(tb.vibration.history->acceleration_ms2.size(), 1200u);
  // Values that do not match the form, or are malformed, are refused naming the field.
  for (const char* bad :
       {R"({"excitation": {"values": {"frequency_hz": [1, 2], "psd": [0.1, 0.1]}}})",
        R"({"excitation": {"input": "psd", "values": {"frequency_hz": [1, 2]}}})",
        R"({"excitation": {"input": "psd", "values": {"frequency_hz": [1, "x"], "psd": [1, 1]}}})"}) {
    try {
      app::spec_from_json(nlohmann::json::parse(bad));
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'excitation'"), std::string::npos) << e.what();
    }
  }
}
