#pragma once
// A bound on |M_app(f) - static mass| at a low frequency f from an evaluation's own mode table, shared by
// the apparent-mass tests of the FE spine (evaluation.*, spine.SeatContact.*): every reported mode j adds
// at most m_j r²/|1 - r² + 2iζr| (r = f/f_j, its dynamic amplification over its static share), and the
// mass of the unreported modes, all above the last reported one, at most (static - Σ m_j) r_last²/(1 -
// r_last²). 1 % margin for the modes' coupling through the residual correction.
#include <cmath>
#include <complex>

#include "seatpan/spine/evaluation.hpp"

namespace seatpan::test {

inline double apparent_mass_low_frequency_bound(const spine::EvaluationResult& r, double static_mass_kg) {
  const double f = r.frequency_hz.front();
  double bound = 0.0, kept = 0.0;
  for (const auto& md : r.modes) {
    const double r2 = (f / md.frequency_hz) * (f / md.frequency_hz);
    bound += md.effective_mass_z_kg * r2 /
             std::abs(std::complex<double>(1.0 - r2, 2.0 * r.damping_ratio * std::sqrt(r2)));
    kept += md.effective_mass_z_kg;
  }
  const double r2 = (f / r.modes.back().frequency_hz) * (f / r.modes.back().frequency_hz);
  return 1.01 * (bound + (static_mass_kg - kept) * r2 / (1.0 - r2));
}

}  // namespace seatpan::test
