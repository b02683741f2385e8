#pragma once
// Mirror symmetry about the plane y = 0: a model that is its own mirror image, under loads and a base
// excitation that are too (gravity and seat motion in the x-z plane), has a mirror-symmetric response.
// That response is exactly the response of the half y >= 0 with the symmetry conditions on the plane
// (uy = rx = rz = 0), in which whatever lies on the plane (a midline ligament, a point mass, a spring)
// keeps half of its section. The half has about half the dofs, and a supernodal Cholesky factor of a
// column-like structure about a quarter of the entries (the separators halve), so every factorisation
// and solve of the evaluation pipeline gets cheaper.
//
// What the half cannot represent: the antisymmetric response. A symmetric excitation does not excite
// it, but the modes of the half are the symmetric modes only; a list of "the first N modes" of the
// whole model also holds antisymmetric ones if any lie that low (the spine's do not: see
// docs/validation.md §1 and tests/solver_analysis/symmetry_test.cpp). Extensive results (masses,
// reactions, effective masses) of the half are half of the whole model's; intensive ones (stresses,
// pressures, displacements, transmissibilities, frequencies) are equal.
#include <optional>
#include <string>

#include "seatpan/fe/model.hpp"

namespace seatpan::fe {

struct SymmetricHalf {
  // Same nodes and numbering as the whole model (so node indices and node-set names keep their meaning);
  // the nodes with y < 0 carry no element and are fixed (node set "symmetry/mirror_side"). The element
  // blocks are the whole model's minus the elements on the y < 0 side, plus one "<block>/on_plane" block
  // for each block with elements on the plane (their section halved). Element sets name the same
  // elements where they survive.
  Model model;
  std::size_t plane_nodes = 0, mirror_nodes = 0, halved_elements = 0, dropped_elements = 0;
};

// The half y >= 0 of a model that is mirror-symmetric about y = 0, or nullopt with the reason in
// *why_not: no node off the plane (nothing to gain: the lumped models), an element naming a missing
// node, a node without a mirror node, an element without a mirror element (same type and material), an
// element with nodes on both sides, a solid on the plane, or a rigid coupling that the mirror would not
// map onto itself or its twin. Nodes count as on the plane within 1e-9 of the model's extent. Sections
// are not compared: a model whose left and right sections differ (with mirrored nodes) is not caught
// here; the tests compare the half with the whole.
std::optional<SymmetricHalf> symmetric_half(const Model& whole, std::string* why_not = nullptr);

}  // namespace seatpan::fe
