// seatpan-service's configuration story as a user meets it: flag > SEATPAN_* variable > default for every
// setting, one start-up line with each effective setting and its origin, the default store in the XDG
// state directory (never the current directory). The ready line shows what the service really uses.
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "service_fixture.hpp"

namespace seatpan::itest {
namespace {

class ConfigTest : public ServiceTest {
 protected:
  void TearDown() override {
    for (const char* v : {"SEATPAN_WORKERS", "SEATPAN_MAX_QUEUE", "SEATPAN_DOMAIN", "XDG_STATE_HOME"})
      unsetenv(v);
    if (home_) setenv("HOME", home_->c_str(), 1);
    ServiceTest::TearDown();
  }
  nlohmann::json line(const std::string& event) const {
    const auto lines = log_lines({"\"event\":\"" + event + "\""});
    return lines.size() == 1 ? nlohmann::json::parse(lines[0]) : nlohmann::json();
  }
  void set_home(const std::string& home) {
    if (const char* h = std::getenv("HOME")) home_ = h;
    setenv("HOME", home.c_str(), 1);
  }
  std::optional<std::string> home_;
};

TEST_F(ConfigTest, FlagBeatsEnvironmentBeatsDefault) {
  setenv("SEATPAN_WORKERS", "3", 1);
  setenv("SEATPAN_MAX_QUEUE", "9", 1);
  setenv("SEATPAN_DOMAIN", std::to_string(domain() + 1).c_str(), 1);  // the fixture's --domain wins
  start_service({"--max-queue", "7"});
  ASSERT_FALSE(HasFatalFailure());
  const auto config = line("config");
  ASSERT_TRUE(config.is_object()) << "no single config line";
  const auto& s = config["settings"];
  EXPECT_EQ(s["workers"], (nlohmann::json{{"value", "3"}, {"from", "env SEATPAN_WORKERS"}}));
  EXPECT_EQ(s["max-queue"], (nlohmann::json{{"value", "7"}, {"from", "flag"}}));
  EXPECT_EQ(s["grace"], (nlohmann::json{{"value", "5"}, {"from", "default"}}));
  EXPECT_EQ(s["domain"]["from"], "flag");
  EXPECT_EQ(config["domain"], domain());
  EXPECT_EQ(config["security"], "off");
  const auto ready = line("ready");
  EXPECT_EQ(ready["workers"], 3);
  EXPECT_EQ(ready["max_queue"], 7);
}

TEST_F(ConfigTest, StoreDefaultsToTheStateDirectory) {
  pass_store_ = false;
  const auto state = dir_ / "state";
  setenv("XDG_STATE_HOME", state.c_str(), 1);
  start_service();
  ASSERT_FALSE(HasFatalFailure());
  const auto expected = state / "seatpan" / "seatpan-results.sqlite";
  EXPECT_EQ(line("config")["settings"]["store"],
            (nlohmann::json{{"value", expected.string()}, {"from", "default"}}));
  EXPECT_EQ(line("ready")["store"], expected.string());
  EXPECT_TRUE(std::filesystem::exists(expected));
  kill_service(SIGTERM);
  EXPECT_EQ(wait_service(std::chrono::seconds(15)), 0);

  // Without XDG_STATE_HOME: ~/.local/state.
  unsetenv("XDG_STATE_HOME");
  set_home((dir_ / "home").string());
  start_service();
  ASSERT_FALSE(HasFatalFailure());
  const auto in_home = dir_ / "home" / ".local" / "state" / "seatpan" / "seatpan-results.sqlite";
  EXPECT_EQ(line("ready")["store"], in_home.string());
  EXPECT_TRUE(std::filesystem::exists(in_home));
}

TEST_F(ConfigTest, BadEnvironmentValueIsAUsageErrorNamingTheVariable) {
  setenv("SEATPAN_WORKERS", "0", 1);
  EXPECT_EQ(run_service_to_exit({}, std::chrono::seconds(10)), 2);
  EXPECT_EQ(log_lines({"SEATPAN_WORKERS=0"}).size(), 1u);
}

}  // namespace
}  // namespace seatpan::itest
