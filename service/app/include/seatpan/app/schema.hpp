#pragma once
// The job schema: one row per request field, with its names on every interface, its unit, its limits and
// the reason for them. The rows drive validate() (the one validator of a job, whichever way it came in),
// the job-file codec (job_json.hpp), the options of both command lines (cli_options.hpp) and the docs'
// table (docs/job-schema.md, checked against markdown_table() by a test). The DDS mapping
// (dds/request_spec.cpp) copies the wire members named by the rows' keys and adds only the wire checks.
//
// Adding a request field: one row here, the member in JobSpec (its default is the table's), its use in
// the model or the search, and - for the service - one member appended to the IDL, one line each way in
// request_spec.cpp and its place in content_key (worked example: back_angle_deg, docs/job-schema.md).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "seatpan/app/job.hpp"

namespace seatpan::app {

// Which command-line options a command offers (each command names the groups it uses).
enum class Group {
  model,       // model, mesh, occupant or a custom body, seat contact, calibration
  angle,       // the one seat-pan angle of modes, stht, pressure, export
  range,       // the angle range of a search
  weights,     // the objective's weights
  excitation,  // the vertical sine: amplitude, band, points
  search,      // algorithm, tolerance, budget
  seat,        // the backrest, the lumbar support, the cushion's foam, the posture's spine share
};

enum class Lower { closed, open };  // open: the minimum itself is refused (a value must exceed it)

// A field of type std::optional<double> may be left unset (its row's `unset` says what that means); set,
// it has a number's limits.
template <class T>
struct Unset {
  using type = T;
  static constexpr bool optional = false;
};
template <class U>
struct Unset<std::optional<U>> {
  using type = U;
  static constexpr bool optional = true;
};

template <class T>
struct Field {
  std::string_view key{};    // the one name: messages, the IDL member, the docs ("body_mass_kg")
  std::string_view json{};   // JSON pointer in the job file ("/excitation/points"); "" = not in the file
  std::string_view flags{};  // CLI11 names ("--body-mass,--mass"); "" = set through a pair option only
  Group group{};
  std::string_view unit{};  // "" = dimensionless
  // numbers (set optionals too): the limits, inclusive (min excluded when lower is open); else unused
  typename Unset<T>::type min{}, max{};
  Lower lower = Lower::closed;
  bool zero_unset = false;   // 0 means "not given" (then the limits do not apply)
  std::string_view unset{};  // optionals: what leaving it unset means ("no backrest")
  std::string_view help{};
  std::string_view reason{};   // why these limits (or these choices)
  std::string_view choices{};  // text fields: the accepted values, for the docs ("" = the algorithm names)
  T& (*at)(JobSpec&) = nullptr;

  const T& of(const JobSpec& s) const { return at(const_cast<JobSpec&>(s)); }
  static constexpr bool numeric = std::is_arithmetic_v<T>;
  static constexpr bool optional_number = Unset<T>::optional;
};

// A body too heavy for its stature buckles the gravity-prestressed FE spine ("prestress unstable"): the
// trunk's weight grows with the mass, the column's stiffness does not. Measured (seatpan modes, m50 posture
// at 0 deg): the coarse mesh holds up to a body-mass index of about 56, the default mesh buckles between
// 70 and 80 kg at 1.40 m (BMI 36-41), 100-110 kg at 1.70 m and 130-140 kg at 2.00 m, and the fine mesh
// already at 132.3 kg and 2.10 m (BMI 30) but not at 120 kg there. Hence BMI at most 30 (the WHO obesity
// threshold) and at most 120 kg: every mesh carries every body the table accepts (docs/job-schema.md).
inline constexpr double kMaxBodyMassIndex = 30.0;

// The rows, in the order the docs list them. The defaults are JobSpec{}'s.
inline const auto kFields = std::tuple{
    Field<Model>{.key = "model",
                 .json = "/model",
                 .flags = "--model",
                 .group = Group::model,
                 .help = "fe (the FE spine) | lumped7 | kim4 (1-D reference models)",
                 .reason = "the FE spine and the two lumped reference models of docs/model.md",
                 .at = [](JobSpec& s) -> Model& { return s.model; }},
    Field<Mesh>{.key = "mesh",
                .json = "/mesh",
                .flags = "--mesh",
                .group = Group::model,
                .help = "coarse | default | fine (model fe)",
                .reason = "the mesh levels of the anatomy data; fe only (a lumped model has no mesh)",
                .at = [](JobSpec& s) -> Mesh& { return s.mesh; }},
    Field<Occupant>{.key = "occupant",
                    .json = "/occupant",
                    .flags = "--occupant",
                    .group = Group::model,
                    .help = "f05 | m50 | m95 (a preset; not with --body-mass/--stature)",
                    .reason = "the Hybrid III presets of the anatomy data",
                    .at = [](JobSpec& s) -> Occupant& { return s.occupant; }},
    Field<double>{.key = "body_mass_kg",
                  .json = "/body_mass_kg",
                  .flags = "--body-mass,--mass",
                  .group = Group::model,
                  .unit = "kg",
                  .min = 40.0,
                  .max = 120.0,
                  .zero_unset = true,
                  .help = "custom occupant body mass, kg (with --stature; 0 = the preset)",
                  .reason = "adults the FE spine carries: 0 = use the preset; with stature_m; at most BMI 30 "
                            "and 120 kg (a heavier trunk buckles the spine under its own weight)",
                  .at = [](JobSpec& s) -> double& { return s.body_mass_kg; }},
    Field<double>{.key = "stature_m",
                  .json = "/stature_m",
                  .flags = "--stature",
                  .group = Group::model,
                  .unit = "m",
                  .min = 1.40,
                  .max = 2.10,
                  .zero_unset = true,
                  .help = "custom occupant stature, m (with --body-mass; 0 = the preset)",
                  .reason = "adults (the segment lengths scale with stature); 0 = use the preset",
                  .at = [](JobSpec& s) -> double& { return s.stature_m; }},
    Field<SeatContact>{.key = "seat_contact",
                       .json = "/seat_contact",
                       .flags = "--seat-contact",
                       .group = Group::model,
                       .help = "rigid (sacrum on the seat, the paper's) | tissue (pelvis on buttock tissue "
                               "springs) | cushion (pelvis and thighs on seat foam); model fe",
                       .reason = "the seat contacts of docs/model.md; fe only",
                       .at = [](JobSpec& s) -> SeatContact& { return s.seat_contact; }},
    Field<Calibration>{.key = "calibration",
                       .json = "/calibration",
                       .flags = "--calibration",
                       .group = Group::model,
                       .help = "none | seated (the body fitted to the seated STHT resonance and the in-vivo "
                               "trunk stiffness; model fe, seat contact rigid or cushion)",
                       .reason = "the calibrations of solver/spine/data/calibrations.json; fe only, and "
                                 "seated sets the seat contact itself (leave seat_contact rigid, or cushion: "
                                 "the same body on foam)",
                       .at = [](JobSpec& s) -> Calibration& { return s.calibration; }},
    // The seat (Group::seat; docs/model.md, Seat). The limits are the data files' (solver/spine/data
    // seat.json and posture.json; the test JobSchema.SeatLimitsAreTheDataFiles holds them to it).
    Field<std::optional<double>>{
        .key = "back_angle_deg",
        .json = "/seat/back_angle_deg",
        .flags = "--back-angle",
        .group = Group::seat,
        .unit = "deg",
        .min = 20.0,
        .max = 60.0,
        .unset = "no backrest",
        .help = "backrest angle from vertical, degrees (none: no backrest; model fe)",
        .reason = "the recline studies the posture relations are fitted to (posture.json "
                  "backrest.back_angle_range_deg, Grebonval 21-60, Reed 2019 23-53, Nam 2018 23-33 deg; "
                  "seat.json max_back_angle_deg 60); fe only",
        .at = [](JobSpec& s) -> std::optional<double>& { return s.back_angle_deg; }},
    Field<double>{.key = "lumbar_support_mm",
                  .json = "/seat/lumbar_support_mm",
                  .flags = "--lumbar-support",
                  .group = Group::seat,
                  .unit = "mm",
                  .min = 0.0,
                  .max = 40.0,
                  .help = "prominence of the backrest's lumbar support, mm (needs --back-angle; model fe)",
                  .reason = "De Carvalho & Callaghan 2012 studied 0 / 2 / 4 cm (seat.json "
                            "max_lumbar_support_mm, posture.json lumbar_support.range_mm); part of a "
                            "backrest; fe only",
                  .at = [](JobSpec& s) -> double& { return s.lumbar_support_mm; }},
    Field<std::optional<double>>{
        .key = "cushion_stiffness_n_per_mm3",
        .json = "/seat/cushion_stiffness_n_per_mm3",
        .flags = "--cushion-stiffness,--cushion-k",
        .group = Group::seat,
        .unit = "N/mm^3",
        .min = 1.5e-4,
        .max = 1.2e-3,
        .unset = "seat.json's 4e-4",
        .help = "the cushion foam's area stiffness, N/mm^3 (none: seat.json's; seat contact cushion)",
        .reason = "the range seat.json states for flexible PU seat foam (cushion.area_stiffness_n_per_mm3_"
                  "range: E/h with E about 20-60 kPa over 60-100 mm; U); seat_contact cushion only",
        .at = [](JobSpec& s) -> std::optional<double>& { return s.cushion_stiffness_n_per_mm3; }},
    Field<std::optional<double>>{
        .key = "cushion_damping_n_s_per_mm3",
        .json = "/seat/cushion_damping_n_s_per_mm3",
        .flags = "--cushion-damping,--cushion-c",
        .group = Group::seat,
        .unit = "N s/mm^3",
        .min = 1.0e-6,
        .max = 1.2e-5,
        .unset = "seat.json's 4e-6",
        .help = "the cushion foam's area damping, N s/mm^3 (none: seat.json's; seat contact cushion)",
        .reason = "the range seat.json states for the foam (cushion.area_damping_n_s_per_mm3_range: a "
                  "loss factor about 0.1-0.4 near 4 Hz; U); seat_contact cushion only",
        .at = [](JobSpec& s) -> std::optional<double>& { return s.cushion_damping_n_s_per_mm3; }},
    Field<std::optional<double>>{
        .key = "spine_share",
        .json = "/seat/spine_share",
        .flags = "--spine-share",
        .group = Group::seat,
        .min = 0.0,
        .max = 1.0 / 3.0,
        .unset = "posture.json's 1/3",
        .help = "the spine's share of a change of the trunk-thigh angle (none: posture.json's 1/3, "
                "Bendix 1983; model fe)",
        .reason = "posture.json spine_share.range: Hamaoui 2015 found the hips alone (0), Bendix & "
                  "Biering-Sorensen 1983 1/3; set, the seat model poses the occupant; fe only",
        .at = [](JobSpec& s) -> std::optional<double>& { return s.spine_share; }},
    Field<double>{.key = "angle_deg",
                  .json = "",
                  .flags = "--angle",
                  .group = Group::angle,
                  .unit = "deg",
                  .min = 0.0,
                  .max = 40.0,
                  .help = "seat-pan angle from horizontal, degrees",
                  .reason = "the seat-pan angles the posture model is built for (the paper's 0-40 deg)",
                  .at = [](JobSpec& s) -> double& { return s.angle_deg; }},
    Field<double>{.key = "angle_min_deg",
                  .json = "/range_deg/0",
                  .flags = "",
                  .group = Group::range,
                  .unit = "deg",
                  .min = 0.0,
                  .max = 40.0,
                  .help = "lowest angle of the search",
                  .reason = "the posture model's 0-40 deg; below angle_max_deg",
                  .at = [](JobSpec& s) -> double& { return s.angle_min_deg; }},
    Field<double>{.key = "angle_max_deg",
                  .json = "/range_deg/1",
                  .flags = "",
                  .group = Group::range,
                  .unit = "deg",
                  .min = 0.0,
                  .max = 40.0,
                  .help = "highest angle of the search",
                  .reason = "the posture model's 0-40 deg; above angle_min_deg",
                  .at = [](JobSpec& s) -> double& { return s.angle_max_deg; }},
    Field<double>{.key = "weight_stht",
                  .json = "/weights/0",
                  .flags = "",
                  .group = Group::weights,
                  .min = 0.0,
                  .max = 1e6,
                  .help = "weight of the normalised peak STHT",
                  .reason = "J = w_s S/S_ref + w_p P/P_ref: only the ratio matters; not both zero; 1e6 is "
                            "far past any useful ratio and keeps J finite",
                  .at = [](JobSpec& s) -> double& { return s.weight_stht; }},
    Field<double>{.key = "weight_pressure",
                  .json = "/weights/1",
                  .flags = "",
                  .group = Group::weights,
                  .min = 0.0,
                  .max = 1e6,
                  .help = "weight of the normalised maximum disc pressure",
                  .reason = "as weight_stht",
                  .at = [](JobSpec& s) -> double& { return s.weight_pressure; }},
    Field<std::string>{.key = "disc",
                       .json = "/disc",
                       .flags = "--disc",
                       .group = Group::weights,
                       .help = "discs of the pressure term: lumbar (L1-L2..L5-S1) | all | a region | a level "
                               "such as L4-L5 (model fe)",
                       .reason = "the lumbar discs are the ones tied to low-back pain (docs/optimizer.md); "
                                 "names from the anatomy's joints; fe only",
                       .choices = "lumbar, all, cervical, thoracic, or a level C2-C3 ... L5-S1",
                       .at = [](JobSpec& s) -> std::string& { return s.disc; }},
    Field<double>{.key = "rms_g",
                  .json = "/excitation/rms_g",
                  .flags = "--rms-g",
                  .group = Group::excitation,
                  .unit = "g",
                  .min = 0.0,
                  .max = 1.0,
                  .lower = Lower::open,
                  .help = "RMS vertical seat acceleration, g",
                  .reason = "the pressures scale with it (the STHT does not: the model is linear); above "
                            "1 g RMS the seat would have to pull the occupant down",
                  .at = [](JobSpec& s) -> double& { return s.excitation.rms_g; }},
    Field<double>{.key = "fmin_hz",
                  .json = "/excitation/fmin_hz",
                  .flags = "--fmin",
                  .group = Group::excitation,
                  .unit = "Hz",
                  .min = 0.1,
                  .max = 100.0,
                  .help = "lowest frequency, Hz",
                  .reason = "whole-body vibration (ISO 2631-1: 0.5-80 Hz) with a margin; below fmax_hz",
                  .at = [](JobSpec& s) -> double& { return s.excitation.fmin_hz; }},
    Field<double>{.key = "fmax_hz",
                  .json = "/excitation/fmax_hz",
                  .flags = "--fmax",
                  .group = Group::excitation,
                  .unit = "Hz",
                  .min = 0.1,
                  .max = 100.0,
                  .help = "highest frequency, Hz",
                  .reason = "as fmin_hz; above fmin_hz (the modes below 2 fmax_hz are superposed)",
                  .at = [](JobSpec& s) -> double& { return s.excitation.fmax_hz; }},
    Field<int>{.key = "points",
               .json = "/excitation/points",
               .flags = "--points",
               .group = Group::excitation,
               .min = 2,
               .max = 1000,
               .help = "minimum number of frequencies",
               .reason = "the STHT curve of a result holds these, up to 15 more around each resonance in "
                         "the band and 64 of the peak search, and a DDS result carries at most 2000 "
                         "(IDL MAX_POINTS; up to 565 more measured at fmax_hz = 100)",
               .at = [](JobSpec& s) -> int& { return s.excitation.points; }},
    Field<std::string>{.key = "algorithm",
                       .json = "/algorithm",
                       .flags = "--algorithm",
                       .group = Group::search,
                       .help = "default (GN_DIRECT_L+LN_BOBYQA), a GN_* or LN_* name, or GLOBAL+LOCAL",
                       .reason = "the deterministic derivative-free NLopt algorithms (optimizer/"
                                 "algorithm.hpp): the same request gives the same answer",
                       .at = [](JobSpec& s) -> std::string& { return s.algorithm; }},
    Field<double>{.key = "xtol_deg",
                  .json = "/xtol_deg",
                  .flags = "--xtol",
                  .group = Group::search,
                  .unit = "deg",
                  .min = 0.0,
                  .max = 10.0,
                  .lower = Lower::open,
                  .help = "angle tolerance, degrees",
                  .reason = "the search stops when the optimum is known to this; beyond 10 deg (a quarter "
                            "of the posture range) the answer says nothing",
                  .at = [](JobSpec& s) -> double& { return s.xtol_deg; }},
    Field<int>{.key = "maxeval",
               .json = "/maxeval",
               .flags = "--maxeval",
               .group = Group::search,
               .min = 1,
               .max = 500,
               .help = "maximum number of model evaluations",
               .reason = "every evaluated point is in the result, and a DDS result carries at most 500 "
                         "(IDL EVALUATIONS_BOUND)",
               .at = [](JobSpec& s) -> int& { return s.maxeval; }},
};

// Two fields set by one option ("--range LO,HI").
struct PairOption {
  std::string_view flag, value_names, first, second;  // first/second: the fields' keys
  Group group;
  std::string_view help;
};
inline constexpr std::array kPairOptions{
    PairOption{"--range", "LO,HI", "angle_min_deg", "angle_max_deg", Group::range, "angle range in degrees"},
    PairOption{"--weights", "WS,WP", "weight_stht", "weight_pressure", Group::weights,
               "objective weights (STHT, disc pressure)"},
    PairOption{"--band", "FMIN,FMAX", "fmin_hz", "fmax_hz", Group::excitation, "frequency band in Hz"},
};

// Calls f(row) for every row, in table order.
template <class F>
void for_each_field(F&& f) {
  std::apply([&](const auto&... row) { (f(row), ...); }, kFields);
}

// Throws std::invalid_argument "invalid field 'KEY' (where): why (got VALUE)" for the first field that
// breaks its row's limits or a rule between fields (both body fields or neither, BMI, range and band
// ordered, weights not both zero, fe-only options at their defaults for a lumped model, a known
// algorithm). The one validator of a job: the CLI, the job file and the service all call it.
void validate(const JobSpec& spec);

// "range_deg[0], --range" for angle_min_deg: where a user sets the field.
std::string where(std::string_view key);

// The docs' table of every field (Markdown), generated from the rows.
std::string markdown_table();

}  // namespace seatpan::app
