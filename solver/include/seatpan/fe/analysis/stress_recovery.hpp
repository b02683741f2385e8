#pragma once
// Stress recovery: the ElementStress of every element for a displacement field, hydrostatic pressure
// and von Mises per element, and volume-weighted averages over element sets (e.g. "L4-L5/nucleus").
// Springs, dashpots and point masses carry no stress (ElementStress with points == 0, volume 0).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "seatpan/fe/assembler.hpp"
#include "seatpan/fe/elements/element.hpp"
#include "seatpan/fe/model.hpp"

namespace seatpan::fe {

class StressRecovery {
 public:
  // displacement: 3 per node (StaticResult::displacement, or one part of a complex field).
  StressRecovery(const Model& model, const Eigen::VectorXd& displacement);

  const BlockStresses& all() const { return stress_; }
  const ElementStress& stress(ElementRef e) const;
  double pressure(ElementRef e) const { return hydrostatic_pressure(stress(e).mean()); }
  double von_mises(ElementRef e) const { return fe::von_mises(stress(e).mean()); }

  // Volume-weighted mean over the integration points of every element of the set. Throws
  // std::invalid_argument naming the set if it is unknown or has no stressed volume.
  Voigt set_average(const std::string& set) const;
  double set_pressure(const std::string& set) const { return hydrostatic_pressure(set_average(set)); }

  // The same for one set only, without computing the rest of the model (used per frequency by the
  // harmonic analysis). `linear` subtracts the stress at u = 0 (initial strains), so the result is
  // linear in u and may be applied to real and imaginary parts separately.
  static Voigt set_average(const Model& model, const std::string& set, const Eigen::VectorXd& displacement,
                           bool linear = false);
  // set_average(model, set, fields[i], true) for every field, bit for bit, with the stress at u = 0 of
  // each element computed once instead of once per field (the harmonic set-up: every mode of every set).
  static std::vector<Voigt> set_averages_linear(const Model& model, const std::string& set,
                                                const std::vector<Eigen::VectorXd>& fields);

 private:
  const Model& model_;
  BlockStresses stress_;
};

}  // namespace seatpan::fe
