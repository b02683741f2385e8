// The seat's fields of a job (back angle, lumbar support, the cushion's foam, the posture's spine share) on
// every interface of the application layer: the command-line flags, the job file, the validator's
// refusals, the limits against the data files they come from, and the model a job builds (the spine's own
// for the same SpineModelSpec, through the `seatpan` program too).
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "job_rejection.hpp"
#include "seatpan/app/cli_options.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/app/schema.hpp"
#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/posture.hpp"
#include "seatpan/spine/seat.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace app = seatpan::app;
namespace spine = seatpan::spine;
using app::JobSpec;

namespace {

using app::testing::rejection;

// The job a command line gives, with the groups a command offers.
JobSpec parse_flags(const std::string& line,
                    std::initializer_list<app::Group> groups = {app::Group::model, app::Group::seat}) {
  JobSpec spec;
  CLI::App cmd{"seat fields"};
  const app::JobOptions options(cmd, spec, groups);
  cmd.parse(line, false);
  return spec;
}

// Every seat field set, on a cushion with a backrest: a job the validator accepts.
JobSpec full_seat() {
  JobSpec s;
  s.seat_contact = app::SeatContact::cushion;
  s.back_angle_deg = 30.0;
  s.lumbar_support_mm = 20.0;
  s.cushion_stiffness_n_per_mm3 = 6e-4;
  s.cushion_damping_n_s_per_mm3 = 5e-6;
  s.spine_share = 0.2;
  return s;
}

template <class F>
void for_each_row_named(std::string_view key, F&& f) {
  int found = 0;
  app::for_each_field([&](const auto& row) {
    if (row.key == key) f(row), ++found;
  });
  EXPECT_EQ(found, 1) << key;
}

// min and max of a numeric (or optional numeric) row.
std::pair<double, double> limits_of(std::string_view key) {
  std::pair<double, double> l{NAN, NAN};
  for_each_row_named(key, [&](const auto& row) {
    using T = std::decay_t<decltype(row.of(JobSpec{}))>;
    if constexpr (app::Field<T>::numeric || app::Field<T>::optional_number)
      l = {double(row.min), double(row.max)};
  });
  return l;
}

}  // namespace

TEST(JobSchema, SeatFlagsSetTheirFields) {
  const JobSpec s = parse_flags(
      "--seat-contact cushion --back-angle 30 --lumbar-support 20 --cushion-stiffness 6e-4 "
      "--cushion-damping 5e-6 --spine-share 0.2");
  EXPECT_EQ(s.seat_contact, app::SeatContact::cushion);
  EXPECT_EQ(s.back_angle_deg, 30.0);
  EXPECT_EQ(s.lumbar_support_mm, 20.0);
  EXPECT_EQ(s.cushion_stiffness_n_per_mm3, 6e-4);
  EXPECT_EQ(s.cushion_damping_n_s_per_mm3, 5e-6);
  EXPECT_EQ(s.spine_share, 0.2);
  EXPECT_EQ(rejection(s), "");
  // Each flag alone sets its field only.
  EXPECT_EQ(parse_flags("--back-angle 45").back_angle_deg, 45.0);
  EXPECT_EQ(parse_flags("--lumbar-support 12.5").lumbar_support_mm, 12.5);
  EXPECT_EQ(parse_flags("--cushion-stiffness 1e-3").cushion_stiffness_n_per_mm3, 1e-3);
  EXPECT_EQ(parse_flags("--cushion-damping 2e-6").cushion_damping_n_s_per_mm3, 2e-6);
  EXPECT_EQ(parse_flags("--spine-share 0").spine_share, 0.0);  // Hamaoui's: set, not unset
  // Not given: unset, which is no backrest and the data files' foam and spine share.
  const JobSpec none = parse_flags("--mesh coarse");
  EXPECT_FALSE(none.back_angle_deg);
  EXPECT_EQ(none.lumbar_support_mm, 0.0);
  EXPECT_FALSE(none.cushion_stiffness_n_per_mm3);
  EXPECT_FALSE(none.cushion_damping_n_s_per_mm3);
  EXPECT_FALSE(none.spine_share);
  // A command that does not offer the seat group does not know the flags.
  EXPECT_THROW(parse_flags("--back-angle 30", {app::Group::model}), CLI::ParseError);
  EXPECT_THROW(parse_flags("--back-angle thirty"), CLI::ParseError);
  EXPECT_THROW(parse_flags("--spine-share 0.2x"), CLI::ParseError);
  // The design card's short names.
  EXPECT_EQ(parse_flags("--cushion-k 7e-4").cushion_stiffness_n_per_mm3, 7e-4);
  EXPECT_EQ(parse_flags("--cushion-c 7e-6").cushion_damping_n_s_per_mm3, 7e-6);
  // "none" is unset, and overrides a job file's value (flags override a file).
  EXPECT_FALSE(parse_flags("--back-angle none").back_angle_deg);
  JobSpec spec;
  CLI::App cmd{"seat fields"};
  const app::JobOptions options(cmd, spec, {app::Group::model, app::Group::seat});
  cmd.parse("--back-angle none --spine-share 0.1", false);
  JobSpec file = full_seat();
  file.lumbar_support_mm = 0.0;
  options.override_fields(file);
  EXPECT_FALSE(file.back_angle_deg);
  EXPECT_EQ(file.spine_share, 0.1);
  EXPECT_EQ(file.cushion_stiffness_n_per_mm3, 6e-4);  // not given: the file's
}

TEST(JobSchema, SeatFieldsRoundTripThroughTheJobFile) {
  const JobSpec s = full_seat();
  const nlohmann::json j = app::to_json(s);
  EXPECT_EQ(j.at("seat_contact"), "cushion");
  EXPECT_EQ(j.at("seat").at("back_angle_deg"), 30.0);
  EXPECT_EQ(j.at("seat").at("lumbar_support_mm"), 20.0);
  EXPECT_EQ(j.at("seat").at("cushion_stiffness_n_per_mm3"), 6e-4);
  EXPECT_EQ(j.at("seat").at("cushion_damping_n_s_per_mm3"), 5e-6);
  EXPECT_EQ(j.at("seat").at("spine_share"), 0.2);
  const JobSpec back = app::spec_from_json(j);
  EXPECT_EQ(back.back_angle_deg, s.back_angle_deg);
  EXPECT_EQ(back.lumbar_support_mm, s.lumbar_support_mm);
  EXPECT_EQ(back.cushion_stiffness_n_per_mm3, s.cushion_stiffness_n_per_mm3);
  EXPECT_EQ(back.cushion_damping_n_s_per_mm3, s.cushion_damping_n_s_per_mm3);
  EXPECT_EQ(back.spine_share, s.spine_share);
  EXPECT_EQ(app::to_json(back), j);

  // Unset fields are not written, and a missing key or null reads as unset.
  const nlohmann::json plain = app::to_json(JobSpec{});
  EXPECT_FALSE(plain.at("seat").contains("back_angle_deg")) << plain.dump();
  EXPECT_FALSE(plain.at("seat").contains("spine_share")) << plain.dump();
  EXPECT_FALSE(app::spec_from_json(plain).back_angle_deg);
  const JobSpec nulls =
      app::spec_from_json({{"seat", {{"back_angle_deg", nullptr}, {"spine_share", nullptr}}}});
  EXPECT_FALSE(nulls.back_angle_deg);
  EXPECT_FALSE(nulls.spine_share);

  // Wrong types and unknown keys in the seat object are refused naming the field.
  for (const auto& [bad, field] :
       {std::pair{nlohmann::json{{"seat", {{"back_angle_deg", "thirty"}}}}, "'back_angle_deg'"},
        std::pair{nlohmann::json{{"seat", {{"lumbar_support_mm", true}}}}, "'lumbar_support_mm'"},
        std::pair{nlohmann::json{{"seat", {{"headrest", 1}}}}, "seat/headrest"},
        std::pair{nlohmann::json{{"seat", 30}}, "seat"}}) {
    try {
      app::spec_from_json(bad);
      ADD_FAILURE() << bad.dump() << ": accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

TEST(JobSchema, SeatRefusalsNameTheFieldAndWhy) {
  struct Case {
    const char* field;
    const char* why;  // part of the message
    void (*mutate)(JobSpec&);
  };
  const Case cases[] = {
      {"'back_angle_deg'", "20..60 deg", [](JobSpec& s) { s.back_angle_deg = 10.0; }},
      {"'back_angle_deg'", "20..60 deg", [](JobSpec& s) { s.back_angle_deg = 75.0; }},
      {"'back_angle_deg'", "unset for no backrest", [](JobSpec& s) { s.back_angle_deg = NAN; }},
      {"'lumbar_support_mm'", "0..40 mm", [](JobSpec& s) { s.lumbar_support_mm = 50.0; }},
      {"'lumbar_support_mm'", "0..40 mm", [](JobSpec& s) { s.lumbar_support_mm = -1.0; }},
      {"'cushion_stiffness_n_per_mm3'", "N/mm^3", [](JobSpec& s) { s.cushion_stiffness_n_per_mm3 = 1e-2; }},
      {"'cushion_damping_n_s_per_mm3'", "N s/mm^3",
       [](JobSpec& s) { s.cushion_damping_n_s_per_mm3 = -1e-6; }},
      {"'spine_share'", "0..0.333333", [](JobSpec& s) { s.spine_share = 0.5; }},
      {"'spine_share'", "0..0.333333",
       [](JobSpec& s) { s.spine_share = std::numeric_limits<double>::infinity(); }},
      // The rules between fields.
      {"'lumbar_support_mm'", "needs a backrest", [](JobSpec& s) { s.back_angle_deg.reset(); }},
      {"'cushion_stiffness_n_per_mm3'", "needs seat_contact cushion (got tissue)",
       [](JobSpec& s) { s.seat_contact = app::SeatContact::tissue, s.cushion_damping_n_s_per_mm3.reset(); }},
      {"'cushion_damping_n_s_per_mm3'", "needs seat_contact cushion (got rigid)",
       [](JobSpec& s) { s.seat_contact = app::SeatContact::rigid, s.cushion_stiffness_n_per_mm3.reset(); }},
      {"'back_angle_deg'", "model fe only (kim4 has no seat)",
       [](JobSpec& s) { s = JobSpec{}, s.model = app::Model::kim4, s.back_angle_deg = 30.0; }},
      {"'lumbar_support_mm'", "model fe only (lumped7 has no seat)",
       [](JobSpec& s) { s = JobSpec{}, s.model = app::Model::lumped7, s.lumbar_support_mm = 10.0; }},
      {"'spine_share'", "model fe only",
       [](JobSpec& s) { s = JobSpec{}, s.model = app::Model::lumped7, s.spine_share = 0.1; }},
      {"'cushion_damping_n_s_per_mm3'", "model fe only",
       [](JobSpec& s) {
         s = JobSpec{}, s.model = app::Model::lumped7, s.cushion_damping_n_s_per_mm3 = 4e-6;
       }},
      {"'calibration'", "cushion: the same body on foam",
       [](JobSpec& s) {
         s = JobSpec{}, s.calibration = app::Calibration::seated, s.seat_contact = app::SeatContact::tissue;
       }},
  };
  for (const auto& c : cases) {
    JobSpec s = full_seat();
    c.mutate(s);
    const std::string msg = rejection(s);
    EXPECT_NE(msg.find(c.field), std::string::npos) << c.field << " -> '" << msg << "'";
    EXPECT_NE(msg.find(c.why), std::string::npos) << c.why << " -> '" << msg << "'";
  }
  // Accepted: a backrest on any seat contact; the seated body on the cushion (the spine takes it); a
  // lumbar support of 0 without a backrest (none).
  for (const auto contact : {app::SeatContact::rigid, app::SeatContact::tissue, app::SeatContact::cushion}) {
    JobSpec s;
    s.seat_contact = contact, s.back_angle_deg = 20.0, s.lumbar_support_mm = 40.0;
    EXPECT_EQ(rejection(s), "") << app::name(contact);
  }
  JobSpec seated = full_seat();
  seated.calibration = app::Calibration::seated;
  EXPECT_EQ(rejection(seated), "");
}

// The generic row test (schema_test.cpp) for numbers, for the optional ones: beyond each limit and NaN
// refused naming the field and its unit; both limits and unset accepted.
TEST(JobSchema, EveryLimitOfAnOptionalFieldIsRefusedNamingTheFieldAndUnit) {
  int rows = 0;
  app::for_each_field([&](const auto& row) {
    using T = std::decay_t<decltype(row.of(JobSpec{}))>;
    if constexpr (app::Field<T>::optional_number) {
      ++rows;
      const double step = 1e-9 * std::max(1.0, std::abs(row.max)) + 1e-6 * (row.max - row.min);
      for (const double v : {row.max + step, row.min - step, std::numeric_limits<double>::quiet_NaN()}) {
        JobSpec s = full_seat();
        row.at(s) = v;
        const std::string msg = rejection(s);
        EXPECT_NE(msg.find("'" + std::string(row.key) + "'"), std::string::npos) << row.key << " = " << v;
        if (!row.unit.empty()) {
          EXPECT_NE(msg.find(" " + std::string(row.unit)), std::string::npos) << msg;
        }
      }
      for (const std::optional<double> v :
           {std::optional(row.min), std::optional(row.max), std::optional<double>()}) {
        JobSpec s = full_seat();
        row.at(s) = v;
        if (row.key == "back_angle_deg" && !v) s.lumbar_support_mm = 0.0;  // a support needs a backrest
        EXPECT_EQ(rejection(s), "") << row.key << " = " << (v ? std::to_string(*v) : "unset");
      }
      EXPECT_FALSE(row.unset.empty()) << row.key << ": say what unset means";
    }
  });
  EXPECT_EQ(rows, 4);
}

// The limits are the data files' (seat.json, posture.json), which say where they come from; the unset
// texts name the data's values.
TEST(JobSchema, SeatLimitsAreTheDataFiles) {
  const spine::SeatData& seat = spine::default_seat_data();
  const spine::PostureRelations& posture = spine::default_posture_relations();
  EXPECT_EQ(limits_of("back_angle_deg"), std::pair(posture.back_min_deg, posture.back_max_deg));
  EXPECT_EQ(limits_of("back_angle_deg").second, seat.backrest.max_back_angle_deg);
  EXPECT_EQ(limits_of("lumbar_support_mm"), std::pair(0.0, seat.backrest.max_lumbar_support_mm));
  EXPECT_EQ(limits_of("lumbar_support_mm").second, posture.support_max_mm);
  EXPECT_EQ(limits_of("cushion_stiffness_n_per_mm3"),
            std::pair(seat.cushion.area_stiffness_range_n_per_mm3[0],
                      seat.cushion.area_stiffness_range_n_per_mm3[1]));
  EXPECT_EQ(limits_of("cushion_damping_n_s_per_mm3"),
            std::pair(seat.cushion.area_damping_range_n_s_per_mm3[0],
                      seat.cushion.area_damping_range_n_s_per_mm3[1]));
  EXPECT_EQ(limits_of("spine_share"), std::pair(posture.spine_share_min, posture.spine_share_max));
  const auto unset_of = [](std::string_view key) {
    std::string u;
    for_each_row_named(key, [&](const auto& row) { u = std::string(row.unset); });
    return u;
  };
  // "seat.json's 4e-4": the number after "'s ".
  const auto unset_value = [&](std::string_view key) {
    const std::string u = unset_of(key);
    return std::stod(u.substr(u.find("'s ") + 3));
  };
  EXPECT_EQ(unset_value("cushion_stiffness_n_per_mm3"), seat.cushion.area_stiffness_n_per_mm3);
  EXPECT_EQ(unset_value("cushion_damping_n_s_per_mm3"), seat.cushion.area_damping_n_s_per_mm3);
  EXPECT_DOUBLE_EQ(posture.spine_share_default, 1.0 / 3.0);  // the unset text's "1/3"
  EXPECT_NE(unset_of("spine_share").find("1/3"), std::string::npos);
}

// The job's model is the spine's for the same SpineModelSpec: every seat field reaches it.
TEST(JobSchema, SeatFieldsReachTheSpineModel) {
  const JobSpec job = full_seat();
  spine::SpineModelSpec direct;
  direct.seat_contact = "cushion";
  direct.back_angle_deg = 30.0;
  direct.lumbar_support_mm = 20.0;
  direct.cushion_stiffness_n_per_mm3 = 6e-4;
  direct.cushion_damping_n_s_per_mm3 = 5e-6;
  direct.spine_share = 0.2;
  const spine::SpineModel a = app::build_model(job, 10.0);
  direct.seat_pan_angle_deg = 10.0;
  const spine::SpineModel b = spine::build_spine_model(direct);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.report.back_angle_deg, 30.0);
  EXPECT_EQ(a.report.lumbar_support_mm, 20.0);
  EXPECT_EQ(a.report.cushion_stiffness_n_per_mm3, 6e-4);
  EXPECT_EQ(a.report.cushion_damping_n_s_per_mm3, 5e-6);
  EXPECT_EQ(a.report.lumbar_lordosis_deg, b.report.lumbar_lordosis_deg);
  EXPECT_EQ(a.report.backrest_contacts.size(), b.report.backrest_contacts.size());
  // The spine share moves the posture (it is not dropped on the way).
  JobSpec other = job;
  other.spine_share = 0.0;
  EXPECT_NE(app::build_model(other, 10.0).report.lumbar_lordosis_deg, a.report.lumbar_lordosis_deg);
}

#ifdef SEATPAN_CLI_EXE
// End to end: `seatpan stht` with the seat flags prints the STHT the spine's evaluation gives for the
// SpineModelSpec written by hand (the CLI's JSON carries doubles exactly; 1e-12 relative).
TEST(SeatCli, SthtIsTheSpineEvaluationOfTheSameSpec) {
  const std::string command = std::string(SEATPAN_CLI_EXE) +
                              " stht --mesh coarse --seat-contact cushion --back-angle 20 --json 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  ASSERT_TRUE(pipe);
  std::string out;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe.get())) out.append(buffer, n);
  ASSERT_EQ(::pclose(pipe.release()), 0) << out;
  const auto j = nlohmann::json::parse(out);

  spine::SpineModelSpec spec;  // the CLI's defaults: m50, 0 deg, coarse
  spec.mesh = "coarse";
  spec.seat_contact = "cushion";
  spec.back_angle_deg = 20.0;
  spine::EvaluationOptions options;
  options.rms_g = 0.1, options.fmin_hz = 0.5, options.fmax_hz = 20.0, options.points = 200;
  const auto r = spine::evaluate(spine::build_spine_model(spec), options);
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
  EXPECT_TRUE(near(j.at("peak").at("stht").get<double>(), r.stht_peak))
      << j.at("peak").at("stht").get<double>() << " vs " << r.stht_peak;
  EXPECT_TRUE(near(j.at("peak").at("frequency_hz").get<double>(), r.stht_peak_frequency_hz));
  const auto curve = j.at("stht").get<std::vector<double>>();
  ASSERT_EQ(curve.size(), r.stht.size());
  for (std::size_t i = 0; i < curve.size(); ++i) EXPECT_TRUE(near(curve[i], r.stht[i])) << i;
}
#endif
