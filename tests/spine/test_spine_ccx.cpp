// CalculiX cross-check of the whole coarse spine: the model exported with write_inp and run by
// `ccx *FREQUENCY` must give our lowest 10 natural frequencies within 0.5 % (the figure).
//
// Reference: CalculiX 2.20, the independent code, on the identical mesh.
// Like-for-like variant (both codes solve this same variant): every hex is HexFormulation::Full, because
// ccx's C3D8 has no B-bar (with nu = 0.4999 in the nucleus a B-bar brick and a C3D8 differ by design),
// and the trusses are massless, because ccx expands a T3D2 into a hinged C3D8I bar whose section nodes
// give spurious local modes when it carries mass (ligament mass is grams against 40 kg). Everything else
// is the model as built: membranes with fibre orientations, rigid bodies with rotary inertia (written as
// six satellite masses), the facet and C1-C2 shear springs between coincident joint nodes on rigid
// bone patches (SPRINGA to a tied extra node), C1-C2 axial springs along their node axes, ground
// springs, the sagittal constraint. Unprestressed (no K_G), as ccx's plain *FREQUENCY step. The symmetric
// half that the evaluation solves is compared with the same whole deck.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "seatpan/fe/analysis/modal_analysis.hpp"
#include "seatpan/fe/io/ccx_runner.hpp"
#include "seatpan/fe/io/inp_writer.hpp"
#include "seatpan/fe/symmetry.hpp"
#include "seatpan/spine/spine_model.hpp"

namespace seatpan::spine {
namespace {

fe::Model like_for_like(fe::Model model) {
  auto& mesh = model.mesh;
  for (auto& b : mesh.blocks) {
    if (b.type == fe::ElementType::Hex8) b.section.hex = fe::HexFormulation::Full;
    if (b.type == fe::ElementType::Truss2 && b.material >= 0) {
      fe::Material massless = mesh.materials[static_cast<std::size_t>(b.material)];
      massless.name += " (massless)";
      massless.density = 0.0;
      mesh.materials.push_back(massless);
      b.material = static_cast<std::int32_t>(mesh.materials.size() - 1);
    }
  }
  return model;
}

void compare_coarse_spine_with_ccx(const std::string& seat_contact, const std::string& rib_cage = "none") {
  ASSERT_TRUE(fe::io::ccx_available()) << "ccx not found: install the Debian package calculix-ccx";
  SpineModelSpec spec;
  spec.mesh = "coarse";
  spec.seat_pan_angle_deg = 15.0;  // a posed posture with a tilted pan, not the straightest one
  spec.seat_contact = seat_contact;
  spec.rib_cage = rib_cage;
  const fe::Model model = like_for_like(build_spine_model(spec).model);
  constexpr int kModes = 10;

  fe::ModalOptions options;
  options.count = kModes;
  const auto ours = fe::ModalAnalysis(model).solve(options);
  // The evaluation solves the symmetric half (fe::symmetric_half): its modes are the whole model's
  // symmetric ones, so ccx's whole deck also checks that no antisymmetric mode lies among the lowest 10.
  std::string why;
  const auto half = fe::symmetric_half(model, &why);
  ASSERT_TRUE(half) << why;
  const auto ours_half = fe::ModalAnalysis(half->model).solve(options);

  std::ostringstream deck;
  fe::io::write_inp(deck, model, {"seatpan coarse spine, CalculiX cross-check", kModes, false});
  fe::io::CcxOptions ccx;
  ccx.threads = 1;
  const auto theirs = fe::io::run_ccx_frequency(deck.str(), ccx);

  ASSERT_GE(ours.frequencies_hz.size(), static_cast<std::size_t>(kModes));
  ASSERT_GE(theirs.frequencies_hz.size(), static_cast<std::size_t>(kModes));
  ASSERT_GE(ours_half.frequencies_hz.size(), static_cast<std::size_t>(kModes));
  std::cout << fmt::format("{:>5} {:>14} {:>18} {:>14} {:>10}\n", "mode", "seatpan (Hz)", "seatpan half (Hz)",
                           "ccx (Hz)", "diff (%)");
  for (int i = 0; i < kModes; ++i) {
    const double a = ours.frequencies_hz[static_cast<std::size_t>(i)];
    const double h = ours_half.frequencies_hz[static_cast<std::size_t>(i)];
    const double b = theirs.frequencies_hz[static_cast<std::size_t>(i)];
    std::cout << fmt::format("{:>5} {:>14.6f} {:>18.6f} {:>14.6f} {:>10.2e}\n", i + 1, a, h, b,
                             100 * (a - b) / b);
    EXPECT_NEAR(a, b, 0.005 * b) << "mode " << i + 1;
    EXPECT_NEAR(h, b, 0.005 * b) << "mode " << i + 1 << " of the half";
    EXPECT_NEAR(h, a, 1e-8 * a) << "mode " << i + 1 << ": the half against the whole";
  }
}

TEST(SpineCcx, CoarseSpineLowest10FrequenciesWithinHalfPercent) { compare_coarse_spine_with_ccx("rigid"); }

// The tissue seat adds a pelvis rigid body, contact springs along the pan normal and tangent, and the
// muscle springs as zero-length Spring2 to anchors on the pelvis.
TEST(SpineCcx, CoarseSpineOnTissueSeatLowest10FrequenciesWithinHalfPercent) {
  compare_coarse_spine_with_ccx("tissue");
}

// The rib cage adds one Spring2 per segment T1-T2 .. T9-T10 along its node pair between trunk-mass
// reference nodes (docs/model.md 16): their export and their stiffness in CalculiX's hands.
TEST(SpineCcx, CoarseSpineWithRibCageLowest10FrequenciesWithinHalfPercent) {
  compare_coarse_spine_with_ccx("rigid", "sternal");
}

}  // namespace
}  // namespace seatpan::spine
