#pragma once
// One seat-design job, shared by the `seatpan` command line and the DDS service so that every number
// the service returns can be reproduced by one local command. Knows models only by name; knows no DDS.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "seatpan/optimizer/evaluator.hpp"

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

struct JobSpec {
  std::string model = "fe";      // fe | lumped7 | kim4
  std::string mesh = "coarse";   // coarse | default | fine (fe only)
  std::string occupant = "m50";  // f05 | m50 | m95
  double body_mass_kg = 0.0;     // > 0 with stature_m > 0: custom occupant instead of a preset
  double stature_m = 0.0;
  std::string seat_contact = "rigid";  // rigid | tissue (fe only; docs/model.md, Seat contact)
  // none | seated (fe only; docs/model.md, Calibrations). A calibration sets the seat contact itself, so
  // seated needs seat_contact = rigid (its default).
  std::string calibration = "none";
  double angle_min_deg = 0.0, angle_max_deg = 40.0;
  double weight_stht = 1.0, weight_pressure = 1.0;
  // The discs of the pressure term: lumbar (L1-L2 ... L5-S1) | all | a region | a level such as L4-L5.
  std::string disc = "lumbar";
  Excitation excitation;
  std::string algorithm = "default";  // default = GN_DIRECT_L then LN_BOBYQA; or an NLopt name
  double xtol_deg = 0.1;
  int maxeval = 25;
};

struct Evaluation {
  double angle_deg, objective, stht_peak, disc_pressure_max_mpa;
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
  double stht_term = 0.0, pressure_term = 0.0;  // w_s S/S_ref and w_p P/P_ref (fixed references)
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
// failure; JobCancelled when `cancel` became true.
struct JobCancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void validate(const JobSpec& spec);  // throws std::invalid_argument naming the offending field
JobResult run_job(const JobSpec& spec, const ProgressFn& progress = {},
                  const std::atomic<bool>* cancel = nullptr);

}  // namespace seatpan::app
