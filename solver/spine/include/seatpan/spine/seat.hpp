#pragma once
// The seat a spine model sits on (docs/model.md, Seat): the cushion of seat_contact = "cushion" (the
// pelvis on the ischial tissue and the thighs, both over seat foam) and the optional backrest, with their
// parameters from solver/spine/data/seat.json; and the loads the seat takes in the gravity preload.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace seatpan::spine {

struct SpineModel;  // seatpan/spine/spine_model.hpp

// The thighs, per thigh (both are one rigid body on the sagittal plane: their motion is symmetric).
struct ThighData {
  double mass_fraction = 0.0;           // of body mass
  double length_to_stature = 0.0;       // hip to knee joint centre
  double com_fraction = 0.0;            // from the hip, of the length
  double sagittal_gyration = 0.0;       // radius of gyration about the lateral axis through the CoM / length
  double longitudinal_gyration = 0.0;   // about the thigh's own axis / length
  double hip_stiffness_n_per_mm = 0.0;  // the hip joint's translational springs (a pin)
  double hip_rotational_stiffness_n_m_per_rad = 0.0;  // both hips, sagittal: the hip muscles
  double hip_couple_arm_mm = 0.0;  // half the spacing of the two fore-aft springs that make it
};

struct CushionData {
  double area_stiffness_n_per_mm3 = 0.0;  // foam stiffness per contact area (N/mm per mm^2)
  double area_damping_n_s_per_mm3 = 0.0;  // foam damping per contact area (N s/mm per mm^2)
  // The ranges the data states for seat foam (the job schema's limits for the two)
  double area_stiffness_range_n_per_mm3[2] = {0.0, 0.0};
  double area_damping_range_n_s_per_mm3[2] = {0.0, 0.0};
  double shear_to_normal = 0.0;             // tangential / normal stiffness of the foam
  double ischial_area_mm2 = 0.0;            // foam area under the ischial tuberosities (both), reference size
  double thigh_area_mm2 = 0.0;              // foam area under both thighs, reference size
  double thigh_contact_at[2] = {0.0, 0.0};  // the two thigh contacts ahead of the ischial one, / thigh length
  double thickness_mm = 0.0;                // foam under the contact points (geometry only)
};

struct BackrestData {
  double area_stiffness_n_per_mm3 = 0.0;
  double area_damping_n_s_per_mm3 = 0.0;
  double shear_to_normal = 0.0;
  double contact_width_mm = 0.0;    // across the back, reference size
  double back_tissue_mm = 0.0;      // skin and muscle behind the posterior elements, reference size
  double conform_depth_mm = 0.0;    // a level touches when its gap to the backrest is at most this
  double thickness_mm = 0.0;        // foam behind the contact (geometry only)
  std::vector<std::string> levels;  // the bones whose trunk-mass nodes may touch, bottom to top
  std::map<std::string, double> lumbar_support_profile;  // prominence per bone / the support's
  double max_back_angle_deg = 0.0, max_lumbar_support_mm = 0.0;
};

struct SeatData {
  ThighData thigh;
  CushionData cushion;
  BackrestData backrest;
};

// Parses and validates seat.json; throws std::runtime_error naming the file and the field.
SeatData load_seat_data(const std::string& path);
// data_directory()/seat.json, parsed once per process.
const SeatData& default_seat_data();

// What the seat carries in the gravity preload (N, model frame, forces on the body): the pan's contact
// springs (tissue or cushion; on the rigid seat the rest of the weight) and the backrest's.
struct SeatLoads {
  Eigen::Vector3d pan = Eigen::Vector3d::Zero();
  Eigen::Vector3d backrest = Eigen::Vector3d::Zero();
  double backrest_normal_n = 0.0;  // along the backrest normal (positive: pushing the body forward)
  // Of the weight the seat carries (the vertical force of pan and backrest together), the backrest's.
  double backrest_share = 0.0;
};

// The loads from a static displacement (fe::StaticResult::displacement: 3 per node). On the rigid seat the
// pan carries what the backrest does not of the model's weight (report.masses.total_kg).
SeatLoads seat_loads(const SpineModel& model, const Eigen::VectorXd& displacement);

}  // namespace seatpan::spine
