// Validation of every DesignRequest field: a good request maps one-to-one onto a JobSpec; each malformed
// field is rejected with an InvalidRequest whose message names that field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <set>

#include "seatpan/app/schema.hpp"
#include "seatpan/dds/request_spec.hpp"

namespace {

using seatpan::dds::InvalidRequest;
using seatpan::dds::RequestPolicy;

seatpan_DesignRequest good_request() {
  seatpan::app::JobSpec spec;
  spec.model = seatpan::app::Model::lumped7;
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
  EXPECT_EQ(s.model, seatpan::app::Model::lumped7);
  EXPECT_EQ(s.mesh, seatpan::app::Mesh::coarse);
  EXPECT_EQ(s.occupant, seatpan::app::Occupant::m50);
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
    {"unknown seat contact", "seat_contact", [](auto& r) { std::strcpy(r.seat_contact, "sofa"); }},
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
     [](auto& r) { r.points = 1001; }},  // the job schema's limit + 1
    {"zero xtol", "xtol_deg", [](auto& r) { r.xtol_deg = 0; }},
    {"zero maxeval", "maxeval", [](auto& r) { r.maxeval = 0; }},
    {"too many evaluations", "maxeval", [](auto& r) { r.maxeval = seatpan_EVALUATIONS_BOUND + 1; }},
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
  std::strcpy(r.model, "fe");  // a lumped model has no mesh: any but the default is refused for it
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
// with the same content key as a "rigid" request. "tissue" is a different FE job; the 1-D models have no
// seat contact, so "tissue" for them is refused (it would be ignored), naming the field.
TEST(RequestSpec, SeatContactDefaultsToRigidAndKeysTheFeJobOnly) {
  auto r = good_request();
  EXPECT_EQ(std::string(r.seat_contact), "rigid");
  r.seat_contact[0] = '\0';
  const auto old_client = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(old_client.seat_contact, seatpan::app::SeatContact::rigid);
  std::strcpy(r.model, "fe");
  const auto rigid = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(seatpan::dds::content_key(rigid).find("rigid"), std::string::npos);
  std::strcpy(r.seat_contact, "tissue");
  const auto tissue = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(tissue.seat_contact, seatpan::app::SeatContact::tissue);
  EXPECT_NE(seatpan::dds::content_key(rigid), seatpan::dds::content_key(tissue));
  std::strcpy(r.model, "lumped7");
  try {
    seatpan::dds::spec_from_request(r, RequestPolicy{});
    ADD_FAILURE() << "lumped7 with a tissue seat accepted";
  } catch (const InvalidRequest& e) {
    EXPECT_NE(std::string(e.what()).find("'seat_contact'"), std::string::npos) << e.what();
  }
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
  EXPECT_EQ(old_client.calibration, seatpan::app::Calibration::none);
  EXPECT_EQ(seatpan::dds::content_key(old_client), seatpan::dds::content_key(none));
  EXPECT_EQ(seatpan::dds::content_key(none).find("calibration"), std::string::npos);
  std::strcpy(r.calibration, "seated");
  const auto seated = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(seated.calibration, seatpan::app::Calibration::seated);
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

// The seat's fields travel both ways; an optional one is its has_ flag and value, unset both 0.
TEST(RequestSpec, SeatFieldsTravelBothWays) {
  seatpan::app::JobSpec spec;
  spec.seat_contact = seatpan::app::SeatContact::cushion;
  spec.back_angle_deg = 30.0;
  spec.lumbar_support_mm = 20.0;
  spec.cushion_stiffness_n_per_mm3 = 6e-4;
  spec.cushion_damping_n_s_per_mm3 = 5e-6;
  spec.spine_share = 0.0;  // set to 0 (Hamaoui's share), not unset
  seatpan_DesignRequest r{};
  seatpan::dds::fill_request(r, spec, "client-a", "req-1", 7);
  EXPECT_TRUE(r.has_back_angle_deg && r.has_cushion_stiffness_n_per_mm3 &&
              r.has_cushion_damping_n_s_per_mm3 && r.has_spine_share);
  const auto back = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_EQ(back.seat_contact, seatpan::app::SeatContact::cushion);
  EXPECT_EQ(back.back_angle_deg, 30.0);
  EXPECT_EQ(back.lumbar_support_mm, 20.0);
  EXPECT_EQ(back.cushion_stiffness_n_per_mm3, 6e-4);
  EXPECT_EQ(back.cushion_damping_n_s_per_mm3, 5e-6);
  EXPECT_EQ(back.spine_share, 0.0);
  EXPECT_EQ(seatpan::dds::content_key(back), seatpan::dds::content_key(spec));

  // Unset travels as flag and value 0; a value without its flag would be ignored: refused.
  seatpan_DesignRequest plain{};
  seatpan::dds::fill_request(plain, seatpan::app::JobSpec{}, "client-a", "req-2", 8);
  EXPECT_FALSE(plain.has_back_angle_deg || plain.has_cushion_stiffness_n_per_mm3 ||
               plain.has_cushion_damping_n_s_per_mm3 || plain.has_spine_share);
  EXPECT_EQ(plain.back_angle_deg, 0.0);
  EXPECT_EQ(plain.spine_share, 0.0);
  const auto unset = seatpan::dds::spec_from_request(plain, RequestPolicy{});
  EXPECT_FALSE(unset.back_angle_deg || unset.cushion_stiffness_n_per_mm3 ||
               unset.cushion_damping_n_s_per_mm3 || unset.spine_share);
  const std::function<void(seatpan_DesignRequest&)> without_flag[] = {
      [](auto& q) { q.back_angle_deg = 30.0; },
      [](auto& q) { q.cushion_stiffness_n_per_mm3 = 6e-4; },
      [](auto& q) { q.cushion_damping_n_s_per_mm3 = 5e-6; },
      [](auto& q) { q.spine_share = 0.2; },
  };
  const char* names[] = {"'back_angle_deg'", "'cushion_stiffness_n_per_mm3'", "'cushion_damping_n_s_per_mm3'",
                         "'spine_share'"};
  for (std::size_t i = 0; i < std::size(without_flag); ++i) {
    auto q = plain;
    without_flag[i](q);
    const std::string msg = [&] {
      try {
        seatpan::dds::spec_from_request(q, RequestPolicy{});
      } catch (const InvalidRequest& e) {
        return std::string(e.what());
      }
      return std::string();
    }();
    EXPECT_NE(msg.find(names[i]), std::string::npos) << msg;
    EXPECT_NE(msg.find("without has_"), std::string::npos) << msg;
  }
  // The limits and rules are the job schema's (one validator): a backrest of 70 deg, a support without one.
  auto steep = r;
  steep.back_angle_deg = 70.0;
  EXPECT_THROW(seatpan::dds::spec_from_request(steep, RequestPolicy{}), InvalidRequest);
  auto support_alone = r;
  support_alone.has_back_angle_deg = false, support_alone.back_angle_deg = 0.0;
  EXPECT_THROW(seatpan::dds::spec_from_request(support_alone, RequestPolicy{}), InvalidRequest);
}

// A request from a client that predates the seat fields arrives with them all 0 / false (appendable): it
// is today's job, with the content key such a request had before the fields existed, so a result stored
// then is still found. Two requests that differ only in the back angle (or any seat field) never share a
// stored result.
TEST(RequestSpec, OldRequestsKeepTheirKeyAndSeatFieldsSeparateStoredResults) {
  auto r = good_request();
  std::strcpy(r.model, "fe");
  r.seat_contact[0] = '\0', r.calibration[0] = '\0';  // the oldest client: none of the appended members
  const auto old_client = seatpan::dds::spec_from_request(r, RequestPolicy{});
  EXPECT_FALSE(old_client.back_angle_deg);
  EXPECT_EQ(old_client.lumbar_support_mm, 0.0);
  // The key format of the revision before the seat fields (fields in order, doubles in %a): unchanged.
  EXPECT_EQ(seatpan::dds::content_key(old_client),
            "v1;fe;coarse;m50;0x0p+0;0x0p+0;0x1.4p+2;0x1.18p+5;0x1.6666666666666p-1;0x1.3333333333333p-2;"
            "0x1.999999999999ap-4;0x1p-1;0x1.4p+4;120;0x1.999999999999ap-4;default;25;r" +
                std::to_string(seatpan::app::kResultsRevision));
  std::set<std::string> keys{seatpan::dds::content_key(old_client)};
  const std::function<void(seatpan_DesignRequest&)> seat[] = {
      [](auto& q) { q.has_back_angle_deg = true, q.back_angle_deg = 30.0; },
      [](auto& q) { q.has_back_angle_deg = true, q.back_angle_deg = std::nextafter(30.0, 31.0); },
      [](auto& q) { q.has_back_angle_deg = true, q.back_angle_deg = 30.0, q.lumbar_support_mm = 20.0; },
      [](auto& q) { std::strcpy(q.seat_contact, "cushion"); },
      [](auto& q) {
        std::strcpy(q.seat_contact, "cushion"), q.has_cushion_stiffness_n_per_mm3 = true,
                                                q.cushion_stiffness_n_per_mm3 = 6e-4;
      },
      [](auto& q) {
        std::strcpy(q.seat_contact, "cushion"), q.has_cushion_damping_n_s_per_mm3 = true,
                                                q.cushion_damping_n_s_per_mm3 = 6e-6;
      },
      [](auto& q) { q.has_spine_share = true, q.spine_share = 0.0; },
      [](auto& q) { q.has_spine_share = true, q.spine_share = 0.2; },
  };
  for (const auto& f : seat) {
    auto q = r;
    f(q);
    EXPECT_TRUE(
        keys.insert(seatpan::dds::content_key(seatpan::dds::spec_from_request(q, RequestPolicy{}))).second)
        << "two different seats share a key";
  }
}

std::string rejection(const seatpan_DesignRequest& r) {
  try {
    seatpan::dds::spec_from_request(r, RequestPolicy{});
  } catch (const InvalidRequest& e) {
    return e.what();
  }
  return {};
}

std::string job_rejection(const seatpan::app::JobSpec& s) {
  try {
    seatpan::app::validate(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

// The service and the command line refuse the same values with the same message: the one validator. For
// every numeric row, a value just beyond each limit on the wire gives app::validate's message.
TEST(RequestSpec, LimitsAreTheJobSchemas) {
  struct Wire {
    const char* key;
    std::function<void(seatpan_DesignRequest&, double)> set;
  };
  const Wire wire[] = {
      {"body_mass_kg", [](auto& r, double v) { r.body_mass_kg = v, r.stature_m = 2.0; }},
      {"stature_m", [](auto& r, double v) { r.stature_m = v, r.body_mass_kg = 45; }},
      {"angle_min_deg", [](auto& r, double v) { r.angle_min_deg = v; }},
      {"angle_max_deg", [](auto& r, double v) { r.angle_max_deg = v; }},
      {"weight_stht", [](auto& r, double v) { r.weight_stht = v; }},
      {"weight_pressure", [](auto& r, double v) { r.weight_pressure = v; }},
      {"rms_g", [](auto& r, double v) { r.rms_g = v; }},
      {"fmin_hz", [](auto& r, double v) { r.fmin_hz = v; }},
      {"fmax_hz", [](auto& r, double v) { r.fmax_hz = v; }},
      {"points", [](auto& r, double v) { r.points = static_cast<std::uint32_t>(v); }},
      {"xtol_deg", [](auto& r, double v) { r.xtol_deg = v; }},
      {"maxeval", [](auto& r, double v) { r.maxeval = static_cast<std::uint32_t>(v); }},
      {"lumbar_support_mm", [](auto& r, double v) { r.lumbar_support_mm = v; }},
  };
  struct Limits {
    std::string key;
    double min, max;
    bool open, integral;
  };
  std::vector<Limits> limits;
  seatpan::app::for_each_field([&](const auto& row) {
    using T = std::decay_t<decltype(row.of(seatpan::app::JobSpec{}))>;
    if constexpr (seatpan::app::Field<T>::numeric)
      if (row.key != "angle_deg")  // not part of a request
        limits.push_back({std::string(row.key), double(row.min), double(row.max),
                          row.lower == seatpan::app::Lower::open, std::is_integral_v<T>});
  });
  int rows = 0;
  for (const auto& l : limits) {
    const Wire* w = nullptr;
    for (const auto& x : wire)
      if (l.key == x.key) w = &x;
    ASSERT_NE(w, nullptr) << "no wire member for " << l.key;
    ++rows;
    const double step = l.integral ? 1.0 : 1e-6;
    for (const double v : {l.max + step, l.open ? l.min : l.min - step}) {
      if (v < 0 && l.integral) continue;  // an unsigned wire member cannot hold it
      auto r = good_request();
      w->set(r, v);
      const std::string service = rejection(r);
      // The same contents as a JobSpec, checked by the validator the command line uses.
      auto spec = seatpan::dds::spec_from_request(good_request(), RequestPolicy{});
      spec.body_mass_kg = r.body_mass_kg, spec.stature_m = r.stature_m;
      spec.angle_min_deg = r.angle_min_deg, spec.angle_max_deg = r.angle_max_deg;
      spec.weight_stht = r.weight_stht, spec.weight_pressure = r.weight_pressure;
      spec.excitation = {r.rms_g, r.fmin_hz, r.fmax_hz, static_cast<int>(r.points)};
      spec.xtol_deg = r.xtol_deg, spec.maxeval = static_cast<int>(r.maxeval);
      spec.lumbar_support_mm = r.lumbar_support_mm;
      const std::string job = job_rejection(spec);
      EXPECT_FALSE(service.empty()) << l.key << " = " << v << " accepted by the service";
      EXPECT_EQ(service, job) << l.key << " = " << v;
      EXPECT_NE(service.find("'" + l.key + "'"), std::string::npos) << service;
    }
  }
  EXPECT_EQ(rows, 13);
}

}  // namespace
