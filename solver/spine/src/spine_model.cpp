// build_spine_model: occupant and posture from the spec, then the column (bones, discs, joints),
// the masses, the stabilisation and the boundary conditions.
#include "seatpan/spine/spine_model.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "column.hpp"
#include "rib_cage.hpp"
#include "seatpan/fe/units.hpp"
#include "seatpan/spine/calibration.hpp"
#include "seatpan/spine/mesh_measures.hpp"

namespace seatpan::spine {
namespace {

using detail::BoneMesh;
using detail::ColumnMesher;

struct Occupant {
  double body_mass_kg = 0.0, stature_m = 0.0;
  std::string name;
};

Occupant resolve_occupant(const AnatomyData& data, const SpineModelSpec& spec) {
  const bool has_mass = spec.body_mass_kg != 0.0, has_stature = spec.stature_m != 0.0;
  if (has_mass || has_stature) {
    if (!std::isfinite(spec.body_mass_kg) || spec.body_mass_kg < 30.0 || spec.body_mass_kg > 200.0)
      throw std::invalid_argument(fmt::format(
          "body_mass_kg: {} is outside 30..200 kg (give both body_mass_kg and stature_m, or neither)",
          spec.body_mass_kg));
    if (!std::isfinite(spec.stature_m) || spec.stature_m < 1.2 || spec.stature_m > 2.2)
      throw std::invalid_argument(fmt::format(
          "stature_m: {} is outside 1.2..2.2 m (give both body_mass_kg and stature_m, or neither)",
          spec.stature_m));
    return {spec.body_mass_kg, spec.stature_m, "custom"};
  }
  const auto it = data.occupants.find(spec.occupant);
  if (it == data.occupants.end())
    throw std::invalid_argument("occupant: unknown preset '" + spec.occupant + "' (f05, m50, m95)");
  return {it->second.body_mass_kg, it->second.stature_m, spec.occupant};
}

const MeshLevelData& resolve_mesh(const AnatomyData& data, const std::string& mesh) {
  const auto it = data.mesh_levels.find(mesh);
  if (it == data.mesh_levels.end())
    throw std::invalid_argument("mesh: unknown level '" + mesh + "' (coarse, default, fine)");
  return it->second;
}

// Rotary inertia (t mm^2, global axes) of a uniform slab of extents depth x width x height (m) along the
// bone's n, y, t axes.
Eigen::Matrix3d slab_inertia(const BoneFrame& f, double kg, double depth, double width, double height) {
  const double I_n = kg * (width * width + height * height) / 12.0;
  const double I_y = kg * (depth * depth + height * height) / 12.0;
  const double I_t = kg * (width * width + depth * depth) / 12.0;
  Eigen::Matrix3d R;
  R.col(0) = f.n, R.col(1) = f.y, R.col(2) = f.t;
  const double kg_m2 = fe::units::kg * fe::units::m * fe::units::m;  // t mm^2 per kg m^2
  return R * Eigen::Vector3d(I_n, I_y, I_t).asDiagonal() * R.transpose() * kg_m2;
}

void validate_seat_contact(const SpineModelSpec& spec) {
  if (spec.seat_contact != "rigid" && spec.seat_contact != "tissue")
    throw std::invalid_argument("seat_contact: unknown '" + spec.seat_contact + "' (rigid, tissue)");
  if (!std::isfinite(spec.contact_stiffness_scale) || spec.contact_stiffness_scale <= 0.0)
    throw std::invalid_argument(
        fmt::format("contact_stiffness_scale: {} must be > 0", spec.contact_stiffness_scale));
}

void validate_rib_cage(const SpineModelSpec& spec) {
  if (spec.rib_cage != "none" && spec.rib_cage != "sternal")
    throw std::invalid_argument("rib_cage: unknown '" + spec.rib_cage + "' (none, sternal)");
  detail::require_rib_cage_factor(spec.rib_cage_stiffness_factor);  // 0: the data file's
}

void validate_arms(const SpineModelSpec& spec) {
  if (spec.arms != "shoulders" && spec.arms != "lap")
    throw std::invalid_argument("arms: unknown '" + spec.arms + "' (shoulders, lap)");
}

void validate_viscera(const SpineModelSpec& spec) {
  if (spec.viscera != "rigid" && spec.viscera != "column")
    throw std::invalid_argument("viscera: unknown '" + spec.viscera + "' (rigid, column)");
}

// Index in `frames` (bottom to top) of the bone `name`; throws naming the viscera data otherwise.
std::size_t frame_index(const std::vector<BoneFrame>& frames, const std::string& name) {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == name) return i;
  throw std::runtime_error("anatomy: viscera names an unknown bone '" + name + "'");
}

// Lowest natural frequency (Hz) of a chain of point masses (t) with both ends held still: link i joins
// mass i-1 (the fixed top for i = 0) to mass i, the last link joins the last mass to the fixed bottom.
double chain_lowest_hz(const std::vector<double>& mass_t, const std::vector<double>& link_k) {
  const auto n = static_cast<Eigen::Index>(mass_t.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), M = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    M(i, i) = mass_t[u];
    K(i, i) = link_k[u] + link_k[u + 1];
    if (i + 1 < n) K(i, i + 1) = K(i + 1, i) = -link_k[u + 1];
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
  return std::sqrt(es.eigenvalues()(0)) / (2.0 * std::numbers::pi);
}

// Turns v about the S1 centre (the origin) in the sagittal plane by alpha (rad) the way the pelvis rotates
// posteriorly: points below S1 move anteriorly.
Eigen::Vector3d rotate_posterior(const Eigen::Vector3d& v, double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  return {c * v.x() - s * v.z(), v.y(), s * v.x() + c * v.z()};
}

// A muscle-equivalent spring: fore-aft, at a vertebra's mass node, k in N/mm.
struct MuscleSpring {
  std::int32_t node = -1;
  double k = 0.0;
  std::string bone;
};

struct TissueSeat {
  std::int32_t pelvis_node = -1;
  double pelvis_kg = 0.0;
  std::vector<SeatContactPoint> points;
  std::vector<std::int32_t> seat_nodes;
  Eigen::Vector3d normal, tangent;
};

// The buttock-tissue seat: a pelvis rigid body (PointMass at its CoM, rigidly coupled to every sacrum
// node and to two contact points) on a normal and a tangential spring at each contact point, the seat
// node under it being fixed. The pan normal and tangent carry the pan angle into the contact.
// The muscle-equivalent springs measure each vertebra's fore-aft motion relative to the pelvis (with a
// rigid seat the ground is the pelvis): each gets an anchor node at its mass node, carried by the pelvis,
// so a rigid motion of pelvis and trunk together stretches no muscle.
TissueSeat add_tissue_seat(ColumnMesher& mesher, const AnatomyData& data, const Posture& posture,
                           const BoneFrame& sacrum, double ls, double ms, double stiffness_scale,
                           const std::vector<MuscleSpring>& muscles) {
  const SeatContactData& sc = data.seat_contact;
  const PostureData& pd = data.posture;
  constexpr double deg = std::numbers::pi / 180.0;
  const double theta = posture.pan_angle_deg * deg;
  TissueSeat seat;
  seat.normal = Eigen::Vector3d(-std::sin(theta), 0.0, std::cos(theta));
  seat.tangent = Eigen::Vector3d(std::cos(theta), 0.0, std::sin(theta));

  // Landmarks of the pelvis relative to the S1 centre: the hip axis as in the posture data; the ischial
  // contact straight below it on a level pan, turned with the pelvis by the pan's extra pelvic rotation.
  const double tilt = (pd.pelvic_tilt_standing_deg + posture.pelvic_rotation_deg) * deg;
  const Eigen::Vector3d hip =
      pd.pelvic_radius_mm * ls * Eigen::Vector3d(std::sin(tilt), 0.0, -std::cos(tilt));
  const double extra = (posture.pelvic_rotation_deg - pd.pelvic_rotation_chair_deg) * deg;
  const Eigen::Vector3d ischial =
      hip + rotate_posterior(Eigen::Vector3d(0.0, 0.0, -sc.ischial_below_hip_mm * ls), extra);
  // The thigh contact lies along the pan, at the same tissue depth as the ischial one.
  const Eigen::Vector3d thigh = ischial + sc.front_contact_spacing_mm * ls * seat.tangent;

  const double k_normal = sc.normal_stiffness * ls * stiffness_scale;  // EA/h of similar tissue: ~ length
  const double share[] = {sc.ischial_share, 1.0 - sc.ischial_share};
  const Eigen::Vector3d at[] = {ischial, thigh};
  const char* names[] = {"ischial", "thigh"};
  std::vector<std::int32_t> body_nodes;
  for (int i = 0; i < 2; ++i) {
    SeatContactPoint p;
    p.name = names[i];
    p.body_node = mesher.add_node(at[i]);
    p.seat_node = mesher.add_node(at[i] - sc.tissue_thickness_mm * ls * seat.normal);
    p.normal_k = share[i] * k_normal;
    p.shear_k = sc.shear_to_normal * p.normal_k;
    mesher.add_spring(p.body_node, p.seat_node, seat.normal, p.normal_k, "seat/" + p.name + "/normal",
                      "seat_contact");
    mesher.add_spring(p.body_node, p.seat_node, seat.tangent, p.shear_k, "seat/" + p.name + "/shear",
                      "seat_contact");
    body_nodes.push_back(p.body_node);
    seat.seat_nodes.push_back(p.seat_node);
    seat.points.push_back(p);
  }

  mesher.add_node_set("pelvis/coupled", mesher.mesh().node_sets.at("sacrum/nodes"));
  for (const MuscleSpring& m : muscles) {
    if (m.k <= 0.0) continue;
    const std::int32_t anchor = mesher.add_node(mesher.node(m.node));
    mesher.add_spring(m.node, anchor, Eigen::Vector3d::UnitX(), m.k, "muscle/" + m.bone, "muscles");
    body_nodes.push_back(anchor);
  }
  mesher.add_node_set("pelvis/coupled", body_nodes);
  seat.pelvis_kg = sc.pelvis_kg * ms;
  const Eigen::Vector3d com = sc.pelvis_com_hip_fraction * hip;
  const Eigen::Matrix3d inertia = slab_inertia(sacrum, seat.pelvis_kg, sc.pelvis_depth_m * ls,
                                               sc.pelvis_width_m * ls, sc.pelvis_height_m * ls);
  seat.pelvis_node =
      mesher.add_rigid_mass("pelvis", com, seat.pelvis_kg * fe::units::kg, inertia, "pelvis/coupled");
  mesher.add_node_set("pelvis/mass_ref", {seat.pelvis_node});
  mesher.add_node_set("seat", seat.seat_nodes);
  return seat;
}

}  // namespace

SpineModel build_spine_model(const SpineModelSpec& spec) {
  return build_spine_model(spec, default_anatomy());
}

SpineModel build_spine_model(const SpineModelSpec& spec, const AnatomyData& data) {
  if (!std::isfinite(spec.seat_pan_angle_deg) || spec.seat_pan_angle_deg < 0.0 ||
      spec.seat_pan_angle_deg > 40.0)
    throw std::invalid_argument(
        fmt::format("seat_pan_angle_deg: {} is outside 0..40 deg", spec.seat_pan_angle_deg));
  validate_seat_contact(spec);
  validate_viscera(spec);
  validate_rib_cage(spec);
  validate_arms(spec);
  if (spec.calibration != "none") {
    // A calibration fixes the options it was fitted with: a spec that also sets one of them would get a
    // body nobody fitted, so that is an error rather than a silent override.
    const SpineModelSpec plain;
    const auto require_default = [&](bool is_default, const char* field) {
      if (!is_default)
        throw std::invalid_argument(fmt::format("calibration: '{}' sets {} itself; leave {} at its default",
                                                spec.calibration, field, field));
    };
    require_default(spec.seat_contact == plain.seat_contact, "seat_contact");
    require_default(spec.contact_stiffness_scale == plain.contact_stiffness_scale, "contact_stiffness_scale");
    require_default(spec.viscera == plain.viscera, "viscera");
    require_default(spec.rib_cage == plain.rib_cage, "rib_cage");
    require_default(spec.rib_cage_stiffness_factor == plain.rib_cage_stiffness_factor,
                    "rib_cage_stiffness_factor");
    require_default(spec.arms == plain.arms, "arms");
    const Calibration c = load_calibration(spec.calibration);
    SpineModelSpec fitted = spec;
    fitted.calibration = "none";
    fitted.seat_contact = c.seat_contact;
    fitted.contact_stiffness_scale = c.contact_stiffness_scale;
    fitted.rib_cage = c.rib_cage;
    fitted.rib_cage_stiffness_factor = c.rib_cage_stiffness_factor;
    fitted.arms = c.arms;
    AnatomyData d = data;
    d.masses.arms_lap_share = c.arms_lap_share;
    for (const auto& [region, k] : c.muscle_k) {
      if (!d.muscle_k.contains(region))
        throw std::runtime_error("calibration '" + c.name + "': unknown muscle_k region '" + region + "'");
      d.muscle_k[region] = k;
    }
    SpineModel m = build_spine_model(fitted, d);
    m.calibration = c.name;
    m.modal_damping_ratio = c.modal_damping_ratio;
    m.description += fmt::format(", calibration '{}' (modal damping {:.3g})", c.name, c.modal_damping_ratio);
    return m;
  }
  if (spec.arms == "lap") {
    // The same model with the lap share of the arms taken off T1-T4: every other number unchanged, and
    // the follower load, sized on the weight above each level, follows.
    AnatomyData lap = data;
    lap.masses.arms_kg *= 1.0 - data.masses.arms_lap_share;
    SpineModelSpec on_shoulders = spec;
    on_shoulders.arms = "shoulders";
    SpineModel m = build_spine_model(on_shoulders, lap);
    m.arms = "lap";
    m.masses.lap_kg =
        data.masses.arms_lap_share * data.masses.arms_kg * (m.body_mass_kg / data.reference_body_mass_kg);
    m.description += fmt::format(", hands in the lap ({:.2f} kg of the arms on the thighs)", m.masses.lap_kg);
    return m;
  }
  const MeshLevelData& level = resolve_mesh(data, spec.mesh);
  const Occupant occ = resolve_occupant(data, spec);
  const double ls = occ.stature_m / data.reference_stature_m;        // length scale
  const double ms = occ.body_mass_kg / data.reference_body_mass_kg;  // mass scale

  SpineModel sm;
  sm.mesh_level = spec.mesh;
  sm.body_mass_kg = occ.body_mass_kg;
  sm.stature_m = occ.stature_m;
  const Posture posture = seated_posture(data, spec.seat_pan_angle_deg);
  sm.pelvis_rotation_deg = posture.pelvic_rotation_deg;
  sm.sacral_slope_deg = posture.sacral_slope_deg;
  sm.lumbar_lordosis_deg = posture.lumbar_lordosis_deg;
  sm.thoracic_kyphosis_deg = posture.thoracic_kyphosis_deg;
  sm.cervical_lordosis_deg = posture.cervical_lordosis_deg;
  const std::vector<BoneFrame> frames = place_bones(data, posture, ls);

  detail::BuildOptions options;
  options.length_scale = ls;
  ColumnMesher mesher(data, level, options, sm.model);
  const std::size_t nb = frames.size();
  std::vector<BoneMesh> bones(nb);
  bones[1] = mesher.mesh_bone(frames[1]);                            // sacrum
  bones[0] = mesher.mesh_bone(frames[0], &bones[1].planes.front());  // coccyx hangs from it
  bones[1].rigid = true;  // the base (rigid seat) or part of the pelvis rigid body (tissue seat)
  for (std::size_t i = 2; i < nb; ++i) bones[i] = mesher.mesh_bone(frames[i]);
  for (const auto& f : frames) sm.bones.push_back(f.name);

  for (std::size_t k = 0; k < data.joints.size(); ++k) {
    const JointData& j = data.joints[k];
    const BoneMesh& below = bones[k + 1];
    const BoneMesh& above = bones[k + 2];
    if (j.level == "C1-C2") {
      mesher.add_atlanto_axial(below, above);
    } else {
      mesher.mesh_disc(below, above, j.level);
      mesher.add_facets(below, above, j);
      sm.discs.insert(sm.discs.begin(), DiscInfo{j.level, j.level + "/nucleus"});
    }
    mesher.add_ligaments(below, above, j.level);
  }

  // Upper-body masses: each vertebra (L5..C1) carries its trunk slice, arms and neck shares on a
  // rigid reference node anterior of its body's mid-height, coupled to the body's middle plane.
  const MassData& md = data.masses;
  std::vector<double> lumped(nb, 0.0);
  const bool tissue = spec.seat_contact == "tissue";
  const bool column = spec.viscera == "column";
  // viscera = column: the share of each column level's trunk slice that rides on the column instead.
  std::vector<double> viscera_kg(nb, 0.0);
  if (column)
    for (const VisceraLevelData& v : data.viscera.levels) {
      double slice = 0.0;
      for (const auto& t : md.trunk)
        if (t.bone == v.bone) slice += t.mass_kg;
      if (!(slice > 0.0))
        throw std::runtime_error("anatomy: viscera level " + v.bone + " has no trunk slice");
      viscera_kg[frame_index(frames, v.bone)] = v.share() * slice * ms;
    }
  std::vector<std::int32_t> mass_ref(nb, -1);
  std::vector<MuscleSpring> muscles;
  for (std::size_t i = 2; i < nb; ++i) {
    const BoneFrame& f = frames[i];
    const LumpedMass lm = data.lumped_mass(f.name);
    const double kg = lm.kg * ms;
    if (kg <= 0.0) throw std::runtime_error("anatomy: bone " + f.name + " carries no mass");
    const double rigid_kg = kg - viscera_kg[i];  // what stays rigidly on the vertebra
    const double offset_mm = lm.anterior_offset_mm * ls;
    const Eigen::Vector3d x = f.at(0.5) + offset_mm * f.n;
    const double slice_h = (f.height + data.joints[i - 2].height * ls) / fe::units::m;
    const bool neck = f.name[0] == 'C';
    const double depth = (neck ? md.neck_size_m : md.slice_depth_m) * ls;
    const double width = (neck ? md.neck_size_m : md.slice_width_m) * ls;
    const std::int32_t ref =
        mesher.add_rigid_mass(f.name + "/mass", x, rigid_kg * fe::units::kg,
                              slab_inertia(f, rigid_kg, depth, width, slice_h), f.name + "/mass_plane");
    mesher.add_node_set(f.name + "/mass_ref", {ref});
    mass_ref[i] = ref;
    lumped[i] = kg;
    sm.level_masses.push_back({f.name, kg, offset_mm, ref, viscera_kg[i]});
    const std::string region = f.name[0] == 'C' ? "cervical" : f.name[0] == 'T' ? "thoracic" : "lumbar";
    const auto k = data.muscle_k.find(region);
    if (k == data.muscle_k.end())
      throw std::runtime_error("anatomy: stabilisation.muscle_k has no " + region);
    if (tissue)
      muscles.push_back({ref, k->second, f.name});  // anchored to the pelvis once it exists
    else
      mesher.add_ground_spring(ref, Eigen::Vector3d::UnitX(), k->second, f.name);
  }

  // The rib cage (optional): per rib-cage segment a strut between the two vertebrae's trunk-mass nodes,
  // sized from the model's own straight motion segment of that level (same mesh level and size) so that
  // the segment's sagittal bending stiffness is multiplied by the in-vitro factor (docs/model.md).
  sm.rib_cage = spec.rib_cage;
  if (spec.rib_cage == "sternal") {
    sm.rib_cage_stiffness_factor = spec.rib_cage_stiffness_factor > 0.0 ? spec.rib_cage_stiffness_factor
                                                                        : data.rib_cage.stiffness_factor;
    for (std::size_t k = 0; k < data.joints.size(); ++k) {
      const JointData& j = data.joints[k];
      if (std::find(data.rib_cage.levels.begin(), data.rib_cage.levels.end(), j.level) ==
          data.rib_cage.levels.end())
        continue;
      const BoneFrame& below = frames[k + 1];
      const BoneFrame& above = frames[k + 2];
      MotionSegmentSpec seg;
      seg.lower = below.name;
      seg.upper = above.name;
      seg.mesh = spec.mesh;
      seg.length_scale = ls;
      const Eigen::Vector3d centre = 0.5 * (below.top() + above.origin);
      sm.rib_struts.insert(
          sm.rib_struts.begin(),
          detail::add_rib_cage_strut(mesher, j.level, mass_ref[k + 1], mass_ref[k + 2], centre,
                                     segment_stiffness(seg, data), sm.rib_cage_stiffness_factor));
    }
  }

  // The viscera column (Raj & Krishnapillai 2019, Kitazaki & Griffin lineage): a 3-dof point mass per
  // level at its trunk slice's centre of mass, i.e. coincident with the vertebra's trunk-mass node.
  // Links along the node pairs (objective): the top bone's trunk-mass node -> V_1 -> ... -> V_n -> a
  // pelvis node at the sacrum's mid-height, as far anterior as the lowest level's slice. That node
  // moves with the sacrum: in "base" (rigid seat) or a slave of the pelvis (tissue seat). Fore-aft, each
  // viscera node is tied to its own vertebra's trunk-mass node by a zero-length spring along the bone's
  // anterior axis, sized so that alone it has fore_aft_frequency_ratio x the column's lowest axial
  // frequency with the spine held still (no fore-aft data: an isotropy assumption, docs/model.md).
  sm.viscera = spec.viscera;
  if (column) {
    const VisceraData& vd = data.viscera;
    const std::size_t top = frame_index(frames, vd.top);
    std::vector<std::size_t> at;
    for (const auto& v : vd.levels) at.push_back(frame_index(frames, v.bone));
    // Consecutive bones from just below `top` down to the bone on the sacrum (frame 2).
    for (std::size_t k = 0; k < at.size(); ++k)
      if (at[k] != top - 1 - k || (k + 1 == at.size() && at[k] != 2))
        throw std::runtime_error("anatomy: viscera levels must be the consecutive bones from below " +
                                 vd.top + " down to the one on the sacrum");
    std::vector<double> mass_t, link_k;
    for (const auto& v : vd.levels) link_k.push_back(v.link_above_n_per_mm * ls);  // EA/L: ~ length
    link_k.push_back(vd.pelvis_link_n_per_mm * ls);
    for (std::size_t i : at) mass_t.push_back(viscera_kg[i] * fe::units::kg);
    sm.viscera_axial_hz = chain_lowest_hz(mass_t, link_k);
    const double omega = 2.0 * std::numbers::pi * vd.fore_aft_frequency_ratio * sm.viscera_axial_hz;
    const BoneFrame& sacrum = frames[1];
    const Eigen::Vector3d pelvis_x =
        sacrum.at(0.5) + data.lumped_mass(frames[2].name).anterior_offset_mm * ls * sacrum.n;
    sm.viscera_pelvis_node = mesher.add_node(pelvis_x);
    mesher.add_node_set("sacrum/nodes", {sm.viscera_pelvis_node});  // base or pelvis, like the sacrum
    sm.viscera_top_node = mass_ref[top];
    std::int32_t above = sm.viscera_top_node;
    std::vector<std::int32_t> nodes;
    for (std::size_t k = 0; k < at.size(); ++k) {
      const BoneFrame& f = frames[at[k]];
      const std::int32_t ref = mass_ref[at[k]];
      const std::int32_t v = mesher.add_point_mass("viscera/" + f.name, mesher.node(ref), mass_t[k]);
      const double k_fa = mass_t[k] * omega * omega;
      mesher.add_spring(v, ref, f.n, k_fa, "viscera/" + f.name + "/fore_aft", "viscera");
      mesher.add_spring(above, v, Eigen::Vector3d::Zero(), link_k[k], "viscera/" + f.name + "/link_above",
                        "viscera");
      sm.viscera_nodes.push_back({f.name, v, viscera_kg[at[k]], link_k[k], k_fa});
      sm.masses.viscera_kg += viscera_kg[at[k]];
      nodes.push_back(v);
      above = v;
    }
    sm.viscera_pelvis_link_k = link_k.back();
    mesher.add_spring(above, sm.viscera_pelvis_node, Eigen::Vector3d::Zero(), link_k.back(),
                      "viscera/pelvis_link", "viscera");
    mesher.add_node_set("viscera/nodes", nodes);
  }

  // The head: a rigid body on C1's top plane (the occipito-atlantal joint is taken as rigid).
  const BoneFrame& c1 = frames.back();
  const double head_kg = md.head_kg * ms;
  const Eigen::Vector3d head_x = head_com(data, c1, ls);
  Eigen::Matrix3d R;
  R.col(0) = c1.n, R.col(1) = c1.y, R.col(2) = c1.t;
  const double kg_m2 = fe::units::kg * fe::units::m * fe::units::m;
  const Eigen::Matrix3d head_I = R * Eigen::Vector3d(md.head_Ixx, md.head_Iyy, md.head_Izz).asDiagonal() *
                                 R.transpose() * (ms * ls * ls * kg_m2);
  sm.head_node = mesher.add_rigid_mass("head", head_x, head_kg * fe::units::kg, head_I, "C1/top");
  mesher.add_node_set("head", {sm.head_node});

  // Follower load: a cable through the body centres from S1 to C1, each segment pre-tensioned to the
  // weight carried above it (times follower_fraction), so the column is compressed along its curve.
  std::vector<std::int32_t> chain{
      bones[1].planes.back()[static_cast<std::size_t>(mesher.section().centre_node())]};
  for (std::size_t i = 2; i < nb; ++i)
    chain.push_back(bones[i].planes[static_cast<std::size_t>(bones[i].mass_plane())]
                                   [static_cast<std::size_t>(mesher.section().centre_node())]);
  if (data.follower_fraction > 0.0)
    for (std::size_t i = 2; i < nb; ++i) {
      double above_kg = head_kg;
      for (std::size_t j = i; j < nb; ++j) above_kg += lumped[j];
      const double tension = data.follower_fraction * above_kg * fe::units::gravity * fe::units::kg;  // N
      mesher.add_follower_segment(chain[i - 2], chain[i - 1], tension,
                                  frames[i - 1].name + "-" + frames[i].name);
    }

  // Boundary conditions: the seat-driven base is the sacrum itself (rigid) or the seat nodes under the
  // tissue springs (tissue); nothing moves out of the sagittal plane.
  auto& mesh = sm.model.mesh;
  sm.seat_contact = spec.seat_contact;
  if (tissue) {
    TissueSeat seat =
        add_tissue_seat(mesher, data, posture, frames[1], ls, ms, spec.contact_stiffness_scale, muscles);
    mesh.node_sets["base"] = seat.seat_nodes;
    sm.pelvis_node = seat.pelvis_node;
    sm.masses.pelvis_kg = seat.pelvis_kg;
    sm.seat_contacts = std::move(seat.points);
    sm.pan_normal = seat.normal;
    sm.pan_tangent = seat.tangent;
  } else {
    mesh.node_sets["base"] = mesh.node_sets.at("sacrum/nodes");
  }
  sm.model.fixed.push_back({"base", {true, true, true, true, true, true}});
  detail::add_sagittal_constraint(sm.model);
  sm.model.gravity = fe::Vec3(0.0, 0.0, -fe::units::gravity);

  std::vector<bool> base(mesh.nodes.size(), false);
  for (auto n : mesh.node_sets.at("base")) base[static_cast<std::size_t>(n)] = true;
  sm.masses.head_kg = head_kg;
  for (double kg : lumped) sm.masses.upper_body_kg += kg;
  sm.masses.spine_tissue_kg = tissue_mass_kg(mesh, &base);
  sm.masses.total_kg =
      sm.masses.head_kg + sm.masses.upper_body_kg + sm.masses.spine_tissue_kg + sm.masses.pelvis_kg;
  sm.rotational_nodes = mesher.rotational_nodes();
  sm.dofs = 3 * mesh.nodes.size() + 3 * sm.rotational_nodes.size();
  sm.description = fmt::format(
      "occupant {} ({:.1f} kg, {:.2f} m), seat-pan {:.1f} deg (pelvis {:.1f} deg posterior, "
      "lordosis {:.1f} deg), mesh {} ({} dofs)",
      occ.name, occ.body_mass_kg, occ.stature_m, spec.seat_pan_angle_deg, posture.pelvic_rotation_deg,
      posture.lumbar_lordosis_deg, spec.mesh, sm.dofs);
  if (tissue) sm.description += ", pelvis on seat tissue";
  if (column) sm.description += ", viscera on a spring column";
  if (!sm.rib_struts.empty())
    sm.description += fmt::format(", rib cage (x{:.3g} thoracic bending)", sm.rib_cage_stiffness_factor);
  return sm;
}

}  // namespace seatpan::spine
