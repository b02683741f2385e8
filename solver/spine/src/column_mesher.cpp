#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "column.hpp"
#include "seatpan/fe/units.hpp"

namespace seatpan::spine::detail {
namespace {

fe::Material iso(const std::string& name, const IsotropicData& d) {
  return fe::Material::isotropic(name, d.E, d.nu, d.density * fe::units::g_per_cm3);
}

}  // namespace

ColumnMesher::ColumnMesher(const AnatomyData& data, const MeshLevelData& level, const BuildOptions& options,
                           fe::Model& model)
    : data_(data),
      level_(level),
      options_(options),
      model_(model),
      section_(level.square, level.rings, level.nucleus_rings, data.nucleus_area_fraction,
               data.nucleus_posterior_offset) {
  auto& mesh = model_.mesh;
  const int cancellous = mesh.add_material(iso("cancellous bone", data.cancellous));
  const int posterior = mesh.add_material(iso("posterior bone", data.posterior));
  const int annulus = mesh.add_material(iso("annulus ground substance", data.annulus));
  // Without the nucleus, its cells are annulus ground substance: the disc of the "too soft" check.
  const int nucleus = options.nucleus ? mesh.add_material(iso("nucleus pulposus", data.nucleus)) : annulus;
  const int cortical = mesh.add_material(iso("cortical bone", data.cortical));
  const int endplate = mesh.add_material(iso("endplate", data.endplate));
  const FibreData& f = data.fibre;
  const int fibre = mesh.add_material(fe::Material::fibre_membrane(
      "annulus fibre laminate", f.E_fibre, f.E_transverse, f.G12, f.nu12, f.density * fe::units::g_per_cm3));
  // The follower cable is a muscle force, not tissue: modulus EA over a 1 mm^2 section, ligament density.
  m_cable_ = mesh.add_material(fe::Material::isotropic("follower cable", data.cable_EA, 0.3,
                                                       data.ligament_density * fe::units::g_per_cm3));

  fe::Section solid;
  solid.hex = fe::HexFormulation::BBar;
  b_cancellous_ = new_block("cancellous", fe::ElementType::Hex8, cancellous, solid);
  b_posterior_ = new_block("posterior", fe::ElementType::Hex8, posterior, solid);
  b_annulus_ = new_block("annulus", fe::ElementType::Hex8, annulus, solid);
  fe::Section core = solid;
  core.fluid_prestress = true;  // confined fluid-like core: see fe::Section::fluid_prestress
  b_nucleus_ = new_block("nucleus", fe::ElementType::Hex8, nucleus, core);
  fe::Section shell;
  shell.thickness = data.cortical.thickness;
  b_cortical_ = new_block("cortical shell", fe::ElementType::Membrane4, cortical, shell);
  shell.thickness = data.endplate.thickness;
  b_endplate_ = new_block("endplate", fe::ElementType::Membrane4, endplate, shell);
  if (options.fibres) {
    // The 1.5 mm laminate is split over the fibre surfaces inside the annulus, two coincident plies each.
    const int surfaces = level.rings - level.nucleus_rings - 1;
    fe::Section ply;
    ply.tension_field_prestress = true;  // see fe::Section::tension_field_prestress
    ply.thickness = f.total_thickness / (2.0 * surfaces);
    ply.fibre_angle_deg = f.fibre_angle_deg;
    b_fibre_pos_ = new_block("annulus fibres +", fe::ElementType::Membrane4, fibre, ply);
    ply.fibre_angle_deg = -f.fibre_angle_deg;
    b_fibre_neg_ = new_block("annulus fibres -", fe::ElementType::Membrane4, fibre, ply);
  }
}

int ColumnMesher::new_block(std::string name, fe::ElementType type, int material, fe::Section section) {
  fe::ElementBlock b;
  b.name = std::move(name);
  b.type = type;
  b.material = material;
  b.section = section;
  return model_.mesh.add_block(std::move(b));
}

std::int32_t ColumnMesher::add_element(int block, std::initializer_list<std::int32_t> nodes,
                                       std::initializer_list<std::string> sets) {
  auto& b = model_.mesh.blocks[static_cast<std::size_t>(block)];
  const auto e = static_cast<std::int32_t>(b.size());
  b.add(nodes);
  for (const auto& s : sets) model_.mesh.element_sets[s].push_back({block, e});
  return e;
}

void ColumnMesher::add_node_set(const std::string& name, std::vector<std::int32_t> nodes) {
  auto& set = model_.mesh.node_sets[name];
  set.insert(set.end(), nodes.begin(), nodes.end());
}

Eigen::Vector3d ColumnMesher::plane_point(const BoneFrame& f, double s, int node) const {
  const double a = (1.0 - s) * f.a_inf + s * f.a_sup;
  const double b = (1.0 - s) * f.b_inf + s * f.b_sup;
  const Eigen::Vector2d& u = section_.unit(node);
  return f.at(s) + a * u.x() * f.n + b * u.y() * f.y;
}

BoneMesh ColumnMesher::mesh_bone(const BoneFrame& f, const std::vector<std::int32_t>* shared_top) {
  auto& mesh = model_.mesh;
  BoneMesh bm;
  bm.name = f.name;
  bm.frame = f;
  const int nv = level_.vertebra_layers;
  const int nn = section_.node_count();
  for (int k = 0; k <= nv; ++k) {
    if (k == nv && shared_top) {
      bm.planes.push_back(*shared_top);
      continue;
    }
    std::vector<std::int32_t> plane(static_cast<std::size_t>(nn));
    for (int i = 0; i < nn; ++i)
      plane[static_cast<std::size_t>(i)] = mesh.add_node(plane_point(f, double(k) / nv, i));
    bm.planes.push_back(std::move(plane));
  }
  const std::string cancellous = f.name + "/cancellous", cortical = f.name + "/cortical",
                    endplate = f.name + "/endplate", bone = f.name + "/bone";
  const auto& cells = section_.cells();
  for (int k = 0; k < nv; ++k) {
    const auto& lo = bm.planes[static_cast<std::size_t>(k)];
    const auto& hi = bm.planes[static_cast<std::size_t>(k + 1)];
    for (const auto& c : cells)
      add_element(b_cancellous_,
                  {lo[c[0]], lo[c[1]], lo[c[2]], lo[c[3]], hi[c[0]], hi[c[1]], hi[c[2]], hi[c[3]]},
                  {cancellous, bone});
    // Cortical shell on the lateral surface; edge 1-2 circumferential as on every column membrane.
    const int R = section_.rings();
    for (int p = 0; p < section_.perimeter(); ++p) {
      const int a = section_.loop_node(R, p), b = section_.loop_node(R, p + 1);
      add_element(b_cortical_, {lo[a], lo[b], hi[b], hi[a]}, {cortical, bone});
    }
  }
  for (int k : {0, nv}) {
    const auto& pl = bm.planes[static_cast<std::size_t>(k)];
    for (const auto& c : cells)
      add_element(b_endplate_, {pl[c[0]], pl[c[1]], pl[c[2]], pl[c[3]]}, {endplate, bone});
  }

  if (f.posterior_length > 0.0) {
    // Posterior elements: one block extruded straight back from the posterior face of the body,
    // tapering in height to the spinous tip (laminae and processes are shorter than the body).
    const int m = section_.square(), np = level_.posterior_layers, R = section_.rings();
    const double tip = data_.posterior_tip_height_fraction;
    bm.posterior.assign(
        static_cast<std::size_t>(m + 1),
        std::vector<std::vector<std::int32_t>>(static_cast<std::size_t>(nv + 1),
                                               std::vector<std::int32_t>(static_cast<std::size_t>(np + 1))));
    for (int s = 0; s <= m; ++s)
      for (int k = 0; k <= nv; ++k) {
        const int cs = section_.loop_node(R, 2 * m + s);
        const std::int32_t wall = bm.planes[static_cast<std::size_t>(k)][static_cast<std::size_t>(cs)];
        bm.posterior[s][k][0] = wall;
        const double sk = double(k) / nv;
        const double a = (1.0 - sk) * f.a_inf + sk * f.a_sup;
        const double b = (1.0 - sk) * f.b_inf + sk * f.b_sup;
        const Eigen::Vector3d S = node(wall);
        const Eigen::Vector3d T = f.at(sk) - (a + f.posterior_length) * f.n + b * section_.unit(cs).y() * f.y;
        for (int r = 1; r <= np; ++r) {
          const double lam = double(r) / np;
          const double shrink = (1.0 - tip) * lam;  // fraction of the height offset removed
          const Eigen::Vector3d x = (1.0 - lam) * S + lam * T - shrink * (sk - 0.5) * f.height * f.t;
          bm.posterior[s][k][r] = mesh.add_node(x);
        }
      }
    const std::string post = f.name + "/posterior";
    for (int k = 0; k < nv; ++k)
      for (int s = 0; s < m; ++s)
        for (int r = 0; r < np; ++r) {
          const auto& P = bm.posterior;
          // (r, s) -> (r+1, s) -> (r+1, s+1) -> (r, s+1): posterior x lateral(-y) = +axis, counter-clockwise.
          add_element(b_posterior_,
                      {P[s][k][r], P[s][k][r + 1], P[s + 1][k][r + 1], P[s + 1][k][r], P[s][k + 1][r],
                       P[s][k + 1][r + 1], P[s + 1][k + 1][r + 1], P[s + 1][k + 1][r]},
                      {post, bone});
        }
  }

  std::vector<std::int32_t> all;
  for (const auto& pl : bm.planes) all.insert(all.end(), pl.begin(), pl.end());
  for (const auto& col : bm.posterior)
    for (const auto& row : col) all.insert(all.end(), row.begin() + 1, row.end());
  if (shared_top) {  // the shared plane belongs to the bone above it
    std::erase_if(all, [&](std::int32_t n) {
      return std::find(shared_top->begin(), shared_top->end(), n) != shared_top->end();
    });
  }
  add_node_set(f.name + "/nodes", std::move(all));
  add_node_set(f.name + "/bottom", bm.planes.front());
  add_node_set(f.name + "/top", bm.planes.back());
  add_node_set(f.name + "/mass_plane", bm.planes[static_cast<std::size_t>(bm.mass_plane())]);
  return bm;
}

void ColumnMesher::mesh_disc(const BoneMesh& below, const BoneMesh& above, const std::string& level) {
  auto& mesh = model_.mesh;
  const int nd = level_.disc_layers;
  const int nn = section_.node_count();
  std::vector<std::vector<std::int32_t>> planes{below.planes.back()};
  for (int k = 1; k < nd; ++k) {
    const double s = double(k) / nd;
    std::vector<std::int32_t> plane(static_cast<std::size_t>(nn));
    for (int i = 0; i < nn; ++i) {
      const auto lo = node(below.planes.back()[static_cast<std::size_t>(i)]);
      const auto hi = node(above.planes.front()[static_cast<std::size_t>(i)]);
      plane[static_cast<std::size_t>(i)] = mesh.add_node((1.0 - s) * lo + s * hi);
    }
    planes.push_back(std::move(plane));
  }
  planes.push_back(above.planes.front());

  const std::string nucleus = level + "/nucleus", annulus = level + "/annulus", fibres = level + "/fibres",
                    disc = level + "/disc";
  const auto& cells = section_.cells();
  for (int k = 0; k < nd; ++k) {
    const auto& lo = planes[static_cast<std::size_t>(k)];
    const auto& hi = planes[static_cast<std::size_t>(k + 1)];
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto& q = cells[c];
      const bool in_nucleus = section_.in_nucleus(static_cast<int>(c));
      add_element(in_nucleus ? b_nucleus_ : b_annulus_,
                  {lo[q[0]], lo[q[1]], lo[q[2]], lo[q[3]], hi[q[0]], hi[q[1]], hi[q[2]], hi[q[3]]},
                  {in_nucleus ? nucleus : annulus, disc});
    }
    if (options_.fibres)
      for (int j = section_.nucleus_rings() + 1; j < section_.rings(); ++j)
        for (int p = 0; p < section_.perimeter(); ++p) {
          const int a = section_.loop_node(j, p), b = section_.loop_node(j, p + 1);
          // Edge 1-2 circumferential, 1-4 axial: the +-30 deg plies are measured from the transverse plane.
          add_element(b_fibre_pos_, {lo[a], lo[b], hi[b], hi[a]}, {fibres, disc});
          add_element(b_fibre_neg_, {lo[a], lo[b], hi[b], hi[a]}, {fibres, disc});
        }
  }
  std::vector<std::int32_t> interior;
  for (std::size_t k = 1; k + 1 < planes.size(); ++k)
    interior.insert(interior.end(), planes[k].begin(), planes[k].end());
  if (!interior.empty()) add_node_set(level + "/interior_nodes", std::move(interior));
}

}  // namespace seatpan::spine::detail
