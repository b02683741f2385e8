// DDS Security over loopback (scripts/dds-security, --security): what a secured service answers and what
// it refuses. Every test makes a fresh development profile with the script in its scratch folder, so no
// private key is committed. What the peers see is what Cyclone's plugins do (docs/deploy.md, "DDS
// Security"): an unauthenticated or foreign participant is never matched, an endpoint the permissions do
// not grant cannot be created, and a document whose signature does not verify stops the participant.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "seatpan/dds/client.hpp"
#include "seatpan/dds/domain.hpp"
#include "seatpan/dds/qos_profiles.hpp"
#include "seatpan/dds/security.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {
namespace {

class SecurityTest : public ServiceTest {
 protected:
  void SetUp() override {
    ServiceTest::SetUp();
    profile_ = (dir_ / "profile").string();
    const pid_t pid = fork();
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      dup2(null, 1);
      execl(SEATPAN_SECURITY_SCRIPT, SEATPAN_SECURITY_SCRIPT, "--days", "2", profile_.c_str(), nullptr);
      _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "scripts/dds-security failed";
  }
  // --model lumped7 over the paper's range: a cheap job.
  std::vector<std::string> job(std::vector<std::string> more) const {
    std::vector<std::string> a = {"--model", "lumped7", "--range", "0,40", "--weights", "1,1", "--json"};
    a.insert(a.end(), more.begin(), more.end());
    return a;
  }
  // A copy of the profile whose permissions.p7s grants the client DesignResult too, without a new
  // signature (what someone with the file but not the permissions CA's key can do).
  std::string tampered_profile() const {
    const auto to = dir_ / "tampered";
    std::filesystem::copy(profile_, to, std::filesystem::copy_options::recursive);
    std::ifstream in(to / "permissions.p7s");
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const std::string grant = "<publish><topics><topic>seatpan_DesignRequest</topic></topics>";
    const auto at = s.find(grant);
    EXPECT_NE(at, std::string::npos) << "the client's grant is not in permissions.p7s";
    if (at != std::string::npos)
      s.replace(at, grant.size(),
                "<publish><topics><topic>seatpan_DesignRequest</topic><topic>seatpan_DesignResult</topic>"
                "</topics>");
    std::ofstream(to / "permissions.p7s") << s;
    return to.string();
  }
  std::string profile_;
};

nlohmann::json parse(const Command& c) {
  try {
    return nlohmann::json::parse(c.out);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json::object();
  }
}

TEST_F(SecurityTest, SecuredClientGetsItsAnswerFromSecuredService) {
  start_service({"--security", profile_});
  ASSERT_FALSE(HasFatalFailure());
  ASSERT_EQ(log_lines({"\"event\":\"config\"", "\"security\":\"" + profile_ + " as service\""}).size(), 1u);
  const Command c = request(job({"--security", profile_, "--request-id", "secured-1"}));
  ASSERT_EQ(c.exit_code, 0) << c.out;
  const auto j = parse(c);
  EXPECT_EQ(j.value("status", ""), "OK") << c.out;
  EXPECT_EQ(j.value("request_id", ""), "secured-1");
  EXPECT_EQ(j.value("service_id", ""), "itest-1");
  EXPECT_EQ(log_lines({"\"event\":\"job.end\"", "secured-1"}).size(), 1u);
}

TEST_F(SecurityTest, UnauthenticatedParticipantNeitherReadsResultsNorInjectsRequests) {
  start_service({"--security", profile_});
  ASSERT_FALSE(HasFatalFailure());
  // An eavesdropper without DDS Security, under the victim's client id, publishing a request of its own.
  dds::Client eve(domain(), "victim");
  eve.publish(cheap_spec(), "eve-1");
  // The victim, secured, is answered meanwhile (the control: results are published on this domain).
  const Command victim =
      request(job({"--security", profile_, "--client-id", "victim", "--request-id", "v-1"}));
  ASSERT_EQ(victim.exit_code, 0) << victim.out;
  EXPECT_EQ(parse(victim).value("status", ""), "OK");
  EXPECT_FALSE(eve.await("v-1", std::chrono::seconds(3))) << "an unauthenticated reader got the result";
  EXPECT_FALSE(eve.service_matched());
  EXPECT_TRUE(eve.statuses().empty()) << "an unauthenticated reader saw the ServiceStatus";
  EXPECT_FALSE(eve.await("eve-1", std::chrono::seconds(1)));
  EXPECT_EQ(log_lines({"v-1"}).size() > 0, true);  // the log names the requests it received...
  EXPECT_TRUE(log_lines({"eve-1"}).empty());       // ...and eve's never reached the service
  // The same through seatpan-request without --security: no service is ever matched (exit 8).
  const Command plain = request(job({"--request-id", "plain-1", "--match-timeout", "4"}));
  EXPECT_EQ(plain.exit_code, 8) << plain.out;
  EXPECT_TRUE(log_lines({"plain-1"}).empty());
}

TEST_F(SecurityTest, ForeignIdentityIsNotMatched) {
  start_service({"--security", profile_});
  ASSERT_FALSE(HasFatalFailure());
  // profile/rogue: a complete profile of another CA that grants its "client" everything. Its participant
  // exists (exit 8, not 1) but the service's authentication rejects the handshake: no match.
  const Command rogue =
      request(job({"--security", profile_ + "/rogue", "--request-id", "rogue-1", "--match-timeout", "5"}));
  EXPECT_EQ(rogue.exit_code, 8) << rogue.out;
  EXPECT_TRUE(log_lines({"rogue-1"}).empty());
  // The genuine client is still served.
  EXPECT_EQ(request(job({"--security", profile_})).exit_code, 0);
}

// The permissions are checked where an endpoint is created: a client identity gets no writer for the
// service's topics (nor a reader for other clients' requests), a service identity no request writer.
TEST_F(SecurityTest, EachIdentityGetsOnlyItsGrantedEndpoints) {
  {
    const dds::Domain client(domain(), dds::resolve_security(profile_, "client", "client"));
    const dds_entity_t pp = client.participant.get();
    for (const auto& topic : {&client.result_topic, &client.progress_topic, &client.status_topic})
      EXPECT_EQ(dds_create_writer(pp, topic->get(), nullptr, nullptr), DDS_RETCODE_NOT_ALLOWED_BY_SECURITY);
    EXPECT_EQ(dds_create_reader(pp, client.request_topic.get(), nullptr, nullptr),
              DDS_RETCODE_NOT_ALLOWED_BY_SECURITY);
    EXPECT_GT(dds_create_writer(pp, client.request_topic.get(), nullptr, nullptr), 0);  // granted
    EXPECT_GT(dds_create_reader(pp, client.result_topic.get(), nullptr, nullptr), 0);   // granted
    // An unsecured participant here would silently join with the client's identity: refused.
    EXPECT_THROW(dds::Domain(static_cast<dds_domainid_t>(domain())), std::invalid_argument);
  }
  {
    // One security configuration per domain id and process: the service identity on the next id.
    const dds::Domain service(domain() + 1, dds::resolve_security(profile_, "service", "service"));
    const dds_entity_t pp = service.participant.get();
    EXPECT_EQ(dds_create_writer(pp, service.request_topic.get(), nullptr, nullptr),
              DDS_RETCODE_NOT_ALLOWED_BY_SECURITY);
    EXPECT_GT(dds_create_writer(pp, service.result_topic.get(), nullptr, nullptr), 0);  // granted
  }
}

// A genuine client certificate with permissions it wrote itself (granting everything, signed by a CA it
// trusts, here profile/rogue's): its own plugins let it create a DesignResult writer, but the peers check
// its permissions against the genuine permissions CA and never match it.
TEST_F(SecurityTest, ClientWithSelfMadePermissionsIsNotMatched) {
  start_service({"--security", profile_});
  ASSERT_FALSE(HasFatalFailure());
  const auto forged = dir_ / "forged";
  std::filesystem::copy(profile_, forged, std::filesystem::copy_options::recursive);
  for (const char* f : {"permissions_ca.pem", "governance.p7s", "permissions.p7s"})
    std::filesystem::copy_file(std::filesystem::path(profile_) / "rogue" / f, forged / f,
                               std::filesystem::copy_options::overwrite_existing);
  // A genuine client waiting for a result: a reader of DesignResult on the domain.
  auto victim = std::async(std::launch::async, [&] {
    return request({"--security", profile_, "--client-id", "victim", "--await", "v-1", "--timeout", "10"},
                   30);
  });
  const dds::Domain d(static_cast<dds_domainid_t>(domain()),
                      dds::resolve_security(forged.string(), "client", "client"));
  const dds_entity_t pp = d.participant.get();
  // The QoS of the genuine endpoints, so that only security can stand in the way of a match.
  dds::Qos result_qos, request_qos, status_qos;
  dds::set_result_qos(result_qos.get());
  dds::set_request_qos(request_qos.get());
  dds::set_status_qos(status_qos.get());
  const dds_entity_t results = dds_create_writer(pp, d.result_topic.get(), result_qos.get(), nullptr);
  const dds_entity_t requests = dds_create_writer(pp, d.request_topic.get(), request_qos.get(), nullptr);
  const dds_entity_t statuses = dds_create_reader(pp, d.status_topic.get(), status_qos.get(), nullptr);
  ASSERT_GT(results, 0) << "the self-made grant should allow the writer locally";
  ASSERT_GT(requests, 0);
  ASSERT_GT(statuses, 0);
  std::this_thread::sleep_for(std::chrono::seconds(6));  // discovery and handshakes take well under 2 s
  dds_publication_matched_status_t pub{};
  ASSERT_EQ(dds_get_publication_matched_status(results, &pub), DDS_RETCODE_OK);
  EXPECT_EQ(pub.total_count, 0u) << "a DesignResult writer of a forged grant matched a genuine client";
  ASSERT_EQ(dds_get_publication_matched_status(requests, &pub), DDS_RETCODE_OK);
  EXPECT_EQ(pub.total_count, 0u) << "a DesignRequest writer of a forged grant matched the service";
  dds_subscription_matched_status_t sub{};
  ASSERT_EQ(dds_get_subscription_matched_status(statuses, &sub), DDS_RETCODE_OK);
  EXPECT_EQ(sub.total_count, 0u) << "a reader of a forged grant matched the service's status writer";
  EXPECT_NE(victim.get().exit_code, 0);  // the victim received nothing
  // Control: the genuine client is served by the same service meanwhile.
  EXPECT_EQ(request(job({"--security", profile_})).exit_code, 0);
}

TEST_F(SecurityTest, TamperedPermissionsAreRefused) {
  const std::string tampered = tampered_profile();
  ASSERT_FALSE(HasFailure());
  // The service refuses to start, saying why; Cyclone's log names the failed signature check.
  EXPECT_EQ(run_service_to_exit({"--security", tampered}, std::chrono::seconds(20)), 1);
  EXPECT_EQ(
      log_lines({"\"event\":\"fatal\"", "DDS Security refused the participant of identity 'service'"}).size(),
      1u);
  EXPECT_FALSE(log_lines({"validating local permissions"}).empty());
  EXPECT_TRUE(log_lines({"\"event\":\"ready\""}).empty());
  // So does a client.
  EXPECT_EQ(request(job({"--security", tampered, "--match-timeout", "3"})).exit_code, 1);
}

TEST_F(SecurityTest, MissingProfileIsRefusedAtStart) {
  EXPECT_EQ(run_service_to_exit({"--security", (dir_ / "nowhere").string()}, std::chrono::seconds(10)), 1);
  EXPECT_EQ(log_lines({"\"event\":\"fatal\"", "is not a directory"}).size(), 1u);
  EXPECT_EQ(request(job({"--security", profile_, "--identity", "nobody"})).exit_code, 2);
}

}  // namespace
}  // namespace seatpan::itest
