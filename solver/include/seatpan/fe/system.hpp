#pragma once
// System: the setup step of every analysis (deal.II's setup_system + assemble_system). It owns the
// DofMap, the Constraints and the Assembler of one Model and the assembled K, M, C over the independent
// dofs q, so that a pipeline (static preload -> K_G -> modal -> harmonic) assembles once and shares it.
// The Model must outlive the System.
#include <Eigen/Core>
#include <memory>

#include "seatpan/fe/assembler.hpp"
#include "seatpan/fe/constraints.hpp"
#include "seatpan/fe/dof_map.hpp"
#include "seatpan/fe/model.hpp"

namespace seatpan::fe {

struct SystemOptions {
  MassKind mass = MassKind::Consistent;
};

class System {
 public:
  explicit System(const Model& model, const SystemOptions& options = {});
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const Model& model() const { return model_; }
  const DofMap& dofs() const { return dofs_; }
  const Constraints& constraints() const { return constraints_; }
  const Assembler& assembler() const { return assembler_; }
  MassKind mass_kind() const { return options_.mass; }
  std::size_t size() const { return constraints_.size(); }  // number of independent dofs q

  const SparseMatrix& K() const { return K_; }  // elastic stiffness (no prestress)
  const SparseMatrix& M() const { return M_; }
  // Dashpots, on the shared pattern; with no dashpot elements in the model an empty matrix (no entries).
  const SparseMatrix& C() const { return C_; }

  // Rigid translation of the independent dofs by unit vector d (translations d, rotations 0):
  // the influence vector r of the participation factors Γ = φᵀ M r.
  Eigen::VectorXd rigid_translation(const Vec3& d) const;
  // The inertia of a base excitation a_g d, from one pass over the mass elements, with r_all the
  // translation d of EVERY node, fixed ones included (rotations 0):
  //  - load: Tᵀ M_all r_all, the inertia load is -a_g * load (includes the mass coupling to the moving base
  //    nodes);
  //  - supported_mass: r_allᵀ M_all r_all, every mass that moves with the base, fixed and slave dofs
  //    included (the f -> 0 limit of the apparent mass).
  struct BaseInertia {
    Eigen::VectorXd load;
    double supported_mass = 0.0;
  };
  BaseInertia base_inertia(const Vec3& d) const;

  Eigen::VectorXd expand(const Eigen::VectorXd& q) const { return constraints_.expand(q); }  // all dofs
  Eigen::VectorXcd expand(const Eigen::VectorXcd& q) const { return constraints_.expand(q); }
  // All-dof vector -> 3 per node (ux uy uz of node n at 3n..3n+2).
  Eigen::VectorXd nodal_translations(const Eigen::VectorXd& u_all) const;
  Eigen::VectorXcd nodal_translations(const Eigen::VectorXcd& u_all) const;
  std::string describe_q(Eigen::Index q) const;  // "node 12 uz", for error messages

 private:
  const Model& model_;
  SystemOptions options_;
  DofMap dofs_;
  Constraints constraints_;
  Assembler assembler_;
  SparseMatrix K_, M_, C_;
};

}  // namespace seatpan::fe
