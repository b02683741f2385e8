// evaluation.*: one evaluation of the coarse FE spine (m50, 0 deg): the physics every posture must show.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "apparent_mass_bound.hpp"
#include "seatpan/spine/anatomy.hpp"
#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/mesh_measures.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace seatpan {
namespace {

const spine::SpineModel& coarse_spine() {
  static const spine::SpineModel model = [] {
    spine::SpineModelSpec spec;
    spec.mesh = "coarse";
    return spine::build_spine_model(spec);
  }();
  return model;
}

// The full pipeline as the issue specifies it: gravity preload -> K_G -> prestressed modes -> STHT. The
// nucleus blocks take only the deviatoric part of their initial stress into K_G (fe::Section::
// fluid_prestress); with the full hydrostatic part, a nucleus pressure (0.46-0.9 MPa) above its shear
// modulus (0.33 MPa) gave spurious internal buckling modes. See docs/validation.md.
const spine::EvaluationResult& coarse_result() {
  static const spine::EvaluationResult r = spine::evaluate(coarse_spine(), {});
  return r;
}

TEST(evaluation, CoarseSpinePrestressedPipelineIsStable) {
  const auto& r = coarse_result();
  EXPECT_TRUE(r.prestressed);
  EXPECT_EQ(r.modes.size(), 10u);
}

// The diagnostic option without K_G still runs, and the compressive preload softens: every one of the
// first four modes is lower with K_G than without it.
// The pipeline's cost model (docs/performance.md): one symbolic analysis and two numeric factorisations
// (K for the preload, K + K_G - σM for Lanczos); the residual correction refines on the second factor
// instead of a third. The step times are wall times inside the evaluation, so they cannot exceed it.
TEST(evaluation, CoarseSpinePipelineFactorisesTwice) {
  const auto& t = coarse_result().timing;
  EXPECT_EQ(t.factorisations, 2);
  EXPECT_GT(t.solves, 10);  // Lanczos and the refinement
  const double steps = t.system_s + t.static_s + t.modal_s + t.harmonic_setup_s + t.harmonic_s + t.pressure_s;
  EXPECT_GT(steps, 0.0);
  EXPECT_LE(steps, coarse_result().elapsed_s);
  EXPECT_LE(t.factorise_s + t.analyse_s + t.solve_s, steps);
}

TEST(evaluation, CoarseSpinePreloadSoftensTheModes) {
  spine::EvaluationOptions o;
  o.geometric_stiffness = false;
  const auto plain = spine::evaluate(coarse_spine(), o);
  EXPECT_FALSE(plain.prestressed);
  const auto& r = coarse_result();
  ASSERT_GE(plain.modes.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_LT(r.modes[i].frequency_hz, plain.modes[i].frequency_hz) << "mode " << i + 1;
}

TEST(evaluation, CoarseSpineRunsTheWholePipeline) {
  const auto& r = coarse_result();
  EXPECT_TRUE(r.prestressed);
  EXPECT_EQ(r.harmonic_method, "modal");
  EXPECT_GT(r.dofs, 0u);
  EXPECT_LT(r.dofs, 20000u);  // the coarse level
  ASSERT_EQ(r.modes.size(), 10u);
  for (std::size_t i = 1; i < r.modes.size(); ++i)
    EXPECT_GE(r.modes[i].frequency_hz, r.modes[i - 1].frequency_hz);
  EXPECT_GE(r.frequency_hz.size(), 200u);
  EXPECT_EQ(r.discs.size(), coarse_spine().discs.size());
}

// Quasi-static limit: at 0.5 Hz, far below the first vertical resonance, the head moves with the seat.
// Tolerance 10 %: the sagittal sway mode 1 (0.91 Hz, 2.5 kg of vertical effective mass) lies close
// above 0.5 Hz and adds some vertical head motion (measured 1.074).
TEST(evaluation, CoarseSpineSthtTendsToOneWithZeroPhaseAtLowFrequency) {
  const auto& r = coarse_result();
  EXPECT_NEAR(r.frequency_hz.front(), 0.5, 1e-12);
  EXPECT_NEAR(r.stht.front(), 1.0, 0.10);
  EXPECT_NEAR(r.phase_deg.front(), 0.0, 5.0);
  EXPECT_GT(r.stht_peak, 1.0);  // a resonance amplifies somewhere in 0.5-20 Hz
}

TEST(evaluation, CoarseSpinePointTransmissibilityIsExtraOutputOnly) {
  // Extra output rows of the same solve: the STHT is unchanged to the last bit, each curve lies on the
  // STHT's grid, starts at ~1 (the body moves with the seat at 0.5 Hz), and L5's trunk mass, one disc above
  // the rigid base, follows the seat within a few per cent below 10 Hz.
  spine::EvaluationOptions o;
  o.transmissibility_at = {"L5", "T6", "C4"};
  const auto r = spine::evaluate(coarse_spine(), o);
  const auto& r0 = coarse_result();
  ASSERT_EQ(r.stht.size(), r0.stht.size());
  for (std::size_t i = 0; i < r.stht.size(); ++i) EXPECT_EQ(r.stht[i], r0.stht[i]) << i;
  ASSERT_EQ(r.transmissibility.size(), 3u);
  for (const auto& p : r.transmissibility) {
    ASSERT_EQ(p.value.size(), r.frequency_hz.size()) << p.point;
    for (double v : p.value) EXPECT_TRUE(std::isfinite(v)) << p.point;
    EXPECT_NEAR(p.value.front(), 1.0, 0.10) << p.point;
  }
  EXPECT_EQ(r.transmissibility[0].point, "L5");
  for (std::size_t i = 0; i < r.frequency_hz.size() && r.frequency_hz[i] < 10.0; ++i)
    EXPECT_NEAR(r.transmissibility[0].value[i], 1.0, 0.08) << r.frequency_hz[i] << " Hz";
}

TEST(evaluation, UnknownTransmissibilityPointIsRejectedBeforeAnySolve) {
  for (const char* bad : {"T13", "head", "pelvis"}) {  // pelvis: the rigid seat has no pelvis body
    spine::EvaluationOptions o;
    o.transmissibility_at = {"T1", bad};
    try {
      spine::evaluate(coarse_spine(), o);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("transmissibility_at"), std::string::npos) << e.what();
    }
  }
}

TEST(evaluation, CoarseSpineOutputsAreFiniteAndNucleiAreCompressed) {
  const auto& r = coarse_result();
  for (const double s : r.stht) EXPECT_TRUE(std::isfinite(s) && s >= 0.0);
  for (const double p : r.phase_deg) EXPECT_TRUE(std::isfinite(p));
  for (const auto& m : r.modes) {
    EXPECT_TRUE(std::isfinite(m.frequency_hz) && m.frequency_hz > 0.0);
    EXPECT_GE(m.effective_mass_z_kg, 0.0);
  }
  for (const auto& d : r.discs) {
    EXPECT_GT(d.static_mpa, 0.0) << d.level;  // gravity compresses every disc
    EXPECT_GE(d.dynamic_mpa, 0.0) << d.level;
    EXPECT_TRUE(std::isfinite(d.max_mpa)) << d.level;
  }
  // Effective vertical masses cannot exceed the mass that vibrates.
  double mz = 0.0;
  for (const auto& m : r.modes) mz += m.effective_mass_z_kg;
  EXPECT_LE(mz, coarse_spine().report.masses.total_kg * 1.001);
}

// Driving-point apparent mass, rigid seat. (1) Its f -> 0 limit is every mass the seat carries: the head
// and upper-body point masses plus all the tissue from the paper's densities, including the sacrum
// elements that lie wholly on the fixed base (MassSummary::total_kg, 39.75 kg, leaves those out: it is
// the mass that vibrates). Reference: the model's own mass data, independent of the element mass
// matrices (tissue_mass_kg integrates ρ over element measures); 1e-7 relative: a warped Membrane4's
// mass matrix integrates over its projection on the mean plane, element_measure over the true surface
// (2.8e-8 of the mass on the coarse spine, 1 mg; the sacrum on the base is 70 g).
// (2) At fmin = 0.5 Hz it departs from that by the modes' dynamic response only: mode j (vertical
// effective mass m_j, r = f/f_j, modal damping ζ) adds m_j r² / (1 - r² + 2iζr), and the modes above the
// tenth (r <= f/f_10) at most (m_s - Σ m_j) r² / (1 - r²). The bound is evaluated from the run's own
// modal table, times 1.01 for the grams of tissue straddling the base, whose inertia coupling the
// effective masses (φᵀ M r) do not carry. A static mass of the free dofs only, or a wrong sign of the
// dynamic part, fails it. (3) The peak lies above the static mass (some mode amplifies).
TEST(evaluation, CoarseSpineApparentMassStartsAtTheSupportedMass) {
  const auto& model = coarse_spine();
  const auto& r = coarse_result();
  const double m_s = model.report.masses.head_kg + model.report.masses.upper_body_kg +
                     spine::tissue_mass_kg(model.model.mesh);
  EXPECT_NEAR(r.static_mass_kg, m_s, 1e-7 * m_s);
  EXPECT_GT(r.static_mass_kg, model.report.masses.total_kg);  // + the sacrum, on the base
  EXPECT_LT(r.static_mass_kg, model.report.masses.total_kg + 0.2);
  ASSERT_EQ(r.apparent_mass_kg.size(), r.frequency_hz.size());
  const double bound = seatpan::test::apparent_mass_low_frequency_bound(r, m_s);
  EXPECT_LT(bound, 0.05 * m_s);  // the check is a sharp one
  EXPECT_NEAR(r.apparent_mass_kg.front(), r.static_mass_kg, bound);
  EXPECT_NEAR(r.apparent_mass_phase_deg.front(), 0.0, std::asin(bound / m_s) * 180.0 / std::numbers::pi);
  EXPECT_GT(r.apparent_mass_peak_kg, r.static_mass_kg);
  EXPECT_GE(r.apparent_mass_peak_frequency_hz, r.frequency_hz.front());
  EXPECT_LE(r.apparent_mass_peak_frequency_hz, r.frequency_hz.back());
  for (const double a : r.apparent_mass_kg) EXPECT_LE(a, r.apparent_mass_peak_kg * (1.0 + 1e-12));
}

// modes() gives the same prestressed frequencies as the full evaluation.
// The modal step's two eigensolvers on the prestressed coarse spine: block Lanczos (the default) and
// Spectra's single-vector Lanczos give the same frequencies (1e-9), the same superposition and the same
// STHT peak and pressures (1e-8), and no fallback happened.
TEST(evaluation, CoarseSpineBlockLanczosAgreesWithSpectra) {
  const auto& r = coarse_result();
  spine::EvaluationOptions o;
  o.eigensolver = fe::Eigensolver::lanczos;
  const auto single = spine::evaluate(coarse_spine(), o);
  EXPECT_EQ(r.eigensolver, "block-lanczos");
  EXPECT_EQ(single.eigensolver, "lanczos");
  ASSERT_EQ(r.superposed_modes, single.superposed_modes);
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    EXPECT_NEAR(r.modes[i].frequency_hz, single.modes[i].frequency_hz, 1e-9 * single.modes[i].frequency_hz);
    EXPECT_NEAR(r.modes[i].effective_mass_z_kg, single.modes[i].effective_mass_z_kg, 1e-6);
  }
  EXPECT_NEAR(r.stht_peak, single.stht_peak, 1e-8 * single.stht_peak);
  EXPECT_NEAR(r.stht_peak_frequency_hz, single.stht_peak_frequency_hz, 1e-6 * single.stht_peak_frequency_hz);
  ASSERT_EQ(r.discs.size(), single.discs.size());
  for (std::size_t d = 0; d < r.discs.size(); ++d)
    EXPECT_NEAR(r.discs[d].max_mpa, single.discs[d].max_mpa, 1e-8 * single.discs[d].max_mpa);
}

TEST(evaluation, CoarseSpineModesAgreeWithEvaluation) {
  std::size_t dofs = 0;
  const auto m = spine::modes(coarse_spine(), 4, &dofs, true);
  const auto& r = coarse_result();
  EXPECT_EQ(dofs, r.dofs);
  ASSERT_EQ(m.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(m[i].frequency_hz, r.modes[i].frequency_hz, 1e-6 * r.modes[i].frequency_hz);
}

}  // namespace
}  // namespace seatpan

namespace seatpan {
namespace {

// Regression of the coarse m50 spine at 0 deg, full pipeline with K_G, measured 2026-12-15 (after the
// facet springs were made objective, docs/model.md 5, and the fibre laminate's K_G became a tension field,
// docs/model.md 8) with bench/spine/validation_study. The coarse level lies 9-13 % from the converged
// (fine) frequencies and L4-L5 pressure and 1.6 % from the STHT peak (docs/validation.md 6), so this is a
// regression, not an accuracy claim: 1 % on the frequencies and the STHT peak, 2 % on the pressure, well
// inside that discretisation error, flag a model change before it could hide in it.
TEST(evaluation, CoarseSpineRegression) {
  const auto& r = coarse_result();
  const double f_ref[4] = {1.003, 2.479, 3.468, 6.493};
  const double f_tol[4] = {0.01, 0.01, 0.01, 0.01};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(r.modes[i].frequency_hz, f_ref[i], f_tol[i] * f_ref[i]) << "mode " << i + 1;
  // Since 2026-12-16 with every mode below 2 fmax superposed (EvaluationOptions::mode_cutoff); the first 10
  // modes alone gave 1.5946 at 15.368 Hz, not converged in the mode count.
  EXPECT_NEAR(r.stht_peak, 1.4758, 0.01 * 1.4758);
  EXPECT_NEAR(r.stht_peak_frequency_hz, 14.297, 0.01 * 14.297);
  double l45 = -1.0;
  for (const auto& d : r.discs)
    if (d.level == "L4-L5") l45 = d.static_mpa;
  EXPECT_NEAR(l45, 0.4797, 0.02 * 0.4797);
}

}  // namespace
}  // namespace seatpan

namespace seatpan {
namespace {

// The calibration study (docs/validation.md 8) varies the stabilisation parameters in memory through
// build_spine_model(spec, data). An unchanged copy of the data must give the very same model, and the
// parameter must reach it: mode 1 is the head-neck mode, governed by the cervical muscle springs
// (measured 1.003 Hz -> 0.66 Hz at 0 N/mm), while the masses do not change.
// Convergence in the number of superposed modes: all modes below 2 fmax (the default) against all below
// 4 fmax. The STHT curve may move by 0.5 % at most; with the first 10 modes only the peak was 8 % off.
TEST(evaluation, CoarseSpineSthtIsConvergedInTheModeCount) {
  const auto& r = coarse_result();
  spine::EvaluationOptions o;
  o.mode_cutoff = 4.0;
  const auto more = spine::evaluate(coarse_spine(), o);
  EXPECT_GT(more.superposed_modes, r.superposed_modes);
  EXPECT_GE(r.superposed_modes, 10);
  EXPECT_NEAR(more.stht_peak, r.stht_peak, 0.005 * r.stht_peak);
  EXPECT_NEAR(more.stht_peak_frequency_hz, r.stht_peak_frequency_hz, 0.005 * r.stht_peak_frequency_hz);
  EXPECT_EQ(r.modes.size(), 10u);  // reported: EvaluationOptions::modes
}

TEST(evaluation, ExplicitAnatomyDataReachesTheModel) {
  spine::SpineModelSpec spec;
  spec.mesh = "coarse";
  spine::AnatomyData data = spine::default_anatomy();
  const auto same = spine::modes(spine::build_spine_model(spec, data), 4);
  const auto reference = spine::modes(spine::build_spine_model(spec), 4);
  ASSERT_EQ(same.size(), reference.size());
  for (std::size_t i = 0; i < same.size(); ++i)
    EXPECT_EQ(same[i].frequency_hz, reference[i].frequency_hz) << "mode " << i + 1;

  data.muscle_k.at("cervical") = 0.0;
  const auto model = spine::build_spine_model(spec, data);
  EXPECT_NEAR(model.report.masses.total_kg, spine::build_spine_model(spec).report.masses.total_kg, 1e-12);
  const auto softer = spine::modes(model, 4);
  EXPECT_LT(softer[0].frequency_hz, 0.8 * reference[0].frequency_hz);
  EXPECT_GT(softer[0].frequency_hz, 0.3 * reference[0].frequency_hz);  // still stable, same mode
}

// Cancellation (EvaluationOptions::cancelled): polled between the steps and at every block Lanczos step.
// A check that never fires counts the polls: at least the eight step boundaries. Firing at any one of them
// (the first, one in the middle, the last) stops the evaluation there with fe::Cancelled saying where;
// the result it would have given is not returned.
TEST(evaluation, CoarseSpineCancelCheckStopsInsideTheEvaluation) {
  int polls = 0;
  spine::EvaluationOptions o;
  o.cancelled = [&] { return ++polls < 0; };
  const auto r = spine::evaluate(coarse_spine(), o);
  EXPECT_DOUBLE_EQ(r.stht_peak, coarse_result().stht_peak);  // polling changes nothing
  const int total = polls;
  ASSERT_GE(total, 8);
  for (const int n : {1, total / 2, total}) {
    polls = 0;
    o.cancelled = [&polls, n] { return ++polls == n; };
    try {
      spine::evaluate(coarse_spine(), o);
      ADD_FAILURE() << "not cancelled at poll " << n << " of " << total;
    } catch (const fe::Cancelled& e) {
      EXPECT_EQ(polls, n);
      EXPECT_EQ(std::string(e.what()).rfind("cancelled inside an evaluation, ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace seatpan
