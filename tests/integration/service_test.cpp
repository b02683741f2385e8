// Request/reply behaviour of seatpan-service as a separate process over loopback DDS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <limits>
#include <nlohmann/json.hpp>

#include "seatpan/dds/client.hpp"
#include "seatpan/dds/request_spec.hpp"
#include "service_fixture.hpp"

namespace seatpan::itest {

namespace {

using namespace std::chrono_literals;

nlohmann::json parse(const Command& c) {
  try {
    return nlohmann::json::parse(c.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "seatpan-request printed no JSON (exit " << c.exit_code << "): '" << c.out << "'";
    return nlohmann::json::object();
  }
}

}  // namespace

// Reference: the in-process job (what `seatpan optimize` runs) for the same inputs; the DDS path must
// not change a single number, so angles are compared to 1e-9 and evaluations one by one.
TEST_F(ServiceTest, HappyPathEqualsInProcessJob) {
  start_service({"--workers", "2"});
  const Command c = request({"--model", "lumped7", "--range", "0,40", "--weights", "1,1", "--json"});
  ASSERT_EQ(c.exit_code, 0) << c.out;
  const auto j = parse(c);
  app::JobSpec spec;  // seatpan-request's defaults plus the flags above
  spec.model = app::Model::lumped7;
  const app::JobResult local = app::run_job(spec);
  EXPECT_EQ(j["status"], "OK");
  EXPECT_NEAR(j["optimal_angle_deg"].get<double>(), local.optimal_angle_deg, 1e-9);
  EXPECT_NEAR(j["objective"].get<double>(), local.objective, 1e-9);
  ASSERT_EQ(j["evaluations"].size(), local.evaluations.size());
  for (std::size_t i = 0; i < local.evaluations.size(); ++i) {
    EXPECT_NEAR(j["evaluations"][i]["angle_deg"].get<double>(), local.evaluations[i].angle_deg, 1e-9) << i;
    EXPECT_NEAR(j["evaluations"][i]["objective"].get<double>(), local.evaluations[i].objective, 1e-9) << i;
  }
  EXPECT_EQ(j["cached"], false);
}

// The calibration travels over DDS like the other fields: the same FE job in-process gives the same answer.
TEST_F(ServiceTest, SeatedCalibrationEqualsInProcessJob) {
  start_service({"--workers", "1"});
  const Command c = request({"--model", "fe", "--mesh", "coarse", "--calibration", "seated", "--range",
                             "0,40", "--weights", "1,1", "--maxeval", "8", "--json"});
  ASSERT_EQ(c.exit_code, 0) << c.out;
  const auto j = parse(c);
  app::JobSpec spec;
  spec.model = app::Model::fe;
  spec.mesh = app::Mesh::coarse;
  spec.calibration = app::Calibration::seated;
  spec.maxeval = 8;
  const app::JobResult local = app::run_job(spec);
  EXPECT_EQ(j["status"], "OK");
  EXPECT_NEAR(j["optimal_angle_deg"].get<double>(), local.optimal_angle_deg, 1e-9);
  EXPECT_NEAR(j["objective"].get<double>(), local.objective, 1e-9);
  EXPECT_EQ(j["evaluations"].size(), local.evaluations.size());
}

// ≥ 15 malformed requests, published as raw wire samples (so NaN, Inf and unterminated strings reach
// the service); each must be answered INVALID_REQUEST with the field named, and the service must then
// still answer a good request.
TEST_F(ServiceTest, MalformedRequestsAreAnsweredNamingTheField) {
  start_service({"--allowed-mesh", "coarse,default"});
  dds::Client client(domain(), "bad-input");
  struct Case {
    const char* field;
    std::function<void(seatpan_DesignRequest&)> corrupt;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<Case> cases = {
      {"schema_version", [](auto& r) { r.schema_version = 7; }},
      {"model", [](auto& r) { std::strcpy(r.model, "fem"); }},
      {"model", [](auto& r) { r.model[0] = '\0'; }},
      {"mesh", [](auto& r) { std::strcpy(r.mesh, "fine"); }},  // valid level, not allowed by this service
      {"mesh", [](auto& r) { std::strcpy(r.mesh, "huge"); }},
      {"occupant", [](auto& r) { std::strcpy(r.occupant, "child"); }},
      {"seat_contact", [](auto& r) { std::strcpy(r.seat_contact, "foam"); }},
      {"calibration", [](auto& r) { std::strcpy(r.calibration, "standing"); }},
      {"body_mass_kg", [&](auto& r) { r.body_mass_kg = inf; }},
      {"stature_m", [](auto& r) { r.body_mass_kg = 70; }},
      {"angle_min_deg", [&](auto& r) { r.angle_min_deg = nan; }},
      {"angle_max_deg", [](auto& r) { r.angle_max_deg = 90; }},
      {"angle_max_deg", [](auto& r) { r.angle_min_deg = 20, r.angle_max_deg = 10; }},
      {"weight_stht", [](auto& r) { r.weight_stht = 0, r.weight_pressure = 0; }},
      {"weight_pressure", [&](auto& r) { r.weight_pressure = -inf; }},
      {"rms_g", [&](auto& r) { r.rms_g = nan; }},
      {"fmin_hz", [](auto& r) { r.fmin_hz = 0.01; }},
      {"fmax_hz", [](auto& r) { r.fmax_hz = 1000; }},
      {"points", [](auto& r) { r.points = 100000; }},
      {"algorithm", [](auto& r) { std::strcpy(r.algorithm, "LD_MMA"); }},
      {"xtol_deg", [](auto& r) { r.xtol_deg = -1; }},
      {"maxeval", [](auto& r) { r.maxeval = 1000000; }},
      {"request_id", [](auto& r) { std::strcpy(r.request_id, "has space"); }},
  };
  ASSERT_GE(cases.size(), 15u);
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    seatpan_DesignRequest r{};
    ids.push_back("bad-" + std::to_string(i));
    dds::fill_request(r, cheap_spec(), client.client_id(), ids.back(), i + 1);
    cases[i].corrupt(r);
    client.publish_raw(r);
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string id = std::strcmp(cases[i].field, "request_id") == 0 ? "has space" : ids[i];
    const auto got = client.await(id, 20s);
    ASSERT_TRUE(got) << "no answer to malformed case " << i << " (" << cases[i].field << ")";
    EXPECT_EQ(got->answer.status, seatpan_INVALID_REQUEST) << i;
    EXPECT_NE(got->answer.message.find(std::string("'") + cases[i].field + "'"), std::string::npos)
        << "case " << i << " message does not name '" << cases[i].field << "': " << got->answer.message;
  }
  const std::string good = client.publish(cheap_spec());
  const auto ok = client.await(good, 30s);
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->answer.status, seatpan_OK) << ok->answer.message;
}

// 8 requests from 8 seatpan-request processes at once: each gets its own answer, and the service
// publishes exactly one result per request id.
TEST_F(ServiceTest, ConcurrentClientsEachGetTheirOwnAnswerOnce) {
  start_service({"--workers", "2"});
  constexpr int kClients = 8;
  std::vector<std::future<Command>> runs;
  for (int i = 0; i < kClients; ++i)
    runs.push_back(std::async(std::launch::async, [this, i] {
      return request({"--model", "lumped7", "--range", "0," + std::to_string(20 + i), "--request-id",
                      "conc-" + std::to_string(i), "--json"});
    }));
  for (int i = 0; i < kClients; ++i) {
    const Command c = runs[i].get();
    EXPECT_EQ(c.exit_code, 0) << c.out;
    const auto j = parse(c);
    EXPECT_EQ(j["request_id"], "conc-" + std::to_string(i));
    EXPECT_EQ(j["status"], "OK");
    EXPECT_LE(j["optimal_angle_deg"].get<double>(), 20 + i + 1e-9);
  }
  for (int i = 0; i < kClients; ++i)
    EXPECT_EQ(log_lines({"result.published", "\"conc-" + std::to_string(i) + "\""}).size(), 1u) << i;
}

// A client that subscribes only after its result was published still receives it (transient-local
// results, keyed on the client id).
TEST_F(ServiceTest, LateJoinerReceivesAnEarlierResult) {
  start_service();
  const Command pub = request(
      {"--model", "lumped7", "--client-id", "late-joiner", "--request-id", "late-1", "--no-wait", "--json"});
  ASSERT_EQ(pub.exit_code, 0) << pub.out;
  ASSERT_TRUE(wait_for_log({"result.published", "late-1"}, 1, 20s));
  const Command late =
      request({"--client-id", "late-joiner", "--await", "late-1", "--json", "--timeout", "20"});
  ASSERT_EQ(late.exit_code, 0) << late.out;
  EXPECT_EQ(parse(late)["request_id"], "late-1");
}

// A person at a terminal sees the progress bar redrawn in place, then the result table; a program reading
// a pipe gets no bar at all (stderr is not a terminal there).
TEST_F(ServiceTest, ProgressBarOnATerminalOnly) {
  start_service({"--job-delay", "1"});
  const Command tty = request_on_terminal({"--model", "lumped7", "--range", "0,20"});
  ASSERT_EQ(tty.exit_code, 0) << tty.out;
  EXPECT_NE(tty.out.find("\r["), std::string::npos) << "no progress bar drawn:\n" << tty.out;
  EXPECT_NE(tty.out.find(" best "), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("optimal angle"), std::string::npos) << tty.out;

  const auto err = dir_ / "requests.err";
  const auto before = std::filesystem::exists(err) ? std::filesystem::file_size(err) : 0;
  const Command piped = request({"--model", "lumped7", "--range", "0,21"});
  ASSERT_EQ(piped.exit_code, 0) << piped.out;
  EXPECT_EQ(piped.out.find('\r'), std::string::npos) << piped.out;
  std::ifstream in(err);
  const std::string stderr_text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(stderr_text.find('\r', before), std::string::npos) << "progress drawn on a pipe's stderr";
}

// A repeated request is answered from the store: same answer, no new evaluation; also after a restart.
TEST_F(ServiceTest, RepeatedRequestIsAnsweredFromTheStoreAlsoAfterRestart) {
  start_service();
  const std::vector<std::string> args = {"--model",      "kim4",    "--range", "5,35",
                                         "--request-id", "cache-1", "--json"};
  const auto first = parse(request(args));
  ASSERT_EQ(first["status"], "OK");
  EXPECT_EQ(first["cached"], false);
  const auto second = parse(request(args));
  EXPECT_EQ(second["cached"], true);
  EXPECT_EQ(second["optimal_angle_deg"], first["optimal_angle_deg"]);
  EXPECT_EQ(second["evaluations"], first["evaluations"]);
  EXPECT_EQ(log_lines({"job.start"}).size(), 1u) << "the repeat ran the solver again";

  kill_service(SIGTERM);
  ASSERT_EQ(wait_service(20s), 0);
  start_service();
  const auto third = parse(request(args));
  EXPECT_EQ(third["cached"], true);
  EXPECT_EQ(third["optimal_angle_deg"], first["optimal_angle_deg"]);
  EXPECT_EQ(third["evaluations"], first["evaluations"]);
  // Identical contents under a new id reuse the stored result too.
  auto renamed = args;
  renamed[5] = "cache-2";
  const auto fourth = parse(request(renamed));
  EXPECT_EQ(fourth["cached"], true);
  EXPECT_EQ(fourth["optimal_angle_deg"], first["optimal_angle_deg"]);
  EXPECT_TRUE(log_lines({"job.start"}).empty()) << "the restarted service ran the solver";
}

// The comfort block over DDS: a PSD file travels by value (seatpan-request reads it), the service's J
// with a comfort weight is the in-process job's, the same contents under another path are answered from
// the store, other contents and another excitation are not.
TEST_F(ServiceTest, ComfortExcitationTravelsByValueAndKeysTheStore) {
  start_service();
  const auto write = [](const std::filesystem::path& p, double g) {
    std::ofstream(p) << "frequency [Hz], psd [(m/s^2)^2/Hz]\n0.5, " << g << "\n10, " << 2 * g << "\n20, " << g
                     << "\n";
  };
  const auto a = std::filesystem::temp_directory_path() / "seatpan-itest-a.csv";
  const auto b = std::filesystem::temp_directory_path() / "seatpan-itest-b.csv";
  const auto c = std::filesystem::temp_directory_path() / "seatpan-itest-c.csv";
  write(a, 0.01), write(b, 0.01), write(c, 0.02);
  const auto ask = [&](const std::string& excitation) {
    return parse(request({"--model", "lumped7", "--weights", "1,0", "--weight-head-aw", "1", "--maxeval", "6",
                          "--excitation", excitation, "--json"}));
  };
  const auto first = ask("psd:" + a.string());
  ASSERT_EQ(first["status"], "OK") << first.dump();
  EXPECT_EQ(first["cached"], false);
  app::JobSpec spec;
  spec.model = app::Model::lumped7;
  spec.weight_pressure = 0.0, spec.weight_head_aw = 1.0, spec.maxeval = 6;
  spec.vibration.form = "psd:" + a.string();
  const app::JobResult local = app::run_job(spec);
  EXPECT_NEAR(first["objective"].get<double>(), local.objective, 1e-12 * local.objective);
  EXPECT_GT(local.head_aw_term, 0.0);
  EXPECT_EQ(ask("psd:" + b.string())["cached"], true);  // the same values under another path
  const auto other = ask("psd:" + c.string());
  EXPECT_EQ(other["cached"], false);
  EXPECT_NE(other["objective"], first["objective"]);
  EXPECT_EQ(ask("road:C:60")["cached"], false);
  for (const auto& p : {a, b, c}) std::filesystem::remove(p);
}

}  // namespace seatpan::itest
