#include "seatpan/fe/symmetry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace seatpan::fe {
namespace {

enum class Side : std::int8_t { Mirror = -1, Plane = 0, Kept = 1 };

// Coordinates rounded to a grid of the plane tolerance, to find a node's mirror by binary search.
using Key = std::array<std::int64_t, 3>;

// An element up to the order of its nodes: type, material and the sorted node list (padded with -1).
using ElementKey = std::array<std::int32_t, 10>;

ElementKey element_key(const ElementBlock& b, std::span<const std::int32_t> nodes) {
  ElementKey k;
  k.fill(-1);
  k[0] = static_cast<std::int32_t>(b.type);
  k[1] = b.material;
  std::copy(nodes.begin(), nodes.end(), k.begin() + 2);
  std::sort(k.begin() + 2, k.begin() + 2 + static_cast<std::ptrdiff_t>(nodes.size()));
  return k;
}

bool is_solid(ElementType t) { return t == ElementType::Hex8 || t == ElementType::Tet4; }

// What a plane element keeps: half of everything its section gives it (the other half belongs to the
// mirror side). Strains and directions are intensive and stay.
Section halved(Section s) {
  s.thickness *= 0.5;
  s.area *= 0.5;
  s.stiffness *= 0.5;
  s.damping *= 0.5;
  s.mass *= 0.5;
  s.rotary_inertia *= 0.5;
  return s;
}

// Which side of the plane each node lies on, and its mirror node (itself on the plane).
struct MirrorMap {
  double tol = 0.0;  // nodes within tol of y = 0 lie on the plane
  std::vector<Side> side;
  std::vector<std::int32_t> mirror;
  std::size_t plane_nodes = 0, mirror_nodes = 0;
};

// The outcome of a step: empty, or why the model is not its own mirror image.
using Defect = std::string;

Defect node_defect(const std::vector<Vec3>& nodes, std::size_t i, const char* what) {
  return fmt::format("node {} at ({:g}, {:g}, {:g}) mm has {}", i, nodes[i](0), nodes[i](1), nodes[i](2),
                     what);
}

// Sides, and the mirror of every node but the rigid-coupling reference nodes (matched by match_couplings:
// the two reference nodes of a facet articulation coincide, and so do the blocks they belong to).
Defect map_nodes(const Model& whole, const std::vector<bool>& reference, MirrorMap& map) {
  const auto& nodes = whole.mesh.nodes;
  Vec3 lo = nodes.front(), hi = nodes.front();
  for (const auto& x : nodes) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  map.tol = 1e-9 * std::max((hi - lo).maxCoeff(), 1.0);
  const double tol = map.tol;
  const auto key = [tol](const Vec3& x) {
    return Key{std::llround(x(0) / tol), std::llround(x(1) / tol), std::llround(x(2) / tol)};
  };
  map.side.resize(nodes.size());
  std::vector<std::pair<Key, std::int32_t>> by_position;  // the mirror side's nodes, sorted by position
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double y = nodes[i](1);
    map.side[i] = y > tol ? Side::Kept : y < -tol ? Side::Mirror : Side::Plane;
    if (map.side[i] == Side::Mirror) by_position.emplace_back(key(nodes[i]), static_cast<std::int32_t>(i));
    map.plane_nodes += map.side[i] == Side::Plane;
    map.mirror_nodes += map.side[i] == Side::Mirror;
  }
  if (map.plane_nodes == nodes.size()) return "every node lies on the plane y = 0";
  std::sort(by_position.begin(), by_position.end());

  // Coincident nodes (a reference node on a mesh node, say) are told apart by the blocks of the elements
  // they belong to, which the mirror keeps: a hash of the node's block numbers in ascending order
  // (blocks are visited in order, so each enters once).
  std::vector<std::uint64_t> blocks_of(nodes.size(), 1469598103934665603ull);
  std::vector<std::int32_t> last_block(nodes.size(), -1);
  for (std::size_t b = 0; b < whole.mesh.blocks.size(); ++b)
    for (auto n : whole.mesh.blocks[b].connectivity) {
      const auto ni = static_cast<std::size_t>(n);
      if (last_block[ni] == static_cast<std::int32_t>(b)) continue;
      last_block[ni] = static_cast<std::int32_t>(b);
      blocks_of[ni] = (blocks_of[ni] ^ (b + 1)) * 1099511628211ull;
    }

  // Rounding can put the mirror's key one grid step away, so the neighbouring keys are searched too.
  map.mirror.assign(nodes.size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (map.side[i] == Side::Plane) map.mirror[i] = static_cast<std::int32_t>(i);
    if (map.side[i] != Side::Kept || reference[i]) continue;
    const Vec3 m(nodes[i](0), -nodes[i](1), nodes[i](2));
    const Key k = key(m);
    std::vector<std::int32_t> found;
    const auto look = [&](const Key& at) {
      auto it = std::lower_bound(by_position.begin(), by_position.end(), std::pair{at, std::int32_t{-1}});
      for (; it != by_position.end() && it->first == at; ++it) {
        const auto ci = static_cast<std::size_t>(it->second);
        if (!reference[ci] && (nodes[ci] - m).norm() <= tol && blocks_of[ci] == blocks_of[i])
          found.push_back(it->second);
      }
    };
    look(k);
    for (int d = 0; d < 27 && found.empty(); ++d)
      if (d != 13) look(Key{k[0] + d % 3 - 1, k[1] + (d / 3) % 3 - 1, k[2] + d / 9 - 1});
    if (found.empty()) return node_defect(nodes, i, "no mirror node");
    if (found.size() > 1)
      return node_defect(nodes, i, "more than one mirror node (coincident nodes of the same blocks)");
    const auto mi = static_cast<std::size_t>(found.front());
    if (map.mirror[mi] >= 0) return node_defect(nodes, i, "the mirror node of another node");
    map.mirror[i] = found.front();
    map.mirror[mi] = static_cast<std::int32_t>(i);
  }
  return {};
}

// A coupling off the plane maps onto the coupling whose slaves are the mirror images of its slaves (its
// reference node onto that one's); a coupling on the plane onto itself. Then every node has its mirror.
Defect match_couplings(const Model& whole, const std::vector<bool>& reference, MirrorMap& map) {
  const auto& nodes = whole.mesh.nodes;
  std::map<std::vector<std::int32_t>, std::size_t> coupling_by_slaves;
  std::vector<std::vector<std::int32_t>> slaves(whole.rigid.size());
  for (std::size_t c = 0; c < whole.rigid.size(); ++c) {
    const auto& rc = whole.rigid[c];
    const auto set = whole.mesh.node_sets.find(rc.node_set);
    if (set == whole.mesh.node_sets.end())
      return fmt::format("rigid coupling '{}': unknown node set '{}'", rc.name, rc.node_set);
    for (auto n : set->second)
      if (n != rc.reference_node) {
        if (n < 0 || static_cast<std::size_t>(n) >= nodes.size() || reference[static_cast<std::size_t>(n)])
          return fmt::format("rigid coupling '{}': slave node {} is not a mesh node", rc.name, n);
        slaves[c].push_back(n);
      }
    std::sort(slaves[c].begin(), slaves[c].end());
    const auto r = static_cast<std::size_t>(rc.reference_node);
    for (auto n : slaves[c])
      if (map.side[r] != Side::Plane && map.side[static_cast<std::size_t>(n)] != map.side[r])
        return fmt::format(
            "rigid coupling '{}' has its reference node off the plane and slave node {} not on the "
            "reference's "
            "side",
            rc.name, n);
    if (map.side[r] == Side::Mirror) coupling_by_slaves[slaves[c]] = c;
  }
  for (std::size_t c = 0; c < whole.rigid.size(); ++c) {
    const auto& rc = whole.rigid[c];
    const auto r = static_cast<std::size_t>(rc.reference_node);
    if (map.side[r] == Side::Mirror) continue;
    std::vector<std::int32_t> image;
    for (auto n : slaves[c]) {
      if (map.mirror[static_cast<std::size_t>(n)] < 0)
        return node_defect(nodes, static_cast<std::size_t>(n), "no mirror node");
      image.push_back(map.mirror[static_cast<std::size_t>(n)]);
    }
    std::sort(image.begin(), image.end());
    if (map.side[r] == Side::Plane) {
      if (image != slaves[c])
        return fmt::format(
            "rigid coupling '{}' lies on the plane but its slaves are not their own mirror image", rc.name);
      continue;
    }
    const auto twin = coupling_by_slaves.find(image);
    if (twin == coupling_by_slaves.end())
      return node_defect(nodes, r,
                         "no mirror node (no rigid coupling has the mirror images of its coupling's slaves)");
    const auto t = static_cast<std::size_t>(whole.rigid[twin->second].reference_node);
    if ((nodes[t] - Vec3(nodes[r](0), -nodes[r](1), nodes[r](2))).norm() > map.tol || map.mirror[t] >= 0)
      return node_defect(nodes, r,
                         "no mirror node (the twin coupling's reference node is not at its mirror image)");
    map.mirror[r] = static_cast<std::int32_t>(t);
    map.mirror[t] = static_cast<std::int32_t>(r);
  }
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (map.side[i] == Side::Mirror && map.mirror[i] < 0) return node_defect(nodes, i, "no mirror node");
  return {};
}

// The side of every element (where[block][element]); every element off the plane must have its mirror
// image (same type, material and mirrored nodes) on the other side.
Defect classify_elements(const Model& whole, const MirrorMap& map, std::vector<std::vector<Side>>& where) {
  std::vector<ElementKey> dropped, kept;  // sorted below, for binary search
  where.assign(whole.mesh.blocks.size(), {});
  for (std::size_t b = 0; b < whole.mesh.blocks.size(); ++b) {
    const auto& block = whole.mesh.blocks[b];
    where[b].resize(block.size());
    for (std::size_t e = 0; e < block.size(); ++e) {
      int minus = 0, plus = 0;
      for (auto n : block.element(e)) {
        minus += map.side[static_cast<std::size_t>(n)] == Side::Mirror;
        plus += map.side[static_cast<std::size_t>(n)] == Side::Kept;
      }
      if (minus > 0 && plus > 0)
        return fmt::format(
            "element {} of block '{}' has nodes on both sides of y = 0 (the mesh is not split at the plane)",
            e, block.name);
      if (minus == 0 && plus == 0 && is_solid(block.type))
        return fmt::format("element {} of block '{}' is a solid with every node on the plane", e, block.name);
      where[b][e] = minus > 0 ? Side::Mirror : plus > 0 ? Side::Kept : Side::Plane;
      if (where[b][e] != Side::Plane)
        (minus > 0 ? dropped : kept).push_back(element_key(block, block.element(e)));
    }
  }
  std::sort(dropped.begin(), dropped.end());
  std::sort(kept.begin(), kept.end());
  for (std::size_t b = 0; b < whole.mesh.blocks.size(); ++b) {
    const auto& block = whole.mesh.blocks[b];
    for (std::size_t e = 0; e < block.size(); ++e) {
      if (where[b][e] == Side::Plane) continue;
      std::array<std::int32_t, 8> m{};
      const auto el = block.element(e);
      for (std::size_t i = 0; i < el.size(); ++i) m[i] = map.mirror[static_cast<std::size_t>(el[i])];
      const auto& other = where[b][e] == Side::Kept ? dropped : kept;
      if (!std::binary_search(other.begin(), other.end(), element_key(block, {m.data(), el.size()})))
        return fmt::format("element {} of block '{}' has no mirror element", e, block.name);
    }
  }
  return {};
}

// The half itself, from a checked mirror map.
Defect build_half(const Model& whole, const MirrorMap& map, const std::vector<std::vector<Side>>& where,
                  SymmetricHalf& out) {
  const auto& side = map.side;
  Model& half = out.model;
  half.gravity = whole.gravity;
  half.fixed = whole.fixed;
  half.mesh.nodes = whole.mesh.nodes;
  half.mesh.materials = whole.mesh.materials;
  half.mesh.node_sets = whole.mesh.node_sets;

  // Rigid couplings: one off the plane keeps its side (its twin is dropped); one on the plane keeps its
  // slaves on y >= 0, which follow its in-plane motion.
  std::vector<bool> slave(side.size(), false);
  for (const auto& rc : whole.rigid) {
    if (side[static_cast<std::size_t>(rc.reference_node)] == Side::Mirror) continue;
    half.rigid.push_back(rc);
    auto& kept = half.mesh.node_sets[rc.node_set];
    std::erase_if(kept, [&](std::int32_t n) { return side[static_cast<std::size_t>(n)] == Side::Mirror; });
    for (auto s : kept)
      if (s != rc.reference_node) slave[static_cast<std::size_t>(s)] = true;
  }

  // Blocks: the same blocks at the same indices without their mirror-side elements (so that the block
  // number of a surviving element stays valid), then one block of halved plane elements per block that
  // has any.
  const auto blocks = whole.mesh.blocks.size();
  std::vector<ElementBlock> planes;
  std::vector<std::vector<ElementRef>> new_ref(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const auto& block = whole.mesh.blocks[b];
    ElementBlock kept = block, on_plane = block;
    kept.connectivity.clear();
    on_plane.connectivity.clear();
    on_plane.name += "/on_plane";
    on_plane.section = halved(block.section);
    const auto plane_index = static_cast<std::int32_t>(blocks + planes.size());
    new_ref[b].assign(block.size(), ElementRef{-1, -1});
    for (std::size_t e = 0; e < block.size(); ++e) {
      const auto el = block.element(e);
      if (where[b][e] == Side::Kept) {
        new_ref[b][e] = {static_cast<std::int32_t>(b), static_cast<std::int32_t>(kept.size())};
        kept.connectivity.insert(kept.connectivity.end(), el.begin(), el.end());
      } else if (where[b][e] == Side::Plane) {
        new_ref[b][e] = {plane_index, static_cast<std::int32_t>(on_plane.size())};
        on_plane.connectivity.insert(on_plane.connectivity.end(), el.begin(), el.end());
      } else {
        ++out.dropped_elements;
      }
    }
    half.mesh.blocks.push_back(std::move(kept));
    if (!on_plane.connectivity.empty()) {
      out.halved_elements += on_plane.size();
      planes.push_back(std::move(on_plane));
    }
  }
  for (auto& p : planes) half.mesh.blocks.push_back(std::move(p));
  for (const auto& [name, refs] : whole.mesh.element_sets) {
    auto& kept = half.mesh.element_sets[name];
    for (const auto& r : refs) {
      const auto b = static_cast<std::size_t>(r.block), e = static_cast<std::size_t>(r.element);
      if (r.block < 0 || b >= blocks || r.element < 0 || e >= new_ref[b].size())
        return fmt::format("element set '{}' names element {} of block {}, which does not exist", name,
                           r.element, r.block);
      if (new_ref[b][e].block >= 0) kept.push_back(new_ref[b][e]);
    }
  }

  // The symmetry conditions on the plane (slaves follow their reference), and the empty mirror side fixed.
  std::vector<std::int32_t> plane, mirror_side;
  for (std::size_t i = 0; i < side.size(); ++i) {
    if (side[i] == Side::Plane && !slave[i]) plane.push_back(static_cast<std::int32_t>(i));
    if (side[i] == Side::Mirror) mirror_side.push_back(static_cast<std::int32_t>(i));
  }
  half.mesh.node_sets["symmetry/plane"] = std::move(plane);
  half.mesh.node_sets["symmetry/mirror_side"] = std::move(mirror_side);
  half.fixed.push_back({"symmetry/plane", {false, true, false, true, false, true}});
  half.fixed.push_back({"symmetry/mirror_side", {true, true, true, true, true, true}});
  out.plane_nodes = map.plane_nodes;
  out.mirror_nodes = map.mirror_nodes;
  return {};
}

}  // namespace

std::optional<SymmetricHalf> symmetric_half(const Model& whole, std::string* why_not) {
  const auto refuse = [why_not](Defect why) -> std::optional<SymmetricHalf> {
    if (why_not) *why_not = std::move(why);
    return std::nullopt;
  };
  const auto& nodes = whole.mesh.nodes;
  if (nodes.empty()) return refuse("the model has no nodes");
  for (const auto& block : whole.mesh.blocks)
    for (auto n : block.connectivity)
      if (n < 0 || static_cast<std::size_t>(n) >= nodes.size())
        return refuse(fmt::format("block '{}' refers to node {} (the model has {} nodes)", block.name, n,
                                  nodes.size()));
  std::vector<bool> reference(nodes.size(), false);
  for (const auto& rc : whole.rigid) {
    if (rc.reference_node < 0 || static_cast<std::size_t>(rc.reference_node) >= nodes.size())
      return refuse(
          fmt::format("rigid coupling '{}': reference node {} does not exist", rc.name, rc.reference_node));
    reference[static_cast<std::size_t>(rc.reference_node)] = true;
  }
  MirrorMap map;
  if (auto d = map_nodes(whole, reference, map); !d.empty()) return refuse(std::move(d));
  if (auto d = match_couplings(whole, reference, map); !d.empty()) return refuse(std::move(d));
  std::vector<std::vector<Side>> where;
  if (auto d = classify_elements(whole, map, where); !d.empty()) return refuse(std::move(d));
  SymmetricHalf out;
  if (auto d = build_half(whole, map, where, out); !d.empty()) return refuse(std::move(d));
  return out;
}

}  // namespace seatpan::fe
