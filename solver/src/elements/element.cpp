#include "seatpan/fe/elements/element.hpp"

#include <fmt/format.h>

#include <cmath>

namespace seatpan::fe {

Voigt ElementStress::mean() const {
  // Springs, dashpots and masses carry no stress (points == 0): their mean stress is exactly zero.
  if (points == 0) return Voigt::Zero();
  Voigt sum = Voigt::Zero();
  double w = 0.0;
  for (int q = 0; q < points; ++q) {
    sum += weight[static_cast<std::size_t>(q)] * point[static_cast<std::size_t>(q)];
    w += weight[static_cast<std::size_t>(q)];
  }
  if (!(w > 0.0)) throw ElementError(fmt::format("ElementStress::mean: integration weights sum to {:g}", w));
  return sum / w;
}

double hydrostatic_pressure(const Voigt& s) { return -(s(0) + s(1) + s(2)) / 3.0; }

double von_mises(const Voigt& s) {
  const double d01 = s(0) - s(1), d12 = s(1) - s(2), d20 = s(2) - s(0);
  return std::sqrt(0.5 * (d01 * d01 + d12 * d12 + d20 * d20) +
                   3.0 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5)));
}

}  // namespace seatpan::fe
