// The job schema's table drives the validation: every limit of every row is refused with a message that
// names the field and its unit, the rules between fields name the field to change, unknown names are
// refused by every reader, and docs/job-schema.md shows the table the program uses.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "job_rejection.hpp"
#include "seatpan/app/job_json.hpp"
#include "seatpan/app/schema.hpp"

namespace app = seatpan::app;
using app::JobSpec;

namespace {

using app::testing::rejection;

// A job in which `row` may take any value of its own limits without breaking a rule between fields.
template <class T>
JobSpec base_for(const app::Field<T>& row) {
  JobSpec s;
  if (row.key == "body_mass_kg" || row.key == "stature_m") s.body_mass_kg = 60.0, s.stature_m = 1.75;
  if (row.key == "angle_min_deg") s.angle_max_deg = 40.0;
  if (row.key == "angle_max_deg") s.angle_min_deg = 0.0;
  if (row.key == "fmin_hz") s.excitation.fmax_hz = 100.0;
  if (row.key == "fmax_hz") s.excitation.fmin_hz = 0.1;
  if (row.key == "lumbar_support_mm") s.back_angle_deg = 30.0;  // a lumbar support needs a backrest
  if (row.key == "pareto_points") s.vary = "angle", s.pareto = "stht,pressure";  // applies with a front only
  return s;
}

}  // namespace

TEST(JobSchema, EveryLimitIsRefusedNamingTheFieldAndUnit) {
  int checked = 0;
  app::for_each_field([&](const auto& row) {
    using T = std::decay_t<decltype(row.of(JobSpec{}))>;
    if constexpr (app::Field<T>::numeric) {
      const double step = std::is_integral_v<T> ? 1.0 : 1e-9 * std::max(1.0, std::abs(double(row.max)));
      std::vector<T> bad{static_cast<T>(row.max + step)};
      if (row.lower == app::Lower::open)
        bad.push_back(row.min);
      else if (!(row.zero_unset && row.min - step <= 0.0))
        bad.push_back(static_cast<T>(row.min - step));
      if constexpr (std::is_floating_point_v<T>) bad.push_back(std::numeric_limits<T>::quiet_NaN());
      for (const T v : bad) {
        JobSpec s = base_for(row);
        row.at(s) = v;
        const auto msg = rejection(s);
        EXPECT_NE(msg.find("'" + std::string(row.key) + "'"), std::string::npos)
            << row.key << " = " << v << ": " << msg;
        if (!row.unit.empty()) {
          EXPECT_NE(msg.find(" " + std::string(row.unit)), std::string::npos) << row.key << ": " << msg;
        }
        ++checked;
      }
      // Both limits themselves are accepted (where the rules between fields allow them).
      for (const T v : {row.max, row.lower == app::Lower::open ? T(row.min + step) : row.min}) {
        JobSpec s = base_for(row);
        row.at(s) = v;
        if (row.key == "body_mass_kg") s.stature_m = 2.10;  // BMI: the heaviest body needs a tall one
        if (row.key == "stature_m" && v < 1.5) s.body_mass_kg = 45.0;
        if (row.key == "angle_min_deg" && v == row.max) continue;  // needs angle_max above it
        if (row.key == "angle_max_deg" && v == row.min) continue;
        if (row.key == "fmin_hz" && v == row.max) continue;
        if (row.key == "fmax_hz" && v == row.min) continue;
        if (row.key.starts_with("weight_") && v == 0.0) continue;  // the other weight stays 1
        EXPECT_EQ(rejection(s), "") << row.key << " = " << v;
      }
    }
  });
  EXPECT_GE(checked, 30);
}

TEST(JobSchema, RulesBetweenFieldsNameTheFieldToChange) {
  struct Case {
    const char* field;
    void (*mutate)(JobSpec&);
  };
  const Case cases[] = {
      {"'stature_m'", [](JobSpec& s) { s.body_mass_kg = 70; }},
      {"'body_mass_kg'", [](JobSpec& s) { s.stature_m = 1.7; }},
      // 150 kg at 1.40 m buckled the spine deep in the solver ("prestress unstable"): refused up front.
      {"body-mass index", [](JobSpec& s) { s.body_mass_kg = 110, s.stature_m = 1.40; }},
      {"body-mass index", [](JobSpec& s) { s.body_mass_kg = 58.9, s.stature_m = 1.40; }},
      {"'occupant'",
       [](JobSpec& s) { s.body_mass_kg = 70, s.stature_m = 1.7, s.occupant = app::Occupant::f05; }},
      {"'angle_max_deg'", [](JobSpec& s) { s.angle_min_deg = 20, s.angle_max_deg = 20; }},
      {"'weight_stht'", [](JobSpec& s) { s.weight_stht = 0, s.weight_pressure = 0; }},
      {"'fmax_hz'", [](JobSpec& s) { s.excitation.fmin_hz = 10, s.excitation.fmax_hz = 10; }},
      {"'mesh'", [](JobSpec& s) { s.model = app::Model::lumped7, s.mesh = app::Mesh::fine; }},
      {"'seat_contact'",
       [](JobSpec& s) { s.model = app::Model::kim4, s.seat_contact = app::SeatContact::tissue; }},
      {"'algorithm'", [](JobSpec& s) { s.algorithm = "LD_MMA"; }},
      {"'algorithm'", [](JobSpec& s) { s.algorithm = "GN_DIRECT_L+GN_DIRECT"; }},
  };
  for (const auto& c : cases) {
    JobSpec s;
    c.mutate(s);
    const auto msg = rejection(s);
    EXPECT_NE(msg.find(c.field), std::string::npos) << c.field << " -> '" << msg << "'";
  }
  JobSpec ok;
  ok.algorithm = "GN_DIRECT_L+LN_SBPLX";
  ok.body_mass_kg = 58.8, ok.stature_m = 1.40;  // BMI 30: the most the table allows
  EXPECT_EQ(rejection(ok), "");
}

TEST(JobSchema, JobFileRefusesUnknownNamesAndAPresetNextToABody) {
  for (const char* key : {"model", "mesh", "occupant", "seat_contact", "calibration"}) {
    try {
      app::spec_from_json({{key, "beam"}});
      ADD_FAILURE() << key << ": accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + key + "'"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(app::spec_from_json({{"model", 3}}), std::invalid_argument);
  EXPECT_THROW(app::spec_from_json({{"occupant", "f05"}, {"body_mass_kg", 70}, {"stature_m", 1.7}}),
               std::invalid_argument);
  EXPECT_THROW(app::spec_from_json({{"excitation", {{"points", 1e12}}}}), std::invalid_argument);
  EXPECT_THROW(app::spec_from_json({{"range_deg", {1, 2, 3}}}), std::invalid_argument);
  // A custom body is written without the preset, so that the printed request reads back.
  JobSpec s;
  s.body_mass_kg = 70, s.stature_m = 1.7;
  const auto j = app::to_json(s);
  EXPECT_FALSE(j.contains("occupant"));
  const auto back = app::spec_from_json(j);
  EXPECT_EQ(back.body_mass_kg, 70);
  EXPECT_EQ(back.stature_m, 1.7);
  // Every field of the file reads back as written.
  JobSpec t;
  t.mesh = app::Mesh::standard, t.occupant = app::Occupant::f05, t.calibration = app::Calibration::seated;
  t.excitation = {0.2, 1.0, 30.0, 321};
  t.algorithm = "LN_SBPLX", t.xtol_deg = 0.05, t.maxeval = 40;
  EXPECT_EQ(app::to_json(app::spec_from_json(app::to_json(t))), app::to_json(t));
  EXPECT_EQ(app::to_json(t)["mesh"], "default");
}

TEST(JobSchema, MessagesSayWhereTheFieldIsSet) {
  EXPECT_EQ(app::where("angle_min_deg"), "range_deg[0], --range LO");
  EXPECT_EQ(app::where("rms_g"), "excitation.rms_g, --rms-g");
  EXPECT_EQ(app::where("fmax_hz"), "excitation.fmax_hz, --fmax, --band FMAX");
  EXPECT_EQ(app::where("body_mass_kg"), "--body-mass");
}

// docs/job-schema.md shows the table the program uses (regenerate it with the test's output when a row
// changes).
TEST(JobSchema, DocsShowTheTable) {
  std::ifstream in(SEATPAN_DOCS_DIR "/job-schema.md");
  ASSERT_TRUE(in) << SEATPAN_DOCS_DIR "/job-schema.md";
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string table = app::markdown_table();
  EXPECT_NE(doc.str().find(table), std::string::npos) << "docs/job-schema.md lacks the table:\n" << table;
}
