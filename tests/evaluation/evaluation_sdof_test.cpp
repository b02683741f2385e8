// evaluation.*: the pipeline on models with exact answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "sdof.hpp"
#include "seatpan/spine/evaluation.hpp"
#include "seatpan/spine/lumped_models.hpp"

namespace seatpan {
namespace {

constexpr double m = 40.0, k = 4.0e4;  // f_n = 5.03 Hz, the seated whole-body resonance region

double critical(double zeta) { return 2.0 * zeta * std::sqrt(k * m); }

// Reference: the exact base-excitation peak (sdof.hpp). Tolerance 1e-6 relative on value and frequency:
// the evaluation zooms into the peak until the bracket is ~1e-8 of f, so what remains is the flatness of
// the maximum (value error ~ (df)^2).
class SdofPeak : public ::testing::TestWithParam<double> {};

TEST_P(SdofPeak, DirectSolveWithDashpotFindsTheExactPeak) {
  const double zeta = GetParam();
  const auto model = spine::build_reference_model(test::sdof_system(m, k, critical(zeta)));
  const auto r = spine::evaluate(model, {});
  const auto peak = test::sdof_peak(m, k, zeta);
  EXPECT_EQ(r.harmonic_method, "direct");
  EXPECT_NEAR(r.stht_peak, peak.value, 1e-6 * peak.value);
  EXPECT_NEAR(r.stht_peak_frequency_hz, peak.frequency_hz, 1e-6 * peak.frequency_hz);
}

// Modal damping zeta on the undamped spring-mass is the same oscillator as the dashpot c = 2 zeta sqrt(km).
TEST_P(SdofPeak, ModalSuperpositionWithModalDampingFindsTheExactPeak) {
  const double zeta = GetParam();
  const auto model = spine::build_reference_model(test::sdof_system(m, k, 0.0));
  spine::EvaluationOptions o;
  o.damping_ratio = zeta;
  const auto r = spine::evaluate(model, o);
  const auto peak = test::sdof_peak(m, k, zeta);
  EXPECT_EQ(r.harmonic_method, "modal");
  EXPECT_NEAR(r.stht_peak, peak.value, 1e-6 * peak.value);
  EXPECT_NEAR(r.stht_peak_frequency_hz, peak.frequency_hz, 1e-6 * peak.frequency_hz);
  // And the whole curve, modulus and phase (1e-9: modal and exact forms are algebraically identical).
  for (std::size_t i = 0; i < r.frequency_hz.size(); ++i) {
    const auto ref = test::sdof_transmissibility(m, k, critical(zeta), r.frequency_hz[i]);
    EXPECT_NEAR(r.stht[i], std::abs(ref), 1e-9 * std::abs(ref));
    EXPECT_NEAR(r.phase_deg[i], std::arg(ref) * 180.0 / std::numbers::pi, 1e-7);
  }
}

// The apparent mass of a base-excited SDOF is m T(f) (sdof.hpp: the seat force m a_mass over a_seat), so
// its curve is m times the STHT and its peak is m times the exact STHT peak, at the same frequency.
// Reference: the closed form; 1e-9 on the curve (modulus and phase), 1e-6 on the zoomed peak (as above).
// Both harmonic paths: direct with the dashpot, modal with modal damping ζ on the undamped oscillator.
TEST_P(SdofPeak, ApparentMassIsTheMassTimesTheTransmissibility) {
  const double zeta = GetParam();
  for (const bool modal : {false, true}) {
    const auto model = spine::build_reference_model(test::sdof_system(m, k, modal ? 0.0 : critical(zeta)));
    spine::EvaluationOptions o;
    if (modal) o.damping_ratio = zeta;
    const auto r = spine::evaluate(model, o);
    EXPECT_EQ(r.harmonic_method, modal ? "modal" : "direct");
    EXPECT_NEAR(r.static_mass_kg, m, 1e-12 * m);
    ASSERT_EQ(r.apparent_mass_kg.size(), r.frequency_hz.size());
    for (std::size_t i = 0; i < r.frequency_hz.size(); ++i) {
      const auto ref = m * test::sdof_transmissibility(m, k, critical(zeta), r.frequency_hz[i]);
      EXPECT_NEAR(r.apparent_mass_kg[i], std::abs(ref), 1e-9 * std::abs(ref));
      EXPECT_NEAR(r.apparent_mass_phase_deg[i], std::arg(ref) * 180.0 / std::numbers::pi, 1e-7);
    }
    const auto peak = test::sdof_peak(m, k, zeta);
    EXPECT_NEAR(r.apparent_mass_peak_kg, m * peak.value, 1e-6 * m * peak.value);
    EXPECT_NEAR(r.apparent_mass_peak_frequency_hz, peak.frequency_hz, 1e-6 * peak.frequency_hz);
  }
}

INSTANTIATE_TEST_SUITE_P(evaluation, SdofPeak, ::testing::Values(0.05, 0.2, 0.4));

// Low frequency: the body moves with the seat. At 0.5 Hz, r = 0.0994: |T| = 1 + O(r^2) (exact value from
// the formula, and within 1.1 % of 1), phase -> 0.
TEST(evaluation, LowFrequencySthtTendsToOne) {
  const auto model = spine::build_reference_model(test::sdof_system(m, k, critical(0.3)));
  const auto r = spine::evaluate(model, {});
  ASSERT_NEAR(r.frequency_hz.front(), 0.5, 1e-12);
  const auto ref = test::sdof_transmissibility(m, k, critical(0.3), 0.5);
  EXPECT_NEAR(r.stht.front(), std::abs(ref), 1e-10);
  EXPECT_NEAR(r.stht.front(), 1.0, 0.011);
  EXPECT_NEAR(r.phase_deg.front(), 0.0, 2.0);
  EXPECT_GT(r.elapsed_s, 0.0);
}

TEST(evaluation, OneModePerMassWithTheWholeMassEffective) {
  const auto model = spine::build_reference_model(test::sdof_system(m, k, 100.0));
  std::size_t dofs = 0;
  const auto modes = spine::modes(model, 10, &dofs);
  EXPECT_EQ(dofs, 1u);
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_NEAR(modes[0].frequency_hz, std::sqrt(k / m) / (2 * std::numbers::pi), 1e-9);
  EXPECT_NEAR(modes[0].effective_mass_z_kg, m, 1e-9 * m);
  EXPECT_NEAR(modes[0].effective_mass_x_kg, 0.0, 1e-12);
}

TEST(evaluation, InvalidOptionsAreRejected) {
  const auto model = spine::build_reference_model(test::sdof_system(m, k, 100.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto bad = [&](auto edit) {
    spine::EvaluationOptions o;
    edit(o);
    EXPECT_THROW(spine::evaluate(model, o), std::invalid_argument);
  };
  bad([](auto& o) { o.fmin_hz = 20.0; });
  bad([](auto& o) { o.fmin_hz = 5.0, o.fmax_hz = 5.0; });
  bad([](auto& o) { o.points = 1; });
  bad([&](auto& o) { o.fmax_hz = nan; });
  bad([&](auto& o) { o.rms_g = nan; });
  bad([](auto& o) { o.rms_g = 0.0; });
  bad([](auto& o) { o.modes = 0; });
  bad([](auto& o) { o.harmonic = "exact"; });
  bad([](auto& o) { o.damping_ratio = 1.5; });
  // direct needs dashpots
  const auto undamped = spine::build_reference_model(test::sdof_system(m, k, 0.0));
  spine::EvaluationOptions o;
  o.harmonic = "direct";
  EXPECT_THROW(spine::evaluate(undamped, o), std::invalid_argument);
}

TEST(evaluation, FrequencyGridIsSortedCoversTheBandAndClustersAtModes) {
  const auto f = spine::frequency_grid(0.5, 20.0, 200, {5.0, 30.0}, {0.01, 0.01});
  ASSERT_GE(f.size(), 200u);
  EXPECT_DOUBLE_EQ(f.front(), 0.5);
  EXPECT_DOUBLE_EQ(f.back(), 20.0);
  EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
  // 15 cluster points within 5 Hz +- 3 zeta f_n, none for the out-of-band 30 Hz mode.
  const auto near5 =
      std::count_if(f.begin(), f.end(), [](double x) { return std::abs(x - 5.0) <= 0.15 + 1e-12; });
  EXPECT_GE(near5, 15);
  EXPECT_EQ(f.size(), 215u);  // 5.0 is not on the uniform grid (0.5 + 19.5 i / 199)
  EXPECT_THROW(spine::frequency_grid(2.0, 1.0, 10, {}, {}), std::invalid_argument);
}

TEST(evaluation, DampingDataFileGivesAPublishedRatio) {
  const double z = spine::default_damping_ratio();
  EXPECT_GE(z, 0.3);  // the range of damping.json's sources (Wei & Griffin 0.31, Fairley & Griffin 0.475)
  EXPECT_LE(z, 0.5);
}

}  // namespace
}  // namespace seatpan
