#pragma once
// Internal to the evaluation: the shared pieces of evaluate() and modes().
#include <memory>
#include <optional>

#include "seatpan/fe/analysis/modal_analysis.hpp"
#include "seatpan/fe/analysis/static_analysis.hpp"
#include "seatpan/fe/system.hpp"
#include "seatpan/spine/evaluation.hpp"

namespace seatpan::spine::detail {

// The assembled system, the gravity preload (when the model has gravity) and the prestressed modes.
struct PrestressedModes {
  // The model the system was built from: the spine's own, or its symmetric half, which carries half of
  // every mass, reaction and effective mass of the whole body (mass_factor() scales them back).
  std::shared_ptr<const fe::Model> model;
  bool symmetric_half = false;
  double mass_factor() const { return symmetric_half ? 2.0 : 1.0; }
  std::shared_ptr<const fe::System> system;
  std::optional<fe::StaticResult> preload;
  fe::ModalResult modal;
  bool prestressed = false;  // K_G(preload) is part of the modal stiffness
  fe::Eigensolver eigensolver = fe::Eigensolver::block_lanczos;  // for solve_modes
  double system_s = 0.0, static_s = 0.0, modal_s = 0.0;          // wall time of the three steps
  fe::CancelCheck cancelled;  // polled between the steps and in the modal analysis (also by solve_modes)
  const fe::StaticResult* prestress() const { return prestressed ? &*preload : nullptr; }
};

PrestressedModes prestressed_modes(const SpineModel& model, int count, bool geometric_stiffness,
                                   fe::Eigensolver eigensolver = fe::Eigensolver::block_lanczos,
                                   bool symmetric_half = true, fe::CancelCheck cancelled = {});
// The modal step again with another mode count, on the same system, preload and solver (a null solver:
// ModalAnalysis makes its own). modal_s accumulates.
void solve_modes(PrestressedModes& pm, int count, std::shared_ptr<fe::CholeskySolver> solver);
std::vector<ModeInfo> mode_table(const fe::ModalResult& modal, double mass_factor);

}  // namespace seatpan::spine::detail
