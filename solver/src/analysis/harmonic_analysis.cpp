#include "seatpan/fe/analysis/harmonic_analysis.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "seatpan/fe/analysis/geometric_stiffness.hpp"
#include "seatpan/fe/analysis/stress_recovery.hpp"
#include "seatpan/fe/linear_solver.hpp"
#include "seatpan/fe/parallel_for.hpp"

namespace seatpan::fe {

namespace {

using Complex = std::complex<double>;

void validate_frequencies(const std::vector<double>& frequencies_hz) {
  if (frequencies_hz.empty()) throw std::invalid_argument("harmonic analysis: no frequencies given");
  for (const double f : frequencies_hz) {
    if (!std::isfinite(f) || f < 0.0) {
      throw std::invalid_argument("harmonic analysis: frequency " + std::to_string(f) +
                                  " Hz is not a finite value >= 0");
    }
  }
}

// Everything but the frequencies (ModalHarmonicSolver takes those per solve).
void validate_setup(const HarmonicOptions& o) {
  if (!o.direction.allFinite() || std::abs(o.direction.norm() - 1.0) > 1e-12) {
    throw std::invalid_argument("harmonic analysis: the excitation direction must be a unit vector");
  }
  if (!std::isfinite(o.base_acceleration))
    throw std::invalid_argument("harmonic analysis: base acceleration is not finite");
  for (const double v : {o.modal_damping, o.rayleigh_alpha, o.rayleigh_beta}) {
    if (!std::isfinite(v) || v < 0.0)
      throw std::invalid_argument("harmonic analysis: damping values must be finite and >= 0");
  }
  for (const double z : o.modal_damping_ratios) {
    if (!std::isfinite(z) || z < 0.0)
      throw std::invalid_argument("harmonic analysis: modal damping ratios must be finite and >= 0");
  }
}

void validate(const HarmonicOptions& o) {
  validate_frequencies(o.frequencies_hz);
  validate_setup(o);
}

using BaseInertia = System::BaseInertia;

// Total base reaction along d (HarmonicOptions::base_reaction). The dynamic forces on the body are the
// reactions at the fixed dofs and the forces of elements grounded on the base (SpringGround,
// DashpotGround, and the modal or Rayleigh damping, which this relative formulation also applies to
// u_rel, i.e. against the base). Every other element is invariant under a rigid translation (K_int r_all
// = 0, also K_G: it depends on displacement gradients only), and the rigid-coupling forces do no work
// on r_all, which satisfies the couplings. Projecting Newton's law M_all ü_abs = Σ forces on r_all
// therefore leaves only the base forces (global equilibrium, or the rate of change of the body's
// momentum along d):
//     F = r_allᵀ M_all ü_abs,   ü_abs = T q̈ + r_all a_g   (fixed dofs and slaves of fixed masters: T row 0)
//       = (Tᵀ M_all r_all)ᵀ q̈ + (r_allᵀ M_all r_all) a_g = bᵀ q̈ + m_s a_g,   q̈ = -ω² q.
// m_s a_g is the force that accelerates the masses on the base (point masses on fixed nodes or on slaves
// of a fixed reference node, the fixed nodes' share of every consistent mass matrix); bᵀ q̈ is linear in
// q, so it is one more row of the output operator. The row is b, not M r = Tᵀ M_all T r: a consistent
// mass element with a node on the base couples that node's acceleration a_g to the free nodes, and the
// fixed node's inertia responds to the free nodes' motion (b - M r ≠ 0 exactly there; test
// BaseReaction.ConsistentMassOnTheBase).
// Rows of O: the translations of every requested node, then every node-set average, then (base_reaction)
// the row bᵀ, as a linear map of the independent dofs (through T), so outputs cost one small product per
// frequency.
SparseMatrix output_operator(const System& system, const HarmonicOptions& o, const BaseInertia& inertia) {
  const DofMap& dofs = system.dofs();
  const Constraints& c = system.constraints();
  std::vector<Eigen::Triplet<double>> t;
  Eigen::Index row = 0;
  auto add_node = [&](std::int32_t node, double weight) {
    if (node < 0 || static_cast<std::size_t>(node) >= dofs.node_count()) {
      throw std::invalid_argument("harmonic analysis: output node " + std::to_string(node) +
                                  " does not exist");
    }
    for (int k = 0; k < 3; ++k) {
      for (const auto& e : c.row(dofs.dof(node, k)))
        t.emplace_back(row + k, e.column, weight * e.coefficient);
    }
  };
  for (const auto node : o.nodes) {
    add_node(node, 1.0);
    row += 3;
  }
  for (const auto& set : o.node_sets) {
    const auto nodes = DofMap::resolve_node_set(system.model(), set);
    if (nodes.empty()) throw std::invalid_argument("harmonic analysis: node set '" + set + "' is empty");
    for (const auto node : nodes) add_node(node, 1.0 / static_cast<double>(nodes.size()));
    row += 3;
  }
  if (o.base_reaction) {
    for (Eigen::Index q = 0; q < inertia.load.size(); ++q)
      if (inertia.load[q] != 0.0) t.emplace_back(row, q, inertia.load[q]);
    row += 1;
  }
  SparseMatrix O(row, static_cast<Eigen::Index>(system.size()));
  O.setFromTriplets(t.begin(), t.end());
  return O;
}

HarmonicResult make_result(const HarmonicOptions& o, double supported_mass) {
  HarmonicResult r;
  if (o.base_reaction) r.supported_mass = supported_mass;
  r.frequencies_hz = o.frequencies_hz;
  r.node_acceleration.assign(o.nodes.size(), {});
  r.set_acceleration.assign(o.node_sets.size(), {});
  r.set_stress.assign(o.element_sets.size(), {});
  r.set_pressure.assign(o.element_sets.size(), {});
  return r;
}

// Absolute accelerations from the relative displacement at the output rows: -ω² u_rel + a_g d; the base
// reaction from its row: -ω² bᵀ q + m_s a_g (output_operator).
void record_outputs(HarmonicResult& r, const HarmonicOptions& o, const Eigen::VectorXcd& u_out,
                    double omega) {
  const Eigen::Vector3cd base = (o.base_acceleration * o.direction).cast<Complex>();
  std::size_t k = 0;
  for (auto& series : r.node_acceleration)
    series.push_back(-omega * omega * u_out.segment<3>(3 * static_cast<Eigen::Index>(k++)) + base);
  for (auto& series : r.set_acceleration)
    series.push_back(-omega * omega * u_out.segment<3>(3 * static_cast<Eigen::Index>(k++)) + base);
  if (o.base_reaction)
    r.base_reaction.push_back(-omega * omega * u_out[u_out.size() - 1] +
                              r.supported_mass * o.base_acceleration);
}

void record_stress(HarmonicResult& r, std::size_t j, const Voigtc& s) {
  r.set_stress[j].push_back(s);
  r.set_pressure[j].push_back(-(s[0] + s[1] + s[2]) / 3.0);
}

// Dynamic (linear) set stress of a complex field over the independent dofs.
Voigtc set_stress(const System& system, const std::string& set, const Eigen::VectorXcd& q) {
  const Eigen::VectorXcd u = system.nodal_translations(system.expand(q));
  const Voigt re = StressRecovery::set_average(system.model(), set, u.real(), true);
  const Voigt im = StressRecovery::set_average(system.model(), set, u.imag(), true);
  return re.cast<Complex>() + Complex(0.0, 1.0) * im.cast<Complex>();
}

}  // namespace

HarmonicAnalysis::HarmonicAnalysis(const Model& model) : system_(std::make_shared<const System>(model)) {}
HarmonicAnalysis::HarmonicAnalysis(std::shared_ptr<const System> system) : system_(std::move(system)) {
  if (!system_) throw std::invalid_argument("HarmonicAnalysis: null system");
}

HarmonicResult HarmonicAnalysis::solve_modal(const ModalResult& modal, const HarmonicOptions& o) const {
  validate_frequencies(o.frequencies_hz);
  return prepare_modal(modal, o).solve(o.frequencies_hz);
}

ModalHarmonicSolver HarmonicAnalysis::prepare_modal(const ModalResult& modal,
                                                    const HarmonicOptions& o) const {
  return ModalHarmonicSolver(system_, modal, o);
}

ModalHarmonicSolver::ModalHarmonicSolver(std::shared_ptr<const System> system_ptr, const ModalResult& modal,
                                         const HarmonicOptions& o)
    : system_(std::move(system_ptr)), options_(o) {
  if (!system_) throw std::invalid_argument("ModalHarmonicSolver: null system");
  validate_setup(o);
  const System& system = *system_;
  const auto n = static_cast<Eigen::Index>(system.size());
  const Eigen::MatrixXd& Phi = modal.modes;
  const auto m = Phi.cols();
  if (Phi.rows() != n || m == 0 || modal.eigenvalues.size() != m) {
    throw std::invalid_argument("harmonic analysis: the modal result does not belong to this model (" +
                                std::to_string(Phi.rows()) + " dofs, expected " + std::to_string(n) + ")");
  }
  if (!modal.stiffness)
    throw std::invalid_argument("harmonic analysis: the modal result carries no stiffness");

  const BaseInertia inertia = system.base_inertia(o.direction);
  supported_mass_ = inertia.supported_mass;
  const Eigen::VectorXd F = -o.base_acceleration * inertia.load;
  lambda_ = modal.eigenvalues;
  const Eigen::VectorXd& lambda = lambda_;
  Fm_ = Phi.transpose() * F;

  // Modal damping matrix: projected dashpots + Rayleigh (α I + β Λ) + 2 ζ_j ω_j on the diagonal.
  Cm_ = Phi.transpose() * (system.C() * Phi);
  for (Eigen::Index j = 0; j < m; ++j) {
    const double zeta = static_cast<std::size_t>(j) < o.modal_damping_ratios.size()
                            ? o.modal_damping_ratios[static_cast<std::size_t>(j)]
                            : o.modal_damping;
    Cm_(j, j) +=
        o.rayleigh_alpha + o.rayleigh_beta * lambda[j] + 2.0 * zeta * std::sqrt(std::max(lambda[j], 0.0));
  }

  // Residual (static) correction for the truncated modes: (K⁻¹ - Σ φφᵀ/λ) F, frequency independent.
  Eigen::VectorXd residual = Eigen::VectorXd::Zero(n);
  if (o.residual_correction) {
    for (Eigen::Index j = 0; j < m; ++j) {
      if (!(lambda[j] > 0.0)) {
        throw SingularModelError(
            "harmonic analysis: the residual correction needs a positive definite stiffness, "
            "but mode " +
            std::to_string(j + 1) +
            " is a rigid-body mode; "
            "constrain the model or set residual_correction = false");
      }
    }
    bool refined = false;
    if (modal.solver) {
      // The residual K⁻¹F - ΦΛ⁻¹ΦᵀF is exactly K⁻¹F' for the deflated load F' = F - MΦΦᵀF (KΦ = MΦΛ,
      // Φ M-orthonormal), which avoids subtracting two nearly equal vectors. It is solved by iterative
      // refinement on the shift-invert factor A = K - σM the modal analysis left behind, instead of a
      // factorisation of K: x ← x + A⁻¹(F' - Kx) shrinks the component of modal index j by |σ|/(λ_j - σ),
      // and F' has nothing left in the retained modes, so each step gains about log10(λ_{m+1}/|σ|) digits.
      const Eigen::VectorXd Fd = F - system.M() * (Phi * Fm_);
      residual = modal.solver->solve(Fd);
      // Refine until a step no longer halves the correction: it has then reached the round-off floor of
      // the solve itself (about cond(K) ε, 1e-10 of x on the spine, after two steps). Accepted when that
      // floor is below 1e-8 of x.
      double last = HUGE_VAL;
      for (int step = 0; step < 20; ++step) {
        const Eigen::VectorXd dx = modal.solver->solve(Eigen::VectorXd(Fd - *modal.stiffness * residual));
        residual += dx;
        const double size = dx.norm();
        if (size <= 1e-14 * residual.norm() || size > 0.5 * last) {
          refined = std::min(size, last) <= 1e-8 * residual.norm();
          break;
        }
        last = size;
      }
      // Should refinement not converge (σ close to λ_1), the correction falls back to a factorisation of
      // K on the same solver.
    }
    if (!refined) {
      std::shared_ptr<CholeskySolver> solver = modal.solver;
      if (!solver)
        solver = std::make_shared<CholeskySolver>([&system](Eigen::Index q) { return system.describe_q(q); });
      solver->factorize(*modal.stiffness, "harmonic residual correction");
      residual = solver->solve(F) - Phi * (Fm_.array() / lambda.array()).matrix();
    }
  }

  const SparseMatrix O = output_operator(system, o, inertia);
  OPhi_ = O * Phi;
  Oresidual_ = O * residual;
  // Set stresses of every mode and of the residual (the last field), so each frequency is a small
  // product. The nodal fields are expanded once, not once per set. Fields and sets are independent, so
  // both loops run over the cores (each result is computed exactly as on one thread, and stored in its own
  // slot: the same numbers on any number of cores).
  if (!o.element_sets.empty()) {
    const auto fields = static_cast<std::size_t>(m) + 1;
    std::vector<Eigen::VectorXd> u(fields);
    parallel_for(
        fields,
        [&](std::size_t j) {
          const auto jj = static_cast<Eigen::Index>(j);
          u[j] = system.nodal_translations(system.expand(jj < m ? Eigen::VectorXd(Phi.col(jj)) : residual));
        },
        4, 1);
    std::vector<std::vector<Voigt>> stress(o.element_sets.size());
    parallel_for(
        stress.size(),
        [&](std::size_t k) {
          stress[k] = StressRecovery::set_averages_linear(system.model(), o.element_sets[k], u);
        },
        4, 1);
    for (const auto& s : stress) {
      Eigen::Matrix<double, 6, Eigen::Dynamic> S(6, m);
      for (Eigen::Index j = 0; j < m; ++j) S.col(j) = s[static_cast<std::size_t>(j)];
      mode_stress_.push_back(S);
      residual_stress_.push_back(s.back());
    }
  }
}

HarmonicResult ModalHarmonicSolver::solve(const std::vector<double>& frequencies_hz) const {
  validate_frequencies(frequencies_hz);
  HarmonicOptions o = options_;
  o.frequencies_hz = frequencies_hz;
  const auto m = lambda_.size();
  HarmonicResult r = make_result(o, supported_mass_);
  for (const double f : o.frequencies_hz) {
    const double w = 2.0 * std::numbers::pi * f;
    Eigen::MatrixXcd Z = Complex(0.0, w) * Cm_.cast<Complex>();
    for (Eigen::Index j = 0; j < m; ++j) Z(j, j) += lambda_[j] - w * w;
    const Eigen::VectorXcd eta = Z.partialPivLu().solve(Fm_.cast<Complex>());
    if (!eta.allFinite()) {
      throw SingularModelError("harmonic analysis: undamped resonance at " + std::to_string(f) +
                               " Hz (add modal, Rayleigh or dashpot damping)");
    }
    record_outputs(r, o, OPhi_.cast<Complex>() * eta + Oresidual_.cast<Complex>(), w);
    for (std::size_t j = 0; j < o.element_sets.size(); ++j) {
      record_stress(r, j, mode_stress_[j].cast<Complex>() * eta + residual_stress_[j].cast<Complex>());
    }
  }
  return r;
}

HarmonicResult HarmonicAnalysis::solve_direct(const HarmonicOptions& o, const StaticResult* prestress) const {
  validate(o);
  if (o.modal_damping != 0.0 || !o.modal_damping_ratios.empty()) {
    throw std::invalid_argument(
        "harmonic analysis: modal damping ratios exist only for modal superposition; "
        "the direct solve takes dashpots and Rayleigh damping (rayleigh_alpha/beta)");
  }
  const System& system = *system_;
  const SparseMatrix K = effective_stiffness(system, prestress);
  const SparseMatrix& M = system.M();
  const SparseMatrix& Cd = system.C();
  const bool dashpots = Cd.nonZeros() > 0;  // System::C() is empty without dashpot elements
  if (K.nonZeros() != M.nonZeros() || (dashpots && Cd.nonZeros() != M.nonZeros())) {
    throw std::logic_error("harmonic analysis: K, M and C do not share one pattern");
  }
  const BaseInertia inertia = system.base_inertia(o.direction);
  const Eigen::VectorXcd F = (-o.base_acceleration * inertia.load).cast<Complex>();
  const SparseMatrix O = output_operator(system, o, inertia);

  // Z = K + iω(C + αM + βK) - ω²M on the shared pattern.
  Eigen::SparseMatrix<Complex> Z = K.cast<Complex>();
  const auto nnz = K.nonZeros();
  ComplexLuSolver lu;
  HarmonicResult r = make_result(o, inertia.supported_mass);
  for (const double f : o.frequencies_hz) {
    const double w = 2.0 * std::numbers::pi * f;
    for (Eigen::Index k = 0; k < nnz; ++k) {
      const double kk = K.valuePtr()[k], mm = M.valuePtr()[k];
      const double cc = (dashpots ? Cd.valuePtr()[k] : 0.0) + o.rayleigh_alpha * mm + o.rayleigh_beta * kk;
      Z.valuePtr()[k] = Complex(kk - w * w * mm, w * cc);
    }
    lu.factorize(Z, "harmonic analysis at " + std::to_string(f) + " Hz");
    const Eigen::VectorXcd q = lu.solve(F);
    record_outputs(r, o, O.cast<Complex>() * q, w);
    for (std::size_t j = 0; j < o.element_sets.size(); ++j)
      record_stress(r, j, set_stress(system, o.element_sets[j], q));
  }
  return r;
}

}  // namespace seatpan::fe
