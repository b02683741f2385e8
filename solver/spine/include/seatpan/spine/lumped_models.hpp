#pragma once
// The seed paper's two lumped reference models (Table 1: the 7-DOF lumped-parameter model of the Patil
// family; Table 2: Kim, Kim & Yoon's 4-mass model), as data, as FE models built from the engine's springs,
// dashpots and point masses, and with their closed-form seat-to-head transmissibility and apparent mass.
//
// Both are one-dimensional (vertical) chains: a seat-pan angle has no meaning for them, and the
// evaluation returns the same curve for every angle (docs/reference-models.md).
#include <complex>
#include <string>
#include <vector>

#include "seatpan/spine/spine_model.hpp"

namespace seatpan::spine {

// One spring-dashpot pair in parallel between mass `upper` and mass `lower`; lower = -1 is the seat.
// SI units as printed in the paper's tables.
struct LumpedLink {
  std::string name;  // the paper's symbol, e.g. "k56/c56"
  int upper = 0;
  int lower = -1;
  double stiffness_N_per_m = 0.0;
  double damping_Ns_per_m = 0.0;
};

struct LumpedSystem {
  std::string name;                     // "lumped7" | "kim4"
  std::vector<std::string> mass_names;  // anatomical meaning, e.g. "head"
  std::vector<double> masses_kg;
  std::vector<LumpedLink> links;
  int head = -1;  // index of the mass whose acceleration is the STHT output
};

// Names accepted by build_reference_model(): {"lumped7", "kim4"}.
const std::vector<std::string>& reference_model_names();
bool is_reference_model(const std::string& name);

// The parameter tables. Throws std::invalid_argument for an unknown name (listing the known ones).
LumpedSystem lumped_system(const std::string& name);

// The lumped system as an fe::Model: one node per mass on the z axis (100 mm apart; the geometry is
// irrelevant to a 1-D chain), PointMass + Spring2/Dashpot2 along z between masses, SpringGround/
// DashpotGround to the seat, x and y of every node fixed so that only the vertical dof is free.
// Node i is mass i; node sets "mass/<name>" and "head"; no gravity, no discs.
SpineModel build_reference_model(const LumpedSystem& system);
SpineModel build_reference_model(const std::string& name);

// Closed form, independent of the FE engine: absolute motion x of the masses under a seat displacement
// y e^{iwt}, (K + iwC - w^2 M) x = (k_g + iw c_g) y with the ground links on the right-hand side, solved
// densely. Returns a_head / a_seat = x_head / y (complex; modulus = STHT, argument = phase).
std::complex<double> lumped_transmissibility(const LumpedSystem& system, double frequency_hz);
// Closed form of the vertical driving-point apparent mass, kg: the force the seat links transmit,
// sum over the links to the seat of (k + iwc)(y - x), over the seat acceleration -w^2 y. At low frequency it
// is the total mass; as a chain of masses on springs it peaks near the resonances that move the heavy masses.
std::complex<double> lumped_apparent_mass(const LumpedSystem& system, double frequency_hz);

}  // namespace seatpan::spine
