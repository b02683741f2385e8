#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "seatpan/fe/material.hpp"

namespace seatpan::fe {

using Vec3 = Eigen::Vector3d;

// Element types the engine knows. Node counts in nodes_per_element().
enum class ElementType {
  Hex8,           // 8-node hexahedron (formulation in Section::hex)
  Tet4,           // 4-node linear tetrahedron
  Membrane4,      // 4-node quadrilateral membrane in 3-D (plane stress, thickness in Section)
  Truss2,         // 2-node axial bar (area in Section)
  Spring2,        // 2-node linear spring, line of action Section::direction (or the node-to-node axis)
  SpringGround,   // 1-node linear spring to the excited base (ground)
  Dashpot2,       // 2-node linear viscous damper
  DashpotGround,  // 1-node damper to the base
  PointMass,      // 1-node mass (and rotary inertia when the node carries rotations)
};

constexpr int nodes_per_element(ElementType t) {
  switch (t) {
    case ElementType::Hex8:
      return 8;
    case ElementType::Tet4:
      return 4;
    case ElementType::Membrane4:
      return 4;
    case ElementType::Truss2:
    case ElementType::Spring2:
    case ElementType::Dashpot2:
      return 2;
    case ElementType::SpringGround:
    case ElementType::DashpotGround:
    case ElementType::PointMass:
      return 1;
  }
  return 0;
}

const char* to_string(ElementType t);

enum class HexFormulation {
  BBar,  // mean-dilatation B-bar: no volumetric locking as nu -> 0.5 (the nucleus, nu = 0.4999)
  Full,  // plain 2x2x2 displacement formulation: locks; kept to demonstrate the difference in tests
};

// Section data of an element block: everything an element kernel needs beyond node coordinates and the
// material. Only the fields of the block's element type are read; the rest stay zero.
struct Section {
  double thickness = 0.0;         // Membrane4, mm
  double area = 0.0;              // Truss2, mm^2
  double stiffness = 0.0;         // Spring2 / SpringGround, N/mm
  double damping = 0.0;           // Dashpot2 / DashpotGround, N s/mm
  Vec3 direction = Vec3::Zero();  // springs/dashpots: unit line of action; zero = along node 1 -> node 2
  double mass = 0.0;              // PointMass, t
  Eigen::Matrix3d rotary_inertia = Eigen::Matrix3d::Zero();  // PointMass, t mm^2, about the node
  // Membrane4 with a FibreMembrane material: fibre angle in the element plane, measured from the
  // element's first edge (node 1 -> node 2) towards node 4. Mesh generators order nodes so that edge
  // 1-2 is the circumferential direction, which makes +-30 deg lamellae one constant per block.
  double fibre_angle_deg = 0.0;
  HexFormulation hex = HexFormulation::BBar;
  // Truss2 / Spring2: initial (stress-free) strain, e.g. negative for a pre-tensioned cable. This is how a
  // follower load is built: a cable along the spine's curve, pre-tensioned, compresses the column without
  // the buckling a dead load of the same size would cause.
  double initial_strain = 0.0;
  // Solids: a confined fluid-like core (the nucleus pulposus, nu = 0.4999, its pressure well above its shear
  // modulus). Its hydrostatic pressure pushes on the walls that confine it and is balanced there, so only
  // the deviatoric part of its initial stress enters the geometric stiffness. With the full hydrostatic
  // part, a linear solid whose pressure exceeds its shear modulus shows spurious internal "buckling" modes
  // (the O(sigma) ambiguity of the stress rate in the linearised tangent decides the outcome there).
  bool fluid_prestress = false;
  // Membranes: tension-field prestress. Only the tensile principal part of the initial stress enters the
  // geometric stiffness; compressive principal stresses are dropped. A membrane has no bending stiffness,
  // so with its compressive stress in K_G it wrinkles at the element scale: a mesh-dependent spurious
  // "buckling" that appears once the mesh resolves short wavelengths (the spine's fibre laminate at the
  // fine level). Tension-field theory (Wagner; membrane structures) is the usual remedy, and collagen
  // fibres, crimped, carry no compression of their own.
  bool tension_field_prestress = false;
};

// A set of elements of one type, material and section. Connectivity is flat: element e uses
// connectivity[e*npe .. e*npe+npe-1] (0-based node indices). Hex8 node order is the usual one
// (CalculiX C3D8 / VTK_HEXAHEDRON): bottom face 0-1-2-3 counter-clockwise seen from the top, top face 4-7.
struct ElementBlock {
  std::string name;
  ElementType type = ElementType::Hex8;
  int material = -1;  // index into Mesh::materials; -1 for springs, dashpots and masses
  Section section;
  std::vector<std::int32_t> connectivity;

  std::size_t size() const { return connectivity.size() / static_cast<std::size_t>(nodes_per_element(type)); }
  std::span<const std::int32_t> element(std::size_t e) const {
    const auto n = static_cast<std::size_t>(nodes_per_element(type));
    return {connectivity.data() + e * n, n};
  }
  void add(std::initializer_list<std::int32_t> nodes) { connectivity.insert(connectivity.end(), nodes); }
};

struct ElementRef {
  std::int32_t block = 0;
  std::int32_t element = 0;
  auto operator<=>(const ElementRef&) const = default;
};

// The geometry and topology of a model: nodes, materials, element blocks, and named sets. Names are
// anatomical in the spine model, e.g. node set "sacrum/base", element set "L4-L5/nucleus".
struct Mesh {
  std::vector<Vec3> nodes;  // mm
  std::vector<Material> materials;
  std::vector<ElementBlock> blocks;
  std::map<std::string, std::vector<std::int32_t>> node_sets;
  std::map<std::string, std::vector<ElementRef>> element_sets;

  std::int32_t add_node(const Vec3& x) {
    nodes.push_back(x);
    return static_cast<std::int32_t>(nodes.size() - 1);
  }
  int add_material(Material m) {
    materials.push_back(std::move(m));
    return static_cast<int>(materials.size() - 1);
  }
  // Returns the block index.
  int add_block(ElementBlock b) {
    blocks.push_back(std::move(b));
    return static_cast<int>(blocks.size() - 1);
  }
  std::size_t element_count() const {
    std::size_t n = 0;
    for (const auto& b : blocks) n += b.size();
    return n;
  }
};

}  // namespace seatpan::fe
