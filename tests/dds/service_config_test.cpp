// The service's configuration story (service_config.hpp): flag > SEATPAN_* variable > default, each
// setting's origin, the XDG default of the store; and the security profile lookup (security.hpp).
#include "seatpan/dds/service_config.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>

#include "seatpan/dds/security.hpp"

namespace seatpan::dds {
namespace {

// Sets a variable for the scope of one test and restores the previous state.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_.c_str(), old_->c_str(), 1);
    else
      unsetenv(name_.c_str());
  }

 private:
  std::string name_;
  std::optional<std::string> old_;
};

TEST(ServiceConfig, EnvNameFollowsTheFlag) {
  EXPECT_EQ(env_name("--workers"), "SEATPAN_WORKERS");
  EXPECT_EQ(env_name("--max-ids-per-writer"), "SEATPAN_MAX_IDS_PER_WRITER");
  EXPECT_EQ(env_name("--store"), "SEATPAN_STORE");
}

struct Parsed {
  int workers = 4, max_queue = 64;
  double grace = 5;
  nlohmann::json settings;
};

Parsed parse(std::vector<std::string> args) {
  Parsed p;
  CLI::App cli;
  cli.add_option("--workers", p.workers);
  cli.add_option("--max-queue", p.max_queue);
  cli.add_option("--grace", p.grace);
  bind_environment(cli);
  std::vector<const char*> argv = {"test"};
  for (const auto& a : args) argv.push_back(a.c_str());
  cli.parse(static_cast<int>(argv.size()), argv.data());
  p.settings = effective_settings(cli);
  return p;
}

TEST(ServiceConfig, FlagBeatsEnvironmentBeatsDefault) {
  ScopedEnv w("SEATPAN_WORKERS", "3");
  ScopedEnv q("SEATPAN_MAX_QUEUE", "9");
  ScopedEnv g("SEATPAN_GRACE", nullptr);
  const Parsed p = parse({"--max-queue", "7"});
  EXPECT_EQ(p.workers, 3);    // environment over the default 4
  EXPECT_EQ(p.max_queue, 7);  // flag over the environment's 9
  EXPECT_EQ(p.grace, 5);      // nothing given: the default
  EXPECT_EQ(p.settings["workers"], (nlohmann::json{{"value", "3"}, {"from", "env SEATPAN_WORKERS"}}));
  EXPECT_EQ(p.settings["max-queue"], (nlohmann::json{{"value", "7"}, {"from", "flag"}}));
  EXPECT_EQ(p.settings["grace"], (nlohmann::json{{"value", "5"}, {"from", "default"}}));
}

TEST(ServiceConfig, EmptyVariableCountsAsUnset) {
  ScopedEnv w("SEATPAN_WORKERS", "");
  const Parsed p = parse({});
  EXPECT_EQ(p.workers, 4);
  EXPECT_EQ(p.settings["workers"]["from"], "default");
}

TEST(ServiceConfig, BadVariableIsNamedInTheError) {
  ScopedEnv w("SEATPAN_WORKERS", "many");
  int workers = 1;
  CLI::App cli;
  cli.add_option("--workers", workers);
  bind_environment(cli);
  const char* argv[] = {"test"};
  try {
    cli.parse(1, argv);
    FAIL() << "SEATPAN_WORKERS=many was accepted";
  } catch (const CLI::ParseError& e) {
    EXPECT_EQ(environment_origin(cli, e), "SEATPAN_WORKERS=many") << e.what();
  }
}

TEST(ServiceConfig, StoreDefaultsToTheXdgStateDirectory) {
  {
    ScopedEnv s("XDG_STATE_HOME", "/srv/state");
    ScopedEnv h("HOME", "/home/u");
    EXPECT_EQ(default_store_path(), "/srv/state/seatpan/seatpan-results.sqlite");
  }
  {
    ScopedEnv s("XDG_STATE_HOME", nullptr);
    ScopedEnv h("HOME", "/home/u");
    EXPECT_EQ(default_store_path(), "/home/u/.local/state/seatpan/seatpan-results.sqlite");
  }
  {
    ScopedEnv s("XDG_STATE_HOME", "relative/dir");  // invalid by the XDG rule: ignored
    ScopedEnv h("HOME", "/home/u");
    EXPECT_EQ(default_store_path(), "/home/u/.local/state/seatpan/seatpan-results.sqlite");
  }
  {
    ScopedEnv s("XDG_STATE_HOME", nullptr);
    ScopedEnv h("HOME", nullptr);
    EXPECT_EQ(default_store_path(), "");  // never the current directory
  }
}

class SecurityProfile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("seatpan-secprofile-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    for (const char* f : {"identity_ca.pem", "permissions_ca.pem", "governance.p7s", "permissions.p7s",
                          "service_cert.pem", "service_key.pem", "client_cert.pem", "client_key.pem"})
      std::ofstream(dir_ / f) << "x";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(SecurityProfile, FlagBeatsEnvironmentAndNoneMeansUnsecured) {
  ScopedEnv s("SEATPAN_SECURITY", nullptr);
  ScopedEnv i("SEATPAN_IDENTITY", nullptr);
  EXPECT_FALSE(resolve_security(std::nullopt, std::nullopt, "service"));
  const auto by_flag = resolve_security(dir_.string(), std::nullopt, "service");
  ASSERT_TRUE(by_flag);
  EXPECT_EQ(by_flag->dir, dir_.string());
  EXPECT_EQ(by_flag->identity, "service");
  ScopedEnv s2("SEATPAN_SECURITY", "/nonexistent");
  ScopedEnv i2("SEATPAN_IDENTITY", "client");
  EXPECT_EQ(resolve_security(dir_.string(), std::nullopt, "service")->identity, "client");  // env identity
  EXPECT_EQ(resolve_security(dir_.string(), "service", "service")->identity, "service");    // flag wins
  EXPECT_THROW(resolve_security(std::nullopt, std::nullopt, "service"), std::invalid_argument);  // env dir
}

TEST_F(SecurityProfile, MissingFileIsNamed) {
  ScopedEnv s("SEATPAN_SECURITY", nullptr);
  ScopedEnv i("SEATPAN_IDENTITY", nullptr);
  try {
    resolve_security(dir_.string(), "rogue", "client");
    FAIL() << "an identity without certificate was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rogue_cert.pem"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dir_ / "governance.p7s");
  try {
    resolve_security(dir_.string(), std::nullopt, "client");
    FAIL() << "a profile without governance was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("governance.p7s"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_security(std::nullopt, "client", "client"), std::invalid_argument);  // no dir
  {
    ScopedEnv only_identity("SEATPAN_IDENTITY", "client");  // an identity alone is a mistake, not "unsecured"
    EXPECT_THROW(resolve_security(std::nullopt, std::nullopt, "client"), std::invalid_argument);
  }
  EXPECT_THROW(resolve_security(dir_.string(), "../client", "client"), std::invalid_argument);
}

TEST_F(SecurityProfile, ConfigNamesTheProfileFiles) {
  const std::string xml = security_config_xml({dir_.string(), "client"});
  const std::string d = "file:" + dir_.string() + "/";
  for (const std::string f : {"identity_ca.pem</IdentityCA>", "client_cert.pem</IdentityCertificate>",
                              "client_key.pem</PrivateKey>", "permissions_ca.pem</PermissionsCA>",
                              "governance.p7s</Governance>", "permissions.p7s</Permissions>"})
    EXPECT_NE(xml.find(d + f), std::string::npos) << f << " in " << xml;
  for (const char* lib : {"dds_security_auth", "dds_security_ac", "dds_security_crypto"})
    EXPECT_NE(xml.find(lib), std::string::npos) << lib;
}

}  // namespace
}  // namespace seatpan::dds
