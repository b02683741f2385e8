#pragma once
// The optimizer's only view of the model: "evaluate a design point -> metrics". It knows nothing of
// meshes, elements or DDS; the spine model, the lumped reference models or an analytic test function
// all plug in behind this interface.
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace seatpan::optimizer {

// A design point. Today only the seat-pan angle is a design variable; the vector form lets cushion
// stiffness/damping join later without touching the NLopt driver.
struct DesignPoint {
  std::vector<double> x;  // x[0] = seat-pan angle, degrees
  double angle_deg() const { return x.at(0); }
};

// One intervertebral disc as the model reports it. The optimizer reads `level` and `region` as plain labels
// (it knows no anatomy): the objective's disc selection (disc_selection.hpp) matches them.
struct DiscMetric {
  std::string level;     // e.g. "L4-L5"
  std::string region;    // e.g. "lumbar", "thoracic", "cervical": the model's own grouping
  double max_mpa = 0.0;  // max over the band of (static + dynamic amplitude) nucleus pressure
};

// What one evaluation returns. NaN in a field means "not modelled by this model"; an empty `discs` means
// the model has no discs (the lumped models). The objective then reports which term it could not use
// instead of inventing a value.
struct Metrics {
  double stht_peak = 0.0;               // max over the band of |a_head,z / a_seat,z|
  double stht_peak_frequency_hz = 0.0;  // where that maximum is
  std::vector<DiscMetric> discs;        // every disc the model has, in the model's order
  std::vector<double> frequencies_hz;   // first modal frequencies
  std::vector<double> stht_frequency_hz, stht, stht_phase_deg;  // the STHT curve
  // ISO 2631-1 Wk-weighted figures at the head under the job's excitation (computed by the model's side
  // only when a comfort term is weighted; NaN = not computed / not provided).
  double head_aw_ms2 = std::numeric_limits<double>::quiet_NaN();     // frequency-weighted RMS a_w
  double head_vdv_ms175 = std::numeric_limits<double>::quiet_NaN();  // vibration dose value
  std::map<std::string, double> extra;  // further scalar metrics by name (e.g. "iso2631_aw")
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Must be deterministic: the same point gives the same metrics. May throw; the driver turns an
  // exception into a clear error result, except Cancelled (errors.hpp), which stays a cancellation.
  virtual Metrics evaluate(const DesignPoint& point) = 0;
  virtual std::string name() const = 0;  // "fe/default/m50", "lumped7", ...
};

}  // namespace seatpan::optimizer
