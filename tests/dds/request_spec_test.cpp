// Validation of every DesignRequest field: a good request maps one-to-one onto a JobSpec; each malformed
// field is rejected with an InvalidRequest whose message names that field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include "seatpan/dds/request_spec.hpp"

namespace {

using seatpan::dds::InvalidRequest;
using seatpan::dds::RequestPolicy;

seatpan_DesignRequest good_request() {
  seatpan::app::JobSpec spec;
  spec.model = "lumped7";
  spec.angle_min_deg = 5;
  spec.angle_max_deg = 35;
  spec.weight_stht = 0.7;
  spec.weight_pressure = 0.3;
  spec.excitation = {0.1, 0.5, 20.0, 120};
  seatpan_DesignRequest r{};
  seatpan::dds::fill_request(r, spec, "client-a", "req-1", 7);
  return r;
}

TEST(RequestSpec, GoodRequestMapsEveryField) {
  const auto r = good_request();
  const auto s = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(s.model, "lumped7");
  EXPECT_EQ(s.mesh, "coarse");
  EXPECT_EQ(s.occupant, "m50");
  EXPECT_EQ(s.angle_min_deg, 5);
  EXPECT_EQ(s.angle_max_deg, 35);
  EXPECT_EQ(s.weight_stht, 0.7);
  EXPECT_EQ(s.weight_pressure, 0.3);
  EXPECT_EQ(s.excitation.rms_g, 0.1);
  EXPECT_EQ(s.excitation.fmin_hz, 0.5);
  EXPECT_EQ(s.excitation.fmax_hz, 20.0);
  EXPECT_EQ(s.excitation.points, 120);
  EXPECT_EQ(s.algorithm, "default");
  EXPECT_EQ(s.maxeval, 25);
}

struct Case {
  const char* name;
  const char* field;  // must appear in the message
  std::function<void(seatpan_DesignRequest&)> corrupt;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const Case kCases[] = {
    {"empty client id", "client_id", [](auto& r) { r.client_id[0] = '\0'; }},
    {"unterminated request id", "request_id",
     [](auto& r) { std::memset(r.request_id, 'x', sizeof r.request_id); }},
    {"space in request id", "request_id", [](auto& r) { std::strcpy(r.request_id, "a b"); }},
    {"schema version", "schema_version", [](auto& r) { r.schema_version = 99; }},
    {"unknown model", "model", [](auto& r) { std::strcpy(r.model, "fem"); }},
    {"empty model", "model", [](auto& r) { r.model[0] = '\0'; }},
    {"unknown mesh", "mesh", [](auto& r) { std::strcpy(r.mesh, "ultra"); }},
    {"unknown occupant", "occupant", [](auto& r) { std::strcpy(r.occupant, "m99"); }},
    {"unknown seat contact", "seat_contact", [](auto& r) { std::strcpy(r.seat_contact, "cushion"); }},
    {"seat contact with a space", "seat_contact", [](auto& r) { std::strcpy(r.seat_contact, "ti ssue"); }},
    {"unknown calibration", "calibration", [](auto& r) { std::strcpy(r.calibration, "standing"); }},
    {"calibration with a seat contact", "calibration",
     [](auto& r) { std::strcpy(r.calibration, "seated"), std::strcpy(r.seat_contact, "tissue"); }},
    {"mass without stature", "stature_m", [](auto& r) { r.body_mass_kg = 80; }},
    {"NaN mass", "body_mass_kg", [](auto& r) { r.body_mass_kg = kNaN; }},
    {"NaN angle", "angle_min_deg", [](auto& r) { r.angle_min_deg = kNaN; }},
    {"infinite angle", "angle_max_deg", [](auto& r) { r.angle_max_deg = kInf; }},
    {"angle beyond 40", "angle_max_deg", [](auto& r) { r.angle_max_deg = 75; }},
    {"inverted range", "angle_max_deg", [](auto& r) { r.angle_min_deg = 30, r.angle_max_deg = 10; }},
    {"negative weight", "weight_stht", [](auto& r) { r.weight_stht = -1; }},
    {"both weights zero", "weight_stht", [](auto& r) { r.weight_stht = 0, r.weight_pressure = 0; }},
    {"NaN weight", "weight_pressure", [](auto& r) { r.weight_pressure = kNaN; }},
    {"zero rms", "rms_g", [](auto& r) { r.rms_g = 0; }},
    {"band below 0.1 Hz", "fmin_hz", [](auto& r) { r.fmin_hz = 0.05; }},
    {"band above 100 Hz", "fmax_hz", [](auto& r) { r.fmax_hz = 150; }},
    {"inverted band", "fmax_hz", [](auto& r) { r.fmin_hz = 15, r.fmax_hz = 5; }},
    {"too few points", "points", [](auto& r) { r.points = 1; }},
    {"too many points", "points", [](auto& r) { r.points = seatpan_MAX_POINTS + 1; }},
    {"unknown algorithm", "algorithm", [](auto& r) { std::strcpy(r.algorithm, "GD_MLSL"); }},
    // A derivative-free prefix is not enough: the optimizer must know the name (else a worker refused it).
    {"unknown GN_ name", "algorithm", [](auto& r) { std::strcpy(r.algorithm, "GN_NONSENSE"); }},
    // More points than a result's curve can carry once the solver added its resonance points.
    {"points beyond what fits a result", "points",
     [](auto& r) { r.points = seatpan::dds::kMaxRequestPoints + 1; }},
    {"zero xtol", "xtol_deg", [](auto& r) { r.xtol_deg = 0; }},
    {"zero maxeval", "maxeval", [](auto& r) { r.maxeval = 0; }},
    {"too many evaluations", "maxeval", [](auto& r) { r.maxeval = seatpan_MAX_EVALUATIONS + 1; }},
};

TEST(RequestSpec, EveryMalformedFieldIsRejectedByName) {
  for (const auto& c : kCases) {
    auto r = good_request();
    c.corrupt(r);
    try {
      seatpan::dds::spec_from_request(r, RequestPolicy{});
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InvalidRequest& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + c.field + "'"), std::string::npos)
          << c.name << ": message does not name '" << c.field << "': " << e.what();
    }
  }
}

TEST(RequestSpec, MeshMustBeAllowedByThePolicy) {
  auto r = good_request();
  std::strcpy(r.mesh, "fine");
  RequestPolicy policy;
  policy.allowed_meshes = {"coarse"};
  EXPECT_THROW(seatpan::dds::spec_from_request(r, policy), InvalidRequest);
  policy.allowed_meshes = {"coarse", "fine"};
  EXPECT_NO_THROW(seatpan::dds::spec_from_request(r, policy));
}

TEST(RequestSpec, FillRequestRejectsOversizeStrings) {
  seatpan_DesignRequest r{};
  const std::string long_id(seatpan_MAX_ID + 1, 'c');
  EXPECT_THROW(seatpan::dds::fill_request(r, {}, long_id, "id", 1), InvalidRequest);
  EXPECT_NO_THROW(seatpan::dds::fill_request(r, {}, std::string(seatpan_MAX_ID, 'c'), "id", 1));
}

// A request from a client built before the field existed carries an empty seat_contact: the rigid seat,
// with the same content key as a "rigid" request. "tissue" is a different FE job, and
// no different job for the 1-D models, which have no seat contact.
TEST(RequestSpec, SeatContactDefaultsToRigidAndKeysTheFeJobOnly) {
  auto r = good_request();
  EXPECT_EQ(std::string(r.seat_contact), "rigid");
  r.seat_contact[0] = '\0';
  const auto old_client = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(old_client.seat_contact, "rigid");
  std::strcpy(r.model, "fe");
  const auto rigid = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(seatpan::dds::content_key(rigid).find("rigid"), std::string::npos);
  std::strcpy(r.seat_contact, "tissue");
  const auto tissue = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(tissue.seat_contact, "tissue");
  EXPECT_NE(seatpan::dds::content_key(rigid), seatpan::dds::content_key(tissue));
  std::strcpy(r.model, "lumped7");
  const auto lumped_rigid = seatpan::dds::spec_from_request(good_request(), RequestPolicy{});
  const auto lumped_tissue = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(seatpan::dds::content_key(lumped_rigid), seatpan::dds::content_key(lumped_tissue));
}

// Likewise for calibration: empty from an older client reads as "none" and keeps the key of a "none"
// request; "seated" is a different FE job.
TEST(RequestSpec, CalibrationDefaultsToNoneAndKeysTheFeJob) {
  auto r = good_request();
  EXPECT_EQ(std::string(r.calibration), "none");
  std::strcpy(r.model, "fe");
  const auto none = seatpan::dds::spec_from_request(r, RequestPolicy{});
  r.calibration[0] = '\0';
  const auto old_client = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(old_client.calibration, "none");
  EXPECT_EQ(seatpan::dds::content_key(old_client), seatpan::dds::content_key(none));
  EXPECT_EQ(seatpan::dds::content_key(none).find("calibration"), std::string::npos);
  std::strcpy(r.calibration, "seated");
  const auto seated = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(seated.calibration, "seated");
  EXPECT_NE(seatpan::dds::content_key(seated), seatpan::dds::content_key(none));
}

// The key names the revision of the numbers, so that a service does not reuse an answer it stored before a
// change that moved the results (app::kResultsRevision).
TEST(RequestSpec, ContentKeyCarriesTheResultsRevision) {
  const auto a = seatpan::dds::spec_from_request(good_request(), RequestPolicy{});
  const std::string key = seatpan::dds::content_key(a);
  const std::string tail = ";r" + std::to_string(seatpan::app::kResultsRevision);
  ASSERT_GE(key.size(), tail.size());
  EXPECT_EQ(key.substr(key.size() - tail.size()), tail);
}

TEST(RequestSpec, ContentKeySeparatesDifferentJobsOnly) {
  const auto a = seatpan::dds::spec_from_request(good_request(), RequestPolicy{});
  auto r = good_request();
  std::strcpy(r.request_id, "another-id");  // ids are not part of the contents
  const auto b = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(seatpan::dds::content_key(a), seatpan::dds::content_key(b));
  r.angle_max_deg = std::nextafter(r.angle_max_deg, 0.0);  // one ulp apart is a different job
  const auto c = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_NE(seatpan::dds::content_key(a), seatpan::dds::content_key(c));
}

}  // namespace
