// evaluation.SymmetricHalf*: the evaluation of the spine's symmetric half (the default,
// EvaluationOptions::symmetric_half) against the whole spine (the reference), coarse mesh. The half must
// be used for every variant of the model, and give every reported number of the whole model's evaluation
// to round-off, masses included (the half's are doubled): 1e-8 of each quantity's scale. The two systems
// have different dofs, so another elimination order and Lanczos basis; the largest difference measured
// was 4.9e-10 (the static C7-T1 pressure, f05 at 30 deg, relative to that disc's largest pressure).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace seatpan {
namespace {

void expect_close(double half, double whole, double scale, const std::string& what) {
  EXPECT_NEAR(half, whole, 1e-8 * std::max(std::abs(scale), 1e-300)) << what;
}

void expect_same_evaluation(const spine::SpineModelSpec& spec) {
  const auto model = spine::build_spine_model(spec);
  spine::EvaluationOptions o;
  const auto h = spine::evaluate(model, o);
  o.symmetric_half = false;
  const auto w = spine::evaluate(model, o);
  ASSERT_TRUE(h.symmetric_half) << model.description;
  ASSERT_FALSE(w.symmetric_half);
  EXPECT_LT(h.dofs, w.dofs * 3 / 4) << model.description;

  ASSERT_EQ(h.modes.size(), w.modes.size());
  double mass_scale = 0.0;
  for (const auto& m : w.modes)
    mass_scale = std::max({mass_scale, m.effective_mass_x_kg, m.effective_mass_z_kg});
  for (std::size_t i = 0; i < w.modes.size(); ++i) {
    const auto tag = model.description + ", mode " + std::to_string(i + 1);
    expect_close(h.modes[i].frequency_hz, w.modes[i].frequency_hz, w.modes[i].frequency_hz, tag);
    expect_close(h.modes[i].effective_mass_x_kg, w.modes[i].effective_mass_x_kg, mass_scale, tag + " m_x");
    expect_close(h.modes[i].effective_mass_z_kg, w.modes[i].effective_mass_z_kg, mass_scale, tag + " m_z");
  }
  EXPECT_EQ(h.superposed_modes, w.superposed_modes) << model.description;
  // The grid follows the modes, so it is the same grid; the peak refinement may place its last points a
  // hair apart, hence the peak's own tolerance.
  ASSERT_EQ(h.frequency_hz.size(), w.frequency_hz.size()) << model.description;
  for (std::size_t i = 0; i < w.frequency_hz.size(); ++i) {
    expect_close(h.stht[i], w.stht[i], w.stht_peak, model.description + " STHT");
    expect_close(h.apparent_mass_kg[i], w.apparent_mass_kg[i], w.static_mass_kg,
                 model.description + " M_app");
  }
  expect_close(h.stht_peak, w.stht_peak, w.stht_peak, model.description + " STHT peak");
  EXPECT_NEAR(h.stht_peak_frequency_hz, w.stht_peak_frequency_hz, 1e-6 * w.stht_peak_frequency_hz);
  expect_close(h.static_mass_kg, w.static_mass_kg, w.static_mass_kg, model.description + " static mass");
  expect_close(h.apparent_mass_peak_kg, w.apparent_mass_peak_kg, w.static_mass_kg, model.description);
  ASSERT_EQ(h.discs.size(), w.discs.size());
  for (std::size_t d = 0; d < w.discs.size(); ++d) {
    const auto tag = model.description + " " + w.discs[d].level;
    expect_close(h.discs[d].static_mpa, w.discs[d].static_mpa, w.discs[d].max_mpa, tag + " static");
    expect_close(h.discs[d].dynamic_mpa, w.discs[d].dynamic_mpa, w.discs[d].max_mpa, tag + " dynamic");
  }
}

TEST(evaluation, SymmetricHalfGivesTheWholeSpineEvaluation) {
  spine::SpineModelSpec spec;
  expect_same_evaluation(spec);
  spec.seat_pan_angle_deg = 30.0;
  spec.occupant = "f05";
  expect_same_evaluation(spec);
}

// Every option of the model keeps the mirror symmetry: the tissue seat's contact springs, the viscera
// column, the rib-cage struts, the forearms in the lap, and the seated calibration that combines them.
TEST(evaluation, SymmetricHalfGivesTheWholeEvaluationForEveryModelOption) {
  spine::SpineModelSpec spec;
  spec.seat_contact = "tissue";
  spec.seat_pan_angle_deg = 20.0;
  expect_same_evaluation(spec);
  spec = {};
  spec.viscera = "column";
  expect_same_evaluation(spec);
  spec = {};
  spec.calibration = "seated";
  expect_same_evaluation(spec);
}

TEST(evaluation, WholeSpineOnRequest) {
  spine::SpineModelSpec spec;
  const auto model = spine::build_spine_model(spec);
  std::size_t half = 0, whole = 0;
  const auto mh = spine::modes(model, 4, &half);
  const auto mw = spine::modes(model, 4, &whole, true, false);
  EXPECT_LT(half, whole);
  ASSERT_EQ(mh.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(mh[i].frequency_hz, mw[i].frequency_hz, 1e-8 * mw[i].frequency_hz);
}

}  // namespace
}  // namespace seatpan
