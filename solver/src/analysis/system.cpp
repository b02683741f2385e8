// System (seatpan/fe/system.hpp): the shared setup step of the analyses.
#include "seatpan/fe/system.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <thread>

namespace seatpan::fe {

System::System(const Model& model, const SystemOptions& options)
    : model_(model),
      options_(options),
      dofs_(model),
      constraints_(model, dofs_),
      assembler_(model, dofs_, constraints_) {
  // K and M are independent and each assembled in its own fixed element order (bit-for-bit the same as
  // one after the other): M on a second thread halves the largest share of the set-up on two cores.
  std::exception_ptr mass_error;
  std::thread mass([&] {
    try {
      M_ = assembler_.mass(options_.mass);
    } catch (...) {
      mass_error = std::current_exception();
    }
  });
  try {
    K_ = assembler_.stiffness();
  } catch (...) {
    mass.join();
    throw;
  }
  mass.join();
  if (mass_error) std::rethrow_exception(mass_error);
  // A model without dashpots (the FE spine: modal damping) gets an empty C rather than a copy of the
  // 45 MB pattern full of zeros.
  const bool dashpots = std::any_of(model.mesh.blocks.begin(), model.mesh.blocks.end(), [](const auto& b) {
    return (b.type == ElementType::Dashpot2 || b.type == ElementType::DashpotGround) && b.size() > 0;
  });
  C_ = dashpots ? assembler_.damping() : SparseMatrix(K_.rows(), K_.cols());
}

Eigen::VectorXd System::rigid_translation(const Vec3& d) const {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(size()));
  for (Eigen::Index q = 0; q < r.size(); ++q) {
    const int c = dofs_.component_of(constraints_.dof_of_column(q));
    if (c < 3) r[q] = d[c];
  }
  return r;
}

System::BaseInertia System::base_inertia(const Vec3& d) const {
  const Eigen::VectorXd f_all = assembler_.mass_times_translation(d, options_.mass);
  BaseInertia b{assembler_.reduce(f_all), 0.0};
  for (std::size_t n = 0; n < dofs_.node_count(); ++n)
    b.supported_mass += d.dot(Vec3(f_all.segment<3>(dofs_.dof(static_cast<std::int32_t>(n), 0))));
  return b;
}

namespace {
template <typename Vector>
Vector translations(const DofMap& dofs, const Vector& u_all) {
  if (static_cast<std::size_t>(u_all.size()) != dofs.size()) {
    throw std::invalid_argument("nodal_translations: vector has " + std::to_string(u_all.size()) +
                                " entries, expected " + std::to_string(dofs.size()));
  }
  Vector u(3 * static_cast<Eigen::Index>(dofs.node_count()));
  for (std::size_t n = 0; n < dofs.node_count(); ++n) {
    const auto first = dofs.dof(static_cast<std::int32_t>(n), 0);
    u.template segment<3>(3 * static_cast<Eigen::Index>(n)) = u_all.template segment<3>(first);
  }
  return u;
}
}  // namespace

Eigen::VectorXd System::nodal_translations(const Eigen::VectorXd& u_all) const {
  return translations(dofs_, u_all);
}
Eigen::VectorXcd System::nodal_translations(const Eigen::VectorXcd& u_all) const {
  return translations(dofs_, u_all);
}

std::string System::describe_q(Eigen::Index q) const {
  if (q < 0 || static_cast<std::size_t>(q) >= size()) return "dof " + std::to_string(q);
  return dofs_.describe(constraints_.dof_of_column(q));
}

}  // namespace seatpan::fe
