// Modal superposition with few modes + residual correction vs the direct complex solve on the same
// damped model (many more dofs than modes), for accelerations and element-set pressures.
#include <gtest/gtest.h>

#include <iostream>

#include "models.hpp"
#include "seatpan/fe/analysis/harmonic_analysis.hpp"

using namespace seatpan::fe;
using namespace seatpan::fe::test;

namespace {
// Vertical column of 40 trusses (consistent mass) on the excited base, a point mass on top; modes at
// about 3, 9, 15, 21 ... Hz, so the 0.5-20 Hz band holds four of them.
Model truss_column() {
  Model model;
  const int n = 40;
  for (int i = 0; i <= n; ++i) model.mesh.add_node(Vec3(0, 0, 10.0 * i));
  const int mat = model.mesh.add_material(Material::isotropic("column", 236.0, 0.3, 1e-5));
  ElementBlock bar = make_block("column", ElementType::Truss2, mat);
  bar.section.area = 10.0;
  for (int i = 0; i < n; ++i) bar.add({i, i + 1});
  model.mesh.add_block(bar);
  ElementBlock top = make_block("head", ElementType::PointMass);
  top.section.mass = 0.002;
  top.connectivity = {n};
  model.mesh.add_block(top);
  model.mesh.node_sets["base"] = {0};
  model.mesh.node_sets["top"] = {n - 1, n};
  model.mesh.element_sets["lowest"] = {{0, 0}, {0, 1}};
  model.fixed.push_back({"base", {true, true, true, false, false, false}});
  model.fixed.push_back({"*", {true, true, false, false, false, false}});
  return model;
}

double max_relative_error(const std::vector<std::complex<double>>& a,
                          const std::vector<std::complex<double>>& ref) {
  double e = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) e = std::max(e, std::abs(a[k] - ref[k]) / std::abs(ref[k]));
  return e;
}
}  // namespace

// Reference: the direct UMFPACK solve of the full damped system (Rayleigh α = 1/s, β = 1e-3 s).
// Tolerance: 1 % at every one of 80 frequencies in 0.5-20 Hz, with 12 of 40 modes (up to ~70 Hz); the rest of
// the error is the dynamic part of the truncated modes + residual correction.
TEST(HarmonicTruncation, ModalWithResidualMatchesDirectWithinOnePercent) {
  const Model model = truss_column();
  const auto system = std::make_shared<const System>(model);
  const ModalResult modes = ModalAnalysis(system).solve({.count = 12});
  ASSERT_GT(modes.frequencies_hz[4], 20.0);
  HarmonicOptions o;
  for (int i = 0; i < 80; ++i) o.frequencies_hz.push_back(0.5 + 19.5 * i / 79.0);
  o.base_acceleration = 1386.9;  // 0.1 g RMS as amplitude
  o.rayleigh_alpha = 1.0;
  o.rayleigh_beta = 1e-3;
  o.node_sets = {"top"};
  o.element_sets = {"lowest"};
  const HarmonicAnalysis h(system);
  const HarmonicResult direct = h.solve_direct(o);
  const HarmonicResult modal = h.solve_modal(modes, o);
  o.residual_correction = false;
  const HarmonicResult truncated = h.solve_modal(modes, o);

  std::vector<std::complex<double>> a_direct, a_modal, a_trunc;
  for (std::size_t k = 0; k < o.frequencies_hz.size(); ++k) {
    a_direct.push_back(direct.set_acceleration[0][k].z());
    a_modal.push_back(modal.set_acceleration[0][k].z());
    a_trunc.push_back(truncated.set_acceleration[0][k].z());
  }
  const double e_acc = max_relative_error(a_modal, a_direct);
  const double e_p = max_relative_error(modal.set_pressure[0], direct.set_pressure[0]);
  const double e_p_trunc = max_relative_error(truncated.set_pressure[0], direct.set_pressure[0]);
  std::cout << "max relative error vs direct, 12 modes: acceleration " << e_acc << ", pressure " << e_p
            << " (without residual correction: acceleration " << max_relative_error(a_trunc, a_direct)
            << ", pressure " << e_p_trunc << ")\n";
  EXPECT_LT(e_acc, 0.01);
  EXPECT_LT(e_p, 0.01);
  EXPECT_LT(e_p, e_p_trunc);  // the correction is what makes the truncated basis accurate
  // Dynamic pressure is non-trivial: the base of the column carries the inertia of everything above.
  EXPECT_GT(std::abs(direct.set_pressure[0][0]), 0.0);
}

// The residual correction by iterative refinement on the shift-invert factor (ModalResult::solver, the
// Lanczos path) against the same correction from a factorisation of K of its own (a copy of the modal
// result without the solver). Both are K⁻¹F - ΦΛ⁻¹ΦᵀF; they may differ only by round-off, amplified by
// cond(K) in the subtraction of the second form: 1e-9 relative at every frequency.
TEST(HarmonicTruncation, RefinedResidualCorrectionEqualsFactorisedOne) {
  const Model model = truss_column();
  const auto system = std::make_shared<const System>(model);
  const ModalResult modes = ModalAnalysis(system).solve({.count = 6});
  ASSERT_TRUE(modes.solver) << "the truss column must take the Lanczos path";
  ModalResult own_factor = modes;
  own_factor.solver = nullptr;
  HarmonicOptions o;
  for (int i = 0; i < 40; ++i) o.frequencies_hz.push_back(0.5 + 19.5 * i / 39.0);
  o.base_acceleration = 1386.9;
  o.modal_damping = 0.2;
  o.node_sets = {"top"};
  o.element_sets = {"lowest"};
  const HarmonicAnalysis h(system);
  const HarmonicResult refined = h.solve_modal(modes, o);
  const HarmonicResult factorised = h.solve_modal(own_factor, o);
  std::vector<std::complex<double>> a_ref, a_fac;
  for (std::size_t k = 0; k < o.frequencies_hz.size(); ++k) {
    a_ref.push_back(refined.set_acceleration[0][k].z());
    a_fac.push_back(factorised.set_acceleration[0][k].z());
  }
  EXPECT_LT(max_relative_error(a_ref, a_fac), 1e-9);
  EXPECT_LT(max_relative_error(refined.set_pressure[0], factorised.set_pressure[0]), 1e-9);
  // Without any correction the two would differ by far more: the test can fail.
  o.residual_correction = false;
  const HarmonicResult truncated = h.solve_modal(modes, o);
  EXPECT_GT(max_relative_error(truncated.set_pressure[0], factorised.set_pressure[0]), 1e-6);
}
