#pragma once
// One seat-design job, shared by the `seatpan` command line and the DDS service so that every number
// the service returns can be reproduced by one local command. Knows models only by name; knows no DDS.
#include <atomic>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "seatpan/app/choices.hpp"
#include "seatpan/comfort/signals.hpp"

namespace seatpan::app {

// The revision of the numbers a job produces. Bump it with every change that moves evaluation results
// (model, analyses, defaults), so that a service does not hand out answers it stored before the change
// for the same request contents (dds::content_key carries it). 2: every mode below 2 fmax superposed
// (docs/validation.md §3a; revision 1 superposed the first 10). 3: the objective's fixed references and
// lumbar disc term (docs/optimizer.md; revision 2 normalised at the range's lower bound, over all discs).
inline constexpr int kResultsRevision = 3;

struct Excitation {
  double rms_g = 0.1;  // RMS seat acceleration, g
  double fmin_hz = 0.5;
  double fmax_hz = 20.0;
  int points = 200;
};

// The vibration the ISO 2631-1 comfort figures are for (`seatpan comfort`, the objective's comfort terms):
// the schema row "excitation". The FE frequency response is the same for every vibration (the model is
// linear); only the comfort figures depend on it.
struct Vibration {
  // sine (Excitation's rms_g over fmin_hz..fmax_hz, swept) | psd:FILE | time:FILE | road:CLASS:KMH; and
  // "psd" | "time" when the values are carried below (a DDS request: a path means nothing to a service).
  std::string form = "sine";
  // The values by value (vibration.hpp: with_values reads a form's file into them); unset for a file
  // not read yet, and for sine and road.
  std::optional<comfort::Psd> psd;
  std::optional<comfort::TimeHistory> history;
};

// Every field's names, unit, limits and the reason for them are in schema.hpp (one row per field); the
// defaults here are the paper's case and the table's "default" column.
struct JobSpec {
  Model model = Model::fe;
  Mesh mesh = Mesh::coarse;           // fe only
  Occupant occupant = Occupant::m50;  // a preset; unused (and left at m50) with a custom body
  double body_mass_kg = 0.0;          // > 0 with stature_m > 0: custom occupant instead of a preset
  double stature_m = 0.0;
  SeatContact seat_contact = SeatContact::rigid;  // fe only (docs/model.md, Seat contact)
  // fe only (docs/model.md, Calibrations). A calibration sets the seat contact itself, so seated needs
  // seat_contact = rigid (its default), or cushion (the body fitted on the tissue seat, on foam).
  Calibration calibration = Calibration::none;
  // The seat (fe only; docs/model.md, Seat). Unset optionals: no backrest, the foam of seat.json, the
  // spine share of posture.json.
  std::optional<double> back_angle_deg;               // backrest angle from vertical
  double lumbar_support_mm = 0.0;                     // > 0 needs a backrest
  std::optional<double> cushion_stiffness_n_per_mm3;  // seat_contact cushion only
  std::optional<double> cushion_damping_n_s_per_mm3;  // seat_contact cushion only
  std::optional<double> spine_share;  // of a change of the trunk-thigh angle; set: the seat model's posture
  double angle_deg = 0.0;  // the one angle of modes, stht, pressure and export (not part of a search)
  double angle_min_deg = 0.0, angle_max_deg = 40.0;
  double weight_stht = 1.0, weight_pressure = 1.0;
  // The ISO 2631-1 comfort terms (head a_w, head VDV under `vibration`); 0 = not in J (the default: J and
  // every result are then what they are without the comfort terms).
  double weight_head_aw = 0.0, weight_head_vdv = 0.0;
  // The discs of the pressure term: lumbar (L1-L2 ... L5-S1) | all | a region | a level such as L4-L5.
  std::string disc = "lumbar";
  Excitation excitation;
  Vibration vibration;
  std::string algorithm = "default";  // default = GN_DIRECT_L+LN_BOBYQA; or optimizer::parse_strategy's names
  double xtol_deg = 0.1;
  int maxeval = 25;
  // The n-variable design search (design_job.hpp, docs/design.md). Empty `vary`: today's 1-D search over
  // [angle_min_deg, angle_max_deg]. Otherwise the named variables are searched (maxeval per variable), the
  // others held at their fields' values (the pan angle at angle_deg), within `bounds` ("back=10:40,...";
  // unnamed: their default ranges, the angle's [angle_min_deg, angle_max_deg]).
  std::string vary;
  std::string bounds;
  std::string pareto;     // "stht,pressure": also the Pareto front of these two terms (needs vary)
  int pareto_points = 5;  // designs on the front before dominated ones are removed
};

inline constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();

struct Evaluation {
  double angle_deg, objective, stht_peak, disc_pressure_max_mpa;
  std::string disc_pressure_level;  // the worst of the selected discs ("" for a lumped model)
  // ISO 2631-1 figures at the head; NaN when no comfort term is weighted (then they are not computed).
  double head_aw_ms2 = kNotComputed, head_vdv_ms175 = kNotComputed;
  std::vector<double> design{};  // n-variable search: the point, in JobResult::design's order
};

// One design variable of an n-variable search (JobSpec::vary): where the optimum put it.
struct DesignValue {
  std::string name;  // "angle", "back", ...
  std::string key;   // the job field it sets, "angle_deg"
  std::string unit;
  double value = 0.0;
  bool varied = false;
  double lower = 0.0, upper = 0.0;  // varied: the bounds searched
  bool at_bound = false;            // varied: within its tolerance of a bound
};

// A design constraint g <= 0 at the optimum (e.g. the trunk-thigh angle range).
struct ConstraintReport {
  std::string name;
  double value = 0.0;  // g
  bool satisfied = true;
};

// One design of the Pareto front (JobSpec::pareto).
struct ParetoDesign {
  std::vector<double> design;        // in JobResult::design's order
  double first = 0.0, second = 0.0;  // the two terms' metrics (e.g. MPa, and the STHT peak)
  std::string subproblem;            // how it was found, e.g. "min pressure s.t. stht <= 1.42"
};

// A flat band of the answer: the angles whose J is within `label` of the minimum (optimizer/band.hpp).
struct FlatBandDeg {
  std::string label;  // "0.5%", "2%"
  double lo_deg = 0.0, hi_deg = 0.0;
  bool located = true;  // both edges known within xtol (else a warning says how well)
};

// The answer's warnings a person must see (the CLI prints them on stderr): the optimum on a bound of the
// range, or a 0.5 % band wider than this.
inline constexpr double kWideBandDeg = 5.0;

struct JobResult {
  double optimal_angle_deg = 0.0;
  double objective = 0.0;
  double stht_term = 0.0, pressure_term = 0.0;     // w_s S/S_ref and w_p P/P_ref (fixed references)
  double head_aw_term = 0.0, head_vdv_term = 0.0;  // the comfort terms' contributions (0 when unweighted)
  double head_aw_ms2 = kNotComputed, head_vdv_ms175 = kNotComputed;  // at the optimum, when weighted
  double stht_peak = 0.0, stht_peak_frequency_hz = 0.0;
  double disc_pressure_max_mpa = 0.0;  // the worst of the selected discs
  std::string disc_pressure_level;     // which one
  std::string disc_selection;          // JobSpec::disc
  std::vector<double> frequencies_hz;
  std::vector<Evaluation> evaluations;
  std::vector<double> stht_frequency_hz, stht;  // curve at the optimum
  std::vector<FlatBandDeg> flat_bands;          // 0.5 % then 2 %
  bool on_bound = false;                        // the optimum is within xtol of a bound of the range
  std::string nlopt_result;                     // e.g. "XTOL_REACHED"
  std::vector<std::string> warnings;  // on a bound, a wide band, a band edge not located, a dropped term
  std::string message;                // "warning: ...; " for each warning, then the stop reasons
  double elapsed_s = 0.0;
  // n-variable search only (empty otherwise, and absent from the JSON):
  std::vector<DesignValue> design;  // every design variable, varied or fixed
  std::vector<ConstraintReport> constraints;
  std::vector<std::string> pareto_terms;             // the two terms of the front
  std::vector<ParetoDesign> pareto, pareto_removed;  // non-dominated by pareto_terms[0]; removed ones
};

struct Progress {
  int evaluations = 0;
  int max_evaluations = 0;
  double best_angle_deg = 0.0;
  double best_objective = 0.0;
  std::string phase;  // "global", "local", "bracket", "plateau", "band", "done"
};

using ProgressFn = std::function<void(const Progress&)>;

// Throws std::invalid_argument (message names the field) for a bad spec; std::runtime_error for a solver
// failure; JobCancelled when `cancel` became true: between evaluations, and inside an FE evaluation at its
// next step (spine::EvaluationOptions::cancelled; the message says where it stopped).
struct JobCancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

JobResult run_job(const JobSpec& spec, const ProgressFn& progress = {},
                  const std::atomic<bool>* cancel = nullptr);

// A grid of angles over the spec's range (angle_min_deg, angle_min_deg + step_deg, ..., angle_max_deg) with
// the spec's weights: `seatpan sweep`, the report's angle study and the optimiser's reference.
struct SweepResult {
  std::vector<Evaluation> rows;         // grid order; NaN = not modelled (a lumped model's disc pressure)
  std::size_t best = 0;                 // the optimum by the plateau rule (the lowest angle of a flat J)
  std::vector<FlatBandDeg> flat_bands;  // 0.5 % then 2 %, edges known to one grid step
  std::vector<std::string> warnings;    // e.g. a term dropped because the model lacks its metric
  int evaluation_count = 0;
  double elapsed_s = 0.0;
};

// Throws as run_job; std::invalid_argument naming 'step' for a step that does not divide the range.
SweepResult run_sweep(const JobSpec& spec, double step_deg, const ProgressFn& progress = {},
                      const std::atomic<bool>* cancel = nullptr);

}  // namespace seatpan::app
