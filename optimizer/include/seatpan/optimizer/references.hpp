#pragma once
// The fixed references of the comfort objective (objective.hpp): every term is divided by a stated
// constant, not by its value at some design point, so J at a design means the same whatever range,
// start or sweep it was computed in. The values and their sources live here and nowhere else.
namespace seatpan::optimizer {

// STHT reference: 1.0 = rigid transmission (the head moves exactly as the seat does). It is the one
// transmissibility every body, mesh and band shares, so S/S_ref is the peak STHT itself, a plain number
// a reader can compare with published seated curves (peaks 1.5-2 at 4-6 Hz, e.g. Paddan & Griffin 1998).
// A published seated peak would tie J to one data set and one posture; 1.0 ties it to physics only.
inline constexpr double kSthtReference = 1.0;

// Disc-pressure reference: 0.46 MPa, the L4-L5 nucleus pressure measured in vivo sitting relaxed without
// a backrest (Wilke, Neef, Caimi, Hoogland & Claes 1999, "New in vivo measurements of pressures in the
// intervertebral disc in daily life", Spine 24(8):755-762; one 45-year-old, 70 kg man, non-degenerated
// L4-L5; same study: relaxed standing 0.50, nonchalant sitting 0.30, maximally flexed sitting 0.83 MPa).
// P/P_ref = 1 is then "as loaded as relaxed unsupported sitting", the posture a seat is meant to improve.
inline constexpr double kDiscPressureReferenceMpa = 0.46;

struct References {
  double stht = kSthtReference;
  double disc_pressure_mpa = kDiscPressureReferenceMpa;
};

}  // namespace seatpan::optimizer
