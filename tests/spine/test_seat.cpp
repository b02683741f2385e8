// The seat (docs/model.md, Seat): seat_contact = cushion (pelvis and thighs on tissue over foam) and the
// backrest. Mass bookkeeping, static equilibrium of the seat's loads, the rigid-pan limit of a stiff foam,
// the symmetric half, the backrest adding to the tissue seat without changing it, the backrest's share
// of the weight with recline, and the seated resonance it gives (printed: docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>

#include "expect_rejected.hpp"
#include "seatpan/fe/units.hpp"
#include "seatpan/spine/anatomy.hpp"
#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/posture.hpp"
#include "seatpan/spine/seat.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace seatpan::spine {
namespace {

SpineModelSpec cushion_spec(double pan_deg = 0.0) {
  SpineModelSpec s;
  s.seat_contact = "cushion";
  s.seat_pan_angle_deg = pan_deg;
  return s;
}

SpineModelSpec tissue_spec() {
  SpineModelSpec s;
  s.seat_contact = "tissue";
  return s;
}

SpineModelSpec with_backrest(SpineModelSpec s, double back_deg, double lumbar_mm = 0.0) {
  s.back_angle_deg = back_deg;
  s.lumbar_support_mm = lumbar_mm;
  return s;
}

double point_mass_kg(const SpineModel& m) {
  double kg = 0.0;
  for (const auto& b : m.model.mesh.blocks)
    if (b.type == fe::ElementType::PointMass)
      kg += b.section.mass * static_cast<double>(b.size()) / fe::units::kg;
  return kg;
}

TEST(Seat, ThighMassesAreTheSegmentDataAndTheModelCarriesThemExactly) {
  const SeatData& seat = default_seat_data();
  for (const char* occupant : {"f05", "m50", "m95"}) {
    SpineModelSpec s = cushion_spec(10.0);
    s.occupant = occupant;
    const SpineModel m = build_spine_model(s);
    const MassSummary& ms = m.report.masses;
    EXPECT_DOUBLE_EQ(ms.thigh_kg, 2.0 * seat.thigh.mass_fraction * m.report.body_mass_kg) << occupant;
    EXPECT_GT(m.report.thigh_node, -1);
    // Every point mass is a named part: head, trunk slices, pelvis, thighs.
    EXPECT_NEAR(point_mass_kg(m), ms.head_kg + ms.upper_body_kg + ms.pelvis_kg + ms.thigh_kg, 1e-9)
        << occupant;
    EXPECT_NEAR(ms.total_kg, ms.head_kg + ms.upper_body_kg + ms.spine_tissue_kg + ms.pelvis_kg + ms.thigh_kg,
                1e-12)
        << occupant;
  }
  // The calibrated body on the cushion: its hands in the lap now rest on the thighs and vibrate with them.
  SpineModelSpec s = cushion_spec();
  s.calibration = "seated";
  const SpineModel m = build_spine_model(s);
  const MassSummary& ms = m.report.masses;
  EXPECT_EQ(m.report.seat_contact, "cushion");
  EXPECT_GT(ms.lap_kg, 0.0);
  EXPECT_DOUBLE_EQ(ms.lap_on_thighs_kg, ms.lap_kg);
  EXPECT_NEAR(point_mass_kg(m), ms.head_kg + ms.upper_body_kg + ms.pelvis_kg + ms.thigh_kg + ms.lap_kg, 1e-9);
  EXPECT_NEAR(ms.total_kg,
              ms.head_kg + ms.upper_body_kg + ms.spine_tissue_kg + ms.pelvis_kg + ms.thigh_kg + ms.lap_kg,
              1e-12);
}

TEST(Seat, TheSeatCarriesTheWholeWeightInStaticEquilibrium) {
  // The seat's springs (pan and backrest) are the only path to the base, so in the gravity preload their
  // forces add up to the weight: the evaluation's static mass r^T M r times g (the same mass matrix the
  // gravity load comes from), to 1e-9; nothing horizontal is left over.
  for (const auto& spec : {cushion_spec(0.0), with_backrest(cushion_spec(15.0), 30.0, 30.0),
                           with_backrest(tissue_spec(), 25.0)}) {
    const SpineModel m = build_spine_model(spec);
    const EvaluationResult r = evaluate(m, EvaluationOptions{});
    const double w = r.static_mass_kg * fe::units::kg * fe::units::gravity;
    const Eigen::Vector3d total = r.seat.pan + r.seat.backrest;
    EXPECT_NEAR(total.z(), w, 1e-9 * w) << m.description;
    EXPECT_NEAR(total.x(), 0.0, 1e-9 * w) << m.description;
    EXPECT_NEAR(r.static_mass_kg, m.report.masses.total_kg, 1e-7 * r.static_mass_kg) << m.description;
    if (spec.back_angle_deg) {
      EXPECT_FALSE(m.report.backrest_contacts.empty());
      EXPECT_NEAR(r.seat.backrest_share, r.seat.backrest.z() / total.z(), 1e-12);
    }
  }
}

TEST(Seat, TheBackRestsInTheFoamAndALumbarSupportPressesOnTheLumbarBack) {
  // Each touching level's normal spring starts compressed by its overlap with the foam (the conforming
  // depth less its gap). The support's bulge closes the lumbar gaps (the posture's lordosis follows it
  // too): the lumbar levels' pre-load must rise.
  const SeatData& seat = default_seat_data();
  const auto lumbar_preload = [&](const SpineModel& m) {
    double sum = 0.0;
    for (const auto& c : m.report.backrest_contacts) {
      // m50: the length scale is 1, so the data's depth in mm.
      EXPECT_NEAR(c.preload_n, c.normal_k * (seat.backrest.conform_depth_mm - c.gap_mm),
                  1e-9 * (1.0 + c.preload_n))
          << c.name;
      EXPECT_GE(c.preload_n, 0.0) << c.name;
      if (seat.backrest.lumbar_support_profile.contains(c.name)) sum += c.preload_n;
    }
    return sum;
  };
  const double flat = lumbar_preload(build_spine_model(with_backrest(cushion_spec(), 25.0)));
  const double supported = lumbar_preload(build_spine_model(with_backrest(cushion_spec(), 25.0, 40.0)));
  std::printf("lumbar pre-load: %.1f N flat, %.1f N with a 40 mm support\n", flat, supported);
  EXPECT_GT(supported, flat + 1.0) << "a 40 mm support must press on the lumbar back";
}

TEST(Seat, AStiffFoamApproachesTheRigidPan) {
  // cushion_stiffness = inf: the foam's series term drops out exactly (the tissue on a rigid pan, no foam
  // dashpots). x1e6 of the data's stiffness puts the foam's compliance at 1e-6 of the tissue's: the modes
  // and the STHT peak must agree to 1e-4 (the remaining foam damping, (k/k_foam)^2 of the foam's, is
  // 1e-12 of it).
  SpineModelSpec rigid = cushion_spec(), stiff = cushion_spec();
  rigid.cushion_stiffness_n_per_mm3 = std::numeric_limits<double>::infinity();
  stiff.cushion_stiffness_n_per_mm3 = 1e6 * default_seat_data().cushion.area_stiffness_n_per_mm3;
  const SpineModel mr = build_spine_model(rigid), ms = build_spine_model(stiff);
  ASSERT_EQ(mr.report.seat_contacts.size(), ms.report.seat_contacts.size());
  const double k_tissue = default_anatomy().seat_contact.normal_stiffness;
  double k_sum = 0.0;
  for (std::size_t i = 0; i < mr.report.seat_contacts.size(); ++i) {
    EXPECT_EQ(mr.report.seat_contacts[i].normal_c, 0.0);
    EXPECT_NEAR(ms.report.seat_contacts[i].normal_k, mr.report.seat_contacts[i].normal_k,
                1e-5 * mr.report.seat_contacts[i].normal_k);
    k_sum += mr.report.seat_contacts[i].normal_k;
  }
  EXPECT_NEAR(k_sum, k_tissue, 1e-12 * k_tissue);  // the whole tissue stiffness (m50: length scale 1)
  const EvaluationResult er = evaluate(mr, EvaluationOptions{}), es = evaluate(ms, EvaluationOptions{});
  ASSERT_EQ(er.modes.size(), es.modes.size());
  for (std::size_t i = 0; i < er.modes.size(); ++i)
    EXPECT_NEAR(es.modes[i].frequency_hz, er.modes[i].frequency_hz, 1e-4 * er.modes[i].frequency_hz) << i;
  EXPECT_NEAR(es.stht_peak, er.stht_peak, 1e-4 * er.stht_peak);
  EXPECT_NEAR(es.stht_peak_frequency_hz, er.stht_peak_frequency_hz, 1e-4 * er.stht_peak_frequency_hz);
}

TEST(Seat, TheSymmetricHalfGivesTheWholeSeatedBody) {
  // Every seat part lies on the plane y = 0 (halved by fe::symmetric_half): the half must give the whole's
  // numbers to round-off, as evaluation.SymmetricHalf* requires of every other variant (1e-8).
  const SpineModel m = build_spine_model(with_backrest(cushion_spec(10.0), 25.0, 20.0));
  EvaluationOptions o;
  const EvaluationResult h = evaluate(m, o);
  o.symmetric_half = false;
  const EvaluationResult w = evaluate(m, o);
  ASSERT_TRUE(h.symmetric_half) << m.description;
  ASSERT_FALSE(w.symmetric_half);
  ASSERT_EQ(h.modes.size(), w.modes.size());
  for (std::size_t i = 0; i < w.modes.size(); ++i)
    EXPECT_NEAR(h.modes[i].frequency_hz, w.modes[i].frequency_hz, 1e-8 * w.modes[i].frequency_hz) << i;
  ASSERT_EQ(h.stht.size(), w.stht.size());
  for (std::size_t i = 0; i < w.stht.size(); ++i) EXPECT_NEAR(h.stht[i], w.stht[i], 1e-8 * w.stht_peak) << i;
  EXPECT_NEAR(h.stht_peak, w.stht_peak, 1e-8 * w.stht_peak);
  EXPECT_NEAR(h.static_mass_kg, w.static_mass_kg, 1e-8 * w.static_mass_kg);
  const double wt = w.static_mass_kg * fe::units::kg * fe::units::gravity;
  EXPECT_NEAR(h.seat.backrest.z(), w.seat.backrest.z(), 1e-8 * wt);
  EXPECT_NEAR(h.seat.pan.z(), w.seat.pan.z(), 1e-8 * wt);
  for (std::size_t d = 0; d < w.discs.size(); ++d)
    EXPECT_NEAR(h.discs[d].static_mpa, w.discs[d].static_mpa, 1e-8 * w.discs[d].max_mpa) << w.discs[d].level;
}

TEST(Seat, NoBackrestIsTheTissueSeat) {
  // The tissue seat with the new fields at their defaults is the tissue seat: the same posture (the
  // one-relation posture of the pan angle), nodes, elements and evaluation, bit for bit (the regression
  // tests of spine.SeatContact* and spine.Calibration* hold its numbers). A backrest poses the trunk by the
  // seat model's posture and adds its contacts.
  SpineModelSpec tissue;
  tissue.seat_contact = "tissue";
  tissue.seat_pan_angle_deg = 10.0;
  SpineModelSpec none = tissue;
  none.back_angle_deg.reset();
  none.lumbar_support_mm = 0.0;
  const SpineModel a = build_spine_model(tissue), b = build_spine_model(none);
  ASSERT_EQ(a.model.mesh.nodes.size(), b.model.mesh.nodes.size());
  for (std::size_t n = 0; n < a.model.mesh.nodes.size(); ++n)
    ASSERT_EQ(a.model.mesh.nodes[n], b.model.mesh.nodes[n]);
  ASSERT_EQ(a.model.mesh.blocks.size(), b.model.mesh.blocks.size());
  for (std::size_t k = 0; k < a.model.mesh.blocks.size(); ++k)
    EXPECT_EQ(a.model.mesh.blocks[k].connectivity, b.model.mesh.blocks[k].connectivity) << k;
  EXPECT_EQ(a.report.lumbar_lordosis_deg, seated_posture(default_anatomy(), 10.0).lumbar_lordosis_deg);
  EXPECT_EQ(a.description, b.description);
  const EvaluationResult ra = evaluate(a, EvaluationOptions{}), rb = evaluate(b, EvaluationOptions{});
  EXPECT_EQ(ra.stht, rb.stht);
  EXPECT_EQ(ra.stht_peak, rb.stht_peak);
  EXPECT_TRUE(a.report.backrest_contacts.empty());
  EXPECT_EQ(ra.seat.backrest, Eigen::Vector3d::Zero());
  const SpineModel c = build_spine_model(with_backrest(tissue, 25.0, 20.0));
  EXPECT_FALSE(c.report.backrest_contacts.empty());
  EXPECT_EQ(c.report.seat_contacts.size(), a.report.seat_contacts.size());
}

TEST(Seat, TheBackrestTakesMoreOfTheWeightAsItReclines) {
  // The trunk reclines with the backrest (the seat model's posture) and gravity presses it into the
  // backrest, whose normal turns upward: the backrest's normal force and its share of the vertical load
  // must rise with the back angle (Andersson & Oertengren 1974: lumbar load falls as the backrest
  // reclines).
  double last = -1.0, last_share = -1.0;
  for (double back : {20.0, 30.0, 40.0, 50.0}) {
    const SpineModel m = build_spine_model(with_backrest(cushion_spec(), back));
    const EvaluationResult r = evaluate(m, EvaluationOptions{});
    std::printf(
        "back %4.1f deg: %zu levels touch, backrest %.1f N vertical (%.1f N normal), pan %.1f N, "
        "share %.4f; STHT peak %.3f at %.2f Hz\n",
        back, m.report.backrest_contacts.size(), r.seat.backrest.z(), r.seat.backrest_normal_n,
        r.seat.pan.z(), r.seat.backrest_share, r.stht_peak, r.stht_peak_frequency_hz);
    EXPECT_GT(r.seat.backrest_normal_n, 0.0) << back;
    EXPECT_GT(r.seat.backrest_normal_n, last) << back;
    EXPECT_GT(r.seat.backrest_share, last_share) << back;
    last = r.seat.backrest_normal_n;
    last_share = r.seat.backrest_share;
  }
}

TEST(Seat, SeatedResonanceOnTheCushionIsReported) {
  // No tuning: the principal resonance the cushion seat gives, printed for docs/validation.md, with the
  // one check that it is the seated body's low-frequency resonance (below the rigid seat's 14-15 Hz axial
  // mode) and amplifies.
  for (const bool calibrated : {false, true})
    for (const bool backrest : {false, true}) {
      SpineModelSpec s = cushion_spec();
      if (calibrated) s.calibration = "seated";
      if (backrest) s = with_backrest(s, 25.0);
      const SpineModel m = build_spine_model(s);
      const EvaluationResult r = evaluate(m, EvaluationOptions{});
      double l4l5 = 0.0;
      for (const auto& d : r.discs)
        if (d.level == "L4-L5") l4l5 = d.static_mpa;
      std::printf(
          "%s: STHT peak %.3f at %.2f Hz, apparent-mass peak %.3f x static at %.2f Hz, L4-L5 %.3f MPa, "
          "backrest share %.4f\n",
          m.description.c_str(), r.stht_peak, r.stht_peak_frequency_hz,
          r.apparent_mass_peak_kg / r.static_mass_kg, r.apparent_mass_peak_frequency_hz, l4l5,
          r.seat.backrest_share);
      EXPECT_GT(r.stht_peak, 1.0) << m.description;
      EXPECT_LT(r.stht_peak_frequency_hz, 14.0) << m.description;
    }
}

TEST(Seat, InvalidSeatInputsNameTheField) {
  const auto rejects = [](const SpineModelSpec& s, const char* field) { expect_rejected(s, field); };
  rejects(with_backrest(cushion_spec(), -1.0), "back_angle_deg");
  rejects(with_backrest(cushion_spec(), 70.0), "back_angle_deg");
  rejects(with_backrest(cushion_spec(), std::nan("")), "back_angle_deg");
  rejects(with_backrest(cushion_spec(), 25.0, 50.0), "lumbar_support_mm");
  SpineModelSpec no_back = cushion_spec();
  no_back.lumbar_support_mm = 20.0;
  rejects(no_back, "lumbar_support_mm");
  SpineModelSpec s = cushion_spec();
  s.cushion_stiffness_n_per_mm3 = 0.0;
  rejects(s, "cushion_stiffness_n_per_mm3");
  s = cushion_spec();
  s.cushion_damping_n_s_per_mm3 = -1.0;
  rejects(s, "cushion_damping_n_s_per_mm3");
  SpineModelSpec tissue;
  tissue.seat_contact = "tissue";
  tissue.cushion_stiffness_n_per_mm3 = 1e-3;
  rejects(tissue, "cushion_stiffness_n_per_mm3");
}

// seat.json as outside input (tests/fuzz/fuzz_seat.cpp): the shipped file loads; a number beyond double
// (1e400: nlohmann's out_of_range at parse time, which escaped the loader as a json exception) and a
// wrong type are a std::runtime_error naming the file (corpus/fuzz_seat/regress_number_out_of_range).
TEST(SeatData, BadFilesAreRefusedNamingTheFile) {
  const std::string shipped = data_directory() + "/seat.json";
  EXPECT_FALSE(load_seat_data(shipped).backrest.levels.empty());
  const std::string path = ::testing::TempDir() + "/spine_seat_bad.json";
  const auto refused = [&](const std::string& text) {
    { std::ofstream(path) << text; }
    try {
      load_seat_data(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    } catch (...) {
      return std::string("an exception other than std::runtime_error");
    }
    return std::string("accepted");
  };
  std::ifstream in(shipped);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("\"mass_fraction\"");
  ASSERT_NE(at, std::string::npos);
  std::string huge = text;
  huge.insert(at, "\"x\": 1e400, ");
  const std::string e1 = refused(huge);
  EXPECT_NE(e1.find(path), std::string::npos) << e1;
  EXPECT_NE(e1.find("not valid JSON"), std::string::npos) << e1;
  const std::string e2 = refused(R"({"thigh": {"mass_fraction": "0.1"}})");
  EXPECT_NE(e2.find("thigh.mass_fraction"), std::string::npos) << e2;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace seatpan::spine
