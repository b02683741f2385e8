#include <fmt/format.h>
#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "seatpan/spine/lumped_models.hpp"

namespace seatpan::spine {

namespace {

// Absolute motion of every mass per unit seat displacement y: (K + iwC - w^2 M) x = (k_g + iw c_g) y with
// the ground links on the right-hand side, solved densely.
Eigen::VectorXcd absolute_motion(const LumpedSystem& s, double frequency_hz, const char* what) {
  if (!std::isfinite(frequency_hz) || frequency_hz <= 0.0)
    throw std::invalid_argument(fmt::format("{}: frequency {} Hz must be positive", what, frequency_hz));
  const auto n = static_cast<Eigen::Index>(s.masses_kg.size());
  const double w = 2.0 * std::numbers::pi * frequency_hz;
  const std::complex<double> iw(0.0, w);
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n, n);
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);  // per unit seat displacement
  for (Eigen::Index i = 0; i < n; ++i) A(i, i) -= w * w * s.masses_kg[static_cast<std::size_t>(i)];
  for (const auto& l : s.links) {
    const std::complex<double> z = l.stiffness_N_per_m + iw * l.damping_Ns_per_m;
    A(l.upper, l.upper) += z;
    if (l.lower < 0) {
      rhs(l.upper) += z;
    } else {
      A(l.lower, l.lower) += z;
      A(l.upper, l.lower) -= z;
      A(l.lower, l.upper) -= z;
    }
  }
  return A.fullPivLu().solve(rhs);
}

}  // namespace

// Written directly from Newton's law for each mass, in SI units, without any FE machinery, so that it is
// an independent check of the engine's assembly and harmonic solve.
std::complex<double> lumped_transmissibility(const LumpedSystem& s, double frequency_hz) {
  if (s.head < 0 || s.head >= static_cast<int>(s.masses_kg.size()))
    throw std::invalid_argument("lumped_transmissibility: head index out of range");
  return absolute_motion(s, frequency_hz, "lumped_transmissibility")(s.head);
}

// The seat force is what the seat links carry, (k + iwc)(y - x_upper) summed over the links to the seat;
// over the seat acceleration -w^2 y it is the apparent mass. (The engine gets it from the momentum
// balance instead: an independent route to the same number.)
std::complex<double> lumped_apparent_mass(const LumpedSystem& s, double frequency_hz) {
  const Eigen::VectorXcd x = absolute_motion(s, frequency_hz, "lumped_apparent_mass");
  const double w = 2.0 * std::numbers::pi * frequency_hz;
  std::complex<double> force(0.0, 0.0);  // per unit seat displacement, N/m
  for (const auto& l : s.links) {
    if (l.lower < 0)
      force += std::complex<double>(l.stiffness_N_per_m, w * l.damping_Ns_per_m) * (1.0 - x(l.upper));
  }
  return force / (-w * w);
}

}  // namespace seatpan::spine
