#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "evaluation_internal.hpp"
#include "seatpan/fe/linear_solver.hpp"
#include "seatpan/fe/symmetry.hpp"
#include "seatpan/fe/units.hpp"

namespace seatpan::spine {
namespace detail {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

PrestressedModes prestressed_modes(const SpineModel& model, int count, bool geometric_stiffness,
                                   fe::Eigensolver eigensolver, bool symmetric_half,
                                   fe::CancelCheck cancelled) {
  if (count < 1)
    throw std::invalid_argument(fmt::format("evaluation: mode count {} must be at least 1", count));
  PrestressedModes out;
  out.eigensolver = eigensolver;
  out.cancelled = std::move(cancelled);
  fe::throw_if_cancelled(out.cancelled, "before the system assembly");
  auto t0 = std::chrono::steady_clock::now();
  // The spine is its own mirror image about the sagittal plane, and so are gravity and the seat motion:
  // the half y >= 0 gives the same response (fe::symmetric_half checks the mesh; not for an asymmetric
  // or planar model, which is solved whole).
  std::optional<fe::SymmetricHalf> half;
  if (symmetric_half) half = fe::symmetric_half(model.model);
  if (half) {
    out.model = std::make_shared<const fe::Model>(std::move(half->model));
    out.symmetric_half = true;
  } else {
    // Not owned: the SpineModel outlives the evaluation.
    out.model = std::shared_ptr<const fe::Model>(&model.model, [](const fe::Model*) {});
  }
  out.system = std::make_shared<const fe::System>(*out.model);
  out.system_s = seconds_since(t0);
  fe::throw_if_cancelled(out.cancelled, "after the system assembly");
  // One solver for the whole pipeline: K (static) and K + K_G - σM (shift-invert) live on one pattern, so
  // they share one symbolic analysis and one factor allocation; the harmonic residual correction reuses
  // the shift-invert factor (through ModalResult::solver) by iterative refinement.
  const auto& system = out.system;
  auto solver =
      std::make_shared<fe::CholeskySolver>([system](Eigen::Index q) { return system->describe_q(q); });
  t0 = std::chrono::steady_clock::now();
  if (model.model.gravity.squaredNorm() > 0.0)
    out.preload = fe::static_analysis(*out.system, {.reactions = false}, solver.get());
  out.static_s = seconds_since(t0);
  fe::throw_if_cancelled(out.cancelled, "after the static preload");
  out.prestressed = out.preload.has_value() && geometric_stiffness;
  solve_modes(out, count, std::move(solver));
  return out;
}

void solve_modes(PrestressedModes& pm, int count, std::shared_ptr<fe::CholeskySolver> solver) {
  if (count < 1)
    throw std::invalid_argument(fmt::format("evaluation: mode count {} must be at least 1", count));
  fe::ModalOptions mo;
  // A lumped chain has fewer dofs than the modes asked for: all of its modes are then the answer.
  mo.count = std::min<int>(count, static_cast<int>(pm.system->size()));
  mo.eigensolver = pm.eigensolver;
  mo.shapes = false;  // the pipeline works on the independent dofs
  mo.cancelled = pm.cancelled;
  const auto t0 = std::chrono::steady_clock::now();
  pm.modal = fe::ModalAnalysis(pm.system).solve(mo, pm.prestress(), std::move(solver));
  pm.modal_s += seconds_since(t0);
}

std::vector<ModeInfo> mode_table(const fe::ModalResult& modal, double mass_factor) {
  std::vector<ModeInfo> out;
  for (std::size_t i = 0; i < modal.frequencies_hz.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    out.push_back(ModeInfo{modal.frequencies_hz[i], mass_factor * modal.effective_mass(r, 0) / fe::units::kg,
                           mass_factor * modal.effective_mass(r, 2) / fe::units::kg});
  }
  return out;
}

}  // namespace detail

std::vector<ModeInfo> modes(const SpineModel& model, int count, std::size_t* dofs, bool geometric_stiffness,
                            bool symmetric_half, bool* solved_half) {
  const auto pm = detail::prestressed_modes(model, count, geometric_stiffness, fe::Eigensolver::block_lanczos,
                                            symmetric_half);
  if (dofs) *dofs = pm.system->size();
  if (solved_half) *solved_half = pm.symmetric_half;
  return detail::mode_table(pm.modal, pm.mass_factor());
}

}  // namespace seatpan::spine
