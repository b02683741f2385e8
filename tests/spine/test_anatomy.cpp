#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "seatpan/spine/anatomy.hpp"

namespace seatpan::spine {
namespace {

TEST(Anatomy, DefaultDataLoadsWithThe33BoneLayout) {
  const AnatomyData& d = default_anatomy();
  // coccyx, sacrum, L5..L1, T12..T1, C7..C1: 26 meshed bones (sacrum = S1-S5 fused, coccyx fused)
  ASSERT_EQ(d.bones.size(), 26u);
  EXPECT_EQ(d.bones.front().name, "coccyx");
  EXPECT_EQ(d.bones.back().name, "C1");
  ASSERT_EQ(d.joints.size(), 24u);  // L5-S1 .. C2-C3 discs (23) + C1-C2
  EXPECT_EQ(d.joints.front().level, "L5-S1");
  EXPECT_EQ(d.joints.back().level, "C1-C2");
  for (const auto& t : d.masses.trunk) EXPECT_NO_THROW(d.bone(t.bone)) << t.bone;
}

TEST(Anatomy, MaterialsAreExactlyThePapersTables3And4) {
  const AnatomyData& d = default_anatomy();
  struct Row {
    const IsotropicData* m;
    double E, nu, rho, t;
  };
  for (const Row& r : {Row{&d.cortical, 12000, 0.3, 1.7, 0.35}, Row{&d.cancellous, 100, 0.2, 1.1, 0},
                       Row{&d.endplate, 12000, 0.3, 1.7, 0.15}, Row{&d.posterior, 3500, 0.25, 1.4, 0},
                       Row{&d.annulus, 4.2, 0.45, 1.05, 0}, Row{&d.nucleus, 1.0, 0.4999, 1.02, 0}}) {
    EXPECT_EQ(r.m->E, r.E);
    EXPECT_EQ(r.m->nu, r.nu);
    EXPECT_EQ(r.m->density, r.rho);
    EXPECT_EQ(r.m->thickness, r.t);
  }
  EXPECT_EQ(d.fibre.total_thickness, 1.5);
  EXPECT_EQ(d.fibre.density, 1.0);
  EXPECT_EQ(d.ligament_density, 1.0);
  // The fibre modulus is not in the paper: it must stay in the physiological 360-550 MPa band.
  EXPECT_GE(d.fibre.E_fibre, 360.0);
  EXPECT_LE(d.fibre.E_fibre, 550.0);
}

TEST(Anatomy, ColumnHeightMatchesTheStatureRegression) {
  // LMG regression (literature.md 5.3): column height (cm) = (stature - 47.258) / 2.069 -> 61.7 cm at
  // 1.75 m. Our C1..L5 bodies plus C1-C2..L5-S1 joints should agree within 5 % (inter-subject scatter).
  const AnatomyData& d = default_anatomy();
  double h = 0.0;
  for (std::size_t i = 2; i < d.bones.size(); ++i) h += d.bones[i].height;
  for (const auto& j : d.joints) h += j.height;
  const double ctl = (d.reference_stature_m * 100.0 - 47.258) / 2.069 * 10.0;
  EXPECT_NEAR(h / ctl, 1.0, 0.05) << "column " << h << " mm vs regression " << ctl << " mm";
}

TEST(Anatomy, UpperBodyMassIsBrunos38_5kg) {
  // Bruno 2015 (literature.md 5.2): 38.5 kg of head, neck, trunk and arms above the pelvis at 77.97 kg.
  const AnatomyData& d = default_anatomy();
  double kg = d.masses.head_kg;
  for (const auto& b : d.bones) kg += d.lumped_mass(b.name).kg;
  EXPECT_NEAR(kg, 38.54, 0.02);
  EXPECT_NEAR(d.masses.head_kg + d.masses.neck_kg, 5.413, 1e-9);
  EXPECT_EQ(d.lumped_mass("sacrum").kg, 0.0);
}

TEST(Anatomy, MissingFieldIsNamed) {
  nlohmann::json j = nlohmann::json::parse(std::ifstream(data_directory() + "/anatomy.json"));
  j["materials"]["nucleus"].erase("nu");
  const std::string path = ::testing::TempDir() + "/spine_anatomy_missing.json";
  std::ofstream(path) << j.dump();
  try {
    load_anatomy(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("materials.nucleus.nu"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(Anatomy, WrongTypesAndOutOfRangeIntegersAreRefusedNamingTheFile) {
  // Regression inputs of tests/fuzz (corpus/fuzz_anatomy/regress_*): a string where a bone row has a
  // number escaped as nlohmann's type_error, and an integer beyond int wrapped silently (4294967300 -> 4).
  const nlohmann::json good = nlohmann::json::parse(std::ifstream(data_directory() + "/anatomy.json"));
  const std::string path = ::testing::TempDir() + "/spine_anatomy_types.json";
  const auto expect_error = [&](const nlohmann::json& j, const std::string& part) {
    std::ofstream(path) << j.dump();
    try {
      load_anatomy(path);
      ADD_FAILURE() << "accepted " << j.dump().substr(0, 80);
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  nlohmann::json j = good;
  j["bones"]["list"][0][1] = "12";
  expect_error(j, "wrong type");
  j = good;
  j["masses"]["arm_levels"][0] = 3;
  expect_error(j, "wrong type");
  j = good;
  j["mesh_levels"]["coarse"]["rings"] = 4294967300ULL;
  expect_error(j, "mesh_levels.coarse.rings");
  j = good;
  j["mesh_levels"]["coarse"]["rings"] = -4294967296LL;
  expect_error(j, "mesh_levels.coarse.rings");
  // Beyond long long: get<long long>() gave -1 ("must be >= 1, got -1"); refused as the number written.
  j["mesh_levels"]["coarse"]["rings"] = 18446744073709551615ULL;
  expect_error(j, "is too large (18446744073709551615)");
  // A number beyond double is nlohmann's out_of_range at parse time, not a parse_error.
  std::string text = good.dump();
  text.replace(text.find("\"stature_m\":") + 12, 0, "1e400,\"x\":");
  std::ofstream(path) << text;
  try {
    load_anatomy(path);
    ADD_FAILURE() << "accepted 1e400";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not valid JSON"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(Anatomy, BadRibCageDataIsNamed) {
  // The rib cage's levels must be disc joints between two vertebrae, and its factor must add stiffness.
  const nlohmann::json good = nlohmann::json::parse(std::ifstream(data_directory() + "/anatomy.json"));
  const std::string path = ::testing::TempDir() + "/spine_anatomy_rib_cage.json";
  const auto expect_error = [&](const nlohmann::json& j, const std::string& field) {
    std::ofstream(path) << j.dump();
    try {
      load_anatomy(path);
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  nlohmann::json j = good;
  j["rib_cage"]["levels"].push_back("C1-C2");
  expect_error(j, "rib_cage.levels");
  j = good;
  j["rib_cage"]["levels"] = nlohmann::json::array({"T13-T14"});
  expect_error(j, "rib_cage.levels");
  j = good;
  j["rib_cage"]["levels"] = nlohmann::json::array();
  expect_error(j, "rib_cage.levels");
  j = good;
  j["rib_cage"]["stiffness_factor"] = 0.8;
  expect_error(j, "rib_cage.stiffness_factor");
  j = good;
  j.erase("rib_cage");
  expect_error(j, "rib_cage");
  std::remove(path.c_str());
  EXPECT_EQ(default_anatomy().rib_cage.levels.size(), 9u);
  EXPECT_DOUBLE_EQ(default_anatomy().rib_cage.stiffness_factor, 1.52);  // Liebsch et al. 2017
}

}  // namespace
}  // namespace seatpan::spine
