#include "seatpan/spine/anatomy.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include "data_files.hpp"
#include "json_reader.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace seatpan::spine {
namespace {

using nlohmann::json;

// anatomy.json's own pieces on the shared reader.
struct Reader : detail::JsonReader {
  // Three positive numbers of one sub-object, e.g. an inertia {Ixx, Iyy, Izz} or a slab's extents.
  std::array<double, 3> positive3(const json& j, const std::string& key, const std::string& path,
                                  const std::array<const char*, 3>& names) const {
    const json& o = at(j, key, path);
    std::array<double, 3> v{};
    for (std::size_t i = 0; i < 3; ++i) v[i] = positive(o, names[i], path + key + ".");
    return v;
  }
  IsotropicData isotropic(const json& j, const std::string& name, bool membrane) const {
    const std::string p = "materials." + name + ".";
    const json& m = at(j, name, "materials.");
    IsotropicData d;
    d.E = positive(m, "E", p);
    d.nu = number(m, "nu", p);
    if (d.nu <= -1.0 || d.nu >= 0.5) fail(p + "nu", "must lie in (-1, 0.5)");
    d.density = positive(m, "density", p);
    if (membrane) d.thickness = positive(m, "thickness", p);
    return d;
  }
};

}  // namespace

const BoneData& AnatomyData::bone(const std::string& name) const {
  for (const auto& b : bones)
    if (b.name == name) return b;
  throw std::out_of_range("anatomy: no bone '" + name + "'");
}

const JointData& AnatomyData::joint(const std::string& level) const {
  for (const auto& j : joints)
    if (j.level == level) return j;
  throw std::out_of_range("anatomy: no joint '" + level + "'");
}

LumpedMass AnatomyData::lumped_mass(const std::string& bone) const {
  LumpedMass lm;
  double moment = 0.0;
  for (const auto& t : masses.trunk)
    if (t.bone == bone) lm.kg += t.mass_kg, moment += t.mass_kg * t.anterior_offset_mm;
  for (const auto& a : masses.arm_levels)
    if (a == bone) {
      const double kg = masses.arms_kg / static_cast<double>(masses.arm_levels.size());
      lm.kg += kg, moment += kg * masses.arms_offset_mm;
    }
  if (!bone.empty() && bone[0] == 'C') {
    int cervical = 0;
    for (const auto& b : bones) cervical += (!b.name.empty() && b.name[0] == 'C') ? 1 : 0;
    const double kg = masses.neck_kg / cervical;
    lm.kg += kg, moment += kg * masses.neck_offset_mm;
  }
  if (lm.kg > 0.0) lm.anterior_offset_mm = moment / lm.kg;
  return lm;
}

namespace {

AnatomyData parse_anatomy(const json& j, const std::string& path) {
  const Reader r{{path}};
  AnatomyData d;

  const json& ref = r.at(j, "reference", "");
  d.reference_stature_m = r.positive(ref, "stature_m", "reference.");
  d.reference_body_mass_kg = r.positive(ref, "body_mass_kg", "reference.");
  for (const auto& [name, o] : r.at(j, "occupants", "").items())
    d.occupants[name] = {r.positive(o, "body_mass_kg", "occupants." + name + "."),
                         r.positive(o, "stature_m", "occupants." + name + ".")};

  const json& mat = r.at(j, "materials", "");
  d.cortical = r.isotropic(mat, "cortical", true);
  d.cancellous = r.isotropic(mat, "cancellous", false);
  d.endplate = r.isotropic(mat, "endplate", true);
  d.posterior = r.isotropic(mat, "posterior", false);
  d.annulus = r.isotropic(mat, "annulus", false);
  d.nucleus = r.isotropic(mat, "nucleus", false);
  const json& fib = r.at(mat, "fibre_laminate", "materials.");
  const std::string fp = "materials.fibre_laminate.";
  d.fibre = {r.positive(fib, "E_fibre", fp),      r.positive(fib, "E_transverse", fp),
             r.positive(fib, "G12", fp),          r.number(fib, "nu12", fp),
             r.positive(fib, "density", fp),      r.positive(fib, "total_thickness", fp),
             r.number(fib, "fibre_angle_deg", fp)};
  d.ligament_density = r.positive(mat, "ligament_density", "materials.");

  const json& bones = r.at(j, "bones", "");
  for (const json& b : r.at(bones, "list", "bones.")) {
    if (!b.is_array() || b.size() != 7 || !b[0].is_string())
      r.fail("bones.list", "rows must be [name, 6 numbers]");
    BoneData bd{b[0].get<std::string>(), b[1].get<double>(), b[2].get<double>(), b[3].get<double>(),
                b[4].get<double>(),      b[5].get<double>(), b[6].get<double>()};
    if (!(bd.height > 0 && bd.width_inf > 0 && bd.depth_inf > 0 && bd.width_sup > 0 && bd.depth_sup > 0 &&
          bd.posterior_length >= 0))
      r.fail("bones.list." + bd.name, "needs positive height, widths and depths");
    d.bones.push_back(bd);
  }
  d.posterior_tip_height_fraction = r.positive(bones, "posterior_tip_height_fraction", "bones.");

  const json& joints = r.at(j, "joints", "");
  for (const json& b : r.at(joints, "list", "joints.")) {
    if (!b.is_array() || b.size() != 5 || !b[0].is_string() || !b[3].is_string())
      r.fail("joints.list", "rows must be [level, height, stiffness, region, weight]");
    JointData jd{b[0].get<std::string>(), b[1].get<double>(), b[2].get<double>(), b[3].get<std::string>(),
                 b[4].get<double>()};
    if (!(jd.height > 0 && jd.axial_stiffness > 0))
      r.fail("joints.list." + jd.level, "needs positive height, stiffness");
    d.joints.push_back(jd);
  }
  if (d.joints.size() + 2 != d.bones.size())
    r.fail("joints.list", "must have one joint between each pair of bones above the sacrum");

  const json& po = r.at(j, "posture", "");
  const std::string pp = "posture.";
  d.posture = {
      r.number(po, "sacral_slope_standing_deg", pp),    r.number(po, "lumbar_lordosis_standing_deg", pp),
      r.number(po, "pelvic_rotation_chair_deg", pp),    r.number(po, "pelvic_rotation_per_pan_deg", pp),
      r.number(po, "lordosis_loss_per_pelvic_deg", pp), r.number(po, "head_axis_tilt_deg", pp),
      r.number(po, "pelvic_tilt_standing_deg", pp),     r.positive(po, "pelvic_radius_mm", pp)};

  const json& ma = r.at(j, "masses", "");
  const std::string mp = "masses.";
  MassData& m = d.masses;
  m.head_kg = r.positive(ma, "head_kg", mp);
  m.head_com_anterior_mm = r.number(ma, "head_com_anterior_mm", mp);
  m.head_com_superior_mm = r.number(ma, "head_com_superior_mm", mp);
  std::tie(m.head_Ixx, m.head_Iyy, m.head_Izz) =
      std::tuple_cat(r.positive3(ma, "head_inertia_kg_m2", mp, {"Ixx", "Iyy", "Izz"}));
  m.neck_kg = r.non_negative(ma, "neck_kg", mp);
  m.neck_offset_mm = r.number(ma, "neck_offset_mm", mp);
  m.neck_size_m = r.positive(ma, "neck_size_m", mp);
  m.arms_kg = r.non_negative(ma, "arms_kg", mp);
  m.arms_offset_mm = r.number(ma, "arms_offset_mm", mp);
  m.arms_lap_share = r.non_negative(ma, "arms_lap_share", mp);
  if (m.arms_lap_share >= 1.0)
    r.fail(mp + "arms_lap_share", "must be < 1 (the upper arms hang from the shoulders)");
  for (const json& s : r.at(ma, "arm_levels", mp)) m.arm_levels.push_back(s.get<std::string>());
  m.slice_depth_m = r.positive(ma, "slice_depth_m", mp);
  m.slice_width_m = r.positive(ma, "slice_width_m", mp);
  for (const json& t : r.at(ma, "trunk", mp)) {
    if (!t.is_array() || t.size() != 3 || !t[0].is_string())
      r.fail("masses.trunk", "rows must be [bone, kg, mm]");
    m.trunk.push_back({t[0].get<std::string>(), t[1].get<double>(), t[2].get<double>()});
    if (m.trunk.back().mass_kg <= 0) r.fail("masses.trunk." + m.trunk.back().bone, "mass must be > 0");
  }

  for (const auto& [name, l] : r.at(r.at(j, "ligaments", ""), "list", "ligaments.").items()) {
    const std::string lp = "ligaments.list." + name + ".";
    LigamentData ld{name, r.positive(l, "E", lp), r.positive(l, "A", lp), r.text(l, "site", lp), 0.0};
    if (ld.site == "posterior" || ld.site == "lateral") ld.at = r.non_negative(l, "at", lp);
    if (ld.site != "anterior" && ld.site != "posterior_wall" && ld.site != "posterior" &&
        ld.site != "lateral")
      r.fail(lp + "site", "must be anterior, posterior_wall, posterior or lateral");
    if (ld.at > 1.0) r.fail(lp + "at", "must be <= 1");
    d.ligaments.push_back(ld);
  }

  const json& fa = r.at(j, "facets", "");
  d.facet_axial_share = r.non_negative(fa, "axial_share_per_side", "facets.");
  d.facet_shear_to_axial = r.non_negative(fa, "shear_to_axial", "facets.");
  d.facet_at = r.non_negative(fa, "at", "facets.");
  const json& cc = r.at(j, "c1_c2", "");
  d.c1c2_axial = r.positive(cc, "axial_n_per_mm", "c1_c2.");
  d.c1c2_shear = r.positive(cc, "shear_n_per_mm", "c1_c2.");

  const json& st = r.at(j, "stabilisation", "");
  d.follower_fraction = r.non_negative(st, "follower_fraction", "stabilisation.");
  d.cable_EA = r.positive(st, "cable_EA_n", "stabilisation.");
  for (const auto& [region, k] : r.at(st, "muscle_k_n_per_mm", "stabilisation.").items())
    d.muscle_k[region] = r.non_negative(st["muscle_k_n_per_mm"], region, "stabilisation.muscle_k_n_per_mm.");

  const json& sc = r.at(j, "seat_contact", "");
  const std::string sp = "seat_contact.";
  SeatContactData& c = d.seat_contact;
  c.pelvis_kg = r.positive(sc, "pelvis_kg", sp);
  c.pelvis_com_hip_fraction = r.non_negative(sc, "pelvis_com_hip_fraction", sp);
  std::tie(c.pelvis_depth_m, c.pelvis_width_m, c.pelvis_height_m) =
      std::tuple_cat(r.positive3(sc, "pelvis_slab_m", sp, {"depth", "width", "height"}));
  c.ischial_below_hip_mm = r.non_negative(sc, "ischial_below_hip_mm", sp);
  c.front_contact_spacing_mm = r.positive(sc, "front_contact_spacing_mm", sp);
  c.normal_stiffness = r.positive(sc, "normal_stiffness_n_per_mm", sp);
  c.ischial_share = r.positive(sc, "ischial_share", sp);
  c.shear_to_normal = r.positive(sc, "shear_to_normal", sp);
  c.tissue_thickness_mm = r.non_negative(sc, "tissue_thickness_mm", sp);
  // Both contact points must carry load, or the pelvis has no pitch stiffness from the seat.
  if (c.ischial_share >= 1.0) r.fail(sp + "ischial_share", "must be < 1 (the thigh contact needs a share)");
  if (c.pelvis_com_hip_fraction > 1.0) r.fail(sp + "pelvis_com_hip_fraction", "must be <= 1");

  const json& vi = r.at(j, "viscera", "");
  const std::string vp = "viscera.";
  VisceraData& v = d.viscera;
  v.top = r.text(vi, "top", vp);
  for (const json& row : r.at(vi, "levels", vp)) {
    if (!row.is_array() || row.size() != 4 || !row[0].is_string() || !row[1].is_number() ||
        !row[2].is_number() || !row[3].is_number())
      r.fail(vp + "levels", "rows must be [bone, viscera kg, vertebra kg, N/mm]");
    VisceraLevelData l{row[0].get<std::string>(), row[1].get<double>(), row[2].get<double>(),
                       row[3].get<double>()};
    // A vertebra share > 0 keeps some mass on the rigid trunk-mass node, which the muscles and the
    // fore-aft tie attach to.
    if (!(l.viscera_kg > 0.0) || !(l.vertebra_kg > 0.0) || !(l.link_above_n_per_mm > 0.0))
      r.fail(vp + "levels." + l.bone, "needs viscera kg > 0, vertebra kg > 0 and a stiffness > 0");
    v.levels.push_back(l);
  }
  if (v.levels.empty()) r.fail(vp + "levels", "is empty");
  v.pelvis_link_n_per_mm = r.positive(vi, "pelvis_link_n_per_mm", vp);
  v.fore_aft_frequency_ratio = r.positive(vi, "fore_aft_frequency_ratio", vp);

  const json& rc = r.at(j, "rib_cage", "");
  const std::string rp = "rib_cage.";
  for (const json& level : r.at(rc, "levels", rp)) {
    if (!level.is_string()) r.fail(rp + "levels", "must be joint names such as \"T1-T2\"");
    const std::string name = level.get<std::string>();
    const auto known =
        std::find_if(d.joints.begin(), d.joints.end(), [&](const JointData& jd) { return jd.level == name; });
    // The struts span a disc between two vertebrae that carry trunk masses; C1-C2 has no disc.
    if (known == d.joints.end() || name == "C1-C2" || name.ends_with("-S1"))
      r.fail(rp + "levels", "has '" + name + "', which is not a disc joint between two vertebrae");
    d.rib_cage.levels.push_back(name);
  }
  if (d.rib_cage.levels.empty()) r.fail(rp + "levels", "is empty");
  d.rib_cage.stiffness_factor = r.positive(rc, "stiffness_factor", rp);
  if (d.rib_cage.stiffness_factor <= 1.0)
    r.fail(rp + "stiffness_factor", "must be > 1 (a rib cage adds stiffness)");

  for (const auto& [name, l] : r.at(j, "mesh_levels", "").items()) {
    if (name == "sources") continue;
    const std::string lp = "mesh_levels." + name + ".";
    MeshLevelData ml{r.integer(l, "square", lp, 2),        r.integer(l, "rings", lp, 3),
                     r.integer(l, "nucleus_rings", lp, 1), r.integer(l, "vertebra_layers", lp, 2),
                     r.integer(l, "disc_layers", lp, 1),   r.integer(l, "posterior_layers", lp, 1)};
    if (ml.square % 2 != 0)
      r.fail(lp + "square", "must be even (the anterior and posterior mid-points are nodes)");
    if (ml.rings - ml.nucleus_rings < 2)
      r.fail(lp + "rings", "needs at least 2 annulus rings (fibres lie between)");
    d.mesh_levels[name] = ml;
  }

  const json& nu = r.at(j, "nucleus", "");
  d.nucleus_area_fraction = r.positive(nu, "area_fraction", "nucleus.");
  d.nucleus_posterior_offset = r.non_negative(nu, "posterior_offset", "nucleus.");
  if (d.nucleus_area_fraction >= 0.7) r.fail("nucleus.area_fraction", "must be < 0.7");
  if (std::sqrt(d.nucleus_area_fraction) + d.nucleus_posterior_offset >= 0.95)
    r.fail("nucleus.posterior_offset", "puts the nucleus outside the annulus");
  return d;
}

}  // namespace

AnatomyData load_anatomy(const std::string& path) {
  const json j = detail::read_json(path, "anatomy");
  // The rows of bones, joints, trunk masses and arm levels are read with nlohmann's typed accessors, which
  // throw json::type_error for a wrong type: the documented answer is a runtime_error naming the file.
  try {
    return parse_anatomy(j, path);
  } catch (const json::exception& e) {
    throw std::runtime_error("anatomy: '" + path + "': a field has the wrong type: " + e.what());
  }
}

const AnatomyData& default_anatomy() {
  static std::once_flag once;
  static AnatomyData data;
  std::call_once(once, [] { data = load_anatomy(detail::data_file("anatomy.json")); });
  return data;
}

}  // namespace seatpan::spine
