#include "seatpan/spine/posture.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>

#include "data_files.hpp"
#include "json_reader.hpp"

namespace seatpan::spine {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

Eigen::Vector3d axis(double tilt_deg) { return {std::sin(tilt_deg * deg), 0.0, std::cos(tilt_deg * deg)}; }

// Fills the joint wedges and bone tilts from the regional angles.
void close_posture(const AnatomyData& data, Posture& p) {
  double cervical_weight = 0.0;
  for (std::size_t k = 0; k < data.joints.size(); ++k) {
    const JointData& j = data.joints[k];
    if (j.region == "lumbar")
      p.joint_wedge_deg[k] = -p.lumbar_lordosis_deg * j.weight;
    else if (j.region == "thoracic")
      p.joint_wedge_deg[k] = j.weight;
    else if (j.region == "cervical")
      p.joint_wedge_deg[k] = 0.0, cervical_weight += j.weight;
    else
      throw std::runtime_error("anatomy: joint " + j.level + " has unknown region '" + j.region + "'");
  }
  if (cervical_weight <= 0.0) throw std::runtime_error("anatomy: cervical joint weights must sum to > 0");
  // The cervical joints share the rotation that makes the head upright (horizontal gaze).
  double tilt = p.sacral_slope_deg;
  for (double w : p.joint_wedge_deg) tilt += w;
  const double compensation = data.posture.head_axis_tilt_deg - tilt;
  for (std::size_t k = 0; k < data.joints.size(); ++k)
    if (data.joints[k].region == "cervical")
      p.joint_wedge_deg[k] = compensation * data.joints[k].weight / cervical_weight;
  p.bone_tilt_deg[0] = p.bone_tilt_deg[1] = p.sacral_slope_deg;  // the S1 axis leans forward by the slope
  for (std::size_t k = 0; k < data.joints.size(); ++k)
    p.bone_tilt_deg[k + 2] = p.bone_tilt_deg[k + 1] + p.joint_wedge_deg[k];
  p.thoracic_kyphosis_deg = p.cervical_lordosis_deg = 0.0;
  for (std::size_t k = 0; k < data.joints.size(); ++k) {
    if (data.joints[k].region == "thoracic") p.thoracic_kyphosis_deg += p.joint_wedge_deg[k];
    if (data.joints[k].region == "cervical") p.cervical_lordosis_deg -= p.joint_wedge_deg[k];
  }
}

// Recline of the thorax: the T12 (inferior) to T1 (superior) chord from the vertical, + = T1 posterior.
double thoracic_inclination(const std::vector<BoneFrame>& frames) {
  const BoneFrame* t12 = nullptr;
  const BoneFrame* t1 = nullptr;
  for (const BoneFrame& f : frames) {
    if (f.name == "T12") t12 = &f;
    if (f.name == "T1") t1 = &f;
  }
  if (!t12 || !t1) throw std::runtime_error("anatomy: the posture needs bones named T12 and T1");
  const Eigen::Vector3d chord = t1->top() - t12->origin;
  return std::atan2(-chord.x(), chord.z()) / deg;
}

// The posture of a given pelvis rotation and lordosis: everything else follows from the anatomy.
Posture posed(const AnatomyData& data, double pan_angle_deg, double pelvic_rotation_deg,
              double lumbar_lordosis_deg) {
  const PostureData& pd = data.posture;
  Posture p;
  p.pan_angle_deg = pan_angle_deg;
  p.pelvic_rotation_deg = pelvic_rotation_deg;
  p.sacral_slope_deg = pd.sacral_slope_standing_deg - p.pelvic_rotation_deg;
  p.lumbar_lordosis_deg = lumbar_lordosis_deg;
  p.hip_axis_anterior_mm =
      pd.pelvic_radius_mm * std::sin((pd.pelvic_tilt_standing_deg + p.pelvic_rotation_deg) * deg);
  p.hip_flexion_deg = 90.0 + pan_angle_deg - pelvic_rotation_deg;
  p.bone_tilt_deg.assign(data.bones.size(), 0.0);
  p.joint_wedge_deg.assign(data.joints.size(), 0.0);
  close_posture(data, p);
  const std::vector<BoneFrame> frames = place_bones(data, p, 1.0);
  p.upper_body_com_anterior_mm = upper_body_com_x(data, frames);
  p.thoracic_inclination_deg = thoracic_inclination(frames);
  return p;
}

void require_within(const std::string& input, double value, double lo, double hi, const std::string& unit,
                    const std::string& data) {
  if (!(value >= lo && value <= hi))  // also refuses NaN
    throw std::invalid_argument(fmt::format(
        "seat posture: {} = {} is outside the posture data ({} to {}{}, {}); pose inside it or extend "
        "posture.json with data",
        input, value, lo, hi, unit, data));
}

// posture.json reading (every failure names the file and the field): its points on the shared reader.
struct RelationsReader : detail::JsonReader {
  // Points {x_key, lordosis_deg, [sem_deg], use: fit|holdout}: at least two to fit, exactly one hold-out.
  std::vector<PosturePoint> points(const nlohmann::json& j, const std::string& x_key,
                                   const std::string& path) const {
    std::vector<PosturePoint> out;
    int fits = 0, holdouts = 0;
    for (const nlohmann::json& q : at(j, "points", path)) {
      PosturePoint pt;
      pt.x = number(q, x_key, path + "points.");
      pt.y = number(q, "lordosis_deg", path + "points.");
      pt.sem = q.contains("sem_deg") ? number(q, "sem_deg", path + "points.") : 0.0;
      const std::string use = text(q, "use", path + "points.");
      if (use != "fit" && use != "holdout") fail(path + "points.use", "must be 'fit' or 'holdout'");
      pt.holdout = use == "holdout";
      (pt.holdout ? holdouts : fits) += 1;
      out.push_back(pt);
    }
    if (fits < 2 || holdouts != 1) fail(path + "points", "needs at least two 'fit' points and one 'holdout'");
    return out;
  }
};

}  // namespace

Posture seated_posture(const AnatomyData& data, double pan_angle_deg) {
  const PostureData& pd = data.posture;
  const double rho = pd.pelvic_rotation_chair_deg + pd.pelvic_rotation_per_pan_deg * pan_angle_deg;
  return posed(data, pan_angle_deg, rho,
               pd.lumbar_lordosis_standing_deg - pd.lordosis_loss_per_pelvic_deg * rho);
}

PostureRelations load_posture_relations(const std::string& path) {
  const nlohmann::json j = detail::read_json(path, "posture relations");
  const RelationsReader r{{path}};
  PostureRelations rel;
  const nlohmann::json& sh = r.at(j, "spine_share", "");
  rel.spine_share_default = r.number(sh, "default", "spine_share.");
  std::tie(rel.spine_share_min, rel.spine_share_max) = r.range(sh, "range", "spine_share.");
  if (rel.spine_share_min < 0.0 || rel.spine_share_max > 1.0)
    r.fail("spine_share.range", "must lie within [0, 1]");
  if (rel.spine_share_default < rel.spine_share_min || rel.spine_share_default > rel.spine_share_max)
    r.fail("spine_share.default", "must lie in its range");
  std::tie(rel.pan_min_deg, rel.pan_max_deg) =
      r.range(r.at(j, "pan_angle_deg", ""), "range", "pan_angle_deg.");

  const nlohmann::json& b = r.at(j, "backrest", "");
  std::tie(rel.back_min_deg, rel.back_max_deg) = r.range(b, "back_angle_range_deg", "backrest.");
  rel.back_unsupported_deg = r.number(b, "unsupported_deg", "backrest.");
  if (rel.back_unsupported_deg <= 0.0) r.fail("backrest.unsupported_deg", "must be > 0");
  rel.back_points = r.points(b, "back_angle_deg", "backrest.");
  // One coefficient, the offset at the centre of the fit points: with the slope fixed (the spine share),
  // its least-squares value is the mean of the fit points' ratio changes.
  double sum_x = 0.0, sum_ratio = 0.0;
  int n = 0;
  for (const PosturePoint& q : rel.back_points)
    if (!q.holdout) sum_x += q.x, sum_ratio += q.y / rel.back_unsupported_deg - 1.0, ++n;
  rel.back_centre_deg = sum_x / n;
  rel.back_offset_ratio = sum_ratio / n;

  const nlohmann::json& ls = r.at(j, "lumbar_support", "");
  const auto [support_min, support_max] = r.range(ls, "range_mm", "lumbar_support.");
  if (support_min != 0.0) r.fail("lumbar_support.range_mm", "must start at 0 (no support)");
  rel.support_max_mm = support_max;
  rel.support_points = r.points(ls, "prominence_mm", "lumbar_support.");
  double mx = 0.0, my = 0.0;
  n = 0;
  for (const PosturePoint& q : rel.support_points)
    if (!q.holdout) mx += q.x, my += q.y, ++n;
  mx /= n, my /= n;
  double sxy = 0.0, sxx = 0.0;
  for (const PosturePoint& q : rel.support_points)
    if (!q.holdout) sxy += (q.x - mx) * (q.y - my), sxx += (q.x - mx) * (q.x - mx);
  if (sxx <= 0.0) r.fail("lumbar_support.points", "fit points need two different prominences");
  rel.support_gain_deg_per_mm = sxy / sxx;
  return rel;
}

const PostureRelations& default_posture_relations() {
  static std::once_flag once;
  static PostureRelations rel;
  std::call_once(once, [] { rel = load_posture_relations(data_directory() + "/posture.json"); });
  return rel;
}

Posture seated_posture(const AnatomyData& data, const SeatPosture& seat) {
  return seated_posture(data, default_posture_relations(), seat);
}

Posture seated_posture(const AnatomyData& data, const PostureRelations& rel, const SeatPosture& seat) {
  const double s = seat.spine_share.value_or(rel.spine_share_default);
  require_within("spine_share", s, rel.spine_share_min, rel.spine_share_max, "",
                 "Hamaoui 2015 to Bendix 1983");
  require_within("pan_angle_deg", seat.pan_angle_deg, rel.pan_min_deg, rel.pan_max_deg, " deg",
                 "Bendix 1983, Hamaoui 2015, Grebonval");
  if (seat.back_angle_deg)
    require_within("back_angle_deg", *seat.back_angle_deg, rel.back_min_deg, rel.back_max_deg, " deg",
                   "Grebonval, Reed 2019, Nam 2018");
  require_within("lumbar_support_mm", seat.lumbar_support_mm, 0.0, rel.support_max_mm, " mm",
                 "De Carvalho 2012");
  if (seat.lumbar_support_mm > 0.0 && !seat.back_angle_deg)
    throw std::invalid_argument(fmt::format(
        "seat posture: lumbar_support_mm = {} needs a backrest (back_angle_deg)", seat.lumbar_support_mm));

  const PostureData& pd = data.posture;
  const double rho_ref = pd.pelvic_rotation_chair_deg;
  const double ll_ref = pd.lumbar_lordosis_standing_deg - pd.lordosis_loss_per_pelvic_deg * rho_ref;
  const double psi_ref = posed(data, 0.0, rho_ref, ll_ref).thoracic_inclination_deg;

  // The pan closes the trunk-thigh angle; the spine takes the share s (lordosis), the hips the rest.
  double ll = ll_ref - s * seat.pan_angle_deg;
  double psi = psi_ref;  // without a backrest the trunk stays as upright as on a level pan (Bendix, Hamaoui)
  if (seat.back_angle_deg) {
    const double support_gain = rel.support_gain_deg_per_mm * seat.lumbar_support_mm;
    ll += ll_ref * rel.back_offset_ratio + s * (*seat.back_angle_deg - rel.back_centre_deg) + support_gain;
    // A vertical backrest touches the upright sitter without moving him; one reclined by beta turns the
    // thorax back by beta. A lumbar support lifts the lordosis without moving the pelvis (De Carvalho), so
    // the thorax reclines by the same angle.
    psi = psi_ref + *seat.back_angle_deg + support_gain;
  }
  const double rho = rho_ref + (psi - psi_ref) - (ll - ll_ref);
  return posed(data, seat.pan_angle_deg, rho, ll);
}

std::vector<BoneFrame> place_bones(const AnatomyData& data, const Posture& posture, double length_scale) {
  const std::size_t nb = data.bones.size();
  if (posture.bone_tilt_deg.size() != nb)
    throw std::invalid_argument("place_bones: posture does not match anatomy");
  std::vector<BoneFrame> frames(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    const BoneData& b = data.bones[i];
    BoneFrame& f = frames[i];
    f.name = b.name;
    f.t = axis(posture.bone_tilt_deg[i]);
    f.y = Eigen::Vector3d::UnitY();
    f.n = f.y.cross(f.t);  // anterior, so that n x y = t
    f.height = b.height * length_scale;
    f.a_inf = 0.5 * b.depth_inf * length_scale;
    f.b_inf = 0.5 * b.width_inf * length_scale;
    f.a_sup = 0.5 * b.depth_sup * length_scale;
    f.b_sup = 0.5 * b.width_sup * length_scale;
    f.posterior_length = b.posterior_length * length_scale;
  }
  // The sacrum's superior endplate centre is the origin; the coccyx hangs below the sacrum.
  frames[1].origin = -frames[1].height * frames[1].t;
  frames[0].origin = frames[1].origin - frames[0].height * frames[0].t;
  for (std::size_t k = 0; k < data.joints.size(); ++k) {
    const BoneFrame& below = frames[k + 1];
    BoneFrame& above = frames[k + 2];
    const Eigen::Vector3d mid = (below.t + above.t).normalized();
    above.origin = below.top() + data.joints[k].height * length_scale * mid;
  }
  return frames;
}

Eigen::Vector3d head_com(const AnatomyData& data, const BoneFrame& c1, double length_scale) {
  return c1.top() +
         length_scale * (data.masses.head_com_superior_mm * c1.t + data.masses.head_com_anterior_mm * c1.n);
}

double upper_body_com_x(const AnatomyData& data, const std::vector<BoneFrame>& frames) {
  double kg = data.masses.head_kg;
  double moment = kg * head_com(data, frames.back(), 1.0).x();
  for (std::size_t i = 2; i < frames.size(); ++i) {
    const LumpedMass lm = data.lumped_mass(frames[i].name);
    moment += lm.kg * (frames[i].at(0.5) + lm.anterior_offset_mm * frames[i].n).x();
    kg += lm.kg;
  }
  return moment / kg;
}

}  // namespace seatpan::spine
